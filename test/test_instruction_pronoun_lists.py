"""A pronoun after a coordinated list of places stands for the whole list (issue 22, safety).

"do not search row 5 and row 6 and never enter it" avoids both rows: the phrase split used to
give "row 6" to the prohibition, "it" stood for row 6 alone and row 5 was only skipped (the
guard then refused). Places joined by different actions keep their own actions.
"""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.mission import DirectiveKind as K

N = 16


def _avoided(text: str) -> frozenset:
    return parse_instruction(text, N, N).avoid_cells()


@pytest.mark.parametrize("text,places", [
    ("do not search row 5 and row 6 and never enter it", [R.rows(5, 6, N, N)]),
    ("do not search row 5 and row 6, and never enter them", [R.rows(5, 6, N, N)]),
    ("Skip column 2 and column 4 and keep away from them", [R.columns(2, 2, N, N), R.columns(4, 4, N, N)]),
    ("leave out column 3 and column 7 and keep off them", [R.columns(3, 3, N, N), R.columns(7, 7, N, N)]),
    ("skip (2,2), (3,3) and (4,4) and never overfly them", [R.cells_region([(2, 2), (3, 3), (4, 4)], N, N)]),
    ("do not survey row 9 and row 10, and stay out of them", [R.rows(9, 10, N, N)]),
    ("don't bother with quadrant 1 and quadrant 2 and keep clear of them", [R.half("north", N, N)]),
    ("skip column 0 and column 15 and never fly there", [R.columns(0, 0, N, N), R.columns(15, 15, N, N)]),
])
def test_a_pronoun_after_a_list_forbids_every_place_of_the_list(text: str, places: list[R.Region]) -> None:
    want = frozenset().union(*(p.cells for p in places))
    assert _avoided(text) == want


def test_places_with_actions_of_their_own_keep_them() -> None:
    s = parse_instruction("skip row 5 and never enter row 6, keep off it", N, N)
    assert s.kind_at((3, 5)) is K.SKIP and s.kind_at((3, 6)) is K.AVOID


def test_a_list_searched_then_forbidden_by_pronoun_is_refused() -> None:
    with pytest.raises(InstructionError, match="contradiction"):
        parse_instruction("search row 5 and row 6 and never enter it", N, N)
