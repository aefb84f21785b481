#!/usr/bin/env python
"""Grounded's complete-coverage walks against the proved minimum (reference) of a committed
Table I run: excess length and DR difference per family and density.

    scripts/run.sh python bench/walk_quality.py [--budget-ms 8] [--episodes 50] [--python]

Reads the reference walks from bench/results/table1-seed0/results.json (no MILP rerun), so it
takes seconds; --python disables the C kernels (SKYPILOT_NATIVE=0) for a side-by-side.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default=str(ROOT / "bench/results/table1-seed0/results.json"))
    ap.add_argument("--budget-ms", type=float, default=None, help="search budget (default: the planner's own, 8 ms on 10 x 10)")
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--python", action="store_true", help="pure-Python search (SKYPILOT_NATIVE=0)")
    args = ap.parse_args(argv)
    if args.python:
        os.environ["SKYPILOT_NATIVE"] = "0"
    from skypilot import native
    from skypilot.bench.table1 import episode_map, run_one

    doc = json.loads(Path(args.results).read_text())
    seed, size = doc["config"]["seed"], tuple(doc["config"]["size"])
    params = {} if args.budget_ms is None else {"time_budget_s": args.budget_ms / 1000}
    print(f"grounded vs reference, seed {seed}, {args.episodes} episodes, budget {args.budget_ms or 'default'} ms, native {native.available()}")
    print(f"{'family':10} {'density':8} {'excess %':>9} {'max %':>7} {'=opt':>5} {'DR':>6} {'ref DR':>7} {'dDR pp':>7} {'p50 ms':>7}")
    worst = 0.0
    for family, by_d in doc["episodes"].items():
        for density, recs in by_d.items():
            ref = recs["reference"][: args.episodes]
            out = []
            for ep, r in enumerate(ref):
                grid, start = episode_map(family, density, ep, seed, size)
                out.append(run_one("grounded", params, grid, start))
            ex = np.array([o["path_length"] / r["lower_bound"] - 1 for o, r in zip(out, ref)])
            dr = np.array([o["dr"] for o in out])
            rdr = np.array([r["dr"] for r in ref])
            lat = np.array([o["latency_s"] for o in out])
            ddr = 100 * (dr.mean() - rdr.mean())
            worst = max(worst, ddr)
            print(f"{family:10} {density:8} {100 * ex.mean():9.2f} {100 * ex.max():7.2f} {int((ex <= 0).sum()):5d} {100 * dr.mean():6.2f} {100 * rdr.mean():7.2f} {ddr:+7.2f} {1000 * np.median(lat):7.2f}")
    print(f"worst DR difference: {worst:+.2f} pp (acceptance: within 1 pp)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
