"""Grounded plans on large fields: the grid kernel instead of the all-pairs closure.

From ``LARGE_MIN_CELLS`` free cells on, a full-coverage grounded plan (c2 = 0) comes from
``grid_tour`` (C, O(cells) memory; the closure is n^2). Same contract as the closure path:
checked inputs, a 4-connected walk over free, non-no-fly cells covering every reachable
unvisited cell.

A warm replan (the drone flew the walk's head, everything left is still ahead on it) starts
from the remainder and polishes it for ``WARM_BUDGET_S``, never making it longer. A cold plan
searches the field's core, splices pendant trees (dead ends) in as excursions, and runs
``search_threads`` seeded searches at once, keeping the shortest walk (so its CPU time is up
to that many times its wall time). Without the native library, fields the closure fits
(``FALLBACK_MAX_CELLS``) use the closure search; bigger ones are refused with the reason.
Method and figures: docs/large_fields.md.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import ndimage

from skypilot.coverage import CoverageState, metrics_from_visits
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridError, GridMap, check_start
from skypilot.planners import grid_tour
from skypilot.planners.base import Plan
from skypilot.planners.effort import anytime, report_cap
from skypilot.planners.pendant import pendant_trees
from skypilot.planners.problem import check_reachable

LARGE_MIN_CELLS = 600  # free cells from which grounded uses the grid kernel (10 x 10 .. 24 x 24: the closure search;
# at 32 x 32 the kernel's walks were already shorter, measured: 0.7-2.6 % over LKH-3 against 2.7-3.6 %)
FALLBACK_MAX_CELLS = 7000  # without the kernel: the closure search up to here (its n^2 memory), an error beyond
WARM_BUDGET_S = 0.004  # polish of a warm-started replan
WARM_MAX_SKIP = 8  # the drone may be this many cells along the old walk for it to be reused
# a fixed effort (the default; anytime only with an explicit time_budget_s): kicks per 100 cells the
# kernel searches are the planner's large_kicks (search_nodes set: its effort_kicks, 300); a warm replan
# polishes with WARM_EFFORT_SHARE of effort_kicks (about what its 4 ms hold)
WARM_EFFORT_SHARE = 0.5
DEFAULT_SEARCHES = 2  # a fixed effort's cold plan: the shorter of 2 searches (seeds seed, seed + 1)
CAP_FACTOR = 16.0  # a fixed effort's wall-clock cap: at least this many times cold_budget_s (a starved process; 10 x 10: effort_cap_s, 5 s, ~45 x a c2 plan)
_FOUR = ndimage.generate_binary_structure(2, 1)
_log = logging.getLogger(__name__)
_warned = False


def cold_budget_s(cells: int, field_cells: int | None = None, free: int | None = None) -> float:
    """Seconds for a cold plan's set-up and search over ``cells`` cells to cover: 0.15 s at
    32 x 32, 0.28 s at 64 x 64, 0.93 s at 100 x 100 (15 % obstacles), at most 4.2 s (200 x 200).
    Expanding the walk and scoring it follow (0.005-0.03 s at 100 x 100, 0.1-0.2 s at
    200 x 200), so whole plans stay under 0.3 s, 1 s and 5 s there. With the field's size
    (``field_cells`` = width x height) and its ``free`` cells, a field with more obstacles gets
    the time of a 15 % field of its size (scaled by the share still to cover): fewer cells but
    more transits, and the same plan-time target (measured: 30 % fields gain the most from time)."""
    eff = float(cells)
    if field_cells and free:
        eff *= max(1.0, 0.85 * field_cells / free)
    return float(min(4.2, max(0.93 * (eff / 8500) ** 1.344, min(0.15, 0.15 * eff / 870))))


def cold_threads(planner: Any) -> int:
    """Searches a cold plan runs at once, one a thread: the planner's ``search_threads``, or by
    default ``DEFAULT_SEARCHES`` at a fixed effort (on any machine: the searches, not the cores,
    make the plan; on one core they share it) and, in an anytime search, 2 where the process may
    use 2 cores (``grid_tour.default_threads``). Not by the load. ``search_threads=1`` halves a
    cold plan's CPU (another plan, as reproducible)."""
    n = getattr(planner, "search_threads", None)
    if n is not None:
        return grid_tour.check_threads(n, "search_threads")
    return grid_tour.default_threads() if anytime(planner) else DEFAULT_SEARCHES


@dataclass
class WarmWalk:
    """The last large-field plan: what a replan may continue."""

    grid: GridMap
    no_fly: frozenset[Cell]
    flat: np.ndarray  # start first, then the flown cells, as y * W + x


