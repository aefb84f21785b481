"""Lines said to lie between two others (region_between): "the row between the ditch at y = 6 and the
wall at y = 8" is row 7, the one row strictly between them; "the rows between the road at y=1 and the
river at y=6, not counting either" rows 2 to 5; "the rows between row 2 and row 5" rows 2 to 5, as
"between rows 2 and 5" always read. Before, each was "which row?" (a line noun with no number of its
own). Where the lines meant cannot be told it stays refused: one row between lines three apart, rows
between two things with no word on whether theirs are counted, a row between two columns.

Written fresh for the class (session 21, R1): the validation split's misses (heldout21, heldout22) were
read for their class only, none of their texts is here. Every phrasing in READ was refused before."""

from __future__ import annotations

import pytest
from region_kinds import Field

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


_cells = Field(W, H, _READ).cells  # the cells of each kind but cover (the guard included)


READ = [
    ("Look hard along the row between the ditch at y = 6 and the wall at y = 8.", {K.FOCUS: R.rows(7, 7, W, H).cells}),
    ("the column between the pipe at x=2 and the track at x=4 needs a quick pass",
     {K.RAPID: R.columns(3, 3, W, H).cells}),
    ("avoid the row between row 4 and row 6, the cable hangs there", {K.AVOID: R.rows(5, 5, W, H).cells}),
    ("skip the column between the fence on column 8 and the hedge on column 10", {K.SKIP: R.columns(9, 9, W, H).cells}),
    ("the rows between the road at y=1 and the river at y=6, not counting either, get a careful search",
     {K.FOCUS: R.rows(2, 5, W, H).cells}),
    ("search the columns between x=3 and x=8 exclusive, carefully", {K.FOCUS: R.columns(4, 7, W, H).cells}),
    ("pass quickly over the rows between row 2 and row 5", {K.RAPID: R.rows(2, 5, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_lines_between_two_lines_are_those_lines(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "avoid the row between row 2 and row 6",  # three rows lie between: which?
    "avoid the rows between the hedge at y=2 and the wall at y=7",  # are the hedge's and the wall's rows in?
    "search the row between the hedge at x=2 and the fence at x=4 carefully",  # a row between two columns
])
def test_lines_between_that_cannot_be_told_are_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


def test_between_numbered_lines_reads_as_before() -> None:
    assert _cells("avoid between rows 3 and 5") == {K.AVOID: R.rows(3, 5, W, H).cells}
    assert _cells("skip x between 5 and 9") == {K.SKIP: R.columns(5, 9, W, H).cells}
