"""A place the operator corrects as they speak: "Skip columns 2 to 4 - wait, I mean 2 to 5", "Focus on quadrant 1
- no, scratch that - quadrant 4", "Skip column 6... sorry, my mistake, I meant row 6".

A correction is a pause, one or more correction words ("sorry", "I mean(t)", "scratch that", "correction", "wait",
"hang on", "my mistake", "make that", "or rather"; a bare "no", "actually", "oh" or "hmm" only beside one of them: "row 3 no, rest normal" is a
prohibition, "Actually, skip row 2 as well" adds a task), then a place read whole to its clause's end, or numbers alone that take the line word of the place
before ("columns 2 to 4 - wait, I mean 2 to 5"). The place said right before the pause is replaced by the new one,
and the correction's words are read past (a note says so). Where no place stands right before the pause, or the new
place does not read whole, nothing changes (the reader reads or refuses it as before)."""

from __future__ import annotations

from dataclasses import replace

from skypilot.instruction.lexicon_marks import PAUSES
from skypilot.instruction.phrase_names import _one_place
from skypilot.instruction.tokens import Token

_MARKS = [tuple(p.split()) for p in (
    "no sorry", "sorry", "i mean", "i meant", "i mean to say", "scratch that", "correction", "wait", "no wait",
    "hang on", "no hang on", "my mistake", "my bad", "make that", "or rather", "rather", "actually no")]
_LINES = {"row", "rows", "column", "columns", "col", "cols", "x", "y"}
_OPENERS = {"no", "actually", "oh", "um", "uh", "er", "hmm", "sorry"}  # said around a correction word, none alone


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
    """At a pause ``i`` after a place (and its manner words): (the place's span, the new place's tokens, the end
    of the correction)."""
    if toks[i].text not in PAUSES:
        return None
    old = _place_before(toks, i, width, height)
    if old is None:
        return None
    k, marked = i, False
    while k < len(toks):
        m = next((len(p) for p in sorted(_MARKS, key=len, reverse=True)
                  if tuple(t.text for t in toks[k:k + len(p)]) == p), 0)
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
    if new is None or end is None or end < len(toks) and toks[end].text not in PAUSES:
        return None
    return old, new, end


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
