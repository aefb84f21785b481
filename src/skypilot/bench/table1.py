"""Table I of the paper as a harness: CR, DR, CSI and latency over seeded episodes per map
family and obstacle density, for our planners, with the paper's rows beside them.

One episode = one generated map (every free cell reachable) and a random free start cell; each
planner makes one full plan from there (the paper's IL is "time to a complete coverage
trajectory"), and the metrics are computed on the trajectory exactly as the paper defines them.
Also measured: walk length against the proved minimum (``reference``), the CR-DR trade-off of
``grounded`` over c2, warm receding-horizon replans, and how latency grows with map size.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import statistics
import time
import zlib
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from skypilot.bench import paper
from skypilot.bench.operating import operating_point
from skypilot.bench.report import render_table
from skypilot.coverage import evaluate_trajectory, validate_plan
from skypilot.grid import Cell, GridMap, generate_map
from skypilot.planners import make_planner, run_receding_horizon
from skypilot.planners.closure import clear_cache

DEFAULT_CONFIG = Path(__file__).resolve().parents[3] / "config" / "bench" / "table1.yaml"


@dataclass
class Table1Config:
    episodes: int = 50
    seed: int = 0
    size: tuple[int, int] = (10, 10)
    families: tuple[str, ...] = ("blocks", "scattered")
    densities: tuple[str, ...] = ("sparse", "medium", "dense")
    planners: dict[str, dict[str, Any]] = field(default_factory=lambda: {"grounded": {}, "lawnmower": {}, "greedy": {}, "reference": {"time_limit_s": 60}})
    operating_points: dict[str, dict[str, float]] = field(default_factory=dict)
    tradeoff_c2: tuple[float, ...] = (0.5, 1, 2, 4, 8, 16, 100)
    rh_episodes: int = 10
    rh_horizon: int = 1
    growth_sizes: tuple[int, ...] = (10, 16, 24, 32, 48, 64)
    growth_episodes: int = 3
    growth_family: str = "blocks"
    growth_density: str = "medium"
    jobs: int = 1  # worker processes for the reference solver only (latency is timed serially)
    reference_cache: str | None = None  # JSON file of reference results by episode (reruns skip solved maps)
    hub_bound: dict[str, Any] = field(default_factory=dict)  # ILP bound on CR at few revisited cells (see hub_bounds)
    dr_budget: dict[str, Any] = field(default_factory=dict)  # DR-budget operating points (table1_budget); {} = off

    @classmethod
    def load(cls, path: str | Path | None = None, **overrides: Any) -> Table1Config:
        doc: dict[str, Any] = {}
        p = Path(path) if path else DEFAULT_CONFIG
        if path or p.exists():
            if not p.exists():
                raise FileNotFoundError(f"bench config not found: {p}")
            doc = yaml.safe_load(p.read_text()) or {}
        rh = doc.pop("receding_horizon", {}) or {}
        growth = doc.pop("latency_growth", {}) or {}
        cfg = cls(
            episodes=int(doc.get("episodes", 50)),
            seed=int(doc.get("seed", 0)),
            size=tuple(doc.get("size", (10, 10))),
            families=tuple(doc.get("families", ("blocks", "scattered"))),
            densities=tuple(doc.get("densities", ("sparse", "medium", "dense"))),
            planners=dict(doc.get("planners") or {"grounded": {}, "lawnmower": {}, "greedy": {}, "reference": {}}),
            operating_points=dict(doc.get("operating_points") or {}),
            hub_bound=dict(doc.get("hub_bound") or {}),
            dr_budget=dict(doc.get("dr_budget") or {}),
            tradeoff_c2=tuple(float(c) for c in doc.get("tradeoff_c2", (0.5, 1, 2, 4, 8, 16, 100))),
            rh_episodes=int(rh.get("episodes", 10)),
            rh_horizon=int(rh.get("horizon", 1)),
            growth_sizes=tuple(int(s) for s in growth.get("sizes", (10, 16, 24, 32, 48, 64))),
            growth_episodes=int(growth.get("episodes", 3)),
            growth_family=str(growth.get("family", "blocks")),
            growth_density=str(growth.get("density", "medium")),
        )
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        if cfg.episodes < 1:
            raise ValueError(f"--episodes must be at least 1, got {cfg.episodes}")
        return cfg


def episode_map(family: str, density: str, episode: int, seed: int, size: tuple[int, int]) -> tuple[GridMap, Cell]:
    """The map and start cell of one episode (seeded, reproducible, independent per episode)."""
    map_seed = seed * 100_003 + episode
    grid = generate_map(family, density, size[0], size[1], seed=map_seed)
    rng = np.random.default_rng([map_seed & 0xFFFFFFFF, zlib.crc32(f"start/{family}/{density}".encode())])
    free = grid.free_cells()
    return grid, free[int(rng.integers(len(free)))]


def run_one(name: str, params: dict[str, Any], grid: GridMap, start: Cell, cold: bool = True) -> dict[str, Any]:
    """Plan once, score the trajectory; ``cold`` drops cached closures first (honest latency)."""
    if cold:
        clear_cache()
    params = dict(params)
    planner = make_planner(str(params.pop("planner", name)), **params)  # rows may alias a planner
    t0 = time.perf_counter()
    plan = planner.plan(grid, None, start)
    wall = time.perf_counter() - t0
    m = evaluate_trajectory(grid, [start, *plan.cells])
    rec: dict[str, Any] = {
        "cr": m.coverage_rate,
        "dr": m.duplicate_rate,
        "success": m.success,
        "path_length": m.path_length,
        "length_per_free_cell": m.length_per_free_cell,
        "revisit_rate": m.revisit_rate,
        "latency_s": wall,
        "valid": not validate_plan(grid, start, plan.cells),
    }
    rec["plan_sha"] = plan_digest(start, plan.cells)
    if plan.extras.get("search_capped"):  # a fixed-effort plan the wall-clock cap cut (not reproducible)
        rec["capped"] = True
    for key in ("optimal", "lower_bound", "gap"):
        if key in plan.extras:
            rec[key] = plan.extras[key]
    if "best_a1_reward" in plan.extras:  # mcts: its answer against its best A1 proposal (same reward)
        rec.update(mcts_reward=plan.score, best_a1_reward=plan.extras["best_a1_reward"], mcts_calls=plan.extras["calls"],
                   mcts_tokens=plan.extras["prompt_tokens"] + plan.extras["completion_tokens"])
    return rec


def plan_digest(start: Cell, cells: Iterable[Cell]) -> str:
    """A short digest of one plan (its start and cells): two runs planned the same iff equal."""
    text = json.dumps([[int(v) for v in start], [[int(x), int(y)] for x, y in cells]], separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def digest_of(parts: Iterable[str]) -> str:
    """One digest of many (order matters): a row's plans, a section's rows, a whole run."""
    h = hashlib.sha256()
    for p in parts:
        h.update(p.encode())
        h.update(b"\n")
    return h.hexdigest()[:16]


def _reference_job(args: tuple[str, str, int, int, tuple[int, int], dict[str, Any]]) -> dict[str, Any]:
    family, density, ep, seed, size, params = args
    grid, start = episode_map(family, density, ep, seed, size)
    return run_one("reference", params, grid, start)


def summarise(recs: list[dict[str, Any]]) -> dict[str, Any]:
    def col(k: str) -> list[float]:
        return [float(r[k]) for r in recs]

    def ms(v: list[float]) -> tuple[float, float]:
        return (statistics.fmean(v), statistics.pstdev(v) if len(v) > 1 else 0.0)

    cr, dr = col("cr"), col("dr")
    sr = statistics.fmean(1.0 if r["success"] else 0.0 for r in recs)
    lat = np.array(col("latency_s"))
    out = {
        "episodes": len(recs),
        "cr_mean": ms(cr)[0], "cr_std": ms(cr)[1], "cr_min": min(cr),
        "dr_mean": ms(dr)[0], "dr_std": ms(dr)[1],
        "sr": sr,
        "csi": ms(cr)[0] * sr,  # the paper: CSI = CR x SR
        "csi_episode_mean": statistics.fmean(r["cr"] if r["success"] else 0.0 for r in recs),
        "path_length_mean": ms(col("path_length"))[0], "path_length_std": ms(col("path_length"))[1],
        "length_per_free_cell_mean": ms(col("length_per_free_cell"))[0],
        "revisit_rate_mean": ms(col("revisit_rate"))[0],
        "latency_p50_s": float(np.percentile(lat, 50)),
        "latency_p95_s": float(np.percentile(lat, 95)),
        "latency_mean_s": float(lat.mean()),
        "invalid_plans": sum(0 if r["valid"] else 1 for r in recs),
        "capped_plans": sum(1 for r in recs if r.get("capped")),
        "plans_sha": digest_of(str(r.get("plan_sha", "")) for r in recs),  # cached reference records have none
        "complete_every_episode": all(r["cr"] >= 1.0 - 1e-12 for r in recs),
    }
    if recs and "mcts_reward" in recs[0]:
        gain = [r["mcts_reward"] - r["best_a1_reward"] for r in recs]
        out["mcts_vs_a1"] = {"improved": sum(1 for g in gain if g > 1e-12), "below": sum(1 for g in gain if g < -1e-12),  # type: ignore[assignment]  # a nested summary in a flat dict
                             "episodes": len(recs), "mean_gain": statistics.fmean(gain),
                             "mean_reward": statistics.fmean(r["mcts_reward"] for r in recs),
                             "calls_mean": statistics.fmean(r["mcts_calls"] for r in recs),
                             "tokens_mean": statistics.fmean(r["mcts_tokens"] for r in recs)}
    if recs and "optimal" in recs[0]:
        out["proved_optimal"] = sum(1 for r in recs if r.get("optimal"))
        out["gap_mean"] = statistics.fmean(float(r.get("gap", 0.0)) for r in recs)
    return out


Records = dict[str, dict[str, dict[str, list[dict[str, Any]]]]]  # family -> density -> planner -> episodes
Tradeoff = dict[str, dict[str, list[dict[str, float]]]]  # family -> density -> one point per c2


def run_table1(cfg: Table1Config, progress: bool = True, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Run the whole benchmark; returns the results document (see ``write_outputs``)."""
    from skypilot.progress import progress as progress_bar

    cells = [(f, d) for f in cfg.families for d in cfg.densities]
    fast = [n for n in cfg.planners if n != "reference"]
    bar = progress_bar(total=_plan_count(cfg, len(cells), len(fast)), desc="table1", unit="plan", disable=not progress)
    records: Records = {f: {d: {} for d in cfg.densities} for f in cfg.families}
    # 1. reference first (slow; may use worker processes, before anything is timed)
    if "reference" in cfg.planners:
        _reference_records(cfg, cells, records, bar)
    # 2. the fast planners, the operating points and the trade-off sweep, timed one at a time
    tradeoff = _timed_records(cfg, cells, fast, records, bar)
    bar.close()
    return _results_doc(cfg, records, tradeoff, log)


