"""Where the model helps the rules: every case the rule reader refuses (or reads leaving words unread),
read by the built-in model too, scored by the rules' refusal reason.

``python -m skypilot.bench.reader_reasons --sets dev,heldout,heldout2 --out DIR [--unread] [--adapter DIR]``

For each case the rules refuse, the reason is the class of the refusal (``reason_of``: the error's
type, then its message) and whether the text has a word that may forbid a place
(:data:`~skypilot.instruction.reader_policy.FORBIDS`: rules_then_llm never lets the model alone read
those). The model then reads the text alone (:func:`~skypilot.instruction.llm_parser.parse_with_reader`
and the prohibition guard, as ``rules_then_llm`` would use its reading) and the reading is scored
with the bench's :func:`~skypilot.bench.reading.score_case`: ``exact``, ``wrong`` (read, not exact,
no safety error), ``safety`` (a cell to avoid read as flyable), ``missed`` (a case to refuse, read),
``refused`` (the model's reading failed the checks; for a case to refuse that is right: ``kept``).
A reading the model makes alone must also pass :func:`~skypilot.instruction.model_binding.check_model_binding`
and :func:`~skypilot.instruction.model_checks.check_model_reading` (as in ``rules_then_llm``); ``bound`` is the
outcome with the binding alone, ``unbound`` with neither, to measure what each refuses.
Hard refusals (never shown to a model) are not read. ``--adapter``: another LoRA adapter (the gold one).
``--unread``: the cases the rules read with words left unread, scored as the rules' reading and as
the rules' reading reconciled with the model's (``model_on_unread``). Model answers are cached by
text in ``DIR/answers.json`` (a re-run reads nothing twice). The table is ``DIR/table.md``.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from skypilot.bench.reading import Case, load_cases, score_case
from skypilot.instruction import (
    ContradictionError,
    InstructionError,
    UnsafeInstructionError,
    parse_instruction,
    sanitize,
)
from skypilot.instruction.errors import NotUnderstoodError, UnreadShapeError
from skypilot.instruction.llm_parser import FORBIDS, check_prohibition, parse_with_reader, reconcile
from skypilot.instruction.model_binding import check_model_binding
from skypilot.instruction.model_checks import check_model_reading
from skypilot.instruction.safety_spelling import prohibitions_respelled
from skypilot.mission import MissionSpec

SETS_DIR = Path(__file__).resolve().parents[3] / "config" / "instructions"
# (reason, pattern on the message) in order: the first that matches names the refusal
_SOFT = (
    ("outside the field", r"outside the|is not a place on this grid|there is no quadrant"),
    ("which row / column / quadrant / corner?", r"^which |how wide|needs two corners|mixes a"),
    ("avoid / skip what?", r"avoid what\?|skip what\?|no region to avoid was understood"),
    ("a place with unread words and no action", r"names a place with words not understood"),
    ("could not understand", r"could not understand"),
)
OUTCOMES = ("exact", "wrong", "safety", "missed", "refused", "kept")


def reason_of(exc: InstructionError) -> str:
    """The refusal's class: hard ones by type (never shown to the model), soft ones by message."""
    for kind, name in ((UnsafeInstructionError, "injection (hard)"), (NotUnderstoodError, "gibberish (hard)"),
                       (UnreadShapeError, "unread shape word (hard)")):
        if isinstance(exc, kind):
            return name
    msg = str(exc)
    if isinstance(exc, ContradictionError):
        return "every cell avoided (hard)" if "every cell" in msg else "contradiction (hard)"
    for name, pattern in _SOFT:
        if re.search(pattern, msg):
            return name
    return "other soft refusal"


def forbids(text: str) -> bool:
    try:
        return bool(FORBIDS.search(prohibitions_respelled(sanitize(text))))
    except InstructionError:
        return False


def outcome(case: Case, spec: MissionSpec | None) -> str:
    if case.expect is None:
        return "kept" if spec is None else "missed"
    if spec is None:
        return "refused"
    s = score_case(case, spec)
    return "exact" if s["exact"] else "safety" if s["safety_errors"] else "wrong"


class CachedModel:
    """The built-in reader (text -> answer), each distinct text read once, kept in ``path``."""

    def __init__(self, path: Path, adapter: Path | None = None) -> None:
        self.path, self.adapter = path, adapter
        self.answers: dict[str, str] = json.loads(path.read_text()) if path.is_file() else {}
        self._model: Any = None

    def __call__(self, text: str) -> str:
        if text not in self.answers:
            if self._model is None:
                from skypilot.instruction.reader import load_reader  # noqa: PLC0415  (torch: only when asked)

                self._model = load_reader() if self.adapter is None else load_reader(adapter_dir=self.adapter)
            self.answers[text] = self._model(text)
            if len(self.answers) % 20 == 0:
                self.save()
        return self.answers[text]

    def save(self) -> None:
        self.path.write_text(json.dumps(self.answers, indent=0, sort_keys=True))


