"""Review of the reader's newer stages (region_thirds, region_offsets, safety_names): a middle
fraction is checked against the fraction said, the line next to a thing placed in the message is
one line to the safety guard as it is to the reader, and the messages say what is missing."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.llm_parser import check_prohibition
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import Directive, DirectiveKind, MissionSpec

A = DirectiveKind.AVOID


def _avoided(text: str, w: int = 10, h: int = 10) -> frozenset:
    """The cells the default reader, guard included, avoids."""
    return make_instruction_reader("rules", "local")(text, w, h).avoid_cells()


@pytest.mark.parametrize("text", [
    "search the middle third, columns 8 to 11, carefully",  # the middle FIFTH of 20 columns
    "the middle third, rows 8 to 11, is a bog, avoid it",
])
def test_lines_apposed_to_a_middle_third_must_be_that_third(text: str) -> None:
    with pytest.raises(InstructionError, match="of the rows or of the columns"):
        parse_instruction(text, 20, 20)


def test_lines_apposed_to_a_middle_fifth_are_read_as_said() -> None:
    spec = parse_instruction("search the middle fifth, columns 8 to 11, carefully", 20, 20)
    assert spec.effective_cells(spec.directives[0]) == R.columns(8, 11, 20, 20).cells


@pytest.mark.parametrize("text,cells", [
    ("The tower stands in column 4. Avoid the column east of the tower.", R.columns(5, 5, 10, 10).cells),
    ("The tower stands in column 4. Keep off the column just west of the tower.", R.columns(3, 3, 10, 10).cells),
    ("The pond is at (3, 3). Keep off the row just north of the pond.", R.rows(4, 4, 10, 10).cells),
    ("The mast is on row 6. Stay out of the row south of the mast.", R.rows(5, 5, 10, 10).cells),
])
def test_the_line_next_to_a_placed_thing_is_avoided_and_not_refused(text: str, cells: frozenset) -> None:
    assert _avoided(text) == cells


@pytest.mark.parametrize("text,wrong,place", [
    ("The tower stands in column 4. Avoid the column east of the tower.", R.columns(6, 6, 10, 10), "column 5"),
    ("The pond is at (3, 3). Keep off the row just north of the pond.", R.rows(3, 3, 10, 10), "row 4"),
])
def test_a_wrong_line_next_to_a_placed_thing_is_refused_by_the_guard(text: str, wrong: R.Region, place: str) -> None:
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, MissionSpec(10, 10, (Directive(A, wrong),)))
    assert place in str(exc.value) and "does not avoid" in str(exc.value)


def test_everything_beyond_a_placed_line_is_every_line_beyond() -> None:
    text = "The tower stands in column 4. Avoid everything east of the tower."
    assert _avoided(text) == R.columns(5, 9, 10, 10).cells
    with pytest.raises(InstructionError, match="does not avoid"):
        check_prohibition(text, MissionSpec(10, 10, (Directive(A, R.columns(5, 5, 10, 10)),)))


def test_no_line_beyond_the_field_edge_is_said_in_words() -> None:
    with pytest.raises(InstructionError, match="there is not a row north of row 9 on this field"):
        parse_instruction("avoid the row just north of row 9", 10, 10)


@pytest.mark.parametrize("text,forbidden", [
    ("Avoid everything north of row 5.", "north of row 5"),
    ("avoid anything in column 3", "column 3"),
    ("avoid everything in quadrant 1", "quadrant 1"),
    ("The tower stands in column 4. Avoid everything east of the tower.", "east of column 4"),
])
def test_a_pronoun_in_ing_after_avoid_is_no_gerund_to_the_guard(text: str, forbidden: str) -> None:
    """"avoid everything ...": the guard's cue is the avoid, not a manner avoided ("avoid hovering")."""
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, MissionSpec(10, 10, (Directive(A, R.columns(9, 9, 10, 10)),)))
    assert forbidden in str(exc.value) and "does not avoid" in str(exc.value)


def test_a_manner_avoided_is_still_no_prohibition_of_a_place() -> None:
    reading = MissionSpec(10, 10, (Directive(DirectiveKind.COVER, R.columns(3, 3, 10, 10)),))
    assert check_prohibition("cover column 3, avoid hovering too long", reading) is reading
