""""only" of a place or of a manner: "Only the north half, and quickly" flies the north half alone (the
rest is skipped), "the SE quadrant gets a fast pass only" / "column 9 only needs a brief pass" say how
the place is flown and nothing of the rest.

The parser made a search ("only the top row, carefully") exclusive on any "only" in its phrase, a quick
pass never: "Only the top row, and fast" flew the whole field. An "only" is of the place where it stands
right before the phrase's place ("only row 3", "just the west half", "fly over only quadrant II") or right
after it with the phrase's clause ending there ("quadrant IV only, and make it a fast pass"); "only"
after a manner word ("quick pass only"), or before a verb ("only needs"), stays the manner's."""

from __future__ import annotations

from skypilot.instruction.lexicon import It
from skypilot.instruction.phrase_group import _Phrase
from skypilot.instruction.tokens import Token

_ENDS = {",", ".", ";", "!", "?", ":", "-"}


def only_of_place(p: _Phrase, toks: list[Token]) -> bool:
    """The last "only" / "just" of ``p`` is said of its place (module docstring)."""
    start, end = p.only_at
    if start < 0:
        return False
    regions = [it for it in p.items if it.kind is It.REGION]
    if any(it.start == end for it in regions):
        return True  # "only the top row", "just columns 0 to 2", "fly over only quadrant II"
    return any(it.end == start for it in regions) and (end >= len(toks) or toks[end].text in _ENDS)  # "quadrant IV only, ..."
