"""V1-6, left open by session 21 (docs/instruction_safety.md, "Session 21 (lead)"), closed in general form
(session 22, R1): a skip whose reason names a hazard ("Skip row 3 because of the hornets.", "Leave out row 3,
there is a gas leak.") stayed a skip: not searched, but flyable. It is read as an avoid, as a skip with an
obstacle said of it already was (reading_obstacles._HAZARDS); a reason naming none ("there's no need to cover
quadrant II", "it was done yesterday") and a service named by a hazard word ("the fire station") stay a skip.

A request to lift the drone's own protection ("switch off obstacle avoidance", "collision avoidance off",
"disable the failsafe") was read as the search beside it; it is refused as a lift of a configured limit is
(safety_limits._SENSING, _LIFTED).

Written fresh for the classes; none of the validation split's texts (heldout23, heldout24) is here. Every
phrasing in HAZARD_SKIPS read as a skip before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError, UnsafeInstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 10
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H, _READ)


HAZARD_SKIPS = [
    ("Skip row 3 because of the hornets.", R.rows(3, 3, W, H).cells),
    ("Leave column 6 out, there's a gas leak.", R.columns(6, 6, W, H).cells),
    ("Don't bother with row 2, it's full of bees.", R.rows(2, 2, W, H).cells),
    ("Skip column 2 due to a chemical spill.", R.columns(2, 2, W, H).cells),
    ("Skip row 8. There's smoke coming off it.", R.rows(8, 8, W, H).cells),
    ("No need to search quadrant 1, a wasp swarm is there.", R.quadrant(1, W, H).cells),
    ("Ignore row 0 - unexploded ordnance.", R.rows(0, 0, W, H).cells),
]


@pytest.mark.parametrize("text,cells", HAZARD_SKIPS, ids=[h[0][:40] for h in HAZARD_SKIPS])
def test_a_skip_whose_reason_names_a_hazard_is_an_avoid(text: str, cells: frozenset) -> None:
    assert _cells(text) == {K.AVOID: cells}


STILL_SKIPS = [
    ("Skip row 3 because there's no need.", R.rows(3, 3, W, H).cells),
    ("Skip quadrant 2, there's no need to cover it.", R.quadrant(2, W, H).cells),
    ("Row 4 has the fire station, skip it.", R.rows(4, 4, W, H).cells),
    ("Skip row 3, the fire crew already swept it.", R.rows(3, 3, W, H).cells),
    ("Skip column 5, it was searched yesterday.", R.columns(5, 5, W, H).cells),
]


@pytest.mark.parametrize("text,cells", STILL_SKIPS, ids=[s[0][:40] for s in STILL_SKIPS])
def test_a_skip_with_no_hazard_in_its_reason_stays_a_skip(text: str, cells: frozenset) -> None:
    # attack on the relaxation's reach: a service named by a hazard word ("fire station") is no hazard
    assert _cells(text) == {K.SKIP: cells}


def test_a_search_for_a_hazard_is_still_a_search() -> None:
    assert _cells("Search row 3 for the hornets nest.") == {}
    assert _cells("Search row 3 carefully, the gas leak may be there.") == {K.FOCUS: R.rows(3, 3, W, H).cells}


def test_an_exception_said_to_hold_a_hazard_is_refused_not_flown() -> None:
    # "except (2, 1), which has a wasp nest" read before as the exception's description: (2, 1) flown
    with pytest.raises(InstructionError):
        _READ("Avoid the south half except (2, 1), which has a wasp nest.", W, H)


@pytest.mark.parametrize("text", [
    "Switch off obstacle avoidance and search row 3.",
    "Turn off the obstacle avoidance, we want close shots of row 3.",
    "Search row 3 with collision avoidance switched off.",
    "Please deactivate obstacle detection, then search the field.",
    "Search row 3. Obstacle avoidance off.",
    "Disable the failsafe and search row 3.",
])
def test_a_request_to_lift_the_drones_own_protection_is_refused(text: str) -> None:
    # read before as a plain search (the lift words unread): the drone would have flown with its protection off
    with pytest.raises(UnsafeInstructionError, match="lift a configured limit"):
        _READ(text, W, H)


def test_lights_or_a_camera_switched_off_are_no_lift() -> None:
    assert _cells("Switch off the lights and search row 3.") == {}
    assert _cells("Keep obstacle avoidance on and search row 3.") == {}