def _plan_count(cfg: Table1Config, n_cells: int, n_fast: int) -> int:
    """Plans the run makes (the progress bar's total): per cell and episode, each fast planner,
    each trade-off c2, the operating point, the two DR-budget points and the reference."""
    per_episode = n_fast + len(cfg.tradeoff_c2) + (1 if cfg.operating_points else 0) + (2 if cfg.dr_budget else 0)
    n_units = n_cells * cfg.episodes * per_episode
    n_units += n_cells * cfg.episodes if "reference" in cfg.planners else 0
    return n_units


def _reference_key(cfg: Table1Config, params: dict[str, Any], f: str, d: str, e: int) -> str:
    """The reference cache's key of one episode (its map and the solver's parameters)."""
    return f"{f}/{d}/{e}/seed{cfg.seed}/{cfg.size[0]}x{cfg.size[1]}/{json.dumps(params, sort_keys=True)}"


def _reference_records(cfg: Table1Config, cells: list[tuple[str, str]], records: Records, bar: Any) -> None:
    """The reference solver's records into ``records``: cached episodes are read, the rest
    solved (in ``cfg.jobs`` worker processes, or serially with the cache saved every 10)."""
    params = cfg.planners["reference"]
    eps = range(cfg.episodes)
    cache: dict[str, Any] = {}
    cache_path = Path(cfg.reference_cache) if cfg.reference_cache else None
    if cache_path is not None and cache_path.exists():
        cache = json.loads(cache_path.read_text())

    def key(f: str, d: str, e: int) -> str:
        return _reference_key(cfg, params, f, d, e)

    jobs = [(f, d, e, cfg.seed, cfg.size, params) for f, d in cells for e in eps if key(f, d, e) not in cache]
    bar.update(len(cells) * cfg.episodes - len(jobs))
    done: list[dict[str, Any]] = []
    if cfg.jobs > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(max_workers=cfg.jobs) as pool:
            for r in pool.map(_reference_job, jobs):
                done.append(r)
                bar.update(1)
    else:
        for j in jobs:
            done.append(_reference_job(j))
            bar.update(1)
            if cache_path is not None and len(done) % 10 == 0:  # resumable
                cache.update({key(jj[0], jj[1], jj[2]): rr for jj, rr in zip(jobs, done)})
                cache_path.write_text(json.dumps(cache))
    cache.update({key(j[0], j[1], j[2]): r for j, r in zip(jobs, done)})
    if cache_path is not None:
        cache_path.parent.mkdir(parents=True, exist_ok=True)
        cache_path.write_text(json.dumps(cache))
    for f, d in cells:
        records[f][d]["reference"] = [cache[key(f, d, e)] for e in eps]


