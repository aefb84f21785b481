"""An upper bound on the best mean CR ANY planner reaches at mean DR <= B on the Table I maps,
with walks of any revisit count (scattered dense, B = the paper's 1.50 %).

Why it is an upper bound. A mission's trajectory is a walk of 4-moves over free cells from the
episode's start (a step that is not one 4-move, or onto an obstacle, makes the plan invalid).
On map i (F_i free cells) let a walk visit v cells of which k are visited more than once: its
CR is v / F_i and its DR is k / v. Let UB_i(k) be any upper bound on the cells a walk with at
most k revisited cells visits. Then v <= UB_i(k), so

    CR <= UB_i(k) / F_i   and   DR = k / v >= k / UB_i(k).

A run of the 50 missions with mean DR <= B therefore picks per map one k_i with
mean_i k_i / UB_i(k_i) <= B and mean CR <= mean_i UB_i(k_i) / F_i: the best such choice, and
the linear programme that lets each map mix its options (``mix_bound``), is at least the best
mean CR any planner reaches. UB_i(k):

* k <= 2 where ``skypilot bench revisit-front`` proved the exact optimum (C branch and bound);
* else the hub ILP (``hub_bound.max_cover_with_hubs``, ``strict_start=True``, ``strong_cuts=True``:
  parity-strengthened connectivity cuts, valid by its module doc) or its HiGHS dual bound at
  the time limit; both are upper bounds. Its cap "w_v <= 3 z_v" (a
  hub's extra passes) is no restriction on these maps: after flights of an edge beyond two are
  dropped in pairs (x_e <= 2), a cell's flown degree is at most 2 x 4 neighbours = 8 =
  2 y - t + 2 w, so w <= 3 for every walk, whatever k;
* a bound for k also holds for every k' < k (fewer revisits allowed), so UB_i(k) is replaced
  by the least bound known for any k' >= k;
* every k not solved: the cells reachable from the start (this covers every k > K too).

Options are refined lazily: the programme is solved with what is known, each (map, k) option it
uses that is not yet solved at the current time limit gets an ILP solve, and it is solved again,
until every option it uses is solved (or proved tight: a walk found covers UB_i(k) cells). At
any stop the figure is a valid bound. A second certificate needs no LP: for any lam >= 0 and any
walk, CR - lam DR <= max_k (UB_i(k) / F_i - lam k / UB_i(k)), so mean CR <= lam B +
mean_i max_k (...) (``lagrangian_bound``, at the programme's dual price).

The best real mix: the same programme over walks FOUND (``revisit_front --front``: the exact k <= 2
optima and the trade-off front down from a covering walk; plus any walk the ILP closed on).

    skypilot bench dr-bound --seeds 0 --time-limits 10,40 [--budget-s 3000] [--results DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bench.mix_lp import mix_lp

RESULTS = Path("bench/results/table1-dr-budget")  # default --results: the committed folder, from the repository root


@dataclass(frozen=True)
class Mix:
    value: float  # the programme's optimum: mean CR
    lam: float  # its dual price of the DR constraint (mean CR per unit of mean DR)
    chosen: list[tuple[int, int, float]]  # (map, k, weight) of the options it uses


def suffix_min(ub: list[int]) -> list[int]:
    """A bound for k revisited cells holds for fewer: each k takes the least bound for any k' >= k."""
    out = list(ub)
    for k in range(len(out) - 2, -1, -1):
        out[k] = min(out[k], out[k + 1])
    return out


def options(free: int, ub: list[int]) -> list[tuple[int, float, float]]:
    """(k, CR bound, DR floor) per k = 0 .. len(ub) - 1 of one map (``ub`` after ``suffix_min``)."""
    return [(k, v / free, k / v if k else 0.0) for k, v in enumerate(ub)]


def mix_bound(maps: list[tuple[int, list[int]]], limit: float) -> Mix:
    """Highest mean CR at mean DR <= ``limit``, each map (free cells, UB per k) mixing its options."""
    opts = [(i, k, cr, dr) for i, (free, ub) in enumerate(maps) for k, cr, dr in options(free, suffix_min(ub))]
    value, lam, weights = mix_lp([(i, cr, dr) for i, _k, cr, dr in opts], len(maps), limit)
    chosen = [(o[0], o[1], w) for o, w in zip(opts, weights) if w > 1e-9]
    return Mix(value, lam, chosen)


