"""Mission mode flies a plan's straight runs as one item each (mission_legs.py): which items are
uploaded, which plan points count as reached, and a flight on the simulated PX4 with both
settings (one item per point: the old bridge)."""

from __future__ import annotations

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.mission_legs import LegProgress, MissionLegs, mission_legs
from skypilot.mavlink.px4 import MAV_CMD_NAV_WAYPOINT

RANGE_REFERENCE = {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}
PRODUCT = {"estimator_startup_s": 0.0, "params": RANGE_REFERENCE}
# a run of five cells east, a corner, two cells north, a corner, two cells west
PLAN = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (4, 1), (4, 2), (3, 2), (2, 2)]


def centres(cells, res=2.0):
    return [(res * x + res / 2, res * y + res / 2) for x, y in cells]


def test_an_item_at_the_end_of_each_straight_run_after_the_first_two_points():
    legs = mission_legs(centres(PLAN), straight=True)
    assert legs.ends == (0, 1, 4, 6, 8)
    assert mission_legs(centres(PLAN), straight=False).ends == tuple(range(len(PLAN)))
    assert mission_legs(centres(PLAN[:2]), straight=True).ends == (0, 1)
    # a turn back on itself ends a run; a repeated point stays in it
    pts = centres([(0, 0), (1, 0), (2, 0), (2, 0), (3, 0), (2, 0), (1, 0)])
    assert mission_legs(pts, straight=True).ends == (0, 1, 4, 6)
    # sub-cell points off the run's line end it
    pts = [(1.0, 1.0), (3.0, 1.0), (5.0, 1.0), (5.5, 1.2), (7.0, 1.0)]
    assert mission_legs(pts, straight=True).ends == (0, 1, 2, 3, 4)


def test_legs_name_their_plan_points_and_spans_clip_to_the_items():
    legs = MissionLegs((0, 1, 4, 6, 8))
    assert list(legs.points(0)) == [0] and list(legs.points(2)) == [2, 3, 4]
    assert list(legs.points(5)) == [] and list(legs.points(-1)) == []
    assert list(legs.span(1, 3)) == [1, 2, 3, 4, 5, 6]
    assert list(legs.span(-1, 9)) == list(range(9))
    assert list(MissionLegs().span(0, 1)) == []


def test_points_on_a_leg_count_as_the_vehicle_passes_them_and_all_of_it_once_reached():
    plan = centres(PLAN)
    progress = LegProgress(mission_legs(plan, straight=True), first_point=1)  # point 0: an anchor
    progress.item_reached(0)
    progress.item_reached(1)
    assert progress.count == 1  # the anchor is not the plan's
    # flying item 2 (points 2, 3, 4: x 5, 7, 9 m on y 1 m): at x 7.2 m, 0.4 m off the line
    assert progress.passing(2, plan, (7.2, 1.4), 0.3, 1.0)
    assert progress.reached >= {2, 3} and 4 not in progress.reached and progress.count == 3
    assert not progress.passing(2, plan, (7.3, 1.4), 0.3, 1.0)  # nothing more
    assert not progress.passing(2, plan, (9.0, 1.0), 0.3, 1.0) and 4 not in progress.reached  # the end: PX4 says
    progress.item_reached(2)
    assert progress.count == 4
    assert not progress.passing(0, plan, (1.0, 1.0), 0.3, 1.0)  # item 0 has no leg before it


@pytest.mark.parametrize("straight", [True, False], ids=["straight-legs", "item-per-cell"])
def test_a_mission_of_straight_runs_uploads_their_ends_and_flies_every_cell(straight):
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          mission_straight_legs=straight)
    counts = []
    bridge.on_progress.append(lambda st: counts.append((st.mission_current, st.cells_reached)))
    try:
        assert bridge.submit_plan(PLAN).ok
        waypoints = [it for it in sim.mission if it.command == MAV_CMD_NAV_WAYPOINT]
        # the vehicle is in (0, 0), the plan's first cell: no anchor
        assert len(waypoints) == (5 if straight else len(PLAN)), len(waypoints)
        assert bridge.start().ok
        assert wait_until(lambda: "plan complete" in bridge.status().status_text
                          or bool(bridge.status().stalled), 60.0), bridge.status()
        assert not bridge.status().stalled
        assert bridge.status().cells_reached == len(PLAN)
        if straight:  # cells (1, 0)..(3, 0) counted while item 3 (to (4, 0)) was flown
            assert any(seq == 3 and n >= 3 for seq, n in counts), counts
    finally:
        bridge.close()
        sim.stop()
