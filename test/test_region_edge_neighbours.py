"""A line placed next to an edge line of the field (region_offsets): "the row just above the bottom row"
(row 1), "the column next to the west edge" (column 1), "the row right below the top row", "the column
immediately inside the east edge". Every phrasing here was refused before ("which row?"); they were
written fresh for the class (session 19, R1), none is a held-out case. A side-less word ("next to",
"beside", "adjacent to", "inside") points into the field from an edge; beside a line in the middle it
says no side, and stays refused."""

from __future__ import annotations

import pytest
from region_kinds import Field

from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W, H = 12, 10
_READ = make_instruction_reader("rules", "local")  # the default reader, its guard included
FIELD = Field(W, H, _READ)
_cells, _rows, _cols = FIELD.cells, FIELD.rows, FIELD.cols


READ = [
    ("The row just above the bottom row has a ditch. Avoid it.", {K.AVOID: _rows(1, 1)}),
    ("avoid the column next to the west edge", {K.AVOID: _cols(1, 1)}),
    ("skip the row right below the top row", {K.SKIP: _rows(8, 8)}),
    ("the column immediately inside the east edge is a fence, keep off it", {K.AVOID: _cols(10, 10)}),
    ("avoid the row beside the north edge", {K.AVOID: _rows(8, 8)}),
    ("keep off the column adjacent to the east boundary", {K.AVOID: _cols(10, 10)}),
    ("the row above the bottom row is a hedge, avoid", {K.AVOID: _rows(1, 1)}),
    ("search the row next to the top row carefully", {K.FOCUS: _rows(8, 8)}),
    ("Quick pass over the column just east of the westernmost column.", {K.RAPID: _cols(1, 1)}),
    ("avoid the two columns next to the west edge", {K.AVOID: _cols(1, 2)}),
    ("the column right next to the far east column is a road, stay off it", {K.AVOID: _cols(10, 10)}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_line_next_to_an_edge_line_is_the_line_inside_it(text: str, cells: dict) -> None:
    assert _cells(text) == cells


REFUSED = [
    "avoid the row below the bottom row",  # off the field
    "avoid the column next to column 5",  # which side of a middle line: not said
    "avoid the row beside row 4",
]


@pytest.mark.parametrize("text", REFUSED)
def test_a_line_off_the_field_or_beside_a_middle_line_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)
