"""A thing the message says is an edge of the field, then counts lines from (phrase_edges): "The river
is the east edge. Avoid the two columns nearest the river". Refused before ("which column?")."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 10
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


READ = [
    ("The river is the east edge. Avoid the two columns nearest the river.", {K.AVOID: R.columns(8, 9, W, H).cells}),
    ("The motorway forms the north boundary of the field. Keep off the row closest to the motorway.",
     {K.AVOID: R.rows(9, 9, W, H).cells}),
    ("Search the three rows nearest the beach carefully, the beach is the south edge.",
     {K.FOCUS: R.rows(0, 2, W, H).cells}),
    ("The two columns closest to the railway, and the railway is the east edge: skip them.",
     {K.SKIP: R.columns(8, 9, W, H).cells}),
    ("The north edge is the ridge. Search the two rows nearest the ridge carefully.", {K.FOCUS: R.rows(8, 9, W, H).cells}),
    ("Our forest is the west edge of the field; skip the two columns nearest the forest.",
     {K.SKIP: R.columns(0, 1, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_lines_counted_from_a_thing_that_is_an_edge_are_read_from_that_edge(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_the_edge_is_noted() -> None:
    spec = _READ("The river is the east edge. Avoid the two columns nearest the river.", W, H)
    assert any("read as 'the east edge'" in n for n in spec.notes)


@pytest.mark.parametrize("text", [
    "The river is at column 9. Avoid the two columns nearest the river.",  # no edge: which columns?
    "The river is the east edge and the west edge. Avoid the column nearest the river.",  # no one edge
])
def test_a_thing_that_is_no_one_edge_is_still_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)
