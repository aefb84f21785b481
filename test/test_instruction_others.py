"""Task and hazard words that are no order to the drone (phrase_others, spelling.agent_noun): a crew
named by its task ("survey team"), a thing that sweeps or covers a place, people named by what they
do ("the kite surfers"), "do the needful", a hazard for someone else ("too steep for the walkers").
Each was refused as "it asks both to avoid and to fly there", or searched where it was forbidden."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import ContradictionError, InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 10
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


Q3 = R.quadrant(3, W, H).cells
READ = [
    ("Search team report: quadrant 3 is a no-go, the ground is burning.", {K.AVOID: Q3}),
    ("Bird survey team asks: avoid the south-west quarter, search the rest carefully.",
     {K.AVOID: Q3, K.FOCUS: R.whole(W, H).cells - Q3}),
    ("The irrigation boom sweeps over rows 2 to 3 all morning, keep the drone out of there.",
     {K.AVOID: R.rows(2, 3, W, H).cells}),
    ("The radar beam scans across column 8, stay clear of it.", {K.AVOID: R.columns(8, 8, W, H).cells}),
    ("Keep off row 1, the kite surfers are there.", {K.AVOID: R.rows(1, 1, W, H).cells}),
    ("Keep off row 1, the hikers are there.", {K.AVOID: R.rows(1, 1, W, H).cells}),
    ("Please do the needful and keep clear of quadrant 2.", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("The ridge north of row 7 is too steep for the walkers, so search it carefully from the air.",
     {K.FOCUS: R.rows(8, 9, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_task_or_hazard_word_of_someone_else_is_no_order_to_the_drone(text: str, cells: dict) -> None:
    assert _cells(text) == cells


KEPT = [
    ("The drone sweeps quadrant 2 carefully, avoid row 9.",
     {K.FOCUS: R.quadrant(2, W, H).cells - R.rows(9, 9, W, H).cells, K.AVOID: R.rows(9, 9, W, H).cells}),
    ("Row 5 is too steep for the drone, keep off it.", {K.AVOID: R.rows(5, 5, W, H).cells}),
    ("Column 2 is too windy, avoid it.", {K.AVOID: R.columns(2, 2, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", KEPT, ids=[r[0][:40] for r in KEPT])
def test_the_drones_own_task_and_hazard_words_are_read_as_before(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "Avoid quadrant 1 and search it carefully.",
    "Search team: avoid quadrant 3 and search quadrant 3.",
])
def test_a_real_contradiction_is_still_refused(text: str) -> None:
    with pytest.raises(ContradictionError):
        _READ(text, W, H)


def test_a_hazard_for_the_walkers_that_is_also_a_danger_is_still_refused_by_the_guard() -> None:
    """"dangerous" is a prohibition to the guard, whoever it is said of: no reading without an avoid."""
    with pytest.raises(InstructionError):
        _READ("Row 4 is too dangerous for the walkers, so search it carefully.", W, H)


@pytest.mark.parametrize("text,cells", [
    ("Cells (1,1) and (3,1): fox dens. Keep out.", {K.AVOID: frozenset({(1, 1), (3, 1)})}),
    ("Cell (4,4): the old lion dens. Avoid it.", {K.AVOID: frozenset({(4, 4)})}),
    ("Row 2 has otter dens, keep off it.", {K.AVOID: R.rows(2, 2, W, H).cells}),
])
def test_an_english_plural_is_no_typo_of_another_word(text: str, cells: dict) -> None:
    """"dens" (of den) was corrected to "dense" (a careful search): an English word is corrected
    only into an inflection of its own base."""
    assert _cells(text) == cells


def test_real_typos_are_still_corrected() -> None:
    assert _cells("serch colums 5-7 twise pls") == {K.FOCUS: R.columns(5, 7, W, H).cells}
