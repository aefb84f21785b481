"""The ILP upper bound on Table I's mean CR at the paper's DR (:func:`hub_bounds`): per episode
map the cells a walk covers with at most k revisited cells, mixed over the maps by a linear
programme (:func:`bound_lp`).
"""

from __future__ import annotations

import json
import statistics
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bench import paper
from skypilot.bench.config import REPO, Table1Config
from skypilot.bench.episode import episode_map
from skypilot.planners.closure import closure_for
from skypilot.planners.hub_bound import max_cover_with_hubs


def hub_bounds(cfg: Table1Config, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Upper bound on the CR any walk reaches at the paper's DR, per family and density.

    Per episode map (the same maps the planners fly), ``max_cover_with_hubs`` bounds the cells a
    walk from the episode's start covers with at most k = 0, 1, .., K distinct revisited cells
    (exact ILP, or its dual bound at the time limit). A walk with exactly k >= 1 revisited cells
    has CR <= B_k / free and DR = k / visited >= k / B_k; with more than K, CR <= 1 and
    DR >= (K + 1) / free. The best mean CR at mean DR <= the paper's DR is then at most the
    optimum of the linear programme that mixes these per-map options (each map picks a convex
    combination; mean DR <= paper DR): an upper bound for every planner on these maps."""
    hb = cfg.hub_bound
    kmax = int(hb.get("max_hubs", 2))
    tl = float(hb.get("time_limit_s", 10.0))
    strict = bool(hb.get("strict_start", True))  # False: the looser relaxation (see max_cover_with_hubs)
    cells = [tuple(c) for c in hb.get("cells", [[f, d] for f in cfg.families for d in cfg.densities])]
    cache_path = Path(hb["cache"]) if hb.get("cache") else None
    if cache_path is not None and not cache_path.is_absolute():
        cache_path = REPO / cache_path
    cache: dict[str, Any] = json.loads(cache_path.read_text()) if cache_path is not None and cache_path.exists() else {}
    out: dict[str, Any] = {}
    for f, d in cells:
        if f not in cfg.families or d not in cfg.densities:
            continue
        per_map = []
        for e in range(cfg.episodes):
            grid, start = episode_map(f, d, e, cfg.seed, cfg.size)
            key = f"{f}/{d}/{e}/seed{cfg.seed}/{cfg.size[0]}x{cfg.size[1]}/k{kmax}" + ("" if strict else "/loose")
            if key not in cache:
                cl = closure_for(grid)
                rs = [max_cover_with_hubs(cl, cl.index[start], k, tl, strict_start=strict) for k in range(kmax + 1)]
                cache[key] = {"free": grid.free_count, "time_limit_s": tl, "bounds": [r.bound for r in rs], "proved": [r.optimal for r in rs], "seconds": [r.seconds for r in rs]}
                if cache_path is not None:
                    cache_path.parent.mkdir(parents=True, exist_ok=True)
                    cache_path.write_text(json.dumps(cache))
            per_map.append(cache[key])
        out.setdefault(f, {})[d] = h = {**bound_lp(per_map, d, kmax), "strict_start": strict}
        p = paper.TABLE1[paper.SKYPILOT][d]
        best_cr = h["max_cr_at_paper_dr"]
        log(f"  hub bound {f} {d}: max CR at DR <= {p[2]:.2f} %: {100 * best_cr:.2f} % (paper {p[0]:.2f} %)")
    return out


def bound_lp(per_map: list[dict[str, Any]], density: str, kmax: int) -> dict[str, Any]:
    """The mean-CR bound at the paper's DR from per-map hub bounds (see ``hub_bounds``)."""
    from scipy.optimize import linprog

    p = paper.TABLE1[paper.SKYPILOT][density]
    limit = p[2] / 100
    # LP over per-map option weights: maximise mean CR subject to mean DR <= the paper's DR
    opts = []  # (map, cr, dr)
    for i, r in enumerate(per_map):
        n = r["free"]
        for k, b in enumerate(r["bounds"]):
            opts.append((i, b / n, k / b if k else 0.0))
        opts.append((i, 1.0, (kmax + 1) / n))
    N = len(per_map)
    cvec = -np.array([o[1] for o in opts]) / N
    A_ub = np.array([[o[2] / N for o in opts]])
    A_eq = np.zeros((N, len(opts)))
    for j, o in enumerate(opts):
        A_eq[o[0], j] = 1.0
    lp = linprog(cvec, A_ub=A_ub, b_ub=[limit], A_eq=A_eq, b_eq=np.ones(N), bounds=(0, None), method="highs")
    best_cr = float(-lp.fun) if lp.status == 0 else float("nan")
    return {
        "episodes": N,
        "max_hubs": kmax,
        "time_limit_s": max(float(r.get("time_limit_s", 0.0)) for r in per_map),
        "mean_bound_cr": [statistics.fmean(r["bounds"][k] / r["free"] for r in per_map) for k in range(kmax + 1)],
        "proved": [sum(1 for r in per_map if r["proved"][k]) for k in range(kmax + 1)],
        "seconds_mean": statistics.fmean(sum(r["seconds"]) for r in per_map),
        "paper_cr": p[0] / 100,
        "paper_dr": limit,
        "max_cr_at_paper_dr": best_cr,
        "paper_cr_possible": bool(best_cr * 100 > p[0]),
    }


__all__ = ["bound_lp", "hub_bounds"]
