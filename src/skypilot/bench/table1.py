"""Table I of the paper as a harness: CR, DR, CSI and latency over seeded episodes per map
family and obstacle density, for our planners, with the paper's rows beside them.

One episode = one generated map (every free cell reachable) and a random free start cell; each
planner makes one full plan from there (the paper's IL is "time to a complete coverage
trajectory"), and the metrics are computed on the trajectory exactly as the paper defines them.
Also measured: walk length against the proved minimum (``reference``), the CR-DR trade-off of
``grounded`` over c2, warm receding-horizon replans, and how latency grows with map size.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
from collections.abc import Callable, Iterable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bench import paper
from skypilot.bench.config import BudgetSettings, Table1Config, operating_point
from skypilot.bench.episode import digest_of, episode_map, plan_digest, run_one, summarise
from skypilot.bench.hub_bounds import hub_bounds
from skypilot.bench.plots import write_plots
from skypilot.bench.report import render_table
from skypilot.bench.table1_budget import budget_records, point
from skypilot.coverage import evaluate_trajectory
from skypilot.grid import Cell, GridMap
from skypilot.planners import make_planner, run_receding_horizon
from skypilot.planners.closure import clear_cache
from skypilot.progress import progress as progress_bar


def _reference_job(args: tuple[str, str, int, int, tuple[int, int], dict[str, Any]]) -> dict[str, Any]:
    family, density, ep, seed, size, params = args
    grid, start = episode_map(family, density, ep, seed, size)
    return run_one("reference", params, grid, start)


Records = dict[str, dict[str, dict[str, list[dict[str, Any]]]]]  # family -> density -> planner -> episodes
Tradeoff = dict[str, dict[str, list[dict[str, float]]]]  # family -> density -> one point per c2


def run_table1(cfg: Table1Config, progress: bool = True, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Run the whole benchmark; returns the results document (see ``write_outputs``)."""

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
    out: dict[str, Any] = {}
    for f in cfg.families:
        for d in cfg.densities:
            for name in ("grounded@dr", "grounded@dr-shared"):
                if name in summary[f][d]:
                    out.setdefault(f, {}).setdefault(d, {})[name] = point(summary[f][d][name], records[f][d][name], d)
    return out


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
