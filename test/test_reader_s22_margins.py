"""V1-9, left open by session 21 (docs/instruction_safety.md, "Session 21 (lead)"), closed in general form
(session 22, R1): a distance said as a bare count after an avoid ("Avoid the pylon at (5, 5). Keep 2 away.")
dropped the 2, the pylon's cell alone avoided. A count straight before "away" / "clear" / "off" in a keep-away
order is now its margin in cells (phrase_lex._keep_away: the field is counted in cells, and a count read as
cells is never a smaller margin than the same count of metres); a count said as a distance with no verb
("Two either side.", "2 all round", "Give it 2.", "Keep back 2.") in the sentence after an avoid, or in it, is
refused (reading_no_shape.counted_distance; asides: such a count is no count of things).

Written fresh for the class; none of the validation split's texts (heldout23, heldout24) is here. Every
phrasing in MARGINS and REFUSED read the hazard's cell alone before (22 of the 31 tests here and in
test_reader_s22_hazard_reasons.py fail on a598971)."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 10
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H, _READ)


def _around(x: int, y: int, n: int) -> frozenset:
    return R.grow(R.cell((x, y), W, H), n, W, H).cells


MARGINS = [
    ("Avoid the pylon at (5, 5). Keep 2 away.", _around(5, 5, 2)),
    ("Never fly over the mast at (4, 6). Stay two clear.", _around(4, 6, 2)),
    ("Keep 1 clear of (2, 7), there's a crane.", _around(2, 7, 1)),
    ("Stay at least 3 away from the tower at (6, 3).", _around(6, 3, 3)),
    ("Avoid (3, 3). Keep two away from it, the ground crew are there.", _around(3, 3, 2)),
    ("The antenna is at (7, 7): stay 1 off it.", _around(7, 7, 1)),
    ("Keep the drone 2 clear of cell (1, 8).", _around(1, 8, 2)),
]


@pytest.mark.parametrize("text,cells", MARGINS, ids=[m[0][:40] for m in MARGINS])
def test_a_bare_count_in_a_keep_away_order_is_its_margin_in_cells(text: str, cells: frozenset) -> None:
    assert _cells(text) == {K.AVOID: cells}


REFUSED = [
    "Avoid the pylon at (5, 5). Two either side.",
    "Avoid the mast at (4, 4), two either side.",
    "Keep off (6, 2). 1 all round, please.",
    "Avoid (5, 5). Give it 2.",
    "Never overfly the transmitter at (2, 2). Keep back 2.",
    "Avoid (5, 5). Keep off it, 2 either side.",
    "Avoid the mast at (2, 2) and the tower at (7, 7). Give each 1 all round.",
]


@pytest.mark.parametrize("text", REFUSED, ids=[t[:40] for t in REFUSED])
def test_a_count_said_as_a_distance_with_no_verb_is_refused_not_dropped(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


def test_counts_that_name_no_distance_read_as_before() -> None:
    # attack on the new refusal: a count of places, people or passes after an avoid is no distance
    assert _cells("Avoid (5, 5). Keep off all three.") == {K.AVOID: _around(5, 5, 0)}
    assert _cells("Avoid the pylon at (5, 5). Two of us are on site.") == {K.AVOID: _around(5, 5, 0)}
    assert _cells("Two hikers were seen in row 3. Avoid (5, 5). Search row 3.") == {K.AVOID: _around(5, 5, 0)}
    assert _cells("Avoid (5, 5). Keep 2 cells away.") == {K.AVOID: _around(5, 5, 2)}


def test_a_distance_in_metres_is_still_refused() -> None:
    with pytest.raises(InstructionError, match="is not read"):
        _READ("Avoid (5, 5). Keep 20 m away.", W, H)


def test_a_bare_count_with_no_place_to_keep_from_is_refused() -> None:
    with pytest.raises(InstructionError):
        _READ("Search rows 1 to 3. Keep 2 away.", W, H)
