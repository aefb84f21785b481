"""What walks with k = 0, 1, 2 revisited cells can cover at most, exactly, per Table I map, and
what that allows at DR <= the paper's DR, per mission and over the run's mean.

The ILP of ``skypilot.planners.hub_bound`` bounds it from above (a relaxation, proved tight only
on some maps); this script proves the exact optimum with the C branch and bound
(``skypilot.planners.long_walk``): k = 0 and k = 1 (every cell as the hub, hub visited up to 4
times: a cell with 4 neighbours visited once each cannot be passed through more often), and
k = 2 over every pair of hubs (``--kmax 2``). Then:

* per mission (every plan's own DR <= B): a walk with k revisited cells covering v cells has
  DR k / v, so each map's best is the most cells among its exact options with k / v <= B. When
  even a walk covering every free cell could not afford kmax + 1 revisited cells
  ((kmax + 1) / free > B: at the paper's DR on 10 x 10 maps, kmax = 1 on every density), the
  options searched are all there are and this is the proved per-mission optimum (where every
  map's options are proved);
* over the run's mean (mean DR <= B): the linear programme of ``hub_bounds`` over the exact
  per-map options (at most kmax revisited cells per map);
* the planner's own DR-budget search (``long_walk.budget_walks``, the benchmark's fixed
  effort) per k, and its per-mission plan
  (``grounded``, ``dr_budget`` = B, the benchmark's effort) against the per-mission optimum,
  map by map.

    skypilot bench revisit-front --family scattered --density dense --seeds 0 \\
        [--kmax 2] [--episodes 50] [--json out.json] [--reuse earlier.json] [--front NODES]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from typing import Any

from skypilot.bench import paper
from skypilot.bench.config import DEFAULT_NODES
from skypilot.bench.episode import episode_map, run_one
from skypilot.bench.mix_lp import mix_lp
from skypilot.planners import long_walk as lw
from skypilot.planners.grounded import GroundedPlanner, walk_need


def exact_front(grid: Any, start: tuple[int, int], kmax: int = 2, need: list[int] | None = None, pair_nodes: int = 20_000,
                effort: int = DEFAULT_NODES, known: dict[str, Any] | None = None) -> dict[str, Any]:
    """Per k = 0 .. kmax: the exact most cells covered (``exact``; ``proved`` where the search
    closed, or the walk covers every cell) and what the planner's search finds (``search``;
    ``need``: its DR-budget search, per k the fewest cells a walk must cover to fit).
    ``known``: this map's record of an earlier run, whose exact figures are reused."""
    cells = grid.free_cells()
    idx = {c: i for i, c in enumerate(cells)}
    adj = [[idx[(x + dx, y + dy)] for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0)) if (x + dx, y + dy) in idx] for x, y in cells]
    color = [(x + y) & 1 for x, y in cells]
    s, m = idx[start], len(cells)
    fixed = lw.long_walks(adj, color, s, kmax, 0.0, seed=1, copies=2, effort=lw.Effort.start(5.0, effort), need=need)  # the planner's search
    assert fixed is not None
    if known is not None and len(known["exact"]) > kmax:
        return {**{k: known[k] for k in ("free", "unproved_pairs")}, "cells": m, "exact": known["exact"][: kmax + 1],
                "proved": known["proved"][: kmax + 1], "search": [w.covered for w in fixed[: kmax + 1]]}
    exact = lw.long_walks(adj, color, s, 1, 60.0, seed=1, copies=3)  # k <= 1 proved with the time it needs
    assert fixed is not None and exact is not None
    covered = [exact[0].covered, exact[1].covered]
    proved = [exact[0].proved or covered[0] == m, exact[1].proved or covered[1] == m]
    unproved = 0
    if kmax >= 2:
        best2 = max(covered[1], fixed[2].covered)
        for a in range(m):
            for b in range(a + 1, m):
                g = lw.build_graph(adj, color, [a, b], 3)
                if lw.root_bound(g, s) <= best2:
                    continue
                r = lw.longest_path(g, s, lower=best2, first_limit=512, max_nodes=pair_nodes, time_s=5.0, seed=a * 131 + b)
                if r.path:
                    best2 = r.weight
                unproved += 0 if r.proved else 1
        covered.append(best2)
        proved.append(unproved == 0 or best2 == m)
    return {"free": grid.free_count, "cells": m, "exact": covered, "proved": proved, "unproved_pairs": unproved,
            "search": [w.covered for w in fixed[: kmax + 1]]}


