"""Mission mode: the last stretch of a long leg into an edge turn is flown slower (``mission_speed``,
issue 21). On PX4 SIH PX4's velocity integrator, wound up against SIH's drag on the demo's 16 m
row, carried the vehicle 0.77-1.31 m past the set-back first turn (s21); the simulated PX4 with its
velocity loop (``sim_velocity_loop``) does the same, and the flight test here fails on the bridge
without the slow stretch (farthest east 19.43 m, the test's bound 19.3 m)."""

from __future__ import annotations

import math

import pytest
from test_mavlink_support import ready_sim, start_bridge, wait_until

from skypilot.mavlink.mission import waypoint_mission
from skypilot.mavlink.mission_legs import MissionLegs, mission_legs
from skypilot.mavlink.mission_numbers import MissionNumbers
from skypilot.mavlink.mission_speed import SLOW_SPEED_M_S, slow_edge_turns
from skypilot.mavlink.px4 import MAV_CMD_DO_CHANGE_SPEED, MAV_CMD_NAV_WAYPOINT
from skypilot.sim.sim_velocity_loop import VelocityLoop

FIELD = {(x, y) for x in range(10) for y in range(10)}  # the sample field's 20 m x 20 m, 2 m cells
# the demo's first row: east along row 0 to the east edge (16 m from (1, 0)), then north
ROW = [(x, 0) for x in range(10)] + [(9, 1), (9, 2), (9, 3), (8, 3)]


def centres(cells):
    return [(2.0 * x + 1.0, 2.0 * y + 1.0) for x, y in cells]


def test_the_long_row_into_the_edge_is_split_six_metres_before_the_turn():
    plan = centres(ROW)
    legs = mission_legs(plan, straight=True)
    assert legs.ends == (0, 1, 9, 12, 13)
    slowed = slow_edge_turns(plan, legs, FIELD, 2.0)
    # (13, 1) is 6 m before the corner (19, 1): a straight-on waypoint of its own, the corner slowed
    assert slowed.legs.ends == (0, 1, 6, 9, 12, 13) and plan[6] == (13.0, 1.0)
    assert slowed.slowed == {3}
    assert slowed.speeds(2.0) == [2.0, 2.0, 2.0, SLOW_SPEED_M_S, 2.0, 2.0]
    assert slowed.speeds(0.5) == [0.5] * 6  # never faster than cruise


def test_only_long_legs_into_short_room_are_slowed():
    # the cell beyond the turn is the plan's: room enough, nothing split
    inner = centres([(x, 0) for x in range(9)] + [(8, 1), (8, 2)])
    legs = mission_legs(inner, straight=True)
    assert slow_edge_turns(inner, legs, FIELD, 2.0).legs == legs
    # beyond it an obstacle (not a free cell): as at the edge
    assert slow_edge_turns(inner, legs, FIELD - {(9, 0)}, 2.0).slowed
    # a 10 m leg to the edge: not a long one
    short = centres([(x, 0) for x in range(4, 10)] + [(9, 1), (9, 2)])
    legs = mission_legs(short, straight=True)
    assert slow_edge_turns(short, legs, FIELD, 2.0).slowed == frozenset()
    # straight on at the end of the plan: no turn, nothing slowed
    straight = centres([(x, 0) for x in range(10)])
    assert slow_edge_turns(straight, mission_legs(straight, True), FIELD, 2.0).slowed == frozenset()
    with pytest.raises(ValueError, match="must be positive"):
        slow_edge_turns(straight, MissionLegs((0, 9)), FIELD, 2.0, stretch_m=0.0)


def test_the_mission_says_the_slow_speed_before_the_corner_and_cruise_after_it():
    geo = [(47.0 + y * 1e-5, 8.0 + x * 1e-5) for x, y in centres(ROW)]
    slowed = slow_edge_turns(centres(ROW), mission_legs(centres(ROW), True), FIELD, 2.0)
    points = [geo[i] for i in slowed.legs.ends]
    items = waypoint_mission(points, 3.0, 0.3, speed_m_s=2.0, speeds=slowed.speeds(2.0))
    layout = [(it.command, it.param2 if it.command == MAV_CMD_DO_CHANGE_SPEED else None) for it in items]
    wp, do = MAV_CMD_NAV_WAYPOINT, MAV_CMD_DO_CHANGE_SPEED
    assert layout == [(do, 2.0), (wp, None), (wp, None), (wp, None), (do, SLOW_SPEED_M_S), (wp, None),
                      (do, 2.0), (wp, None), (wp, None)]
    numbers = MissionNumbers.of(items)
    assert numbers.waypoint_seqs == (1, 2, 3, 5, 7, 8)
    # in flight from waypoint 1: its speed is said again right before it, and that item is current
    again = waypoint_mission(points, 3.0, 0.3, speed_m_s=2.0, speeds=slowed.speeds(2.0),
                             current_waypoint=1, restate_speed=True)
    assert [(it.seq, it.command, it.current) for it in again[:4]] == [(0, do, 0), (1, wp, 0), (2, do, 1), (3, wp, 0)]
    assert MissionNumbers.of(again).seq(1) == 3
    from_0 = waypoint_mission(points, 3.0, 0.3, speed_m_s=2.0, current_waypoint=0, restate_speed=True)
    assert [it.current for it in from_0[:2]] == [1, 0]  # the first DO_CHANGE_SPEED is current


