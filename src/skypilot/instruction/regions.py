"""Stage 4b: the recursive-descent reader of region phrases (quadrants, halves, rows, columns,
cells, rectangles, centre, whole field, "the rest"); the forms live in ``region_sides`` and
``region_ranges``, their shared readers in ``region_base``, the words and items in ``region_words``."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon import (
    _HORIZ,
    _ORDINALS,
    _QUAD_WORDS,
    _ROMAN,
    _VERT,
)
from skypilot.instruction.region_boxes import _BoxForms
from skypilot.instruction.region_cuts import _CutForms, _is_edge_lines, _lines_axis
from skypilot.instruction.region_named import _NamedForms
from skypilot.instruction.region_pairs import _PairForms
from skypilot.instruction.region_ranges import _RangeForms
from skypilot.instruction.region_refs import _RefForms
from skypilot.instruction.region_sides import _SideForms
from skypilot.instruction.region_thirds import _ThirdForms
from skypilot.instruction.region_words import (
    _BLOCK_NOUNS,
    _CORNER_CELL,
    _NTH,
    _RANGE_GLUE,
    _RANGE_HEADS,
    Item,
    Special,
    _num,
    _Pass,
    _Result,
)
from skypilot.regions import Region, RegionError

__all__ = ["Item", "Special", "_RegionReader", "_num"]

_PART_WORDS = {"half", "halves", "quadrant", "quarter", "corner", "edge", "row", "rows", "column", "columns", "third",
               "strip", "border", "boundary"}
_WAY_TO = {"up", "down", "over", "across", "all", "the", "way", "right", "on"}

# words that make a place said again the subject of a clause of its own, not an apposition
_PREDICATE_HEADS = {"is", "are", "was", "were", "has", "have", "had", "needs", "need", "can", "could", "should", "must",
                    "will", "would", "may", "might", "got", "gets", "does", "did", "doesn't", "isn't", "wasn't", "'s"}

class _RegionReader(_SideForms, _RangeForms, _RefForms, _NamedForms, _CutForms, _PairForms, _ThirdForms, _BoxForms):
    """Recursive-descent reader for region phrases over the token list."""

    def read(self, i: int) -> tuple[Region | Special, int] | None:
        """Region starting at token ``i`` (after optional determiners), or None; an edge or
        half may be refined by what follows ("..., two cells deep", "the north half of column 4")."""
        self.edge_side = self.half_side = ""
        self.edge_lines = None
        r = self._read_head(i)
        edge, half, lines = self.edge_side, self.half_side, self.edge_lines
        if r is None or not isinstance(r[0], Region):
            return r
        region, k = r
        whole = ("field", "map", "grid", "area", "search")
        if self.tok(k) == "of" and self.tok(k + 1) in ("each", "every", "both", "either", "all") and (
                lines or half or isinstance(region, Region) and _lines_axis(region, self.w, self.h)):
            raise RegionError(f"'{region.name} of {self.tok(k + 1)} ...' is one set of lines per part; "
                              "name them, e.g. 'columns 0 and 5'")  # read as one part, the rest were flown
        if lines and self.tok(k) == "of" and self.tok(k + 1 + (self.tok(k + 1) == "the")) not in whole:
            inner = self.read(k + 1)
            if inner is not None and isinstance(inner[0], Region):  # "the top two rows of the east half"
                return _edge_lines_of(lines[0], lines[1], inner[0]), inner[1]
        if edge:
            depth = self.depth(k + (self.tok(k) == ",")) or self._lines_count(k, edge)
            if depth is not None:
                return R.edge_rows(edge, depth[0], self.w, self.h), depth[1]
        comma = self.tok(k) == ","
        unit = self.tok(k + 1 + comma)
        sided = self.tok(k - 1) in ("side", "end", "edge") or self.tok(i - 1) == "along"  # "along the bottom, 2 rows"
        if half and sided and (not unit.startswith(("row", "column")) or unit.startswith(
                "row") == (half in ("north", "south"))):
            # "the west side 2 columns deep", "on the west side, one column": how deep the side is, said after it
            depth = self.depth(k + comma) or self._lines_count(k, half)
            if depth is not None:
                return R.edge_rows(half, depth[0], self.w, self.h), depth[1]
        apposed = self.tok(k) in (",", ":", "-")
        if half and self.tok(k - 1) in ("end", "side") and (apposed or self.tok(k) in ("first", "last", "final")):
            inner = self.read(k + apposed)  # "the east end, the last 3 columns": how wide the end is, said after it
            if inner is not None and isinstance(inner[0], Region) and _is_edge_lines(inner[0], half, self.w, self.h):
                return inner
        if half and self.tok(k) == "of":
            inner = self.read(k + 1)
            if inner is not None and isinstance(inner[0], Region):
                return R.half_of(half, inner[0]), inner[1]
        if not isinstance(region, Region):
            return r
        if region.name.startswith("rectangle") and _as_block(self.tok(k), self.tok(k + 1), self.tok(k + 2)):
            k += 3  # "cells (2,7) to (4,8) as a block": the rectangle they span, said again
        k = self.restated_cell(region, k)  # "the cell just east of it, 08-09": the cell said again
        k = self._restated(region, k)
        k = self._said_inclusive(k)
        return self._restricted(region, i, k) or self._located(region, k) or self._with_neighbours(region, k) or (region, k)

    def _restated(self, region: Region, k: int) -> int:
        """The index after ", (in other words / that is / namely) <the same cells said another way>"
        at ``k`` ("x 0-7, y 8-15, in other words quadrant II"): an apposition, said once; else ``k``."""
        if self.tok(k) != "," or self.looking_back:
            return k
        said = [self.tok(k + n) for n in range(1, 5)]
        say = k + 1 + (3 if said[:3] == ["in", "other", "words"] else 2 if said[:2] == ["that", "is"] else
                       4 if said == ["i", ".", "e", "."] else 1 if said[0] in ("namely", "ie") else 0)
        try:
            again = self.read(say)
        except RegionError:
            return k
        if again is None or not isinstance(again[0], Region) or again[0].cells != region.cells:
            return k
        if say == k + 1 and self.tok(again[1]) in _PREDICATE_HEADS:
            return k  # "everything apart from quadrant 2, quadrant 2 is already done": the subject of a clause
        return again[1]

    def _read_head(self, i: int) -> tuple[Region | Special, int] | None:
        j = i
        while self.tok(j) in ("the", "a", "an", "this", "that"):
            j += 1
        early = self._read_lead(i, j) or self._lines_box(j)  # "the box columns 2-4, rows 1-3"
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
            if self.tok(k) in ("in", "on", "inside", "along", "within") and k > j and self.tok(j) in ("anything", "everything", "all"):
                inner = self.read(k + 1)  # "anything in column 0", "everything on row 3"
                if inner is not None and isinstance(inner[0], Region):
                    return inner
            if self.tok(k) == "outside" and k > j:
                outside = self._read_named(k)  # "everything outside quadrant 1"
                if outside is not None:
                    return outside
            near = self._within(k) if k > j else None
            if near is not None:
                return near
            around = self.read(k + 1) if k > j and self.tok(k) in ("around", "round", "surrounding", "near", "about") else None
            if around is not None and self.tok(around[1]) not in ("by", "within", "to", "up", "out", "for"):  # "... by one cell"
                raise RegionError(f"how far is '{self.tok(j)} {self.tok(k)}'? say e.g. 'the 3 by 3 block around (4, 4)' "
                                  "or '(4, 4) and one cell around it'")  # never the place alone
            if self.tok(k) in ("from", "between") and self.cell(k + 1):  # "everything between (1,1) and (3,3)"
                boxed = self._read_explicit(k)
                if isinstance(boxed, tuple):
                    return boxed
        r = self._read(j)
        if r is None:
            return None
        region, k = r
        # trailing nouns that add nothing: "the top-left quadrant of the field"
        while self.tok(k) in _QUAD_WORDS | {"corner", "area", "part", "section", "region", "zone", "square", "block", "sector",
                                            "one", "ones"}:  # "the bottom-right one"
            k += 1
        if self.tok(k) == "of" and self.tok(k + 1) == "the" and self.tok(k + 2) == "search":
            k += 3 + (self.tok(k + 3) == "area")
        return region, self.of_whole(k)

    def _read_lead(self, i: int, j: int) -> _Result:
        """Forms told by their first words: "in the top right corner, a 2 by 2 block", "half of
        the field, the northern one", "all quadrants but the third"."""
        t = self.tok
        corner = self.corner_at(j)
        c_end = corner[1] + (t(corner[1]) in _BLOCK_NOUNS) if corner else 0  # "the south-east corner block, 3 by 3"
        if corner is not None and t(c_end) in (",", ":", "-", "(", "has", "holds", "contains", "with"):
            k = c_end + 1  # "in the top right corner, a 2 by 2 block", "the bottom-left corner has a 2 by 2 patch"
            k += t(k) in ("a", "an", "the", "that", "this")  # "the bottom left corner, that 3 by 3 bit"
            k += t(k) == "square" and self.block_size(k + 1) is not None  # "south-west, a square 4 by 4"
            size = self.block_size(k)
            if size is not None:
                k2 = size[2] + (t(size[2]) in ("cell", "cells"))
                k2 += t(k2) in _BLOCK_NOUNS or t(k2) == "bit"
                k2 += t(c_end) == "(" and t(k2) == ")"  # "the NW corner (a 3 by 3)": the size in brackets
                return R.corner_block(corner[0], size[0], size[1], self.w, self.h), k2
        if t(j) == "half" and t(j + 1) == "of":
            return self._half_of(j)
        a = t(j)
        nth = _NTH.get(a) or (int(a[:-2]) if a[:-2].isdigit() and a[-2:] in ("st", "nd", "rd", "th") else None)
        f = j + 2 + (t(j + 2) in ("counting", "counted", "numbered", "up", "down", "in"))  # "the fifth column (counting) from the left"
        if nth is not None and t(j + 1) in ("row", "column", "col") and t(f) == "from" and t(f + 1) == "the":
            side = _VERT.get(t(f + 2)) or _HORIZ.get(t(f + 2))  # "the third column from the left"
            # "the fifth row up from the bottom", "the second column in from the east edge": the way it is
            # counted; "up from the top" says two edges, and is refused as before
            way = {"up": ("south",), "down": ("north",)}.get(t(j + 2), (side,))
            if side and side in way and (side in ("north", "south")) == (t(j + 1) == "row"):
                n = self.h if side in ("north", "south") else self.w
                if not 1 <= nth <= n:
                    raise RegionError(f"there is no {a} {t(j + 1)} from the {t(f + 2)} on a side of {n}")
                idx = nth - 1 if side in ("south", "west") else n - nth
                k = f + 3 + (t(f + 3) in ("side", "edge", "end", "border"))
                return (R.rows if side in ("north", "south") else R.columns)(idx, idx, self.w, self.h), k
        if (a in _ORDINALS or a in _ROMAN) and t(i - 1) in ("but", "except") and t(i - 2) in _QUAD_WORDS:
            n = _ORDINALS.get(a) or _ROMAN[a]  # "all quadrants but the third"
            return R.quadrant(n, self.w, self.h), j + 1 + (t(j + 1) == "one")
        return None

    def _half_of(self, j: int) -> _Result:
        """"half of the field, the northern one", "the half of bottom", "the half of the field in the
        west": a half named after "half of"; "half of the field" with no side said is refused (it was
        the whole field, "half" unread)."""
        t = self.tok
        s0 = j + 2 + (t(j + 2) == "the")
        side0 = _VERT.get(t(s0)) or _HORIZ.get(t(s0))
        if side0 and t(s0 + 1) not in _PART_WORDS:  # "the half of north" (a non-native order)
            return R.half(side0, self.w, self.h), s0 + 1 + (t(s0 + 1) in ("side", "part", "one", "end"))
        inner = self.read(j + 2)
        k = inner[1] if inner is not None else j + 2
        side = _VERT.get(t(k + 2)) or _HORIZ.get(t(k + 2)) if t(k) == "," and t(k + 1) == "the" else None
        if inner is not None and isinstance(inner[0], Region) and side and t(k + 3) in ("one", "half", "side"):
            return R.half_of(side, inner[0]), k + 4
        at = k + (t(k) in ("in", "on", "at", "to", "towards", "toward"))
        at += at > k and t(at) == "the"
        side = _VERT.get(t(at)) or _HORIZ.get(t(at)) if at > k else None
        whole = inner is not None and isinstance(inner[0], Region) and len(inner[0].cells) == self.w * self.h
        if whole and side:  # "the half of the field in the west"
            return R.half(side, self.w, self.h), at + 1 + (t(at + 1) in ("side", "part", "end"))
        if inner is not None and isinstance(inner[0], Region):  # "half of quadrant I": never all of it
            raise RegionError(f"which half of {'the field' if whole else inner[0].name}? say e.g. 'the north half'")
        return None

    def _read(self, j: int) -> _Result:
        """The region at token ``j``: each kind of phrase is tried in turn, the first that
        claims the words decides (a claimed phrase may still read as None)."""
        for reader in (self._read_fraction_part, self._read_pair_list, self._read_corner_pair, self._pronoun_neighbours, self._cells_around, self._read_ref, self._read_cell_beside,
                       self._read_cells_on_line, self._read_either_side, self._read_range, self._read_explicit, self._read_quadrant,
                       self._read_side, self._outermost, self._read_numbered):
            r = reader(j)
            if r is not _Pass.NEXT:
                return r
        return self._read_named(j)

    def _within(self, k: int) -> tuple[Region, int] | None:
        """"(everything) within 1 cell of (2, 2)": the region read after "of", grown by the margin."""
        t = self.tok
        n = _num(self.t[k + 1]) if t(k) == "within" and k + 1 < len(self.t) else None
        if n is None or t(k + 2) not in ("cell", "cells", "square", "squares") or t(k + 3) != "of":
            return None
        inner = self.read(k + 4)
        if inner is None or not isinstance(inner[0], Region):
            return None
        return R.grow(inner[0], n, self.w, self.h), inner[1]

    def _read_explicit(self, j: int) -> _Result | _Pass:
        """Cells and rectangles by their coordinates."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        # explicit cells and rectangles
        by = j + 1 + (t(j + 1) == "by") if a in ("bounded", "bounds", "bound", "delimited", "enclosed", "framed", "defined") else 0
        first = self.corner_cell(by or j + 1) if a in ("from", "between") or t(by - 1) == "by" else None
        bare = first is not None and not self.cell(by or j + 1)
        if first is not None and bare:  # "from 2,2 to 4,4": two bare pairs, or no rectangle
            second = self.corner_cell(first[1] + 1) if t(first[1]) in ("to", "-", "and", "through", "thru") else None
            return (R.rectangle(first[0], second[0], w, h), second[1]) if second else None
        if first is not None:
            (c1, k) = first  # "the region bounded by (3, 4) and (5, 6)"
            while t(k) in _WAY_TO and t(k + 1) != "(" and k < len(self.t):
                k += 1  # "from (3, 4) up to (5, 6)", "from (1, 1) all the way to (4, 4)": how far, no more
            if (t(k) in ("to", "and", "-", "through", "thru", "until", "till") or by and t(k) == ",") and self.cell(k + 1):
                c2, k2 = self.cell(k + 1)  # type: ignore[misc]
                return R.rectangle(c1, c2, w, h), k2
            if by:  # bounded by one cell, or by cells we cannot pair: never the cells alone
                raise RegionError("a region bounded by cells needs two opposite corners, e.g. 'bounded by (1, 1) and (4, 6)'")
            return None
        if a in ("rectangle", "box"):
            return self._read_box(j)
        noun = a in ("cell", "point", "position", "location", "spot", "square")
        offset = self.offset_cell(j + noun + (noun and t(j + 1) == "at"))  # "the cell at east 5, north 3"
        if offset is not None:  # "the square 4 across and 13 up", "cell 2 east 5 north"
            return R.cell(offset[0], w, h), offset[1]
        if a in ("cell", "square") and t(j + 1) in ("in", "at", "on") and self.corner_at(j + 2 + (t(j + 2) == "the")):
            corner = self.corner_at(j + 2 + (t(j + 2) == "the"))  # "the cell in the top right corner"
            cx, cy = _CORNER_CELL[corner[0]]  # type: ignore[index]
            return R.cell((cx * (w - 1), cy * (h - 1)), w, h), corner[1]  # type: ignore[index]
        if a in ("cell", "point", "position", "location", "spot", "at", "square") and not self.cell(j):
            k = j + 1 + (t(j + 1) in ("at", "number"))
            if (k > j + 1 or a == "at") and t(k) in ("column", "col", "row"):  # "the square at column 10, row 3", "at column 2, row 5"
                self.grid_ref = True
                try:
                    ref = self._read_numbered(k)
                finally:
                    self.grid_ref = False
                if isinstance(ref, tuple) and isinstance(ref[0], Region) and len(ref[0].cells) == 1:
                    return ref
                return None
            if a == "square":
                return _Pass.NEXT
            x, k2 = self.signed(k)
            if x is not None:
                k2 += t(k2) in (",", "and", "-", "/", ";", "comma")  # "cell 3, 4", "cell 3-4", "cell 3/4"
                y, k3 = self.signed(k2)
                far = self.second_corner(k3) if y is not None else None
                if far is not None:  # "from cell 5,5 to cell 7,7", "cells 1,10 until 5,10": a rectangle
                    return R.rectangle((x, y), far[0], w, h), far[1]  # type: ignore[arg-type]
                if y is not None:
                    return R.cell((x, y), w, h), k3
                if a == "cell":
                    raise RegionError("a cell needs two coordinates, e.g. 'cell (3, 4)'")
            if a in ("cell", "point", "position", "spot", "location") and self.cell(k):
                return self._cell_or_rect(k)
            return None
        if self.cell(j):
            return self._cell_or_rect(j)
        corners = self._bare_corners(j)
        if corners is not None:
            return corners
        if (  # a bare "3, 4" (rows / columns / quadrant lists were read before we get here)
            self.t[j].is_num if j < len(self.t) else False
        ) and not self._in_space_pair(j) and t(j + 1) == "," and j + 2 < len(self.t) and self.t[j + 2].is_num and t(j + 3) not in ("-", "to") and not (
            # "3, 4, 5": a third number makes the pair ambiguous; "3,4 and 5,6" is two cells
            t(j + 3) in (",", "and") and j + 4 < len(self.t) and self.t[j + 4].is_num and t(j + 5) != ","
        ):
            return R.cell((_num(self.t[j]), _num(self.t[j + 2])), w, h), j + 3  # type: ignore[arg-type]
        return _Pass.NEXT

    def _in_space_pair(self, j: int) -> bool:
        """Whether the number at ``j`` is the y of a pair said with a space ("2 9, 3 9": the 9 is
        no x of a bare "9, 3"); a number after a comma pair ("9,9 9,10") starts a pair of its own."""
        prev = self.t[j - 1] if j > 0 else None
        if prev is None or not prev.is_num:
            return False
        return not (self.tok(j - 2) == "," and j > 2 and self.t[j - 3].is_num)

    def _read_box(self, j: int) -> _Result:
        """"the rectangle (from / with corners / whose corners are) A and B", "the rectangle x 0-4,
        y 15-19", "that box" (the rectangle said before); refused with no corners."""
        w, h, t = self.w, self.h, self.tok
        k = j + 1 + (t(j + 1) in ("from", "between", "with", "spanning", "whose"))
        k += 2 * (t(k) in ("bounded", "bounds", "delimited", "defined", "enclosed") and t(k + 1) == "by")
        k += t(k) in ("corners", "corner", "opposite")
        k += t(k) in ("corners", "at", "of", "are")  # "the rectangle whose corners are A and B"
        if self.corner_cell(k):
            c1, k = self.corner_cell(k)  # type: ignore[misc]
            k += t(k) in ("to", "and", "-", ",", "through")
            if self.corner_cell(k):
                c2, k2 = self.corner_cell(k)  # type: ignore[misc]
                return R.rectangle(c1, c2, w, h), k2
        named = self._named_corners(k + (t(k) == ":"))  # "Hazard box: lower-left (8,8), upper-right (11,11)"
        if named is not None:
            return named
        axes = self._read_axis_range(k) if t(k) in ("x", "y") else None  # "the rectangle x 0-4, y 15-19"
        if isinstance(axes, tuple) and isinstance(axes[0], Region) and axes[0].name.startswith("rectangle"):
            return axes
        said = self.place_before(j) if t(j - 1) in ("that", "this", "same") and k == j + 1 else None
        if said is not None and _is_box(said):
            return said, j + 1  # "x 3 to 6, y 2 to 4. Search that box": the rectangle said before
        raise RegionError("a rectangle needs two corners, e.g. 'from (1, 1) to (4, 6)'")

    def _corner_and_cell(self, k: int) -> tuple[str, tuple[int, int], int] | None:
        """"lower-left (8, 8)", "the NE corner at (5, 5)", "top right is 11,11" at ``k``."""
        k += self.tok(k) == "the"
        corner = self.corner_at(k)
        if corner is None:
            return None
        j = corner[1] + (self.tok(corner[1]) in ("at", "is", "=", ":"))  # never "of": "north-east of (10,10)"
        cell = self.corner_cell(j)
        return (corner[0], cell[0], cell[1]) if cell is not None else None

    def _read_corner_pair(self, j: int) -> _Result | _Pass:
        """"bottom left (1,1) and top right (3,3)" said with no noun of a box: a corner named with
        its cell is never the quadrant; two of them are the rectangle."""
        corner = self.corner_at(j + (self.tok(j) == "the"))
        said = corner is not None and self.tok(corner[1] - 1) in ("corner", "corners")  # "the NE corner", not "north-east"
        first = self._corner_and_cell(j)
        if corner is not None and first is None and self.tok(corner[1]) == "," and self.cell(corner[1] + 1):
            cell, end = self.cell(corner[1] + 1)  # type: ignore[misc]  # "the north-east corner, (11, 11),"
            return self._cell_in_corner(corner[0], cell, end, said)
        if corner is None or first is None:
            return _Pass.NEXT
        k = first[2] + (self.tok(first[2]) in (",", ";", "and"))
        second = self._corner_and_cell(k + (self.tok(k) == "and"))
        if second is None or any(self._field_corner(n) == c for n, c, _ in (first, second)):
            return self._cell_in_corner(*first, said)  # "the SW corner (0,0) and the NE corner (11,11)": two cells
        return self._named_corners(j)

    def _cell_in_corner(self, name: str, cell: tuple[int, int], end: int, said: bool) -> _Result | _Pass:
        """"the NE corner (11, 11)", "the south-west corner at 0,0": the cell, said with where it
        lies (it was the quadrant and the cell); a cell outside that corner's quadrant, or the
        first corner of a range ("the NE corner (9,9) to (11,11)"), is left to the other readers."""
        if self.tok(end) in ("to", "-", "through", "thru", "until", "till") or self.tok(end) == "," and self.cell(end + 1):
            return _Pass.NEXT
        quadrant = {"ne": 1, "nw": 2, "sw": 3, "se": 4}[name]
        if cell not in R.quadrant(quadrant, self.w, self.h).cells or not said:
            return _Pass.NEXT  # only a corner said as one ("the NE corner (11,11)"), never "north-east of (10,10)"
        return R.cell(cell, self.w, self.h), end

    def _field_corner(self, name: str) -> tuple[int, int]:
        return (self.w - 1 if name[1] == "e" else 0, self.h - 1 if name[0] == "n" else 0)

    def _named_corners(self, k: int) -> tuple[Region, int] | None:
        """A rectangle by two opposite corners named with their cells: "lower-left (8,8), upper-right
        (11,11)", "SW corner (1, 1) and NE corner (5, 5)". Corners that are not opposite, or cells
        that do not lie as their names say, are refused: never a guessed rectangle."""
        first = self._corner_and_cell(k)
        if first is None:
            return None
        j = first[2] + (self.tok(first[2]) in (",", ";", "and"))
        j += self.tok(j) == "and"
        second = self._corner_and_cell(j)
        if second is None:
            raise RegionError("a rectangle needs two opposite corners, e.g. 'lower-left (1, 1), upper-right (4, 6)'")
        (n1, c1, _), (n2, c2, end) = first, second
        if {n1, n2} not in ({"ne", "sw"}, {"nw", "se"}):
            raise RegionError(f"the {n1.upper()} and {n2.upper()} corners are not opposite corners of a rectangle")
        for name, c, other in ((n1, c1, c2), (n2, c2, c1)):
            east, north = name[1] == "e", name[0] == "n"
            if (c[0] < other[0]) == east and c[0] != other[0] or (c[1] < other[1]) == north and c[1] != other[1]:
                raise RegionError(f"({c[0]}, {c[1]}) cannot be the {name.upper()} corner of a rectangle with "
                                  f"({other[0]}, {other[1]})")
        return R.rectangle(c1, c2, self.w, self.h), end

    def _bare_corners(self, j: int) -> tuple[Region, int] | None:
        """"avoid cells 3,3 to 5,5": a rectangle's corners as bare pairs after a noun of cells."""
        if self.tok(j - 1) not in ("cells", "squares", "area", "zone", "block", "region"):
            return None
        first = self.corner_cell(j)
        second = self.second_corner(first[1]) if first else None
        return (R.rectangle(first[0], second[0], self.w, self.h), second[1]) if first and second else None