def front_options(grid: Any, start: tuple[int, int], rec: dict[str, Any], nodes: int, seed: int) -> list[int]:
    """Per r = 0, 1, ...: the most cells of a walk found with at most r revisited cells, the
    exact k <= kmax figures merged with the trade-off front down from a covering walk
    (``long_walk.hub_front``, ``nodes`` kernel nodes): walks with more revisits, found, not proved."""
    cells = grid.free_cells()
    idx = {c: i for i, c in enumerate(cells)}
    adj = [[idx[(x + dx, y + dy)] for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0)) if (x + dx, y + dy) in idx] for x, y in cells]
    color = [(x + y) & 1 for x, y in cells]
    s = idx[start]
    plan = GroundedPlanner(seed=0).plan(grid, None, start)  # the covering walk
    walk = [s] + [idx[c] for c in plan.cells]
    front = lw.hub_front(adj, color, s, [walk], 0.0, seed=seed, effort=lw.Effort.start(60.0, nodes))
    best = dict(enumerate(rec["exact"]))
    for r, v, _w in front.walks():
        best[r] = max(best.get(r, 0), v)
    out: list[int] = []
    for r in range(max(best) + 1):
        out.append(max(best.get(r, 0), out[-1] if out else 0))
    return out


def per_mission_best(rec: dict[str, Any], limit: float, key: str = "exact") -> int:
    """Most cells a walk covers with its own DR (k / v) within ``limit``, among the options."""
    return max(v for k, v in enumerate(rec[key]) if k == 0 or k / v <= limit + 1e-12)


def per_mission_proved(rec: dict[str, Any], limit: float) -> bool:
    """Whether ``per_mission_best`` is the optimum over ALL walks: no walk can afford more
    revisited cells than were searched (k / v <= limit needs v >= k / limit, more cells than
    the map has), and every option that could fit is proved."""
    kfit = int(limit * rec["cells"] + 1e-9)  # the most revisited cells any walk here can afford
    return kfit < len(rec["exact"]) and all(rec["proved"][: kfit + 1])


def mean_cr_lp(per_map: list[dict[str, Any]], limit: float, key: str = "exact") -> float:
    """Highest mean CR at mean DR <= limit, each map mixing its k = 0 .. kmax options."""
    opts = [(i, v / r["free"], (k / v if k else 0.0)) for i, r in enumerate(per_map) for k, v in enumerate(r[key])]
    return mix_lp(opts, len(per_map), limit)[0]


