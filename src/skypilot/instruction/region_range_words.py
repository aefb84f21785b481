"""Stage 3: a range's end said with "and including" ("columns from 0 up to and including 3", "rows 2 to and
including 5", "rows 1 to incl. 4"): folded to "to" before lexing.

The region reader knows "to", "up to", "through" and a closing "inclusive"; the words between "to" and the
end were read as no part of the range: "Skip columns from 0 up to and including 3." skipped columns 0 to the
east edge (from 0 onwards), "Search columns 2 up to and including 5." searched column 2 alone, an avoid
was refused, and "Avoid rows 1 to incl. 4." avoided row 1 alone ("incl" spelt "inch", its dot a sentence end:
rows 2 to 4 were flown). Only after the range's start (a number) and before a number or a line word and its number; "rows up to and
including 4" (read as the rows from the edge already) and "row 3 and including its neighbours" are left as they
were."""

from __future__ import annotations

from skypilot.instruction.tokens import Token

_LINES = {"row", "rows", "column", "columns", "col", "cols", "x", "y", "cell", "cells"}
_INCLUDING = {"including", "incl", "inc", "inclusive"}


def fold_inclusive_ends(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with each "[up] to and including" before a range's end spelt "to", and a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    i = 0
    while i < len(toks):
        end = _end_at(toks, i)
        if end:
            out.append(Token("to", toks[i].start, toks[end - 1].end))
            notes.append(f"read '{clean[toks[i].start:toks[end - 1].end]}' as 'to' (the end is in the range)")
            i = end
            continue
        out.append(toks[i])
        i += 1
    return out, notes


def _end_at(toks: list[Token], i: int) -> int:
    """End of "[up] to and including [.]" at ``i`` when a range's end follows, or 0."""
    if i == 0 or not toks[i - 1].is_num:
        return 0  # after its start only: "rows up to and including 4" is read as the rows from the edge already
    k = i + (toks[i].text == "up")
    words = [t.text for t in toks[k:k + 4]] + ["", "", "", ""]
    said = 3 if words[1] == "and" and words[2] in _INCLUDING else 2 if words[1] in _INCLUDING else 0
    if words[0] != "to" or not said:
        return 0
    j = k + said + (words[said] == ".")  # "incl.": its dot is no sentence end
    nxt = toks[j] if j < len(toks) else None
    after = toks[j + 1] if j + 1 < len(toks) else None
    if nxt is not None and (nxt.is_num or nxt.text in _LINES and after is not None and after.is_num):
        return j
    return 0
