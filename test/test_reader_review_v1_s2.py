"""Review V1's findings on the rule reader's phrasings (session 21, fixer S2), each a hazard shrunk or
flown before the fix:

* V1-7: a block's size with a length unit ("(3 by 3 km)") or an open bound ("(3 by 3 or bigger)") was
  read as the exact 3 x 3 CELL block: now refused (region_base._closed_cells).
* V1-8: a size said right after a corner ("Avoid the north-east corner, ten by six." on a 10 x 6 field)
  was taken for the field's and dropped: the quarter was avoided, the 10 x 6 block (the whole field)
  meant. A bare size is the field's only where it opens the text or names the field (context._opens).
* V1-18: "(3, 4) and the cells beside / adjoining it" read (3, 4) alone: "beside", "adjoining" say
  touching as "next to" does (the 8 around: for an avoid the larger reading); "the cells by it / on each
  side / near it" give no count or side and are refused (phrase_lex._margin_after).
* V1-10: a spaced dash between two cells ("(2, 3) - (5, 6)", "E2 N3 - E5 N6") was a pause, the two
  corners read as 2 cells; it is the range, as glued (tokens._cell_dash_cell).

Phrasings are the reviewer's repros plus fresh ones written for each class."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

_READ = make_instruction_reader("rules", "local")


@pytest.mark.parametrize("text", [
    "Avoid the NE corner (3 by 3 km).",
    "Avoid the NW corner (3 by 3 metres).",
    "Avoid the NW corner, 3 by 3 metres.",
    "Keep out of the south-west corner (2 by 4 yards).",
    "Avoid the NW corner (3 by 3 or bigger).",
    "Avoid the NE corner (3 by 3 or larger).",
    "Avoid the NE corner (3 by 3 at least).",
    "Avoid the NE corner (3 by 3 or more).",
    "Avoid the NE corner (3 by 3, maybe bigger).",
    "Avoid the south-east corner block, 3 by 3 or bigger.",
    "Stay off the SW corner (two by two, possibly wider).",
])
def test_a_block_size_in_lengths_or_with_an_open_bound_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, 10, 10)


@pytest.mark.parametrize("text,corner", [
    ("Avoid the NW corner (a 3 by 3).", "nw"),
    ("Avoid the NW corner (3 by 3 cells).", "nw"),
    ("Avoid the south-east corner block, 3 by 3.", "se"),
])
def test_a_block_size_in_cells_still_reads(text: str, corner: str) -> None:
    assert kinds(text, 10, 10, _READ) == {K.AVOID: R.corner_block(corner, 3, 3, 10, 10).cells}


@pytest.mark.parametrize("text", [
    "Avoid the north-east corner, ten by six.",
    "Avoid the north-east corner block. Big hazard, ten by six.",
    "Avoid the north-east corner. It is big, ten by six.",
    "Keep out of the north-east corner, six by ten.",
    "Avoid the NE corner block, 10 by 6.",
    "Stay clear of the south-west corner; ten by six, roughly.",
])
def test_a_size_said_after_a_corner_is_the_corners_not_the_fields(text: str) -> None:
    with pytest.raises(InstructionError):  # the 10 x 6 block is the whole field: nothing left to fly, or no fit
        _READ(text, 10, 6)


@pytest.mark.parametrize("text", [
    "Ten by six paddock. Avoid the north-east corner.",
    "Big job today, ten by six. Avoid the north-east corner.",
    "Avoid the north-east corner, it's a ten by six field.",
])
def test_the_fields_own_size_still_reads_as_context(text: str) -> None:
    assert kinds(text, 10, 6, _READ) == {K.AVOID: R.quadrant(1, 10, 6).cells}


@pytest.mark.parametrize("text", [
    "Avoid (3, 4) and the cells beside it.",
    "Avoid (3, 4) and the squares beside it.",
    "Avoid (3, 4) and the cells adjoining it.",
    "Keep off (3, 4) plus the squares adjoining it.",
    "Never enter (3, 4) and the cells abutting it.",
])
def test_the_cells_beside_a_cell_are_its_eight_neighbours(text: str) -> None:
    assert kinds(text, 10, 10, _READ) == {K.AVOID: R.grow(R.cell((3, 4), 10, 10), 1, 10, 10).cells}


@pytest.mark.parametrize("text", [
    "Avoid (3, 4) and the cells on each side.",
    "Avoid (3, 4) and the cells by it.",
    "Avoid (3, 4) and the cells either side.",
    "Keep off (6, 2) and the squares near it.",
    "Avoid (6, 2) and the cells alongside it.",
])
def test_cells_by_a_word_with_no_count_or_side_are_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, 10, 10)


@pytest.mark.parametrize("text", [
    "Avoid (2, 3) - (5, 6).",
    "Avoid E2 N3 - E5 N6.",
    "Keep off (2,3) - (5,6), search the rest.",
    "Avoid (2, 3) - (5, 6) and row 8.",
])
def test_a_spaced_dash_between_two_cells_is_the_range(text: str) -> None:
    got = kinds(text, 10, 10, _READ)
    assert R.rectangle((2, 3), (5, 6), 10, 10).cells <= got[K.AVOID]


def test_a_dash_before_a_new_clause_stays_a_pause() -> None:
    got = kinds("Focus on (8, 1) - (3, 4) is off limits.", 10, 10, _READ)
    assert got[K.AVOID] == frozenset({(3, 4)})


# V1-2: a line said with one bound (single_bounds.check_single_bounds). Each was read as the bound's line
# alone ("Avoid up to column 2." -> column 2; "Never go further than column 6." -> column 6, columns 7-9
# flown); which side the bound runs to is not always knowable, so each is refused with a way to say it.
@pytest.mark.parametrize("text", [
    "Never go further than column 6.",
    "Go as far as column 6 and no further.",
    "Go no further than column 6.",
    "Avoid up to column 2.",
    "Avoid columns 6+.",
    "Avoid from column 6.",
    "Avoid from column 6 on.",
    "Avoid up to x=3.",
    "Avoid as far as y=2.",
    "Search everything, avoid the ground as far as row 2.",
    "Avoid the cells up to (5, 5).",
    "Stay short of column 7.",
    "Avoid right up to column 4.",
    "Avoid up to row 2.",
    "Avoid from row 7.",
    "Avoid rows 7+.",
    "Avoid row 7 on.",
    "Avoid columns 6 to the last.",
    "Avoid column 6 through the last column.",
    "Avoid row 2 down.",
    "Avoid till x = 3.",
    # fresh phrasings, rows and columns
    "Keep the drone off everything until row 4.",
    "Do not fly farther than row 5.",
    "Stay out of rows 3+, the slope is unstable.",
    "Hazard: avoid everything from row 8.",
    "Stop short of row 6, there are cables.",
    "Never pass as far as x = 7.",
])
def test_a_line_with_one_bound_is_refused_never_read_as_the_line(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, 10, 10)


@pytest.mark.parametrize("text,cells", [
    ("Avoid columns up to 2.", R.columns(0, 2, 10, 10).cells),
    ("Avoid rows through 4.", R.rows(0, 4, 10, 10).cells),
    ("Avoid rows 2 onwards.", R.rows(2, 9, 10, 10).cells),
    ("Avoid rows 2 up to 5.", R.rows(2, 5, 10, 10).cells),
    ("Avoid from row 2 until row 5.", R.rows(2, 5, 10, 10).cells),
    ("Do not go beyond column 6.", R.columns(7, 9, 10, 10).cells),
    ("Avoid (3, 3) up to (5, 5).", R.rectangle((3, 3), (5, 5), 10, 10).cells),
    ("Please stay away from column 6.", R.columns(6, 6, 10, 10).cells),  # "away from": the line itself
    ("Keep clear from row 8.", R.rows(8, 8, 10, 10).cells),
])
def test_two_ended_and_side_said_ranges_still_read(text: str, cells: frozenset) -> None:
    assert kinds(text, 10, 10, _READ) == {K.AVOID: cells}
