"""Named regions of a ``width x height`` field: the nouns of an operator's instruction.

A :class:`Region` is a readable name plus a frozenset of cells ``(x, y)`` (x east / column,
y north / row counted from the south edge, see docs/architecture.md). Everything here works from the
field size alone, so the parser does not need a map; obstacles are applied later.

Quadrants follow docs/architecture.md: I = top-right (north-east), II = top-left, III = bottom-left,
IV = bottom-right. On an odd side the middle row / column belongs to the bottom / left half
(the same split everywhere), so halves and quadrants never overlap.

Every constructor raises :class:`RegionError` (a refused input, ``skypilot.errors``) for a region that lies
outside the field, instead of clipping it silently: an operator who says "(12, 3)" on a
10 x 10 field has made a mistake we must report, not guess around.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from skypilot.errors import RefusedInputError

Cell = tuple[int, int]

# Largest side we accept: keeps "everything" on a hostile field size from eating memory.
MAX_SIDE = 256

QUADRANT_NAMES = {1: "I", 2: "II", 3: "III", 4: "IV"}
QUADRANT_PLACES = {1: "top-right", 2: "top-left", 3: "bottom-left", 4: "bottom-right"}
SIDES = ("north", "south", "east", "west")
_SIDE_WORD = {"north": "top", "south": "bottom", "east": "right", "west": "left"}


class RegionError(RefusedInputError):
    """A region that does not exist on this field (out of bounds, empty, malformed)."""


@dataclass(frozen=True)
class Region:
    """A named set of cells. ``name`` is what we echo to the operator."""

    name: str
    cells: frozenset[Cell]

    def __contains__(self, cell: object) -> bool:
        return cell in self.cells

    def __len__(self) -> int:
        return len(self.cells)

    def __iter__(self):
        return iter(sorted(self.cells))

    def sorted_cells(self) -> list[Cell]:
        """Cells in a stable order (south to north, west to east) for JSON and printing."""
        return sorted(self.cells, key=lambda c: (c[1], c[0]))

    def to_dict(self) -> dict:
        return {"name": self.name, "cells": [[x, y] for x, y in self.sorted_cells()]}

    @classmethod
    def from_dict(cls, data: object, width: int, height: int) -> Region:
        if not isinstance(data, dict) or not isinstance(data.get("name"), str):
            raise RegionError("a region must be an object with a string 'name' and 'cells'")
        raw = data.get("cells")
        if not isinstance(raw, list):
            raise RegionError(f"region {data['name']!r}: 'cells' must be a list of [x, y]")
        cells = []
        for item in raw:
            if (
                not isinstance(item, (list, tuple))
                or len(item) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) for v in item)
            ):
                raise RegionError(f"region {data['name']!r}: bad cell {item!r}, expected [x, y] integers")
            cells.append((item[0], item[1]))
        return cells_region(cells, width, height, name=data["name"])

    def minus(self, other: Iterable[Cell], suffix: str) -> Region:
        """This region without ``other``; the name says why it shrank."""
        rest = self.cells - frozenset(other)
        return self if rest == self.cells else Region(f"{self.name} {suffix}", rest)


# --- field -----------------------------------------------------------------------------------
def check_field(width: int, height: int) -> None:
    for label, v in (("width", width), ("height", height)):
        if not isinstance(v, int) or isinstance(v, bool):
            raise RegionError(f"field {label} must be an integer, got {v!r}")
        if not 1 <= v <= MAX_SIDE:
            raise RegionError(f"field {label} {v} is outside 1..{MAX_SIDE}")


def in_field(cell: Cell, width: int, height: int) -> bool:
    return 0 <= cell[0] < width and 0 <= cell[1] < height


def _split(n: int) -> int:
    # first index of the upper / right half; the lower / left half keeps the middle of an odd side
    return (n + 1) // 2


def _box(x_range: range, y_range: range) -> frozenset[Cell]:
    return frozenset((x, y) for x in x_range for y in y_range)


def _nonempty(region: Region) -> Region:
    if not region.cells:
        raise RegionError(f"{region.name} is empty on this field")
    return region


def whole(width: int, height: int) -> Region:
    check_field(width, height)
    return Region("the whole field", _box(range(width), range(height)))


def quadrant(n: int, width: int, height: int) -> Region:
    """Quadrant ``n`` in 1..4 (I top-right, II top-left, III bottom-left, IV bottom-right)."""
    check_field(width, height)
    if n not in QUADRANT_NAMES:
        raise RegionError(f"there is no quadrant {n}; quadrants are I to IV")
    mx, my = _split(width), _split(height)
    xs = range(mx, width) if n in (1, 4) else range(0, mx)
    ys = range(my, height) if n in (1, 2) else range(0, my)
    return _nonempty(Region(f"quadrant {QUADRANT_NAMES[n]} ({QUADRANT_PLACES[n]})", _box(xs, ys)))


def half(side: str, width: int, height: int) -> Region:
    """``side`` in north / south / east / west (top / bottom / right / left)."""
    check_field(width, height)
    mx, my = _split(width), _split(height)
    boxes = {
        "north": (range(width), range(my, height)),
        "south": (range(width), range(0, my)),
        "east": (range(mx, width), range(height)),
        "west": (range(0, mx), range(height)),
    }
    if side not in boxes:
        raise RegionError(f"unknown half {side!r}; expected one of {', '.join(SIDES)}")
    return _nonempty(Region(f"the {_SIDE_WORD[side]} half", _box(*boxes[side])))


def center(width: int, height: int) -> Region:
    """The middle of the field: the central half of each side (at least one cell)."""
    check_field(width, height)
    x0, y0 = width // 4, height // 4
    xs = range(x0, max(width - x0, x0 + 1))
    ys = range(y0, max(height - y0, y0 + 1))
    return Region("the centre", _box(xs, ys))


def rows(y0: int, y1: int, width: int, height: int, name: str | None = None) -> Region:
    """Rows ``y0..y1`` inclusive (y counted from the south edge, 0-based)."""
    check_field(width, height)
    lo, hi = sorted((y0, y1))
    for y in (lo, hi):
        if not 0 <= y < height:
            raise RegionError(f"row {y} is outside the field (rows are 0..{height - 1}, 0 = south edge)")
    default = f"row {lo}" if lo == hi else f"rows {lo}-{hi}"
    return Region(name or default, _box(range(width), range(lo, hi + 1)))


def columns(x0: int, x1: int, width: int, height: int, name: str | None = None) -> Region:
    """Columns ``x0..x1`` inclusive (x counted from the west edge, 0-based)."""
    check_field(width, height)
    lo, hi = sorted((x0, x1))
    for x in (lo, hi):
        if not 0 <= x < width:
            raise RegionError(f"column {x} is outside the field (columns are 0..{width - 1}, 0 = west edge)")
    default = f"column {lo}" if lo == hi else f"columns {lo}-{hi}"
    return Region(name or default, _box(range(lo, hi + 1), range(height)))


def half_of(side: str, region: Region) -> Region:
    """The ``side`` half of ``region``'s bounding box, within the region ("the north half of
    column 4"); the lower / left half keeps the middle line of an odd extent, as :func:`half`."""
    if side not in SIDES or not region.cells:
        raise RegionError(f"unknown half {side!r} or empty region {region.name}")
    axis = 1 if side in ("north", "south") else 0
    lo = min(c[axis] for c in region.cells)
    cut = lo + _split(max(c[axis] for c in region.cells) - lo + 1)
    upper = side in ("north", "east")
    cells = frozenset(c for c in region.cells if (c[axis] >= cut) == upper)
    return _nonempty(Region(f"the {_SIDE_WORD[side]} half of {region.name}", cells))


