"""Coverage tracking from a stream of poses: the coverage map M_t of the paper.

Poses arrive far faster than cells change; a cell is counted once per entry, so hovering in a
cell is one visit and leaving and coming back is a revisit (the paper's DR).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from skypilot.coverage import CoverageMetrics, CoverageState, evaluate_trajectory
from skypilot.grid import Cell, GridMap


def settled_cell(grid: GridMap, x: float, y: float, current: Cell | None, hysteresis_m: float = 0.0) -> Cell:
    """The cell an ENU position counts as in: a new cell only once the position is
    ``hysteresis_m`` inside it, else still ``current``. A fix jittering on a cell border would
    otherwise log an entry, a revisit and an off-course replan for every crossing it did not
    make. The mapper and the planner use the same rule, so they agree on where the vehicle is."""
    res, (ox, oy) = grid.resolution, grid.origin
    cell = (math.floor((x - ox) / res), math.floor((y - oy) / res))
    if current is not None and cell != current and hysteresis_m > 0:
        fx, fy = (x - ox) / res - cell[0], (y - oy) / res - cell[1]  # [0, 1) inside the cell
        h = min(hysteresis_m / res, 0.49)
        if not (h <= fx <= 1 - h and h <= fy <= 1 - h):
            return current
    return cell


@dataclass
class CoverageTracker:
    grid: GridMap
    coverage: CoverageState = field(init=False)
    trajectory: list[Cell] = field(default_factory=list)
    obstacle_entries: int = 0  # poses inside an obstacle cell: a collision, or a bad fix
    out_of_bounds: int = 0

    def __post_init__(self) -> None:
        self.coverage = CoverageState.empty(self.grid)

    def update(self, cell: Cell) -> bool:
        """Feed the vehicle's current cell; True when it entered a new cell."""
        if not self.grid.in_bounds(cell):
            self.out_of_bounds += 1
            return False
        if self.trajectory and self.trajectory[-1] == cell:
            return False
        if not self.grid.is_free(cell):
            self.obstacle_entries += 1
        self.trajectory.append(cell)
        self.coverage.visit(cell)
        return True

    def update_position(self, x: float, y: float, hysteresis_m: float = 0.0) -> bool:
        """Feed an ENU position. A new cell counts only once the position is ``hysteresis_m``
        inside it: a fix jittering on a cell border would otherwise log an entry, a revisit
        and an off-course replan for every crossing it did not make."""
        current = self.trajectory[-1] if self.trajectory else None
        cell = settled_cell(self.grid, x, y, current, hysteresis_m)
        if cell == current:
            return False
        return self.update(cell)

    def reset(self) -> None:
        """Forget the flight so far (new mission over the same field)."""
        self.coverage = CoverageState.empty(self.grid)
        self.trajectory.clear()
        self.obstacle_entries = 0
        self.out_of_bounds = 0

    @property
    def current(self) -> Cell | None:
        return self.trajectory[-1] if self.trajectory else None

    def metrics(self) -> CoverageMetrics | None:
        return evaluate_trajectory(self.grid, self.trajectory) if self.trajectory else None
