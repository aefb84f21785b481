"""Region forms of a block by its size: in a corner ("the 3 by 3 block in the top-right corner", "the
6 by 6 corner in the south-west", "the 2x2 in each corner"), in the middle, or placed by a cell ("the 3x3
block centred on (4, 4)", "with its lower left corner at (1, 1)", "centred on it")."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.region_anchor import _AnchorForms
from skypilot.instruction.region_words import _BLOCK_NOUNS, _Pass, _Result
from skypilot.regions import Region, RegionError

_AROUND_NOUNS = {"neighbourhood", "neighborhood", "surroundings", "surrounds", "vicinity"}
_PRONOUNS = {"it", "that", "this", "there", "them", "him", "her", "which"}


class _BlockForms(_AnchorForms):
    """Blocks said by their size: in a corner, in the middle or placed by a cell."""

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
        k += 2 * (t(k) == "of" and t(k + 1) in ("cells", "squares"))  # "a 3x3 grid of cells"
        before: tuple[str, int] | None = None  # the corner said before ("in that corner")
        placed = self._placed_block(nx, ny, j, k) if corner is None else None
        if placed is not None:
            return placed
        e = k + (t(k) in ("in", "at", "of", "on")) if corner is None else 0
        at_c = e + 1 + 2 * (t(e) in ("each", "all") and t(e + 1) == "of" and t(e + 2) == "the")  # "in each of the four corners"
        at_c += t(at_c) == "the" and t(e) == "all"  # "in all the corners"
        if e > k and t(e) in ("each", "every", "all", "the") and t(at_c + (t(at_c) == "four")) in ("corner", "corners") and (
                t(e) != "the" or t(e + 1) == "four"):  # "the 2x2 in each corner": a block in every corner
            blocks = [R.corner_block(q, nx, ny, self.w, self.h) for q in ("ne", "nw", "sw", "se")]
            return R.Region(f"the {nx} x {ny} block in each corner", R.union(blocks).cells), at_c + 1 + (t(at_c) == "four")
        if corner is None:
            k += t(k) == "corner" and t(k + 1) in _BLOCK_NOUNS and t(k + 2) in ("in", "at", "on")  # "2x2 corner block in"
            k += (t(k) == "corner" or t(k) in _BLOCK_NOUNS and t(k - 1) == "corner") and t(k + 1) in (
                "in", "at", "on")  # "the 6 by 6 corner in the south-west"
            k2 = k + (t(k) in ("in", "at", "of", "on", "near"))
            k2 += t(k2) == "the"
            at = k2 + 1 + (t(k2 + 1) in ("at", "on", "of"))
            if t(k2) in ("middle", "centre", "center") and k2 > k and self.cell(at):
                c, end = self.cell(at)  # type: ignore[misc]  # "the block 3x3 at centre (5,5)": centred there
                return self._block_at(nx, ny, "centre", c), end
            if t(k2) in ("middle", "centre", "center") and k2 > k:  # "the 3 by 3 block in the middle"
                return self._middle_block(nx, ny), k2 + 1 + (t(k2 + 1) in ("of", "field"))
            corner = self.corner_at(k2)
            before = None if corner else self._corner_said_before(j, k, k2)
            corner = corner or before
            if corner is None:
                raise RegionError(f"which corner is the {nx} by {ny} block in? e.g. 'the {nx} by {ny} block in the top-right corner'")
            k = corner[1]
        block = R.corner_block(corner[0], nx, ny, self.w, self.h)
        said = self.places_before(j, strict=True) if before is not None else []
        if said and block.cells & said[-1].cells:  # "... near the north-east corner. Search the 6 by 6 block in that corner"
            return self.placed_on(block, said[-1], j), k
        return block, k

    def _corner_said_before(self, j: int, k: int, k2: int) -> tuple[str, int] | None:
        """The corner a block at ``j`` (its words end at ``k``) is in when said before it: "in that
        corner", "in the same corner" (the corner said last): (corner, next index), or None."""
        t = self.tok
        there = k2 == k and t(k) == "there"  # "... in the south-east corner; keep off the 2 by 2 block there"
        if not there and not (k2 > k and t(k2) in ("that", "this", "same") and t(k2 + 1) == "corner"):
            return None
        for i in range(j - 1, -1, -1):
            corner = self.corner_at(i)
            if corner is not None and t(corner[1] - 1) in ("corner", "corners"):
                if there and not self._said_last(corner[0], j):
                    return None  # "there" is the place said last, and that is no corner ("a mast at (5,5)")
                return corner[0], k + 1 if there else k2 + 2
        return None

    def _said_last(self, corner: str, j: int) -> bool:
        """Whether the place said last before ``j`` holds the corner's own cell (the corner said alone
        reads as its quarter)."""
        said = self.places_before(j, strict=True)
        x = 0 if corner in ("sw", "nw") else self.w - 1
        y = 0 if corner in ("sw", "se") else self.h - 1
        return bool(said) and (x, y) in said[-1].cells

    def _placed_block(self, nx: int, ny: int, j: int, k: int) -> tuple[Region, int] | None:
        """A block placed by a cell after its size at ``k``: "centred on (3, 3)", "around it",
        "with (4, 4) in the middle", "with its centre at (4, 4)", "with its lower left corner at
        (1, 1)"; None where no such placing follows."""
        t = self.tok
        anchor = ""
        if t(k) in ("centred", "centered", "around", "round", "surrounding", "about") or (
                t(k) in ("centre", "center") and t(k + 1) in ("on", "at", "there")):  # "centred" is read "centre"
            at = k + 1 + (t(k + 1) in ("on", "at", "around"))
            anchor = "centre"
        elif t(k) == "with" and t(k + 1) in ("its", "the") and t(k + 2) in ("centre", "center", "middle"):
            at, anchor = k + 3 + (t(k + 3) in ("at", "on", "in", "is")), "centre"
        elif t(k) == "with" and t(k + 1) in ("its", "the") and self.corner_at(k + 2) is not None:
            corner = self.corner_at(k + 2)
            at, anchor = corner[1] + (t(corner[1]) in ("at", "on", "in", "is")), corner[0]  # type: ignore[index]
        elif t(k) == "with" and self.cell(k + 1):
            c, at = self.cell(k + 1)  # type: ignore[misc]
            if t(at) in ("in", "at") and t(at + 1) in ("the", "its") and t(at + 2) in ("middle", "centre", "center"):
                return self._block_at(nx, ny, "centre", c), at + 3
            return None
        if not anchor and t(j - 1) == "its" and t(k) in _AROUND_NOUNS | {""}:
            place = self.place_before(j)  # "(4, 4) and its 3x3 neighbourhood"
            return (self._block_at(nx, ny, "centre", min(place.cells)), k + (t(k) != "")) if (
                place is not None and len(place.cells) == 1) else None
        if not anchor:
            return None
        if t(at) in ("the", "a", "an") and t(at + 1).isalpha() and t(at + 2) in ("at", "in", "on") and self.cell(at + 3):
            at += 3  # "centred on the well at (7,7)": the thing's cell
        said = self.read(at)
        inner = said or self._place_said_before(j, at)  # "... centred on it"
        if inner is not None and isinstance(inner[0], Region) and len(inner[0].cells) == 1:
            (c,) = inner[0].cells
            block, end = self._block_at(nx, ny, anchor, c), inner[1]
            while anchor == "centre" and t(end) in ("and", ",", "&") and self.cell(end + 1):
                c, end = self.cell(end + 1)  # type: ignore[misc]  # "centred on (5,5) and (8,8)": a block on each
                block = R.union([block, self._block_at(nx, ny, anchor, c)])
            return (block if said else self.placed_on(block, inner[0], j)), end
        if inner is not None:
            raise RegionError(f"the {nx} by {ny} block is placed by one cell; say which, e.g. "
                              f"'the {nx} by {ny} block centred on (4, 4)'")
        return None

    def _block_at(self, nx: int, ny: int, anchor: str, c: tuple[int, int]) -> Region:
        """The ``nx`` x ``ny`` block whose centre (odd sides only) or named corner is ``c``, cut
        at the field's edges."""
        if anchor == "centre":
            if nx % 2 == 0 or ny % 2 == 0:
                raise RegionError(f"a {nx} by {ny} block has no centre cell; give a corner, e.g. 'from (1, 1) to (2, 2)'")
            lo, hi = (c[0] - nx // 2, c[1] - ny // 2), (c[0] + nx // 2, c[1] + ny // 2)
        else:
            x0 = c[0] if anchor in ("sw", "nw") else c[0] - nx + 1
            y0 = c[1] if anchor in ("sw", "se") else c[1] - ny + 1
            lo, hi = (x0, y0), (x0 + nx - 1, y0 + ny - 1)
        if not (0 <= c[0] < self.w and 0 <= c[1] < self.h):
            raise RegionError(f"cell {c} is off the {self.w} x {self.h} field")
        lo = (max(lo[0], 0), max(lo[1], 0))
        hi = (min(hi[0], self.w - 1), min(hi[1], self.h - 1))
        return R.rectangle(lo, hi, self.w, self.h)

    def _place_said_before(self, j: int, k: int) -> tuple[Region, int] | None:
        """"... centred on it / that / there / the mast": the place said last before ``j``, and
        the index after the pronoun at ``k``; None where ``k`` holds no pronoun or no place was said."""
        t = self.tok
        noun = t(k) in ("the", "that", "this") and t(k + 1).isalpha() and t(k + 1) not in _PRONOUNS
        end = k + 2 if noun else k + 1 if t(k) in _PRONOUNS else 0
        if not end:
            return None
        last = self.place_before(j)
        return (last, end) if last is not None else None
