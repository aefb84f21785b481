"""Mission mode's acceptance radius at right-angle turns (``mission_turns``, issue 21 item 3): PX4
plans the speed through a turn item from its radius (0.67 m/s at 0.3 m, 1.10 at 0.8); the radius
grows only where the cut of the corner stays in the corner's cell."""

from __future__ import annotations

import math

import pytest
from test_mavlink_support import ready_sim, start_bridge, wait_until

from skypilot.mavlink.bridge_types import BridgeConfig
from skypilot.mavlink.mission_turns import acceptance_radii, turn_angle_deg
from skypilot.validation import ValidationError


def centres(cells):
    return [(2.0 * x + 1.0, 2.0 * y + 1.0) for x, y in cells]


def test_right_angle_turns_and_straight_on_items_get_the_turn_radius_and_nothing_else_does():
    # anchor (0, 0), east to (3, 0), north to (3, 2), west to (1, 2), back east to (2, 2) (a reversal)
    pts = centres([(0, 0), (3, 0), (3, 2), (1, 2), (2, 2)])
    # the reversal (1, 2) follows a turn: raised to it (else PX4 is off track, s19 m3); the last item
    # follows the reversal, on its line: base
    assert acceptance_radii(pts, 0.3, 0.8, 2.0) == [0.3, 0.8, 0.8, 0.8, 0.3]
    assert acceptance_radii(pts, 0.3, 0.0, 2.0) == [0.3] * 5  # off
    # an item after a turn is raised to the turn's radius, the last one too: PX4 would be "off track"
    # there (farther off the new leg than its radius) and fly for the corner first (s19 m3, m7)
    # and a straight-on item gets it too (s21 m1, m5: with 0.3 m PX4 judged the vehicle 0.3-0.55 m behind
    # the previous item "previous in front" and crawled back to it; passing 0.31 m beside it, never took it
    # and turned back, "target behind", looping out of the field)
    straight_on = centres([(0, 0), (1, 0), (3, 0), (3, 2), (3, 4), (5, 4)])
    assert acceptance_radii(straight_on, 0.3, 0.8, 2.0) == [0.3, 0.8, 0.8, 0.8, 0.8, 0.8]
    # where the next item cannot take the turn's radius (a 1 m step: 0.4 m), the turn is lowered to it,
    # and the turn before that one too: PX4 is never farther off a leg than its item's radius
    # (a 4 m grid: a point 1 m from a centre still has room in its cell)
    chain = [(2.0, 2.0), (10.0, 2.0), (10.0, 10.0), (18.0, 10.0), (18.0, 11.0), (18.0, 14.0)]
    assert acceptance_radii(chain, 0.3, 0.8, 4.0) == pytest.approx([0.3, 0.4, 0.4, 0.4, 0.4, 0.3])
    # on a 2 m grid a point 1 m from a centre is on its cell's edge: no room at all, every turn
    # before it back to the first keeps the base radius
    edge = [(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (9.0, 5.0), (9.0, 6.0)]
    assert acceptance_radii(edge, 0.3, 0.8, 2.0) == pytest.approx([0.3] * 5)
    assert turn_angle_deg(pts[0], pts[1], pts[2]) == pytest.approx(90.0)
    assert turn_angle_deg(pts[2], pts[3], pts[4]) == pytest.approx(180.0)


def test_the_radius_stays_inside_the_corner_cell_and_short_legs_keep_theirs():
    # a corner 0.5 m from its cell's edge: 0.5 - 0.2 m of room
    # (the last points lie where the next item can take the turn's radius: 0.8 m of room)
    assert acceptance_radii([(0.0, 1.0), (3.5, 1.0), (3.5, 5.0)], 0.3, 0.8, 2.0)[1] == pytest.approx(0.3)
    assert acceptance_radii([(0.0, 1.0), (3.2, 1.0), (3.2, 5.0)], 0.3, 0.8, 2.0)[1] == pytest.approx(0.6)
    assert acceptance_radii([(0.0, 1.0), (3.6, 1.0), (3.6, 5.0)], 0.3, 0.8, 2.0)[1] == pytest.approx(0.3)  # floor
    # a 1 m leg (a sweep's step): 0.4 m at most (a 4 m grid, where the step's end has room)
    assert acceptance_radii([(0.0, 2.0), (2.0, 2.0), (2.0, 3.0), (2.0, 6.0)], 0.3, 0.8, 4.0)[1] == pytest.approx(0.4)
    # the chord of the cut keeps sqrt(2) x 1 - r / sqrt(2) from the cell diagonally inside the turn
    r = max(acceptance_radii(centres([(0, 0), (2, 0), (2, 2)]), 0.3, 0.8, 2.0))
    assert math.sqrt(2.0) - r / math.sqrt(2.0) > 0.8


def test_the_setting_is_checked():
    with pytest.raises(ValidationError, match="mission_turn_acceptance_m"):
        BridgeConfig(mission_turn_acceptance_m=1.5).validate()  # beyond half a 2 m cell
    with pytest.raises(ValidationError, match="mission_turn_acceptance_m"):
        BridgeConfig(mission_turn_acceptance_m=0.2).validate()  # below acceptance_radius_m
    BridgeConfig(mission_turn_acceptance_m=0.0).validate()


SNAKE = [(0, 0), (1, 0), (2, 0), (3, 0), (3, 1), (2, 1), (1, 1), (0, 1), (0, 2), (1, 2)]


def _mission_bridge():
    """A ready vehicle and a mission-mode bridge to it, flying at 1 m and 2 m/s."""
    sim = ready_sim(max_speed_m_s=4.0, max_climb_m_s=2.0)
    return sim, start_bridge(sim, "mission", param_check="off", altitude_m=1.0, height_policy="off",
                             limits={"max_speed_m_s": 2.0}, offboard_warmup_s=1.0)


def _upload(sim, bridge, plan) -> dict:
    """Submit ``plan``; the turn radius (param2) of each cell's NAV_WAYPOINT in the uploaded mission."""
    assert bridge.submit_plan(plan).ok
    frame = bridge._frame.field
    items = [it for it in sim.snapshot()["mission"] if it.command == 16]  # NAV_WAYPOINT
    return {frame.enu_to_cell(*frame.geo_to_enu(it.x / 1e7, it.y / 1e7)): round(it.param2, 3) for it in items}


def _fly_watching_the_cells(sim, bridge, plan, done) -> list[tuple[float, float]]:
    """Start the mission and wait for ``done()``; the true positions, once airborne, outside the plan's cells."""
    frame, outside = bridge._frame.field, []
    assert bridge.start().ok

    def watch() -> bool:
        n, e, _ = sim.snapshot()["truth_ned"]
        if frame.enu_to_cell(e, n) not in plan and sim.snapshot()["pos_ned"][2] < -0.5:
            outside.append((e, n))
        return done()
    assert wait_until(watch, 40.0), bridge.status()
    return outside


def test_a_mission_uploads_its_turns_with_the_turn_radius_and_flies_inside_the_plan_cells():
    sim, bridge = _mission_bridge()
    try:
        at = _upload(sim, bridge, SNAKE)
        # the run ends: (3, 0), (3, 1), (0, 1), (0, 2) turn a right angle, (1, 0) flies straight on (the start's
        # first step): the turn's radius; the first (the vehicle's cell) keeps the base, the last follows a turn
        assert at == {(0, 0): 0.3, (1, 0): 0.8, (3, 0): 0.8, (3, 1): 0.8, (0, 1): 0.8, (0, 2): 0.8,
                      (1, 2): 0.8}, at
        outside = _fly_watching_the_cells(sim, bridge, SNAKE, lambda: bridge.status().cells_reached >= len(SNAKE) - 1)
        assert not outside, outside[:5]
    finally:
        bridge.close()
        sim.stop()


def test_the_simulated_px4_is_off_track_as_px4_after_a_turn_taken_early():
    """PX4 9ececfd (s19 m3): a 0.8 m turn item, then a 0.3 m reversal; taken 0.8 m before the corner
    the vehicle is 0.8 m off the new leg, farther than 0.3 m: PX4 first flies back to the corner's
    line (FlightTaskAuto offtrack). The sim did not: it cut straight to the next item."""
    from test_mavlink_support import BOOTED, EXACT_HEIGHT, start_link, start_sim  # noqa: PLC0415

    from skypilot.mavlink.commands import CommandClient  # noqa: PLC0415
    from skypilot.mavlink.mission import MissionClient, waypoint_mission  # noqa: PLC0415

    sim = start_sim(max_speed_m_s=2.0, max_climb_m_s=5.0, **BOOTED, **EXACT_HEIGHT)
    link = start_link(sim)
    track: list[tuple[float, float]] = []
    try:
        lat0, lon0, dlat, dlon = 47.397742, 8.545594, 1.8e-5, 2.66e-5  # ~2 m north, ~2 m east
        # north 4 m, turn east (0.8 m), then a 4 m leg ending in a reversal back west by 2 m (0.3 m)
        pts = [(lat0, lon0), (lat0 + 2 * dlat, lon0), (lat0 + 2 * dlat, lon0 + 2 * dlon),
               (lat0 + 2 * dlat, lon0 + dlon)]
        items = waypoint_mission(pts, 1.0, [0.3, 0.8, 0.3, 0.3], speed_m_s=2.0)
        assert MissionClient(link).upload(items).ok
        cmd = CommandClient(link)
        assert cmd.set_mode("mission").ok and cmd.arm().ok

        def done() -> bool:
            n, e, _ = sim.snapshot()["pos_ned"]
            track.append((n, e))
            return sim.snapshot()["mission_done"]
        assert wait_until(done, 30.0)
        corner = sim.proj.project(pts[1][0], pts[1][1])  # the turn item, north-east of home
        # back on the corner's line: within 0.35 m of the corner itself before heading east
        assert min(math.dist(p, corner) for p in track) < 0.35, min(math.dist(p, corner) for p in track)
    finally:
        link.close()
        sim.stop()


# s19 m7's end: north along column 1, a turn west at (1, 4), a turn south at (0, 4) beside the west
# edge, then the last leg south along column 0 to (0, 2)
EDGE_END = [(0, 0), (1, 0), (1, 1), (1, 2), (1, 3), (1, 4), (0, 4), (0, 3), (0, 2)]


def test_a_turn_before_the_last_item_leaves_px4_on_track():
    """PX4 9ececfd (s19 m7): the 0.8 m turn at (0, 4) was taken 0.8 m early, the last item kept 0.3 m,
    so PX4 was "off track" on the last leg (farther off it than the item's radius), flew for the
    nearest point of the line with its westward speed and overshot it toward the field's west edge
    (its setpoint 0.4 m past the line; by SIH's truth 0.14 m outside at the leg's end). The simulated
    PX4 is off track by the same rule; the bridge's mission must give it no cause to be."""
    sim, bridge = _mission_bridge()
    try:
        radii = _upload(sim, bridge, EDGE_END)
        assert radii[(1, 4)] == radii[(0, 4)] == 0.8, radii  # the two turns keep their speed
        outside = _fly_watching_the_cells(sim, bridge, EDGE_END, lambda: bool(sim.snapshot()["mission_done"]))
        assert sim.off_track_items == (), f"off track flying to (item, m off its leg): {sim.off_track_items}"
        assert not outside, outside[:5]
        assert bridge.status().cells_reached >= len(EDGE_END) - 1
    finally:
        bridge.close()
        sim.stop()


# north along column 0, the plan replaced in flight from the vehicle's cell (0, 2): east along row 2
COLUMN = [(0, 0), (0, 1), (0, 2), (0, 3), (0, 4), (0, 5)]
EAST = [(0, 2), (1, 2), (2, 2), (3, 2)]


def test_a_plan_arriving_in_flight_leaves_px4_on_track_from_the_switch():
    """PX4 9ececfd (s20 m1, s21 m3, both at (7, 3)): a mission uploaded in flight has no previous item,
    so PX4's line to its first item starts where the vehicle is at the switch; the vehicle, still on
    the old leg's speed, drifted 0.40 m off it within a second, farther than the item's 0.3 m: "off
    track", PX4 stood 1.6-1.9 m short of the item until the bridge's resume. The simulated PX4 starts
    that line at the switch too (it flew straight to the item before: no off-track at all); the first
    item flown gets the turn's radius, within its bounds."""
    sim = ready_sim(max_speed_m_s=4.0, max_climb_m_s=2.0)
    bridge = start_bridge(sim, "mission", param_check="off", altitude_m=1.0, height_policy="off",
                          limits={"max_speed_m_s": 2.0}, offboard_warmup_s=1.0)
    try:
        assert bridge.submit_plan(COLUMN).ok and bridge.start().ok
        frame = bridge._frame.field

        def fast_in_row_2() -> bool:  # north at speed, low in row 2 (its cell, 1 m short of the centre)
            st = bridge.status()
            return 4.2 <= st.position_enu[1] <= 4.7 and st.velocity_enu[1] > 1.5
        assert wait_until(fast_in_row_2, 30.0), bridge.status()
        assert sim.off_track_items == (), sim.off_track_items
        out = bridge.submit_plan(EAST)
        assert out.ok, out.message
        items = [it for it in sim.snapshot()["mission"] if it.command == 16]  # NAV_WAYPOINT
        radii = {frame.enu_to_cell(*frame.geo_to_enu(it.x / 1e7, it.y / 1e7)): round(it.param2, 3) for it in items}
        assert radii[(1, 2)] == 0.8, radii  # item 2, flown first from the vehicle's cell (item 1)
        assert wait_until(lambda: bool(sim.snapshot()["mission_done"]), 30.0), bridge.status()
        assert sim.off_track_items == (), f"off track flying to (item, m off its leg): {sim.off_track_items}"
        assert bridge.status().cells_reached >= len(EAST) - 1
    finally:
        bridge.close()
        sim.stop()
