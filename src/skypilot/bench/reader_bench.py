"""``skypilot bench instructions`` with a chosen reader adapter (the bench itself uses the committed
one): ``python -m skypilot.bench.reader_bench --adapter DIR --heldout FILE --reader rules,llm
--out DIR [--sample N]``. The same cases, scoring and files (results.json, table.md) as
:mod:`skypilot.bench.reading`; ``--sample N`` reads a fixed (seed 0) sample of N cases with the model
alone (``llm``), the rest of the readers read every case."""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import time
from pathlib import Path

from skypilot.bench.reading import load_cases, make_reader, render, run_reader
from skypilot.instruction.reader import ADAPTER_DIR
from skypilot.instruction.reader_factory import make_instruction_reader


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--adapter", default=str(ADAPTER_DIR), help="peft adapter directory (default: the committed one)")
    ap.add_argument("--heldout", required=True)
    ap.add_argument("--reader", default="rules,rules_then_llm,llm")
    ap.add_argument("--out", required=True)
    ap.add_argument("--sample", type=int, default=0, help="llm only: read a fixed sample of this many cases")
    a = ap.parse_args(argv)
    cases = load_cases(a.heldout)
    results = []
    for mode in [m.strip() for m in a.reader.split(",") if m.strip()]:
        chosen = cases
        if mode == "llm" and 0 < a.sample < len(cases):
            chosen = [cases[i] for i in sorted(random.Random(0).sample(range(len(cases)), a.sample))]
        t0 = time.perf_counter()
        reader = make_reader("rules") if mode == "rules" else make_instruction_reader(mode, "local", adapter_dir=a.adapter)
        load_s, before = time.perf_counter() - t0, os.getloadavg()[0]
        res = run_reader(mode, reader, chosen)
        res.update(load_s=round(load_s, 2), loadavg_before=round(before, 2), loadavg_after=round(os.getloadavg()[0], 2),
                   adapter=a.adapter)
        results.append(res)
        print(f"{mode}: exact {res['exact']}/{res['cases']} ({res['exact_pct']} %), safety errors {res['safety_errors']} "
              f"cells in {res['safety_cases']} case(s), refused {res['refused']}, missed refusals {res['missed_refusals']}, "
              f"p50 {res['latency_p50_s']:.4f} s p95 {res['latency_p95_s']:.4f} s (load {before:.1f})", flush=True)
    command = "python -m skypilot.bench.reader_bench " + " ".join(sys.argv[1:] if argv is None else argv)
    doc = {"command": command, "heldout": a.heldout, "adapter": a.adapter, "cpu_count": os.cpu_count(), "results": results}
    head = (f"Held-out instruction reading ({len(cases)} cases; llm alone on a fixed sample of {a.sample} where set), "
            f"adapter `{a.adapter}`, made with `{command}` on this shared {os.cpu_count()}-core machine.\n\n")
    Path(a.out).mkdir(parents=True, exist_ok=True)
    for name, text in (("results.json", json.dumps(doc, indent=1) + "\n"), ("table.md", head + render(results))):
        (Path(a.out) / name).write_text(text, encoding="utf-8")
    print(f"wrote results.json and table.md in {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
