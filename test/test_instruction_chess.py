"""Chess notation with the board's convention stated (phrase_chess): "a1 is the south-west square.
Avoid c3 and f6" (cells (2, 2), (5, 5)), files ("the b-file", "the c- to e-files") and ranks ("the
2nd rank", "rank 8"). Refused before ("'1' was not understood"), or "c3" read as column 3."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 8
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


READ = [
    ("a1 is the south-west square. Avoid c3 and f6.", {K.AVOID: frozenset({(2, 2), (5, 5)})}),
    ("The board: a1 bottom left. Search the b-file carefully.", {K.FOCUS: R.columns(1, 1, W, H).cells}),
    ("a1 is the south-west corner. Keep off the 2nd rank.", {K.AVOID: R.rows(1, 1, W, H).cells}),
    ("a1 = south-west. Fly fast over the c- to e-files.", {K.RAPID: R.columns(2, 4, W, H).cells}),
    ("a1 is the bottom-left cell. Skip rank 8, search g2 carefully.",
     {K.SKIP: R.rows(7, 7, W, H).cells, K.FOCUS: frozenset({(6, 1)})}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_chess_squares_files_and_ranks_are_read_with_the_stated_convention(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "Avoid c3 and f6.",  # no convention stated: which cell is f6?
    "a1 is the north-west square. Avoid c3.",  # not the chess convention: not read
])
def test_with_no_chess_convention_a_square_is_not_read(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


def test_an_article_before_a_number_is_no_square() -> None:
    text = "a1 is the south-west square. Search a 3 by 3 block in the top-right corner carefully."
    assert _cells(text) == {K.FOCUS: R.rectangle((5, 5), (7, 7), W, H).cells}
