"""Lines said to lie between two others: "the row between the ditch at y = 6 and the wall at y = 8" (row 7),
"the column between x = 2 and x = 4" (column 3), "the rows between the road at y=1 and the river at y=6, not
counting either" (rows 2 to 5), "the rows between row 2 and row 5" (rows 2 to 5, as "between rows 2 and 5"
has always read: a range holds its ends).

Each end is a line of the noun's own axis, said bare ("y = 6", "row 6") or as a thing on it ("the ditch at
y = 6", "the fence on column 8", "the hedge row along y=3"). Where the lines meant cannot be told the form is
refused rather than guessed ("which row?"): one row between lines that are not two apart ("the row between
row 2 and row 6": three lie between), rows between two THINGS with no word on whether the things' own lines
are in (the things stand on them: a hedge's row may be meant or not; "not counting either" / "exclusive" /
"inclusive" says it), and a row between two columns. Before, all of these were "which row?" (a line noun
with no number of its own)."""

from __future__ import annotations

from skypilot.instruction.region_offsets import _OffsetForms
from skypilot.regions import Region, RegionError

_ON_LINE = {"at", "on", "along"}  # "the ditch at y = 6", "the fence on column 8", "the track along x = 8"
_THING_WORDS = 4  # words of a thing's name between "the" and its "at": "the old stone boundary wall at"
# what says the two end lines are left out ("not counting either"), or kept ("both included")
_EXCLUSIVE = (("not", "counting", "either"), ("not", "counting", "them"), ("not", "counting", "those"),
              ("not", "including", "either"), ("not", "including", "them"), ("not", "including", "those"),
              ("excluding", "both"), ("excluding", "them"), ("excluding", "either"), ("exclusive",))
_INCLUSIVE = (("both", "included"), ("both", "inclusive"), ("including", "both"), ("including", "them"),
              ("counting", "both"), ("inclusive",))


class _BetweenForms(_OffsetForms):
    """Lines between two lines said bare or by a thing on each."""

    def _line_end(self, axis: str, j: int) -> tuple[int, int, bool] | None:
        """One end at ``j``: (its line, next index, said by a thing on it), or None where no line of
        ``axis`` is said there (a line of the other axis is an error: "the row between x=2 and x=4")."""
        a, n, k = self.axis_value(j)
        thing = False
        if not a and self.tok(j) in ("the", "a", "an"):
            i = next((i for i in range(j + 1, j + 2 + _THING_WORDS) if self.tok(i) in _ON_LINE), 0)
            if not i or not all(self.tok(w).isalpha() for w in range(j + 1, i)) or i == j + 1:
                return None
            a, n, k = self.axis_value(i + 1)
            thing = True
        if not a or n is None:
            return None
        if a != axis:
            raise RegionError(f"a {'row' if axis == 'y' else 'column'} cannot lie between two "
                              f"{'columns' if axis == 'y' else 'rows'}; name it, e.g. 'row 4'")
        return n, k, thing

    def _ends_said(self, k: int) -> tuple[bool | None, int]:
        """Whether the words at ``k`` say the end lines are kept (True), left out (False) or neither
        (None), and the index after them (a comma before them is theirs)."""
        j = k + (self.tok(k) in (",", "("))
        for words, kept in [(w, False) for w in _EXCLUSIVE] + [(w, True) for w in _INCLUSIVE]:
            if tuple(self.tok(j + i) for i in range(len(words))) == words:
                end = j + len(words)
                return kept, end + (self.tok(end) == ")" and self.tok(k) == "(")
        return None, k

    def _lines_between(self, axis: str, k: int) -> tuple[Region, int] | None:
        """"between <line> and <line>" at ``k`` after a line noun (module docstring); None where the
        words after "between" are no two lines of the noun's axis."""
        if self.tok(k) != "between":
            return None
        single = self.tok(k - 1) in ("row", "column", "col")
        first = self._line_end(axis, k + 1)
        if first is None or self.tok(first[1]) not in ("and", "&"):
            return None
        second = self._line_end(axis, first[1] + 1)
        if second is None:
            return None
        lo, hi = sorted((first[0], second[0]))
        kept, end = self._ends_said(second[1])
        noun = "row" if axis == "y" else "column"
        if single:
            if hi - lo != 2 or kept:
                raise RegionError(f"which {noun}? {hi - lo - 1} lie between {lo} and {hi}; name it, e.g. '{noun} {lo + 1}'")
            return self._axis_region(axis, lo + 1, lo + 1), end
        if kept is None and (first[2] or second[2]):
            raise RegionError(f"which {noun}s? say whether the {noun}s of the two things are in, e.g. '{noun}s "
                              f"{lo + 1} to {hi - 1}' or '{noun}s {lo} to {hi}'")
        if kept is False and hi - lo < 2:
            raise RegionError(f"no {noun} lies between {lo} and {hi}")
        return (self._axis_region(axis, lo, hi) if kept is not False else self._axis_region(axis, lo + 1, hi - 1)), end
