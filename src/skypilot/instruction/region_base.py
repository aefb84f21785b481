"""The region reader's base: token access and the small readers every region form uses
(cells, signed numbers, number lists, open ends, depths, corners, block sizes, axis values)."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon import (
    _COMPASS2,
    _HORIZ,
    _ORDINALS,
    _QUAD_OF,
    _ROMAN,
    _VERT,
)
from skypilot.instruction.region_words import (
    _AXIS_WORDS,
    _CORNER_OF_QUAD,
    _DEPTH_UNITS,
    _DEPTH_WORDS,
    _LENGTH_UNITS,
    _OPEN_BOUNDS,
    _OPEN_END_WORDS,
    _OPEN_ENDS,
    Special,
    _num,
)
from skypilot.instruction.tokens import Token
from skypilot.regions import Region, RegionError

_CORNER_NOUNS = {"corner", "corners", "quadrant", "quarter", "part", "side", "hand", "area", "section"}

# "from row 6 northwards", "column 3 and east": the way a line's open end goes (axis, to the far side)
_COMPASS_ENDS = dict.fromkeys(("north", "northward", "northwards", "above", "upwards"), ("y", True))
_COMPASS_ENDS.update(dict.fromkeys(("south", "southward", "southwards", "below", "downwards"), ("y", False)))
_COMPASS_ENDS.update(dict.fromkeys(("east", "eastward", "eastwards"), ("x", True)))
_COMPASS_ENDS.update(dict.fromkeys(("west", "westward", "westwards"), ("x", False)))
_CELL_NOUNS = ("cell", "square", "point", "position", "spot")  # a noun of one cell before its coordinates
_SIZE_UNITS = ("cell", "square")  # "a 3-cell by 3-cell block"
_SIZE_PLURALS = ("cells", "squares")  # "3 cells by 3 cells", "four squares by four"
_WAY_TO = ("up", "down", "right", "left", "over", "across", "all", "the", "way", "through", "on")
_OFFSET_WAYS = {"across": "x", "along": "x", "east": "x", "right": "x", "over": "x", "up": "y", "north": "y"}
_OFFSET_UNITS = {"cell", "cells", "square", "squares", "column", "columns", "row", "rows", "places", "steps"}


class _ReaderBase:
    """Token access and the shared sub-readers of :class:`~skypilot.instruction.regions._RegionReader`."""

    def _said_inclusive(self, k: int) -> int:
        """The index after "inclusive", "(both ends) included", ", both inclusive" at ``k``: words
        that say a range holds its ends, as every range here does."""
        t = self.tok
        j = k + (t(k) in (",", "(")) + (t(k + (t(k) in (",", "("))) in ("both", "all"))
        j += t(j) in ("ends", "end", "limits", "lines", "numbers")
        if j > k and t(j) in ("inclusive", "included", "counted", "including") or t(k) in ("inclusive", "included"):
            j = j if j > k else k
            return j + 1 + (t(j + 1) == ")")
        return k

    def __init__(self, toks: list[Token], width: int, height: int):
        self.t, self.w, self.h = toks, width, height
        self.edge_side = ""  # set by _read_side: the region just read is a side's edge of depth 1 ...
        self.half_side = ""  # ... or a side's half (both may be refined by what follows them)
        self.edge_lines: tuple[str, int] | None = None  # the side's N outermost lines ("... of the east half")
        self.grid_ref = False  # after "the square at": "column 10, row 3" is one cell
        self.looking_back = False  # reading the places said before a pronoun ("centred on it")

    def tok(self, i: int) -> str:
        return self.t[i].text if 0 <= i < len(self.t) else ""

    # cells: (x, y) / [x, y] / (x y) / x=3, y=4
    def cell(self, i: int) -> tuple[tuple[int, int], int] | None:
        if self.tok(i) in ("(", "["):
            j = i + 1
            x, j = self.signed(j)
            if x is None:
                return None
            if self.tok(j) in (",", ";"):
                j += 1
            y, j = self.signed(j)
            if y is None or self.tok(j) not in (")", "]"):
                return None
            return (x, y), j + 1
        if self.tok(i) in ("x", "easting"):  # "x=3, y=4", "easting 4, northing 7"
            j = i + 1 + (self.tok(i + 1) in ("=", ":"))
            x, j = self.signed(j)
            if x is None:
                return None
            j += self.tok(j) in (",", "and")
            if self.tok(j) != ("y" if self.tok(i) == "x" else "northing"):
                return None
            j += 1 + (self.tok(j + 1) in ("=", ":"))
            y, j = self.signed(j)
            if y is None:
                return None
            return (x, y), j
        return None

    def corner_cell(self, i: int) -> tuple[tuple[int, int], int] | None:
        """A rectangle's corner at ``i``: a cell, or a bare pair "2,2" (only where a corner is
        expected: after "from" / "between" / "box", with a second corner to pair it), either
        after a noun of one cell ("from cell 5,5 to cell 7,7")."""
        i += self.tok(i) in _CELL_NOUNS and (self.tok(i + 1) in ("(", "[") or _num(self.t[i + 1] if i + 1 < len(self.t) else None)
                                              is not None)
        c = self.cell(i)
        if c is not None or self.tok(i + 1) != ",":
            return c
        x, y = (_num(self.t[i]) if i < len(self.t) else None), (_num(self.t[i + 2]) if i + 2 < len(self.t) else None)
        if x is None or y is None or self.tok(i + 3) == "," and _num(self.t[i + 4] if i + 4 < len(self.t) else None) is not None:
            return None  # "2, 3, 4": a list, no pair
        return (x, y), i + 3

    def signed(self, j: int) -> tuple[int | None, int]:
        neg = self.tok(j) == "-"
        n = _num(self.t[j + neg]) if j + neg < len(self.t) else None
        if n is None:
            return None, j
        return (-n if neg else n), j + neg + 1

    def open_end(self, k: int) -> tuple[bool, int] | None:
        """"and up" / "and above" / "onwards" (True: to the far side) or "and below" (False:
        to 0) at ``k``: (direction, next index)."""
        if self.tok(k) in _OPEN_END_WORDS:
            return _OPEN_END_WORDS[self.tok(k)], k + 1
        pair = (self.tok(k), self.tok(k + 1))
        if pair in _OPEN_ENDS and self.place_follows(k + 2):
            return None  # "south of row 2 and above row 7": a second range, never this line's open end
        if pair in _OPEN_ENDS:
            return _OPEN_ENDS[pair], k + 2
        if pair in (("or", "more"), ("or", "higher"), ("or", "above"), ("or", "greater")):
            return True, k + 2
        if pair in (("or", "less"), ("or", "lower"), ("or", "below"), ("or", "fewer")):
            return False, k + 2
        return None

    def place_follows(self, k: int) -> bool:
        """Whether a place starts at ``k`` (an axis word, a number, a cell, "the", "of"; a bracket
        of words is a note): after
        "and above" it makes "above" a range of its own, not an open end."""
        after = self.tok(k)
        return after in _AXIS_WORDS or after in ("the", "of", "=") or self.cell(k) is not None or (
            k < len(self.t) and _num(self.t[k]) is not None)  # "rows 6 and up (people working)": a note

    def compass_end(self, axis: str, k: int) -> tuple[bool, int] | None:
        """"northwards", "and north", "to the east", "and everything north of it" after a line of
        ``axis`` at ``k``: (True: to the far side, False: to 0; next index), or None (a direction
        of the other axis is no end of this line)."""
        t = self.tok
        j = k + (t(k) == "and")
        if j > k and t(j) in ("everything", "all", "anything"):
            j += 1 + (t(j + 1) in ("that", "which")) + (t(j + 1) in ("that", "which") and t(j + 2) in ("is", "lies"))
            if t(j + 1) not in ("of", "from") or t(j + 2) not in ("it", "that", "this", "there", "them"):
                return None
            way, nxt = _COMPASS_ENDS.get(t(j), ("", False)), j + 3
        elif t(j) in _WAY_TO or t(j) == "to":  # "to the north", "up to the top", "all the way to the east edge"
            while t(j) in _WAY_TO and j - k < 4:
                j += 1
            e = j + 1 + (t(j + 1) == "the")
            e += t(e) in ("far", "very")
            if t(j) == "to" and t(e) == "end":  # "x from 7 to the end": the far end, as lines are counted
                e += 1
                e += 3 * (t(e) == "of" and t(e + 1) == "the" and t(e + 2) in ("field", "map", "grid", "area"))
                return True, e
            side = _VERT.get(t(j + 1 + (t(j + 1) == "the"))) or _HORIZ.get(t(j + 1 + (t(j + 1) == "the")))
            if t(j) != "to" or not side:
                return None
            way = {"north": ("y", True), "south": ("y", False), "east": ("x", True), "west": ("x", False)}[side]
            nxt = j + 2 + (t(j + 1) == "the")
            if t(nxt) == "of" and t(nxt + 1) != "the" or t(nxt) == "of" and t(nxt + 2) not in ("field", "map", "grid", "area"):
                return None  # "column 3 to the left of the barn": where it is, not how far it goes
            nxt += t(nxt) in ("edge", "side", "end", "border", "boundary", "row", "column")
            nxt += 3 * (t(nxt) == "of" and t(nxt + 1) == "the" and t(nxt + 2) in ("field", "map", "grid", "area"))
        else:
            way, nxt = _COMPASS_ENDS.get(t(j), ("", False)), j + 1
            if j > k and self.place_follows(j + 1):
                return None  # "row 6 and above the barn", "column 3 and east of row 2": a place of its own
        if way[0] != axis:
            return None
        return way[1], nxt

    def _ranged(self, axis: str, lo: int, hi: int, k: int) -> tuple[Region, int]:
        """Rows / columns ``lo..hi``, extended to the field's edge by an open end after ``k``."""
        far = (self.h if axis == "y" else self.w) - 1
        end = (self.open_end(k) or self.compass_end(axis, k)) if lo == hi else None
        if end is None:
            return self._axis_region(axis, lo, hi), k
        return self._axis_region(axis, lo, far) if end[0] else self._axis_region(axis, 0, hi), end[1]

    def way_to(self, k: int) -> int:
        """After "up to", "over to", "through to", "all the way (up) to", "right up to" at ``k``:
        the index after "to" (the far end comes next), or ``k`` where no such words stand."""
        j = k
        while self.tok(j) in _WAY_TO and j - k < 5:
            j += 1
        return j + 1 if j > k and self.tok(j) in ("to", "till", "until") else k  # "up till 2"

    def numlist(self, i: int) -> tuple[list[tuple[int, int]], int]:
        """``2``, ``2-4``, ``2 to 4``, ``2, 3 and 5`` -> inclusive ranges."""
        out: list[tuple[int, int]] = []
        j = i
        while True:
            a = _num(self.t[j]) if j < len(self.t) else None
            if a is None:
                break
            j += 1
            way = self.way_to(j)  # "2 up to 5", "2 through to 5", "2 all the way to 5"
            if way > j and way < len(self.t) and _num(self.t[way]) is not None:
                out.append((a, _num(self.t[way])))  # type: ignore[arg-type]
                j = way + 1
            elif self.tok(j) in ("-", "to", "through", "thru", "until", "till") and j + 1 < len(self.t) and _num(self.t[j + 1]) is not None:
                out.append((a, _num(self.t[j + 1])))  # type: ignore[arg-type]
                j += 2
            else:
                out.append((a, a))
            j2 = j + 1 + (self.tok(j) == "," and self.tok(j + 1) in ("and", "&"))  # "2, 5, and 7"
            if self.tok(j) in (",", "and", "&") and j2 < len(self.t) and _num(self.t[j2]) is not None:
                j = j2
                continue
            break
        return out, j

    def quadnums(self, i: int) -> tuple[list[int], int]:
        out: list[int] = []
        j = i
        while True:
            w = self.tok(j)
            n = _ROMAN.get(w) if w in _ROMAN else _num(self.t[j]) if j < len(self.t) else None
            if n is None and w in _ORDINALS:
                n = _ORDINALS[w]
            if n is None:
                break
            out.append(n)
            j += 1
            if self.tok(j) in (",", "and", "&") and (self.tok(j + 1) in _ROMAN or _num(self.t[j + 1] if j + 1 < len(self.t) else None) is not None):
                j += 1
                continue
            break
        return out, j

    def _lines_at(self, k: int) -> tuple[Region, int] | None:
        """The lines the region reader reads at ``k``, its edge / half state left as it was."""
        saved = self.edge_side, self.half_side, self.edge_lines
        try:
            got = self.read(k)
        except RegionError:
            got = None
        finally:
            self.edge_side, self.half_side, self.edge_lines = saved
        region, end = got if got is not None else (None, k)
        return (region, end) if isinstance(region, Region) else None

    def read(self, i: int) -> tuple[Region | Special, int] | None:
        """The region at ``i`` (the full reader's; the forms read nested regions through it)."""
        raise NotImplementedError

    def place_before(self, j: int) -> Region | None:
        """The place said last before token ``j`` (read as the lexer reads: left to right, each
        place once), or None; a pronoun's place ("centred on it", "all of it")."""
        places = self.places_before(j)
        return places[-1] if places else None

    def places_before(self, j: int, strict: bool = False) -> list[Region]:
        """The places said before token ``j``, in order (none while already looking back);
        ``strict``: only those ending before ``j`` (not the head words of the phrase at ``j``,
        "everything" in "everything east of it")."""
        if self.looking_back:
            return []
        self.looking_back = True  # a pronoun read on the way back names no place of its own
        places: list[Region] = []
        i = 0
        try:
            while i < j:
                try:
                    found = self.read(i)
                except RegionError:
                    found = None
                if found is None or found[1] > j - strict:
                    i += 1
                    continue
                if isinstance(found[0], Region):
                    places.append(found[0])
                i = found[1]
        finally:
            self.looking_back = False
        return places

    def depth(self, j: int) -> tuple[int, int] | None:
        """"two cells deep" / "3 rows wide" / "2 deep" at ``j``: (count, next index)."""
        n = _num(self.t[j]) if j < len(self.t) else None
        if n is None:
            return None
        k = j + 1 + (self.tok(j + 1) in _DEPTH_UNITS)
        if self.tok(k) not in _DEPTH_WORDS or (self.tok(k) == "in" and k == j + 1):
            return None
        return n, k + 1

    def _middle_block(self, nx: int, ny: int) -> Region:
        x0, y0 = max(0, (self.w - nx) // 2), max(0, (self.h - ny) // 2)
        box = R.rectangle((x0, y0), (x0 + nx - 1, y0 + ny - 1), self.w, self.h)
        return R.Region(f"the {nx} x {ny} block in the middle", box.cells)

    def axis_value(self, j: int) -> tuple[str, int | None, int]:
        """``x = 3`` / ``column 3`` / ``y 4`` / ``row 4`` at ``j``: (axis, number, next index);
        axis "" where ``j`` names no axis."""
        a = self.tok(j)
        axis = _AXIS_WORDS.get(a, "")
        if not axis:
            return "", None, j
        k = j + 1 + (self.tok(j + 1) in ("number", "#"))
        k += self.tok(k) in ("=", ":", "equals")  # "x equals 3", "y equal to 5"
        k += 2 * (self.tok(k) == "equal" and self.tok(k + 1) == "to")
        n = _num(self.t[k]) if k < len(self.t) else None
        return axis, n, k + (n is not None)

    def _axis_region(self, axis: str, a: int, b: int) -> Region:
        return (R.columns if axis == "x" else R.rows)(a, b, self.w, self.h)

    def corner_at(self, j: int) -> tuple[str, int] | None:
        """A corner named at ``j`` ("top-right", "north west", "NE", "upper left hand"):
        (ne / nw / se / sw, next index after an optional "corner")."""
        t = self.tok
        j += t(j) in ("far", "extreme", "very")  # "the far north-west corner"
        a, b = t(j), t(j + 1)
        vert = {**_VERT, "down": "south"}  # "the down-left quarter" (a non-native speaker's bottom-left)
        if a == "up" and (t(j - 1) in ("quadrant", "quarter", "the", "in", "at") or t(j + 2) in _CORNER_NOUNS):
            vert["up"] = "north"  # "the quadrant up right"; "up" alone before a side may be a way ("go up, right")
        if a in _COMPASS2:
            name, k = _CORNER_OF_QUAD[_COMPASS2[a][0]], j + 1
        elif (a in vert and b in _HORIZ) or (a in _HORIZ and b in vert):
            v, hz = (vert[a], _HORIZ[b]) if a in vert else (vert[b], _HORIZ[a])
            name, k = _CORNER_OF_QUAD[_QUAD_OF[(v, hz)]], j + 2
        else:
            return None
        k += t(k) == "hand"
        k += t(k) in ("corner", "corners")
        return name, k

    def of_whole(self, k: int) -> int:
        """The index after "of the field" / "of the map" / "of field" (an article dropped) at ``k``,
        or ``k``: the whole field said after a part of it names no region of its own."""
        t = self.tok
        if t(k) != "of":
            return k
        e = k + 1 + (t(k + 1) in ("the", "this", "our", "your", "my", "whole", "entire"))  # not "their": another's
        e += t(e) in ("whole", "entire")
        return e + 1 if t(e) in ("field", "map", "grid", "site") or t(e) == "area" and e > k + 1 else k

    def block_size(self, j: int) -> tuple[int, int, int] | None:
        """``3 by 3`` / ``3x3`` / ``3 x 2`` / ``three by three`` at ``j``: (columns, rows, next)."""
        t = self.tok
        n1 = _num(self.t[j]) if j < len(self.t) else None
        if n1 is None:
            return None
        k = j + 1 + (t(j + 1) == "-")
        unit = t(k) in _SIZE_UNITS + _SIZE_PLURALS and t(k + 1) in ("by", "x")  # "3-cell by 3-cell", "3 cells by 3"
        k += unit
        if t(k) not in ("by", "x"):
            return None
        k += 1 + (t(k + 1) == "-")
        n2 = _num(self.t[k]) if k < len(self.t) else None
        if n2 is None:
            return None
        k += 1
        k += t(k) == "-" and t(k + 1) in _SIZE_UNITS
        k += t(k) in _SIZE_UNITS and t(k - 1) == "-"
        k += unit and t(k) in _SIZE_UNITS + _SIZE_PLURALS  # "two squares by two squares": the unit said twice
        self._closed_cells(n1, n2, k)
        return n1, n2, k

    def _closed_cells(self, n1: int, n2: int, k: int) -> None:
        """Refuse a block size whose next words (in its clause) make it no exact count of cells:
        a length unit ("3 by 3 km", "(3 by 3 metres)": the reader does not know the cell's size, and
        reading it as cells would shrink or grow the hazard) or an open bound ("or bigger", "at least",
        "maybe bigger": the size said is a lower bound, so the exact block is too small an avoid)."""
        words = []
        for i in range(k, k + 4):
            if self.tok(i) in (".", ";", "!", "?", ")", "") or self.tok(i) == "and" and i > k:
                break
            words.append(self.tok(i))
        if words[:1] and words[0] in _LENGTH_UNITS:
            raise RegionError(f"'{n1} by {n2} {words[0]}': blocks are sized in cells here; say e.g. "
                              f"'a {n1} by {n2} cell block'")
        if any(w in _OPEN_BOUNDS for w in words) or words[:2] in (["at", "least"], ["or", "so"]):
            raise RegionError(f"'{n1} by {n2} {' '.join(words)}' is no exact size; give the whole block to avoid, "
                              f"e.g. 'the {n1 + 1} by {n2 + 1} block'")

    def offset_cell(self, j: int) -> tuple[tuple[int, int], int] | None:
        """"4 across and 13 up", "2 east, 5 north", "13 up 4 along": a cell counted from the
        south-west corner, each count with the way it goes: ((x, y), next index), or None."""
        got: dict[str, int] = {}
        k = j
        for n_said in range(2):
            k += n_said and self.tok(k) in (",", "and")
            first = _OFFSET_WAYS.get(self.tok(k), "") if self.tok(k) in ("east", "north") else ""
            k += bool(first)  # "east 5, north 3": the way said first, as a surveyor says it
            n = _num(self.t[k]) if k < len(self.t) else None
            if n is None:
                return None
            k += 1 + (self.tok(k + 1) in _OFFSET_UNITS)
            way = first or _OFFSET_WAYS.get(self.tok(k), "")
            if not way or way in got:
                return None
            got[way] = n
            k += not first
        origin = self._origin_after(k)
        if origin > k:
            return (got["x"], got["y"]), origin  # "2 east and 4 north from the origin"
        if self.tok(k) in ("of", "from", "past", "beyond") or self.tok(k + 1) in ("of", "from"):
            return None  # "2 east and 1 north of the mast": counted from a place, not the corner
        return (got["x"], got["y"]), k

    def _origin_after(self, k: int) -> int:
        """The index after "from the origin" / "of (0, 0)" / "from the south-west corner" at ``k``
        (what offsets count from anyway), or ``k``."""
        t = self.tok
        if t(k) not in ("from", "of"):
            return k
        j = k + 1 + (t(k + 1) == "the")
        if t(j) in ("origin", "start"):
            return j + 1
        if self.cell(j) and self.cell(j)[0] == (0, 0):  # type: ignore[index]
            return self.cell(j)[1]  # type: ignore[index]
        corner = self.corner_at(j)
        return corner[1] if corner is not None and corner[0] == "sw" else k

    def _cell_or_rect(self, j: int) -> tuple[Region, int]:
        c1, k = self.cell(j)  # type: ignore[misc]
        dots = 0
        while self.tok(k + dots) == "." and dots < 3:
            dots += 1  # "(1,1)..(3,3)": a range, never a sentence's end between two cells
        if dots >= 2 and self.cell(k + dots):
            c2, k2 = self.cell(k + dots)  # type: ignore[misc]
            return R.rectangle(c1, c2, self.w, self.h), k2
        if self.tok(k) == "-" and self.tok(k + 1) == ">" and self.cell(k + 2):
            c2, k2 = self.cell(k + 2)  # type: ignore[misc]  # "(2,2)->(4,4)"
            return R.rectangle(c1, c2, self.w, self.h), k2
        far = self.way_to(k)  # "(2,2) up to (4,4)", "(1,1) all the way to (3,3)"
        if far > k and self.cell(far):
            c2, k2 = self.cell(far)  # type: ignore[misc]
            return R.rectangle(c1, c2, self.w, self.h), k2
        second = self.second_corner(k)
        if second is not None:  # "(1,1) to (3,3)", "cell (1,1) to cell (3,3)"
            return R.rectangle(c1, second[0], self.w, self.h), second[1]
        return R.cell(c1, self.w, self.h), k

    def second_corner(self, k: int) -> tuple[tuple[int, int], int] | None:
        """A rectangle's far corner after its first: "to (3,3)", "until cell 5,10", "through
        4,6" at ``k`` ((cell, next index)), or None. Two cells joined by "to" are never two cells."""
        if self.tok(k) not in ("to", "-", "through", "thru", "until", "till"):
            return None
        j = k + 1 + (self.tok(k + 1) in _CELL_NOUNS)
        return self.cell(j) or (self.corner_cell(j) if self.tok(k) != "-" or j > k + 1 else None)
