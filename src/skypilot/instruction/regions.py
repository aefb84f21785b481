"""Stage 4b: items and the recursive-descent reader of region phrases (quadrants, halves, rows,
columns, cells, rectangles, centre, whole field, "the rest")."""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from skypilot import regions as R
from skypilot.instruction.lexicon import (
    _AREA_NOUNS,
    _COMPASS2,
    _EXTREME,
    _HALF_NOUNS,
    _HORIZ,
    _NUM_WORDS,
    _ORDINALS,
    _QUAD_OF,
    _QUAD_WORDS,
    _ROMAN,
    _VERT,
    _WHOLE_NOUNS,
    VOCABULARY,
    It,
)
from skypilot.instruction.tokens import Token
from skypilot.regions import Region, RegionError

# words of the range readers
_AXIS_WORDS = {"x": "x", "column": "x", "col": "x", "columns": "x", "cols": "x",
               "y": "y", "row": "y", "rows": "y"}
# "north of y = 6" -> (y, >): the direction names the side of the line that is meant
_RELATIVE = {"north": ("y", ">"), "northern": ("y", ">"), "above": ("y", ">"),
             "beyond": ("", ">"), "past": ("", ">"), "south": ("y", "<"), "southern": ("y", "<"), "below": ("y", "<"),
             "under": ("y", "<"), "beneath": ("y", "<"), "east": ("x", ">"), "right": ("x", ">"),
             "eastern": ("x", ">"), "west": ("x", "<"), "left": ("x", "<"), "western": ("x", "<")}
_BARE_RELATIVE = {"above", "below", "under", "beneath", "beyond", "past"}  # "over row 4" is on it
_DEMONSTRATIVES = {"that", "this", "those", "these"}  # "above y = 5": no "of" needed
_COMPARE_WORDS = [(tuple(w.split()), op) for w, op in (
    ("greater than or equal to", ">="), ("less than or equal to", "<="), ("greater than", ">"),
    ("more than", ">"), ("bigger than", ">"), ("larger than", ">"), ("higher than", ">"),
    ("less than", "<"), ("smaller than", "<"), ("lower than", "<"), ("above", ">"), ("over", ">"),
    ("below", "<"), ("under", "<"), ("at least", ">="), ("at most", "<="))]
_RANGE_HEADS = {"everything", "anything", "everywhere", "wherever", "all", "whatever", "cells", "area", "part",
                "region", "bit", "section", "portion", "zone", "strip", "band", "stretch", "side"}
_RANGE_GLUE = {"the", "of", "every", "cell", "with", "that", "which", "are", "is", "lying", "located", "to",
               "its", "their", "whose", "field", "map", "grid", "search", "where"}
_BLOCK_NOUNS = {"block", "square", "area", "patch", "section", "region", "zone", "box", "grid", "piece"}
_CORNER_OF_QUAD = {1: "ne", 2: "nw", 3: "sw", 4: "se"}
# "rows 5 and up" (True: to the far side), "rows 3 and below" (False: to 0)
_OPEN_END_WORDS = {"upwards": True, "upward": True, "onwards": True, "onward": True}
_OPEN_ENDS = {("and", w): True for w in ("up", "above", "higher", "upwards", "beyond", "over", "onwards", "more")}
_OPEN_ENDS.update({("and", w): False for w in ("down", "below", "lower", "downwards", "under", "less")})
_CORNER_CELL = {"ne": (1, 1), "nw": (0, 1), "sw": (0, 0), "se": (1, 0)}  # x, y as 0 / the far side
_NTH = {w: i + 1 for i, w in enumerate(
    "first second third fourth fifth sixth seventh eighth ninth tenth eleventh twelfth".split())}
_STRIP_NOUNS = {"strip", "band", "stripe", "lane"}  # "the eastern strip": an edge of a width said apart
_DEPTH_UNITS = {"cell", "cells", "row", "rows", "column", "columns", "square", "squares"}
_DEPTH_WORDS = {"deep", "wide", "thick", "broad", "across", "in"}
_BOTH_EDGES = {("top", "bottom"): "y", ("bottom", "top"): "y", ("north", "south"): "y", ("south", "north"): "y",
               ("left", "right"): "x", ("right", "left"): "x", ("east", "west"): "x", ("west", "east"): "x"}


