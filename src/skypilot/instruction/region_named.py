"""The region reader's named regions: the whole field ("everything", "the lot", "all of it"), the
rest ("the rest", "the rest of the south half"), outside the field, the four corner cells, the
field's border ("the perimeter", "the outer ring of cells"; a thing's border is not the field's)
and the obstacles ("the trees": not "a nest in the trees")."""

from __future__ import annotations

from skypilot import regions as R
from skypilot.instruction.lexicon import (
    _AREA_NOUNS,
    _EXTREME,
    _FILLER,
    _HORIZ,
    _LEX,
    _QUAD_WORDS,
    _VERT,
    _WHOLE_NOUNS,
    SHAPE_WORDS,
    VOCABULARY,
)
from skypilot.instruction.region_cuts import _CutForms, _lines_axis
from skypilot.instruction.region_words import _CORNER_CELL, Special, _Result
from skypilot.regions import Region, RegionError

_LEX_WORDS = {w for key in _LEX for w in key}  # words of the phrase lexicon (verbs, adverbs, cues)
_HOLDS = {"has", "have", "had", "with", "of"}  # "row 3 has trees", "lined with trees", "full of trees"
_HOLDERS = {")", "]", "quadrant", "half", "corner", "edge", "side", "strip", "block", "centre", "center", "middle",
            "third", "quarter", "border"}  # a place's last word, before what it holds
# the first of these after a place's stated hazard says whether the order keeps out of it or flies it (V1-A)
_KEPT_OUT = {"skip", "avoid", "keep", "stay", "miss", "exclude", "leave", "ignore", "don't", "dont", "do not", "not",
             "never", "no", "n't", "out", "clear", "off", "away", "omit", "bypass"}
_FLOWN = {"search", "fly", "cover", "check", "sweep", "scan", "inspect", "look", "survey", "visit", "map", "examine",
          "include", "carefully", "careful", "slowly", "slow", "low", "go", "focus", "prioritise", "prioritize", "over",
          "through", "into", "photograph", "film", "hover", "descend", "drop"}
_THING_NOUNS = {"fire", "wildfire", "blaze", "flood", "spill", "plume", "smoke", "crowd", "cordon", "exclusion", "blast",
                "pond", "lake", "wood", "forest", "quarry", "pit", "building", "house", "barn", "yard", "village"}
_OTHER_LINES = {"rows", "columns", "cols"}
_SAID_TO_BE = {"is", "was", "are", "were", "marks", "mark", "forms", "form", "makes"}  # "X is the border": a predicate
_EXCEPT_WORDS = {"except", "but", "apart", "save", "excluding", "besides", "minus", "bar", "other"}
_LINE_NOUNS = {"row", "rows", "column", "columns", "half", "quadrant", "strip", "edge", "cells", "area", "zone"}