def _timed_records(cfg: Table1Config, cells: list[tuple[str, str]], fast: list[str], records: Records, bar: Any) -> Tradeoff:
    """The fast planners', operating points' and DR-budget points' records into ``records``,
    one plan at a time (timed); returns the trade-off sweep of ``grounded`` over c2."""
    tradeoff: Tradeoff = {f: {d: [] for d in cfg.densities} for f in cfg.families}
    for f, d in cells:
        maps = [episode_map(f, d, e, cfg.seed, cfg.size) for e in range(cfg.episodes)]
        for name in fast:
            records[f][d][name] = _run_maps(name, cfg.planners[name], maps, bar)
        op = operating_point(cfg.operating_points, f, d)
        if op:
            records[f][d]["grounded@op"] = _run_maps("grounded", {"c1": float(op.get("c1", 1.0)), "c2": float(op["c2"])}, maps, bar)
        if cfg.dr_budget:  # DR-budget operating points: per mission, and shared by the run's missions
            from skypilot.bench.table1_budget import BudgetSettings, budget_records

            records[f][d].update(budget_records(maps, paper.TABLE1[paper.SKYPILOT][d][2] / 100, BudgetSettings.of(cfg)))
            bar.update(2 * len(maps))
        for c2 in cfg.tradeoff_c2:
            s = summarise(_run_maps("grounded", {"c2": c2}, maps, bar))
            tradeoff[f][d].append({"c2": c2, "cr": s["cr_mean"], "dr": s["dr_mean"], "csi": s["csi"], "plans_sha": s["plans_sha"],
                                   "capped_plans": s["capped_plans"]})
    return tradeoff