def applies(planner: Any, grid: GridMap, spec: Any) -> bool:
    """A large field and a plain full-coverage request (c2 = 0, no DR budget, no spec)."""
    return (grid.free_count >= LARGE_MIN_CELLS and getattr(planner, "c2", 0) == 0 and getattr(planner, "c1", 1) > 0
            and getattr(planner, "dr_budget", None) is None and spec is None)


def plan_large(planner: Any, grid: GridMap, coverage: CoverageState | None, start: Cell, spec: Any, horizon: int | None,
               no_fly: frozenset[Cell], t0: float | None = None) -> Plan | None:
    """The large-field plan for a GroundedPlanner, or None when the closure path should answer
    (not a large field, or the kernel is missing on a field the closure fits)."""
    global _warned
    if not applies(planner, grid, spec):
        return None
    t0 = time.perf_counter() if t0 is None else t0
    if not grid_tour.available():
        if grid.free_count <= FALLBACK_MAX_CELLS:
            if not _warned:
                _warned = True
                _log.warning("large field without the native grid kernel: the closure search plans it (slower; run scripts/build_native.sh)")
            return None
        raise GridError(f"a {grid.width} x {grid.height} field with {grid.free_count} free cells needs the native grid kernel "
                        "(src/skypilot/native/lib missing: run scripts/build_native.sh)")
    if horizon is not None and horizon < 1:
        raise RefusedInputError(f"horizon must be at least 1 cell, got {horizon}")
    start = check_start(grid, start)
    no_fly = frozenset((int(x), int(y)) for x, y in no_fly if grid.in_bounds((int(x), int(y))))
    if start in no_fly:
        raise GridError(f"start {start} is inside the no-fly zone")
    if coverage is None:
        coverage = CoverageState.empty(grid)
    elif coverage.visits.shape != grid.obstacles.shape:
        raise GridError(f"coverage is {coverage.visits.shape[1]} x {coverage.visits.shape[0]} but the map is {grid.width} x {grid.height}")
    if not planner.allow_unreachable:
        check_reachable(grid, start)
    fly = grid.flyable(no_fly)
    labels, _ = ndimage.label(fly, structure=_FOUR)
    comp = labels == labels[start[1], start[0]]
    visited = coverage.visits > 0
    need = comp & ~visited
    need[start[1], start[0]] = False
    cut_off = int((fly & ~comp & ~visited).sum())  # free cells the no-fly zone separates from the start
    memo = planner._memo
    warm = _warm_remainder(memo.get("large_grid"), grid, no_fly, start, need)
    handle = grid_tour.grid_handle(grid, no_fly)
    assert handle is not None  # available() was checked
    flat, stats, capped = _search(planner, handle, comp, need, visited, start, warm, grid)
    walk = grid_tour.GridWalk(flat, grid.width).cells()
    memo.clear()  # the closure path's memo does not describe this walk
    s_idx = start[1] * grid.width + start[0]
    memo["large_grid"] = WarmWalk(grid, no_fly, np.concatenate(([s_idx], flat)).astype(np.int32))
    visits = coverage.visits.astype(np.int64)
    if visits[start[1], start[0]] == 0:
        visits[start[1], start[0]] = 1
    visits += np.bincount(flat, minlength=visits.size).reshape(visits.shape)
    m = metrics_from_visits(grid, visits, len(walk))
    label = "kept the previous walk, polished" if warm is not None else "shortest covering walk found (large-field search)"
    if not walk:
        label = "nothing left to cover"
    why = f"{label}: {len(walk)} moves, CR {m.coverage_rate:.1%}, DR {m.duplicate_rate:.1%}"
    if cut_off > 0:
        why += f"; {cut_off} free cell(s) cut off by the no-fly zone"
    plan = Plan(
        cells=list(walk) if horizon is None else list(walk[:horizon]),
        planner=planner.name,
        latency_s=time.perf_counter() - t0,
        predicted_coverage_rate=m.coverage_rate,
        predicted_duplicate_rate=m.duplicate_rate,
        score=float(planner.c1 * m.coverage_rate),
        explanation=why,
        start=start,
        extras={"walk_length": len(walk), "c1": planner.c1, "c2": planner.c2, "search": "grid_tour", "warm": warm is not None,
                "previous_remainder": None if warm is None else len(warm) - 1, **{f"grid_{k}": v for k, v in stats.items()},
                "effort": "anytime" if anytime(planner) else "fixed", **({} if capped is None else {"search_capped": False})},
    )
    return report_cap(plan, float(stats.get("cap_s", 0.0))) if capped else plan