# --- 5. items -------------------------------------------------------------------------------------
class Special(str, Enum):
    REST = "rest"
    CONFIGURED = "configured no-fly zone"
    OBSTACLES = "obstacles"
    OUTSIDE = "outside the field"


@dataclass
class Item:
    kind: It
    value: object
    start: int  # token index range [start, end)
    end: int
    verb: bool = False  # for cues: verb-like (prefers forward)
    prefix: bool = False  # decided later: attaches forward
    margin: int = 0  # for an avoid cue: cells kept clear around its region ("stay 2 cells away from")


def _noun_like(word: str) -> bool:
    """A word that could be a noun we do not know ("the east third", "the north paddock"): a
    side word before it is then no half."""
    return word.isalpha() and word not in VOCABULARY


def _num(tok: Token | None) -> int | None:
    if tok is None:
        return None
    if tok.is_num:
        return int(tok.text) if len(tok.text) <= 6 else 10**6  # huge -> out of field, not a crash
    return _NUM_WORDS.get(tok.text)


_Result = tuple[Region | Special, int] | None  # a region (or special) and the token after it


class _Pass(Enum):
    NEXT = "not this reader's words"  # a sub-reader's "try the next one" (None is "no region here")


class _RegionReader:
    """Recursive-descent reader for region phrases over the token list."""

    def __init__(self, toks: list[Token], width: int, height: int):
        self.t, self.w, self.h = toks, width, height
        self.edge_side = ""  # set by _read_side: the region just read is a side's edge of depth 1 ...
        self.half_side = ""  # ... or a side's half (both may be refined by what follows them)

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
        if self.tok(i) == "x":
            j = i + 1 + (self.tok(i + 1) in ("=", ":"))
            x, j = self.signed(j)
            if x is None:
                return None
            j += self.tok(j) in (",", "and")
            if self.tok(j) != "y":
                return None
            j += 1 + (self.tok(j + 1) in ("=", ":"))
            y, j = self.signed(j)
            if y is None:
                return None
            return (x, y), j
        return None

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
        if pair in _OPEN_ENDS:
            return _OPEN_ENDS[pair], k + 2
        if pair in (("or", "more"), ("or", "higher"), ("or", "above"), ("or", "greater")):
            return True, k + 2
        if pair in (("or", "less"), ("or", "lower"), ("or", "below"), ("or", "fewer")):
            return False, k + 2
        return None

    def _ranged(self, axis: str, lo: int, hi: int, k: int) -> tuple[Region, int]:
        """Rows / columns ``lo..hi``, extended to the field's edge by an open end after ``k``."""
        far = (self.h if axis == "y" else self.w) - 1
        end = self.open_end(k) if lo == hi else None
        if end is None:
            return self._axis_region(axis, lo, hi), k
        return self._axis_region(axis, lo, far) if end[0] else self._axis_region(axis, 0, hi), end[1]

    def numlist(self, i: int) -> tuple[list[tuple[int, int]], int]:
        """``2``, ``2-4``, ``2 to 4``, ``2, 3 and 5`` -> inclusive ranges."""
        out: list[tuple[int, int]] = []
        j = i
        while True:
            a = _num(self.t[j]) if j < len(self.t) else None
            if a is None:
                break
            j += 1
            if self.tok(j) in ("-", "to", "through", "thru", "until", "till") and j + 1 < len(self.t) and _num(self.t[j + 1]) is not None:
                out.append((a, _num(self.t[j + 1])))  # type: ignore[arg-type]
                j += 2
            else:
                out.append((a, a))
            if self.tok(j) in (",", "and", "&") and j + 1 < len(self.t) and _num(self.t[j + 1]) is not None:
                j += 1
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

    def read(self, i: int) -> tuple[Region | Special, int] | None:
        """Region starting at token ``i`` (after optional determiners), or None; an edge or
        half may be refined by what follows ("..., two cells deep", "the north half of column 4")."""
        self.edge_side = self.half_side = ""
        r = self._read_head(i)
        edge, half = self.edge_side, self.half_side
        if r is None or not isinstance(r[0], Region):
            return r
        region, k = r
        if edge:
            depth = self.depth(k + (self.tok(k) == ","))
            if depth is not None:
                return R.edge_rows(edge, depth[0], self.w, self.h), depth[1]
        if half and self.tok(k) == "of":
            inner = self.read(k + 1)
            if inner is not None and isinstance(inner[0], Region):
                return R.half_of(half, inner[0]), inner[1]
        return r

    def depth(self, j: int) -> tuple[int, int] | None:
        """"two cells deep" / "3 rows wide" / "2 deep" at ``j``: (count, next index)."""
        n = _num(self.t[j]) if j < len(self.t) else None
        if n is None:
            return None
        k = j + 1 + (self.tok(j + 1) in _DEPTH_UNITS)
        if self.tok(k) not in _DEPTH_WORDS or (self.tok(k) == "in" and k == j + 1):
            return None
        return n, k + 1

    def _read_head(self, i: int) -> tuple[Region | Special, int] | None:
        j = i
        while self.tok(j) in ("the", "a", "an", "this", "that"):
            j += 1
        early = self._read_lead(i, j)
        if early is not None:
            return early
        if self.tok(j) in _RANGE_HEADS:
            # "everything south of y = 4", "all cells left of x = 3", "the area from x = 3 to x = 5"
            k = j
            while self.tok(k) in _RANGE_HEADS | _RANGE_GLUE:
                k += 1
            ranged = self._read_range(k)
            if isinstance(ranged, tuple):
                return ranged
        r = self._read(j)
        if r is None:
            return None
        region, k = r
        # trailing nouns that add nothing: "the top-left quadrant of the field"
        while self.tok(k) in _QUAD_WORDS | {"corner", "area", "part", "section", "region", "zone", "square", "block", "sector",
                                            "one", "ones"}:  # "the bottom-right one"
            k += 1
        if self.tok(k) == "of" and self.tok(k + 1) == "the" and self.tok(k + 2) in ("field", "map", "grid", "area", "search"):
            k += 3 + (self.tok(k + 2) == "search" and self.tok(k + 3) == "area")
        return region, k

    def _read_lead(self, i: int, j: int) -> _Result:
        """Forms told by their first words: "in the top right corner, a 2 by 2 block", "half of
        the field, the northern one", "all quadrants but the third"."""
        t = self.tok
        corner = self.corner_at(j)
        if corner is not None and t(corner[1]) == ",":
            k = corner[1] + 1
            k += t(k) in ("a", "an", "the")
            size = self.block_size(k)
            if size is not None:
                k2 = size[2] + (t(size[2]) in ("cell", "cells"))
                k2 += t(k2) in _BLOCK_NOUNS
                return R.corner_block(corner[0], size[0], size[1], self.w, self.h), k2
        if t(j) == "half" and t(j + 1) == "of":
            inner = self.read(j + 2)
            k = inner[1] if inner is not None else j + 2
            side = _VERT.get(t(k + 2)) or _HORIZ.get(t(k + 2)) if t(k) == "," and t(k + 1) == "the" else None
            if inner is not None and isinstance(inner[0], Region) and side and t(k + 3) in ("one", "half", "side"):
                return R.half_of(side, inner[0]), k + 4
            return None
        a = t(j)
        nth = _NTH.get(a) or (int(a[:-2]) if a[:-2].isdigit() and a[-2:] in ("st", "nd", "rd", "th") else None)
        if nth is not None and t(j + 1) in ("row", "column", "col") and t(j + 2) == "from" and t(j + 3) == "the":
            side = _VERT.get(t(j + 4)) or _HORIZ.get(t(j + 4))  # "the third column from the left"
            if side and (side in ("north", "south")) == (t(j + 1) == "row"):
                n = self.h if side in ("north", "south") else self.w
                if not 1 <= nth <= n:
                    raise RegionError(f"there is no {a} {t(j + 1)} from the {t(j + 4)} on a side of {n}")
                idx = nth - 1 if side in ("south", "west") else n - nth
                k = j + 5 + (t(j + 5) in ("side", "edge", "end", "border"))
                return (R.rows if side in ("north", "south") else R.columns)(idx, idx, self.w, self.h), k
        if (a in _ORDINALS or a in _ROMAN) and t(i - 1) in ("but", "except") and t(i - 2) in _QUAD_WORDS:
            n = _ORDINALS.get(a) or _ROMAN[a]  # "all quadrants but the third"
            return R.quadrant(n, self.w, self.h), j + 1 + (t(j + 1) == "one")
        return None

    def _read(self, j: int) -> _Result:
        """The region at token ``j``: each kind of phrase is tried in turn, the first that
        claims the words decides (a claimed phrase may still read as None)."""
        for reader in (self._read_range, self._read_explicit, self._read_quadrant, self._read_side, self._outermost,
                       self._read_numbered):
            r = reader(j)
            if r is not _Pass.NEXT:
                return r
        return self._read_named(j)

    def _read_explicit(self, j: int) -> _Result | _Pass:
        """Cells and rectangles by their coordinates."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # explicit cells and rectangles
        if a in ("from", "between") and self.cell(j + 1):
            (c1, k) = self.cell(j + 1)  # type: ignore[misc]
            if t(k) in ("to", "and", "-", "through", "thru", "until", "till") and self.cell(k + 1):
                c2, k2 = self.cell(k + 1)  # type: ignore[misc]
                return R.rectangle(c1, c2, w, h), k2
            return None
        if a in ("rectangle", "box") :
            k = j + 1 + (t(j + 1) in ("from", "between", "with", "spanning"))
            k += t(k) in ("corners", "corner", "opposite")
            k += t(k) in ("corners", "at", "of")
            if self.cell(k):
                c1, k = self.cell(k)  # type: ignore[misc]
                k += t(k) in ("to", "and", "-", ",", "through")
                if self.cell(k):
                    c2, k2 = self.cell(k)  # type: ignore[misc]
                    return R.rectangle(c1, c2, w, h), k2
            raise RegionError("a rectangle needs two corners, e.g. 'from (1, 1) to (4, 6)'")
        if a in ("cell", "point", "position", "location", "spot", "at") and not self.cell(j):
            k = j + 1 + (t(j + 1) in ("at", "number"))
            x, k2 = self.signed(k)
            if x is not None:
                k2 += t(k2) in (",", "and")
                y, k3 = self.signed(k2)
                if y is not None:
                    return R.cell((x, y), w, h), k3
                if a == "cell":
                    raise RegionError("a cell needs two coordinates, e.g. 'cell (3, 4)'")
            if a in ("cell", "point", "position", "spot", "location") and self.cell(k):
                return self._cell_or_rect(k)
            return None
        if self.cell(j):
            return self._cell_or_rect(j)
        if (  # a bare "3, 4" (rows / columns / quadrant lists were read before we get here)
            self.t[j].is_num if j < len(self.t) else False
        ) and t(j + 1) == "," and j + 2 < len(self.t) and self.t[j + 2].is_num and t(j + 3) not in ("-", "to") and not (
            # "3, 4, 5": a third number makes the pair ambiguous; "3,4 and 5,6" is two cells
            t(j + 3) in (",", "and") and j + 4 < len(self.t) and self.t[j + 4].is_num and t(j + 5) != ","
        ):
            return R.cell((_num(self.t[j]), _num(self.t[j + 2])), w, h), j + 3  # type: ignore[arg-type]
        return _Pass.NEXT

    def _read_quadrant(self, j: int) -> _Result | _Pass:
        """Quadrants by number, name or compass corner."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # quadrants
        if a in _QUAD_WORDS or a == "q":
            nums, k = self.quadnums(j + 1)
            if not nums:
                k = j + 1 + (t(j + 1) in ("in", "at", "on", "to"))
                k += t(k) == "the"
                corner = self.corner_at(k) if k > j + 1 else None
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
        if a in _COMPASS2:
            return R.quadrant(_COMPASS2[a][0], w, h), j + 1
        if (a in _VERT and t(j + 1) in _HORIZ) or (a in _HORIZ and t(j + 1) in _VERT):
            v, hz = (_VERT.get(a), _HORIZ.get(t(j + 1))) if a in _VERT else (_VERT[t(j + 1)], _HORIZ[a])
            k = j + 2 + (t(j + 2) == "hand")
            if t(k) == "corner" and t(k + 1) == "cell":
                x = 0 if hz == "west" else w - 1
                y = 0 if v == "south" else h - 1
                return R.cell((x, y), w, h), k + 2
            return R.quadrant(_QUAD_OF[(v, hz)], w, h), k  # type: ignore[index]
        return _Pass.NEXT

    def _read_side(self, j: int) -> _Result | _Pass:
        """Edge rows / columns and halves named by their side."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        lead = _num(self.t[j]) if j < len(self.t) else None
        s2 = _VERT.get(t(j + 1)) or _HORIZ.get(t(j + 1)) or _EXTREME.get(t(j + 1))
        if lead is not None and t(j + 1) in ("rows", "columns", "cols", "row", "column") and t(j + 2) in (
            "on", "at", "along", "of", "nearest", "closest"
        ):  # "the two columns on the west side", "the 3 rows at the top"
            k = j + 3 + (t(j + 3) in ("the", "to"))
            k += t(k) == "the"
            s3 = _VERT.get(t(k)) or _HORIZ.get(t(k))
            if s3 and t(j + 1).startswith("row") == (s3 in ("north", "south")):
                return R.edge_rows(s3, lead, w, h), k + 1 + (t(k + 1) in ("side", "edge", "end", "border"))
        if lead is not None and s2 and t(j + 2) in ("rows", "columns", "cols", "row", "column"):
            # "the two rightmost columns", "the 3 top rows"
            if t(j + 2).startswith("row") != (s2 in ("north", "south")):
                raise RegionError(f"'{t(j + 1)} {t(j + 2)}' mixes a row or column with the wrong side")
            return R.edge_rows(s2, lead, w, h), j + 3
        # edge rows / columns: the top row, the left two columns, rightmost column, top edge
        side = _VERT.get(a) or _HORIZ.get(a) or _EXTREME.get(a)
        if side:
            k = j + 1
            k += t(k) == "hand"
            count = _num(self.t[k]) if k < len(self.t) else None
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
                self.edge_side = side if count == 1 and t(j + 1) not in ("1", "one") else ""
                return R.edge_rows(side, count, w, h), k + 1
            if a in _EXTREME:
                return R.edge_rows(side, 1, w, h), k
            if noun in _STRIP_NOUNS:
                return self._side_strip(side, noun, k + 1)
            if noun in ("third", "fifth", "quarter", "tenth"):
                return self._side_fraction(side, noun), k + 1
            if noun in _HALF_NOUNS:
                self.half_side = side
                return R.half(side, w, h), k + 1
            if self.tok(j - 1) == "the" and noun not in _VERT and noun not in _HORIZ and not _noun_like(noun):
                self.half_side = side
                return R.half(side, w, h), k  # "the north", "the left" (not "the east third")
            return None
        return _Pass.NEXT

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
        raise RegionError(f"how wide is the {side} {noun}? e.g. 'the {side} {noun}, two cells deep' or 'columns 8 to 9'")

    def _side_fraction(self, side: str, noun: str) -> Region:
        """"the east third" of a 12-wide field: its 4 eastern columns; refused where the side
        does not divide ("the east third" of 10 columns is 3 or 4)."""
        parts = {"third": 3, "fifth": 5, "quarter": 4, "tenth": 10}[noun]
        n = self.h if side in ("north", "south") else self.w
        if n % parts:
            raise RegionError(f"the {side} {noun} of {n} {'rows' if side in ('north', 'south') else 'columns'} "
                              "is not a whole number of them; name them, e.g. 'columns 7 to 9'")
        return R.edge_rows(side, n // parts, self.w, self.h)

    def _outermost(self, j: int) -> _Result | _Pass:
        """"the outermost rows (at the top and bottom)", "the outer columns": both edges."""
        t = self.tok
        if t(j) not in ("outermost", "outer") or t(j + 1) not in ("rows", "columns", "cols"):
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
            k = j + 1 + (t(j + 1) in ("number", "y", "x", "#"))
            k += t(k) in ("=", ":")
            ranges, k2 = self.numlist(k)
            if not ranges and t(j - 1) in _DEMONSTRATIVES:
                return None  # "so that row is a no-go": the row said before
            if not ranges:
                raise RegionError(f"which {a.rstrip('s')}? give a number (rows count from 0 at the south edge, columns from 0 at the west edge)")
            if j > 0 and t(j - 1) == "between" and len(ranges) == 2 and all(lo == hi for lo, hi in ranges):
                # "between rows 3 and 5" is the strip 3..5, not rows 3 and 5 (a hazard read as two lines
                # would leave row 4 flyable)
                ranges = [(min(ranges[0][0], ranges[1][0]), max(ranges[0][0], ranges[1][0]))]
            make = R.rows if a.startswith("row") else R.columns
            if len(ranges) == 1:  # "rows 5 and up", "columns 6 onwards", "rows 3 and below"
                return self._ranged("y" if a.startswith("row") else "x", *ranges[0], k2)
            return R.union([make(lo, hi, w, h) for lo, hi in ranges]), k2
        if a in ("edge", "border", "perimeter", "boundary") and t(j + 1) in ("on", "of", "at", "along"):
            k = j + 2 + (t(j + 2) == "the")
            side = _VERT.get(t(k)) or _HORIZ.get(t(k))
            if side:  # "the perimeter on the north side"
                return R.edge_rows(side, 1, w, h), k + 1 + (t(k + 1) in ("side", "end", "edge"))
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
        return _Pass.NEXT

    def _middle_block(self, nx: int, ny: int) -> Region:
        x0, y0 = max(0, (self.w - nx) // 2), max(0, (self.h - ny) // 2)
        box = R.rectangle((x0, y0), (x0 + nx - 1, y0 + ny - 1), self.w, self.h)
        return R.Region(f"the {nx} x {ny} block in the middle", box.cells)

    def _read_named(self, j: int) -> _Result:
        """The whole field, the rest, outside the field, obstacles."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # whole field and the rest
        if a in ("everything", "everywhere") and t(j + 1) == "else":
            return Special.REST, j + 2
        if a == "corner" and t(j + 1) in ("cell", "square", "spot", "point"):
            k = j + 2 + (t(j + 2) in ("at", "in", "on", "of"))
            k += t(k) == "the"
            corner = self.corner_at(k)
            if corner is not None:  # "the corner cell at the bottom left"
                c = _CORNER_CELL[corner[0]]
                return R.cell((c[0] * (w - 1), c[1] * (h - 1)), w, h), corner[1]
        k = j + (t(j) in ("four", "4", "all"))
        k += t(k) in ("four", "4")
        corners = [(0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1)]
        if t(k) == "corner" and t(k + 1) in ("cells", "squares"):  # "the four corner cells"
            return R.cells_region(corners, w, h, "the four corner cells"), k + 2
        if k > j and t(k) == "corners" and t(k - 1) in ("four", "4"):  # "all four corners"
            return R.cells_region(corners, w, h, "the four corner cells"), k + 1
        if a == "all" and t(j + 1) in ("but", "except", "apart", "save", "excluding", "besides", "minus", "other"):
            return R.whole(w, h), j + 1  # "avoid all but quadrant I"
        if a == "it" and t(j + 1) == "all":
            return R.whole(w, h), j + 2  # "cover it all"
        if a in ("everything", "everywhere", "anything") or (a == "all" and t(j + 1) in ("of", "areas", "cells", "")):
            k = j + 1 + (t(j + 1) == "of" and t(j + 2) == "it")
            k += t(k) == "it"
            return R.whole(w, h), k
        if a in ("whole", "entire", "full", "complete") and t(j + 1) in _WHOLE_NOUNS:
            return R.whole(w, h), j + 2
        if a in ("field", "map", "grid", "site") and self.tok(j - 1) == "the":
            return R.whole(w, h), j + 1
        if a in ("rest", "remainder", "elsewhere") or (a in ("remaining", "other") and t(j + 1) in _QUAD_WORDS | _AREA_NOUNS | {"areas", "cells", "parts", "regions", "sections", "quadrants"}):
            k = j + 1 + (a in ("remaining", "other"))
            if t(k) == "of" and t(k + 1) == "the":
                k += 3 if t(k + 2) in ("field", "map", "grid", "area", "quadrants") else 0
            return Special.REST, k
        if a in ("outside", "beyond", "past"):
            k = j + 1 + (t(j + 1) == "of")
            k += t(k) == "the"
            if t(k) in ("geofence", "field", "boundary", "boundaries", "map", "grid", "limits", "fence", "edge", "edges"):
                return Special.OUTSIDE, k + 1
            if t(k) == "geo" and t(k + 1) == "fence":
                return Special.OUTSIDE, k + 2
            return None
        if (a in ("perimeter", "border", "borders", "edges", "boundary", "boundaries", "rim") or (
            a == "edge" and t(j + 1) == "of" and t(j + 2) == "the" and t(j + 3) in ("field", "map", "grid", "area")
        )) and t(j - 1) not in set(_VERT) | set(_HORIZ) | set(_EXTREME):  # "avoid the border": every edge cell ("the north border" is read as an edge before)
            k = j + 1 + (t(j + 1) == "cells")
            if t(k) == "of" and t(k + 1) == "the" and t(k + 2) in ("field", "map", "grid", "area"):
                k += 3
            ring = R.union([R.edge_rows(s, 1, w, h) for s in ("north", "south", "east", "west")])
            return R.Region("the border of the field", ring.cells), k
        if a == "corners" and t(j - 1) in ("the", "all", "four", "4"):  # "skip the corners"
            corners = [(0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1)]
            return R.cells_region(corners, w, h, "the four corner cells"), j + 1
        if a in ("obstacles", "obstacle", "trees", "buildings", "walls"):
            return Special.OBSTACLES, j + 1
        return None

    # --- ranges: "north of y = 6", "below row 3", "x from 2 to 4", "between columns 1 and 3", blocks
    def _read_range(self, j: int) -> _Result | _Pass:
        """Relative ranges, one-axis ranges and corner blocks; NEXT for other words."""
        for reader in (self._read_relative, self._read_axis_range, self._read_block):
            r = reader(j)
            if r is not _Pass.NEXT:
                return r
        return _Pass.NEXT

    def axis_value(self, j: int) -> tuple[str, int | None, int]:
        """``x = 3`` / ``column 3`` / ``y 4`` / ``row 4`` at ``j``: (axis, number, next index);
        axis "" where ``j`` names no axis."""
        a = self.tok(j)
        axis = _AXIS_WORDS.get(a, "")
        if not axis:
            return "", None, j
        k = j + 1 + (self.tok(j + 1) in ("number", "#"))
        k += self.tok(k) in ("=", ":")
        n = _num(self.t[k]) if k < len(self.t) else None
        return axis, n, k + (n is not None)

    def _read_relative(self, j: int) -> _Result | _Pass:
        """"north of y = 6" (y > 6), "below row 3" (y < 3), "west of column 2" (x < 2),
        "y > 6", "x at least 5"; the line named is never included unless the operator says so."""
        t = self.tok
        a = t(j)
        if a in _AXIS_WORDS and a not in ("rows", "columns", "cols"):
            return self._read_comparison(j)
        if a not in _RELATIVE:
            return _Pass.NEXT
        k = j + 1 + (t(j + 1) == "hand")
        if t(k) in ("of", "from"):
            k += 1
        elif a not in _BARE_RELATIVE:
            return _Pass.NEXT  # "the north half" is a half, not a range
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
        elif t(k2) == "and" and t(k2 + 1) in ("above", "below", "beyond", "more", "up", "higher", "over", "under", "lower"):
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
            return _Pass.NEXT
        n = _num(self.t[k]) if k < len(self.t) else None
        if n is None:
            raise RegionError(f"'{t(j)} {op}' needs a number, e.g. 'y > 6'")
        return R.beyond(axis, op, n, self.w, self.h), k + 1

    def _read_axis_range(self, j: int) -> _Result | _Pass:
        """"x from 2 to 4", "x between 5 and 9", "y = 0 to 2", "from x = 3 to x = 5", "from row 3
        to row 5", "between columns 1 and 3", "x 1-4, y 2-6" (a rectangle)."""
        t = self.tok
        if t(j) in ("from", "between"):
            axis, a, k = self.axis_value(j + 1)
            if not axis or a is None or t(k) not in ("to", "and", "-", "through", "thru", "until", "till"):
                return _Pass.NEXT
            axis2, b, k2 = self.axis_value(k + 1)
            if axis2 and axis2 != axis:
                return _Pass.NEXT
            if not axis2:
                b = _num(self.t[k + 1]) if k + 1 < len(self.t) else None
                k2 = k + 2
            if b is None:
                return _Pass.NEXT
            return self._axis_pair(axis, a, b, k2)
        if t(j) not in ("x", "y"):
            return _Pass.NEXT
        k = j + 1 + (t(j + 1) in ("=", ":", "from", "between", "in", "of", "range", "values"))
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
        k3 = k2 + (t(k2) in (",", "and"))
        if t(k3) == other:  # "x 1-4, y 2-6": a rectangle
            k4 = k3 + 1 + (t(k3 + 1) in ("=", ":", "from", "between"))
            ys, k5 = self.numlist(k4)
            if len(ys) == 1:
                (y0, y1) = ys[0]
                xr, yr = ((lo, hi), (y0, y1)) if t(j) == "x" else ((y0, y1), (lo, hi))
                return R.rectangle((xr[0], yr[0]), (xr[1], yr[1]), self.w, self.h), k5
            return None
        return self._ranged(t(j), lo, hi, k2)  # "y = 5 and above"

    def _axis_pair(self, axis: str, a: int, b: int, k: int) -> tuple[Region, int]:
        """"between x 3 and 6" and, after it, "and (between) y 2 and 5": a rectangle."""
        t = self.tok
        k2 = k + (t(k) in (",", "and"))
        k2 += t(k2) in ("between", "from")
        axis2, c, k3 = self.axis_value(k2)
        if k2 > k and axis2 and axis2 != axis and c is not None and t(k3) in ("and", "to", "-", "through", "thru"):
            d = _num(self.t[k3 + 1]) if k3 + 1 < len(self.t) else None
            if d is not None:
                xs, ys = ((a, b), (c, d)) if axis == "x" else ((c, d), (a, b))
                return R.rectangle((xs[0], ys[0]), (xs[1], ys[1]), self.w, self.h), k3 + 2
        return self._axis_region(axis, a, b), k

    def _axis_region(self, axis: str, a: int, b: int) -> Region:
        return (R.columns if axis == "x" else R.rows)(a, b, self.w, self.h)

    def corner_at(self, j: int) -> tuple[str, int] | None:
        """A corner named at ``j`` ("top-right", "north west", "NE", "upper left hand"):
        (ne / nw / se / sw, next index after an optional "corner")."""
        t = self.tok
        a, b = t(j), t(j + 1)
        if a in _COMPASS2:
            name, k = _CORNER_OF_QUAD[_COMPASS2[a][0]], j + 1
        elif (a in _VERT and b in _HORIZ) or (a in _HORIZ and b in _VERT):
            v, hz = (_VERT[a], _HORIZ[b]) if a in _VERT else (_VERT[b], _HORIZ[a])
            name, k = _CORNER_OF_QUAD[_QUAD_OF[(v, hz)]], j + 2
        else:
            return None
        k += t(k) == "hand"
        k += t(k) in ("corner", "corners")
        return name, k

    def block_size(self, j: int) -> tuple[int, int, int] | None:
        """``3 by 3`` / ``3x3`` / ``3 x 2`` / ``three by three`` at ``j``: (columns, rows, next)."""
        t = self.tok
        n1 = _num(self.t[j]) if j < len(self.t) else None
        if n1 is None:
            return None
        k = j + 1 + (t(j + 1) == "-")
        if t(k) not in ("by", "x"):
            return None
        k += 1 + (t(k + 1) == "-")
        n2 = _num(self.t[k]) if k < len(self.t) else None
        if n2 is None:
            return None
        return n1, n2, k + 1

    def _read_block(self, j: int) -> _Result | _Pass:
        """"the 3 by 3 block in the top-right corner", "a 2x2 square at the NW corner", "the
        top-left 4 by 4 block" (N columns by M rows in a corner)."""
        t = self.tok
        corner = self.corner_at(j)
        at = corner[1] if corner else j
        if corner and t(at) in _BLOCK_NOUNS | {"block"} and t(at + 1) == "of":
            at += 2  # "the north east corner block of 3x3 cells"
        size = self.block_size(at)
        if size is None:
            return _Pass.NEXT
        nx, ny, k = size
        k += t(k) in ("cell", "cells")
        k += t(k) in _BLOCK_NOUNS
        if corner is None:
            k2 = k + (t(k) in ("in", "at", "of", "on", "near"))
            k2 += t(k2) == "the"
            if t(k2) in ("middle", "centre", "center") and k2 > k:  # "the 3 by 3 block in the middle"
                return self._middle_block(nx, ny), k2 + 1 + (t(k2 + 1) in ("of", "field"))
            corner = self.corner_at(k2)
            if corner is None:
                raise RegionError(f"which corner is the {nx} by {ny} block in? e.g. 'the {nx} by {ny} block in the top-right corner'")
            k = corner[1]
        return R.corner_block(corner[0], nx, ny, self.w, self.h), k

    def _cell_or_rect(self, j: int) -> tuple[Region, int]:
        c1, k = self.cell(j)  # type: ignore[misc]
        if self.tok(k) in ("to", "-", "through", "thru", "until", "till") and self.cell(k + 1):
            c2, k2 = self.cell(k + 1)  # type: ignore[misc]
            return R.rectangle(c1, c2, self.w, self.h), k2
        return R.cell(c1, self.w, self.h), k
