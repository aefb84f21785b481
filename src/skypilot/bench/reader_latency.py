"""The default reader's latency, as an operator meets it: construct, the first model read (the load), every case
of some sets, and the model alone on one-sentence instructions (the worst case: every text sent to it).

``python -m skypilot.bench.reader_latency --sets heldout21,heldout22 [--alone 60] [--out FILE]``

Run it in a fresh process (the first model read includes torch's import and the weights' load, cached per
process after). Each figure is one read on this machine, with the load average beside it: on the shared CPU
the model's reads slow with the share left to its one thread, the rules' stay at milliseconds
(docs/instruction_reader.md, session 21 (M1)).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path
from typing import Any

from skypilot.bench.reading import load_cases
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.instruction.safety_text import sentences, tokens

SETS_DIR = Path(__file__).resolve().parents[3] / "config" / "instructions"
SOFT = "Search the middle rows carefully."  # the rules ask "which row?": the model reads it


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def percentiles(values: list[float]) -> dict[str, float]:
    """p50 / p95 / max of ``values`` in seconds (empty: {})."""
    if not values:
        return {}
    s = sorted(values)
    return {"p50": round(statistics.median(s), 3), "p95": round(s[min(len(s) - 1, round(0.95 * (len(s) - 1)))], 3),
            "max": round(s[-1], 3)}


def _timed(reader: InstructionReader, text: str, width: int, height: int) -> float:
    t0 = time.perf_counter()
    try:
        reader(text, width, height)
    except InstructionError:
        pass  # a refusal is a read too: the operator waits for it the same
    return time.perf_counter() - t0


def measure(set_names: list[str], alone: int) -> dict[str, Any]:
    """Every figure of the module docstring, with the per-case records."""
    from skypilot.instruction.reader_factory import make_instruction_reader  # noqa: PLC0415

    t0 = time.perf_counter()
    reader = make_instruction_reader()  # the default: rules_then_llm, the built-in model loaded at its first read
    out: dict[str, Any] = {"construct_s": round(time.perf_counter() - t0, 3), "load_start": _load()}
    out["first_model_read_s"] = round(_timed(reader, SOFT, 10, 10), 2)
    out["load_after_first"] = _load()
    out["next_model_read_s"] = round(_timed(reader, SOFT, 10, 10), 3)
    cases = [c for name in set_names for c in load_cases(SETS_DIR / f"{name}.yaml")]
    recs: list[dict[str, Any]] = []
    for c in cases:
        calls = reader.llm_calls
        dt = _timed(reader, c.text, c.width, c.height)
        recs.append({"id": c.id, "s": round(dt, 4), "model": reader.llm_calls > calls,
                     "one_sentence": len(sentences(tokens(c.text))) == 1, "load": _load()})
    out["every_case"] = {"n": len(recs), **percentiles([r["s"] for r in recs])}
    out["one_sentence"] = {"n": sum(r["one_sentence"] for r in recs),
                           **percentiles([r["s"] for r in recs if r["one_sentence"]])}
    out["model_reads"] = {"n": sum(r["model"] for r in recs), **percentiles([r["s"] for r in recs if r["model"]])}
    out["load_during"] = [min((r["load"] for r in recs), default=0.0), max((r["load"] for r in recs), default=0.0)]
    model_alone = InstructionReader("llm", local=reader.local)
    ones = [c for c in cases if len(sentences(tokens(c.text))) == 1][:alone]
    out["model_alone_one_sentence"] = {"n": len(ones), **percentiles([_timed(model_alone, c.text, c.width, c.height)
                                                                      for c in ones])}
    out["load_end"] = _load()
    out["records"] = recs
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.bench.reader_latency", description=__doc__.split("\n\n")[0])
    ap.add_argument("--sets", required=True, help="comma-separated set names under config/instructions")
    ap.add_argument("--alone", type=int, default=60, help="one-sentence instructions read by the model alone")
    ap.add_argument("--out", default="", help="write the figures and records as JSON here")
    args = ap.parse_args(argv)
    res = measure([s.strip() for s in args.sets.split(",") if s.strip()], args.alone)
    if args.out:
        Path(args.out).write_text(json.dumps(res, indent=1) + "\n")
    print(json.dumps({k: v for k, v in res.items() if k != "records"}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
