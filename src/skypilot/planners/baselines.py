"""Classical baselines: boustrophedon ("lawnmower") and nearest-unvisited ("greedy"), both with
BFS transitions on free cells (so, unlike polygon tools, they never cut through obstacles)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.planners.base import Plan
from skypilot.planners.problem import Problem, build_problem, plan_metrics


def finish_plan(name: str, prob: Problem, walk: Sequence[Cell], t0: float, horizon: int | None, label: str, extras: dict[str, Any] | None = None) -> Plan:
    """Score a full walk (start excluded) and cut it to the horizon."""
    if horizon is not None and horizon < 1:
        raise RefusedInputError(f"horizon must be at least 1 cell, got {horizon}")
    m = plan_metrics(prob, walk)
    cells = list(walk) if horizon is None else list(walk[:horizon])
    why = f"{label}: {len(walk)} moves, CR {m.coverage_rate:.1%}, DR {m.duplicate_rate:.1%}"
    if prob.cut_off:
        why += f"; {len(prob.cut_off)} free cell(s) cut off by the no-fly zone"
    return Plan(
        cells=cells,
        planner=name,
        latency_s=time.perf_counter() - t0,
        predicted_coverage_rate=m.coverage_rate,
        predicted_duplicate_rate=m.duplicate_rate,
        score=m.coverage_rate - m.duplicate_rate,
        explanation=why,
        start=prob.start,
        extras={"walk_length": len(walk), **(extras or {})},
    )


def walk_visiting(prob: Problem, order: Sequence[int]) -> list[Cell]:
    """Fly to each closure node of ``order`` in turn by BFS paths, skipping nodes already
    passed on the way (start excluded from the result)."""
    cl = prob.closure
    pending = {int(i) for i in order}
    cur = prob.s
    walk: list[int] = []
    for target in order:
        target = int(target)
        if target not in pending:
            continue
        leg = cl.path(cur, target)
        walk.extend(leg)
        pending.difference_update(leg)
        cur = target
    return [cl.cells[i] for i in walk]


@dataclass
class LawnmowerPlanner:
    """Boustrophedon: serpentine rows (the variant whose first cell is nearest the start),
    BFS paths between consecutive cells."""

    name: str = "lawnmower"
    allow_unreachable: bool = False

    def plan(self, grid: GridMap, coverage: CoverageState | None, start: Cell, spec: Any = None, horizon: int | None = None, no_fly: frozenset[Cell] = frozenset()) -> Plan:
        t0 = time.perf_counter()
        prob = build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        cl = prob.closure
        targets = [int(i) for i in prob.targets]
        best: list[int] = []
        best_d = None
        for bottom_up in (True, False):
            for left_first in (True, False):
                # key is used by the sorted() right below, in the same iteration (B023 is harmless)
                def key(i: int) -> tuple[int, int]:
                    x, y = cl.cells[i]
                    row = y if bottom_up else grid.height - 1 - y  # noqa: B023
                    forward = (row % 2 == 0) == left_first  # noqa: B023
                    return (row, x if forward else -x)

                order = sorted(targets, key=key)
                d = int(cl.dist[prob.s, order[0]]) if order else 0
                if best_d is None or d < best_d:
                    best, best_d = order, d
        return finish_plan(self.name, prob, walk_visiting(prob, best), t0, horizon, "boustrophedon rows with BFS transitions")


@dataclass
class GreedyPlanner:
    """Always fly to the nearest unvisited cell (BFS distance; ties by cell index)."""

    name: str = "greedy"
    allow_unreachable: bool = False

    def plan(self, grid: GridMap, coverage: CoverageState | None, start: Cell, spec: Any = None, horizon: int | None = None, no_fly: frozenset[Cell] = frozenset()) -> Plan:
        t0 = time.perf_counter()
        prob = build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        cl = prob.closure
        left = np.zeros(cl.size, dtype=bool)
        left[prob.targets] = True
        cur = prob.s
        walk: list[int] = []
        while left.any():
            row = np.where(left, cl.dist[cur], np.iinfo(np.int32).max)
            nxt = int(row.argmin())
            leg = cl.path(cur, nxt)
            walk.extend(leg)
            left[leg] = False
            cur = nxt
        return finish_plan(self.name, prob, [cl.cells[i] for i in walk], t0, horizon, "nearest unvisited cell, repeatedly")