def lagrangian_bound(maps: list[tuple[int, list[int]]], limit: float, lam: float) -> float:
    """lam B + mean_i max_k (CR_ik - lam DR_ik): an upper bound for any lam >= 0 (module doc)."""
    assert lam >= 0
    return lam * limit + statistics.fmean(max(cr - lam * dr for _k, cr, dr in options(free, suffix_min(ub))) for free, ub in maps)


def real_mix(maps: list[tuple[int, list[int]]], limit: float) -> float:
    """The same programme over walks found (per r, the most cells of a walk with <= r revisited
    cells: its DR is at most r / v); the programme may split one map between two walks."""
    return mix_bound([(free, [max(found[: r + 1]) for r in range(len(found))]) for free, found in maps], limit).value


def real_choice(maps: list[tuple[int, list[int]]], limit: float) -> float:
    """The best mean CR of ONE walk found per map at mean DR <= limit (the knapsack, by milp): what
    a planner flying those walks reaches."""
    from scipy.optimize import LinearConstraint, milp

    opts = [(i, cr, dr) for i, (free, found) in enumerate(maps) for _k, cr, dr in options(free, [max(found[: r + 1]) for r in range(len(found))])]
    n = len(maps)
    a = np.zeros((n + 1, len(opts)))
    for j, (i, _cr, dr) in enumerate(opts):
        a[i, j] = 1.0
        a[n, j] = dr / n
    res = milp(-np.array([o[1] for o in opts]) / n, constraints=LinearConstraint(a, np.r_[np.ones(n), -np.inf], np.r_[np.ones(n), limit]),
               integrality=np.ones(len(opts)), bounds=(0, 1))
    if res.status != 0:
        raise RuntimeError(f"dr_bound: the knapsack failed ({res.message})")
    return float(-res.fun)


# ---- per-map bounds, the cache and the lazy refinement ----


def cache_key(family: str, density: str, seed: int, episode: int, k: int) -> str:
    return f"{family}/{density}/{episode}/seed{seed}/10x10/k{k}/strict/strong"


def load_json(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text()) if path.exists() else {}


def save_json(path: Path, data: dict[str, Any]) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=0))
    os.replace(tmp, path)


@dataclass
class MapState:
    """What is known of one map: free cells, cells reachable from the start, per k the bound, whether
    it is final at a time limit, and the most cells of a walk found."""

    free: int
    reach: int
    ub: list[int]
    solved_tl: list[float]  # per k: the time limit it was solved at (inf: proved)
    found: list[int]

    def final(self, k: int, tl: float) -> bool:
        tight = self.found[min(k, len(self.found) - 1)] >= suffix_min(self.ub)[k]  # a walk found reaches the bound
        return tight or self.solved_tl[k] >= tl


def map_state(rec: dict[str, Any], reach: int, solves: dict[int, dict[str, Any]], use_exact: bool = True) -> MapState:
    """One map's state from its revisit_front record and its cached ILP solves (k -> record);
    ``use_exact`` False: the ILP alone bounds every k (revisit_front's proofs unused)."""
    n = reach + 1  # k = 0 .. reach: a walk has at most reach revisited cells
    ub, tl = [reach] * n, [0.0] * n
    tl[reach] = float("inf")
    for k, (v, ok) in enumerate(zip(rec["exact"], rec["proved"])):
        if ok and use_exact:
            ub[k], tl[k] = v, float("inf")
    for k, s in solves.items():
        if s["bound"] < ub[k]:
            ub[k] = s["bound"]
        tl[k] = max(tl[k], float("inf") if s["optimal"] else s["time_limit_s"])
    found = list(rec.get("front", rec["exact"]))
    for k, s in solves.items():  # a closed ILP is a real walk
        if s["best"] > 0:
            found.extend([found[-1]] * (k + 1 - len(found)))
            found[k] = max(found[k], s["best"])
    found = [max(found[: r + 1]) for r in range(len(found))]
    return MapState(rec["free"], reach, ub, tl, found)


def solve(family: str, density: str, seed: int, episode: int, k: int, tl: float) -> dict[str, Any]:
    from skypilot.bench.episode import episode_map
    from skypilot.planners.closure import closure_for
    from skypilot.planners.hub_bound import max_cover_with_hubs

    grid, start = episode_map(family, density, episode, seed, (10, 10))
    cl = closure_for(grid)
    r = max_cover_with_hubs(cl, cl.index[start], k, tl, strict_start=True, strong_cuts=True)
    return {"bound": r.bound, "best": r.best, "optimal": r.optimal, "seconds": r.seconds, "time_limit_s": tl}


