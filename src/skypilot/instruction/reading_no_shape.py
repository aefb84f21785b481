"""The words a size is said with (``_SIZE_NOUNS``: a later sentence that says one must be read), used by
``reading_state._check_shapes_read``. Session 21 (S3): R2's call-sign and axis-order-label exemptions lived here;
both dropped an avoided place or a hazard's size (V1-3 "Roger. Avoid (3, 3) and Silo Two." flew Silo Two; V1-5
"Keep off 3/4 (x/y) and its neighbours." avoided 1 cell of 9) and are removed: such texts are refused again, as
at a5b226d, until a rule can tell a name from a place the operator must not fly."""

from __future__ import annotations

from skypilot.instruction.errors import UnreadShapeError
from skypilot.instruction.lexicon import It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

# the words a size of a hazard is said with ("clearance 2", "a 2 cell buffer", "keep 2 cells from it")
_SIZE_NOUNS = {"clearance", "setback", "buffer", "margin", "berth", "distance", "gap", "cushion", "ring", "standoff",
               "stand-off", "offset", "allowance", "halo", "radius", "cell", "cells", "square", "squares", "metres",
               "meters", "m", "room", "space", "wide", "around", "extending", "extend", "extends", "widen", "widened"}

# a count said straight before one of these is a distance ("Keep 2 away.", "Two either side.", "2 all round.")
_DISTANCE_AFTER = {"away", "clear", "off", "back", "either", "each", "all", "round", "around", "apart"}
# ... or straight after one of these ("Keep back 2.", "Give it 2.", "by 2")
_DISTANCE_BEFORE = {"back", "by", "it", "them"}


def counted_distance(words: list[str], k: int, is_count: bool) -> bool:
    """The word at ``k`` (a count when ``is_count``) says how far to keep from a hazard, with no size noun:
    "Avoid the pylon at (5, 5). Keep 2 away." / "... Two either side." dropped the 2, the cell alone avoided
    (V1-9). Only such a sentence counts, not every place-less one: "Keep off all three." names no distance."""
    if not is_count:
        return False
    after = words[k + 1] if k + 1 < len(words) else ""
    before = words[k - 1] if k > 0 else ""
    return after in _DISTANCE_AFTER or (before in _DISTANCE_BEFORE and after in ("", ".", "!", ";", ","))


_PLURAL_LINES = {"rows", "columns", "cols"}
_RANGE_ON = {"to", "thru", "through", "till", "until", "til"}


def check_range_ends(toks: list[Token], items: list[Item]) -> None:
    """Refuse a range whose end was not read: a plural line noun with one number read as that one line, then
    "to" ("Avoid rows 1 to the 4th." avoided row 1 alone, "rows 1 to row no 4" rows 1 and 4, "rows 1 to... 4"
    row 1: the lines between were flown). "rows" with one number is no line said alone."""
    for it in items:
        if it.kind is not It.REGION or it.end != it.start + 2 or toks[it.start].text not in _PLURAL_LINES:
            continue
        if not toks[it.start + 1].is_num or it.end >= len(toks) or toks[it.end].text not in _RANGE_ON:
            continue
        said = " ".join(t.text for t in toks[it.start:min(it.end + 3, len(toks))])
        raise UnreadShapeError(f"'{said}': the end of the range was not understood; say both ends, e.g. "
                               f"'{toks[it.start].text} {toks[it.start + 1].text} to 4'")
