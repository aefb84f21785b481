"""Region forms named by a side or a number: quadrants, edges, halves, strips, fractions,
the outermost rows, rows / columns by number, the centre."""

from __future__ import annotations

import re

from skypilot import regions as R
from skypilot.instruction.lexicon import (
    _COMPASS2,
    _EXTREME,
    _HALF_NOUNS,
    _HORIZ,
    _ORDINALS,
    _QUAD_WORDS,
    _ROMAN,
    _VERT,
)
from skypilot.instruction.region_counted import _MOST_SIDE, _SIDE_OR_THING, _CountedForms
from skypilot.instruction.region_words import (
    _BLOCK_NOUNS,
    _BOTH_EDGES,
    _CORNER_CELL,
    _CORNER_OF_QUAD,
    _DEMONSTRATIVES,
    _STRIP_NOUNS,
    _noun_like,
    _num,
    _Pass,
    _Result,
)
from skypilot.regions import Region, RegionError

# words after which "columns A, rows B" says where a thing is (one place), or that open a clause
_LOCATING = {".", ";", ":", "!", "?", "\n", "in", "at", "is", "are", "on", "within", "inside", "occupies", "occupy",
             "spans", "span", "fills", "fill", "lies", "lie", "sits", "sit", "stands", "stand", "located", "situated"}
_LINE_WORDS = ("row", "rows", "column", "columns", "col", "cols", "x", "y")
_BUILDING_CENTRES = {"visitor", "visitors", "community", "shopping", "town", "city", "leisure", "sports", "garden",
                     "health", "medical", "control", "operations", "command", "data", "call", "training", "test",
                     "distribution", "information", "conference", "rescue", "education", "heritage", "activity",
                     "outdoor", "riding", "equestrian", "recycling", "youth", "day", "arts", "service"}
_SUPERLATIVE = {"lowest": "south", "highest": "north"}  # of rows only: "the lowest row"
# "two-thirds" ("two fifth": a plural the typo pass made singular, or said so)
_FRACTIONS = {"thirds": "third", "quarters": "quarter", "fifths": "fifth", "tenths": "tenth", "third": "third",
              "quarter": "quarter", "fifth": "fifth", "tenth": "tenth"}
_WAY_WORDS = ("up", "down", "right", "left", "over", "across", "all", "the", "way")


