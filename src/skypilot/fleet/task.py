"""What a fleet must do on a field: the flyable cells, the cells still to cover, and BFS distances.

The cells to cover are the mission's required cells (every free cell with no spec; the spec's
cover and focus cells with one) that are reachable from some drone without entering a no-fly
cell (``no_fly`` and the spec's avoid regions) and not yet visited. Rapid and skip cells are
never targets; any drone may cross them (and every drone's planner is given the spec, so the
rapid and skip prices hold on every walk).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.fleet.drone import Drone, FleetError, check_fleet
from skypilot.grid import Cell, GridMap
from skypilot.mission import MissionSpec

UNREACHED = -1


@dataclass
class FleetTask:
    """The shared input of every fleet planning step (read-only once built)."""

    grid: GridMap
    coverage: CoverageState
    spec: MissionSpec | None
    drones: list[Drone]
    no_fly: frozenset[Cell]
    fly: np.ndarray  # H x W bool: free and not no-fly
    need: np.ndarray  # H x W bool: cells to cover
    want: np.ndarray  # H x W bool: the mission's required flyable cells, covered or not (drones' cells included)
    _dist: dict[Cell, np.ndarray] = field(default_factory=dict, repr=False)

    @classmethod
    def build(cls, grid: GridMap, coverage: CoverageState | None, spec: MissionSpec | None, drones: list[Drone],
              no_fly: frozenset[Cell] = frozenset()) -> FleetTask:
        check_fleet(drones, grid.is_free)
        coverage = CoverageState.empty(grid) if coverage is None else coverage
        if coverage.visits.shape != grid.obstacles.shape:
            raise FleetError(f"coverage is {coverage.visits.shape[1]} x {coverage.visits.shape[0]} but the map is {grid.width} x {grid.height}")
        blocked = frozenset(no_fly) | (spec.avoid_cells() if spec is not None else frozenset())
        for d in drones:
            if d.start in blocked:
                raise FleetError(f"drone {d.name}: start {d.start} is inside the no-fly zone")
        fly = grid.flyable(blocked)
        want = fly.copy() if spec is None else _mask(grid, spec.required_cells(grid.free_cells())) & fly
        task = cls(grid, coverage, spec, list(drones), blocked, fly, want & ~(coverage.visits > 0), want)
        reach = np.zeros_like(fly)
        for d in drones:
            reach |= task.distances(d.start) >= 0
            task.need[d.start[1], d.start[0]] = False  # a drone's own cell is covered as it stands there
        task.need &= reach
        return task

    def distances(self, start: Cell) -> np.ndarray:
        """BFS moves from ``start`` over the flyable cells (H x W int, UNREACHED elsewhere), cached."""
        d = self._dist.get(start)
        if d is None:
            d = bfs(self.fly, start)
            self._dist[start] = d
        return d

    def need_cells(self) -> list[Cell]:
        ys, xs = np.nonzero(self.need)
        return [(int(x), int(y)) for y, x in zip(ys, xs)]


def _mask(grid: GridMap, cells: frozenset[Cell]) -> np.ndarray:
    m = np.zeros(grid.obstacles.shape, dtype=bool)
    for x, y in cells:
        m[y, x] = True
    return m


def bfs(fly: np.ndarray, start: Cell) -> np.ndarray:
    """4-connected BFS distances over ``fly`` from ``start`` (UNREACHED where not reached)."""
    H, W = fly.shape
    dist = np.full((H, W), UNREACHED, dtype=np.int64)
    if not fly[start[1], start[0]]:
        return dist
    dist[start[1], start[0]] = 0
    q = deque([start])
    dl = dist  # local alias for speed
    while q:
        x, y = q.popleft()
        nd = dl[y, x] + 1
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < W and 0 <= ny < H and fly[ny, nx] and dl[ny, nx] == UNREACHED:
                dl[ny, nx] = nd
                q.append((nx, ny))
    return dist
