"""A place wished done is a task (stage 5, lexing): "we need rows 1 to 3 done", "I want column 4 done
carefully", "just get the north-west quadrant done today", "we'd like quadrant II done properly".

"done" after a place reads "already done" (a skip: "rows 1 to 3 done, the rest to go"). After a wish for
the place ("need", "want", "like", "get" before it in the clause) it is what the operator asks for, a
search; read as a skip it flew nothing of what was asked (and "done carefully" was a contradiction). A
report stays a skip: "done" right after a word of the perfect or the passive ("are done", "have done",
"was done", "already done"), a negated wish ("we don't need column 4 done": the lexicon's "don't need"),
and a wish whose object is a report ("we need to know row 2 was done")."""

from __future__ import annotations

from skypilot.instruction.lexicon import Cat, It
from skypilot.instruction.regions import Item
from skypilot.instruction.tokens import Token

_WISHES = {"need", "needs", "want", "wants", "like", "get", "gotta"}
_REPORTED = {"is", "are", "was", "were", "be", "been", "being", "have", "has", "had", "'ve", "already", "all", "it's",
             "that's", "they're", "we've", "i've", "got"}
_STOPS = {".", ";", "!", "?", "\n", ":", ",", "not", "don't", "doesn't", "didn't", "no", "never", "know", "if",
          "whether", "that"}
_REACH = 8  # words back from "done" to its wish: "we only need the veg patch along the east side done"


def wished_done(toks: list[Token], i: int, items: list[Item]) -> int:
    """At a "done" wished for (module docstring): a search cue appended, the index after it; else 0."""
    if toks[i].text != "done" or i == 0 or toks[i - 1].text in _REPORTED:
        return 0
    for k in range(i - 1, max(-1, i - 1 - _REACH), -1):
        w = toks[k].text
        if w in _STOPS:
            return 0  # a clause boundary or a negated / reported wish before any wish: read as before
        if w in _WISHES and k < i - 1:
            if w == "like" and (k == 0 or toks[k - 1].text not in ("'d", "would", "i'd", "we'd", "should")):
                return 0  # "like" as a likeness ("a field like row 3 done"): only "would like" wishes
            items.append(Item(It.CUE, Cat.SEARCH, i, i + 1, verb=True))
            return i + 1
    return 0
