""""the full length of the field" said of a line adds nothing to the place (phrase_extent): "Column 3 runs
the whole length of the field, avoid it" avoids column 3. "the field" in it was the whole field: every
cell avoided, refused. Written fresh for the class (session 19, R1), none is a held-out case; each READ
case but the fourth (the span before its line, read past as before) was refused before. With no place
before it the field stays the place."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


READ = [
    ("Column 3 runs the whole length of the field, avoid it.", {K.AVOID: R.columns(3, 3, W, H).cells}),
    ("Row 2, the full width of the field, is a hedge: keep off.", {K.AVOID: R.rows(2, 2, W, H).cells}),
    ("The flight line is x from 10 to 11, the full length of the field. Keep well away from it.",
     {K.AVOID: R.columns(10, 11, W, H).cells}),
    ("A pipeline crosses the entire width of the site along row 7; never fly over row 7.",
     {K.AVOID: R.rows(7, 7, W, H).cells}),
    ("columns 0 and 1 are a wall the whole length of the map so stay off them", {K.AVOID: R.columns(0, 1, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_the_length_of_the_field_said_of_a_line_adds_nothing(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_with_no_place_before_it_the_field_is_the_place() -> None:
    assert _cells("fly the full length of the field quickly") == {K.RAPID: R.whole(W, H).cells}
