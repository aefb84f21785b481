"""Written instruction sets as reader training data: a case's gold (``expect`` / ``refuse`` /
``only`` of config/instructions/*.yaml) as an answer in the region language
(:mod:`skypilot.instruction.reader_dsl`).

The language is size-free (the model sees only the words), the gold is absolute ("the top row"
of a 12-high field is ``rows: [11, 11]``). Each gold region becomes every region-language form
with exactly its cells on the case's field (rows, columns, edge, corner, half, quadrant, centre,
x / y bounds, rectangle, cells), and the form whose numbers the text says is chosen: a literal
number first, then a form whose only number is an implied 1 (``edge north 1`` for "the top row"),
then the gold's own form. A chosen form with a number the text does not say would need the field
size to be learnt; such cases are counted (:attr:`GoldAnswer.needs_size`).

Every answer is checked by round trip: through :func:`reader_dsl.to_schema`, the model's own path
(:func:`llm_parser.parse_with_reader`) and the bench's cell scoring
(:func:`skypilot.bench.reading.score_case`) it must give exactly the gold's cells per kind.
A case with no such answer is skipped with its reason (:func:`convert`).

``python -m skypilot.bench.reader_gold --sets dev heldout ... --out FILE`` writes
``skypilot train`` JSONL like :mod:`skypilot.instruction.reader_corpus`.
"""

from __future__ import annotations

import argparse
import json
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from skypilot import regions as R
from skypilot.bench.reading import Case, _region, load_cases, score_case
from skypilot.instruction.errors import InstructionError
from skypilot.instruction.llm_parser import parse_with_reader
from skypilot.instruction.reader_corpus import reader_messages
from skypilot.instruction.reader_dsl import MAX_ITEMS

SETS_DIR = Path(__file__).resolve().parents[3] / "config" / "instructions"
_WORDS = {w: i for i, w in enumerate("zero one two three four five six seven eight nine ten eleven twelve thirteen "
                                     "fourteen fifteen sixteen seventeen eighteen nineteen twenty".split())}
_CELLS_PER_ITEM = 8


@dataclass(frozen=True)
class GoldAnswer:
    id: str
    answer: str
    needs_size: bool  # a number in the answer that the text does not say


def text_numbers(text: str) -> set[int]:
    """The numbers a text says, in digits or words (zero .. twenty)."""
    out = {int(d) for d in re.findall(r"\d+", text)}
    out.update(_WORDS[w] for w in re.findall(r"[a-z]+", text.lower()) if w in _WORDS)
    return out


def _forms(cells: frozenset[tuple[int, int]], w: int, h: int) -> list[str]:
    """Every one-item region-language form whose cells on a w x h field are exactly ``cells``."""
    xs, ys = [c[0] for c in cells], [c[1] for c in cells]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    out: list[str] = []
    if len(cells) == (x1 - x0 + 1) * (y1 - y0 + 1):  # a full rectangle
        out.append(f"rect {x0} {y0} {x1} {y1}")
        if x0 == 0 and x1 == w - 1:
            out += [f"rows {y0} {y1}", f"y>= {y0}", f"y> {y0 - 1}", f"y<= {y1}", f"y< {y1 + 1}",
                    f"edge north {y1 - y0 + 1}", f"edge south {y1 - y0 + 1}"]
        if y0 == 0 and y1 == h - 1:
            out += [f"cols {x0} {x1}", f"x>= {x0}", f"x> {x0 - 1}", f"x<= {x1}", f"x< {x1 + 1}",
                    f"edge east {x1 - x0 + 1}", f"edge west {x1 - x0 + 1}"]
        if x1 - x0 == y1 - y0:
            out += [f"corner {c} {x1 - x0 + 1}" for c in ("ne", "nw", "se", "sw")]
    out += ["all", "centre", *(f"q {n}" for n in range(1, 5)), *(f"half {s}" for s in R.SIDES)]
    return [f for f in out if _cells_of(f, w, h) == cells]


def _cells_of(form: str, w: int, h: int) -> frozenset[tuple[int, int]] | None:
    from skypilot.instruction.llm_parser import region_from_json  # noqa: PLC0415
    from skypilot.instruction.reader_dsl import to_schema  # noqa: PLC0415

    if any(n.startswith("-") or len(n) > 2 for n in form.split()[1:] if n.lstrip("-").isdigit()):
        return None
    try:
        region = to_schema(f"cover {form}")["directives"][0]["region"]
        return frozenset(region_from_json(region, w, h).cells)
    except InstructionError:
        return None


