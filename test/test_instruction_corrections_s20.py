"""Corrections said more ways (clause_corrections, session 20, R1): more correction words ("oops, typo",
"wait, it's ...", "make it", "on second thoughts"), a strong one with no pause before it, a manner word after
the new place, and a correction that says its verb again ("Skip row 3... correction, skip row 4").

Written fresh for the class: the validation split's corrections were read for their class only, none of
their texts is here. 8 of the 9 phrasings in FIXED were refused or read with both places on HEAD 1814d74 (the
first, "sorry, I meant", read already)."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader

_READ = make_instruction_reader("rules", "local")


def _read(text: str, size: int = 10) -> list[str]:
    return sorted(d.describe() for d in _READ(text, size, size).directives)


FIXED = [
    ("avoid (2,5) - sorry, I meant (5,2)", ["avoid cell (5, 2)"]),
    ("avoid (2,5) - oops, typo, I meant (5,2)", ["avoid cell (5, 2)"]),
    ("Skip row 3... correction, skip row 4.", ["skip row 4"]),
    ("Skip row 3... correction, skip row 4. Row 3 needs a normal search.", ["cover row 3", "skip row 4"]),
    ("Stay off cell (1,6). Wait, it's (6,1).", ["avoid cell (6, 1)"]),
    ("search column 2 no sorry column 7 carefully", ["focus x2 column 7"]),
    ("Focus on quadrant 2. On second thoughts, make it quadrant 3.", ["focus x2 quadrant III (bottom-left)"]),
    ("Search quadrant 1 carefully. Sorry, search quadrant 3 carefully.", ["focus x2 quadrant III (bottom-left)"]),
    ("skip column 2 my mistake column 3 please", ["skip column 3"]),
]


@pytest.mark.parametrize(("text", "want"), FIXED, ids=[f[0][:40] for f in FIXED])
def test_a_corrected_place_or_clause_is_the_new_one(text: str, want: list[str]) -> None:
    assert _read(text) == want


KEPT = [
    ("avoid row 3 - sorry, also avoid row 4", ["avoid row 3", "avoid row 4"]),  # "also": a task of its own
    ("avoid row 2 sorry about that, also skip row 4", ["avoid row 2", "skip row 4"]),  # no place after the word
]


@pytest.mark.parametrize(("text", "want"), KEPT, ids=[k[0][:40] for k in KEPT])
def test_an_added_task_is_no_correction(text: str, want: list[str]) -> None:
    assert _read(text) == want


@pytest.mark.parametrize("text", [
    "avoid row 3. Sorry, don't avoid row 4",  # a negated clause corrects no place
    "Avoid row 3, no, row 4 is fine.",  # a bare "no" is no correction word
])
def test_a_negation_after_a_correction_word_is_still_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, 10, 10)