def _search(planner: Any, handle: grid_tour.GridHandle, comp: np.ndarray, need: np.ndarray, visited: np.ndarray, start: Cell,
            warm: np.ndarray | None, grid: GridMap) -> tuple[np.ndarray, dict[str, Any], bool | None]:
    """The walk (flat cells, the start excluded), the kernel's stats and whether the safety cap
    cut a fixed-effort search (None: an anytime search). A warm replan polishes the previous
    remainder; a cold plan searches the core only (``pendant``: the trees hanging off it are
    flown as excursions spliced in afterwards, 2 moves a cell)."""
    cells_left = int(need.sum())
    fixed = not anytime(planner)
    if warm is not None:
        effort = _search_effort(planner, True, cells_left, grid)
        began = time.perf_counter()
        result = grid_tour.covering_walk(handle, need, start, effort.budget_s, seed=planner.seed, warm=warm, restarts=0,
                                         threads=1, kicks=effort.kicks)
        capped = _capped(result.stats, effort, time.perf_counter() - began) if fixed else None
        return result.flat, {**result.stats, "cap_s": effort.budget_s}, capped
    trees = pendant_trees(comp, need, start)
    core = int(trees.core_need.sum())
    effort = _search_effort(planner, False, cells_left, grid, search_cells=core)
    stats: dict[str, Any] = {}
    core_walk = np.zeros(0, dtype=np.int32)
    capped = False if fixed else None
    if core:
        began = time.perf_counter()
        result = grid_tour.covering_walk(handle, trees.core_need, start, effort.budget_s, seed=planner.seed, restarts=1,
                                         threads=effort.threads, kicks=effort.kicks)
        core_walk, stats = result.flat, dict(result.stats)
        capped = _capped(stats, effort, time.perf_counter() - began) if fixed else None
    flat = trees.splice(start, core_walk, grid.width, visited)
    stats.update(pendant_cells=trees.cells, core_moves=int(len(core_walk)), cap_s=effort.budget_s)
    return flat, stats, capped


def _capped(stats: dict[str, Any], effort: SearchEffort, seconds: float) -> bool:
    """Whether the clock, not the counts, ended a fixed-effort kernel search: fewer kicks than
    asked on a walk above the lower bound, or a search as long as its cap."""
    short = stats.get("kicks", 0) < effort.kicks and stats.get("searched", 0) > stats.get("nodes", 0) - 1
    return bool(short or seconds >= effort.budget_s)


@dataclass(frozen=True)
class SearchEffort:
    """What one large-field search may spend: seconds (a cap at a fixed effort), threads, kicks."""

    budget_s: float
    threads: int
    kicks: int = grid_tour.KICKS_UNBOUNDED  # time budgets: the clock ends the search (a count: the clock only caps it)


def _search_effort(planner: Any, warm: bool, cells_left: int, grid: GridMap, search_cells: int | None = None) -> SearchEffort:
    """A fixed effort (the default, reproducible as the closure path's): ``large_kicks`` (with
    ``search_nodes``: ``effort_kicks``) per 100 cells the kernel searches (``search_cells``: the core of a cold plan; else ``cells_left``),
    the shortest of ``cold_threads`` walks (each does all the kicks, so the result does not
    depend on the load), the clock only a cap (``effort_cap_s``, at least ``CAP_FACTOR`` x
    ``cold_budget_s``); a warm replan polishes on one thread with ``WARM_EFFORT_SHARE`` of the
    kicks. An anytime search (an explicit ``time_budget_s``): that many seconds cold,
    ``WARM_BUDGET_S`` warm."""
    target = cold_budget_s(cells_left, grid.width * grid.height, grid.free_count)
    if not anytime(planner):
        per_100 = planner.effort_kicks if planner.search_nodes is not None else planner.large_kicks
        kicks = max(1, round(per_100 * (cells_left if search_cells is None else search_cells) / 100))
        cap = max(planner.effort_cap_s, CAP_FACTOR * target)
        if warm:
            return SearchEffort(cap, 1, max(1, round(WARM_EFFORT_SHARE * planner.effort_kicks)))
        return SearchEffort(cap, cold_threads(planner), kicks)
    if warm:
        return SearchEffort(WARM_BUDGET_S, 1)
    return SearchEffort(float(planner.time_budget_s), cold_threads(planner))


def _warm_remainder(prev: WarmWalk | None, grid: GridMap, no_fly: frozenset[Cell], start: Cell, need: np.ndarray) -> np.ndarray | None:
    """The previous walk from the drone's cell on (y * W + x), if the drone is on it (within
    WARM_MAX_SKIP cells of its head) and every cell still to cover lies ahead on it."""
    if prev is None or prev.no_fly != no_fly or not (prev.grid is grid or prev.grid == grid):
        return None
    at = np.flatnonzero(prev.flat[: WARM_MAX_SKIP + 1] == start[1] * grid.width + start[0])
    if at.size == 0:
        return None
    rest = prev.flat[int(at[0]):]
    ahead = np.zeros(need.size, dtype=bool)
    ahead[rest] = True
    if (need.ravel() & ~ahead).any():
        return None
    return rest
