"""How far a line runs, said of it: "Column 3 runs the whole length of the field", "Row 2, the full width
of the field, is a hedge", "x from 10 to 11, the full length of the field": a line already spans the
field, so the words add nothing to the place.

Read before, "the field" in them was the whole field: beside a prohibition every cell was avoided (the
reading refused: "nothing can be flown"), beside a task the whole field flown. The span ("the / its"
+ "full / whole / entire" + "length / width / breadth / extent / span" + "of the field / site / map /
grid") after a place in its sentence is read past as one unread item; "avoid the whole field", "fly the
full length of the field quickly" (no place before it), "the whole length" with no field after it, are
read as before.

A span followed by a side ("Column 3, and the whole extent of the field east of it, is a no-fly zone") is
no aside: it is a second list item, "the field east of it", and is read on from the field word as that.
Read as an aside, its unread item split column 3 from the cue and only columns 4-11 were avoided
(session 19, S1; V1's F3)."""

from __future__ import annotations

from skypilot.instruction.lexicon import It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_WHOLE = {"full", "whole", "entire"}
_EXTENT = {"length", "width", "breadth", "extent", "span", "height", "way"}
_FIELD = {"field", "site", "map", "grid", "area", "paddock", "plot"}
_SIDES = {"east", "west", "north", "south", "left", "right", "above", "below", "beyond", "past", "up", "down",
          "northeast", "northwest", "southeast", "southwest", "eastward", "westward", "northward", "southward"}


def _word(toks: list[Token], k: int) -> str:
    return toks[k].text if 0 <= k < len(toks) else ""


def _place_before(items: list[Item]) -> bool:
    """A place was said before in this sentence: the span is said of it ("fly the full length of the
    field quickly", with none, is the whole field as before)."""
    for it in reversed(items):
        if it.kind is It.SEP:
            return False
        if it.kind is It.REGION:
            return True
    return False


def extent_of_field(toks: list[Token], i: int, items: list[Item]) -> int:
    """Where to go on after a span of the field at ``i`` (module docstring), its item appended; or 0."""
    k = i + (_word(toks, i) in ("the", "its", "their"))
    if _word(toks, k) not in _WHOLE or _word(toks, k + 1) not in _EXTENT or _word(toks, k + 2) not in ("of", "across"):
        return 0
    f = k + 3 + (_word(toks, k + 3) in ("the", "this", "our", "that"))
    if _word(toks, f) not in _FIELD or not _place_before(items):
        return 0
    if _word(toks, f + 1) in _SIDES:
        return f  # "Column 3, and the whole extent of the field east of it": read on as "the field east of it"
    items.append(Item(It.UNKNOWN, " ".join(t.text for t in toks[i:f + 1]), i, f + 1))
    return f + 1


def is_span(text: str) -> bool:
    """Whether an unread item's text is such a span ("the full width of the field"): said of the place
    before it, no thing of its own (:mod:`skypilot.instruction.reading_unlocated` asks where a thing is)."""
    words = text.split()
    k = int(bool(words) and words[0] in ("the", "its", "their"))
    return len(words) > k + 2 and words[k] in _WHOLE and words[k + 1] in _EXTENT and words[-1] in _FIELD
