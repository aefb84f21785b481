"""What a pronoun after a prohibition stands for, as the safety guard reads it.

"do not search row 5 and row 6, and never enter them", "Skip column 2 and column 4 and keep away
from it": a pronoun ("it", "them", "there", "both") that a prohibition takes, with no place of its
own, stands for the nearest list of places said before it in the same sentence: the whole
coordinated list, never only its last item (a singular "it" after "A and B" may mean either, so
both are demanded, and a reading that avoids one of them is refused). Only plain places count (no
word beside them cuts or qualifies them), as everywhere in the guard.
"""

from __future__ import annotations

from skypilot.instruction.safety_places import Run, Tok, runs

# a pronoun that stands for places said before ("never enter it", "keep off them", "never go there")
REFERRING = {"it", "them", "there", "both", "they", "those", "these", "that"}


def refers_back(rest: list[Tok]) -> bool:
    """Whether the words after a cue name their place by a pronoun."""
    return any(t.text in REFERRING for t in rest)


# words that may stand between a list and the pronoun without naming anything the pronoun could mean
# (words of asking and of manner; a noun, number or article there may be the pronoun's thing)
_BETWEEN = {"and", "or", "but", "then", "please", "carefully", "thoroughly", "quickly", "slowly", "fast", "first",
            "too", "also", "both", "now", "today", "again", "either", "each", "well", "properly", "fully", "just",
            "simply", "in", "fact", "rather", "so", "you", "must", "should", "need", "to", "always", "really",
            "definitely", "absolutely", "strictly", "kindly", "make", "sure", "ensure", "remember", "ok", "okay",
            "totally", "completely", "all", "at", "times", "still", "will", "can", "could", "may", "i", "we",
            "would", "like", "want", "be", "careful", "better", "best", "thanks", "though", "however", "yes"}


_JOINED = {",", "and", "or", "&", "plus", "the", "also", "as", "well"}


def nearest_list(said: list[Tok], width: int, height: int) -> list[tuple[Run, bool]]:
    """The last run of places in ``said`` (the words before the pronoun's clause, nearest last),
    every place of it, if it is plain and nothing that could be the pronoun's thing is said after
    it ("cell 2,2 is an open well, keep out of it": the well); else nothing (cannot tell)."""
    found = runs(said, width, height)
    if not found or not found[-1][1]:
        return []
    if any(t.kind != "punct" and t.text not in _BETWEEN for t in said[found[-1][0].end:]):
        return []
    n = len(found) - 1
    while n and found[n - 1][1] and all(t.text in _JOINED for t in said[found[n - 1][0].end:found[n][0].start]):
        n -= 1  # "the top row and the bottom row": runs the guard reads apart, one list
    return found[n:]


__all__ = ["REFERRING", "nearest_list", "refers_back"]
