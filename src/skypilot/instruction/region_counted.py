"""Region forms counted from a side: "the last column", "the first 3 columns", "the first and
last columns", "the penultimate column", "two columns on each side", an edge whose width is said
after it, plural lines with a range after them ("rows from 3 to 5", "columns beyond 6")."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon import _EXTREME, _HORIZ, _VERT
from skypilot.instruction.region_between import _BetweenForms
from skypilot.instruction.region_thing_side import NEAR_THING, side_past_thing
from skypilot.instruction.region_words import (
    _AXIS_WORDS,
    _BARE_RELATIVE,
    _DEPTH_UNITS,
    _NTH,
    _RELATIVE,
    _noun_like,
    _num,
)
from skypilot.regions import Region, RegionError

_SIDE_AFTER = ("from", "on", "at", "along", "of", "nearest", "closest", "in", "furthest", "farthest", "further", "farther")
_SIDE_OR_THING = _SIDE_AFTER + NEAR_THING  # words after lines that may say their side ("... beside the east hedge")
_MOST_SIDE = {"easterly": "east", "westerly": "west", "northerly": "north", "southerly": "south", "eastern": "east",
              "western": "west", "northern": "north", "southern": "south"}
_PART_NOUNS = {"half", "halves", "quadrant", "quarter", "part", "portion", "section", "third", "area", "region", "zone"}
_STRIPS = {"strip", "band", "stripe", "lane", "belt", "corridor"}
_UNITS = _DEPTH_UNITS
_SIDE_NOUNS = {"side", "edge", "end", "border", "boundary", "fence", "perimeter"}
_FIRST_LAST = {"first": "first", "last": "last", "final": "last"}  # columns count from the west

# words of an apposition that says how many edge lines an edge is (", the outermost column")
_APPOSED = {"the", "outermost", "outer", "one", "single", "very", "edge", "last"}
_LINE_NOUNS = {"row", "rows", "column", "columns", "col", "cols", "line", "lines"}

class _CountedForms(_BetweenForms):
    """Lines counted from a side, by ordinal or by count, and plural lines with a range after them."""

    def _ordinal_lines(self, j: int) -> tuple[Region, int] | None:
        """"the last column", "the first 3 columns", "the two last columns", "the last 2 rows at
        the top": the outermost lines counted from a side. Columns count from the west, so the
        first is the west one and the last the east one; rows have no first or last of their own
        (the south one by number, the top one as a map is read): said with no side they are
        refused, never guessed. "first row 3" is an order ("first, row 3"), not an ordinal."""
        t = self.tok
        lead = _num(self.t[j]) if j < len(self.t) and t(j + 1) in _FIRST_LAST else None
        k = j + (lead is not None)
        inward = 0  # "the second to last column", "the penultimate row": one line in from the last
        if (t(k), t(k + 1), t(k + 2)) in (("second", "to", "last"), ("next", "to", "last")) or (
                t(k), t(k + 1)) == ("second", "last"):
            inward, k = 1, k + 1 + (t(k + 1) == "to")
        elif t(k) == "penultimate":
            inward = 1
        if t(k) not in _FIRST_LAST and not inward:
            return None
        count = _num(self.t[k + 1]) if lead is None and k + 1 < len(self.t) else None
        k2 = k + 1 + (count is not None)
        noun = t(k2)
        if noun not in ("row", "rows", "column", "columns", "col", "cols") or _num(
                self.t[k2 + 1] if k2 + 1 < len(self.t) else None) is not None or t(k2 + 1) in ("x", "y", "#", "number"):
            return None
        n = lead or count or 1
        if (n > 1) != noun.endswith("s") or (inward and n > 1):
            return None  # "the first columns", "the last 3 column": not a count of lines
        rows = noun.startswith("row")
        side, k3 = self._side_after(k2 + 1, rows)
        side = side or self._side_before(j, rows)
        if not side and not inward:
            side, k3 = self._apposed_side(k3, rows, t(k))  # "the last row, the northernmost one"
        if not side and rows and self._counted_column_before(j, t(k)):
            side = "south" if _FIRST_LAST.get(t(k)) == "first" else "north"  # "the last column and the last row": by number
        if not side and rows:
            raise RegionError(f"which rows are the '{t(k)} {noun}'? say 'the top {noun}' or 'the bottom {noun}' "
                              "(rows count from 0 at the south edge)")
        side = side or ("west" if _FIRST_LAST.get(t(k)) == "first" else "east")
        lines = R.edge_rows(side, n + inward, self.w, self.h)
        self.edge_lines = None if inward else (side, n)  # "the first 3 columns of the east half"
        if inward:
            outer = R.edge_rows(side, 1, self.w, self.h)
            return Region(f"the {'row' if rows else 'column'} next to {outer.name}", lines.cells - outer.cells), k3
        return lines, k3

    def _ordinal_list(self, j: int) -> tuple[Region, int] | None:
        """"the first and last columns", "the 1st and 2nd columns", "the second and third rows from
        the top": lines by their places counted from a side (columns from the west, "last" from
        the east; rows only with their side said)."""
        t = self.tok
        places: list[int | str] = []
        k = j
        while True:
            a = t(k)
            nth = _NTH.get(a) or (int(a[:-2]) if a[:-2].isdigit() and a[-2:] in ("st", "nd", "rd", "th") else None)
            if nth is None and _FIRST_LAST.get(a) != "last":
                break
            places.append(nth if nth is not None else "last")
            k += 1
            if t(k) in ("and", ",", "&") and t(k + 1 + (t(k + 1) == "the")) not in ("row", "rows", "column", "columns"):
                k += 1 + (t(k + 1) == "the")
                continue
            break
        noun = t(k)
        if len(places) < 2 or noun not in ("row", "rows", "column", "columns", "cols"):
            return None
        rows = noun.startswith("row")
        side, k2 = self._side_after(k + 1, rows)
        if rows and not side and sorted(places, key=str) == [1, "last"]:
            side = "south"  # "the first and last rows" are the two outer rows, whichever end counts first
        if (not side and rows) or (side and "last" in places and sorted(places, key=str) != [1, "last"]):
            raise RegionError(f"which {noun} are meant? count them from a side, e.g. 'the first and second {noun} from the top'")
        n = self.h if rows else self.w
        side = side or "west"
        lines = [n - 1 if p == "last" else p - 1 for p in places]  # type: ignore[operator]
        if side in ("north", "east"):
            lines = [n - 1 - i if p != "last" else i for i, p in zip(lines, places, strict=True)]
        if any(not 0 <= i < n for i in lines):
            raise RegionError(f"there are only {n} {'rows' if rows else 'columns'}")
        make = R.rows if rows else R.columns
        return R.union([make(i, i, self.w, self.h) for i in sorted(set(lines))]), k2

    def _lines_count(self, k: int, side: str) -> tuple[int, int] | None:
        """", 2 rows" / ", one column" after an edge (its depth, the lines of its own axis):
        (count, next index), or None."""
        t = self.tok
        n = _num(self.t[k + 1]) if t(k) == "," and k + 1 < len(self.t) else None
        noun = t(k + 2)
        if n is None or noun not in ("row", "rows", "column", "columns") or (n > 1) != noun.endswith("s"):
            return None
        if noun.startswith("row") != (side in ("north", "south")) or _num(
                self.t[k + 3] if k + 3 < len(self.t) else None) is not None:
            return None
        return n, k + 3

    def _lines_by_range(self, axis: str, k: int) -> tuple[Region, int] | None:
        """The range after a plural line noun: "from 2 to 5", "between 3 and 6", "from 6 onwards /
        northwards", "above 6", "east of 7", "beyond 7"; None where none follows."""
        t = self.tok
        far = (self.h if axis == "y" else self.w) - 1
        n = _num(self.t[k + 1]) if k + 1 < len(self.t) else None
        between = self._lines_between(axis, k) if n is None else None  # "the row between the ditch at y=6 and ..."
        if between is not None:
            return between
        if t(k) in ("from", "between") and n is not None:
            way = self.way_to(k + 2)  # "rows from 5 up to 8", "from 2 all the way to 4": the far end, never "up"
            to = way - 1 if way > k + 2 else k + 2
            m = _num(self.t[to + 1]) if to + 1 < len(self.t) else None
            if (way > k + 2 or t(to) in ("to", "-", "through", "thru", "until", "till", "and")) and m is not None:
                return self._axis_region(axis, min(n, m), max(n, m)), to + 2
            up = (True, k + 3) if t(k + 2) in ("up", "upwards", "onwards") else self.compass_end(axis, k + 2)
            if t(k) == "from" and up is not None:
                return (self._axis_region(axis, n, far) if up[0] else self._axis_region(axis, 0, n)), up[1]
            return None
        upto = self._lines_up_to(axis, k)
        if upto is not None:
            return upto
        if t(k) == "after":  # "the columns after 6", "every row after row 4": lines counted on past it
            j = k + 1 + (t(k + 1) in _AXIS_WORDS)
            m = _num(self.t[j]) if j < len(self.t) else None
            if m is None or j > k + 1 and _AXIS_WORDS[t(k + 1)] != axis:
                return None
            return R.beyond(axis, ">", m, self.w, self.h), j + 1
        if t(k) not in _RELATIVE:
            return None
        j = k + 1 + (t(k + 1) in ("of", "from"))
        if j == k + 1 and t(k) not in _BARE_RELATIVE:
            return None
        j += t(j) in ("row", "column", "col", "x", "y")
        j += t(j) in ("=",)
        n = _num(self.t[j]) if j < len(self.t) else None
        want, op = _RELATIVE[t(k)]
        if n is None:
            return None
        if want not in ("", axis):
            raise RegionError(f"'{t(k)}' goes with {'rows' if want == 'y' else 'columns'}, not with lines of the other axis")
        return R.beyond(axis, op, n, self.w, self.h), j + 1

    def _lines_up_to(self, axis: str, k: int) -> tuple[Region, int] | None:
        """"rows up to (and including) 4", "columns up to column 2", "rows as far as 6": the lines
        from 0 to that one, held; "up to but not including 4" stops before it; None otherwise."""
        t = self.tok
        j = self.way_to(k) if t(k) in ("up", "as") or t(k) == "all" else k + 1 if t(k) in ("until", "till", "through") else k
        if t(k) == "as" and (t(k + 1), t(k + 2)) == ("far", "as"):
            j = k + 3
        if j == k:
            return None
        words = tuple(t(j + i) for i in range(3))
        held = 0 if words[:3] in (("but", "not", "including"), ("but", "excluding", "")) or words[0] == "excluding" else 1
        j += 2 if words[:2] == ("and", "including") else 3 if words[:3] == ("but", "not", "including") else (
            words[0] in ("including", "excluding") or words[:2] == ("but", "excluding")) + (words[:2] == ("but", "excluding"))
        j += t(j) in _AXIS_WORDS and _AXIS_WORDS[t(j)] == axis
        n = _num(self.t[j]) if j < len(self.t) else None
        if n is None or n - 1 + held < 0:
            return None
        return self._axis_region(axis, 0, n - 1 + held), self._said_inclusive(j + 1)

    def _lines_each_side(self, j: int) -> tuple[Region, int] | None:
        """"two columns on each side", "the outer 2 rows at both ends": that many outermost lines
        on both sides of their axis."""
        t = self.tok
        k = j + (t(j) in ("outer", "outermost"))
        n = _num(self.t[k]) if k < len(self.t) else None
        if n is None and t(k) in ("row", "column") and t(j - 1) == "the":
            n, k = 1, k - 1  # "the column on either side of column 5"
        noun = t(k + 1)
        if n is None or noun not in ("row", "rows", "column", "columns", "cols") or (n > 1) != noun.endswith("s"):
            return None
        p = k + 2 + (t(k + 2) in ("on", "at", "along"))  # "the 2 columns each side of column 5"
        if t(p) not in ("each", "both", "either") or t(p + 1) not in ("side", "sides", "edge", "edges", "end", "ends") or (
                p == k + 2 and t(p + 2) != "of"):
            return None
        rows = noun.startswith("row")
        axis, c, end = self.axis_value(p + 3) if t(p + 2) == "of" else ("", None, p + 2)
        if t(p + 2) == "of" and (c is None or axis != ("y" if rows else "x")):
            return None  # "either side of it" / "of row 3": not read here, never the field's outer lines
        if c is not None and axis == ("y" if rows else "x"):  # "the two columns on either side of column 15"
            lines = [i for i in (*range(c - n, c), *range(c + 1, c + n + 1)) if 0 <= i < (self.h if rows else self.w)]
            make = R.rows if rows else R.columns
            return Region(f"the {n} {noun} on each side of {'row' if rows else 'column'} {c}",
                          R.union([make(i, i, self.w, self.h) for i in lines]).cells), end
        sides = ("north", "south") if rows else ("east", "west")
        region = R.union([R.edge_rows(s, n, self.w, self.h) for s in sides])
        return Region(f"the {n} outermost {noun.rstrip('s')}(s) on each side", region.cells), p + 2

    def _edge_width_later(self, j: int) -> tuple[Region, int] | None:
        """"check the north edge slowly, two rows, ...": a count of lines said on its own, later in
        the sentence that named an edge of their axis, is that edge's width."""
        t = self.tok
        if t(j - 1) != "," or t(j + 2) not in ("", ",", ".", ";", "!", "along", "deep", "wide", "thick"):
            return None
        k = j - 1
        while k > 0 and t(k) not in (".", ";", "!", "?", "\n"):
            k -= 1
            side = _VERT.get(t(k)) or _HORIZ.get(t(k))
            if side and t(k + 1) in ("edge", "border", "boundary"):
                width = self._lines_count(j - 1, side)
                return (R.edge_rows(side, width[0], self.w, self.h), width[1]) if width else None
        return None

    def _side_after(self, k: int, rows: bool) -> tuple[str, int]:
        """A side said after lines ("... from the east", "... at the top (side)"): (side, next
        index), or ("", k) where none (or one of the other axis) is said."""
        t = self.tok
        thing = side_past_thing(t, k, rows)  # "... closest to the river at the north"
        if thing is not None:
            return thing
        if t(k) not in _SIDE_AFTER:
            return "", k
        k2 = k + 1 + (t(k + 1) in ("the", "to"))
        k2 += t(k2) == "the"
        k2 += t(k2) in ("far", "very", "extreme")  # "at the far right"
        if t(k2) in ("that", "this", "same") and t(k2 + 1) in _SIDE_NOUNS:
            said = self._side_said_before(k)  # "... on that side": the side whose edge was said before
            return (said, k2 + 2) if said and (said in ("north", "south")) == rows else ("", k)
        side = _VERT.get(t(k2)) or _HORIZ.get(t(k2))
        if not side or (side in ("north", "south")) != rows or t(k2 + 1) in _PART_NOUNS:
            return "", k  # "the first 3 columns of the east half": lines of a part, not of a side
        return side, k2 + 1 + (t(k2 + 1) in ("side", "edge", "end", "border", "boundary", "fence"))

    def _paired_edges(self, side: str, n: int, k: int) -> tuple[Region, int] | None:
        """"the top five and (the) bottom three rows" (the count at ``k``): the edge lines of two
        opposite sides, each its own count; None where no second side and its lines follow."""
        t = self.tok
        j = k + 1
        if t(j) not in ("and", "&"):
            return None
        j += 1 + (t(j + 1) == "the")
        other = _VERT.get(t(j)) or _HORIZ.get(t(j)) or _EXTREME.get(t(j))
        m = _num(self.t[j + 1]) if j + 1 < len(self.t) else None
        noun = t(j + 2)
        if not other or m is None or noun not in ("rows", "columns", "cols") or {side, other} not in (
                {"north", "south"}, {"east", "west"}):
            return None
        if noun.startswith("row") != (side in ("north", "south")):
            raise RegionError(f"'{t(j)} {t(j + 1)} {noun}' mixes rows and columns with the wrong sides")
        return R.union([R.edge_rows(side, n, self.w, self.h), R.edge_rows(other, m, self.w, self.h)]), j + 3

    def edge_apposition(self, side: str, k: int) -> tuple[int, int] | None:
        """", the outermost column", ", the one column", ", one row", ", the outer four columns" at
        ``k`` after an edge said with no count: how many of its lines it is (count, next index).
        A line with a number of its own (", row 3") is a place of its own; lines of the other axis
        are refused."""
        t = self.tok
        comma = t(k) == ","  # or none before a count: "the east edge 2 columns", "the w edge 3 cols"
        if not comma and (k >= len(self.t) or _num(self.t[k]) is None or t(k + 1) not in _LINE_NOUNS):
            return None
        j = k + comma
        while t(j) in _APPOSED:
            j += 1
        n = _num(self.t[j]) if j < len(self.t) else None
        j += n is not None
        while t(j) in _APPOSED:
            j += 1  # "the two outermost columns"
        noun = t(j)
        if noun not in _LINE_NOUNS or j == k + comma or (n is None and noun.endswith("s")) or (
                j + 1 < len(self.t) and _num(self.t[j + 1]) is not None) or t(j + 1) in ("deep", "wide", "thick"):
            return None  # ", two columns deep": the edge's depth, read as before
        if noun not in ("line", "lines") and noun.startswith("row") != (side in ("north", "south")):
            raise RegionError(f"the {side} edge is {'rows' if side in ('north', 'south') else 'columns'}, not {noun}")
        return (1 if n is None else n), j + 1

    def _outermost_on_side(self, j: int) -> tuple[Region, int] | None:
        """"the two outermost columns on the left", "the outermost three columns on the east
        side", "the 2 outer rows on that side" (the side said before): that many edge lines."""
        t = self.tok
        first = t(j) in ("outermost", "outer")
        lead = _num(self.t[j + first]) if j + first < len(self.t) else None
        if lead is None and first and t(j + 1) in ("row", "column", "col") and t(j + 2) in ("on", "at", "along"):
            side, k = self._side_after(j + 2, t(j + 1) == "row")  # "the outermost column on that side": one
            return (R.edge_rows(side, 1, self.w, self.h), k) if side else None
        if lead is None or (not first and t(j + 1) not in ("outermost", "outer")):
            return None
        noun = t(j + 2)
        if noun not in ("rows", "columns", "cols") or t(j + 3) not in ("on", "at", "along"):
            return None
        side, k = self._side_after(j + 3, noun == "rows")
        return (R.edge_rows(side, lead, self.w, self.h), k) if side else None

    def _counted_column_before(self, j: int, word: str) -> bool:
        """Whether "the <word> column(s)" was said just before ``j`` in its sentence ("the last column
        and the last row"): lines counted the same way in one breath are counted by number, and a
        column's first and last go by number (west to east)."""
        t = self.tok
        for i in range(j - 1, max(-1, j - 8), -1):
            if t(i) in (".", ";", "!", "?", "\n"):
                return False
            if t(i) in ("column", "columns") and _FIRST_LAST.get(t(i - 1)) == _FIRST_LAST.get(word):
                return True
        return False

    def _apposed_side(self, k: int, rows: bool, end: str) -> tuple[str, int]:
        """The side said after a comma for lines counted from no side: ", the northernmost one",
        ", the top one(s)", ", the easternmost column": (side, next index), or ("", k). A side that
        the count cannot start from ("the first column, the easternmost one") is refused."""
        t = self.tok
        if t(k) != "," or t(k + 1) != "the":
            return "", k
        word = t(k + 2)
        side = _EXTREME.get(word) or _VERT.get(word) or _HORIZ.get(word) or ""
        noun = t(k + 3)
        if not side or noun not in ("one", "ones", "row", "rows", "column", "columns", "line", "lines"):
            return "", k
        if (side in ("north", "south")) != rows or noun.startswith(("row", "column")) and noun.startswith("row") != rows:
            raise RegionError(f"'the {end} {'row' if rows else 'column'}, the {word} {noun}' mixes rows and columns")
        if not rows and side != ("west" if _FIRST_LAST.get(end) == "first" else "east"):
            raise RegionError(f"the {end} column counts from the {'west' if end == 'first' else 'east'}, not the {side}; "
                              "give its number, e.g. 'column 0'")
        return side, k + 4

    def _side_said_before(self, k: int) -> str:
        """The one side named with its edge before ``k`` ("along the east boundary", "the north
        edge"), or "" where none or two different sides were said."""
        t = self.tok
        sides = {_VERT.get(t(i)) or _HORIZ.get(t(i)) or "" for i in range(k) if t(i + 1) in _SIDE_NOUNS} - {""}
        return sides.pop() if len(sides) == 1 else ""

    def _side_before(self, j: int, rows: bool) -> str:
        """The side said just before ("east end, last 3 columns"; "the west side: the first two
        columns"), or ""."""
        t = self.tok
        k = j - 1 - (t(j - 1) == "the")
        k -= t(k) in (",", ":", "-")
        if t(k) not in ("end", "side", "edge"):
            return ""
        side = _VERT.get(t(k - 1)) or _HORIZ.get(t(k - 1))
        return side if side and (side in ("north", "south")) == rows else ""

    def _middle_lines(self, j: int) -> tuple[Region, int] | None:
        """"the middle column", "the centre row", "the middle two rows", "the central 4 columns":
        lines about the field's middle; refused where they cannot sit exactly in it (the middle
        column of 12 is 5 or 6)."""
        t = self.tok
        mids = ("middle", "centre", "center", "central")
        lead = _num(self.t[j]) if t(j + 1) in mids else None  # "the 3 middle rows"
        if t(j) not in mids and lead is None:
            return None
        j += lead is not None
        count = lead or (_num(self.t[j + 1]) if j + 1 < len(self.t) else None)
        k = j + 1 + (count is not None and lead is None)
        noun, c = t(k), count or 1
        if noun not in ("row", "rows", "column", "columns") or (c > 1) != noun.endswith("s") or _num(
                self.t[k + 1] if k + 1 < len(self.t) else None) is not None:
            return None  # "the middle rows 4 and 5": numbered lines
        rows = noun.startswith("row")
        n = self.h if rows else self.w
        if (n - c) % 2 or c > n:
            lines = "rows" if rows else "columns"
            raise RegionError(f"{n} {lines} have no middle {'' if c == 1 else f'{c} '}{noun} that sits exactly in the "
                              f"middle; name them, e.g. '{lines} {(n - c) // 2} to {(n + c) // 2}'")
        lo = (n - c) // 2
        return (R.rows if rows else R.columns)(lo, lo + c - 1, self.w, self.h), k + 1

    def _both_edges(self, j: int) -> tuple[Region, int] | None:
        """"the left and right columns", "the top and bottom rows", "the east and west edges":
        the outermost line on each of two opposite sides."""
        t = self.tok
        s1 = _VERT.get(t(j)) or _HORIZ.get(t(j))
        k = j + 2 + (t(j + 2) == "the")
        s2 = _VERT.get(t(k)) or _HORIZ.get(t(k))
        count = _num(self.t[k + 1]) if k + 1 < len(self.t) else None  # "the top and bottom 2 rows"
        noun = t(k + 1 + (count is not None))
        if not s1 or not s2 or t(j + 1) not in ("and", "&") or {s1, s2} not in ({"north", "south"}, {"east", "west"}):
            return None
        if noun not in ("rows", "columns", "cols", "edges", "borders", "boundaries", "edge", "border"):
            return None
        if noun in ("rows", "columns", "cols") and noun.startswith("row") != (s1 in ("north", "south")):
            raise RegionError(f"'{t(j)} and {t(k)} {noun}' mixes rows and columns with the wrong sides")
        end = k + 2 + (count is not None)
        depth = self.depth(end + (t(end) == ",")) if count is None else None  # "the north and south edges, 2 rows deep"
        unit = t(end + (t(end) == ",") + 1)
        if depth is not None and unit.startswith(("row", "column")) and unit.startswith("row") != (s1 in ("north", "south")):
            raise RegionError(f"the {t(j)} and {t(k)} {noun} are {'rows' if s1 in ('north', 'south') else 'columns'}, not {unit}")
        n, end = (count, end) if count is not None else depth if depth is not None else (1, end)
        return R.union([R.edge_rows(s1, n, self.w, self.h), R.edge_rows(s2, n, self.w, self.h)]), end

    def _strip_with_width(self, j: int) -> tuple[Region, int] | None:
        """"a strip 2 columns wide along the west edge", "the 2 column wide strip on the west", "a
        band 3 rows deep along the south": the lines of that width on that side."""
        t = self.tok
        if t(j) in _STRIPS:
            depth, unit = self.depth(j + 1), t(j + 2)
        else:
            n = _num(self.t[j]) if j < len(self.t) else None
            k0 = j + 1 + (t(j + 1) == "-")
            unit = t(k0)
            named = _noun_like(t(k0 + 2)) and t(k0 + 3) in _STRIPS  # "a 4 cells wide cliff band": what the strip is
            ok = n is not None and unit in _UNITS and t(k0 + 1) in ("wide", "deep", "thick") and (t(k0 + 2) in _STRIPS or named)
            depth = (n, k0 + 3 + named) if ok else None  # type: ignore[assignment]
        if depth is None:
            return None
        for rows in (True, False):
            side, k = self._side_after(depth[1], rows)
            if side:
                if unit.startswith(("row", "column")) and unit.startswith("row") != rows:
                    raise RegionError(f"a strip {depth[0]} {unit} wide on the {side} side mixes rows and columns")
                return R.edge_rows(side, depth[0], self.w, self.h), k
        return None