def reach_of(family: str, density: str, seed: int, episode: int) -> int:
    from skypilot.bench.episode import episode_map
    from skypilot.planners.closure import closure_for

    grid, start = episode_map(family, density, episode, seed, (10, 10))
    cl = closure_for(grid)
    return int(len(cl.component(cl.index[start])))


def run_seed(family: str, density: str, seed: int, limit: float, time_limits: list[float], deadline: float, log: Any = print,
             use_exact: bool = True, results: Path = RESULTS) -> dict[str, Any]:
    """Refine lazily (module doc) until every option the programme uses is final at the last time
    limit, or ``deadline`` (time.monotonic) passes; the bound is valid either way."""
    front = json.loads((results / f"revisit_front_{family}_{density}_seed{seed}.json").read_text())
    cache_path = results / f"dr_bound_cache_{family}_{density}_seed{seed}.json"
    cache = load_json(cache_path)
    recs = front["maps"]
    reach = [reach_of(family, density, seed, e) for e in range(len(recs))]

    def states() -> list[MapState]:
        out = []
        for e, rec in enumerate(recs):
            solves = {k: cache[cache_key(family, density, seed, e, k)] for k in range(reach[e] + 1) if cache_key(family, density, seed, e, k) in cache}
            out.append(map_state(rec, reach[e], solves, use_exact))
        return out

    t0, solved, stopped = time.perf_counter(), 0, False
    for tl in time_limits:
        while True:
            st = states()
            mix = mix_bound([(s.free, s.ub) for s in st], limit)
            todo = [(i, k) for i, k, _w in mix.chosen if not st[i].final(k, tl)]
            log(f"  seed {seed} tl {tl:g} s: bound {100 * mix.value:.2f} % (lam {mix.lam:.3f}), {len(todo)} options to solve, "
                f"{solved} solves so far, {time.perf_counter() - t0:.0f} s")
            if not todo:
                break
            for i, k in todo:
                if time.monotonic() > deadline:
                    stopped = True
                    break
                key = cache_key(family, density, seed, i, k)
                new = solve(family, density, seed, i, k, tl)
                old = cache.get(key)
                if old is not None:  # both are bounds: keep the least, and the longest limit
                    new = {**new, "bound": min(new["bound"], old["bound"]), "best": max(new["best"], old["best"]),
                           "optimal": new["optimal"] or old["optimal"], "time_limit_s": max(tl, old["time_limit_s"])}
                cache[key] = new
                save_json(cache_path, cache)
                solved += 1
                log(f"    map {i} k {k}: <= {new['bound']} cells ({'proved' if new['optimal'] else 'dual bound'}), "
                    f"walks found {st[i].found[min(k, len(st[i].found) - 1)]}, {new['seconds']:.1f} s")
            if stopped:
                break
        if stopped:
            break
    out = summarise(family, density, seed, limit, states(), time_limits, stopped, time.perf_counter() - t0, solved)
    return {**out, "ilp_solves_cached": len(cache), "ilp_seconds_cached": sum(v["seconds"] for v in cache.values())}


def summarise(family: str, density: str, seed: int, limit: float, st: list[MapState], time_limits: list[float], stopped: bool,
              seconds: float, solved: int) -> dict[str, Any]:
    maps = [(s.free, s.ub) for s in st]
    mix = mix_bound(maps, limit)
    at_rounding = mix_bound(maps, limit + 5e-5).value  # DR 1.50 as printed: below 1.505 %
    lagr = lagrangian_bound(maps, limit, mix.lam)
    real = real_mix([(s.free, s.found) for s in st], limit)
    one_walk = real_choice([(s.free, s.found) for s in st], limit)
    used = sorted({k for _i, k, _w in mix.chosen})
    return {"family": family, "density": density, "seed": seed, "limit": limit, "bound": mix.value, "bound_at_1.505": at_rounding,
            "lagrangian": lagr, "lam": mix.lam, "real_mix": real, "real_one_walk_per_map": one_walk, "target": 0.758, "decided": "impossible" if at_rounding < 0.758 else "open",
            "chosen": [[i, k, w] for i, k, w in mix.chosen], "ks_used": used, "time_limits": time_limits, "stopped_early": stopped,
            "seconds": seconds, "solves_this_run": solved,
            "unproved_chosen": sum(1 for i, k, _w in mix.chosen if st[i].solved_tl[k] != float("inf") and not st[i].final(k, float("inf"))),
            "maps": [{"free": s.free, "reach": s.reach, "ub": suffix_min(s.ub)[: 16], "found": s.found[:16]} for s in st]}


