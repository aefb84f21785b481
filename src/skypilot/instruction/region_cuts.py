"""Region forms that cut or place a region said just before: lines cut by a range of the other
axis ("columns 12 to 15 above row 3", "south of row 2, in columns 0-3,"), ", on the west side"
after lines of that side ("inclusive" is read in region_base)."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon import _HORIZ, _VERT
from skypilot.instruction.region_base import _ReaderBase
from skypilot.instruction.region_words import _RELATIVE, _num, _Pass
from skypilot.regions import Region, RegionError

_COPULAS = {"is", "are", "was", "were", "has", "have", "must", "should", "can", "may", "will", "needs", "need"}
_AROUND = {"around", "round", "surrounding", "about", "next", "adjacent", "beside", "bordering", "touching"}
_NEIGHBOURS = {"neighbours", "neighbors", "neighbour", "neighbor"}  # the cells touching it: one cell around
_VAGUE = {"surroundings", "surrounds", "vicinity", "nearby", "environs", "around"}  # how far is not said: refused
# "the pit spans columns 10 to 19 and rows 0 to 6": one place, so the two ranges cut each other
_EXTENT_VERBS = {"spans", "span", "spanning", "occupies", "occupy", "occupying", "fills", "fill", "filling"}
_LINE_WORDS = {"x": {"row", "rows", "y"}, "y": {"column", "columns", "col", "cols", "x"}}  # the other axis's lines
_CUT_LINKS = {"with", "in", "within", "inside", "of", "between", "from", "by", "for", "where"}


class _CutForms(_ReaderBase):
    """Cuts and placings of the region read just before."""

    def _with_neighbours(self, region: Region, k: int) -> tuple[Region, int] | None:
        """"(3, 3) and its neighbours", "row 3 plus its surroundings": the region grown by one cell
        (it was the region alone, the neighbours left unread)."""
        t = self.tok
        if t(k) not in ("and", "plus", "with", "including", "together"):
            return None
        j = k + 1 + (t(k) == "together" and t(k + 1) == "with")
        j += t(j) == "all"
        both = t(j) == "both"  # "column 9 and both (its) neighbours": a line's two neighbours, the lines either side
        j += both
        j += t(j) in ("its", "their", "the", "a")
        j += t(j) in ("immediate", "direct", "nearest", "closest", "adjacent", "surrounding", "neighbouring", "neighboring")
        vague = t(j) in _VAGUE or (t(j) in ("bit", "ring", "area", "zone", "space") and t(j + 1) in ("around", "round"))
        if vague or (t(j) in ("area", "zone") and t(j - 1) == "immediate"):
            raise RegionError(f"how far around {region.name}? say e.g. '{region.name} and one cell around it'")
        if t(j) not in _NEIGHBOURS:
            return None
        if both and not _lines_axis(region, self.w, self.h):  # a cell has more than two
            raise RegionError(f"which two neighbours of {region.name}? say e.g. '{region.name} and one cell around it'")
        return R.grow(region, 1, self.w, self.h), j + 1

    def _pronoun_neighbours(self, j: int) -> tuple[Region, int] | _Pass:
        """"avoid it and its neighbours": the place said before, grown by one cell (the pronoun
        alone took the place and the neighbours were left unread); NEXT otherwise."""
        if self.tok(j) not in ("it", "that", "this", "them", "there") or self.looking_back or not any(
                self.tok(i) in _NEIGHBOURS for i in range(j + 2, j + 7)):
            return _Pass.NEXT
        place = self.place_before(j)
        grown = self._with_neighbours(place, j + 1) if place is not None else None
        return grown if grown is not None else _Pass.NEXT

    def _cells_around(self, j: int) -> tuple[Region, int] | _Pass:
        """"the 4 cells around (6, 6)" (its 4 neighbours), "the eight squares surrounding it" (all 8),
        with the place itself; another count is refused, never guessed. NEXT for other words."""
        t = self.tok
        n = _num(self.t[j]) if j < len(self.t) else None
        if n is None or t(j + 1) not in ("cells", "squares", "neighbours", "neighbors") or t(j + 2) not in _AROUND:
            return _Pass.NEXT
        at = j + 3 + (t(j + 2) in ("next", "adjacent") and t(j + 3) == "to")
        inner = self.read(at) if t(at) not in ("it", "that", "this", "there") else None
        place = (inner[0], inner[1]) if inner is not None and isinstance(inner[0], Region) else None
        if place is None and t(at) in ("it", "that", "this", "there") and self.place_before(j) is not None:
            place = self.place_before(j), at + 1  # type: ignore[assignment]
        if place is None or len(place[0].cells) != 1 or n not in (4, 8):
            raise RegionError(f"which {n} cells? say e.g. 'the 3 by 3 block around (6, 6)' or '(6, 6) and one cell around it'")
        (x, y), = place[0].cells
        ring = [(x + dx, y + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if n == 8 or dx * dy == 0]
        cells = [c for c in ring if 0 <= c[0] < self.w and 0 <= c[1] < self.h]
        return R.cells_region(cells, self.w, self.h, f"({x}, {y}) and the {n} cells around it"), place[1]

    def part_after(self, k: int) -> tuple[Region, int] | None:
        """"of quadrant II" / "of the east half" at ``k`` (a part that is not the whole field): the
        part and the index after it, or None."""
        if self.tok(k) != "of" or self.tok(k + 1) in ("each", "every", "both", "either", "all"):
            return None
        try:
            inner = self.read(k + 1)
        except RegionError:
            return None
        if inner is None or not isinstance(inner[0], Region) or len(inner[0].cells) == self.w * self.h:
            return None
        return inner[0], inner[1]

    def _located(self, region: Region, k: int) -> tuple[Region, int] | None:
        """", on the west side" after lines of that side says where they are, no more: "Column 0,
        on the west side: fast"; None where it does not hold all of the region."""
        t = self.tok
        if t(k) != "," or t(k + 1) not in ("on", "at", "along", "by") or t(k + 2) != "the":
            return None
        side = _VERT.get(t(k + 3)) or _HORIZ.get(t(k + 3))
        if not side or t(k + 4) not in ("side", "edge", "end", "border"):
            return None
        if not region.cells <= R.half(side, self.w, self.h).cells:
            return None
        return region, k + 5

    def _restricted(self, region: Region, i: int, k: int) -> tuple[Region, int] | None:
        """"columns 12 to 15 above row 3", "x 35 to 39 with y 0 to 19", "south of row 2 in columns
        0-3", "rows 0 to 2 of column 4": lines cut to the range of the other axis said right after
        them (after "in" / "within" / "inside" / "of": to any region); None where none is said."""
        t = self.tok
        axis = _lines_axis(region, self.w, self.h)
        j = i - (t(i - 1) == "the")
        opens = t(j - 1) in ("", ".", ";", ":", "!", "?", "\n")
        comma = t(k) == "," and (t(k + 1) == "where" or opens and (t(k + 1) in ("in", "within", "inside") or t(k + 1) in _RELATIVE))
        k += comma  # "the north, where y is over 6", "South of row 2, in columns 0-3, is the pit"
        link = t(k) if t(k) in _CUT_LINKS or t(k) == "and" and t(j - 1) in _EXTENT_VERBS else ""
        if not axis or (not link and t(k) not in _RELATIVE):
            return None
        try:
            inner = self.read(k + (link not in ("", "between", "from")))
        except RegionError:
            return None
        if inner is None or not isinstance(inner[0], Region):
            return None
        if t(inner[1]) in _COPULAS and t(j - 1) not in ("", ".", ";", ":", "!", "?", ",", "\n"):
            return None  # "skip column 0 above row 3 is restricted": after a task, the second place opens a clause
        if comma and link != "where" and t(inner[1]) not in {",", ".", ";", ":", ""} | (_COPULAS if link else set()):
            return None  # "row 2, in quadrant I search ...": the comma ends the place
        if link == "where" and t(k + 1) not in ("x", "y", "easting", "northing"):
            return None  # "skip the north half, where row 8 is dangerous": a clause about another place
        other = _lines_axis(inner[0], self.w, self.h)
        said = t(k + 1) in _LINE_WORDS[axis] or t(k + 1) == "the" and (_VERT if axis == "x" else _HORIZ).get(t(k + 2))
        whole = len(inner[0].cells) == self.w * self.h and link in ("from", "between") and said
        if whole:
            return region, inner[1]  # "column 2 from row 0 to row 11": the line said end to end, never the field
        if link not in ("in", "within", "inside", "of", "where") and other in ("", axis):
            return None  # "rows 2 to 8 above row 5", "column 3 with (4, 4)": no cut of one by the other
        cut = region.cells & inner[0].cells
        if not cut:
            raise RegionError(f"{region.name} and {inner[0].name} share no cell; name the place again")
        return Region(f"{region.name} within {inner[0].name}", cut), inner[1]


def _lines_axis(region: Region, w: int, h: int) -> str:
    """"x" where ``region`` is whole columns, "y" where it is whole rows, "" otherwise (the whole
    field is neither: it cuts nothing)."""
    xs, ys = {c[0] for c in region.cells}, {c[1] for c in region.cells}
    if len(region.cells) == w * h or len(region.cells) != len(xs) * len(ys):
        return ""
    return "x" if len(ys) == h else "y" if len(xs) == w else ""


def _is_edge_lines(region: Region, side: str, w: int, h: int) -> bool:
    """Whether ``region`` is some count of the outermost lines on ``side``."""
    axis = 1 if side in ("north", "south") else 0
    n = len({c[axis] for c in region.cells})
    return n <= (h if axis else w) and region.cells == R.edge_rows(side, n, w, h).cells