def _fly_the_row() -> tuple[float, list, object]:
    """The row on the simulated PX4 with its velocity loop: SIH's truth's farthest east, the
    truth samples outside the plan's cells, the bridge's status at the end."""
    sim = ready_sim(max_speed_m_s=4.0, max_climb_m_s=2.0)
    sim.velocity_loop = VelocityLoop()
    bridge = start_bridge(sim, "mission", param_check="off", altitude_m=1.0, height_policy="off",
                          limits={"max_speed_m_s": 2.0}, offboard_warmup_s=1.0)
    far, outside = -math.inf, []
    try:
        assert bridge.submit_plan(ROW).ok
        frame = bridge._frame.field
        assert bridge.start().ok

        def watch() -> bool:
            nonlocal far
            snap = sim.snapshot()
            n, e, _ = snap["truth_ned"]
            far = max(far, e)
            if frame.enu_to_cell(e, n) not in ROW and snap["pos_ned"][2] < -0.5:
                outside.append((e, n))
            return bool(snap["mission_done"])
        assert wait_until(watch, 60.0), bridge.status()
        # (the last MISSION_ITEM_REACHED may reach the bridge after the sim's mission is done)
        wait_until(lambda: bridge.status().cells_reached == len(ROW), 5.0)
        return far, outside, bridge.status()
    finally:
        bridge.close()
        sim.stop()


def test_the_simulated_px4_with_its_velocity_loop_stays_off_the_edge_at_the_slowed_turn():
    far, outside, status = _fly_the_row()
    # the corner set back to (18.5, 1) (mission_setback) and flown slow: 19.14 m on an idle machine;
    # without the slow stretch 19.43 m (0.93 m past the line; PX4 SIH s21: 0.77-1.31 m)
    assert far < 19.3, far
    assert not outside, outside[:5]
    assert status.cells_reached == len(ROW)


def test_the_velocity_loop_winds_up_against_drag_and_pushes_on_when_the_setpoint_stops():
    loop = VelocityLoop()
    for _ in range(2000):  # 40 s at 2 m/s east (50 Hz): the integral settles (P / I = 4.5 s)
        loop.step((2.0, 0.0), 0.02)
    assert loop.integral[0] == pytest.approx(1.5, abs=0.05)  # the drag at 2 m/s
    for k in range(1, 34):  # the setpoint brakes at 3 m/s^2 (PX4's MPC_ACC_HOR) to a stop
        loop.step((max(0.0, 2.0 - 3.0 * 0.02 * k), 0.0), 0.02)
    moved = 0.0
    for _ in range(50):  # and holds it for 1 s: the vehicle goes on (PX4 SIH: 0.5 m/s for a second)
        loop.step((0.0, 0.0), 0.02)
        moved += loop.velocity[0] * 0.02
    assert 0.3 < moved < 1.0, moved
    with pytest.raises(ValueError, match="must be >= 0"):
        VelocityLoop(i_gain=-1.0)


@pytest.mark.xfail(strict=False, reason="known defect (P1 s22, open): a replan from the vehicle's own first cell "
                   "then runs BridgePlanStart._skip_own_cell, whose MISSION_SET_CURRENT to waypoint 1's own item "
                   "skips the speed said again before it whenever PX4 has not yet run that DO item (a race: ~1 in 6 "
                   "here); the fix (set-current to MissionNumbers.start_seq(1), the wait accepting the item after) "
                   "came at the 12:40 freeze and was not flown")
def test_a_replan_on_the_slow_stretch_flies_on_at_cruise():
    # PX4 keeps the speed in force across an upload in flight (no speed item replayed): without the
    # speed said again the new mission would fly on at the slow stretch's speed to its end
    sim = ready_sim(max_speed_m_s=4.0, max_climb_m_s=2.0)
    bridge = start_bridge(sim, "mission", param_check="off", altitude_m=1.0, height_policy="off",
                          limits={"max_speed_m_s": 2.0}, offboard_warmup_s=1.0)
    try:
        assert bridge.submit_plan(ROW).ok
        frame = bridge._frame.field
        assert bridge.start().ok
        assert wait_until(lambda: sim.speed_override == pytest.approx(SLOW_SPEED_M_S), 40.0), sim.speed_override
        n, e, _ = sim.snapshot()["pos_ned"]
        cell = frame.enu_to_cell(e, n)
        assert cell[1] == 0 and 5 <= cell[0] <= 8, cell
        out = bridge.submit_plan([(x, 0) for x in range(cell[0], 10)] + [(9, 1), (9, 2)])
        assert out.ok, (out.message, cell, sim.snapshot()["pos_ned"])
        mission = sim.snapshot()["mission"]
        current = [it for it in mission if it.current]
        assert len(current) == 1 and current[0].command == MAV_CMD_DO_CHANGE_SPEED and current[0].param2 == 2.0
        assert wait_until(lambda: sim.speed_override == pytest.approx(2.0), 10.0), sim.speed_override
        assert wait_until(lambda: bool(sim.snapshot()["mission_done"]), 40.0), bridge.status()
    finally:
        bridge.close()
        sim.stop()