def _rank(form: str, said: set[int]) -> tuple[int, int]:
    """(0: every number said, or none to say (``q 4``, ``half north``); 1: only an implied 1
    (``edge north 1``); 2: a number not said, then how many are not)."""
    head, nums = form.split()[0], [int(n) for n in form.split()[1:] if n.isdigit()]
    unsaid = sum(1 for n in nums if n not in said)
    if head in ("q", "half", "centre", "all") or not unsaid:
        return 0, 0
    if head in ("edge", "corner") and nums == [1]:
        return 1, 0
    return 2, unsaid


def _items(kind: str, region: Any, w: int, h: int, said: set[int]) -> tuple[list[str], int] | None:
    """The items for one gold directive and their worst rank; None when no form has its cells."""
    cells = frozenset(_region(region, w, h).cells)
    if isinstance(region, dict) and set(region) == {"cells"}:
        pts = sorted(cells)
        chunks = [pts[i:i + _CELLS_PER_ITEM] for i in range(0, len(pts), _CELLS_PER_ITEM)]
        items = [f"{kind} cells " + " ".join(f"{x} {y}" for x, y in ch) for ch in chunks]
        return items, max(_rank("cells " + " ".join(f"{x} {y}" for x, y in ch), said)[0] for ch in chunks)
    forms = [(*_rank(f, said), i, f) for i, f in enumerate(_forms(cells, w, h))]
    if isinstance(region, dict) and "except" in region:
        inner = frozenset(_region(region["except"], w, h).cells)
        forms += [(*_rank(f, said), -1, f"except {f}") for f in _forms(inner, w, h)]
    if not forms:
        return None
    rank, _, _, form = min(forms)
    return [f"{kind} {form}"], rank


def gold_answer(case: dict[str, Any]) -> GoldAnswer:
    """One case's answer; an :class:`InstructionError` says why it has none."""
    cid, text = str(case["id"]), str(case["text"])
    if case.get("refuse"):
        return GoldAnswer(cid, "none", False)
    w, h = case["size"]
    said = text_numbers(text)
    items, worst = (["only"] if case.get("only") else []), 0
    for d in case["expect"]:
        got = _items(d["kind"], d["region"], w, h, said)
        if got is None:
            raise InstructionError(f"no region-language form for {next(iter(d['region']))!r}")
        items += got[0]
        worst = max(worst, got[1])
    if len(items) > MAX_ITEMS:
        raise InstructionError(f"more than {MAX_ITEMS} items")
    return GoldAnswer(cid, " ; ".join(items) or "cover all", worst == 2)  # no directive: the whole field, normally


def round_trip(gold: Case, answer: str) -> bool:
    """True when ``answer``, read as the model's answer, scores exact on ``gold`` (the bench's scoring)."""
    try:
        spec = parse_with_reader(gold.text, gold.width, gold.height, lambda _t: answer)
    except InstructionError:
        spec = None
    return bool(score_case(gold, spec)["exact"])


def convert(path: str | Path) -> tuple[list[GoldAnswer], Counter[str]]:
    """A set's answers that round-trip, and its skipped cases counted by reason."""
    raw = yaml.safe_load(Path(path).read_text(encoding="utf-8"))["cases"]
    golds = {c.id: c for c in load_cases(path)}
    ok, skipped = [], Counter[str]()
    for case in raw:
        try:
            ans = gold_answer(case)
        except InstructionError as exc:
            skipped[str(exc)] += 1
            continue
        if round_trip(golds[str(case["id"])], ans.answer):
            ok.append(ans)
        else:
            skipped["the answer does not round-trip"] += 1
    return ok, skipped


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="written instruction sets -> reader training JSONL")
    ap.add_argument("--sets", nargs="+", required=True, help="set names under config/instructions/ (no .yaml)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--skip-needs-size", action="store_true", help="leave out answers with numbers the text does not say")
    a = ap.parse_args(argv)
    rows, total, sized = [], Counter[str](), 0
    for name in a.sets:
        path = SETS_DIR / f"{name}.yaml"
        texts = {c.id: c.text for c in load_cases(path)}
        ok, skipped = convert(path)
        total.update(skipped)
        sized += sum(g.needs_size for g in ok)
        for g in ok:
            if a.skip_needs_size and g.needs_size:
                continue
            rows.append({"id": f"{name}-{g.id}", "answer_format": "regions",
                         "messages": [*reader_messages(texts[g.id]), {"role": "assistant", "content": g.answer}]})
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    print(f"wrote {len(rows)} samples to {a.out}; {sized} need the field size; skipped {sum(total.values())}: "
          + ", ".join(f"{n} {k}" for k, n in total.most_common()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
