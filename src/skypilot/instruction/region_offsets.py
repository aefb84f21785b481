"""Lines beside a line or a cell: "the row above row 5", "the 2 rows below row 5" (the band next
to it), "the row just / immediately / directly / right south of row 4", "the column just to the
west of column 6", "the row immediately north of (3, 7)" (the row beside the cell's row), and a
line placed by its distance: "Two columns west of column 9 there's a channel" (column 7),
"Four rows south of (12, 19), along the whole row, there is a platform" (row 15); and a line next to
an edge line: "the row just above the bottom row" (row 1), "the column next to the west edge" (column
1), "the column immediately inside the east boundary" (a word of no side points into the field from an
edge; beside a line in the middle it says no side and is refused as before).

A count with no article that opens a clause and is followed by what lies there ("... there is",
"... is", "... runs", ", ...") is a distance, as in "two miles west of the town is a lake": the one
line that far away. Said any other way ("avoid the two columns west of column 9", "two columns
west of column 9 are muddy") it is the band of that many lines next to the line, as before."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon_marks import CLAUSE_ENDS
from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_words import _BARE_RELATIVE, _RELATIVE
from skypilot.regions import Region, RegionError

_CLOSE = {"just", "immediately", "directly", "right", "straight"}  # "the row just south of row 4": the next one
_COMPASS = {"north", "south", "east", "west"}
# side-less words of nearness: "the column next to the west edge" is the one inside it (an edge has one side in the field)
# ("beside" reaches here as "besides": the typo pass folds a real word into its inflection)
_NEXT = {"next": "to", "adjacent": "to", "beside": "", "besides": "", "alongside": "", "inside": "", "bordering": "",
         "abutting": ""}
_WHAT_LIES = {"there", "there's", "theres", "is", "lies", "runs", "stands", "sits", "you", "we", ",", "has"}


class _OffsetForms(_ReaderBase):
    """Lines next to a line or a cell's line, and a line at a distance from one."""

    def _line_beside(self, axis: str, k: int, count: int = 1, at: int = -1) -> tuple[Region, int] | None:
        """The ``count`` lines of ``axis`` next to the line (or the cell) after the direction at
        ``k``; the one line ``count`` away where the count at ``at`` says a distance (module
        docstring); None where no direction and line follow."""
        t = self.tok
        k += t(k) in _CLOSE and (t(k + 1) in _RELATIVE or t(k + 1) in _NEXT or t(k + 1) == "to")  # never "right of column 3"
        if t(k) in _NEXT:
            return self._line_inside_edge(axis, k, count)
        to = t(k) == "to" and t(k + 1) == "the" and t(k + 2) in _RELATIVE and t(k + 3) == "of"  # "just to the west of"
        k += 2 * to
        if t(k) not in _RELATIVE or t(k) in ("beyond", "past"):
            return None
        j = k + 1 + (t(k + 1) in ("of", "from"))
        if j == k + 1 and t(k) not in _BARE_RELATIVE:
            return None
        want, op = _RELATIVE[t(k)]
        line = self._line_of(axis, j + (t(j) == "the"))
        if line is None or want not in ("", axis):
            return None
        n, end = line
        near = count if at >= 0 and self._distance(at, end) else 1  # a distance: the one line that far
        lo, hi = (n + near, n + count) if op == ">" else (n - count, n - near)
        if lo < 0 or hi >= (self.h if axis == "y" else self.w):
            noun = "row" if axis == "y" else "column"
            lines, rel = (f"{count} {noun}s" if count > 1 else f"a {noun}"), t(k) + " of" * (t(k) in _COMPASS)
            raise RegionError(f"there {'are' if count > 1 else 'is'} not {lines} {rel} {noun} {n} on this field")
        return (R.rows if axis == "y" else R.columns)(lo, hi, self.w, self.h), end

    def _line_inside_edge(self, axis: str, k: int, count: int) -> tuple[Region, int] | None:
        """The ``count`` lines of ``axis`` inside the edge line said after the side-less word at ``k``
        ("next to the west edge": column 1); None where no edge line of that axis follows."""
        t = self.tok
        j = k + 1 + (_NEXT[t(k)] != "" and t(k + 1) == _NEXT[t(k)])
        if _NEXT[t(k)] and j == k + 1:
            return None  # "next the row": not this form
        line = self._edge_line_of(axis, j)
        if line is None:
            return None
        n, end = line
        size = self.h if axis == "y" else self.w
        lo, hi = (1, count) if n == 0 else (size - 1 - count, size - 2)
        if lo < 0 or hi >= size or lo > hi:
            raise RegionError(f"there are not {count} lines inside the edge on this field")
        return (R.rows if axis == "y" else R.columns)(lo, hi, self.w, self.h), end

    def _edge_line_of(self, axis: str, j: int) -> tuple[int, int] | None:
        """The number of the edge line of ``axis`` said at ``j`` ("the bottom row", "the west edge",
        "the easternmost column") and the index after it, or None: the region reader reads it, and
        only a whole first or last line of that axis counts."""
        got = self._lines_at(j)
        if got is None:
            return None
        region, end = got
        size = self.h if axis == "y" else self.w
        for n in (0, size - 1):
            line = (R.rows if axis == "y" else R.columns)(n, n, self.w, self.h)
            if region.cells == line.cells:
                end += _line_said_again(self.tok(end), axis)  # "the western edge column": the line said again
                return n, end
        return None

    def _line_of(self, axis: str, j: int) -> tuple[int, int] | None:
        """The number of the line of ``axis`` at ``j``: a line of that axis ("row 4", "y = 4"), an
        edge line ("the bottom row", "the west edge"), or a cell's coordinate ("(12, 19)" is row
        19); (number, next index) or None."""
        line_axis, n, end = self.axis_value(j)
        if n is not None and line_axis == axis:
            return n, end
        edge = self._edge_line_of(axis, j) if not line_axis and self.tok(j) not in ("(", "[", "{", "<") else None
        if edge is not None:
            return edge
        cell = self.cell(j) if not line_axis else None
        if cell is None:
            return None
        (x, y), end = cell
        return (y if axis == "y" else x), end

    def _distance(self, at: int, end: int) -> bool:
        """Whether the count at ``at`` is a distance: no article before it, at a clause's opening,
        and what lies there said after the line ending at ``end``."""
        t = self.tok
        return t(at - 1) in CLAUSE_ENDS and t(end) in _WHAT_LIES and not (t(end) == "," and t(end + 1) == "and")


def _line_said_again(word: str, axis: str) -> int:
    """1 where ``word`` names a line of ``axis`` once more ("the west edge column"), else 0."""
    return int(word in (("row",) if axis == "y" else ("column", "col")))