def grow(region: Region, margin: int, width: int, height: int) -> Region:
    """``region`` and every cell within ``margin`` cells of it (diagonals too), on the field:
    "stay two cells away from (4, 4)" avoids the 5 x 5 block around it."""
    check_field(width, height)
    if margin <= 0:
        return region
    # Beyond the field's size a margin reaches no further cell: bounded, so an operator's "keep
    # 100000 away" costs what "keep 10 away" does (V1-K, s22: it held the reader for minutes).
    m = min(margin, max(width, height))
    cells = frozenset((x + dx, y + dy) for x, y in region.cells for dx in range(-m, m + 1)
                      for dy in range(-m, m + 1) if in_field((x + dx, y + dy), width, height))
    return Region(f"{region.name} and {margin} cell{'s' if margin > 1 else ''} around it", cells)


def edge_rows(side: str, count: int, width: int, height: int) -> Region:
    """The ``count`` outermost rows / columns on ``side`` ("the top two rows", "the left column")."""
    check_field(width, height)
    limit = height if side in ("north", "south") else width
    if not 1 <= count <= limit:
        raise RegionError(f"cannot take {count} rows/columns from a side of {limit}")
    what = "row" if side in ("north", "south") else "column"
    label = f"the {_SIDE_WORD[side]} {what}" if count == 1 else f"the {_SIDE_WORD[side]} {count} {what}s"
    if side == "north":
        return rows(height - count, height - 1, width, height, label)
    if side == "south":
        return rows(0, count - 1, width, height, label)
    if side == "east":
        return columns(width - count, width - 1, width, height, label)
    if side == "west":
        return columns(0, count - 1, width, height, label)
    raise RegionError(f"unknown side {side!r}")


