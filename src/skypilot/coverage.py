"""Coverage state, the paper's metrics (CR, DR, SR, CSI) and the one hard-constraint validator.

Definitions follow the paper (Sec. V-A), computed over the executed trajectory, start included:

* CR  = |visited free cells| / |free cells|
* DR  = |cells visited more than once| / |visited cells|
* SR  = share of missions with no collision; a mission collides if its trajectory enters an
  obstacle or leaves the map, or jumps (a step that is not one 4-move, so it may cut a corner)
* CSI = CR x SR
* plus path length in moves and moves per free cell (flight time is what operators pay for),
  and ``revisit_rate`` = surplus visits / all visits (the other common "duplicate" measure).
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass

import numpy as np

from skypilot.grid import Cell, GridMap

MAX_FEEDBACK = 12  # the LLM needs the first problems, not a wall of them


@dataclass
class CoverageState:
    """How often each cell has been visited; ``visits[y, x]``, row 0 = south."""

    visits: np.ndarray

    @classmethod
    def empty(cls, grid: GridMap) -> CoverageState:
        return cls(np.zeros((grid.height, grid.width), dtype=np.int32))

    @classmethod
    def from_trajectory(cls, grid: GridMap, trajectory: Sequence[Cell]) -> CoverageState:
        state = cls.empty(grid)
        for c in trajectory:
            state.visit(c)
        return state

    def visit(self, c: Cell) -> None:
        x, y = c
        if 0 <= y < self.visits.shape[0] and 0 <= x < self.visits.shape[1]:
            self.visits[y, x] += 1

    def visited(self, c: Cell) -> bool:
        x, y = c
        return bool(0 <= y < self.visits.shape[0] and 0 <= x < self.visits.shape[1] and self.visits[y, x] > 0)

    def copy(self) -> CoverageState:
        return CoverageState(self.visits.copy())

    def visited_mask(self) -> np.ndarray:
        return self.visits > 0

    def coverage_rate(self, grid: GridMap) -> float:
        free = ~grid.obstacles
        return float((self.visits[free] > 0).sum()) / max(int(free.sum()), 1)


@dataclass(frozen=True)
class CoverageMetrics:
    """Metrics of one trajectory. Rates are fractions in [0, 1] (the benchmark prints %)."""

    coverage_rate: float
    duplicate_rate: float
    success: bool
    path_length: int  # moves
    length_per_free_cell: float
    visited_count: int
    revisited_count: int
    free_count: int
    collisions: int = 0  # steps onto an obstacle or off the map
    jumps: int = 0  # steps that are not a single 4-move
    revisit_rate: float = 0.0

    @property
    def csi(self) -> float:
        """Per-mission CR x SR (0 if this mission collided)."""
        return self.coverage_rate if self.success else 0.0

    def score(self, c1: float = 1.0, c2: float = 1.0, c3: float = 0.0, compliance: float = 0.0) -> float:
        """The paper's reward Q = c1 CR - c2 DR + c3 E, and 0 for an invalid trajectory."""
        return plan_score(self, c1, c2, c3, compliance)

    def as_dict(self) -> dict[str, float | int | bool]:
        return {
            "coverage_rate": self.coverage_rate,
            "duplicate_rate": self.duplicate_rate,
            "success": self.success,
            "csi": self.csi,
            "path_length": self.path_length,
            "length_per_free_cell": self.length_per_free_cell,
            "visited_count": self.visited_count,
            "revisited_count": self.revisited_count,
            "free_count": self.free_count,
            "collisions": self.collisions,
            "jumps": self.jumps,
            "revisit_rate": self.revisit_rate,
        }


def plan_score(m: CoverageMetrics, c1: float = 1.0, c2: float = 1.0, c3: float = 0.0, compliance: float = 0.0) -> float:
    if not m.success:
        return 0.0
    return c1 * m.coverage_rate - c2 * m.duplicate_rate + c3 * compliance


