"""A skip word said of the thing searched for is no skip (stage 5, lexing): "search row 3 for dropped tools",
"check column 2 carefully for a dropped wallet", "looking for anything dropped", "debris dropped from the
plane".

"dropped", "skipped", "removed" read "leave it out" (a skip cue) wherever they stood, so a search for a
dropped thing skipped the very place to search ("Search row 3 for dropped tools." was "skip row 3"), or
was refused as both a skip and a search. Said as the thing's adjective (after "for" or a determiner, a
noun next), after "anything" / "something", after a noun with "from" / "by" / "off" next, or after a
noun and "was" / "were" ("where the ring was dropped"), it is a word of the thing, left unread. Said of a place ("row 3 can be dropped", "drop row 3", "row 3 dropped")
it is read as before."""

from __future__ import annotations

from skypilot.instruction.lexicon import _REGION_WORDS, VOCABULARY, It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_PARTICIPLES = {"dropped", "skipped", "removed"}
_BEFORE_THING = {"for", "a", "an", "any", "some", "the", "of", "its", "their", "his", "her", "our", "my", "your"}
_INDEFINITE = {"anything", "something", "everything", "stuff", "items", "things", "objects"}
_SOURCE = {"from", "by", "off", "overboard", "out"}
_PASSIVE = {"was", "were", "got", "been"}  # "where the ring was dropped": a thing fell (never a place: "row 3 was dropped")


def sought_thing(toks: list[Token], i: int, items: list[Item]) -> int:
    """At a skip participle said of a thing (module docstring): an UNKNOWN item appended, the index after it;
    else 0."""
    if toks[i].text not in _PARTICIPLES or i == 0:
        return 0
    before = toks[i - 1].text
    after = toks[i + 1].text if i + 1 < len(toks) else ""
    noun_next = toks[i + 1].is_word and after not in VOCABULARY and after not in _REGION_WORDS if after else False
    fell = before in _PASSIVE and bool(items) and items[-1].kind is It.UNKNOWN and items[-1].end == i - 1
    of_thing = (before in _BEFORE_THING and noun_next) or before in _INDEFINITE or fell or (
        items and items[-1].kind is It.UNKNOWN and items[-1].end == i and after in _SOURCE)
    if not of_thing:
        return 0
    items.append(Item(It.UNKNOWN, toks[i].text, i, i + 1))
    return i + 1
