"""Cells by conditions on their coordinates, written as a mathematician writes them: one-sided
("x < 3", "y ≥ 7", "4 < y", "x is at most 3"), chained ("3 < x < 8", "5 ≤ x ≤ 9"), intervals
("x in [2, 5]", "y ∈ [6, 8)": "[" / "]" hold their end, "(" / ")" do not).

Two conditions on the two axes hold together, never as the union of two places: "5 ≤ x ≤ 9,
5 ≤ y ≤ 9" (a comma between conditions, as in "x 1-4, y 2-6"), "the cells with x < 3 and y < 3",
"region where y ≥ 12 and x ≥ 20" (after a word that introduces conditions: with / where / whose /
such that / for which), "2 <= x <= 5 and 3 <= y <= 6" (two bounded ranges). Two one-sided
conditions joined by a bare "and" with no such word ("skip x < 3 and y > 8") are left to the list
reader (two places). A chain whose signs point opposite ways, or a condition no cell meets, is
refused (RegionError), never guessed."""

from __future__ import annotations

from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_words import _COMPARE_WORDS, _num, _Pass, _Result
from skypilot.regions import Region, RegionError

_AXES = {"x": "x", "y": "y", "easting": "x", "northing": "y"}
_SIGNS = {"≤": "<=", "⩽": "<=", "≦": "<=", "≥": ">=", "⩾": ">=", "≧": ">="}
_MEMBER = {"in", "∈", "within"}
_FLIP = {"<": ">", "<=": ">=", ">": "<", ">=": "<="}
# words that introduce conditions on a cell: what follows them holds for every cell meant
_CONDITION_WORDS = {"with", "where", "wherever", "whose", "which", "that", "if", "when", "having", "satisfying", "for",
                    "cells", "region", "zone", "area", "set", "part", "block", "square", "rectangle", "box", "strip"}
_AND = {"and", "&", "∧", "&&"}
_Bounds = tuple[str, int, int, int, str]  # axis, lowest and highest value held, next index, as said


class _ConditionForms(_ReaderBase):
    """Conditions on x and y, alone or two together."""

    def _read_condition(self, j: int) -> _Result | _Pass:
        """The cells meeting the condition(s) at ``j``; NEXT where no condition starts there."""
        first = self._condition_at(j)
        if first is None:
            return _Pass.NEXT
        axis, lo, hi, k, _ = first
        region = self._bounded(first)
        link = self.tok(k)
        second = self._condition_at(k + 1) if link in _AND | {","} else None
        if second is None or second[0] == axis:
            return region, k
        bounded = all(self._two_sided(b) for b in (first, second))
        if link != "," and not bounded and not self._introduced(j):
            return region, k  # "skip x < 3 and y > 8": two places, read as a list
        other = self._bounded(second)
        cut = region.cells & other.cells
        if not cut:
            raise RegionError(f"no cell has both {region.name} and {other.name} on this field")
        return Region(f"the cells with {region.name} and {other.name}", cut), second[3]

    def _introduced(self, j: int) -> bool:
        """Whether a word that introduces conditions stands right before ``j`` ("cells with",
        "where", "for which", "such that")."""
        t = self.tok
        return t(j - 1) in _CONDITION_WORDS or (t(j - 2), t(j - 1)) == ("such", "that")

    def _two_sided(self, bounds: _Bounds) -> bool:
        axis, lo, hi, _, _ = bounds
        return lo > 0 and hi < (self.w if axis == "x" else self.h) - 1

    def _bounded(self, bounds: _Bounds) -> Region:
        """The lines of ``bounds`` (already cut to the field), named as said."""
        axis, lo, hi, _, said = bounds
        return Region(said, self._axis_region(axis, lo, hi).cells)

    def _condition_at(self, j: int) -> _Bounds | None:
        """One condition at ``j``: (axis, lo, hi, next index) with ``lo..hi`` cut to the field."""
        t = self.tok
        n = self._number(j)
        if n is not None:  # "3 < x < 8", "4 < y"
            op, k = self._sign(j + 1)
            axis = _AXES.get(t(k), "")
            if not op or not axis:
                return None
            bounds = self._clip(axis, _FLIP[op], n, k + 1)
            op2, k2 = self._sign(k + 1)
            m = self._number(k2) if op2 else None
            if m is None:
                return bounds
            if op2[0] != op[0]:
                raise RegionError(f"'{n} {op} {axis} {op2} {m}' points both ways; say e.g. '{n} < {axis} < {m}'")
            other = self._clip(axis, op2, m, k2 + 1)
            return self._clip_both(axis, max(bounds[1], other[1]), min(bounds[2], other[2]), k2 + 1,
                                   f"{n} {op} {axis} {op2} {m}")
        axis = _AXES.get(t(j), "")
        if not axis:
            return None
        k = j + 1 + (t(j + 1) in ("is", "are", "values", "value"))
        op, k2 = self._sign(k)
        if op:
            m = self._number(k2)
            return self._clip(axis, op, m, k2 + 1) if m is not None else None
        if t(j + 1) in _MEMBER:
            return self._member(axis, j + 2)
        return None

    def _sign(self, k: int) -> tuple[str, int]:
        """A comparison at ``k`` ("<", "<=", "≤", "=<", "less than", "at least"): (op, next index);
        ("", k) where none."""
        t = self.tok
        a = t(k)
        if a in _SIGNS:
            return _SIGNS[a], k + 1
        if a in ("<", ">"):
            return (a + "=", k + 2) if t(k + 1) == "=" else (a, k + 1)
        if a == "=" and t(k + 1) in ("<", ">"):
            return t(k + 1) + "=", k + 2
        for words, op in _COMPARE_WORDS:
            if tuple(t(k + i) for i in range(len(words))) == words:
                return op, k + len(words)
        return "", k

    def _member(self, axis: str, k: int) -> _Bounds | None:
        """"[2, 5]", "(2, 6)" or "[6, 8)" after "x in" at ``k`` (braces are read as brackets)."""
        t = self.tok
        lo, hi = self._number(k + 1), self._number(k + 3)
        if t(k) not in ("[", "(") or t(k + 2) not in (",", ";", "-", "to") or t(k + 4) not in ("]", ")"):
            return None
        if lo is None or hi is None:
            return None
        said = f"{axis} in {t(k)}{lo}, {hi}{t(k + 4)}"
        return self._clip_both(axis, lo + (t(k) == "("), hi - (t(k + 4) == ")"), k + 5, said)

    def _clip(self, axis: str, op: str, n: int, k: int) -> _Bounds:
        """``axis op n`` as the lines it holds, cut to the field."""
        far = (self.w if axis == "x" else self.h) - 1
        lo, hi = {">": (n + 1, far), ">=": (n, far), "<": (0, n - 1), "<=": (0, n)}[op]
        return self._clip_both(axis, lo, hi, k, f"{axis} {op} {n}")

    def _clip_both(self, axis: str, lo: int, hi: int, k: int, said: str) -> _Bounds:
        far = (self.w if axis == "x" else self.h) - 1
        if max(lo, 0) > min(hi, far):
            raise RegionError(f"no cell has {said} on a {self.w} x {self.h} field")
        return axis, max(lo, 0), min(hi, far), k, said

    def _number(self, k: int) -> int | None:
        return _num(self.t[k]) if 0 <= k < len(self.t) else None
