"""A place left alone for a reason is avoided: "leave row 3 alone because of the hornets", "leave column 2
alone, there is a gas leak".

"Leave X alone" reads as skip, and a skipped cell is one the planner may still fly over on its way. With no
reason said, a skip is what the operator asked for (nothing to search there). With a reason said, the reason
is nearly always a hazard (wasps, a gas leak, a blasting quarry, live fences), and the reader cannot tell a
hazard it does not know from a harmless reason by its words; so the place is avoided (never flown over),
unless the reason says the place was done ("leave row 3 alone, we searched it already"), the one harmless
reason the operators of every set give. Avoiding a place meant to be skipped costs a detour; flying over a
hazard meant to be avoided costs the aircraft. Found by S1 in session 20 (a half "left alone entirely"
because of a hazard, refused by the rules and read by the model with the kinds swapped); R2, session 21.
"""

from __future__ import annotations

from dataclasses import replace

from skypilot.instruction.reading_state import _Reading
from skypilot.mission import Directive, DirectiveKind

# a reason said in the sentence: one word, or two in a row
_REASON_WORDS = {"because", "cause", "cos", "coz", "due", "owing", "since", "there's", "theres", "hazard",
                 "hazardous", "dangerous", "danger", "unsafe"}
_REASON_PAIRS = {("there", "is"), ("there", "are"), ("there", "be"), ("it", "has"), ("it's", "got"),
                 ("full", "of"), ("as", "there"), ("as", "the"), ("as", "it"), ("as", "they"), ("fear", "of"),
                 ("account", "of"), ("they", "have"), ("it", "contains")}
# a reason that says the place needs no search: the skip stands ("we searched it already")
_DONE_WORDS = {"already", "searched", "checked", "done", "covered", "scanned", "swept", "surveyed", "did",
               "finished", "inspected", "cleared", "empty", "yesterday", "earlier", "nothing"}
_ENDS = {".", "!", "?", ";"}


def _sentence_around(r: _Reading, source: str) -> list[str] | None:
    """The lower-cased words of the sentence that ``source`` (a directive's words) stands in, or None."""
    at = r.clean.find(source) if source else -1
    if at < 0:
        return None
    start = max((i + 1 for i, t in enumerate(r.toks) if t.text in _ENDS and t.end <= at), default=0)
    end = next((i for i, t in enumerate(r.toks) if t.text in _ENDS and t.start >= at + len(source)), len(r.toks))
    return [t.text.lower() for t in r.toks[start:end]]


def _reason(words: list[str]) -> bool:
    pairs = set(zip(words, words[1:], strict=False))
    return bool(_REASON_WORDS & set(words) or _REASON_PAIRS & pairs) and not _DONE_WORDS & set(words)


def avoid_spared_hazards(r: _Reading, resolved: list[Directive]) -> None:
    """Each skip in ``resolved`` said with "alone" and a reason in its sentence is made an avoid (in place)."""
    for i, d in enumerate(resolved):
        if d.kind is not DirectiveKind.SKIP or "alone" not in d.source.lower().split():
            continue
        words = _sentence_around(r, d.source)
        if words is not None and _reason(words):
            resolved[i] = replace(d, kind=DirectiveKind.AVOID)
            r.notes.append(f"'{d.source}': left alone for a reason, read as avoid (never flown over)")
