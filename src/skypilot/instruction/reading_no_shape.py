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


_LINES = {"row", "rows", "column", "columns", "col", "cols", "line", "lines"}
_LINK_WORDS = {"through", "thru", "right", "on", "onto", "along", "as", "well", "straight", "clear", "all", "the", "way"}
# a side said in a word the reader does not read as one: dropped, the area beyond the line was flown (V1-J)
_SIDE_WORDS = {"n", "s", "e", "w", "nth", "sth", "northward", "southward", "eastward", "westward", "northwards",
               "southwards", "eastwards", "westwards", "uphill", "downhill", "seaward", "landward", "inland", "behind"}


def check_unread_links(toks: list[Token], items: list[Item]) -> None:
    """Refuse a word left unread between a line and "to <line>" ("Avoid row 3 through to row 6." read rows 3
    and 6, the rows between flown: V1-I) or a side word left unread before "of <place>" ("Avoid the area N of
    row 5." / "behind row 5" read row 5 alone: V1-J). Session 22 (S2): a refusal, never a guess."""
    read = {k for it in items for k in range(it.start, it.end)}  # a side word is never read: no check needed

    def text(m: int) -> str:
        return toks[m].text if 0 <= m < len(toks) else ""
    for it in items:
        if it.kind is not It.REGION or text(it.start) not in _LINES:
            continue
        k = it.end
        while k - it.end < 4 and text(k) in _LINK_WORDS and k not in read:
            k += 1
        if text(k) == "onto" and k not in read:  # "row 3 onto row 6"
            k += 1
            toks_to = text(k) in _LINES
        else:
            toks_to = False
        if toks_to or k > it.end and text(k) == "to" and (text(k + 1) in _LINES or toks[k + 1].is_num if k + 1 < len(toks) else False):
            said = " ".join(t.text for t in toks[it.start:min(k + 3, len(toks))])
            raise UnreadShapeError(f"'{said}': the words between the lines were not understood; say the range, "
                                   f"e.g. '{text(it.start)} {text(it.start + 1)} to 6'")
    for m, t in enumerate(toks):
        if t.text.lower() in _SIDE_WORDS and (text(m + 1) == "of" or t.text.lower() == "behind" and text(m + 1) in _LINES | {"("}):
            said = " ".join(x.text for x in toks[max(0, m - 2):min(m + 4, len(toks))])
            raise UnreadShapeError(f"'{said}': the side '{t.text}' was not understood; say it as a compass "
                                   "word, e.g. 'north of row 5'")
