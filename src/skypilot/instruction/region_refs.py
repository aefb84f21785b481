"""Cells by reference: a run of cells along a line ("cells 3-5 in row 7"), a grid reference ("grid ref 07-09", "ref 3 4", "grid reference 5/6",
easting first unless the operator says "northing first"), and the cell beside a cell ("the cell
just east of (7, 9)", "the square above it": one cell over, its side said; "of it" is the one
cell said before)."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.region_anchor import _AnchorForms
from skypilot.instruction.region_cuts import _lines_axis
from skypilot.instruction.region_words import _num, _Pass, _Result
from skypilot.regions import RegionError

_REF_WORDS = {"ref", "reference", "gridref"}
_REF_JOINS = {"-", ",", "/"}
_STEP = {"north": (0, 1), "above": (0, 1), "south": (0, -1), "below": (0, -1), "under": (0, -1), "beneath": (0, -1),
         "east": (1, 0), "west": (-1, 0)}
_JUST = {"just", "immediately", "directly", "right", "straight"}
_CELL_WORDS = {"cell", "square", "spot"}


class _RefForms(_AnchorForms):
    """Grid references and the cell beside a cell."""

    def _read_ref(self, j: int) -> _Result | _Pass:
        """"(grid) ref(erence) 7-9" at ``j``: the cell (7, 9) (", northing first" swaps them); NEXT otherwise."""
        t = self.tok
        k = j + (t(j) == "grid")
        if t(k) not in _REF_WORDS:
            return _Pass.NEXT
        k += 1
        said = self.cell(k) or self._ref_pair(k)  # "grid reference 06/11" (the tokenizer's cell), "ref 07-09"
        if said is None:
            raise RegionError("a grid reference needs its two numbers, easting first, e.g. 'grid ref 07-09'")
        (x, y), end = said
        order = end + (t(end) in (",", "("))
        if t(order) in ("easting", "northing", "x", "y") and t(order + 1) == "first":
            if t(order) in ("northing", "y"):
                x, y = y, x
            end = order + 2 + (t(order + 2) == ")")
        return R.cell((x, y), self.w, self.h), end

    def _ref_pair(self, k: int) -> tuple[tuple[int, int], int] | None:
        """"07-09" / "3 4" / "5,6" at ``k`` (and no third number): ((x, y), next index), or None."""
        x = _num(self.t[k]) if k < len(self.t) else None
        k2 = k + 1 + (self.tok(k + 1) in _REF_JOINS)
        y = _num(self.t[k2]) if k2 < len(self.t) else None
        if x is None or y is None or _num(self.t[k2 + 1] if k2 + 1 < len(self.t) else None) is not None:
            return None
        return (x, y), k2 + 1

    def _read_cells_on_line(self, j: int) -> _Result | _Pass:
        """"cells 3-5 in row 7", "squares 2 to 4 of column 9": a run of cells along one line, counted
        along it (x along a row, y along a column); NEXT for other words."""
        t = self.tok
        if t(j) not in ("cells", "squares"):
            return _Pass.NEXT
        a = _num(self.t[j + 1]) if j + 1 < len(self.t) else None
        k = j + 2
        b = _num(self.t[k + 1]) if a is not None and t(k) in ("-", "to", "through", "thru") and k + 1 < len(self.t) else None
        at = k + 2 + (t(k + 2) in ("in", "of", "on", "along"))
        at += t(at) == "the"
        line = t(at)
        n = _num(self.t[at + 1]) if at + 1 < len(self.t) else None
        if a is None or b is None or at == k + 2 or line not in ("row", "column", "col") or n is None:
            return _Pass.NEXT
        lo, hi = min(a, b), max(a, b)
        if line == "row":
            return R.rectangle((lo, n), (hi, n), self.w, self.h), at + 2
        return R.rectangle((n, lo), (n, hi), self.w, self.h), at + 2

    def _read_either_side(self, j: int) -> _Result | _Pass:
        """"the cells either side of it on the same row", "the squares on either side of (4, 4) in its
        column": the two cells beside a cell along that line (the cell itself not included). With no
        line said, which two is not known: refused. NEXT for other words."""
        t = self.tok
        if t(j) in ("rows", "columns"):
            return self._lines_either_side(j)
        if t(j) not in ("cells", "squares"):
            return _Pass.NEXT
        k = j + 1 + (t(j + 1) == "on")
        if t(k) not in ("either", "each", "both") or t(k + 1) != "side" or t(k + 2) != "of":
            return _Pass.NEXT
        at = k + 3
        found = self.read(at) if t(at) not in ("it", "that", "this", "there") else None
        place = found[0] if found is not None else self.place_before(j)
        end = found[1] if found is not None else at + 1
        if not isinstance(place, R.Region) or len(place.cells) != 1:
            raise RegionError("the cells either side of which cell? name it, e.g. 'the cells either side of (3, 4) in its row'")
        e = end + (t(end) in ("on", "in", "along"))
        e += t(e) in ("the", "its", "that", "this", "same")
        e += t(e) == "same"
        line = t(e)
        if line not in ("row", "column", "col"):
            raise RegionError("either side along its row or its column? say e.g. 'the cells either side of it in the same row'")
        ((x, y),) = place.cells
        dx, dy = (1, 0) if line == "row" else (0, 1)
        cells = [(x - dx, y - dy), (x + dx, y + dy)]
        cells = [c for c in cells if 0 <= c[0] < self.w and 0 <= c[1] < self.h]
        region = R.cells_region(cells, self.w, self.h, f"the cells either side of ({x}, {y}) in its {line}")
        return (region if found is not None else self.placed_on(region, place, j)), e + 1

    def _lines_either_side(self, j: int) -> _Result | _Pass:
        """"row 5 and the rows either side", "the columns on either side of column 3": the line on each
        side of one line (said after "of", or said just before); NEXT for other words."""
        t = self.tok
        k = j + 1 + (t(j + 1) == "on")
        if t(k) not in ("either", "each", "both") or t(k + 1) not in ("side", "sides"):
            return _Pass.NEXT
        found = self.read(k + 3) if t(k + 2) == "of" and t(k + 3) not in ("it", "that", "this") else None
        said = self.places_before(j, strict=True)
        line = found[0] if found is not None else said[-1] if said else None
        end = found[1] if found is not None else k + 2 + 2 * (t(k + 2) == "of")
        axis = "y" if t(j) == "rows" else "x"
        if not isinstance(line, R.Region) or _lines_axis(line, self.w, self.h) != axis or len(
                {c[1] if axis == "y" else c[0] for c in line.cells}) != 1:
            raise RegionError(f"the {t(j)} either side of which {t(j)[:-1]}? say e.g. 'the {t(j)} either side of {t(j)[:-1]} 5'")
        n = next(iter(line.cells))[1 if axis == "y" else 0]
        make, top = (R.rows, self.h) if axis == "y" else (R.columns, self.w)
        lines = [make(m, m, self.w, self.h) for m in (n - 1, n + 1) if 0 <= m < top]
        region = R.Region(f"the {t(j)} either side of {line.name}", R.union(lines).cells)
        return (region if found is not None else self.placed_on(region, line, j)), end

    def restated_cell(self, region: R.Region, k: int) -> int:
        """The index after ", 8-9" / ", (8, 9)" at ``k`` where it says again the one cell of ``region``
        (an apposition adds nothing), else ``k``. A pair that differs is left to be read (and refused)."""
        t = self.tok
        if len(region.cells) != 1 or t(k) != ",":
            return k
        pair = self.cell(k + 1)
        if pair is None:
            x = _num(self.t[k + 1]) if k + 1 < len(self.t) else None
            y = _num(self.t[k + 3]) if k + 3 < len(self.t) and t(k + 2) in _REF_JOINS else None
            pair = ((x, y), k + 4) if x is not None and y is not None else None
        return pair[1] if pair is not None and {pair[0]} == region.cells else k

    def _read_cell_beside(self, j: int) -> _Result | _Pass:
        """"the cell (just) east of (7, 9)", "the square above it", "the cell two east of (3, 3)", "the
        two cells north of (5, 5)": cells beside a cell at ``j`` in one direction; NEXT for other words.
        Beside a place of more than one cell, or off the field: refused."""
        t = self.tok
        count = _num(self.t[j]) if j < len(self.t) and t(j + 1) in ("cells", "squares") else None
        w0 = j + (count is not None)
        if t(w0) not in _CELL_WORDS and count is None:
            return _Pass.NEXT
        k = w0 + 1
        far = _num(self.t[k]) if count is None and k < len(self.t) and t(k + 1) in _STEP else None
        k += far is not None  # "the cell two east of (3, 3)"
        k += t(k) in _JUST
        way = t(k)
        diagonal = way in ("north", "south") and t(k + 1) in ("east", "west") and t(k + 2) == "of"
        k += diagonal  # "the square north-west of (5, 5)": one step on each axis
        if way not in _STEP or (way in ("north", "south", "east", "west") and t(k + 1) != "of"):
            return _Pass.NEXT
        at = k + 1 + (t(k + 1) == "of")
        found = self.read(at) if t(at) not in ("it", "that", "this", "there") else None
        pronoun = found is None and t(at) in ("it", "that", "this", "there")
        place = found[0] if found is not None else self.place_before(j) if pronoun else None
        end = found[1] if found is not None else at + 1
        if place is None or not isinstance(place, R.Region):
            return _Pass.NEXT
        if len(place.cells) != 1:
            raise RegionError(f"the {t(w0)} {way} of which cell? name it, e.g. 'the cell {way} of (3, 4)'")
        ((x, y),) = place.cells
        dx, dy = _STEP[way]
        if diagonal:
            dx, way = _STEP[t(k)][0], f"{way}-{t(k)}"
        steps = range(1, count + 1) if count is not None else [far or 1]
        cells = [(x + dx * n, y + dy * n) for n in steps]
        for c in cells:
            R.cell(c, self.w, self.h)  # off the field: RegionError
        said = f"the {len(cells)} cells" if len(cells) > 1 else f"the cell {far}" if far and far > 1 else "the cell"
        region = R.cells_region(cells, self.w, self.h, f"{said} {way} of ({x}, {y})")
        return (self.placed_on(region, place, j) if pronoun else region), end
