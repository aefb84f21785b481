"""What walks with k = 0, 1, 2 revisited cells can cover at most, exactly, per Table I map.

The ILP of ``skypilot.planners.hub_bound`` bounds it from above (a relaxation, proved tight only
on some maps); this script proves the exact optimum with the C branch and bound
(``skypilot.planners.long_walk``): k = 0 and k = 1 (every cell as the hub, hub visited up to 4
times: a cell with 4 neighbours visited once each cannot be passed through more often), and
k = 2 over every pair of hubs. Then the linear programme of ``hub_bounds`` over these exact
per-map options gives the highest mean CR any planner reaches at mean DR <= B with at most 2
revisited cells per map, and the planner's own search (fixed effort) is compared with the
optimum per k: where it leaves coverage on the table.

    scripts/run.sh python bench/revisit_front.py --family scattered --density dense --seed 0 \\
        [--episodes 50] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from typing import Any

import numpy as np
from scipy.optimize import linprog

from skypilot.bench import paper
from skypilot.bench.table1 import episode_map
from skypilot.planners import long_walk as lw


def exact_front(grid: Any, start: tuple[int, int], pair_nodes: int = 20_000, effort: int = 40_000) -> dict[str, Any]:
    cells = grid.free_cells()
    idx = {c: i for i, c in enumerate(cells)}
    adj = [[idx[(x + dx, y + dy)] for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0)) if (x + dx, y + dy) in idx] for x, y in cells]
    color = [(x + y) & 1 for x, y in cells]
    s, m = idx[start], len(cells)
    fixed = lw.long_walks(adj, color, s, 2, 0.0, seed=1, copies=2, effort=lw.Effort.start(5.0, effort))  # the planner's search
    exact = lw.long_walks(adj, color, s, 1, 60.0, seed=1, copies=3)  # k <= 1 proved with the time it needs
    assert fixed is not None and exact is not None
    best2, unproved = max(exact[1].covered, fixed[2].covered), 0
    for a in range(m):
        for b in range(a + 1, m):
            g = lw.build_graph(adj, color, [a, b], 3)
            if lw.root_bound(g, s) <= best2:
                continue
            r = lw.longest_path(g, s, lower=best2, first_limit=512, max_nodes=pair_nodes, time_s=5.0, seed=a * 131 + b)
            if r.path:
                best2 = r.weight
            unproved += 0 if r.proved else 1
    return {"free": m, "exact": [exact[0].covered, exact[1].covered, best2], "proved": [exact[0].proved, exact[1].proved, unproved == 0],
            "unproved_pairs": unproved, "search": [w.covered for w in fixed]}


def mean_cr_lp(per_map: list[dict[str, Any]], limit: float, key: str = "exact") -> float:
    """Highest mean CR at mean DR <= limit, each map mixing its k = 0, 1, 2 options."""
    opts = [(i, v / r["free"], (k / v if k else 0.0)) for i, r in enumerate(per_map) for k, v in enumerate(r[key])]
    n = len(per_map)
    a_eq = np.zeros((n, len(opts)))
    for j, o in enumerate(opts):
        a_eq[o[0], j] = 1.0
    lp = linprog(-np.array([o[1] for o in opts]) / n, A_ub=np.array([[o[2] / n for o in opts]]), b_ub=[limit], A_eq=a_eq, b_eq=np.ones(n),
                 bounds=(0, None), method="highs")
    return float(-lp.fun)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--family", default="scattered")
    ap.add_argument("--density", default="dense")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--json", help="write the per-map results here")
    args = ap.parse_args(argv)
    limit = paper.TABLE1[paper.SKYPILOT][args.density][2] / 100
    t0 = time.perf_counter()
    per_map = []
    for e in range(args.episodes):
        grid, start = episode_map(args.family, args.density, e, args.seed, (10, 10))
        per_map.append(exact_front(grid, start))
    print(f"{args.family} {args.density} seed {args.seed}: {args.episodes} maps in {time.perf_counter() - t0:.0f} s")
    for k in range(3):
        ex = statistics.fmean(r["exact"][k] / r["free"] for r in per_map)
        se = statistics.fmean(r["search"][k] / r["free"] for r in per_map)
        proved = sum(1 for r in per_map if r["proved"][k])
        print(f"  k = {k}: exact mean CR {100 * ex:.2f} % (proved on {proved} / {len(per_map)} maps), the planner's search {100 * se:.2f} %, "
              f"short of the optimum on {sum(1 for r in per_map if r['search'][k] < r['exact'][k])} maps")
    print(f"  highest mean CR at mean DR <= {100 * limit:.2f} % with <= 2 revisited cells per map: {100 * mean_cr_lp(per_map, limit):.2f} % "
          f"(the planner's walks: {100 * mean_cr_lp(per_map, limit, 'search'):.2f} %)")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"family": args.family, "density": args.density, "seed": args.seed, "limit": limit, "maps": per_map,
                       "lp_exact": mean_cr_lp(per_map, limit), "lp_search": mean_cr_lp(per_map, limit, "search")}, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
