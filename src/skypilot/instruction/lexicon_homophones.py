"""Stage 3b: homophones a speech recogniser writes for the words of the grid, read back where the
grid expects them.

Dictated text ("voice to text") spells a number word as the common word that sounds the same:
"two" as "to" / "too", "four" as "for" / "fore", "eight" as "ate", "one" as "won"; "right" as
"write" / "rite"; "rows" as "rose". The common word is read as the grid's word only in a slot where
the grid wants that word and the common word cannot stand, never elsewhere ("go to row 5", "search
row 3 for the dog", "row 4 too" keep their words):

* a number homophone right after a singular line / cell / axis word ("row for", "quadrant too",
  "cell for comma seven", "y too to y six"), unless a determiner or a position word makes that word
  a noun of its own ("the row for the pipes", "the top row to the bottom row"); "to" there only
  before a range word or a clause end ("rows to through five"); after a plural line word only
  before a range word or a number ("columns ate to ten");
* a number homophone between a position word and a plural line word ("the last too columns");
* a number homophone on either side of "by" / "comma" whose other side is a number ("the for by
  for block", "for comma eight");
* "write" / "rite" after top / bottom / upper / lower / far or before a side word ("the top write
  quarter", "the write hand column");
* "rose" before a number ("rose 15 to 19").

Two look-alikes of the grid's words are read as the thing they name where no grid word fits: "tow"
(the typo table's "two") outside a number slot ("the tow rope", "the glider tow path"), and "quad"
with no quadrant's name beside it ("the quad bike", "the farmer's quad is parked on row 2"; "the NE
quad", "quad 2", "top left quad" stay quadrants).

:func:`fold_homophones` returns the tokens with the homophones replaced and a note for each.
"""

from __future__ import annotations

from skypilot.instruction.lexicon import _NUM_WORDS
from skypilot.instruction.lexicon_marks import CLAUSE_ENDS
from skypilot.instruction.tokens import Token

_NUMBERS = {"to": "two", "too": "two", "for": "four", "fore": "four", "ate": "eight", "won": "one"}
_SINGULAR = {"row", "column", "col", "quadrant", "cell", "square", "x", "y"}
_PLURAL = {"rows", "columns", "cols", "cells", "squares", "quadrants"}
_NOUN_MAKERS = {"the", "a", "an", "that", "this", "each", "every", "any", "which", "what", "one", "same", "next",
                "top", "bottom", "first", "last", "middle", "centre", "center", "north", "south", "east", "west",
                "northern", "southern", "eastern", "western", "upper", "lower", "outer", "inner", "far", "whole",
                "entire", "other", "another", "your", "our", "my", "their", "his", "her", "its"}
_POSITION = {"the", "last", "first", "top", "bottom", "outer", "outermost", "inner", "next", "other", "those",
             "these", "far", "lowest", "highest", "northern", "southern", "eastern", "western", "north", "south",
             "east", "west", "left", "right", "end"}
_RANGE = {"to", "through", "thru", "until", "till", "and", "-", "or", "by", "comma", ","}
_ENDS = CLAUSE_ENDS
_SIDE_BEFORE = {"top", "bottom", "upper", "lower", "far"}
_SIDE_AFTER = {"hand", "side", "half", "quarter", "corner", "edge", "column", "columns", "quadrant", "part",
               "end", "bit"}


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


def _numeric(w: str) -> bool:
    return w.isdigit() or w in _NUM_WORDS or w in _NUMBERS


def _number_slot(toks: list[Token], i: int) -> bool:
    """The homophone at ``i`` stands where the grid wants a number (see the module)."""
    t, prev, nxt = toks[i].text, _word(toks, i - 1), _word(toks, i + 1)
    if prev in _SINGULAR and _word(toks, i - 2) not in _NOUN_MAKERS:
        return t != "to" or nxt in _RANGE or nxt in _ENDS
    if prev in _PLURAL and _word(toks, i - 2) not in _NOUN_MAKERS:
        return nxt in ("through", "thru", "until", "till", "-") or t != "to" and (nxt in _RANGE - {","} or _numeric(nxt))
    if nxt in _PLURAL and prev in _POSITION and not _numeric(_word(toks, i + 2)):
        return True
    if nxt in ("by", "comma") and _numeric(_word(toks, i + 2)):
        return True
    return prev in ("by", "comma") and (_numeric(_word(toks, i - 2)) or _word(toks, i - 2) in ("cell", "square"))


_QUAD_NAMES = {"1", "2", "3", "4", "i", "ii", "iii", "iv", "one", "two", "three", "four", "first", "second", "third",
               "fourth", "ne", "nw", "se", "sw", "northeast", "northwest", "southeast", "southwest", "north", "south",
               "east", "west", "northern", "southern", "eastern", "western", "top", "bottom", "upper", "lower", "left",
               "right", "-", "north-east", "north-west", "south-east", "south-west", "each", "every", "other", "that",
               "this", "which", "same"}


def _look_alike(clean: str, toks: list[Token], i: int) -> str | None:
    """The word a look-alike of a grid word stands for at ``i`` (see the module), or None."""
    t = toks[i]
    if t.text == "two" and clean[t.start:t.end].lower() == "tow" and not _number_slot(toks, i) and (
            not _numeric(_word(toks, i - 1)) and _word(toks, i + 1) not in _PLURAL | {"by", "x"}):
        return "tow"  # "keep clear of the tow rope"
    near = {_word(toks, k) for k in (i - 2, i - 1, i + 1, i + 2)}
    if t.text == "quad" and not near & _QUAD_NAMES:
        return "quadbike"  # a vehicle: "the quad bike rolled", "your quad"
    return None


def fold_homophones(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """Tokens with the grid's homophones replaced (see the module), and a note per replacement."""
    out: list[Token] = []
    notes: list[str] = []
    for i, t in enumerate(toks):
        new = None
        if t.text in _NUMBERS and _number_slot(toks, i):
            new = _NUMBERS[t.text]
        elif t.text in ("write", "rite") and (_word(toks, i - 1) in _SIDE_BEFORE or _word(toks, i + 1) in _SIDE_AFTER):
            new = "right"
        elif t.text == "rose" and _numeric(_word(toks, i + 1)) and _word(toks, i + 1) not in _NUMBERS:
            new = "rows"
        alike = _look_alike(clean, toks, i) if new is None else None
        if alike is not None:
            out.append(Token(alike, t.start, t.end))  # its own word again, unread (no note: nothing was changed)
            continue
        if new is None:
            out.append(t)
            continue
        notes.append(f"read '{clean[t.start:t.end]}' as '{new}' (a word said aloud)")
        out.append(Token(new, t.start, t.end))
    return out, notes


__all__ = ["fold_homophones"]
