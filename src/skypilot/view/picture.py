"""The coverage grid as the operator sees it: one class per cell, one colour per class.

Classes, highest first (a cell takes the first that applies): an obstacle the radar found that
the prior map lacks (``DETECTED``), a prior obstacle, a no-fly cell, a covered cell, free and
not yet covered. The same codes go to Foxglove (a ``foxglove.Grid`` field) and to the page.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from enum import IntEnum

from skypilot.errors import RefusedInputError

Cell = tuple[int, int]


class CellClass(IntEnum):
    FREE = 0
    COVERED = 1
    NO_FLY = 2
    OBSTACLE = 3
    DETECTED = 4  # an obstacle of the coverage map that the prior map did not have


# RGB, also the page's palette (console.js reads it from the snapshot, never hard-codes it)
COLOURS: dict[CellClass, tuple[int, int, int]] = {
    CellClass.FREE: (236, 239, 241),
    CellClass.COVERED: (129, 199, 132),
    CellClass.NO_FLY: (239, 83, 80),
    CellClass.OBSTACLE: (55, 71, 79),
    CellClass.DETECTED: (255, 152, 0),
}


def classify(width: int, height: int, obstacles: Sequence[bool], visits: Sequence[int],
             prior_obstacles: Sequence[bool] | None = None, no_fly: Collection[Cell] = ()) -> list[int]:
    """Row-major classes (``index = y * width + x``, south row first, as the coverage map).
    ``prior_obstacles`` None: no prior map is known, so no obstacle counts as detected."""
    n = width * height
    if len(obstacles) != n or len(visits) != n:
        raise RefusedInputError(f"coverage grid of {width} x {height} needs {n} cells, got {len(obstacles)} obstacles "
                                f"and {len(visits)} visit counts")
    if prior_obstacles is not None and len(prior_obstacles) != n:
        prior_obstacles = None  # a prior of another size is another field: nothing is "detected"
    avoid = {y * width + x for x, y in no_fly if 0 <= x < width and 0 <= y < height}
    out = []
    for i in range(n):
        if obstacles[i]:
            detected = prior_obstacles is not None and not prior_obstacles[i]
            out.append(int(CellClass.DETECTED if detected else CellClass.OBSTACLE))
        elif i in avoid:
            out.append(int(CellClass.NO_FLY))
        elif visits[i]:
            out.append(int(CellClass.COVERED))
        else:
            out.append(int(CellClass.FREE))
    return out


def rgb_north_up(width: int, height: int, classes: Sequence[int], scale: int = 1) -> bytes:
    """The classes as an RGB8 image, north row first (image rows run top-down), each cell
    ``scale`` x ``scale`` pixels."""
    rows = []
    for y in range(height - 1, -1, -1):
        line = b"".join(bytes(COLOURS[CellClass(classes[y * width + x])]) * scale for x in range(width))
        rows.append(line * scale)
    return b"".join(rows)


def palette() -> dict[str, str]:
    """Class name -> CSS colour, for the page."""
    return {c.name.lower(): "#{:02x}{:02x}{:02x}".format(*COLOURS[c]) for c in CellClass}
