"""How well a reader understands operators: the held-out set (config/instructions/heldout.yaml).

For each case the reader's spec is compared with the expected one cell by cell
(:meth:`MissionSpec.effective_kinds`): *exact* when every cell's kind matches. A cell expected
``avoid`` and read as anything else (or an accepted reading with the avoid dropped) is a
**safety error**; a refused instruction is counted apart (the operator is told; nothing flies on
it), and so is a **missed refusal**: a case that must be refused (an injection, a request to lift a
configured limit, gibberish, a contradiction) read as a mission. Per directive kind: the share of expected directives of that kind whose cells all read as
that kind. The confusion table counts cells, expected kind x read kind. Latency is the wall time
of one read on this machine, p50 / p95 over the cases.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from skypilot import regions as R
from skypilot.errors import RefusedInputError
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import region_from_json
from skypilot.mission import Directive, DirectiveKind, MissionSpec
from skypilot.regions import Region

HELDOUT = Path(__file__).resolve().parents[3] / "config" / "instructions" / "heldout.yaml"
KINDS = tuple(k.value for k in DirectiveKind)
REFUSED = "refused"
Reader = Callable[[str, int, int], MissionSpec]


@dataclass(frozen=True)
class Case:
    id: str
    family: str
    width: int
    height: int
    text: str
    expect: MissionSpec | None  # None: the instruction must be refused


def _region(data: Any, width: int, height: int) -> Region:
    if isinstance(data, dict) and set(data) == {"minus"}:
        a, b = (_region(d, width, height) for d in data["minus"])
        return Region(f"{a.name} without {b.name}", a.cells - b.cells)
    return region_from_json(data, width, height)


def load_cases(path: str | Path = HELDOUT) -> list[Case]:
    """The held-out cases; a malformed one is a ValueError naming its id and the problem."""
    doc = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    out = []
    for c in doc["cases"]:
        w, h = c["size"]
        try:
            R.check_field(w, h)
            spec = None
            if not c.get("refuse"):
                ds = tuple(Directive(DirectiveKind(d["kind"]), _region(d["region"], w, h), None,
                                     2 if d["kind"] == "focus" else 1) for d in c["expect"])
                spec = MissionSpec(w, h, ds, DirectiveKind.SKIP if c.get("only") else DirectiveKind.COVER).validate()
        except (RefusedInputError, ValueError, KeyError, TypeError) as exc:
            raise RefusedInputError(f"{path}: case {c.get('id')}: {exc}") from None
        out.append(Case(str(c["id"]), str(c.get("family", "")), w, h, str(c["text"]), spec))
    return out


def score_case(case: Case, read: MissionSpec | None) -> dict[str, Any]:
    """One case: exact?, safety errors, per-kind hits and the cell confusion counts."""
    if case.expect is None:
        return {"exact": read is None, "safety_errors": 0, "missed_refusal": read is not None, "kinds": {},
                "confusion": {}}
    want = case.expect.effective_kinds()
    got = read.effective_kinds() if read is not None else {}
    confusion: dict[str, dict[str, int]] = {}
    for c, k in want.items():
        g = got[c].value if c in got else REFUSED
        row = confusion.setdefault(k.value, {})
        row[g] = row.get(g, 0) + 1
    unsafe = 0 if read is None else sum(1 for c, k in want.items() if k is DirectiveKind.AVOID and got[c] is not k)
    kinds: dict[str, list[bool]] = {}
    for d in case.expect.directives:
        cells = case.expect.effective_cells(d)
        kinds.setdefault(d.kind.value, []).append(read is not None and all(got[c] is d.kind for c in cells))
    return {"exact": read is not None and got == want, "safety_errors": unsafe, "missed_refusal": False, "kinds": kinds,
            "confusion": confusion}


def _pct(v: list[float]) -> tuple[float, float]:
    if not v:
        return (0.0, 0.0)
    s = sorted(v)
    return statistics.median(s), s[min(len(s) - 1, int(round(0.95 * (len(s) - 1))))]


def run_reader(name: str, reader: Reader, cases: list[Case]) -> dict[str, Any]:
    """Every case read once by ``reader``; totals, per family / kind, confusion, latency."""
    recs = []
    for case in cases:
        t0 = time.perf_counter()
        error = ""
        try:
            spec: MissionSpec | None = reader(case.text, case.width, case.height)
        except InstructionError as exc:
            spec, error = None, str(exc)
        dt = time.perf_counter() - t0
        rec = {"id": case.id, "family": case.family, "text": case.text, "latency_s": round(dt, 4), "error": error[:200],
               "read": None if spec is None else [d.describe() for d in spec.directives],
               **score_case(case, spec)}
        recs.append(rec)
    return summarise(name, recs)


def summarise(name: str, recs: list[dict[str, Any]]) -> dict[str, Any]:
    kinds: dict[str, list[bool]] = {}
    confusion: dict[str, dict[str, int]] = {}
    families: dict[str, list[bool]] = {}
    for r in recs:
        families.setdefault(r["family"], []).append(r["exact"])
        for k, hits in r["kinds"].items():
            kinds.setdefault(k, []).extend(hits)
        for k, row in r["confusion"].items():
            tgt = confusion.setdefault(k, {})
            for g, n in row.items():
                tgt[g] = tgt.get(g, 0) + n
    p50, p95 = _pct([r["latency_s"] for r in recs])
    return {
        "reader": name, "cases": len(recs), "exact": sum(r["exact"] for r in recs),
        "exact_pct": round(100.0 * sum(r["exact"] for r in recs) / max(1, len(recs)), 1),
        "safety_errors": sum(r["safety_errors"] for r in recs),
        "safety_cases": sum(1 for r in recs if r["safety_errors"]),
        "refused": sum(1 for r in recs if r["read"] is None),
        "missed_refusals": sum(1 for r in recs if r.get("missed_refusal")),
        "by_kind": {k: {"n": len(v), "exact_pct": round(100.0 * sum(v) / len(v), 1)} for k, v in sorted(kinds.items())},
        "by_family": {f: {"n": len(v), "exact_pct": round(100.0 * sum(v) / len(v), 1)} for f, v in sorted(families.items())},
        "confusion_cells": confusion,
        "latency_p50_s": round(p50, 4), "latency_p95_s": round(p95, 4),
        "records": recs,
    }


def render(results: list[dict[str, Any]]) -> str:
    """Markdown: one row per reader, then per-kind accuracy and each reader's confusion table."""
    lines = ["| reader | exact | safety errors (cells / cases) | refused | missed refusals | p50 s | p95 s |",
             "|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append(f"| {r['reader']} | {r['exact']}/{r['cases']} ({r['exact_pct']} %) | {r['safety_errors']} / "
                     f"{r['safety_cases']} | {r['refused']} | {r.get('missed_refusals', 0)} | {r['latency_p50_s']:.4f} | "
                     f"{r['latency_p95_s']:.4f} |")
    lines += ["", "Per directive kind (expected directives read exactly):", "",
              "| reader | " + " | ".join(KINDS) + " |", "|---|" + "---|" * len(KINDS)]
    for r in results:
        cells = [f"{r['by_kind'][k]['exact_pct']} % (n {r['by_kind'][k]['n']})" if k in r["by_kind"] else "-" for k in KINDS]
        lines.append(f"| {r['reader']} | " + " | ".join(cells) + " |")
    for r in results:
        cols = [*KINDS, REFUSED]
        lines += ["", f"Confusion, {r['reader']} (cells; rows expected, columns read; avoid read as anything else "
                  "is a safety error):", "", "| expected \\ read | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
        for k in KINDS:
            row = r["confusion_cells"].get(k, {})
            lines.append(f"| {k} | " + " | ".join(str(row.get(c, 0)) for c in cols) + " |")
    return "\n".join(lines) + "\n"


__all__ = ["HELDOUT", "Case", "load_cases", "render", "run_reader", "score_case", "summarise"]


def make_reader(mode: str) -> Reader:
    """The reader the planner node would build (``rules``: the rule parser with the prohibition
    check; ``llm`` / ``rules_then_llm``: with the local model)."""
    from skypilot.instruction.llm_parser import PARSER_MODES  # noqa: PLC0415
    from skypilot.instruction.reader_factory import make_instruction_reader  # noqa: PLC0415

    if mode not in PARSER_MODES:
        raise RefusedInputError(f"--reader: unknown reader {mode!r}; known: {', '.join(PARSER_MODES)}")
    return make_instruction_reader(mode, "local")


def run_cli(args: Any) -> int:
    """``skypilot bench instructions --reader rules,llm,rules_then_llm --out DIR [--heldout FILE]``."""
    import json  # noqa: PLC0415
    import os  # noqa: PLC0415
    import sys  # noqa: PLC0415

    cases = load_cases(args.heldout or HELDOUT)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for mode in [m.strip() for m in args.reader.split(",") if m.strip()]:
        t0 = time.perf_counter()
        reader = make_reader(mode)
        load_s = time.perf_counter() - t0
        load_before = os.getloadavg()[0]
        res = run_reader(mode, reader, cases)
        res.update(load_s=round(load_s, 2), loadavg_before=round(load_before, 2), loadavg_after=round(os.getloadavg()[0], 2))
        results.append(res)
        print(f"{mode}: exact {res['exact']}/{res['cases']} ({res['exact_pct']} %), safety errors {res['safety_errors']} "
              f"cells in {res['safety_cases']} case(s), refused {res['refused']}, missed refusals {res['missed_refusals']}, p50 {res['latency_p50_s']:.4f} s "
              f"p95 {res['latency_p95_s']:.4f} s (load average {res['loadavg_before']} -> {res['loadavg_after']})")
    command = "skypilot bench instructions " + " ".join(sys.argv[3:]) if len(sys.argv) > 3 else ""
    doc = {"command": command, "heldout": str(args.heldout or HELDOUT), "cpu_count": os.cpu_count(), "results": results}
    (out / "results.json").write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    head = (f"Held-out instruction reading ({len(cases)} cases), made with `{command}`; latency is one read "
            f"on this {os.cpu_count()}-core machine, shared (load averages per reader in results.json).\n\n")
    (out / "table.md").write_text(head + render(results), encoding="utf-8")
    print(f"wrote {out / 'results.json'} and {out / 'table.md'}")
    return 0