_OPS = (">", "<", ">=", "<=")


def beyond(axis: str, op: str, n: int, width: int, height: int) -> Region:
    """Every cell whose ``axis`` (x / y) compares ``op`` (>, <, >=, <=) with ``n``: "north of
    y = 6" is ``beyond("y", ">", 6)``, "west of column 2" is ``beyond("x", "<", 2)``."""
    check_field(width, height)
    if axis not in ("x", "y") or op not in _OPS:
        raise RegionError(f"bad relative range {axis} {op} {n}")
    test = {">": n.__lt__, "<": n.__gt__, ">=": n.__le__, "<=": n.__ge__}[op]
    cells = frozenset((x, y) for x in range(width) for y in range(height) if test(x if axis == "x" else y))
    if not cells:
        raise RegionError(f"no cell has {axis} {op} {n} on a {width} x {height} field")
    return Region(f"{axis} {op} {n}", cells)


CORNERS = {"ne": ("north", "east"), "nw": ("north", "west"), "se": ("south", "east"), "sw": ("south", "west")}


def corner_block(corner: str, nx: int, ny: int, width: int, height: int) -> Region:
    """The ``nx`` (columns) x ``ny`` (rows) block in a corner (ne / nw / se / sw): "the 3 by 3
    block in the top-right corner" is ``corner_block("ne", 3, 3)``."""
    check_field(width, height)
    if corner not in CORNERS or not (1 <= nx <= width and 1 <= ny <= height):
        raise RegionError(f"no {nx} x {ny} block fits in the {corner} corner of a {width} x {height} field")
    ns, ew = CORNERS[corner]
    xs = range(width - nx, width) if ew == "east" else range(0, nx)
    ys = range(height - ny, height) if ns == "north" else range(0, ny)
    return Region(f"the {nx} x {ny} block in the {ns}-{ew} corner", _box(xs, ys))


def cell(c: Cell, width: int, height: int) -> Region:
    check_field(width, height)
    if not in_field(c, width, height):
        raise RegionError(f"cell ({c[0]}, {c[1]}) is outside the {width} x {height} field")
    return Region(f"cell ({c[0]}, {c[1]})", frozenset([c]))


def rectangle(a: Cell, b: Cell, width: int, height: int) -> Region:
    """The inclusive rectangle with corners ``a`` and ``b`` (any two opposite corners)."""
    check_field(width, height)
    for c in (a, b):
        if not in_field(c, width, height):
            raise RegionError(f"corner ({c[0]}, {c[1]}) is outside the {width} x {height} field")
    xa, xb = sorted((a[0], b[0]))
    ya, yb = sorted((a[1], b[1]))
    return Region(f"rectangle ({xa}, {ya})-({xb}, {yb})", _box(range(xa, xb + 1), range(ya, yb + 1)))


def cells_region(cells: Iterable[Cell], width: int, height: int, name: str | None = None) -> Region:
    """Any explicit set of cells, all of which must lie in the field."""
    check_field(width, height)
    out = frozenset(cells)
    bad = sorted(c for c in out if not in_field(c, width, height))
    if bad:
        shown = ", ".join(f"({x}, {y})" for x, y in bad[:5])
        raise RegionError(f"{name or 'region'}: cells {shown} are outside the {width} x {height} field")
    if name is None:
        name = "cells " + ", ".join(f"({x}, {y})" for x, y in sorted(out)[:6]) + (" ..." if len(out) > 6 else "")
    return Region(name, out)


def union(regions: Iterable[Region], name: str | None = None) -> Region:
    regs = list(regions)
    if len(regs) == 1 and name is None:
        return regs[0]
    cells: frozenset[Cell] = frozenset().union(*(r.cells for r in regs))
    if name is None:
        names = list(dict.fromkeys(r.name for r in regs))  # unique, in the order said
        name = " and ".join(names) if len(names) <= 6 else f"{' and '.join(names[:5])} and {len(names) - 5} more"
    return Region(name, cells)
