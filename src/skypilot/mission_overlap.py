"""When two places overlap as a row crosses a column (``MissionSpec`` precedence, issue 22):
the smaller region then takes the crossing, as it takes a region inside it."""

from __future__ import annotations

from skypilot.regions import Cell

__all__ = ["crosses"]


def _box(cells: frozenset[Cell]) -> tuple[int, int, int, int] | None:
    """(x0, x1, y0, y1) of ``cells`` where they fill that rectangle, else None."""
    xs = [c[0] for c in cells]
    ys = [c[1] for c in cells]
    box = (min(xs), max(xs), min(ys), max(ys))
    return box if (box[1] - box[0] + 1) * (box[3] - box[2] + 1) == len(cells) else None


def crosses(a: frozenset[Cell], b: frozenset[Cell], overlap: frozenset[Cell]) -> bool:
    """Whether two rectangles cross as a row crosses a column: the shared block is one's width
    by the other's height (or the reverse) and under half of the larger. Parallel bands that overlap
    ("rows 2 to 8 carefully, rows 6 to 12 quickly") or halves sharing a quadrant do not cross."""
    ba, bb, bo = _box(a), _box(b), _box(overlap)
    if ba is None or bb is None or bo is None or 2 * len(overlap) >= max(len(a), len(b)):
        return False
    xa, ya, xb, yb = ba[:2], ba[2:], bb[:2], bb[2:]
    xo, yo = bo[:2], bo[2:]
    return (xo == xb != xa and yo == ya != yb) or (xo == xa != xb and yo == yb != ya)
