"""A line cut by a range of the other axis that spans it end to end is that line (region_cuts,
region_ranges._edge_to_line): "focus on column 2 from row 0 to row 11" on a 12-row field. Before,
the range was read as a place of its own, and the line with it covered the WHOLE field (focus /
skip the field, avoid refused as "every cell avoided"); "fly fast along column 1 from the bottom
row to the top row" flew column 1 and the two edge rows."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.mission import DirectiveKind as K

W = H = 12


def _kinds(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H)


@pytest.mark.parametrize("text,kind,cells", [
    ("Please focus on column 2 from row 0 to row 11.", K.FOCUS, R.columns(2, 2, W, H).cells),
    ("avoid column 5 from row 0 to row 11", K.AVOID, R.columns(5, 5, W, H).cells),
    ("skip row 3 from column 0 to column 11, it is done", K.SKIP, R.rows(3, 3, W, H).cells),
    ("the fence runs along column 9 from row 0 to row 11; keep off it", K.AVOID, R.columns(9, 9, W, H).cells),
    ("search row 7 between columns 0 and 11 carefully", K.FOCUS, R.rows(7, 7, W, H).cells),
    ("fly fast along column 1 from the bottom row to the top row", K.RAPID, R.columns(1, 1, W, H).cells),
    ("skip column 4 between rows 0 and 11", K.SKIP, R.columns(4, 4, W, H).cells),
    ("avoid column 5 from row 2 to row 6", K.AVOID, R.rectangle((5, 2), (5, 6), W, H).cells),  # a part, as before
    ("skip from the bottom row to row 3", K.SKIP, R.rows(0, 3, W, H).cells),
])
def test_a_line_said_from_end_to_end_is_that_line(text: str, kind: K, cells: frozenset) -> None:
    assert _kinds(text) == {kind: cells}


@pytest.mark.parametrize("text", [
    "The river is the border and columns 8 to 11 lie across it. Under no circumstances cross into them.",
    "The canal marks the border, so avoid row 11",
])
def test_what_a_thing_is_said_to_be_is_no_border_of_the_field(text: str) -> None:
    # "X is the border": a predicate about a thing; it was read as the field's whole border (avoided)
    try:
        spec = parse_instruction(text, W, H)
    except InstructionError:
        return  # refused as unread: never the field's border
    border = {c for c in R.whole(W, H).cells if c[0] in (0, W - 1) or c[1] in (0, H - 1)}
    avoided = {c for c, k in spec.effective_kinds().items() if k is K.AVOID}
    assert not border <= avoided


def test_the_field_border_said_as_a_place_is_still_the_border() -> None:
    border = frozenset(c for c in R.whole(W, H).cells if c[0] in (0, W - 1) or c[1] in (0, H - 1))
    assert _kinds("avoid the border") == {K.AVOID: border}
    assert _kinds("The hedge is the boundary; skip columns 0 and 1") == {K.SKIP: R.columns(0, 1, W, H).cells}


@pytest.mark.parametrize("text,kind,cells", [
    ("Avoid column 9 and both neighbours.", K.AVOID, R.columns(8, 10, W, H).cells),
    ("skip row 4 and both its neighbours", K.SKIP, R.rows(3, 5, W, H).cells),
])
def test_a_line_and_both_its_neighbours_are_the_lines_either_side_too(text: str, kind: K, cells: frozenset) -> None:
    assert _kinds(text) == {kind: cells}


def test_both_neighbours_of_a_cell_are_refused() -> None:
    with pytest.raises(InstructionError, match="which two neighbours"):
        parse_instruction("avoid (3, 3) and both neighbours", W, H)