def metrics_from_visits(grid: GridMap, visits: np.ndarray, path_length: int, collisions: int = 0, jumps: int = 0) -> CoverageMetrics:
    """Metrics from a visit-count array (free cells only count)."""
    free = ~grid.obstacles
    v = visits[free]
    visited = int((v > 0).sum())
    revisited = int((v > 1).sum())
    total = int(v.sum())
    n_free = max(grid.free_count, 1)
    return CoverageMetrics(
        coverage_rate=visited / n_free,
        duplicate_rate=revisited / visited if visited else 0.0,
        success=collisions == 0 and jumps == 0,
        path_length=int(path_length),
        length_per_free_cell=path_length / n_free,
        visited_count=visited,
        revisited_count=revisited,
        free_count=grid.free_count,
        collisions=collisions,
        jumps=jumps,
        revisit_rate=(total - visited) / total if total else 0.0,
    )


def evaluate_trajectory(grid: GridMap, trajectory: Sequence[Cell], coverage: CoverageState | None = None) -> CoverageMetrics:
    """Metrics of ``trajectory`` (it INCLUDES the start cell). With ``coverage``, the visits
    already made count too (the trajectory then continues a mission; its first cell is where the
    drone stands and is not visited again)."""
    visits = np.zeros((grid.height, grid.width), dtype=np.int64) if coverage is None else coverage.visits.astype(np.int64)
    collisions = jumps = 0
    prev: Cell | None = None
    for i, c in enumerate(trajectory):
        c = (int(c[0]), int(c[1]))
        if prev is not None and abs(c[0] - prev[0]) + abs(c[1] - prev[1]) != 1:
            jumps += 1
        if not grid.is_free(c):
            collisions += 1
        elif not (i == 0 and coverage is not None):
            visits[c[1], c[0]] += 1
        prev = c
    return metrics_from_visits(grid, visits, max(len(trajectory) - 1, 0), collisions, jumps)


def reachable_coverage_rate(grid: GridMap, trajectory: Sequence[Cell], start: Cell,
                            no_fly: Collection[Cell] = ()) -> float:
    """CR over the free cells a mission can reach: those 4-connected to ``start`` without
    entering ``no_fly`` (an obstacle found in flight may wall some in; no plan can cover them)."""
    reach = grid.reachable_from((int(start[0]), int(start[1])), blocked=no_fly)
    if not reach:
        return 0.0
    flown = {(int(c[0]), int(c[1])) for c in trajectory}
    return len(reach & flown) / len(reach)


def validate_plan(grid: GridMap, start: Cell, cells: Sequence[Cell], no_fly: Collection[Cell] = ()) -> list[str]:
    """Hard constraints of a plan that starts at ``start`` and flies ``cells`` (start NOT
    included). Returns [] when valid, else messages usable as the paper's feedback ``f``, e.g.
    ``path enters no-fly zone at (3, 4)``, ``step 7 jumps from (2, 2) to (4, 2)``. Steps count
    from 1 (step 1 = start -> cells[0])."""
    problems: list[str] = []
    no_fly = set(no_fly)
    s = (int(start[0]), int(start[1]))
    if not grid.in_bounds(s):
        problems.append(f"start {s} is outside the {grid.width} x {grid.height} map")
    elif grid.obstacles[s[1], s[0]]:
        problems.append(f"start {s} is on an obstacle")
    prev = s
    for i, raw in enumerate(cells, start=1):
        try:
            c = (int(raw[0]), int(raw[1]))
        except (TypeError, ValueError, IndexError):
            problems.append(f"step {i} is not a cell (x, y): {raw!r}")
            continue
        if not grid.in_bounds(c):
            problems.append(f"step {i} leaves the map at {c}")
        elif grid.obstacles[c[1], c[0]]:
            problems.append(f"path hits an obstacle at {c} (step {i})")
        elif c in no_fly:
            problems.append(f"path enters no-fly zone at {c} (step {i})")
        if abs(c[0] - prev[0]) + abs(c[1] - prev[1]) != 1:
            what = "stays at" if c == prev else "jumps from"
            problems.append(f"step {i} {what} {prev}" + ("" if c == prev else f" to {c}"))
        prev = c
    if len(problems) > MAX_FEEDBACK:
        problems = problems[:MAX_FEEDBACK] + [f"... and {len(problems) - MAX_FEEDBACK} more problems"]
    return problems