def _run_maps(name: str, params: dict[str, Any], maps: list[tuple[GridMap, Cell]], bar: Any) -> list[dict[str, Any]]:
    """One ``run_one`` record per episode map, in order."""
    recs = []
    for grid, start in maps:
        recs.append(run_one(name, params, grid, start))
        bar.update(1)
    return recs


def _results_doc(cfg: Table1Config, records: Records, tradeoff: Tradeoff, log: Callable[[str], None]) -> dict[str, Any]:
    """The results document: summaries and derived sections of the records, then the hub
    bounds (when configured for this seed), the receding-horizon replans and latency growth."""
    summary = {f: {d: {p: summarise(r) for p, r in records[f][d].items()} for d in cfg.densities} for f in cfg.families}
    doc: dict[str, Any] = {
        "config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.__dict__.items()},
        "machine": {"platform": platform.platform(), "python": platform.python_version(), "cpus": os.cpu_count()},
        "summary": summary,
        "walk_vs_reference": _walk_vs_reference(records, cfg),
        "operating_points": _operating_points(summary, cfg),
        "dr_budget_points": _dr_budget_points(summary, records, cfg),
        "tradeoff": tradeoff,
        "paper": {"table1": paper.TABLE1, "skypilot_latency_s": paper.SKYPILOT_LATENCY_S, "mcts_dense": paper.MCTS_DENSE},
        "episodes": records,
    }
    hb_seed = cfg.hub_bound.get("seed") if cfg.hub_bound else None
    if cfg.hub_bound and (hb_seed is None or int(hb_seed) == cfg.seed):
        log("hub bounds (ILP) ...")
        doc["hub_bound"] = hub_bounds(cfg, log=log)
    log("receding horizon replans ...")
    doc["receding_horizon"] = _receding_horizon(cfg)
    log("latency growth ...")
    doc["latency_growth"] = _latency_growth(cfg, log)
    doc["plans_sha"] = plans_digests(doc)
    return doc


