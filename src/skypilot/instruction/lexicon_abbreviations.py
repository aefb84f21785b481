"""Stage 3: the dot of an abbreviation before a number ("col. 3", "approx. 4", "no. 4", "ca. 4", "incl. 4"): no
sentence end, dropped before lexing.

Read as a full stop, the dot cut a range at its end: "Avoid rows 1 to approx. 4." avoided row 1 alone (rows 2 to
4 flown, "4." a sentence of its own), "Avoid col. 3 to col. 5." columns 3 and 5 (column 4 flown). Only after one
of these abbreviations and before a number or a bracket; "Avoid row 3? No. 4 is fine." keeps its stops (a "no"
after a sentence end is an answer, not "number")."""

from __future__ import annotations

from skypilot.instruction.lexicon_marks import SENTENCE_ENDS
from skypilot.instruction.tokens import Token

_ABBREVIATIONS = {"col", "cols", "approx", "appr", "ca", "no", "nr", "num", "incl", "inc", "sq", "abt", "est"}


def fold_abbreviation_dots(clean: str, toks: list[Token]) -> tuple[list[Token], list[str]]:
    """The tokens without each abbreviation's dot before a number (module docstring), and a note for each."""
    out: list[Token] = []
    notes: list[str] = []
    for i, t in enumerate(toks):
        before = toks[i - 1].text if i else ""
        two_back = toks[i - 2].text if i >= 2 else "."
        after = toks[i + 1] if i + 1 < len(toks) else None
        answer = before == "no" and (two_back in SENTENCE_ENDS or i < 2)  # "Avoid row 3? No. 4 is fine."
        if t.text == "." and before in _ABBREVIATIONS and not answer and after is not None and (
                after.is_num or after.text in ("(", "[")):
            notes.append(f"'{before}.': an abbreviation, no sentence end")
            continue
        out.append(t)
    return out, notes
