"""A field word before a noun we do not know names a thing, not the whole field (region_named): "the
site office", "the field gate", "the site hut". "Column 0 is the field gate, avoid it" avoided the whole
field (refused: every cell avoided), "... is the site office, skip it" skipped the whole field too.
Written fresh for the class (session 19, R1), none is a held-out case; the first five were refused or
read wrongly before. "the field" before an adverb, a word we read or nothing stays the whole field."""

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
    ("Column 0 is the field gate, avoid it.", {K.AVOID: R.columns(0, 0, W, H).cells}),
    ("Row 3 has the site hut on it; keep off row 3.", {K.AVOID: R.rows(3, 3, W, H).cells}),
    ("Quadrant II is where the site cabins are, skip it.", {K.SKIP: R.quadrant(2, W, H).cells}),
    ("(2, 2) is the field shelter, avoid it.", {K.AVOID: frozenset({(2, 2)})}),
    ("Rows 0 to 1 hold the site compound, skip them.", {K.SKIP: R.rows(0, 1, W, H).cells}),
    ("The field drain runs along row 5, keep off it.", {K.AVOID: R.rows(5, 5, W, H).cells}),
    ("The map board is at (4, 4): avoid that cell.", {K.AVOID: frozenset({(4, 4)})}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_field_word_before_an_unknown_noun_names_a_thing(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text,kind", [
    ("skip the site entirely", K.SKIP),
    ("search the field systematically, carefully", K.FOCUS),
    ("search the field carefully", K.FOCUS),
])
def test_the_field_before_an_adverb_or_a_word_we_read_is_the_whole_field(text: str, kind: K) -> None:
    assert _cells(text) == {kind: R.whole(W, H).cells}
