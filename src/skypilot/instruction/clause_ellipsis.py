"""Stage 5 (part): actions said without a verb of their own, or in a sentence of their own.

* A negation alone after a place, as the rest of its clause ("column 9 no.", "Row 3: never.",
  "quadrant II, absolutely not") or as a sentence of its own after a sentence that names a place
  ("... the 4 by 4 block in the north-east corner. Absolutely not.", "Not there."), forbids the
  place: read as avoid (the one reading that never flies where a "no" may forbid).
* An action alone in a sentence ("Skip.", "Quick pass.", "Search carefully.") after a sentence
  whose only phrase names a place with no action ("The three eastern columns are sea. Skip.") is
  the action of that place. Only when that sentence names exactly one such phrase (a phrase may
  list places: "rows 2 and 4"); else nothing changes (refused or read as before).
* Dictation without punctuation, "rows 0 to 4 search carefully rows 5 to 9 fly fast": where a
  place with no action is followed, in the same sentence, by a phrase with actions both before and
  after its own place (and no negation or connective), the actions before that place are the
  first place's: each place takes the actions said right after it (in a sentence said place first,
  with no pause, negation or unread word, along a run of any number of places).
"""

from __future__ import annotations

from collections import Counter

from skypilot.instruction.lexicon import Cat, It
from skypilot.instruction.phrase_group import _Phrase

_BARE = {It.REGION, It.NEG, It.CONN, It.PRONOUN, It.ASIDE}


def read_bare_negation(p: _Phrase, last: _Phrase | None) -> None:
    """``p`` with a negation alone after its place, or alone after ``last``, a place with no action
    in its sentence or the one before, read as an avoid cue (see the module)."""
    if p.role != "task" or p.cues or not p.neg_pending or p.excepts or p.marker is not None or p.has_unknown:
        return
    if not p.regions and (last is None or last.role != "task" or not last.regions or last.cues or last.neg_pending
                          or p.sentence - last.sentence not in (0, 1)):
        return  # "NO. Not quadrant 1. Avoid it.": a no with no place said before it is read as before
    kinds = [x.kind for x in p.items if x.kind is not It.CONN]
    if not kinds or kinds[-1] is not It.NEG or any(k not in _BARE for k in kinds):
        return
    if It.REGION in kinds and kinds.index(It.REGION) > kinds.index(It.NEG):
        return  # "not row 3, ...": a negation before its place is read as before
    p.cues = [(Cat.AVOID, False, True)]
    p.neg_pending = False


def phrases_per_sentence(phrases: list[_Phrase]) -> Counter[int]:
    return Counter(q.sentence for q in phrases)


def elliptic_action(last: _Phrase, p: _Phrase, per_sentence: Counter[int]) -> bool:
    """``p`` is an action alone in its sentence and ``last`` the only phrase of the sentence before,
    a place with no action: ``p``'s action is ``last``'s."""
    return (p.role == last.role == "task" and bool(p.cues) and not p.regions and not p.pronoun and not p.excepts
            and not p.neg_pending and not p.has_unknown and p.marker is None and bool(last.regions)
            and not last.cues and last.sentence == p.sentence - 1
            and per_sentence[p.sentence] == 1 and per_sentence[last.sentence] == 1)


def region_first(phrases: list[_Phrase]) -> set[int]:
    """The sentences said place first, then its actions, with no pause, negation or unread word ("rows 0 to 2 skip
    rows 3 to 5 search carefully rest normal"): the first phrase opens with a place, the last ends with an action."""
    out: set[int] = set()
    for n in {q.sentence for q in phrases}:
        said = [x for q in phrases if q.sentence == n for x in q.items if x.kind is not It.SEP]
        if (len(said) >= 4 and said[0].kind is It.REGION and said[-1].kind is It.CUE
                and not any(x.kind in (It.NEG, It.CONN, It.UNKNOWN, It.EXCEPT) for x in said)):
            out.add(n)
    return out


def split_dictation(last: _Phrase, p: _Phrase, dictated: set[int] | None = None) -> None:
    """Move the actions ``p`` says before its place onto ``last`` (see the module) where they belong; in a
    sentence said place first (``dictated``) also when ``p`` has no action after its own place (a run of
    three or more places: the next phrase's first actions are then ``p``'s, moved in the next step)."""
    if (last.role != "task" or p.role != "task" or not last.regions or last.cues or last.neg_pending or last.excepts
            or last.sentence != p.sentence or not p.regions or p.excepts or p.marker is not None):
        return
    kinds = {x.kind for x in p.items}
    cues = [x for x in p.items if x.kind is It.CUE]
    if It.NEG in kinds or It.CONN in kinds or It.UNKNOWN in kinds or len(cues) != len(p.cues):
        return
    places = [x.start for x in p.items if x.kind is It.REGION]
    if not places:
        return  # a place that a pronoun stands for
    before = [x for x in cues if x.start < min(places)]
    if not before or not (any(x.start > max(places) for x in cues) or p.sentence in (dictated or set())):
        return
    moved = [(Cat(x.value), False, x.verb) for x in before]
    if any(c not in p.cues for c in moved):
        return
    for c in moved:
        p.cues.remove(c)
    last.cues = moved
    last.items = last.items + before
    p.items = [x for x in p.items if x not in before]


__all__ = ["elliptic_action", "phrases_per_sentence", "read_bare_negation", "region_first", "split_dictation"]
