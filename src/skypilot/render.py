"""Plans as text an operator can read in a terminal: top (north) row first."""

from __future__ import annotations

from collections.abc import Sequence

from skypilot.grid import Cell, GridMap

_ARROWS = {(0, 1): "^", (1, 0): ">", (0, -1): "v", (-1, 0): "<"}


def render_plan(grid: GridMap, start: Cell, cells: Sequence[Cell], no_fly: frozenset[Cell] = frozenset()) -> str:
    """Draw the field: '#' obstacle, 'X' no-fly, 'S' start, arrows the direction each cell is
    left in, 'E' the last cell, '.' free and not on the plan. North is up (row y = height-1 first).
    A cell flown more than once shows its last exit direction; revisits are counted below."""
    marks: dict[Cell, str] = {}
    path = [start, *cells]
    for here, nxt in zip(path, path[1:]):
        marks[here] = _ARROWS.get((nxt[0] - here[0], nxt[1] - here[1]), "?")
    if cells:
        marks[cells[-1]] = "E"
    marks[start] = "S" if not cells else marks.get(start, "S")
    lines = []
    for y in range(grid.height - 1, -1, -1):
        row = []
        for x in range(grid.width):
            c = (x, y)
            if not grid.is_free(c):
                row.append("#")
            elif c in no_fly:
                row.append("X")
            elif c == start:
                row.append("S")
            else:
                row.append(marks.get(c, "."))
        lines.append(f"{y:>3} " + " ".join(row))
    lines.append("    " + " ".join(str(x % 10) for x in range(grid.width)))
    revisits = len(path) - len(set(path))
    lines.append(f"    (north up; S start, E end, arrows = direction of travel; {revisits} revisits)")
    return "\n".join(lines)
