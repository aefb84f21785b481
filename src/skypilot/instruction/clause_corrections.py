"""A place the operator corrects as they speak: "Skip columns 2 to 4 - wait, I mean 2 to 5", "Focus on quadrant 1
- no, scratch that - quadrant 4", "Skip column 6... sorry, my mistake, I meant row 6".

A correction is a pause, one or more correction words ("sorry", "I mean(t)", "scratch that", "correction", "wait",
"hang on", "my mistake", "make that", "or rather"; a bare "no", "actually", "oh" or "hmm" only beside one of them: "row 3 no, rest normal" is a
prohibition, "Actually, skip row 2 as well" adds a task), then a place read whole to its clause's end, or numbers alone that take the line word of the place
before ("columns 2 to 4 - wait, I mean 2 to 5"). The place said right before the pause is replaced by the new one,
and the correction's words are read past (a note says so). Where no place stands right before the pause, or the new
place does not read whole, nothing changes (the reader reads or refuses it as before).

Session 20 (R1), the same class said more ways: more correction words ("on second thought", "that should be",
"oops, typo", "wait, it's ..."); a strong one with no pause before it ("search column 2 no sorry column 7
carefully"); a manner word after the new place ("..., I mean column 7 carefully"); and a correction that says its
verb again ("Skip quadrant 1... correction, skip quadrant 2"): the whole clause before the pause, verb and place, is
replaced by the new one (it was read as a second task beside the first). A correction that starts with a negation
or an "also" is no correction of a place."""

from __future__ import annotations

import re
from dataclasses import replace

from skypilot.instruction.errors import InstructionError
from skypilot.instruction.lexicon import VOCABULARY
from skypilot.instruction.lexicon_marks import PAUSES
from skypilot.instruction.phrase_names import _one_place
from skypilot.instruction.safety_guard import PROHIBITION
from skypilot.instruction.tokens import Token

_STRONG = ("no sorry", "sorry", "i mean", "i meant", "i mean to say", "scratch that", "correction", "no wait",
           "my mistake", "my bad", "oops", "whoops", "on second thought", "on second thoughts", "i should have said")
_MARKS = [tuple(p.split()) for p in (
    *_STRONG, "wait", "hang on", "no hang on", "make that", "make it", "or rather", "rather", "actually no",
    "second thoughts", "that should be", "it should be", "should be", "i said", "change that to", "typo")]
_STRONG_MARKS = [tuple(p.split()) for p in _STRONG]  # a correction even with no pause before it
_LINES = {"row", "rows", "column", "columns", "col", "cols", "x", "y"}
# said around a correction word, none alone: "no", "oh", "wait, it's (6,1)"
_OPENERS = {"no", "actually", "oh", "um", "uh", "er", "hmm", "sorry", "it's", "its", "it", "is", "that's", "please"}
# "too", "also", "as well" after the new place add it: never a manner word here ("avoid row 5 no sorry row 6 too")
_MANNER_AFTER = {"carefully", "quickly", "fast", "slowly", "thoroughly", "instead", "please", "then", "again"}
_JOINS = {"and", "or", "then", "&", "plus", "but"}  # a place's own verb starts after one of these
# an avoid said in the corrected words (the guard's own PROHIBITION, plain "avoid", negations): it must stay one
_FORBIDS = re.compile(PROHIBITION.pattern + r"|\bavoid\w*|\bnot\b|n't\b|\bno\b|\bnor\b", re.IGNORECASE)
_NOT_A_FIX = {"not", "no", "don't", "dont", "never", "nor", "also", "and", "too", "plus", "without", "except"}


def fold_corrections(clean: str, toks: list[Token], width: int, height: int) -> tuple[list[Token], list[str]]:
    """``toks`` with each corrected place replaced by its correction."""
    notes: list[str] = []
    i = 0
    while i < len(toks):
        found = _correction(toks, i, width, height)
        if found is None:
            i += 1
            continue
        (start, stop), new, end = found
        said = clean[toks[start].start:toks[end - 1].end]
        notes.append(f"'{said}' read as a correction: '{' '.join(t.text for t in new)}'")
        toks = toks[:start] + new + toks[stop:i] + toks[end:]  # the manner said of the old place stays
        i = start + len(new) + i - stop
    return toks, notes


