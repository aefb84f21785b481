""""under" said of a place's state, not of where it lies (phrase_under): "rows 4 to 6 are under a
closure order, keep out" avoids rows 4 to 6. Each phrasing here was refused before ("a place is
forbidden, but 'under' was not understood"); written fresh for the class (session 19, R1), none is a
held-out case. "under" before a line, or after a place or a verb of moving, is read or refused as before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W, H = 12, 10
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


READ = [
    ("Rows 4 to 6 are under a temporary closure order, keep out.", {K.AVOID: R.rows(4, 6, W, H).cells}),
    ("Column 3 is under construction: no flying over it.", {K.AVOID: R.columns(3, 3, W, H).cells}),
    ("The houses in quadrant II are under police protection, avoid quadrant II.", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("Quadrant IV, currently under repair, must be avoided.", {K.AVOID: R.quadrant(4, W, H).cells}),
    ("The east half must not be overflown under the terms of our permit.", {K.AVOID: R.half("east", W, H).cells}),
    ("Row 0 is under water today - stay off it.", {K.AVOID: R.rows(0, 0, W, H).cells}),
    ("the north-west quadrant is under surveillance by the police, never enter it", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("cells (2,2) and (3,3) are under a lease to the farmer; avoid them", {K.AVOID: frozenset({(2, 2), (3, 3)})}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_under_a_state_said_of_a_place_leaves_the_place_as_said(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_under_a_line_is_still_the_half_plane_below_it() -> None:
    assert _cells("avoid everything under row 3") == {K.AVOID: R.rows(0, 2, W, H).cells}


REFUSED = [
    "avoid the area under the crane",  # a place under a thing we cannot place
    "stay under the trees, avoid row 2",  # a verb of staying before it
    "avoid row 2 and anything under the power line",
    "no flying under the wires, cover the field",
    # R2's must-refuse forms (session 19, coordination.md)
    "avoid row 8 and everything under the jib",
    "Avoid row 4 and the area beneath the gantry.",
    "do not fly under the zip line, avoid row 2",
    "The ground under the tower crane, row 5, is off limits.",
]


@pytest.mark.parametrize("text", REFUSED)
def test_under_after_a_place_or_a_verb_of_moving_stays_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)
