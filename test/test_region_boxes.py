"""A box named by a noun of one place and the lines of both axes (region_boxes): "the rectangle columns 2
to 4, rows 1 to 3" is the block where they cross. "rectangle" / "box" were refused ("a rectangle needs two
corners"), "block" / "area" / "section" read as both bands, every cell of each. Written fresh for the
class (session 19, R1), none is a held-out case; every READ case fails on the reader before it. Without
the noun, a line list stays two places."""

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


def _box(x0: int, y0: int, x1: int, y1: int) -> frozenset:
    return R.rectangle((x0, y0), (x1, y1), W, H).cells


READ = [
    ("the box columns 2-4, rows 1-3: avoid", {K.AVOID: _box(2, 1, 4, 3)}),
    ("avoid the rectangle columns 2 to 4, rows 1 to 3", {K.AVOID: _box(2, 1, 4, 3)}),
    ("search the block rows 5-7, columns 0-2 carefully", {K.FOCUS: _box(0, 5, 2, 7)}),
    ("Area columns 6-8, rows 6-8 is off limits.", {K.AVOID: _box(6, 6, 8, 8)}),
    ("the box covering columns 8-9, rows 0-1 must be avoided", {K.AVOID: _box(8, 0, 9, 1)}),
    ("Skip the section rows 9 to 11, columns 9 to 11, already done.", {K.SKIP: _box(9, 9, 11, 11)}),
    ("quick pass over the patch columns 0-1, rows 10-11", {K.RAPID: _box(0, 10, 1, 11)}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_box_noun_before_lines_of_both_axes_is_the_block_where_they_cross(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text,cells", [
    ("skip column 0, rows 7 to 9 is restricted", {K.SKIP: R.columns(0, 0, W, H).cells - R.rows(7, 9, W, H).cells,
                                                  K.AVOID: R.rows(7, 9, W, H).cells}),
    ("avoid the area columns 2 to 4", {K.AVOID: R.columns(2, 4, W, H).cells}),
])
def test_lines_without_a_box_noun_or_of_one_axis_stay_lines(text: str, cells: dict) -> None:
    assert _cells(text) == cells
