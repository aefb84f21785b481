"""The DR budget over whole receding-horizon missions: plan, fly one cell, replan, until the
plan is empty; the flown mission's DR against the budget and its CR against the first plan's.

    skypilot bench dr-budget-rh [--episodes 10] [--seed 0] [--planner grounded|mission]

Same maps and starts as ``skypilot bench table1``, budget = the paper's DR per density, the
bench's fixed search effort (40,000 kernel nodes per plan, ``--search-nodes``).
"""

from __future__ import annotations

import argparse
import statistics

from skypilot.bench import paper
from skypilot.bench.episode import episode_map
from skypilot.coverage import evaluate_trajectory, validate_plan
from skypilot.planners import make_planner, run_receding_horizon

NODES = 40_000


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench dr-budget-rh``: one line per family and density; exit 1 if a flown DR exceeds its budget."""
    nodes = args.search_nodes
    params = {"search_nodes": nodes} if args.planner == "grounded" else {"grounded_params": {"search_nodes": nodes}}
    worst_excess = -1.0
    for family in args.families:
        for density in args.densities:
            budget = paper.TABLE1[paper.SKYPILOT][density][2] / 100
            rows = []
            for e in range(args.episodes):
                grid, start = episode_map(family, density, e, args.seed, (10, 10))
                first = make_planner(args.planner, dr_budget=budget, **params).plan(grid, None, start)
                one = evaluate_trajectory(grid, [start, *first.cells])
                traj = run_receding_horizon(make_planner(args.planner, dr_budget=budget, **params), grid, start, horizon=1)
                m = evaluate_trajectory(grid, traj)
                assert not validate_plan(grid, start, traj[1:]), (family, density, e)
                rows.append((m.coverage_rate, m.duplicate_rate, one.coverage_rate, len(traj) - 1))
                worst_excess = max(worst_excess, m.duplicate_rate - budget)
            print(f"{family:9s} {density:6s} budget {100 * budget:.2f} %: flown CR {100 * statistics.fmean(r[0] for r in rows):6.2f} "
                  f"DR {100 * statistics.fmean(r[1] for r in rows):5.2f} (max {100 * max(r[1] for r in rows):.2f}), first plan's CR "
                  f"{100 * statistics.fmean(r[2] for r in rows):6.2f}, flown below it on {sum(1 for r in rows if r[0] < r[2] - 1e-12)} of {len(rows)}, "
                  f"{statistics.fmean(r[3] for r in rows):.0f} replans a mission", flush=True)
    print(f"largest flown DR minus budget: {100 * worst_excess:+.2f} pp ({'within' if worst_excess <= 1e-12 else 'OVER'} the budget on every mission)")
    return 0 if worst_excess <= 1e-12 else 1