class _NamedForms(_CutForms):
    """Regions named by a word, not by numbers or sides."""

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
            part = self.part_after(k + 2)
            if part is not None:  # "the corner cells of quadrant I"
                xs, ys = {c[0] for c in part[0].cells}, {c[1] for c in part[0].cells}
                box = [(x, y) for x in (min(xs), max(xs)) for y in (min(ys), max(ys))]
                return R.cells_region(box, w, h, f"the corner cells of {part[0].name}"), part[1]
            return R.cells_region(corners, w, h, "the four corner cells"), k + 2
        if k > j and t(k) == "corners" and t(k - 1) in ("four", "4"):  # "all four corners"
            return R.cells_region(corners, w, h, "the four corner cells"), k + 1
        if a in ("all", "anywhere", "anything") and t(j + 1) in (
                "but", "except", "apart", "save", "excluding", "besides", "minus", "other"):
            return R.whole(w, h), j + 1  # "avoid all but quadrant I", "never go anywhere but row 2"
        if a == "all" and t(j + 1) == "of" and t(j + 2) == "it" and t(j + 3) not in _EXCEPT_WORDS and (
                self.looking_back or self.place_before(j) is not None):
            return None  # "skip the centre, we can see all of it from here": the place said before
        if a == "it" and t(j + 1) == "all":
            return R.whole(w, h), j + 2  # "cover it all"
        if a == "everywhere" and j > 0 and self.t[j - 1].is_word and t(j - 1) not in _FILLER and (t(j - 1),) not in _LEX:
            return None  # "washing lines everywhere": where a hazard is, not the field
        if a in ("everything", "everywhere", "anything") or (a == "all" and t(j + 1) in ("of", "areas", "cells", "")):
            k = j + 1 + (t(j + 1) == "of" and t(j + 2) == "it")
            k += t(k) == "it"
            return R.whole(w, h), k
        if a in ("whole", "entire", "full", "complete") and t(j + 1) in _WHOLE_NOUNS | {"lot"}:
            return R.whole(w, h), j + 2  # "the whole lot"
        if a == "lot" and t(j - 1) == "the" and t(j + 1) in ("", ",", ".", ";", "except", "but", "apart", "save", "bar",
                                                            "minus", "excluding", "and", "then", "please"):
            return R.whole(w, h), j + 1  # "cover the lot except ...": all of it ("the lot by the barn" is a place)
        if a in ("field", "map", "grid", "site") and self.tok(j - 1) == "the":
            if _noun_after(t(j + 1)) and (a,) not in _LEX:  # ("map" is a verb too: "the map board" stays the map)
                return None  # "the site office", "the field gate": the field word names a thing, not the field
            if t(j + 1) in ("along", "at", "near", "by", "via") and self.read(j + 2) is not None:
                return None  # "a power line crosses the field along y = 3": where, said next
            if t(j + 1) not in ("", ",", "and", "but", "except", "apart", "minus") and self.read(j + 1) is not None:
                return None  # "the field's north half": the field names no region of its own
            return R.whole(w, h), j + 1
        if a in ("rest", "remainder", "elsewhere") or (a in ("remaining", "other") and t(j + 1) in _QUAD_WORDS | _AREA_NOUNS | {"areas", "cells", "parts", "regions", "sections", "quadrants"}):
            return self._read_rest(j)
        if a in ("remaining", "other") and t(j - 1) in ("the", "all") and t(j + 1) in _OTHER_LINES:
            return self._other_lines(j)
        if a in ("outside", "beyond", "past"):
            return self._read_outside(j)
        border = self._read_border(j)
        if border is not None:
            return border
        if a == "corners" and t(j - 1) in ("the", "all", "four", "4"):  # "skip the corners"
            corners = [(0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1)]
            return R.cells_region(corners, w, h, "the four corner cells"), j + 1
        if a in ("obstacles", "obstacle", "trees", "buildings", "walls"):
            if a in ("trees", "buildings", "walls") and t(j - 1) == "the" and t(j - 2) in ("in", "among", "up", "under") and (
                    t(j - 3).isalpha() and t(j - 3) not in _LEX_WORDS):
                return None  # "a hornet nest in the trees": where a thing is, not the field's obstacles
            if a in ("trees", "buildings", "walls") and self._said_to_hold(j):
                return None  # "row 3 has tall trees, keep out": what the place holds; the place is the one meant
            return Special.OBSTACLES, j + 1
        return None


    def _said_to_hold(self, j: int) -> bool:
        """The word at ``j`` is what a place just said holds: "row 3 has (dead / tall) trees", "column 2 is lined
        with old buildings", "quadrant 1 full of trees". Read as the field's obstacles, the place beside it was left
        with no action ("..., skip it" skipped nothing; "..., keep out" was refused)."""
        t = self.tok
        k = j - 1
        while k > j - 3 and t(k).isalpha() and t(k) not in _LEX_WORDS and t(k) not in _HOLDS:
            k -= 1  # the thing's adjectives ("tall", "dead")
        if t(k) not in _HOLDS:
            return False
        if not any(t(m).isdigit() or t(m) in _HOLDERS for m in range(max(0, k - 4), k)):
            return False
        return self._kept_out_after(j)

    def _kept_out_after(self, j: int) -> bool:
        """Whether the order after the place's hazard keeps the drone out of it ("..., skip it", "keep out").
        With a task of flying it ("..., search it", "fly over it", "go carefully") the hazard stays the field's
        obstacles and the order is refused, as before b800c50 (V1-A, session 22): read as what the place holds,
        the stated trees were dropped and the place was flown."""
        for m in range(j + 1, j + 12):
            word = self.tok(m)
            if word in _KEPT_OUT:
                return True
            if word in _FLOWN or word == "":
                return False
        return False

    def _read_outside(self, j: int) -> _Result:
        """"outside the field" (the geofence) and "everything outside quadrant 1"."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        k = j + 1 + (t(j + 1) == "of")
        k += t(k) == "the"
        if t(k) in ("geofence", "field", "boundary", "boundaries", "map", "grid", "limits", "fence", "edge", "edges"):
            return Special.OUTSIDE, k + 1
        if t(k) == "geo" and t(k + 1) == "fence":
            return Special.OUTSIDE, k + 2
        inner = self.read(k) if a == "outside" else None
        if inner is not None and isinstance(inner[0], Region):  # "everything outside quadrant 1"
            out = R.whole(w, h).cells - inner[0].cells
            return R.Region(f"everything outside {inner[0].name}", out), inner[1]
        return None

    def _other_lines(self, j: int) -> _Result:
        """"the other rows" after rows said before ("search rows 2 and 3 carefully, the other rows
        normally"): the rest of the field. With no lines of that axis said before, refused."""
        axis = "y" if self.tok(j + 1).startswith("row") else "x"
        if not any(_lines_axis(p, self.w, self.h) == axis for p in self.places_before(j)):
            raise RegionError(f"which are the other {self.tok(j + 1)}? name them, e.g. "
                              f"'{'rows' if axis == 'y' else 'columns'} 5 to 9'")
        return Special.REST, j + 2

    def _read_rest(self, j: int) -> _Result:
        """"the rest (of the field)", "the remaining areas": what no other directive names;
        "the rest of the south half": that part less every place said before it."""
        t, a = self.tok, self.tok(j)
        k = j + 1 + (a in ("remaining", "other"))
        if t(k) == "of" and t(k + 1) == "the":
            k += 3 if t(k + 2) in ("field", "map", "grid", "area", "quadrants") else 0
        part = self.part_after(k) if a in ("rest", "remainder") and not self.looking_back else None
        if part is not None:
            said = frozenset().union(*(p.cells for p in self.places_before(j)))
            if not part[0].cells - said:
                raise RegionError(f"nothing is left of {part[0].name} after the places said before it")
            return Region(f"the rest of {part[0].name}", part[0].cells - said), part[1]
        return Special.REST, k

    def _read_border(self, j: int) -> tuple[Region, int] | None:
        """The field's border: "the perimeter", "the edges of the field", "the outer ring of cells"."""
        w, h, t = self.w, self.h, self.tok
        a = t(j)
        if (a in ("perimeter", "border", "borders", "edges", "boundary", "boundaries", "rim") or (
            a == "edge" and t(j + 1) == "of" and t(j + 2) == "the" and t(j + 3) in ("field", "map", "grid", "area")
        )) and t(j - 1) not in set(_VERT) | set(_HORIZ) | set(_EXTREME) | {"they", "it", "which", "that", "who"} and not (
            a in ("border", "borders") and t(j + 1) in ("the", "on", "onto") and (t(j - 1).isdigit() or t(j - 1) in _LINE_NOUNS)
        ) and not _thing_border(t(j - 1)) and not (t(j - 1) in ("the", "a") and t(j - 2) in _SAID_TO_BE):  # "rows 8 and 9
            # border the airfield": a verb; "the river is the border": what a thing is, no place of the field
            # "avoid the border": every edge cell ("the north border" is read as an edge before; "they border" is a verb)
            k = j + 1 + (t(j + 1) == "cells")
            if t(k) == "of" and t(k + 1) == "the" and t(k + 2) in ("field", "map", "grid", "area"):
                k += 3
            part = self.part_after(k)
            if part is not None:  # "the edges of quadrant II": the ring of that part
                return Region(f"the border of {part[0].name}", _ring(part[0].cells)), part[1]
            ring = R.union([R.edge_rows(s, 1, w, h) for s in ("north", "south", "east", "west")])
            return R.Region("the border of the field", ring.cells), k
        if a in ("outer", "outermost", "outside") and t(j + 1) in ("ring", "edge", "edges", "cells", "frame", "band", "border"):
            k = j + 2 + (t(j + 2) == "of" and t(j + 3) in ("cells", "squares"))
            k += 2 * (t(k) == "of" and t(k + 1) == "the" and t(k + 2) in ("field", "map", "grid", "area"))
            k += t(k) in ("field", "map", "grid", "area")
            ring = R.union([R.edge_rows(s, 1, w, h) for s in ("north", "south", "east", "west")])
            return R.Region("the border of the field", ring.cells), k  # "the outer ring of cells"
        return None


def _thing_border(before: str) -> bool:
    """Whether a border word after ``before`` is a thing's border, not the field's: "the wildfire
    perimeter", "the flood boundary", "the pond edge" (where that thing is, is not said; "the farm
    boundary" may be the field's own)."""
    return before in _THING_NOUNS


def _ring(cells: frozenset) -> frozenset:
    """The cells of ``cells`` with a 4-neighbour outside it (its border)."""
    return frozenset(c for c in cells if any((c[0] + dx, c[1] + dy) not in cells for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))))


def _noun_after(word: str) -> bool:
    """``word`` after "the field" / "the site" is a noun we do not know ("office", "gate", "hut"), so
    the field word is its modifier; an adverb in -ly ("the site entirely"), a word we read, a number
    or a shape word leaves the field as the place."""
    return word.isalpha() and len(word) > 2 and not word.endswith("ly") and word not in VOCABULARY and word not in SHAPE_WORDS
