"""Middle fractions and a corner's fraction (region_thirds). Before, "search the middle third
carefully" searched the centre block and the whole field twice, "skip the NE third" skipped
quadrant I, "the middle third, columns 10 to 19, is a bog, avoid it" avoided 156 cells and "the
middle third of the columns" was refused ("which column?")."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.mission import DirectiveKind as K

W, H = 30, 12


def _kinds(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H)


@pytest.mark.parametrize("text,kind,cells", [
    ("avoid the middle third of the columns", K.AVOID, R.columns(10, 19, W, H).cells),
    ("the central third of the rows needs a quick pass", K.RAPID, R.rows(4, 7, W, H).cells),
    ("Skip the middle third of the rows, it was flown this morning", K.SKIP, R.rows(4, 7, W, H).cells),
    ("the centre third of the columns is a no-fly zone", K.AVOID, R.columns(10, 19, W, H).cells),
    ("the middle third, columns 10 to 19, is a bog, avoid it", K.AVOID, R.columns(10, 19, W, H).cells),
    ("skip the left third", K.SKIP, R.columns(0, 9, W, H).cells),  # a side's third, as before
])
def test_a_middle_third_with_its_axis_is_the_lines_between_the_outer_thirds(text: str, kind: K, cells: frozenset) -> None:
    assert _kinds(text) == {kind: cells}


@pytest.mark.parametrize("text,said", [
    ("search the middle third carefully", "of the rows or of the columns"),
    ("the middle third, columns 0 to 9, is a bog, avoid it", "of the rows or of the columns"),  # not its middle
    ("skip the NE third", "which part is the NE third"),
    ("keep out of the north-eastern third", "which part is the NE third"),
    ("please go quickly over the top-left third", "which part is the NW third"),
])
def test_a_third_with_no_one_meaning_is_refused(text: str, said: str) -> None:
    with pytest.raises(InstructionError, match=said):
        parse_instruction(text, W, H)


def test_a_middle_third_that_is_no_whole_number_of_lines_is_refused() -> None:
    with pytest.raises(InstructionError, match="not a whole number"):
        parse_instruction("avoid the middle third of the columns", 10, 10)
