"""Cells said as bare pairs of numbers, x then y, with no brackets or comma between the two:
"the tents are at 2 9, 3 9 and 4 9", "skip 6 6 and 7 6", "cells 1 1 and 1 2".

A lone "2 9" is read by the cell reader only after a word that says a cell follows ("at",
"cell"); a list of two or more such pairs joined by "," / "and" is cells wherever it stands: no
other reading has two numbers side by side, again and again. A pair beside a third number
("2 9 4"), a range word ("2 9 to 4 9") or a size ("3 by 3") is no pair: the list stops, and a
list of one is left to the other readers."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_words import _num, _Pass, _Result
from skypilot.regions import Cell

__all__ = ["_PairForms"]

_LEADS = {"at", "cell", "cells", "square", "squares"}
_NOT_AFTER = {"-", "to", "through", "thru", "until", "till", "by", "x", "times", "."}


class _PairForms(_ReaderBase):
    """Lists of cells said as bare number pairs."""

    def _pair(self, k: int) -> tuple[Cell, int] | None:
        """The cell "x y" at ``k`` (two numbers side by side), or None."""
        x = _num(self.t[k]) if k < len(self.t) else None
        y = _num(self.t[k + 1]) if k + 1 < len(self.t) else None
        if x is None or y is None or (k + 2 < len(self.t) and _num(self.t[k + 2]) is not None):
            return None
        if self.tok(k + 2) in _NOT_AFTER or self.tok(k - 1) in _NOT_AFTER or (k > 0 and _num(self.t[k - 1]) is not None):
            return None
        return (x, y), k + 2

    def _read_pair_list(self, j: int) -> _Result | _Pass:
        """"2 9, 3 9 and 4 9" (after "at" / "cells" too): the cells, with the index after them."""
        k = j + (self.tok(j) in _LEADS)
        first = self._pair(k)
        if first is None:
            return _Pass.NEXT
        cells, k = [first[0]], first[1]
        while self.tok(k) in (",", "and", "&"):
            n = k + 1 + (self.tok(k) == "," and self.tok(k + 1) == "and")
            nxt = self._pair(n)
            if nxt is None:
                break
            cells.append(nxt[0])
            k = nxt[1]
        if len(cells) < 2:
            return _Pass.NEXT
        return R.cells_region(cells, self.w, self.h), k