class _SideForms(_CountedForms):
    """Quadrants, sides, edges, halves, strips, numbered rows and columns, the centre."""

    def _other_quadrants(self, j: int) -> _Result:
        """"the other two quadrants", "the remaining quadrants": the quadrants not named before ``j``
        (a count said must match; none named before, or all four, is refused)."""
        t = self.tok
        k = j + 1
        count = _num(self.t[k]) if k < len(self.t) else None
        k += count is not None
        if t(k) not in ("quadrants", "quarters"):
            return None
        named: set[int] = set()
        for i in range(j):
            if t(i) in ("other", "remaining"):
                continue
            try:
                r = self._read_quadrant(i)
            except RegionError:
                continue
            if isinstance(r, tuple) and isinstance(r[0], Region):
                named |= {n for n in (1, 2, 3, 4) if R.quadrant(n, self.w, self.h).cells <= r[0].cells}
        others = sorted({1, 2, 3, 4} - named)
        if not named or not others or count is not None and count != len(others):
            raise RegionError("which are the other quadrants? name them, e.g. 'quadrants I and IV'")
        return R.union([R.quadrant(n, self.w, self.h) for n in others]), k + 1

    def _read_quadrant(self, j: int) -> _Result | _Pass:
        """Quadrants by number, name or compass corner."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        if a in ("other", "remaining") and t(j + 1 + (_num(self.t[j + 1]) is not None if j + 1 < len(self.t) else 0)) in (
                "quadrants", "quarters"):
            return self._other_quadrants(j)  # "the other two quadrants"
        # quadrants
        if a in _QUAD_WORDS or a == "q":
            n1 = j + 1 + (t(j + 1) in ("number", "no", "nr", "num", "#", "-"))  # "quadrant number three", "Q-2"
            n1 += n1 > j + 1 and t(n1) == "."
            nums, k = self.quadnums(n1)
            if not nums:
                k = j + 1 + (t(j + 1) in ("in", "at", "on", "to"))
                k += t(k) == "the"
                corner = self.corner_at(k) if k > j + 1 or a in ("quadrant", "quad") else None  # "the quadrant top right"
                if corner is not None:  # "the quadrant in the lower right"
                    return R.quadrant({v: q for q, v in _CORNER_OF_QUAD.items()}[corner[0]], w, h), corner[1]
                if a in ("quarter", "quarters") or t(j - 1) in _DEMONSTRATIVES:
                    return None  # "that quadrant" stands for one said before
                raise RegionError("which quadrant? say I, II, III or IV (I = top-right)")
            return R.union([R.quadrant(n, w, h) for n in nums]), k
        m = re.fullmatch(r"q([1-4]|i{1,3}|iv)", a)
        if m:
            n = int(m.group(1)) if m.group(1).isdigit() else _ROMAN[m.group(1)]
            return R.quadrant(n, w, h), j + 1
        if a in _ORDINALS and t(j + 1) in _QUAD_WORDS:
            return R.quadrant(_ORDINALS[a], w, h), j + 2
        if a in ("ii", "iii", "iv"):  # bare roman numerals; a bare "i" is the pronoun
            return R.quadrant(_ROMAN[a], w, h), j + 1
        if a in ("all", "every", "each") and t(j + 1 + (t(j + 1) == "four")) in _QUAD_WORDS | {"cell", "cells"}:
            return R.whole(w, h), j + 2 + (t(j + 1) == "four")
        # compass quadrants: north-east, top left, upper-right hand corner, NE
        corner = self.corner_at(j)
        if corner is not None and (t(corner[1]) == "cell" or t(corner[1] - 1) == "cell"):
            x, y = _CORNER_CELL[corner[0]]  # "the top-right cell", "the NE corner cell"
            return R.cell((x * (w - 1), y * (h - 1)), w, h), corner[1] + (t(corner[1]) == "cell")
        second = self.corner_at(corner[1] + 1 + (t(corner[1] + 1) == "the")) if corner and t(corner[1]) in ("and", "&") else None
        if corner is not None and second is not None and t(second[1]) in ("cells", "squares"):
            cs = [_CORNER_CELL[c] for c in (corner[0], second[0])]  # "the top-left and top-right corner cells"
            return R.cells_region([(x * (w - 1), y * (h - 1)) for x, y in cs], w, h, "corner cells"), second[1] + 1
        if corner is not None and second is not None and (t(second[1] - 1) == "corners" or t(second[1]) in ("quadrants", "quarters")):
            quads = [{v: q for q, v in _CORNER_OF_QUAD.items()}[c] for c in (corner[0], second[0])]
            end = second[1] + (t(second[1]) in ("quadrants", "quarters"))  # "the top left and bottom right corners"
            return R.union([R.quadrant(n, w, h) for n in quads]), end  # each a quadrant, as one corner said alone is
        if a in _COMPASS2:
            return R.quadrant(_COMPASS2[a][0], w, h), j + 1
        if corner is not None and (a in _VERT or a in _HORIZ or a == "down"):
            k = corner[1] - (t(corner[1] - 1) in ("corner", "corners"))  # "top left", "the down-left quarter"
            k += t(k) == "hand"
            return R.quadrant({v: q for q, v in _CORNER_OF_QUAD.items()}[corner[0]], w, h), k
        return _Pass.NEXT

    def _read_side(self, j: int) -> _Result | _Pass:
        """Edge rows / columns and halves named by their side."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        if a in ("far", "extreme", "very") and (_VERT.get(t(j + 1)) or _HORIZ.get(t(j + 1))) and t(j + 2) in (
                "row", "column", "col", "edge", "side", "end"):
            return self._read_side(j + 1)  # "the far east column", "the far west edge"
        ordinal = (self._ordinal_lines(j) or self._ordinal_list(j) or self._edge_width_later(j) or self._middle_lines(j)
                   or self._both_edges(j) or self._strip_with_width(j) or self._line_on_side(j))
        if ordinal is not None:
            return ordinal
        lead = _num(self.t[j]) if j < len(self.t) else None
        s2 = _VERT.get(t(j + 1)) or _HORIZ.get(t(j + 1)) or _EXTREME.get(t(j + 1))
        if lead is not None and t(j + 1) in ("rows", "columns", "cols", "row", "column") and t(j + 2) in _SIDE_OR_THING:
            # "the two columns on the west side", "the 3 rows at the top", "2 columns furthest east"
            said, k = self._side_after(j + 2, t(j + 1).startswith("row"))
            if said:
                return R.edge_rows(said, lead, w, h), k
        beside = self._line_beside("y" if t(j + 1).startswith("row") else "x", j + 2, lead, j) if lead and t(j + 1) in (
            "rows", "columns", "cols") + ("row", "column") * (lead == 1) else None
        if beside is not None:  # "the 2 rows below row 5"
            return beside
        most = _MOST_SIDE.get(t(j + 2), "") if t(j + 1) == "most" else ""
        if lead and most and t(j + 3) in ("rows", "columns", "cols") and t(j + 3).startswith("row") == (most in ("north", "south")):
            return R.edge_rows(most, lead, w, h), j + 4  # "the two most easterly columns"
        both = self._lines_each_side(j)
        if both is not None:
            return both
        outer = self._outermost_on_side(j)
        if outer is not None:
            return outer
        if lead is not None and s2 and t(j + 2) in ("rows", "columns", "cols", "row", "column"):
            # "the two rightmost columns", "the 3 top rows"
            if t(j + 2).startswith("row") != (s2 in ("north", "south")):
                raise RegionError(f"'{t(j + 1)} {t(j + 2)}' mixes a row or column with the wrong side")
            self.edge_lines = (s2, lead)
            return R.edge_rows(s2, lead, w, h), j + 3
        return self._side_word(j)

    def _side_word(self, j: int) -> _Result | _Pass:
        """Edge rows / columns and halves said by a side word at ``j``: the top row, the left two
        columns, the rightmost column, the top edge, the east third, the north half."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        side = _VERT.get(a) or _HORIZ.get(a) or _EXTREME.get(a)
        rows_next = t(j + 1 + (_num(self.t[j + 1]) is not None if j + 1 < len(self.t) else False)) in ("row", "rows")
        side = side or (_SUPERLATIVE.get(a, "") if rows_next else "")  # "the lowest row", "the highest two rows"
        if side:
            k = j + 1
            k += t(k) == "hand"
            count = _num(self.t[k]) if k < len(self.t) else None
            paired = self._paired_edges(side, count, k) if count is not None else None
            if paired is not None:
                return paired  # "the top five and bottom five rows"
            if count is not None and t(k + 1) in ("rows", "columns", "cols", "row", "column"):
                k += 1
            else:
                count = 1
            noun = t(k)
            if noun in ("row", "rows", "column", "columns", "col", "cols", "edge", "border", "boundary", "perimeter"):
                if noun in ("edge", "border", "boundary", "perimeter"):
                    noun = "row" if side in ("north", "south") else "column"
                want_rows = noun.startswith("row")
                if want_rows != (side in ("north", "south")):
                    raise RegionError(f"'{a} {noun}' mixes a {'row' if want_rows else 'column'} with the wrong side")
                if noun in ("rows", "columns", "cols") and k == j + 1 + (t(j + 1) == "hand"):
                    return self._plural_lines(side, noun, k + 1)  # "the right-hand columns": how many?
                self.edge_side = side if count == 1 and t(j + 1) not in ("1", "one") else ""
                self.edge_lines = (side, count)
                k += t(k) in ("edge", "border", "boundary") and t(k + 1) in (noun, noun + "s")  # "the southern border row"
                apposed = self.edge_apposition(side, k + 1) if count == 1 and t(j + 1) not in ("1", "one") else None
                if apposed is not None:  # "the western edge, the outermost column", "the west edge, the outer four columns"
                    self.edge_side, self.edge_lines = "", (side, apposed[0])
                    return R.edge_rows(side, apposed[0], w, h), apposed[1]
                return R.edge_rows(side, count, w, h), k + 1
            if a in _EXTREME and noun in ("third", "fifth", "quarter", "tenth"):
                return self._side_fraction(side, noun), k + 1  # "the westernmost quarter": never its one edge line
            if a in _EXTREME and noun == "half":
                self.half_side = side
                return R.half(side, w, h), k + 1  # "the northernmost half"
            if a in _EXTREME:
                return R.edge_rows(side, 1, w, h), k
            if noun in _STRIP_NOUNS:
                return self._side_strip(side, noun, k + 1)
            if noun in ("third", "fifth", "quarter", "tenth"):
                return self._side_fraction(side, noun), k + 1
            upper = _num(self.t[k]) if k < len(self.t) else None
            if upper is not None and t(k + 1) in _FRACTIONS:  # "the lower two-thirds": never a half
                return self._side_fraction(side, _FRACTIONS[t(k + 1)], upper), k + 2
            if noun in _HALF_NOUNS:
                self.half_side = side
                return R.half(side, w, h), k + 1
            if self.tok(j - 1) == "the" and noun not in _VERT and noun not in _HORIZ and not _noun_like(noun) and (
                    _num(self.t[k] if k < len(self.t) else None) is None):  # "the top five ...": a count, no half
                self.half_side = side
                return R.half(side, w, h), k  # "the north", "the left" (not "the east third")
            return None
        return _Pass.NEXT

    def _line_on_side(self, j: int) -> tuple[Region, int] | None:
        """"the column on the far left", "the row at the top": one line, its side said after it."""
        if self.tok(j) not in ("row", "column", "col") or self.tok(j + 1) not in _SIDE_OR_THING:
            return None
        said, k = self._side_after(j + 1, self.tok(j) == "row")
        if not said:
            return None
        self.edge_lines = (said, 1)
        return R.edge_rows(said, 1, self.w, self.h), k

    def _plural_lines(self, side: str, noun: str, k: int) -> tuple[Region, int]:
        """"the right-hand columns (10 and 11)": the lines said beside them; how many is never guessed."""
        t = self.tok
        ranges, k2 = self.numlist(k + 1) if t(k) == "(" else ([], k)
        if ranges and t(k2) == ")":  # "(10 and 11)": the numbers of those lines
            make = R.rows if noun.startswith("row") else R.columns
            return R.union([make(lo, hi, self.w, self.h) for lo, hi in ranges]), k2 + 1
        ranges, k2 = self.numlist(k) if k < len(self.t) and _num(self.t[k]) is not None else ([], k)
        if ranges:  # "the top rows 8 and 9": the numbers, only where they are that side's outer lines
            make = R.rows if noun.startswith("row") else R.columns
            said = R.union([make(lo, hi, self.w, self.h) for lo, hi in ranges])
            if said.cells != R.edge_rows(side, len({c[1 if noun.startswith("row") else 0] for c in said.cells}), self.w,
                                         self.h).cells:
                raise RegionError(f"the {side}ern {noun} and the numbers said do not agree; name the {noun} by number alone")
            return said, k2
        if t(k) in ("(", ",", "-", ":"):
            inner = self.read(k + 1)
            if inner is not None and isinstance(inner[0], Region):
                return inner[0], inner[1] + (t(inner[1]) == ")")
        raise RegionError(f"how many {noun} on the {side} side? e.g. 'the two {side}ern {noun}' or '{noun} 8 to 9'")

    def _line_to_line(self, a: str, ranges: list[tuple[int, int]], k: int) -> tuple[list[tuple[int, int]], int]:
        """"column 3 to column 5" is the strip 3..5, never its two ends (a hazard read as two lines
        would leave column 4 flyable)."""
        if len(ranges) != 1 or ranges[0][0] != ranges[0][1]:
            return ranges, k
        # "to", or "up / right / over / all the way (down) to": the words before "to" say only how far
        j = k
        while self.tok(j) in _WAY_WORDS and j - k < 5:
            j += 1
        if self.tok(j) in ("to", "-", "through", "thru", "until", "till") and (j == k or self.tok(j) != "-"):
            step = j - k + 1
        else:
            return ranges, k
        step += self.tok(k + step) == "the"  # "from column 3 to the column 6" (non-native): still the strip
        axis, b, k2 = self.axis_value(k + step)
        if b is None or axis != ("y" if a.startswith("row") else "x") or self.tok(k + step) in ("x", "y"):
            return ranges, k
        return [(min(ranges[0][0], b), max(ranges[0][0], b))], k2

    def _crossing(self, a: str, ranges: list[tuple[int, int]], k: int, j: int) -> tuple[Region, int] | None:
        """"column 3 row 9" / "row 9 col 3" (no "and" between: one cell, as a grid reference
        is said), "columns 2-4 rows 1-3" (a rectangle); None where the other axis does not follow."""
        t = self.tok
        other = ("column", "columns", "col", "cols") if a.startswith("row") else ("row", "rows")
        comma = t(k) == "," and t(k + 1) in other  # "the square at column 10, row 3", "columns 18 to 21, rows 30 to 33"
        k += comma or t(k) == "/" and t(k + 1) in other  # "C3/R4": a grid reference, one place
        if len(ranges) != 1 or t(k) not in other:
            return None
        k2 = k + 1 + (t(k + 1) in ("number", "#"))
        k2 += t(k2) in ("=", ":")
        second, k3 = self.numlist(k2)
        if len(second) != 1:
            return None
        if comma and not self.grid_ref and not self._grid_pair(j, k3):
            return None  # "avoid column 3, row 5", "skip column 0, rows 7 to 9 is restricted": two places
        (xs, ys) = (second[0], ranges[0]) if a.startswith("row") else (ranges[0], second[0])
        if xs[0] == xs[1] and ys[0] == ys[1]:
            return R.cell((xs[0], ys[0]), self.w, self.h), k3
        return R.rectangle((xs[0], ys[0]), (xs[1], ys[1]), self.w, self.h), k3

    def _grid_pair(self, j: int, end: int) -> bool:
        """Whether "column(s) A, row(s) B" from ``j`` to ``end`` is one place (a grid reference, a
        block): said where a place is ("sits in ...", "block A is ...", or opening the sentence) and
        standing alone (a clause ends after it). Said after a verb ("avoid column 3, row 5") or
        before one ("..., rows 7 to 9 is restricted") it is two places: never narrowed to a crossing."""
        t = self.tok
        before = t(j - 1 - (t(j - 1) == "the"))
        opens = j == 0 or before in _LOCATING
        at = before in ("at", "in", "on", "occupies", "occupy", "covering", "spanning", "spans")
        # "the compressor station at columns 30 to 33, rows 8 to 12 is a no-go": placed, then said of
        return opens and (t(end) in ("", ".", ";", ":", ",", "!", "?", "\n", "(") or at and t(end) in ("is", "are", "must"))

    def _and_between(self, k: int) -> int:
        """The index after "and everything (in) between (them)", "and the rows / ones between them",
        "and all in between" at ``k``, or ``k``."""
        t = self.tok
        if t(k) not in ("and", "plus", "&"):
            return k
        j = k + 1 + (t(k + 1) in ("everything", "all", "the", "anything"))
        j += t(j) in ("rows", "columns", "ones", "lines", "cells")
        j += t(j) == "in"
        if t(j) not in ("between", "inbetween"):
            return k
        return j + 1 + (t(j + 1) in ("them", "those", "these"))

    def _side_strip(self, side: str, noun: str, k: int) -> tuple[Region, int]:
        """"the eastern strip, x = 9 to 11" (the region said beside it), "the top band, two rows
        deep"; a strip whose width is not said is refused, never guessed."""
        t = self.tok
        if t(k) == ",":
            depth = self.depth(k + 1)
            if depth is not None:
                return R.edge_rows(side, depth[0], self.w, self.h), depth[1]
            inner = self.read(k + 1)
            if inner is not None and isinstance(inner[0], Region):
                return inner  # type: ignore[return-value]
        depth = self.depth(k)
        if depth is not None:
            return R.edge_rows(side, depth[0], self.w, self.h), depth[1]
        n = _num(self.t[k + 1]) if t(k) == "of" and k + 1 < len(self.t) else None
        unit = t(k + 2)  # "the top strip of 3 rows": its width said as lines of its own axis
        if n is not None and (unit in ("cell", "cells") or unit.startswith(("row", "column")) and unit.startswith("row") == (
                side in ("north", "south"))):
            return R.edge_rows(side, n, self.w, self.h), k + 3
        raise RegionError(f"how wide is the {side} {noun}? e.g. 'the {side} {noun}, two cells deep' or 'columns 8 to 9'")

    def _side_fraction(self, side: str, noun: str, count: int = 1) -> Region:
        """"the east third" of a 12-wide field: its 4 eastern columns; "the lower two-thirds" of 12
        rows: the 8 southern rows; refused where the side does not divide ("the east third" of 10
        columns is 3 or 4) or the fraction is no proper part ("four thirds")."""
        parts = {"third": 3, "fifth": 5, "quarter": 4, "tenth": 10}[noun]
        n = self.h if side in ("north", "south") else self.w
        said = f"{count} {noun}s" if count > 1 else noun
        if not 1 <= count < parts:
            raise RegionError(f"'the {side} {said}' is not a part of the field; name the lines, e.g. 'columns 7 to 9'")
        if (n * count) % parts:
            raise RegionError(f"the {side} {said} of {n} {'rows' if side in ('north', 'south') else 'columns'} "
                              "is not a whole number of them; name them, e.g. 'columns 7 to 9'")
        return R.edge_rows(side, n * count // parts, self.w, self.h)

    def _outermost(self, j: int) -> _Result | _Pass:
        """"the outermost rows (at the top and bottom)", "the outer columns", "both side columns":
        both edges (the sides are east and west: "side rows" are no form)."""
        t = self.tok
        if t(j) in ("two", "2") and t(j + 1) == "side" and t(j + 2) in ("columns", "cols"):
            j += 1  # "the two side columns"
        elif t(j) == "side" and t(j - 1) not in ("both", "the"):
            return _Pass.NEXT
        if t(j) not in ("outermost", "outer", "side") or t(j + 1) not in ("rows", "columns", "cols") or (
                t(j) == "side" and t(j + 1) == "rows"):
            return _Pass.NEXT
        k = j + 2
        if t(k) in ("at", "on", "along") and t(k + 1) == "the" and t(k + 3) == "and":
            y = k + 4 + (t(k + 4) == "the")
            if (t(k + 2), t(y)) in _BOTH_EDGES:
                k = y + 1 + (t(y + 1) in ("sides", "edges", "ends"))
        if t(j + 1) == "rows":
            return R.union([R.edge_rows("north", 1, self.w, self.h), R.edge_rows("south", 1, self.w, self.h)]), k
        return R.union([R.edge_rows("east", 1, self.w, self.h), R.edge_rows("west", 1, self.w, self.h)]), k

    def _read_numbered(self, j: int) -> _Result | _Pass:
        """Rows / columns by number, the centre."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # rows / columns by number (0-based, row 0 = south edge)
        if a in ("row", "rows", "column", "columns", "col", "cols"):
            k = j + 1 + (t(j + 1) == "." and a in ("col", "cols"))  # "col. 4"
            k += t(k) in ("number", "numbered", "no", "nr", "num", "y", "x", "#")  # "row no. 5", "the columns numbered 4 to 6"
            k += t(k) == "." and t(k - 1) in ("no", "nr", "num")
            k += t(k) in ("=", ":")
            if t(k) in ("at", "where") and self.axis_value(k + 1)[0] == ("y" if a.startswith("row") else "x"):
                k += 1 + (t(k + 2) in ("=", ":", "is")) + 1  # "the column at x = 7", "the row at y 5"
                k += t(k) in ("=",)
            ranges, k2 = self.numlist(k)
            axis = "y" if a.startswith("row") else "x"
            plural = a.endswith("s") or t(j - 1) in ("every", "each", "any", "all") or (  # "every column after 6"
                t(k) in ("from", "between") and not ranges)  # "the column from 6 until 8": lines 6 to 8
            ranged = (self._lines_by_range(axis, k) if plural else self._line_beside(axis, k)) if not ranges else None
            if ranged is not None:  # "rows from 2 to 5", "columns beyond 7", "rows from 6 onwards"
                return ranged
            back = j - 1 - (_num(self.t[j - 1]) is not None and t(j - 2) in _DEMONSTRATIVES | {"all", "the"} if j > 1 else 0)
            if not ranges and t(back) in _DEMONSTRATIVES | {"whole", "entire", "same", "all", "both"}:
                return None  # "so that row is a no-go", "those three columns": the lines said before
            if not ranges and a == "col" and t(k) in ("where", "that", "which", "above", "below", "is", ",", ".", ""):
                return None  # "that's the col where the tent was": a mountain col, no column
            if not ranges:
                raise RegionError(f"which {a.rstrip('s')}? give a number (rows count from 0 at the south edge, columns from 0 at the west edge)")
            if j > 0 and t(j - 1) == "between" and len(ranges) == 2 and all(lo == hi for lo, hi in ranges):
                # "between rows 3 and 5" is the strip 3..5, not rows 3 and 5 (a hazard read as two lines
                # would leave row 4 flyable)
                ranges = [(min(ranges[0][0], ranges[1][0]), max(ranges[0][0], ranges[1][0]))]
            between = self._and_between(k2) if len(ranges) == 2 else k2
            if between > k2:  # "rows 3 and 6 and everything in between": the strip, its ends alone left the middle flown
                ranges, k2 = [(min(ranges[0][0], ranges[1][1]), max(ranges[0][1], ranges[1][1]))], between
            make = R.rows if a.startswith("row") else R.columns
            ranges, k2 = self._line_to_line(a, ranges, k2)
            crossing = self._crossing(a, ranges, k2, j)
            if crossing is not None:
                return crossing
            if len(ranges) == 1:  # "rows 5 and up", "columns 6 onwards", "rows 3 and below"
                return self._ranged("y" if a.startswith("row") else "x", *ranges[0], k2)
            return R.union([make(lo, hi, w, h) for lo, hi in ranges]), k2
        if a in ("edge", "border", "perimeter", "boundary") and t(j + 1) in ("on", "of", "at", "along"):
            k = j + 2 + (t(j + 2) == "the")
            side = _VERT.get(t(k)) or _HORIZ.get(t(k))
            if side:  # "the perimeter on the north side"
                return R.edge_rows(side, 1, w, h), k + 1 + (t(k + 1) in ("side", "end", "edge"))
        if a in ("middle", "central") and t(j + 1) in ("row", "rows", "column", "columns") and _num(
            self.t[j + 2] if j + 2 < len(self.t) else None
        ) is not None:
            return self._read_numbered(j + 1)  # "the middle rows 4 and 5"
        if a in ("centre", "center") and t(j - 1) in _BUILDING_CENTRES:
            return None  # "the car park and visitor centre": a building, not the field's centre
        if a in ("centre", "center", "middle", "central"):
            if t(j + 1) in ("cell", "square", "point", "spot"):  # the cell(s) on the centre point
                xs, ys = {(w - 1) // 2, w // 2}, {(h - 1) // 2, h // 2}
                return R.cells_region([(x, y) for x in xs for y in ys], w, h, "the centre cell"), j + 2
            size = self.block_size(j + 1)
            if size is not None:  # "the middle 4 by 4 square"
                nx, ny, k = size
                k += t(k) in ("cell", "cells")
                return self._middle_block(nx, ny), k + (t(k) in _BLOCK_NOUNS)
            return R.center(w, h), j + 1 + (t(j + 1) in ("area", "part", "region", "section"))
        size = self.block_size(j + 1) if a in ("inner", "innermost") else None
        if size is not None:  # "the inner 4 by 4": the block in the middle
            k = size[2] + (t(size[2]) in ("cell", "cells"))
            return self._middle_block(size[0], size[1]), k + (t(k) in _BLOCK_NOUNS)
        return _Pass.NEXT
