"""A manner word right after what a thing does is that thing's manner, not the drone's (phrase_others):
"The water is rising fast in the south half; search it carefully" searches the south half carefully (it
was a contradiction: "fast" read as a quick pass of the half). Written fresh for the class (session 19,
R1), none is a held-out case; every READ case was refused before. The drone's own verbs and a manner
after a comma keep their manner."""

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
    ("The water is rising fast in the south half; search it carefully.", {K.FOCUS: R.half("south", W, H).cells}),
    ("Smoke spreading quickly over quadrant IV, avoid it.", {K.AVOID: R.quadrant(4, W, H).cells}),
    ("The river flows fast along column 3, skip it.", {K.SKIP: R.columns(3, 3, W, H).cells}),
    ("The fire is spreading rapidly in quadrant I: stay out of it.", {K.AVOID: R.quadrant(1, W, H).cells}),
    ("the mud dries slowly in rows 2 to 4, skip them", {K.SKIP: R.rows(2, 4, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_manner_after_a_things_verb_is_no_manner_of_the_drone(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text,cells", [
    ("Cover quadrant II, working carefully", {K.FOCUS: R.quadrant(2, W, H).cells}),
    ("the drone flies fast over row 3", {K.RAPID: R.rows(3, 3, W, H).cells}),
    ("search quadrant I, moving slowly", {K.FOCUS: R.quadrant(1, W, H).cells}),
])
def test_the_drones_own_manner_stays(text: str, cells: dict) -> None:
    assert _cells(text) == cells
