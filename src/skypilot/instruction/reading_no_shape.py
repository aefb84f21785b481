"""Words beside a prohibition that shape no cells, though a number or an axis letter is among them: a radio call
sign ("Heron Four, Tower: stay out of column 7") and an axis-order label ("Fuel drums at 3/4 (x/y), keep off that
cell"); and the words a size is said with (``_SIZE_NOUNS``: a later sentence that says one must be read). Used by
``reading_state._check_shapes_read`` (R2, session 21; each rule attacked with sizes said in its own shape)."""

from __future__ import annotations

import re

from skypilot.instruction.asides import SIZE_NAMES
from skypilot.instruction.lexicon import SHAPE_WORDS, VOCABULARY
from skypilot.instruction.phrase_lex import _SEPARATORS
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_NUMBER_WORDS = {"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"}

# the words a size of a hazard is said with ("clearance 2", "a 2 cell buffer", "keep 2 cells from it")
_SIZE_NOUNS = {"clearance", "setback", "buffer", "margin", "berth", "distance", "gap", "cushion", "ring", "standoff",
               "stand-off", "offset", "allowance", "halo", "radius", "cell", "cells", "square", "squares", "metres",
               "meters", "m", "room", "space", "wide", "around", "extending", "extend", "extends", "widen", "widened"}


# what follows a call sign in radio talk ("Hawk Two out", "Tower to Merlin Six, read back", "Kestrel One here")
_AFTER_CALL_SIGN = {",", ".", ":", ";", "-", "!", "out", "over", "to", "here", "this", "calling", "read", "copy",
                    "actual", "base", "tower", "control"}


def _axis_order_label(toks: list[Token], it: Item) -> bool:
    """"Fuel drums at 3/4 (x/y)", "Grid (x,y) = (19, 0)": "x" then "y", joined by a comma or a slash, says the
    order the reader reads coordinates in anyway; it names no cells. "(y, x)" is never dropped: it says the
    numbers are the other way round (R2 s21). Only in brackets: "Avoid x, y 3" may be both lines x = 3 and y = 3."""
    k, value = it.start, str(it.value).lower()
    if it.end - k != 1 or value not in ("x", "y"):
        return False
    x = k if value == "x" else k - 2  # where the label's "x" stands
    return (x >= 1 and x + 3 < len(toks) and toks[x - 1].text == "(" and toks[x].text.lower() == "x"
            and toks[x + 1].text in (",", "/") and toks[x + 2].text.lower() == "y" and toks[x + 3].text == ")")


def _call_sign(clean: str, toks: list[Token], it: Item) -> bool:
    """"Heron Four, Tower: stay out of column 7", "Tower to Merlin Six, read back: never enter (3, 3)": a number
    word the operator capitalised right after a capitalised name we do not know, then a pause or a radio word, is
    a call sign; it counts no cells. Not a side or a count before a place ("the North Two rows", "Two cells wide":
    no name before it, or a place noun after it) (R2 s21)."""
    k = it.start
    if str(it.value).lower() not in _NUMBER_WORDS or k == 0 or it.end - k != 1:
        return False
    said, end = clean[toks[k].start:toks[k].end], it.end
    while k >= 1 and toks[k - 1].text.lower() in _NUMBER_WORDS:
        k -= 1  # "Coastguard Four-Two" (the hyphen is a space): the digits of a call sign said one by one
    while end < len(toks) and toks[end].text.lower() in _NUMBER_WORDS:
        end += 1
    name = toks[k - 1].text
    after = toks[end].text.lower() if end < len(toks) else "."
    signed_off = after in ("out", "over") and (end + 1 >= len(toks) or toks[end + 1].text in _SEPARATORS)
    # radio talk said somewhere, or the call sign signs off: "Avoid (5,5), Radius Two." is a size said with capitals
    # (found attacking this rule's first form), and a size noun is never a call sign's name
    radio = signed_off or bool(_RADIO_TALK.search(clean.lower()))
    low = name.lower()
    if low.endswith(("ing", "ied")) or low.endswith("ed") and len(low) > 4 or low.rstrip("s") in SIZE_NAMES:
        return False  # "Extended Two", "Widening Two", "Offsets Two": how far, not who ("Red Two" is a name)
    return (said[:1].isupper() and name.isalpha() and clean[toks[k - 1].start:toks[k - 1].start + 1].isupper()
            and name.lower() not in VOCABULARY | SHAPE_WORDS | _SIZE_NOUNS | SIZE_NAMES and after in _AFTER_CALL_SIGN
            and radio)


_RADIO_TALK = re.compile(r"\b(?:roger|wilco|copy|copied|base|tower|control|this is|read ?back|say again|calling|"
                         r"over and out|come in|skypilot|affirm|negative,)\b")
