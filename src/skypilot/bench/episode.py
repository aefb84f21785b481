"""One Table I episode: the seeded map and start (:func:`episode_map`), one planner's plan on
it scored as the paper defines CR, DR and CSI (:func:`run_one`), the plan digests that tell two
runs apart, and the summary of a row of episodes (:func:`summarise`).
"""

from __future__ import annotations

import hashlib
import json
import statistics
import zlib
from collections.abc import Iterable
from typing import Any

import numpy as np

from skypilot.coverage import evaluate_trajectory
from skypilot.errors import InfeasibleError
from skypilot.grid import Cell, GridMap, generate_map
from skypilot.planners.closure import clear_cache
from skypilot.session import PlanningSession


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
    # Through the planning session, as the node and `skypilot plan` plan (the same planner
    # factory, reachability policy and validator); latency_s is the planner's own time.
    session = PlanningSession(str(params.pop("planner", name)), planner_params=params)  # rows may alias a planner
    session.set_map(grid)
    session.set_pose(start)
    result = session.plan()
    plan = result.plan
    if plan is None:
        raise InfeasibleError(f"no plan on the episode map from {start}: {result.message}")
    wall = plan.latency_s
    m = evaluate_trajectory(grid, [start, *plan.cells])
    rec: dict[str, Any] = {
        "cr": m.coverage_rate,
        "dr": m.duplicate_rate,
        "success": m.success,
        "path_length": m.path_length,
        "length_per_free_cell": m.length_per_free_cell,
        "revisit_rate": m.revisit_rate,
        "latency_s": wall,
        "valid": result.success,  # the session validated it (a failed check leaves success False)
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


__all__ = ["digest_of", "episode_map", "plan_digest", "run_one", "summarise"]
