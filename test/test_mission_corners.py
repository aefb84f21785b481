"""Mission mode keeps the vehicle on its legs' cells at corners (docs/px4_mission_mode.md):
PX4 stops on every item where the path turns (a hold time), and the leg guard holds a vehicle
inside a cell but so far off its leg's line that PX4's estimate error may put it beyond the
cell. Against the simulated PX4 where a flight is needed."""

from __future__ import annotations

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.mission import TURN_HOLD_S, turns, waypoint_mission
from skypilot.mavlink.mission_guard import INSIDE, LEFT, OUTSIDE, LegGuard, off_legs_by
from skypilot.mavlink.px4 import MAV_CMD_NAV_WAYPOINT
from skypilot.mavlink.watchdog import WatchdogConfig

PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
LAT, LON = 47.397742, 8.545594
M = 1.0 / 111_320.0  # degrees of latitude a metre (near enough for a 20 m field)


def _geo(points_m):
    """(east, north) metres to (lat, lon) near LAT, LON."""
    import math
    return [(LAT + n * M, LON + e * M / math.cos(math.radians(LAT))) for e, n in points_m]


def test_turns_are_the_points_where_the_path_changes_direction():
    # a row east, a corner north, a U back west, a repeated point, a last point
    path = _geo([(1, 1), (3, 1), (5, 1), (5, 3), (3, 3), (3, 3), (1, 3), (1, 5)])
    assert turns(path) == {2, 3, 6}
    assert turns(path[:3]) == set()  # a straight row has none; the ends are not turns
    assert turns(_geo([(1, 1), (3, 1.1), (5, 1.2)])) == set()  # 3 degrees: straight on


def test_every_turn_item_holds_so_px4_stops_on_it_and_straight_items_fly_through():
    path = _geo([(1, 1), (3, 1), (5, 1), (5, 3), (3, 3)])
    items = waypoint_mission(path, 0.8, 0.3, speed_m_s=2.0, turn_hold_s=0.5)
    wps = [it for it in items if it.command == MAV_CMD_NAV_WAYPOINT]
    assert [it.param1 for it in wps] == [0.0, 0.0, 0.5, 0.5, 0.0]
    # a longer hold everywhere stays; without turn holds nothing changes
    assert {it.param1 for it in waypoint_mission(path, 0.8, 0.3, hold_s=1.0, turn_hold_s=0.5)} == {1.0}
    assert {it.param1 for it in waypoint_mission(path, 0.8, 0.3)} == {0.0}


def test_the_leg_guard_holds_a_vehicle_far_off_its_legs_line_inside_the_cells():
    cells = [(0, 0), (1, 0), (2, 0)]
    legs = [((1.0, 1.0), (3.0, 1.0)), ((3.0, 1.0), (5.0, 1.0))]
    assert off_legs_by((3.0, 1.6), legs) == pytest.approx(0.6)
    assert off_legs_by((6.0, 1.0), legs) == pytest.approx(1.0)  # beyond the last point
    assert off_legs_by((3.0, 1.6), []) == 0.0                   # no leg: nothing to be off
    g = LegGuard(0.1, cross_m=0.5)
    assert g.update((3.0, 1.4), cells, 2.0, legs=legs) == INSIDE
    assert g.update((3.0, 1.6), cells, 2.0, legs=legs) == LEFT   # inside the cell, 0.6 m off
    assert g.off_line_m == pytest.approx(0.6) and g.away_m == 0.0
    assert g.update((3.0, 1.7), cells, 2.0, legs=legs) == OUTSIDE  # once
    assert g.update((3.0, 1.2), cells, 2.0, legs=legs) == INSIDE   # back: armed again
    # without legs (the guard before corners were guarded) the same place is inside
    assert LegGuard(0.1).update((3.0, 1.6), cells, 2.0) == INSIDE


def test_the_bridge_uploads_holds_at_the_plans_turns():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0})
    try:
        plan = [(0, 0), (1, 0), (2, 0), (2, 1), (1, 1)]  # a run, a corner, a corner, a run
        assert bridge.submit_plan(plan).ok
        wps = [it for it in bridge._uploaded if it.command == MAV_CMD_NAV_WAYPOINT]
        holds = [it.param1 for it in wps][-len(plan):]
        assert holds == [0.0, 0.0, TURN_HOLD_S, TURN_HOLD_S, 0.0], holds
        assert [it.param1 for it in sim.mission] == [it.param1 for it in bridge._uploaded]
    finally:
        bridge.close()
        sim.stop()


def test_a_vehicle_pushed_off_its_legs_line_inside_the_cell_is_held_and_sent_on(caplog):
    # 0.7 m north of row 0's line (y 1.7 m: still in the row's cells, so the guard of the cells
    # alone never fires): on PX4 SIH the truth was then 0.3-0.5 m further, in the next cell
    sim = start_sim(max_speed_m_s=2.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          progress=WatchdogConfig(timeout_s=30.0, action="land"))
    caplog.set_level("WARNING", logger="skypilot.mavlink.bridge")
    row = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0)]
    try:
        assert bridge.submit_plan(row).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 30.0), bridge.status()
        modes_before = len(sim.mode_changes)
        with sim._lock:
            sim.pos[0] += 0.7  # NED north
        assert wait_until(lambda: "plan complete" in bridge.status().status_text
                          or bool(bridge.status().stalled), 60.0), bridge.status()
        after = [m for _, m in sim.mode_changes[modes_before:]]
        said = [r.getMessage() for r in caplog.records]
        assert after[:2] == ["AUTO.LOITER", "AUTO.MISSION"], (after, said)
        assert any("m off the line of its leg" in m for m in said), said
        assert not bridge.status().stalled and bridge.status().cells_reached == len(row)
    finally:
        bridge.close()
        sim.stop()
