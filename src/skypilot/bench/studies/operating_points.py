"""CR / DR of the grounded planner per family and density for a list of c2 values.

Tuning aid for config/bench/table1.yaml's operating points: choose c2 on a tuning seed (1000),
then confirm on the reported seed (0). Same maps, starts and scoring as ``skypilot bench
table1`` (one-shot plan from a random free start, scored with ``evaluate_trajectory``).

    skypilot bench operating-points --seed 1000 --episodes 50 \\
        --cells blocks/dense scattered/medium --c2 1 1.2 1.5 [--json out.json]

Prints, per cell and c2, mean CR / DR (%), whether it beats the paper's Skypilot row (CR above
and DR below), the share of invalid plans and the mean / max latency.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from typing import Any

from skypilot.bench import paper
from skypilot.bench.episode import episode_map
from skypilot.coverage import evaluate_trajectory, validate_plan
from skypilot.grid import DENSITIES, FAMILIES
from skypilot.planners import make_planner
from skypilot.planners.closure import clear_cache


def run_cell(family: str, density: str, c2: float, seed: int, episodes: int, size: tuple[int, int], params: dict[str, Any]) -> dict[str, Any]:
    recs: list[dict[str, Any]] = []
    for e in range(episodes):
        grid, start = episode_map(family, density, e, seed, size)
        clear_cache()  # cold plans, as the bench times them
        planner = make_planner("grounded", c1=1.0, c2=c2, **params)
        t0 = time.perf_counter()
        plan = planner.plan(grid, None, start)
        wall = time.perf_counter() - t0
        m = evaluate_trajectory(grid, [start, *plan.cells])
        recs.append({"episode": e, "cr": m.coverage_rate, "dr": m.duplicate_rate, "latency_s": wall, "valid": not validate_plan(grid, start, plan.cells),
                     "free": grid.free_count, "explanation": plan.explanation})
    p = paper.TABLE1[paper.SKYPILOT][density]
    cr = 100 * statistics.fmean(r["cr"] for r in recs)
    dr = 100 * statistics.fmean(r["dr"] for r in recs)
    return {
        "family": family, "density": density, "c2": c2, "seed": seed, "episodes": episodes,
        "cr": cr, "dr": dr, "paper_cr": p[0], "paper_dr": p[2], "beats_paper": cr > p[0] and dr < p[2],
        "invalid": sum(1 for r in recs if not r["valid"]),
        "latency_mean_s": statistics.fmean(r["latency_s"] for r in recs), "latency_max_s": max(r["latency_s"] for r in recs),
        "episodes_detail": recs,
    }


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench operating-points``: one line per cell and c2; ``--json`` every record."""
    from skypilot.errors import RefusedInputError

    params: dict[str, Any] = {}
    for kv in args.param:
        k, eq, v = kv.partition("=")
        try:
            params[k] = json.loads(v)
        except json.JSONDecodeError:
            eq = ""
        if not eq or not k:
            raise RefusedInputError(f"--param {kv[:60]!r}: expected NAME=JSON, e.g. long_walk_budget_s=0.2")
    cells = []
    for cell in args.cells:
        family, _, density = cell.partition("/")
        if family not in FAMILIES or density not in DENSITIES:
            raise RefusedInputError(f"--cells {cell[:40]!r}: expected FAMILY/DENSITY of {', '.join(FAMILIES)} / {', '.join(DENSITIES)}")
        cells.append((family, density))
    out = []
    for family, density in cells:
        for c2 in args.c2:
            r = run_cell(family, density, c2, args.seed, args.episodes, tuple(args.size), params)
            out.append(r)
            mark = "BEATS" if r["beats_paper"] else "     "
            print(f"{family:9s} {density:6s} c2={c2:<5g} CR {r['cr']:6.2f}  DR {r['dr']:5.2f}  {mark} paper {r['paper_cr']:.2f} / {r['paper_dr']:.2f}"
                  f"  invalid {r['invalid']}  latency {1000 * r['latency_mean_s']:.0f} ms (max {1000 * r['latency_max_s']:.0f})", flush=True)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({**args.provenance, "records": out}, fh)
    return 0
