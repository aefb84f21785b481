"""Edge lines counted from a thing on a side: "the two rows closest to the river at the north", "the
column nearest the gate on the west side", "the four columns beside the east hedge", "the row next
to the north wall". The thing is a word or three we do not read; the side it lies on is said after
it ("on the east side", "at the north", "along the top") or before its noun ("the south fence").

Why a form of its own: the counted readers took a side only right after the preposition ("the two
columns nearest the east edge"), so every such line count with a landmark between was refused as
"which row?". The thing names nothing the reader could place, and the side is what the lines are
counted from, so the lines are the side's outermost ones, as the same count said of the edge is.

"next to" / "beside" / "by" the side's own edge ("the column next to the west edge") is no thing:
that is the line inside the edge line (`region_offsets`), and stays so ("beside" comes here as
"besides": the typo pass folds it into its inflection). A thing "in the east half" (a part, not a
side) is not read here."""

from __future__ import annotations

from collections.abc import Callable

from skypilot.instruction.lexicon import _HORIZ, _VERT
from skypilot.instruction.region_words import _noun_like

# the prepositions that put lines beside a thing ("nearest", "closest" also take a side at once)
NEAR_THING = ("nearest", "closest", "next", "beside", "besides", "by", "alongside", "bordering", "adjoining", "against", "along")
_EDGE_WORDS = {"edge", "side", "border", "boundary", "end", "perimeter", "edges", "sides"}
_AT_SIDE = {"on", "at", "along", "in", "to", "toward", "towards"}
_PART_NOUNS = {"half", "halves", "quadrant", "quarter", "part", "portion", "section", "third", "area", "region", "zone",
               "corner"}
_DETS = {"the", "that", "our", "a"}
_NS = ("north", "south")


def side_past_thing(tok: Callable[[int], str], k: int, rows: bool) -> tuple[str, int] | None:
    """The side of the thing the lines are beside, the preposition at ``k``: (side, next index), or
    None where no thing and side of the lines' axis are said (module docstring)."""
    if tok(k) not in NEAR_THING or (tok(k) == "next" and tok(k + 1) != "to"):
        return None
    j = k + 1 + (tok(k + 1) == "to")
    if tok(j) not in _DETS:
        return None
    j += 1
    side = _VERT.get(tok(j)) or _HORIZ.get(tok(j))
    if side:  # "the south fence", "the east hedge": the side said before the thing's noun
        noun = tok(j + 1)
        if noun in _EDGE_WORDS or noun in _PART_NOUNS or not _noun_like(noun) or (side in _NS) != rows:
            return None
        return side, j + 2
    n = j
    while n < j + 3 and _noun_like(tok(n)) and tok(n) not in _AT_SIDE:
        n += 1  # the thing: "the river", "the site fence", "the old stone wall"
    if n == j or tok(n) not in _AT_SIDE:
        return None
    m = n + 1 + (tok(n + 1) == "the")
    m += tok(m) in ("far", "very")
    side = _VERT.get(tok(m)) or _HORIZ.get(tok(m))
    if not side or (side in _NS) != rows or tok(m + 1) in _PART_NOUNS:
        return None  # "the river in the east half": a part of the field, not a side
    return side, m + 1 + (tok(m + 1) in _EDGE_WORDS)
