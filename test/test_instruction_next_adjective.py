""""next" before a noun we do not know is an adjective, not the order word "then" (phrase_lex):
"Row 3 belongs to the farm next door, avoid it" avoids row 3 (the "then" split the sentence before its
pronoun: "avoid what?"). Written fresh for the class (session 19, R1), none is a held-out case; the
first four were refused before, the last three read the same before and after. "next" before a verb,
a place or a comma stays an order ("search row 3, next row 4")."""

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
    ("Row 3 belongs to the farm next door, avoid it.", {K.AVOID: R.rows(3, 3, W, H).cells}),
    ("Quadrant II is the next-door garden, stay out of it.", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("The east half is the school next door, so never fly over it.", {K.AVOID: R.half("east", W, H).cells}),
    ("column 7 is the next door paddock with horses keep the drone off it", {K.AVOID: R.columns(7, 7, W, H).cells}),
    ("Rows 0 to 2 are the neighbour's next door; do not enter them.", {K.AVOID: R.rows(0, 2, W, H).cells}),
    ("The kids next door play in quadrant IV, stay away from there.", {K.AVOID: R.quadrant(4, W, H).cells}),
    ("(3, 3) is next week's dig site, skip it.", {K.SKIP: frozenset({(3, 3)})}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_next_before_a_noun_is_no_order(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_next_before_a_place_or_a_verb_is_still_an_order() -> None:
    spec = _READ("search row 3, next row 4", W, H)
    assert [(d.region.cells, d.order) for d in spec.directives] == [
        (R.rows(3, 3, W, H).cells, 0), (R.rows(4, 4, W, H).cells, 1)]
    spec = _READ("search row 3. next, search row 5 carefully", W, H)
    assert [d.order for d in spec.directives] == [0, 1]