def write_table(family: str, density: str, path: Path, results: Path = RESULTS) -> str:
    """The per-seed table of every ``dr_bound_{family}_{density}_seed*.json`` beside the cache, as markdown."""
    rows = []
    def order(p: Path) -> tuple[int, str]:
        tail = p.stem.rsplit("seed", 1)[1]
        return int(tail.split("_")[0]), tail

    for f in sorted(results.glob(f"dr_bound_{family}_{density}_seed*.json"), key=order):
        r = json.loads(f.read_text())
        open_opts = r.get("unproved_chosen", 0)
        rows.append(f"| {r['seed']}{' (ILP alone)' if r.get('ilp_only') else ''} | {100 * r['bound']:.2f} | {100 * r['bound_at_1.505']:.2f} | {100 * r['real_mix']:.2f} | "
                    f"{100 * r['real_one_walk_per_map']:.2f} | {100 * (r['bound'] - r['real_mix']):.2f} | {r['decided']} | "
                    f"{', '.join(map(str, r['ks_used']))} | {open_opts} | {r['time_limits'][-1]:g}{' (stopped)' if r['stopped_early'] else ''} | "
                    f"{r['ilp_solves_cached']} / {r['ilp_seconds_cached']:.0f} |")
    text = (f"# Upper bound on mean CR at mean DR <= the paper's DR: {family} {density} (skypilot bench dr-bound)\n\n"
            "Valid for any planner (argument: the module doc of skypilot.bench.studies.dr_bound). Target (issue 16): 75.8 %.\n\n"
            "Bound: the programme over per-map upper bounds (at DR 1.505 %: what rounds to 1.50). Real: the same programme over\n"
            "walks found (it may split one map between two walks), and one walk found per map (the knapsack).\n\n"
            "| seed | bound CR % | at DR 1.505 % | real mix % | real, one walk a map % | gap | 75.8 | k used | options on a dual bound "
            "| ILP limit s | ILP solves / s |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
    path.write_text(text)
    return text


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench dr-bound``: bound each seed, write its JSON and the per-seed table."""
    from skypilot.bench import paper
    from skypilot.errors import RefusedInputError

    try:
        seeds = [int(s) for s in args.seeds.split(",") if s.strip()]
        tls = [float(t) for t in args.time_limits.split(",") if t.strip()]
    except ValueError:
        raise RefusedInputError("--seeds and --time-limits take comma-separated numbers") from None
    if args.density not in paper.TABLE1[paper.SKYPILOT] or not seeds or not tls:
        raise RefusedInputError(f"unknown density {args.density!r}, or no seeds / time limits")
    results = Path(args.results)
    for seed in seeds:
        front = results / f"revisit_front_{args.family}_{args.density}_seed{seed}.json"
        if not front.is_file():
            raise RefusedInputError(f"{front}: missing (run skypilot bench revisit-front --front NODES --json it first)")
    limit = paper.TABLE1[paper.SKYPILOT][args.density][2] / 100
    deadline = time.monotonic() + args.budget_s
    for seed in seeds:
        out = {**run_seed(args.family, args.density, seed, limit, tls, deadline, use_exact=not args.ilp_only, results=results),
               "ilp_only": args.ilp_only, **args.provenance}
        print(f"{args.family} {args.density} seed {seed}: bound {100 * out['bound']:.2f} % at mean DR <= {100 * limit:.2f} % "
              f"({100 * out['bound_at_1.505']:.2f} % at 1.505 %; Lagrangian {100 * out['lagrangian']:.2f} %), best real mix "
              f"{100 * out['real_mix']:.2f} %, target 75.8: {out['decided']}; k used {out['ks_used']}, {out['seconds']:.0f} s"
              + (" (stopped early)" if out["stopped_early"] else ""))
        default = str(results / ("dr_bound_{family}_{density}_seed{seed}" + ("_ilp_only" if args.ilp_only else "") + ".json"))
        path = Path((args.json or default).replace("{family}", args.family).replace("{density}", args.density).replace("{seed}", str(seed)))
        save_json(path, out)
    print(write_table(args.family, args.density, results / f"dr_bound_{args.family}_{args.density}.md", results))
    return 0
