"""Coordinates said by their axes' names in words (region_axis_names): "X-ray seven, Yankee one" (the
phonetic alphabet) and "x equals five, y equals two" are the cell. Before, "Yankee one" was a call sign
and "X-ray" unread ("avoid what?"), "x equals four" unread beside the avoid (refused). Written fresh for
the class (session 19, R1), none is a held-out case; every READ case was refused before. A radio word
before a number with no other axis said near it stays a call sign."""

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
    ("The cell at x equals five, y equals two is a wasp nest; stay off it.", {K.AVOID: frozenset({(5, 2)})}),
    ("avoid x equals four, y equals two", {K.AVOID: frozenset({(4, 2)})}),
    ("Fallen tree at X-ray seven, Yankee one. Keep clear.", {K.AVOID: frozenset({(7, 1)})}),
    ("avoid x-ray two yankee three", {K.AVOID: frozenset({(2, 3)})}),
    ("search X-ray niner, Yankee one-one carefully", {K.FOCUS: frozenset({(9, 11)})}),
    ("Yankee five, X-ray three: a fuel drum, avoid it", {K.AVOID: frozenset({(3, 5)})}),
    ("skip the square where x equal to 6 and y equal to 0", {K.SKIP: frozenset({(6, 0)})}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_cell_said_by_its_axes_names_in_words_is_that_cell(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text,cells", [
    ("Sierra Two to drone: avoid row 3", {K.AVOID: R.rows(3, 3, W, H).cells}),
    ("Yankee Two, search quadrant I carefully", {K.FOCUS: R.quadrant(1, W, H).cells}),
])
def test_a_radio_word_with_no_other_axis_stays_a_call_sign(text: str, cells: dict) -> None:
    assert _cells(text) == cells
