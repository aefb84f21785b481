"""What a pronoun after a prohibition stands for, as the safety guard reads it.

"do not search row 5 and row 6, and never enter them", "Skip column 2 and column 4 and keep away
from it": a pronoun ("it", "them", "there", "both") that a prohibition takes, with no place of its
own, stands for the nearest list of places said before it in the same sentence: the whole
coordinated list, never only its last item (a singular "it" after "A and B" may mean either, so
both are demanded, and a reading that avoids one of them is refused). Only plain places count (no
word beside them cuts or qualifies them), as everywhere in the guard. Also here: when the words
after a cue name no place of their own (:func:`bare`), and a pronoun as the subject of a
nominal cue ("it is off limits").
"""

from __future__ import annotations

from skypilot.instruction.safety_places import Run, runs
from skypilot.instruction.safety_text import Tok
from skypilot.instruction.safety_words import AXIS, COPULA_FILL, PARTICLE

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


PRONOUN = {"it", "them", "there", "that", "those", "this", "these", "both", "it's", "that's", "they're", "they", "each", "either", "its", "their", "area", "zone", "spot", "place", "whole",
           "entire", "one", "ones", "bit", "part", "lot", "all", "same", "row", "column", "cell", "quadrant",
           "rows", "columns", "cells", "quadrants", "square", "squares", "line", "strip", "way", "path"}
BARE_FILL = PARTICLE | {"of", "from", "the", "well", "please", "drone", "bird", "right", "totally", "completely",
                        "entirely", "at", "all", "times", "away", "altogether", "for", "now", "today", "least",
                        "buffer", "margin", "a", "wide", "berth", "plenty", "room", "space", "lots", "good",
                        "safe", "distance", "your", "pls", "clear", "ever", "thanks", "thank", "you", "near"}


def names_place(toks: list[Tok]) -> bool:
    """A cell or a line / quadrant word among the tokens."""
    return any(t.kind == "cell" or t.text in AXIS for t in toks)


def pronoun_subject(before_cue: list[Tok]) -> bool:
    """"it is off limits", "that row is a no go": the subject stands for a place said before."""
    lead = [t.text for t in before_cue if t.text not in COPULA_FILL]
    return bool(lead) and all(w in PRONOUN for w in lead[-2:]) and not names_place(before_cue)


def bare(after_cue: list[Tok]) -> bool:
    """Only pronouns and filler after a cue: it names no place of its own ("keep off it", "stay away")."""
    rest = [t.text for t in after_cue if t.text not in BARE_FILL and t.kind not in ("punct", "num")]
    k = next((n for n, w in enumerate(rest) if w in _NEXT_CLAUSE and n and rest[n - 1] in PRONOUN), len(rest))
    return all(w in PRONOUN for w in rest[:k])  # "never go near them rest normal": dictated, two clauses


_NEXT_CLAUSE = {"rest", "remainder", "everything", "elsewhere", "otherwise"}


def said_axis(rest: list[Tok]) -> str | None:
    axes = {AXIS[t.text] for t in rest if t.text in AXIS} | {"cell" for t in rest if t.text in ("cell", "cells")}
    return axes.pop() if len(axes) == 1 else None


__all__ = ["BARE_FILL", "PRONOUN", "REFERRING", "bare", "names_place", "nearest_list", "pronoun_subject",
           "refers_back", "said_axis"]
