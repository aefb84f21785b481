"""A correction replaces only the corrected place's own clause (clause_corrections, session 20, S3 for V1 #2).

"Never fly over row 2 and keep off row 5, correction, keep off row 6" corrects row 5 only: row 2 stays avoided
(674d829 replaced everything back to the last pause and flew row 2). A correction whose replaced words hold
another place ("Avoid row 5 and row 4... correction, search row 6"), or that would turn an avoid into a task,
is refused: what the operator still forbids cannot be told. "too" / "also" / "as well" add a place, never
replace one. Written fresh from V1's repros; every text in SPAN and REFUSED was read wrong on HEAD ad1d51b."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader

_READ = make_instruction_reader("rules", "local")


def _read(text: str, size: int = 10) -> list[str]:
    return sorted(d.describe() for d in _READ(text, size, size).directives)


SPAN = [  # the corrected place's own verb and place are replaced, the earlier prohibition stays
    ("Never fly over row 2 and keep off row 5, correction, keep off row 6.", ["avoid row 2", "avoid row 6"]),
    ("Stay off row 2 and keep off row 5, correction, keep off row 6.", ["avoid row 2", "avoid row 6"]),
    ("Row 2 is off limits and keep off row 5, correction, keep off row 6.", ["avoid row 2", "avoid row 6"]),
    ("Never fly over row 2 and keep off row 5... correction, keep off row 6.", ["avoid row 2", "avoid row 6"]),
]


@pytest.mark.parametrize(("text", "want"), SPAN, ids=[s[0][:45] for s in SPAN])
def test_a_correction_keeps_the_earlier_prohibition_of_its_clause(text: str, want: list[str]) -> None:
    assert _read(text) == want


REFUSED = [
    "Avoid row 5 and row 4... correction, search row 6.",  # the avoid of two places would become a search
    "Avoid row 5... correction, skip row 6.",  # an avoid corrected into a task
    "Avoid row 5, sorry, search row 6.",
    "Search row 2 and row 5, correction, search row 6.",  # which of the two is corrected?
]


@pytest.mark.parametrize("text", REFUSED, ids=[r[:45] for r in REFUSED])
def test_a_correction_that_would_drop_a_prohibition_or_a_place_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, 10, 10)


@pytest.mark.parametrize("text", [
    "Avoid row 5 no sorry row 6 too",
    "avoid row 5, sorry, row 6 as well",
    "avoid row 5, sorry, row 6 also",
])
def test_too_adds_a_place_and_never_replaces_one(text: str) -> None:
    try:
        got = _read(text)
    except InstructionError:
        return  # refused: safe
    assert "avoid row 5" in got and "avoid row 6" in got


KEPT = [  # corrections that were right stay read
    ("Skip row 3... correction, skip row 4.", ["skip row 4"]),
    ("Search quadrant 1 carefully. Sorry, search quadrant 3 carefully.", ["focus x2 quadrant III (bottom-left)"]),
    ("Keep off row 5, correction, keep off row 6.", ["avoid row 6"]),
    ("Search everything except row 2 and skip row 5, correction, skip row 6.",
     ["cover the whole field except row 2", "skip row 2", "skip row 6"]),
]


@pytest.mark.parametrize(("text", "want"), KEPT, ids=[k[0][:45] for k in KEPT])
def test_a_correction_of_a_whole_clause_is_still_read(text: str, want: list[str]) -> None:
    assert _read(text) == want