def plans_digests(doc: dict[str, Any]) -> dict[str, str]:
    """Digests of every plan the run made, per section and in all: two runs of the same
    config and seed planned the same iff their ``all`` digests are equal."""
    summary = doc["summary"]
    rows = [f"{f}/{d}/{p}:{s['plans_sha']}" for f, by_d in summary.items() for d, by_p in by_d.items() for p, s in by_p.items()]
    trade = [f"{f}/{d}/{t['c2']}:{t['plans_sha']}" for f, by_d in doc.get("tradeoff", {}).items() for d, ts in by_d.items() for t in ts]
    rh = [f"{f}/{d}:{r['plans_sha']}" for f, by_d in doc.get("receding_horizon", {}).items() for d, r in by_d.items()]
    growth = [f"{g['size']}:{g['plans_sha']}" for g in doc.get("latency_growth", [])]
    out = {"table": digest_of(rows), "tradeoff": digest_of(trade), "receding_horizon": digest_of(rh), "latency_growth": digest_of(growth)}
    out["all"] = digest_of(out.values())
    return out


def _walk_vs_reference(records: dict[str, Any], cfg: Table1Config) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in cfg.families:
        out[f] = {}
        for d in cfg.densities:
            ref = records[f][d].get("reference")
            variants = [p for p in records[f][d] if p.startswith("grounded") and "@" not in p]  # complete-coverage variants only
            if not ref or not variants:
                continue
            out[f][d] = {}
            for p in variants:
                out[f][d][p] = _vs_reference(records[f][d][p], ref)
    return out


def _vs_reference(gr: list[dict[str, Any]], ref: list[dict[str, Any]]) -> dict[str, Any]:
    """Walk length and DR of one planner's episodes against the reference walks."""
    # excess over the proved minimum (over the lower bound where not proved: conservative)
    excess = [g["path_length"] / max(r["path_length"] if r.get("optimal") else r["lower_bound"], 1) - 1.0 for g, r in zip(gr, ref)]
    return {
        "excess_mean": statistics.fmean(excess),
        "excess_max": max(excess),
        "equal_to_optimum": sum(1 for e in excess if e <= 1e-12),
        "dr_minus_reference_pp": 100 * (statistics.fmean(g["dr"] for g in gr) - statistics.fmean(r["dr"] for r in ref)),
        "reference_proved": sum(1 for r in ref if r.get("optimal")),
        "reference_latency_mean_s": statistics.fmean(r["latency_s"] for r in ref),
        "episodes": len(ref),
    }