def _is_box(region: Region) -> bool:
    """Whether ``region`` is one filled rectangle of cells."""
    xs, ys = {c[0] for c in region.cells}, {c[1] for c in region.cells}
    return len(region.cells) == len(xs) * len(ys) == (max(xs) - min(xs) + 1) * (max(ys) - min(ys) + 1)


def _as_block(a: str, b: str, c: str) -> bool:
    """"as a block" / "as one rectangle" after a rectangle's corners."""
    return a == "as" and b in ("a", "an", "one", "the") and c in _BLOCK_NOUNS | {"rectangle", "whole", "unit"}


def _edge_lines_of(side: str, count: int, inner: Region) -> Region:
    """The ``count`` outermost rows (or columns) on ``side`` of ``inner``'s bounding box, within
    ``inner``: "the top two rows of the east half", "the left column of quadrant III"."""
    axis = 1 if side in ("north", "south") else 0
    vals = [c[axis] for c in inner.cells]
    if side in ("north", "east"):
        cells = frozenset(c for c in inner.cells if c[axis] > max(vals) - count)
    else:
        cells = frozenset(c for c in inner.cells if c[axis] < min(vals) + count)
    word = {"north": "top", "south": "bottom", "east": "right", "west": "left"}[side]
    noun = "row" if axis else "column"
    said = f"the {word} {noun}" if count == 1 else f"the {word} {count} {noun}s"
    return Region(f"{said} of {inner.name}", cells)
