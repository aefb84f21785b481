"""The region reader's words and items: the vocabulary of the range, side and block forms,
:class:`Item` (a lexed piece of an instruction) and :class:`Special` (regions that are not cells)."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from skypilot.instruction.lexicon import (
    _NUM_WORDS,
    VOCABULARY,
    It,
)
from skypilot.instruction.tokens import Token
from skypilot.regions import Region

# words of the range readers
_AXIS_WORDS = {"x": "x", "column": "x", "col": "x", "columns": "x", "cols": "x", "easting": "x",
               "y": "y", "row": "y", "rows": "y", "northing": "y"}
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
    ("below", "<"), ("under", "<"), ("at least", ">="), ("at most", "<="),
    ("more big than", ">"), ("more high than", ">"), ("more small than", "<"), ("more low than", "<"),
    ("less big than", "<"), ("not less than", ">="), ("not more than", "<="), ("no less than", ">="),
    ("no more than", "<="))]
_RANGE_HEADS = {"everything", "anything", "everywhere", "wherever", "all", "every", "each", "whatever", "cells", "area", "part",
                "region", "bit", "section", "portion", "zone", "strip", "band", "stretch", "side", "sector"}
_RANGE_GLUE = {"the", "of", "every", "cell", "with", "that", "which", "are", "is", "lying", "located", "to",
               "its", "their", "whose", "field", "map", "grid", "search", "where"}
_BLOCK_NOUNS = {"block", "square", "area", "patch", "section", "region", "zone", "box", "grid", "piece",
                "blocks", "squares", "areas", "patches", "boxes"}
_CORNER_OF_QUAD = {1: "ne", 2: "nw", 3: "sw", 4: "se"}
# "rows 5 and up" (True: to the far side), "rows 3 and below" (False: to 0)
_OPEN_END_WORDS = {"upwards": True, "upward": True, "onwards": True, "onward": True}
_OPEN_ENDS = {("and", w): True for w in ("up", "above", "higher", "upwards", "beyond", "over", "onwards", "more", "on")}
_OPEN_ENDS.update({("and", w): False for w in ("down", "below", "lower", "downwards", "under", "less")})
_CORNER_CELL = {"ne": (1, 1), "nw": (0, 1), "sw": (0, 0), "se": (1, 0)}  # x, y as 0 / the far side
_NTH = {w: i + 1 for i, w in enumerate(
    "first second third fourth fifth sixth seventh eighth ninth tenth eleventh twelfth".split())}
_STRIP_NOUNS = {"strip", "band", "stripe", "lane"}  # "the eastern strip": an edge of a width said apart
_DEPTH_UNITS = {"cell", "cells", "row", "rows", "column", "columns", "square", "squares"}
_DEPTH_WORDS = {"deep", "wide", "thick", "broad", "across", "in", "high", "tall"}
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


class AnchoredRegion(Region):
    """A region read beside a place said before it ("everything east of it"); ``anchor`` holds
    that place's cells (set by :func:`anchored`)."""

    anchor: frozenset[tuple[int, int]]


def anchored(region: Region, anchor: frozenset[tuple[int, int]], name: str) -> AnchoredRegion:
    """``region`` named ``name``, read beside the place whose cells are ``anchor``."""
    out = AnchoredRegion(name, region.cells)
    object.__setattr__(out, "anchor", anchor)  # a frozen dataclass: set once, here
    return out


def anchors_of(values: list[object]) -> set[frozenset[tuple[int, int]]]:
    """The anchors of the anchored regions among ``values`` (the lexed items' values)."""
    return {v.anchor for v in values if isinstance(v, AnchoredRegion)}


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

# Words after a block's size that make it no count of cells: a length ("3 by 3 km") or an open bound
# ("3 by 3 or bigger", "(3 by 3, maybe larger)", "3 by 3 at least", "3 by 3 plus").
_LENGTH_UNITS = {"m", "metre", "metres", "meter", "meters", "ft", "foot", "feet", "km", "kilometres", "kilometers",
                 "yards", "yard", "yd", "yds", "miles", "mile", "paces", "steps"}
_OPEN_BOUNDS = {"bigger", "larger", "wider", "greater", "more", "plus", "+", "minimum", "min", "upwards", "approx",
                "approximately", "roughly", "ish", "odd", "maybe", "possibly", "perhaps"}
