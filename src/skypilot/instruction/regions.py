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
    It,
)
from skypilot.instruction.tokens import Token
from skypilot.regions import Region, RegionError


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
        """Region starting at token ``i`` (after optional determiners), or None."""
        j = i
        while self.tok(j) in ("the", "a", "an", "this", "that"):
            j += 1
        r = self._read(j)
        if r is None:
            return None
        region, k = r
        # trailing nouns that add nothing: "the top-left quadrant of the field"
        while self.tok(k) in _QUAD_WORDS | {"corner", "area", "part", "section", "region", "zone", "square", "block", "sector"}:
            k += 1
        if self.tok(k) == "of" and self.tok(k + 1) == "the" and self.tok(k + 2) in ("field", "map", "grid", "area", "search"):
            k += 3 + (self.tok(k + 2) == "search" and self.tok(k + 3) == "area")
        return region, k

    def _read(self, j: int) -> _Result:
        """The region at token ``j``: each kind of phrase is tried in turn, the first that
        claims the words decides (a claimed phrase may still read as None)."""
        for reader in (self._read_explicit, self._read_quadrant, self._read_side, self._read_numbered):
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
            k = j + 1 + (t(j + 1) in ("from", "between"))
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
        if a == "x" and _num(self.t[j + 1] if j + 1 < len(self.t) else None) is not None:
            # x 1-4, y 2-6
            xs, k = self.numlist(j + 1)
            k += t(k) in (",", "and")
            if t(k) == "y":
                ys, k2 = self.numlist(k + 1)
                if len(xs) == 1 and len(ys) == 1:
                    (x0, x1), (y0, y1) = xs[0], ys[0]
                    return R.rectangle((x0, y0), (x1, y1), w, h), k2
            return None
        return _Pass.NEXT

    def _read_quadrant(self, j: int) -> _Result | _Pass:
        """Quadrants by number, name or compass corner."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # quadrants
        if a in _QUAD_WORDS or a == "q":
            nums, k = self.quadnums(j + 1)
            if not nums:
                if a in ("quarter", "quarters"):
                    return None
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
            if noun in ("row", "rows", "column", "columns", "col", "cols", "edge", "border"):
                if noun in ("edge", "border"):
                    noun = "row" if side in ("north", "south") else "column"
                want_rows = noun.startswith("row")
                if want_rows != (side in ("north", "south")):
                    raise RegionError(f"'{a} {noun}' mixes a {'row' if want_rows else 'column'} with the wrong side")
                return R.edge_rows(side, count, w, h), k + 1
            if a in _EXTREME:
                return R.edge_rows(side, 1, w, h), k
            if noun in _HALF_NOUNS:
                return R.half(side, w, h), k + 1
            if self.tok(j - 1) == "the" and noun not in _VERT and noun not in _HORIZ:
                return R.half(side, w, h), k  # "the north", "the left"
            return None
        return _Pass.NEXT

    def _read_numbered(self, j: int) -> _Result | _Pass:
        """Rows / columns by number, the centre."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # rows / columns by number (0-based, row 0 = south edge)
        if a in ("row", "rows", "column", "columns", "col", "cols"):
            k = j + 1 + (t(j + 1) in ("number", "y", "x", "#"))
            k += t(k) in ("=", ":")
            ranges, k2 = self.numlist(k)
            if not ranges:
                raise RegionError(f"which {a.rstrip('s')}? give a number (rows count from 0 at the south edge, columns from 0 at the west edge)")
            if j > 0 and t(j - 1) == "between" and len(ranges) == 2 and all(lo == hi for lo, hi in ranges):
                # "between rows 3 and 5" is the strip 3..5, not rows 3 and 5 (a hazard read as two lines
                # would leave row 4 flyable)
                ranges = [(min(ranges[0][0], ranges[1][0]), max(ranges[0][0], ranges[1][0]))]
            make = R.rows if a.startswith("row") else R.columns
            return R.union([make(lo, hi, w, h) for lo, hi in ranges]), k2
        if a in ("centre", "center", "middle", "central"):
            return R.center(w, h), j + 1 + (t(j + 1) in ("area", "part", "region", "section"))
        return _Pass.NEXT

    def _read_named(self, j: int) -> _Result:
        """The whole field, the rest, outside the field, obstacles."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # whole field and the rest
        if a in ("everything", "everywhere") and t(j + 1) == "else":
            return Special.REST, j + 2
        if a in ("everything", "everywhere") or (a == "all" and t(j + 1) in ("of", "areas", "cells", "")):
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
        if a in ("obstacles", "obstacle", "trees", "buildings", "walls"):
            return Special.OBSTACLES, j + 1
        return None

    def _cell_or_rect(self, j: int) -> tuple[Region, int]:
        c1, k = self.cell(j)  # type: ignore[misc]
        if self.tok(k) in ("to", "-", "through", "thru", "until", "till") and self.cell(k + 1):
            c2, k2 = self.cell(k + 1)  # type: ignore[misc]
            return R.rectangle(c1, c2, self.w, self.h), k2
        return R.cell(c1, self.w, self.h), k