def _correction(toks: list[Token], i: int, width: int, height: int) -> tuple[tuple[int, int], list[Token], int] | None:
    """At a pause ``i`` after a place (and its manner words), or at a strong correction word right after it: (the
    span replaced, the new tokens, the end of the correction)."""
    if toks[i].text not in PAUSES and not _mark_len(toks, i, _STRONG_MARKS):
        return None
    old = _place_before(toks, i, width, height)
    if old is None:
        return None
    k, marked = i + (toks[i].text in PAUSES), False
    while k < len(toks):
        m = _mark_len(toks, k, _MARKS)
        if m:
            k, marked = k + m, True
        elif toks[k].text in PAUSES or toks[k].text in _OPENERS:
            k += 1
        else:
            break
    if not marked or k >= len(toks):
        return None
    end = _one_place(toks, k, width, height)
    new = list(toks[k:end]) if end is not None else None
    if end is None and toks[k].is_num:
        end = _numbers_end(toks, k)
        lead = [t for t in toks[old[0]:old[1]] if t.text in _LINES][:1]
        if lead:
            new = [replace(lead[0], start=toks[k].start, end=toks[k].start), *toks[k:end]]
            if _one_place(new, 0, width, height) != len(new):
                return None
    if end is None:
        return _clause_said_again(toks, old, i, k, width, height)
    if new is None or not _ends_clause(toks, end):
        return None
    return old, new, end


def _mark_len(toks: list[Token], k: int, marks: list[tuple[str, ...]]) -> int:
    """How many tokens the longest correction word of ``marks`` at ``k`` takes (0: none)."""
    return next((len(p) for p in sorted(marks, key=len, reverse=True)
                 if tuple(t.text for t in toks[k:k + len(p)]) == p), 0)


def _ends_clause(toks: list[Token], end: int) -> bool:
    """The new place ends its clause, a manner word or two after it at most ("column 7 carefully")."""
    while end < len(toks) and toks[end].text in _MANNER_AFTER:
        end += 1
    return end >= len(toks) or toks[end].text in PAUSES


def _clause_said_again(toks: list[Token], old: tuple[int, int], i: int, k: int, width: int,
                       height: int) -> tuple[tuple[int, int], list[Token], int] | None:
    """"Skip quadrant 1... correction, skip quadrant 2": the correction says a verb and a place; the corrected
    place's own clause, its verb and place, is replaced by it. Its verb words are known words, no negation or
    "also" (that is a task of its own), three at most. Refused where what the operator still forbids cannot be
    told: the replaced words hold another place, or an avoid would become a task."""
    p = next((p for p in range(k + 1, min(k + 4, len(toks))) if _one_place(toks, p, width, height) is not None), None)
    if p is None or any(not toks[q].is_word or toks[q].text not in VOCABULARY or toks[q].text in _NOT_A_FIX
                        for q in range(k, p)):
        return None
    end = _one_place(toks, p, width, height)
    if end is None or not _ends_clause(toks, end):
        return None
    start = _own_clause_start(toks, old, width, height)
    if not _forbids(toks[start:i]) or _forbids(toks[k:end]):
        return (start, i), list(toks[k:end]), end
    raise InstructionError(f"'{_said(toks, k, end)}' corrects the prohibition '{_said(toks, start, i)}' with a task; what stays "
                           "forbidden cannot be told: say the instruction again without the correction")


def _own_clause_start(toks: list[Token], old: tuple[int, int], width: int, height: int) -> int:
    """Where the corrected place's own clause starts: back from the place to its verb, stopping at a pause or a
    joining word ("Never fly over row 2 and keep off row 5": "keep off row 5"). A verb shared with another place
    ("Avoid row 5 and row 4"), or another place before it in the clause, is refused: replacing the clause would
    drop that place, keeping it would read a correction of one place as a second task."""
    start = old[0]
    while start > 0 and toks[start - 1].text not in PAUSES and toks[start - 1].text not in _JOINS:
        start -= 1
    clause = start
    while clause > 0 and toks[clause - 1].text not in PAUSES:
        clause -= 1
    words = range(start, old[0])
    if start == clause and not any(_one_place(toks, q, width, height) or toks[q].is_num for q in words):
        return start  # the clause is the place and its verb alone ("Skip row 3")
    if start > clause and words and not any(_one_place(toks, q, width, height) or toks[q].is_num for q in words):
        return start  # its own verb after a joining word
    raise InstructionError(f"'{_said(toks, clause, old[1])}' is corrected, but its words hold another place: "
                           "which one is corrected cannot be told; say the instruction again without the correction")


def _forbids(span: list[Token]) -> bool:
    return bool(_FORBIDS.search(" ".join(t.text for t in span)))


def _said(toks: list[Token], a: int, b: int) -> str:
    return " ".join(t.text for t in toks[a:b])


def _place_before(toks: list[Token], i: int, width: int, height: int) -> tuple[int, int] | None:
    """The span of the place that ends at the pause ``i``, or up to two words before it ("rows 10 to 12
    carefully, sorry, ..."), or None."""
    for stop in range(i, max(0, i - 3), -1):
        if stop < i and not toks[stop].is_word:
            return None
        for k in range(max(0, stop - 8), stop):
            if _one_place(toks, k, width, height) == stop:
                return k, stop
    return None


def _numbers_end(toks: list[Token], k: int) -> int:
    e = k + 1
    while e + 1 < len(toks) and toks[e].text in ("to", "-", "and", "through") and toks[e + 1].is_num:
        e += 2
    return e
