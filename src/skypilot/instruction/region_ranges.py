"""Region forms by range: "north of y = 6", "y > 6", "x from 2 to 4", "between columns 1 and 3";
the corner and placed blocks ("the 3 by 3 block in the top-right corner") are ``region_blocks``'."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon import _HORIZ, _VERT
from skypilot.instruction.region_blocks import _BlockForms
from skypilot.instruction.region_conditions import _ConditionForms
from skypilot.instruction.region_words import (
    _AXIS_WORDS,
    _BARE_RELATIVE,
    _COMPARE_WORDS,
    _RELATIVE,
    _num,
    _Pass,
    _Result,
)
from skypilot.regions import Region, RegionError

_DIAGONALS = {"northeast": ("north", "east"), "northwest": ("north", "west"), "southeast": ("south", "east"),
              "southwest": ("south", "west"), "ne": ("north", "east"), "nw": ("north", "west"), "se": ("south", "east"),
              "sw": ("south", "west")}
_LYING = {"runs", "run", "running", "lies", "lie", "lying", "buried", "passes", "pass", "goes", "laid", "routed", "flows"}
# Words before "under / below / beneath <a line>" that make it the half-plane beyond the line ("everything
# under row 3", "stay below row 3"); any other word names a thing lying at the line ("the gas main under row 3").
_HALF_PLANE_BEFORE = {"everything", "anything", "all", "area", "areas", "part", "parts", "region", "regions", "zone",
                      "zones", "cells", "cell", "squares", "square", "ground", "field", "rows", "row", "side", "half",
                      "section", "sections", "space", "bit", "whatever", "nothing", "stuff", "land", "portion", "rest",
                      "stay", "keep", "remain", "fly", "flying", "flight", "go", "going", "avoid", "skip", "search",
                      "cover", "exclude", "scan", "sweep", "check", "survey", "look", "only", "anywhere", "everywhere",
                      "somewhere", "and", "or", "but", "then", "also", "just", "not", "no", "to", "of", "at", "in",
                      "on", "with", "the", "a", "an", "from", "right", "left", "well", "straight", "directly", "that",
                      "which", "is", "are", "lies", "lie", "far", "further", "farther", "way", "drone", "uav", "it",
                      "stays", "remains", "everything's", "anything's", "those", "these", "ones", "one"}
_LOCATED = {"located", "situated", "placed", "sits", "sit", "sitting", "being", "up", "dug", "built"}


def _thing_word(word: str) -> bool:
    """Whether the word before "under <a line>" names a thing lying at that line rather than the area beyond it."""
    if word in _LYING or word in _LOCATED:
        return True
    return word.isalpha() and len(word) > 2 and word not in _HALF_PLANE_BEFORE


class _RangeForms(_ConditionForms, _BlockForms):
    """Relative ranges, comparisons, one-axis ranges and corner blocks."""

    def _read_range(self, j: int) -> _Result | _Pass:
        """Relative ranges, one-axis ranges and corner blocks; NEXT for other words."""
        for reader in (self._read_condition, self._read_meeting, self._read_cornered, self._read_relative, self._read_axis_range, self._read_block):
            r = reader(j)
            if r is not _Pass.NEXT:
                return r
        return _Pass.NEXT

    def _read_cornered(self, j: int) -> _Result | _Pass:
        """A rectangle said by its corners after the noun: "(the area) with corners (at) A and B",
        "whose (opposite) corners are A and B", "with A and B as (its) corners"; NEXT otherwise."""
        t = self.tok
        if t(j) not in ("with", "whose", "having", "has"):
            return _Pass.NEXT
        k = j + 1 + (t(j + 1) in ("its", "the", "opposite"))
        k += t(k) == "opposite"
        named = t(k) in ("corners", "corner")  # "with corners at A and B" (else "with A and B as corners")
        k += named * (1 + (t(k + 1) in ("at", "are", "of", "being")))
        first = self.cell(k)
        second = self.cell(first[1] + 1) if first is not None and t(first[1]) in ("and", ",", "to", "&") else None
        if first is None or second is None:
            return _Pass.NEXT
        end = second[1]
        if not named:
            end += t(end) == "as"
            end += t(end) in ("its", "the", "opposite")
            end += t(end) == "opposite"
            if t(second[1]) != "as" or t(end) != "corners":
                return _Pass.NEXT  # "with (1, 1) and (3, 3)": two cells said with something, no corners
            end += 1
        return R.rectangle(first[0], second[0], self.w, self.h), end

    def _read_meeting(self, j: int) -> _Result | _Pass:
        """Where a row and a column meet: "the intersection of row 4 and column 3", "where row 4
        meets column 3", "cell (row 4, column 3)"; NEXT for other words."""
        t = self.tok
        link: tuple[str, ...]
        if t(j) in ("intersection", "crossing", "junction", "meeting") and t(j + 1) == "of":
            first, link = j + 2 + (t(j + 2) == "the"), ("and", "with", "&")
        elif t(j) == "where":  # "where x < 5 and y < 5": both hold
            first, link = j + 1, ("meets", "crosses", "intersects", "cuts", "joins", "meet", "cross", "intersect") + (
                ("and",) if t(j + 1) in ("x", "y") else ())
        elif t(j) in ("cell", "square") and t(j + 1) == "(" and t(j + 2) in ("row", "column", "col"):
            first, link = j + 2, (",", "and")
        else:
            return _Pass.NEXT
        try:
            a = self.read(first)
            b = self.read(a[1] + 1) if a is not None and t(a[1]) in link else None
        except RegionError:
            return _Pass.NEXT
        if a is None or b is None or not isinstance(a[0], Region) or not isinstance(b[0], Region):
            return _Pass.NEXT
        cut = a[0].cells & b[0].cells
        if not cut or cut in (a[0].cells, b[0].cells):
            return _Pass.NEXT  # not two lines that cross: read as said
        return Region(f"where {a[0].name} meets {b[0].name}", cut), b[1] + (t(b[1]) == ")" and t(j) in ("cell", "square"))

    def _thing_before(self, j: int) -> bool:
        """Whether "under" at j places a thing at the line after it: "the pipe (that is) under row 3" names
        row 3, "everything (that is) under row 3" the rows beyond it."""
        k = j - 1
        while k > 0 and self.tok(k) in ("is", "are", "that", "which", "lies", "lie") and k > j - 4:
            k -= 1
        return _thing_word(self.tok(k)) if k < j - 1 else _thing_word(self.tok(j - 1))

    def _read_relative(self, j: int) -> _Result | _Pass:
        """"north of y = 6" (y > 6), "below row 3" (y < 3), "west of column 2" (x < 2),
        "y > 6", "x at least 5"; the line named is never included unless the operator says so."""
        t = self.tok
        a = t(j)
        if a in _AXIS_WORDS and a not in ("rows", "columns", "cols"):
            return self._read_comparison(j)
        if a in ("further", "farther", "more") and t(j + 1) in _RELATIVE and t(j + 2) == "than":
            j, a = j + 1, t(j + 1)  # "further east than column 7": east of it
        diagonal = self._diagonal_of(j)
        if diagonal is not None:
            return diagonal
        if a not in _RELATIVE:
            return _Pass.NEXT
        if a in ("under", "beneath", "below") and self._thing_before(j) and t(j + 1) not in ("of", "from"):
            on = self.read(j + 1)  # "the gas main (runs) under row 10": on that line (buried), no range
            return on if on is not None and isinstance(on[0], Region) else _Pass.NEXT
        k = j + 1 + (t(j + 1) in ("hand", "side", "part"))  # "the west side of column 6"
        if t(k) in ("of", "from", "than"):
            k += 1
        elif a not in _BARE_RELATIVE:
            return _Pass.NEXT  # "the north half" is a half, not a range
        beside = self._beside_said_line(j, k) if t(k) in ("the", "it", "that", "this", "them") else None
        if beside is not None:
            return beside  # "east of it", "north of the road": beside the line said before
        if t(k) in ("it", "that", "this", "them") and t(j + 1) in ("of", "from") and not self.looking_back:
            raise RegionError(f"'{a} of {t(k)}' needs the line it starts from, e.g. '{a} of "
                              f"{'row' if _RELATIVE[a][0] == 'y' else 'column'} 6'")  # never the whole field
        k += t(k) == "the"
        axis, n, k2 = self.axis_value(k)
        bare = t(j + 1) not in ("of", "from")
        want, op = _RELATIVE[a]
        if not axis or (bare and (n is None or want not in ("", axis))):
            return _Pass.NEXT  # "over column 2" is where, not a range
        if t(k2) in ("-", "to", "through", "thru", "until", "till") and k2 + 1 < len(self.t) and _num(self.t[k2 + 1]) is not None:
            return _Pass.NEXT  # "over y 5-7": the range itself, read by the axis reader
        if n is None:
            raise RegionError(f"'{a} of {t(k)}' needs a number, e.g. 'north of y = 6'")
        if want not in ("", axis):
            raise RegionError(f"'{a} of {t(k)} {n}' mixes directions: north / south go with y or a row, "
                              "east / west with x or a column")
        if t(k2) in ("inclusive", "included"):
            op, k2 = op + "=", k2 + 1
        elif t(k2) == "and" and t(k2 + 1) in ("above", "below", "beyond", "more", "up", "higher", "over", "under", "lower") and (
                not self.place_follows(k2 + 2)):  # "south of row 2 and above row 7": two ranges
            op, k2 = op + "=", k2 + 2
        return R.beyond(axis, op, n, self.w, self.h), k2

    def _read_comparison(self, j: int) -> _Result | _Pass:
        """``y > 6``, ``y >= 6``, ``x < 3``, ``y greater than 5``, ``x at most 3``, ``y above 5``;
        a lone axis word with a range ("x from 2 to 4") is the axis reader's."""
        t = self.tok
        axis = _AXIS_WORDS[t(j)]
        k = j + 1 + (t(j + 1) in ("is", "are", "values", "value"))  # "wherever y is greater than 6"
        op = ""
        if t(k) in (">", "<"):
            op, k = t(k), k + 1
            if t(k) == "=":
                op, k = op + "=", k + 1
        else:
            for words, o in _COMPARE_WORDS:
                if tuple(t(k + i) for i in range(len(words))) == words:
                    op, k = o, k + len(words)
                    break
        if not op:
            n = _num(self.t[k]) if k > j + 1 and k < len(self.t) else None
            end = self.open_end(k + 1) if n is not None else None
            if n is not None and end is not None:  # "where x is 7 or more", "y is 2 and below"
                return R.beyond(axis, ">=" if end[0] else "<=", n, self.w, self.h), end[1]
            return _Pass.NEXT
        n = _num(self.t[k]) if k < len(self.t) else None
        if n is None and t(j) in ("row", "column", "col") and (t(k) in _AXIS_WORDS or t(k) == "the"):
            return _Pass.NEXT  # "the row above row 5": the line beside another, read with the numbered lines
        if n is None:
            raise RegionError(f"'{t(j)} {op}' needs a number, e.g. 'y > 6'")
        return R.beyond(axis, op, n, self.w, self.h), k + 1

    def _read_axis_range(self, j: int) -> _Result | _Pass:
        """"x from 2 to 4", "x between 5 and 9", "y = 0 to 2", "from x = 3 to x = 5", "from row 3
        to row 5", "between columns 1 and 3", "x 1-4, y 2-6" (a rectangle)."""
        t = self.tok
        edge = self._edge_to_line(j)
        if edge is not None:
            return edge
        if t(j) in ("from", "between"):
            axis, a, k = self.axis_value(j + 1)
            far = self.way_to(k)  # "from column 3 up to column 6": a far end said, no open end
            ends = far > k and (self.axis_value(far)[1] is not None or _num(self.t[far] if far < len(self.t) else None) is not None)
            compass = self.compass_end(axis, k) if axis and a is not None and t(j) == "from" and not ends else None
            if compass is None and not ends and axis and a is not None and t(j) == "from" and t(k) in (
                    "up", "upwards", "onwards", "down", "downwards"):
                compass = t(k) in ("up", "upwards", "onwards"), k + 1  # "from row 6 up", "from column 3 onwards"
            if compass is not None:  # "from row 6 northwards", "from column 3 to the east", "from row 2 down to the bottom"
                far = (self.h if axis == "y" else self.w) - 1
                return self._axis_region(axis, a, far) if compass[0] else self._axis_region(axis, 0, a), compass[1]  # type: ignore[arg-type]
            if not axis or a is None or (far == k and t(k) not in ("to", "and", "-", "through", "thru", "until", "till")):
                return _Pass.NEXT
            k = far - 1 if far > k else k
            axis2, b, k2 = self.axis_value(k + 1)
            if axis2 and axis2 != axis:
                return _Pass.NEXT
            if not axis2:
                b = _num(self.t[k + 1]) if k + 1 < len(self.t) else None
                k2 = k + 2
            if b is None:
                return _Pass.NEXT
            return self._with_other_axis(self._axis_pair(axis, a, b, k2), {"x": "y", "y": "x"}[axis])
        if t(j) not in ("x", "y"):
            return _Pass.NEXT
        k = j + 1 + (t(j + 1) in ("=", ":", "from", "between", "in", "of", "range", "values", "runs", "goes", "ranges",
                                  "spans", "extends", "is", "going", "running", "equals"))
        k += 2 * (t(k) == "equal" and t(k + 1) == "to")  # "y equal to 5"
        k += t(k) in ("=", ":", "from", "between")
        if t(k) in ("[", "(") and t(k + 2) in (",", "-", "to") and t(k + 4) in ("]", ")") and t(k - 1) == "in":
            lo, hi = _num(self.t[k + 1]), _num(self.t[k + 3]) if k + 3 < len(self.t) else None
            if lo is not None and hi is not None:  # "x in [2, 4]"
                return self._axis_region(t(j), lo, hi), k + 5
        ranges, k2 = self.numlist(k)
        if len(ranges) == 2 and t(k - 1) == "between" and all(lo == hi for lo, hi in ranges):
            ranges = [(ranges[0][0], ranges[1][0])]  # "x between 5 and 9" is the strip 5..9
        if len(ranges) != 1:
            return _Pass.NEXT if not ranges else None
        (lo, hi), other = ranges[0], {"x": "y", "y": "x"}[t(j)]
        far = self.way_to(k2)  # "x=1 over to x=4"
        if lo == hi and (far > k2 or t(k2) in ("to", "-", "through", "thru", "until", "till")):
            axis2, b, k5 = self.axis_value(far if far > k2 else k2 + 1)  # "y = 30 to y = 35": the strip, never its two ends
            if axis2 == t(j) and b is not None:
                return self._with_other_axis(self._axis_pair(t(j), lo, b, k5), other)
        k2i = self._said_inclusive(k2)  # "x between 5 and 9 inclusive, y ...": said of the first range
        k3 = k2i + (t(k2i) in (",", "and"))
        if t(k3) == other:  # "x 1-4, y 2-6": a rectangle
            k4 = k3 + 1 + (t(k3 + 1) in ("=", ":", "from", "between", "is", "runs", "goes", "ranges", "spans"))
            k4 += t(k4) in ("from", "between") and t(k4 - 1) in ("is", "runs", "goes", "ranges", "spans")  # "y is between"
            ys, k5 = self.numlist(k4)
            if len(ys) == 2 and t(k4 - 1) == "between" and all(lo == hi for lo, hi in ys):
                ys = [(min(ys[0][0], ys[1][0]), max(ys[0][0], ys[1][0]))]  # "and x between 6 and 8"
            if len(ys) == 1:
                (y0, y1) = ys[0]
                xr, yr = ((lo, hi), (y0, y1)) if t(j) == "x" else ((y0, y1), (lo, hi))
                return R.rectangle((xr[0], yr[0]), (xr[1], yr[1]), self.w, self.h), self._said_inclusive(k5)
            return None
        return self._ranged(t(j), lo, hi, k2)  # "y = 5 and above"

    def _diagonal_of(self, j: int) -> tuple[Region, int] | None:
        """"north-east of (10, 10)" / "southwest of (3, 4)": the cells beyond the cell on both axes
        (its row and column excluded, as in "north of y = 6"); it was the quadrant and the cell."""
        t = self.tok
        ways = (t(j), t(j + 1)) if t(j) in ("north", "south") and t(j + 1) in ("east", "west") else _DIAGONALS.get(t(j))
        if ways is None:
            return None
        k = j + (2 if t(j) in ("north", "south") else 1)
        if t(k) != "of" or not self.cell(k + 1):
            return None
        (x, y), end = self.cell(k + 1)  # type: ignore[misc]
        ys = R.beyond("y", ">" if ways[0] == "north" else "<", y, self.w, self.h)
        xs = R.beyond("x", ">" if ways[1] == "east" else "<", x, self.w, self.h)
        cut = ys.cells & xs.cells
        if not cut:
            raise RegionError(f"nothing lies {ways[0]}-{ways[1]} of ({x}, {y}) on this field")
        return Region(f"{xs.name} and {ys.name}", cut), end

    def _with_other_axis(self, strip: tuple[Region, int], other: str) -> tuple[Region, int]:
        """``strip`` cut by a range of the ``other`` axis said right after it: "x=5 to x=7, y=2 to
        y=4" is their rectangle (it was the two strips); ``strip`` where none follows."""
        t, (region, k) = self.tok, strip
        k2 = k + (t(k) in (",", "and"))
        if t(k2) != other and not (t(k2) in ("from", "between") and t(k2 + 1) == other):
            return strip  # "... and from y equals 12 to y equals 16" is the other axis too
        second = self._read_axis_range(k2)
        if not isinstance(second, tuple) or not isinstance(second[0], Region):
            return strip
        cut = region.cells & second[0].cells
        if not cut or len(second[0].cells) == len(cut):
            return strip  # not a range of whole lines of the other axis
        return Region(f"{region.name} within {second[0].name}", cut), second[1]

    def _edge_to_line(self, j: int) -> tuple[Region, int] | None:
        """"from the west edge to column 3", "between the top and row 15": the lines from a side
        to a line of its axis (both included)."""
        t = self.tok
        if t(j) not in ("from", "between"):
            return None
        k = j + 1 + (t(j + 1) == "the")
        side = _VERT.get(t(k)) or _HORIZ.get(t(k))
        k += 1 + (t(k + 1) in ("edge", "side", "end", "border", "boundary", "row", "column"))
        if not side or t(k) not in ("to", "and", "through", "until", "till"):
            return None
        axis, n, k2 = self.axis_value(k + 1)
        opposite = {"north": "south", "south": "north", "east": "west", "west": "east"}[side]
        k3 = k + 2 + (t(k + 1) == "the")
        if t(k + 1) in ("the", *_VERT, *_HORIZ) and (_VERT.get(t(k3 - 1)) or _HORIZ.get(t(k3 - 1))) == opposite:
            k3 += t(k3) in ("edge", "side", "end", "border", "boundary", "row", "column")  # "from the bottom row to the top row"
            return R.whole(self.w, self.h), k3
        if n is None or axis != ("y" if side in ("north", "south") else "x"):
            return None
        far = (self.h if axis == "y" else self.w) - 1
        return (self._axis_region(axis, n, far) if side in ("north", "east") else self._axis_region(axis, 0, n)), k2

    def _axis_pair(self, axis: str, a: int, b: int, k: int) -> tuple[Region, int]:
        """"between x 3 and 6" and, after it, "and (between) y 2 and 5": a rectangle."""
        t = self.tok
        k1 = self._said_inclusive(k)  # "x between 5 and 9 inclusive, y between 12 and 20 inclusive"
        k2 = k1 + (t(k1) in (",", "and"))
        k2 += t(k2) in ("between", "from")
        axis2, c, k3 = self.axis_value(k2)
        if k2 > k1 and axis2 and axis2 != axis and c is not None and t(k3) in ("and", "to", "-", "through", "thru"):
            d = _num(self.t[k3 + 1]) if k3 + 1 < len(self.t) else None
            if d is not None:
                xs, ys = ((a, b), (c, d)) if axis == "x" else ((c, d), (a, b))
                return R.rectangle((xs[0], ys[0]), (xs[1], ys[1]), self.w, self.h), self._said_inclusive(k3 + 2)
        return self._axis_region(axis, a, b), k