def run(family: str, density: str, seed: int, episodes: int, kmax: int, planner: bool, log: Any = print,
        known: list[dict[str, Any]] | None = None, front_nodes: int = 0) -> dict[str, Any]:
    """The per-map fronts of one family, density and seed, and the summary figures (``known``:
    the per-map records of an earlier run of the same maps, whose exact figures are reused;
    ``front_nodes``: also the walks with more revisits, see ``front_options``)."""
    limit = paper.TABLE1[paper.SKYPILOT][density][2] / 100
    t0 = time.perf_counter()
    per_map = []
    for e in range(episodes):
        grid, start = episode_map(family, density, e, seed, (10, 10))
        # the planner's budget search: per mission at B (kmax 1), or with no threshold (kmax 2:
        # the shared budget's allowance varies from mission to mission)
        need = [walk_need(1, 0, k, limit) for k in range(2)] if kmax == 1 else [0] * (kmax + 1)
        rec = exact_front(grid, start, kmax, need, known=known[e] if known else None)
        rec["need"] = need
        rec["per_mission_best"] = per_mission_best(rec, limit)
        rec["per_mission_proved"] = per_mission_proved(rec, limit)
        if front_nodes:
            rec["front"] = front_options(grid, start, rec, front_nodes, e)
        if planner:  # the benchmark's per-mission row, this map
            r = run_one("grounded", {"dr_budget": limit, "search_nodes": DEFAULT_NODES}, grid, start)
            rec["planner_cr"], rec["planner_dr"] = r["cr"], r["dr"]
        per_map.append(rec)
    n = len(per_map)
    out: dict[str, Any] = {"family": family, "density": density, "seed": seed, "limit": limit, "kmax": kmax, "maps": per_map,
                           "seconds": time.perf_counter() - t0,
                           "exact_mean_cr": [statistics.fmean(r["exact"][k] / r["free"] for r in per_map) for k in range(kmax + 1)],
                           "search_mean_cr": [statistics.fmean(r["search"][k] / r["free"] for r in per_map) for k in range(kmax + 1)],
                           "proved_maps": [sum(1 for r in per_map if r["proved"][k]) for k in range(kmax + 1)],
                           "per_mission_optimum_cr": statistics.fmean(r["per_mission_best"] / r["free"] for r in per_map),
                           "per_mission_proved_maps": sum(1 for r in per_map if r["per_mission_proved"]),
                           "lp_exact": mean_cr_lp(per_map, limit), "lp_search": mean_cr_lp(per_map, limit, "search")}
    log(f"{family} {density} seed {seed}: {n} maps in {out['seconds']:.0f} s")
    for k in range(kmax + 1):
        # the budget search looks only for walks that fit: short only where the optimum fits
        fit = [r for r in per_map if r["exact"][k] >= r["need"][k]]
        short = sum(1 for r in fit if r["search"][k] < r["exact"][k])
        log(f"  k = {k}: exact mean CR {100 * out['exact_mean_cr'][k]:.2f} % (proved on {out['proved_maps'][k]} / {n} maps), "
            f"the planner's search {100 * out['search_mean_cr'][k]:.2f} %, short of the optimum on {short} of the {len(fit)} maps where it fits")
    log(f"  per mission (each plan's DR <= {100 * limit:.2f} %): optimum mean CR {100 * out['per_mission_optimum_cr']:.2f} % "
        f"(the optimum over all walks on {out['per_mission_proved_maps']} / {n} maps)")
    if planner:
        out["planner_mean_cr"] = statistics.fmean(r["planner_cr"] for r in per_map)
        out["planner_short_maps"] = [i for i, r in enumerate(per_map) if round(r["planner_cr"] * r["free"]) < r["per_mission_best"]]
        log(f"  the planner's per-mission plans: mean CR {100 * out['planner_mean_cr']:.2f} %, short of the optimum on maps "
            f"{out['planner_short_maps'] or 'none'}")
    log(f"  highest mean CR at mean DR <= {100 * limit:.2f} % with <= {kmax} revisited cells per map: {100 * out['lp_exact']:.2f} % "
        f"(the planner's walks: {100 * out['lp_search']:.2f} %)")
    if front_nodes:
        out["lp_front"] = mean_cr_lp(per_map, limit, "front")
        out["front_mean_cr"] = [statistics.fmean(r["front"][min(k, len(r["front"]) - 1)] / r["free"] for r in per_map) for k in range(8)]
        log(f"  with the walks of any revisit count found ({front_nodes:,} front nodes a map): {100 * out['lp_front']:.2f} %; "
            "mean CR with at most r = 0 .. 7 revisited cells: " + " / ".join(f"{100 * c:.2f}" for c in out["front_mean_cr"]))
    return out


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench revisit-front``: the fronts of each seed, printed and (``--json``) written."""
    from skypilot.errors import RefusedInputError

    try:
        seeds = [int(s) for s in args.seeds.split(",") if s.strip()]
    except ValueError:
        raise RefusedInputError(f"--seeds must be comma-separated integers, got {args.seeds[:40]!r}") from None
    if args.density not in paper.TABLE1[paper.SKYPILOT] or args.episodes < 1 or not seeds:
        raise RefusedInputError(f"unknown density {args.density[:40]!r}, or no episodes / seeds")
    for seed in seeds:
        known = None
        if args.reuse:
            with open(args.reuse.replace("{seed}", str(seed))) as fh:
                prev = json.load(fh)
            if (prev["family"], prev["density"], prev["seed"]) != (args.family, args.density, seed) or len(prev["maps"]) < args.episodes:
                raise RefusedInputError(f"--reuse {args.reuse}: holds other maps ({prev['family']} {prev['density']} seed {prev['seed']})")
            known = prev["maps"]
        out = run(args.family, args.density, seed, args.episodes, args.kmax, not args.no_planner, known=known, front_nodes=max(0, args.front))
        if args.json:
            with open(args.json.replace("{seed}", str(seed)), "w") as fh:
                json.dump({**out, **args.provenance}, fh, indent=1)
    return 0
