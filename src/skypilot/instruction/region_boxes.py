"""A box named by a noun of one place and the lines of both axes: "the rectangle columns 2 to 4, rows 1
to 3", "the box columns 2-4, rows 1-3", "Area columns 6-8, rows 6-8 is off limits", "the block rows 5-7,
columns 0-2". The noun says one place, so the two ranges cut each other (the cells in both).
Only where the bands are joined by a comma, "by" or "x": "the area rows 5 to 7 and columns 0 to 2" may
as well name both bands, so it is left to the other readers, which read every cell of both (for an
avoid the larger reading is the safe one; session 19 S1, V1's F2: read as the 9-cell crossing, 54 of
the 63 forbidden cells were flown).

Before: "rectangle" / "box" with no corners was refused ("a rectangle needs two corners"), and "the block
rows 5-7, columns 0-2" / "Area columns 6-8, rows 6-8" were read as the two bands together, every cell of
both (the union, far more than the box). Without such a noun, "skip column 0, rows 7 to 9" stays two
places, and "columns 2-4 rows 1-3" the crossing ``region_sides`` reads."""

from __future__ import annotations

from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_cuts import _lines_axis
from skypilot.regions import Region

_BOX_NOUNS = {"rectangle", "box", "block", "area", "zone", "square", "section", "region", "patch", "sector", "rect"}
_LINE_WORDS = {"row", "rows", "column", "columns", "col", "cols"}
_GLUE = {"of", "covering", "spanning", "at", "with", ":", "over"}  # "the box covering columns 2-4, rows 1-3"
_JOIN = {",", "by", "x", "×", ";"}  # never "and": see the module docstring


class _BoxForms(_ReaderBase):
    """A box noun before lines of both axes."""

    def _lines_box(self, j: int) -> tuple[Region, int] | None:
        """The box at ``j`` (a box noun, then lines of one axis and lines of the other) and the index
        after it, or None (module docstring)."""
        t = self.tok
        if t(j) not in _BOX_NOUNS:
            return None
        k = j + 1 + (t(j + 1) in _GLUE)
        if t(k) not in _LINE_WORDS:
            return None
        first = self._lines_at(k)
        if first is None:
            return None
        lines, m = first
        axis = _lines_axis(lines, self.w, self.h)
        if not axis:
            return None
        if t(m) == "and" or (t(m) in _JOIN and t(m + 1) == "and"):
            return None  # "the area rows 5-7 and columns 0-2": "and" may add the second band (docstring)
        m += t(m) in _JOIN
        second = self._lines_at(m) if t(m) in _LINE_WORDS else None
        if second is None or _lines_axis(second[0], self.w, self.h) in ("", axis):
            return None
        cells = lines.cells & second[0].cells
        return Region(f"rectangle {lines.name} by {second[0].name}", cells), second[1]
