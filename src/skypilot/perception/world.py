"""A world that differs from the prior map: the truth map the simulated radar and vehicle see,
with obstacles the planner's map does not know (a pole, a parked vehicle, a tree)."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.validation import check_cell


def parse_cells(text: str) -> list[Cell]:
    """``"3,4;6,7"`` (or spaces between pairs) -> [(3, 4), (6, 7)]; RefusedInputError naming the bad pair."""
    cells: list[Cell] = []
    for part in text.replace(";", " ").split():
        try:
            x, y = (int(v) for v in part.split(","))
        except ValueError:
            raise RefusedInputError(f"a cell is X,Y integers, got {part!r}") from None
        cells.append((x, y))
    return cells


def flat_cells(flat: Iterable[int]) -> list[Cell]:
    """ROS integer-array parameter form (x0, y0, x1, y1, ...; (-1, -1) = none) -> cells."""
    values = [int(v) for v in flat]
    if len(values) % 2:
        raise RefusedInputError(f"cells need x, y pairs; got {len(values)} numbers")
    return [(values[i], values[i + 1]) for i in range(0, len(values), 2) if (values[i], values[i + 1]) != (-1, -1)]


def with_obstacles(grid: GridMap, cells: Iterable[Cell]) -> GridMap:
    """The map with ``cells`` made obstacles (each checked to be on the map)."""
    obstacles = grid.obstacles.copy()
    for cell in cells:
        x, y = check_cell("unmapped obstacle cell", cell, grid.width, grid.height)
        obstacles[y, x] = True
    return GridMap(obstacles=obstacles, resolution=grid.resolution, origin=grid.origin)


def seed_unmapped(grid: GridMap, count: int, rng: np.random.Generator, start: Cell,
                  keep_clear: int = 1) -> list[Cell]:
    """``count`` free cells to turn into unmapped obstacles, none within ``keep_clear`` cells
    (Chebyshev) of ``start``: the radar must be able to see one before the vehicle is next to it."""
    candidates = [c for c in grid.free_cells() if max(abs(c[0] - start[0]), abs(c[1] - start[1])) > keep_clear]
    if count > len(candidates):
        raise RefusedInputError(f"cannot seed {count} unmapped obstacles: only {len(candidates)} free cells away from the start")
    picks = rng.choice(len(candidates), size=count, replace=False)
    return sorted(candidates[int(i)] for i in picks)


def reachable_free(grid: GridMap, start: Cell, no_fly: Iterable[Cell] = ()) -> set[Cell]:
    """Free cells the vehicle can reach from ``start`` (4-moves, never into ``no_fly``): the
    cells a mission can cover, and what its coverage rate counts."""
    return grid.reachable_from(start, blocked=no_fly)
