"""Stage 4a (the region words, a table of ``lexicon`` kept apart by concept): numbers in words, sides, the
nouns of quadrants, halves and areas, the words of the whole field, and the words that shape a region
(``SHAPE_WORDS``: left unread beside a prohibition they refuse the reading, ``reading_state``). Plain sets;
``lexicon`` re-exports every name, so the region readers import them from there as before."""

from __future__ import annotations

_NUM_WORDS = {w: i for i, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
    "fifteen sixteen seventeen eighteen nineteen twenty".split())}
# tens, joined to a unit by the tokenizer ("thirty-two", "forty five" -> 32, 45): numbers in words up to 99
TENS = {w: 10 * i for i, w in enumerate("twenty thirty forty fifty sixty seventy eighty ninety".split(), 2)}
_NUM_WORDS.update(TENS)
_NUM_WORDS.update({"nought": 0, "naught": 0, "niner": 9})  # British zero, the radio nine
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4}
_ROMAN = {"i": 1, "ii": 2, "iii": 3, "iv": 4, "v": 5, "vi": 6}
_VERT = {"top": "north", "upper": "north", "north": "north", "northern": "north", "up": "north",
         "bottom": "south", "lower": "south", "south": "south", "southern": "south"}
_HORIZ = {"left": "west", "west": "west", "western": "west", "right": "east", "east": "east",
          "eastern": "east"}
_COMPASS2 = {"ne": (1,), "nw": (2,), "sw": (3,), "se": (4,), "northeast": (1,), "northwest": (2,),
             "southwest": (3,), "southeast": (4,)}
_QUAD_OF = {("north", "east"): 1, ("north", "west"): 2, ("south", "west"): 3, ("south", "east"): 4}
_QUAD_WORDS = {"quadrant", "quadrants", "quad", "quads", "quarter", "quarters", "quadrent",
               "quadrents"}
_AREA_NOUNS = {"quadrant", "corner", "quarter", "part", "area", "section", "sector", "region",
               "square", "block", "zone", "portion", "bit", "piece", "quad"}
_HALF_NOUNS = {"half", "side", "part", "portion", "section", "area", "region", "end", "sector",
               "halves"}
_EXTREME = {"topmost": "north", "uppermost": "north", "northernmost": "north", "bottommost": "south",
            "lowermost": "south", "southernmost": "south", "leftmost": "west", "westernmost": "west",
            "rightmost": "east", "easternmost": "east"}
_WHOLE_NOUNS = {"field", "area", "map", "grid", "region", "site", "zone", "thing", "search area",
                "place", "lot"}
_REGION_WORDS = (
    set(_VERT) | set(_HORIZ) | set(_COMPASS2) | _QUAD_WORDS | _AREA_NOUNS | _HALF_NOUNS | set(_EXTREME)
    | set(_ORDINALS) | set(_ROMAN) | set(_NUM_WORDS)
    | {"row", "rows", "column", "columns", "col", "cols", "cell", "cells", "rectangle", "box", "from",
       "between", "through", "thru", "until", "till", "centre", "center", "middle", "central",
       "everything", "everywhere", "rest", "remaining", "remainder", "else", "elsewhere", "other",
       "others", "edge", "edges", "border", "borders", "corners", "perimeter", "rim", "hand", "point", "position", "location", "spot", "obstacles",
       "obstacle", "trees", "buildings", "walls", "geofence", "boundary", "factor", "times", "denser",
       "finer", "x", "y", "all", "whole", "entire", "full", "field", "map", "grid", "q", "above",
       "below", "under", "beneath", "beyond", "anything", "by", "greater", "less", "more", "than",
       "least", "most", "inclusive", "included"}
)
# words that shape a region (how far, which side, how many): left unread beside a prohibition
# they may mean a larger forbidden place than the one read (parser._check_shapes_read)
_SIZE_WORDS = {"deep", "wide", "thick", "broad", "upwards", "upward", "onwards", "onward", "downwards",
               "downward", "higher", "lower", "outermost", "innermost"}
SHAPE_WORDS: frozenset[str] = frozenset(
    set(_VERT) | set(_HORIZ) | set(_COMPASS2) | set(_EXTREME) | set(_NUM_WORDS) | (set(_ROMAN) - {"i"})
    | _QUAD_WORDS | _SIZE_WORDS
    | {"half", "halves", "row", "rows", "column", "columns", "col", "cols", "above", "below", "under",
       "beneath", "beyond", "past", "x", "y", "edge", "border", "boundary", "perimeter", "corner", "corners",
       "centre", "center", "middle", "inclusive", "included", "between", "greater", "less", "around",
       "surrounding", "vicinity", "margin", "buffer", "near", "nearby", "adjacent", "beside", "alongside",
       "next to", "neighbouring", "neighboring", "close"}
)
