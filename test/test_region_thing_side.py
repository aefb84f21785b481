"""Edge lines counted from a thing on a side (region_thing_side, region_counted, regions): "the two rows
closest to the motorway at the south", "the four columns beside the east hedge", "the column nearest the
gate on the west side"; and an edge's width said after it with no comma ("the east edge 2 columns") or
after a side said as a place ("along the bottom, 2 rows", "on the south side, three rows wide").

Written fresh for the class (session 20, R1): the validation split's "which row?" misses of this kind were
read for their class only, none of their texts is here. Every phrasing in READ was refused before
("which row?" / "which column?" / "avoid what?"). A thing in a part of the field ("in the north half")
says no side, and the line next to the side's own edge stays the line inside it (test_region_edge_neighbours)."""

from __future__ import annotations

import pytest
from region_kinds import Field

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W, H = 12, 10
_READ = make_instruction_reader("rules", "local")  # the default reader, its guard included
FIELD = Field(W, H, _READ)
_cells, _rows, _cols = FIELD.cells, FIELD.rows, FIELD.cols


READ = [
    ("The three columns closest to the canal on the west side: search them carefully", {K.FOCUS: _cols(0, 2)}),
    ("avoid the two rows nearest the motorway at the south", {K.AVOID: _rows(0, 1)}),
    ("the row next to the north wall is where the wasps are, keep off it", {K.AVOID: _rows(9, 9)}),
    ("Skip the four columns beside the east hedge, already done", {K.SKIP: _cols(8, 11)}),
    ("Fly fast over the one row closest to the railway along the top", {K.RAPID: _rows(9, 9)}),
    ("Search the two columns by the river on the east side very carefully", {K.FOCUS: _cols(10, 11)}),
    ("the column nearest the gate on the west side needs a careful look", {K.FOCUS: _cols(0, 0)}),
    ("avoid the two columns next to the east fence", {K.AVOID: _cols(10, 11)}),
    ("The east edge 2 columns: fly over fast", {K.RAPID: _cols(10, 11)}),
    ("stay off the north edge 3 rows", {K.AVOID: _rows(7, 9)}),
    ("the reed bed along the bottom, 2 rows, pass it quickly", {K.RAPID: _rows(0, 1)}),
    ("avoid the strip on the south side, three rows wide", {K.AVOID: _rows(0, 2)}),
    ("avoid the west side, 2 columns deep", {K.AVOID: _cols(0, 1)}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_lines_beside_a_thing_on_a_side_are_that_sides_edge_lines(text: str, cells: dict) -> None:
    assert _cells(text) == cells


KEPT = [
    ("avoid the column next to the west edge", {K.AVOID: _cols(1, 1)}),  # the edge itself is no thing
    ("avoid everything besides the east half", {K.AVOID: R.half("west", W, H).cells}),
]


@pytest.mark.parametrize("text,cells", KEPT, ids=[r[0][:40] for r in KEPT])
def test_the_forms_beside_the_class_read_as_before(text: str, cells: dict) -> None:
    assert _cells(text) == cells


REFUSED = [
    "avoid the two rows next to the river in the north half",  # a part, not a side: which rows?
    "avoid the two rows nearest the barn",  # no side said
    "stay off the north edge 3 columns",  # the north edge is rows
    "avoid the three columns beside the pond at the north",  # columns are never counted from the north
]


@pytest.mark.parametrize("text", REFUSED)
def test_lines_by_a_thing_with_no_side_of_their_axis_are_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)
