"""Grounded's complete-coverage walks against the proved minimum (reference) of a committed
Table I run: excess length and DR difference per family and density.

    skypilot bench walk-quality [--results bench/results/table1-seed0/results.json] [--episodes 50] [--python]

Reads the reference walks of a ``skypilot bench table1`` results.json (no MILP rerun), so it
takes seconds; --python disables the C kernels (SKYPILOT_NATIVE=0) for a side-by-side.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

import numpy as np

from skypilot import native
from skypilot.bench.episode import episode_map, run_one

RESULTS = "bench/results/table1-seed0/results.json"  # default --results, from the repository root


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench walk-quality``: one line per family and density, then the worst DR difference."""
    from skypilot.errors import RefusedInputError

    if args.python:
        os.environ["SKYPILOT_NATIVE"] = "0"
    path = Path(args.results)
    try:
        doc = json.loads(path.read_text())
        seed, size, episodes = doc["config"]["seed"], tuple(doc["config"]["size"]), doc["episodes"]
    except (OSError, json.JSONDecodeError, KeyError, TypeError) as exc:
        raise RefusedInputError(f"--results {path}: not a table1 results.json with per-episode records ({type(exc).__name__})") from None
    params = {} if args.budget_ms is None else {"time_budget_s": args.budget_ms / 1000}
    print(f"grounded vs reference, seed {seed}, {args.episodes} episodes, budget {args.budget_ms or 'default'} ms, native {native.available()}")
    print(f"{'family':10} {'density':8} {'excess %':>9} {'max %':>7} {'=opt':>5} {'DR':>6} {'ref DR':>7} {'dDR pp':>7} {'p50 ms':>7}")
    worst = 0.0
    for family, by_d in episodes.items():
        for density, recs in by_d.items():
            ref = recs.get("reference", [])[: args.episodes]
            if not ref:
                raise RefusedInputError(f"--results {path}: no reference walks for {family} {density} (run table1 with the reference)")
            out = []
            for ep, _r in enumerate(ref):
                grid, start = episode_map(family, density, ep, seed, size)
                out.append(run_one("grounded", params, grid, start))
            ex = np.array([o["path_length"] / r["lower_bound"] - 1 for o, r in zip(out, ref)])
            dr = np.array([o["dr"] for o in out])
            rdr = np.array([r["dr"] for r in ref])
            lat = np.array([o["latency_s"] for o in out])
            ddr = 100 * (dr.mean() - rdr.mean())
            worst = max(worst, ddr)
            print(f"{family:10} {density:8} {100 * ex.mean():9.2f} {100 * ex.max():7.2f} {int((ex <= 0).sum()):5d} {100 * dr.mean():6.2f} "
                  f"{100 * rdr.mean():7.2f} {ddr:+7.2f} {1000 * np.median(lat):7.2f}")
    print(f"worst DR difference: {worst:+.2f} pp (acceptance: within 1 pp)")
    return 0
