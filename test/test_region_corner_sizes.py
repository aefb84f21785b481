"""A corner block whose size is said apart from "block in the corner" (regions._read_lead,
region_base.block_size, region_blocks): the size in brackets after the corner ("the NW corner (a 3 by
3)", "(4x4)"), with its unit after each number ("three cells by three", "two squares by two squares",
"5 cells by 5 cells"), after "corner block" ("the south-east corner block, 3 by 3"), a "corner block"
placed after its size ("the 2x2 corner block in the north east"), and "the 2 by 2 block there" after the
corner was said. Before, these were refused ("which corner is the 3 by 3 block in?", an unread number
beside an avoid) or, worse, read as the whole quarter with the size dropped ("the south-west corner,
four cells by four, ... look there carefully": focus quadrant III).

Written fresh for the class (session 21, R1): the validation split's misses (heldout21, heldout22) were
read for their class only, none of their texts is here. Every phrasing in READ read otherwise before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


def _block(corner: str, n: int) -> frozenset:
    return R.corner_block(corner, n, n, W, H).cells


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


READ = [
    ("avoid the NW corner (a 3 by 3)", {K.AVOID: _block("nw", 3)}),
    ("the north-west corner, three cells by three, is a bog; skip it", {K.SKIP: _block("nw", 3)}),
    ("the top-left corner, two squares by two squares, has a greenhouse, keep off it", {K.AVOID: _block("nw", 2)}),
    ("Search the north-east corner (4x4) carefully", {K.FOCUS: _block("ne", 4)}),
    ("the south-west corner, four cells by four, is where the pens are; look there carefully",
     {K.FOCUS: _block("sw", 4)}),
    ("avoid the south-east corner block, 3 by 3", {K.AVOID: _block("se", 3)}),
    ("keep off the 2x2 corner block in the north east", {K.AVOID: _block("ne", 2)}),
    ("Hives stand in the south-east corner; keep off the 2 by 2 block there.", {K.AVOID: _block("se", 2)}),
    ("quick pass over the NE corner, 5 cells by 5 cells", {K.RAPID: _block("ne", 5)}),
    ("the north-east corner: 3 cells by 3, keep out", {K.AVOID: _block("ne", 3)}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_corner_blocks_size_said_apart_is_that_block(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "avoid the north-west corner (3 by 3) and the 2 by 2 block",  # the second block's corner is not said
    "avoid the north-west corner, 3 cells",  # half a size beside an avoid
    "A mast stands at (5, 5); keep off the 3 by 3 block there",  # "there" is the mast's cell, no corner
    "Hives stand in the south-east corner, and a mast at (5,5); keep off the 2 by 2 block there.",
])
def test_a_block_whose_corner_is_not_told_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


def test_the_size_said_in_the_usual_order_reads_as_before() -> None:
    assert _cells("search the north-west corner, 3 by 3, carefully") == {K.FOCUS: _block("nw", 3)}
    assert _cells("avoid the 3 by 3 square in the NW corner") == {K.AVOID: _block("nw", 3)}