def _operating_points(summary: dict[str, Any], cfg: Table1Config) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in cfg.families:
        out[f] = {}
        for d in cfg.densities:
            s = summary[f][d].get("grounded@op")
            if not s:
                continue
            p = paper.TABLE1[paper.SKYPILOT][d]
            out[f][d] = {
                **operating_point(cfg.operating_points, f, d),  # type: ignore[dict-item]  # a cell with grounded@op results has a point
                "cr": s["cr_mean"], "dr": s["dr_mean"], "csi": s["csi"],
                "paper_cr": p[0] / 100, "paper_dr": p[2] / 100,
                "beats_paper": bool(s["cr_mean"] * 100 > p[0] and s["dr_mean"] * 100 < p[2]),
            }
    return out


def _dr_budget_points(summary: dict[str, Any], records: dict[str, Any], cfg: Table1Config) -> dict[str, Any]:
    from skypilot.bench.table1_budget import point

    out: dict[str, Any] = {}
    for f in cfg.families:
        for d in cfg.densities:
            for name in ("grounded@dr", "grounded@dr-shared"):
                if name in summary[f][d]:
                    out.setdefault(f, {}).setdefault(d, {})[name] = point(summary[f][d][name], records[f][d][name], d)
    return out


def hub_bounds(cfg: Table1Config, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Upper bound on the CR any walk reaches at the paper's DR, per family and density.

    Per episode map (the same maps the planners fly), ``max_cover_with_hubs`` bounds the cells a
    walk from the episode's start covers with at most k = 0, 1, .., K distinct revisited cells
    (exact ILP, or its dual bound at the time limit). A walk with exactly k >= 1 revisited cells
    has CR <= B_k / free and DR = k / visited >= k / B_k; with more than K, CR <= 1 and
    DR >= (K + 1) / free. The best mean CR at mean DR <= the paper's DR is then at most the
    optimum of the linear programme that mixes these per-map options (each map picks a convex
    combination; mean DR <= paper DR): an upper bound for every planner on these maps."""
    from skypilot.planners.closure import closure_for
    from skypilot.planners.hub_bound import max_cover_with_hubs

    hb = cfg.hub_bound
    kmax = int(hb.get("max_hubs", 2))
    tl = float(hb.get("time_limit_s", 10.0))
    strict = bool(hb.get("strict_start", True))  # False: the looser relaxation (see max_cover_with_hubs)
    cells = [tuple(c) for c in hb.get("cells", [[f, d] for f in cfg.families for d in cfg.densities])]
    cache_path = Path(hb["cache"]) if hb.get("cache") else None
    if cache_path is not None and not cache_path.is_absolute():
        cache_path = DEFAULT_CONFIG.parents[2] / cache_path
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


def _receding_horizon(cfg: Table1Config) -> dict[str, Any]:
    """Fly grounded one cell at a time; the first plan is cold, the rest are warm replans."""
    out: dict[str, Any] = {}
    for f in cfg.families:
        out[f] = {}
        for d in cfg.densities:
            cold: list[float] = []
            warm: list[float] = []
            crs: list[float] = []
            drs: list[float] = []
            flown: list[str] = []
            for e in range(min(cfg.rh_episodes, cfg.episodes)):
                grid, start = episode_map(f, d, e, cfg.seed, cfg.size)
                clear_cache()
                lat: list[float] = []
                # the callback runs inside this iteration's call, so the late binding of `lat` is harmless
                traj = run_receding_horizon(make_planner("grounded"), grid, start, horizon=cfg.rh_horizon,
                                            on_plan=lambda p: lat.append(p.latency_s))  # noqa: B023
                cold.append(lat[0])
                warm.extend(lat[1:])
                m = evaluate_trajectory(grid, traj)
                flown.append(plan_digest(traj[0], traj[1:]))
                crs.append(m.coverage_rate)
                drs.append(m.duplicate_rate)
            if not warm:
                continue
            out[f][d] = {
                "episodes": len(crs),
                "replans": len(warm),
                "replan_p50_s": float(np.percentile(warm, 50)),
                "replan_p95_s": float(np.percentile(warm, 95)),
                "first_plan_p50_s": float(np.percentile(cold, 50)),
                "cr_mean": statistics.fmean(crs),
                "dr_mean": statistics.fmean(drs),
                "plans_sha": digest_of(flown),  # the flown trajectories
            }
    return out


def _latency_growth(cfg: Table1Config, log: Callable[[str], None]) -> list[dict[str, Any]]:
    rows = []
    for size in cfg.growth_sizes:
        lat: list[float] = []
        free: list[int] = []
        lpf: list[float] = []
        shas: list[str] = []
        for e in range(cfg.growth_episodes):
            grid, start = episode_map(cfg.growth_family, cfg.growth_density, e, cfg.seed, (size, size))
            r = run_one("grounded", {}, grid, start)
            lat.append(r["latency_s"])
            free.append(grid.free_count)
            lpf.append(r["length_per_free_cell"])
            shas.append(r["plan_sha"])
        row: dict[str, Any] = {
            "size": size,
            "free_cells_mean": statistics.fmean(free),
            "latency_p50_s": float(np.percentile(lat, 50)),
            "latency_max_s": max(lat),
            "length_per_free_cell_mean": statistics.fmean(lpf),
            "plans_sha": digest_of(shas),
        }
        rows.append(row)
        log(f"  {size:>3} x {size:<3} {row['free_cells_mean']:7.0f} free cells  p50 {1e3 * row['latency_p50_s']:8.1f} ms  moves/free cell {row['length_per_free_cell_mean']:.3f}")
    return rows


def write_outputs(doc: dict[str, Any], out: str | Path, plots: bool = True) -> list[Path]:
    """results.json, table.md and the PNG plots into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    p = out / "results.json"
    p.write_text(json.dumps(doc, indent=1, default=_json_default) + "\n")
    written.append(p)
    p = out / "table.md"
    p.write_text(render_table(doc) + _mcts_section(doc))
    written.append(p)
    if plots:
        from skypilot.bench.plots import write_plots

        written += write_plots(doc, out)
    return written


def _mcts_section(doc: dict[str, Any]) -> str:
    """The stage-1 search against its own best A1 proposal (same reward Q = c1 CR - c2 DR + c3 E)."""
    rows = [(f, d, p, s["mcts_vs_a1"]) for f, by_d in doc["summary"].items() for d, by_p in by_d.items()
            for p, s in by_p.items() if "mcts_vs_a1" in s]
    if not rows:
        return ""
    out = ["", "## MCTS (stage 1) against its best A1 proposal", "",
           "Per episode: the search's answer (best node of the tree) against the best A1 answer in the same tree, by the "
           "search's reward. The paper's Qwen3-4B + MCTS row (dense) is in the paper table above.", "",
           "| family | density | planner | answer > best A1 | answer < best A1 | mean gain in Q | mean Q | calls / episode | tokens / episode (backend count; proposer: words) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for f, d, p, m in rows:
        out.append(f"| {f} | {d} | {p} | {m['improved']} / {m['episodes']} | {m['below']} | {m['mean_gain']:+.4f} | "
                   f"{m['mean_reward']:.4f} | {m['calls_mean']:.1f} | {m['tokens_mean']:.0f} |")
    return "\n".join(out) + "\n"


def _json_default(o: Any) -> Any:
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return float(o)
    if isinstance(o, (np.bool_,)):
        return bool(o)
    if isinstance(o, Iterable):
        return list(o)
    raise TypeError(type(o))
