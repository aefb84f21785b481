"""Fractions the side readers cannot place: a middle fraction ("the middle third of the columns",
"the central third of the rows": the lines between the two outer parts) and a fraction said with
a corner ("the NE third", "the top-left third"), which has no one meaning.

A middle fraction whose axis is not said ("search the middle third carefully") is refused, unless
the lines said in apposition after it are that fraction of their axis ("the middle third, columns
10 to 19,"); a corner's fraction is always refused, never read as the centre block or a quadrant."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_words import _Pass, _Result
from skypilot.regions import Region, RegionError

_MIDDLES = {"middle", "central", "centre", "center", "inner"}
_PARTS = {"third": 3, "fifth": 5}  # fractions with one middle part
_AXIS_NOUNS = {"columns": "x", "cols": "x", "rows": "y"}


class _ThirdForms(_ReaderBase):
    """A middle fraction with its axis, and a corner's fraction (refused)."""

    def _read_fraction_part(self, j: int) -> _Result | _Pass:
        """"the middle third of the columns", "the NE third" (refused); NEXT for other words."""
        t = self.tok
        corner = self.corner_at(j)
        if corner is not None and t(corner[1]) in ("third", "thirds", "fifth", "fifths"):
            raise RegionError(f"which part is the {corner[0].upper()} {t(corner[1])}? a {t(corner[1])} lies along one side; "
                              "say e.g. 'the east third' or name the lines, e.g. 'columns 8 to 11'")
        if t(j) not in _MIDDLES or t(j + 1) not in _PARTS:
            return _Pass.NEXT
        k = j + 2
        of = k + (t(k) == "of") + (t(k + 1) == "the" and t(k) == "of")
        axis = _AXIS_NOUNS.get(t(of), "") if of > k else ""
        if axis:
            return self._middle_part(axis, _PARTS[t(j + 1)]), of + 1
        apposed = self._apposed_lines(k, _PARTS[t(j + 1)])
        if apposed is not None:
            return apposed
        raise RegionError(f"the {t(j)} {t(j + 1)} of the rows or of the columns? say e.g. 'the middle {t(j + 1)} "
                          "of the columns' or name the lines, e.g. 'columns 4 to 7'")

    def _middle_part(self, axis: str, parts: int) -> Region:
        n = self.w if axis == "x" else self.h
        if n % parts:
            raise RegionError(f"the middle of {parts} parts of {n} {'columns' if axis == 'x' else 'rows'} is not a "
                              "whole number of them; name them, e.g. 'columns 4 to 7'")
        size = n // parts
        lo = size * (parts // 2)
        region = (R.columns if axis == "x" else R.rows)(lo, lo + size - 1, self.w, self.h)
        return Region(f"the middle {'third' if parts == 3 else 'fifth'} of the {'columns' if axis == 'x' else 'rows'} "
                      f"({region.name})", region.cells)

    def _apposed_lines(self, k: int, parts: int) -> _Result | None:
        """", columns 10 to 19," after "the middle third" at ``k``: those lines where they are the
        middle of ``parts`` parts of their axis (the fraction said); None otherwise (the caller refuses)."""
        if self.tok(k) not in (",", "(", "-", ":"):
            return None
        noun = self.tok(k + 1)
        axis = "x" if noun.startswith(("col", "x")) else "y" if noun.startswith(("row", "y")) else ""
        said = self.read(k + 1) if axis else None
        if said is None or not isinstance(said[0], Region):
            return None
        n = self.w if axis == "x" else self.h
        if n % parts == 0 and said[0].cells == self._middle_part(axis, parts).cells:
            return said[0], said[1]
        return None