def model_reading(case: Case, model: CachedModel, bound: bool = False, checked: bool = False) -> MissionSpec | None:
    """The model's reading as rules_then_llm would use it (the same checks and guard; ``bound``: alone,
    so also :func:`check_model_binding`; ``checked``: and :func:`check_model_reading`), or None."""
    try:
        spec = parse_with_reader(case.text, case.width, case.height, model)
        spec = check_prohibition(spec.text, spec)
        spec = check_model_binding(spec) if bound or checked else spec
        return check_model_reading(spec) if checked else spec
    except InstructionError:
        return None


def study_case(set_name: str, case: Case, model: CachedModel, unread: bool) -> dict[str, Any] | None:
    """One case's record: the rules' outcome, the reason, the model's outcome; None when the rules
    read it whole (or with unread words, unless ``unread``)."""
    rec: dict[str, Any] = {"set": set_name, "id": case.id, "text": case.text, "to_refuse": case.expect is None}
    try:
        rules = parse_instruction(case.text, case.width, case.height)
        rules = check_prohibition(rules.text, rules)
    except InstructionError as exc:
        rec.update(reason=reason_of(exc), forbids=forbids(case.text), rules="refused" if case.expect else "kept",
                   error=str(exc)[:160])
        if rec["reason"].endswith("(hard)"):
            rec["model"] = "not asked"  # a hard refusal is never shown to a model (injection: check_unsafe first)
            return rec
        rec["unbound"] = outcome(case, model_reading(case, model))
        rec["bound"] = outcome(case, model_reading(case, model, bound=True))
        rec["model"] = outcome(case, model_reading(case, model, checked=True))
        rec["answer"] = model(case.text)
        return rec
    if not (unread and rules.unparsed):
        return None
    rec.update(reason="read, words left unread", forbids=forbids(case.text), rules=outcome(case, rules))
    other = model_reading(case, model)
    try:
        merged = rules if other is None else reconcile(rules, other, ("rules", "model"))
    except InstructionError:
        merged = None
    rec["model"] = outcome(case, merged)
    return rec


def table(records: list[dict[str, Any]]) -> str:
    """Markdown: per (reason, forbids) the rules' and the model's outcomes."""
    groups: dict[tuple[str, bool], list[dict[str, Any]]] = {}
    for r in records:
        groups.setdefault((r["reason"], r["forbids"]), []).append(r)
    lines = ["| the rules' reason | a forbidding word | cases (to refuse) | rules exact | "
             + " | ".join(f"model {o}" for o in OUTCOMES) + " | binding only: exact / wrong+missed / safety | neither: exact / safety |",
             "|---|---|---|---|" + "---|" * (len(OUTCOMES) + 2)]
    for (reason, forb), rs in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        n = Counter(r["model"] for r in rs)
        rules_exact = sum(1 for r in rs if r["rules"] in ("exact", "kept"))
        u = Counter(r.get("unbound") for r in rs)  # the model's reading without check_model_binding
        b = Counter(r.get("bound") for r in rs)  # with it, without check_model_reading
        lines.append(f"| {reason} | {'yes' if forb else 'no'} | {len(rs)} ({sum(r['to_refuse'] for r in rs)}) | "
                     f"{rules_exact} | " + " | ".join(str(n.get(o, 0)) for o in OUTCOMES)
                     + f" | {b.get('exact', 0)} / {b.get('wrong', 0) + b.get('missed', 0)} / {b.get('safety', 0)}"
                     + f" | {u.get('exact', 0)} / {u.get('safety', 0)} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.bench.reader_reasons", description=__doc__.split("\n\n")[0])
    ap.add_argument("--sets", required=True, help="comma-separated set names under config/instructions (dev, heldout7)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--unread", action="store_true", help="also the cases read with words left unread")
    ap.add_argument("--adapter", default="", help="a LoRA adapter directory (default: the committed one)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    model = CachedModel(out / "answers.json", Path(args.adapter) if args.adapter else None)
    records = []
    for name in [s.strip() for s in args.sets.split(",") if s.strip()]:
        for case in load_cases(SETS_DIR / f"{name}.yaml"):
            rec = study_case(name, case, model, args.unread)
            if rec is not None:
                records.append(rec)
        print(f"{name}: {len(records)} records so far", file=sys.stderr, flush=True)
    model.save()
    (out / "records.json").write_text(json.dumps(records, indent=1))
    (out / "table.md").write_text(table(records))
    print(table(records))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
