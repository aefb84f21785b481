"""Plans that reach the bridge mid-leg (offboard), flown against the simulated PX4 on loopback UDP.

The vehicle flies east along row 0 (y = 1 m); while it is in cell (2, 0), past its centre
(5, 1) m and heading for (7, 1), a new plan arrives. The bridge must go back to (5, 1) first,
on axis-aligned legs inside cell (2, 0), and fly the plan from there only if it starts at that
cell or a 4-neighbour of it. The track is the simulator's ground truth, sampled at ~500 Hz.
"""

from __future__ import annotations

import math
import threading
import time

from test_mavlink_support import start_bridge, ready_sim, wait_until

ROW0 = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 0)]
CENTRE = (5.0, 1.0)      # of cell (2, 0), where the new plans arrive
TOL = 0.12               # m: acceptance radius 0.1 plus one 4 cm setpoint step


class Track:
    """The sim's true horizontal position in field ENU (home is the field origin)."""

    def __init__(self, sim) -> None:
        self.sim = sim
        self.points: list[tuple[float, float]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            n, e, _ = self.sim.snapshot()["pos_ned"]
            self.points.append((e, n))
            time.sleep(0.002)

    def point_now(self) -> tuple[float, float]:
        n, e, _ = self.sim.snapshot()["pos_ned"]
        return e, n

    def mark(self) -> int:
        return len(self.points)

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=1.0)


def fly_row0_until_mid_leg(**kw):
    """Sim (fast, tracks its setpoint within a physics tick) + offboard bridge flying row 0 at
    4 m/s; returns when the vehicle is in cell (2, 0) between its centre and the next cell.

    These tests check the geometry of the legs the bridge commands, so the vehicle has no
    acceleration limit (max_acc_m_s2 0: PX4 SIH's 3 m/s^2 would carry it 2.7 m on from 4 m/s
    before it turned back) and the bridge no stop bound; the same re-anchors flown with PX4's
    acceleration and the bridge's defaults are ``test_..._with_px4s_acceleration`` below."""
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0, max_acc_m_s2=0.0)
    # the geometry of the legs, not PX4's braking: no stop bound (offboard_stop_decel_m_s2 0) and no
    # inset of the stops beside non-plan cells (offboard_edge_inset_m 0: the legs end on the points)
    bridge = start_bridge(sim, "offboard", limits=dict(max_speed_m_s=4.0), offboard_rate_hz=100.0,
                          offboard_warmup_s=1.2, acceptance_radius_m=0.1, param_check="off",
                          **{"offboard_stop_decel_m_s2": 0.0, "offboard_edge_inset_m": 0.0, **kw})
    track = Track(sim)
    # the sim pauses (sim time stands still) as the vehicle passes x = 5.5 m on row 0, and flies on
    # once the test's next plan has been handed over: the plan arrives mid-leg at any load. (A wait
    # for a 0.35 m window passed at 4 m/s, 90 ms, was missed at load 11-13: s21, T1's notes.)
    assert bridge.submit_plan(ROW0).ok
    paused = sim.pause_when(lambda ned: ned[1] >= 5.5 and abs(ned[0] - 1.0) < 0.05)
    for name in ("submit_plan", "submit_points"):
        setattr(bridge, name, _then_resume(sim, getattr(bridge, name)))
    assert bridge.start().ok
    assert paused.wait(60.0), (bridge.status(), track.points[-1:])
    e, n = track.point_now()
    assert 5.5 <= e <= 5.85 and abs(n - 1.0) < 0.05, (e, n)  # (the sim jumps toward its setpoint)
    return sim, bridge, track


def _then_resume(sim, submit):
    """``submit`` (the bridge's submit_plan / submit_points), then the paused sim flies on."""
    def wrapped(*args, **kw):
        try:
            return submit(*args, **kw)
        finally:
            sim.resume()
    return wrapped


def close(sim, bridge, track) -> None:
    track.stop()
    bridge.close()
    sim.stop()


def distance_to_polyline(p, poly) -> float:
    best = math.inf
    for a, b in zip(poly, poly[1:]):
        ax, ay = a
        dx, dy = b[0] - ax, b[1] - ay
        L2 = dx * dx + dy * dy
        t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L2))
        best = min(best, math.hypot(p[0] - (ax + t * dx), p[1] - (ay + t * dy)))
    return best


def assert_axis_aligned(poly) -> None:
    for a, b in zip(poly, poly[1:]):
        assert a[0] == b[0] or a[1] == b[1], (a, b)


def assert_track_follows(points, poly, tol=TOL) -> None:
    """Every sample within ``tol`` of the axis-aligned polyline: no diagonal shortcut."""
    assert_axis_aligned(poly)
    worst = max(points, key=lambda p: distance_to_polyline(p, poly))
    assert distance_to_polyline(worst, poly) <= tol, (worst, distance_to_polyline(worst, poly))


def assert_reaches_centre_before_leaving_cell(points, centre=CENTRE) -> None:
    leave = next((i for i, (x, y) in enumerate(points) if not (4.0 <= x <= 6.0 and 0.0 <= y <= 2.0)),
                 len(points))
    assert leave > 0
    closest = min(math.dist(p, centre) for p in points[:leave])
    assert closest <= TOL, f"left cell (2, 0) at {points[leave - 1:leave + 1]} without reaching " \
                           f"its centre (closest {closest:.2f} m)"


def test_plan_from_a_neighbour_goes_back_to_the_cell_centre_then_axis_aligned():
    # (localization lag) the plan's first cell (2, 1) is north of the vehicle's cell (2, 0): flown
    # straight from (5.7, 1), its first leg to (5, 3) would be diagonal
    sim, bridge, track = fly_row0_until_mid_leg()
    try:
        at = track.mark()
        out = bridge.submit_plan([(2, 1), (2, 2), (3, 2)])
        assert out.ok, out.message
        assert wait_until(lambda: "plan complete: 3 cells" in bridge.status().status_text, 10.0), \
            bridge.status().status_text
        flown = track.points[at:]
        assert_reaches_centre_before_leaving_cell(flown)
        assert_track_follows(flown, [(6.0, 1.0), CENTRE, (5.0, 3.0), (5.0, 5.0), (7.0, 5.0)])
        assert math.dist(flown[-1], (7.0, 5.0)) <= TOL
    finally:
        close(sim, bridge, track)


def test_points_plan_starting_in_a_neighbour_is_flown_from_the_vehicle_cell_centre():
    # PathPlan.waypoints with a 2 x 2 sweep of the cell north, (2, 1): flown straight from
    # (5.7, 1), the first leg would cut across; from the centre (5, 1) it stays inside the two
    # 4-adjacent cells (2, 0) and (2, 1) (what the planner's sweeps guarantee), never clipping a corner
    sim, bridge, track = fly_row0_until_mid_leg()
    try:
        at = track.mark()
        sweep = [(4.5, 2.5), (5.5, 2.5), (5.5, 3.5), (4.5, 3.5)]
        out = bridge.submit_points(sweep)
        assert out.ok, out.message
        assert wait_until(lambda: "plan complete: 4 cells" in bridge.status().status_text, 10.0)
        flown = track.points[at:]
        assert_reaches_centre_before_leaving_cell(flown)
        poly = [(6.0, 1.0), CENTRE, *sweep]
        worst = max(distance_to_polyline(p, poly) for p in flown)
        assert worst <= TOL, worst
        assert all(4.0 - TOL <= x <= 6.0 + TOL and y <= 4.0 + TOL for x, y in flown)
    finally:
        close(sim, bridge, track)


def test_plan_two_cells_away_is_refused_vehicle_holds_at_the_centre_then_a_replan_flies():
    sim, bridge, track = fly_row0_until_mid_leg()
    try:
        at = track.mark()
        sent = sim.setpoints_received
        out = bridge.submit_plan([(2, 2), (2, 3)])
        why = "plan starts at (2, 2), not at or next to the vehicle's cell (2, 0)"
        assert not out.ok and why in out.message and "holding at the centre of cell (2, 0)" in out.message
        st = bridge.status()
        assert st.replan_needed == why and st.plan_cells == 0 and why in st.status_text
        # no plan is active from the refusal on, while the vehicle still walks to its cell's
        # centre (cc38: plan_active stayed True 1 s on at load 10, the walk's thread alive)
        assert st.holding and not st.plan_active, st
        # the walk back to the centre, bounded (at load 13 it had not begun 1 s on), then held
        assert wait_until(lambda: math.dist(track.points[-1], CENTRE) <= TOL, 10.0), track.points[-1]
        time.sleep(0.5)
        flown = track.points[at:]
        # held: back to the centre of its own cell and no further; nothing of the plan flown
        assert_track_follows(flown, [(6.0, 1.0), CENTRE])
        assert math.dist(flown[-1], CENTRE) <= TOL
        assert all(y < 2.0 for _, y in flown)
        snap = sim.snapshot()
        assert snap["mode"] == "OFFBOARD" and snap["armed"]
        assert sim.setpoints_received > sent  # holding is the stream, at the centre
        st = bridge.status()
        assert st.holding and not st.plan_active and bridge.status().cells_reached == 0
        # the replan, from the vehicle's cell, flies as it arrives (no start() needed)
        at = track.mark()
        assert bridge.submit_plan([(2, 0), (2, 1)]).ok
        assert wait_until(lambda: "plan complete: 2 cells" in bridge.status().status_text, 10.0)
        assert bridge.status().replan_needed == ""
        assert_track_follows(track.points[at:], [CENTRE, (5.0, 3.0)])
    finally:
        close(sim, bridge, track)


def test_plan_with_a_jump_is_refused_with_the_step_and_the_old_plan_flies_on():
    sim, bridge, track = fly_row0_until_mid_leg()
    try:
        at = track.mark()
        jump = [(2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (4, 3), (5, 3)]
        out = bridge.submit_plan(jump)
        assert not out.ok and "step 7 jumps from (2, 3) to (4, 3)" in out.message, out.message
        # nothing of it reaches the vehicle: the checked plan in flight goes on along row 0
        assert wait_until(lambda: "plan complete: 6 cells" in bridge.status().status_text, 10.0), \
            bridge.status().status_text
        flown = track.points[at:]
        assert all(abs(y - 1.0) <= TOL for _, y in flown)
        assert math.dist(flown[-1], (11.0, 1.0)) <= TOL
    finally:
        close(sim, bridge, track)


def test_jump_refused_on_the_ground_sends_nothing():
    sim = ready_sim()
    bridge = start_bridge(sim, "offboard")
    try:
        before = dict(sim.received)
        out = bridge.submit_plan([(0, 0), (1, 0), (1, 1), (1, 2), (1, 3), (2, 3), (4, 3)])
        assert not out.ok and "step 7 jumps from (2, 3) to (4, 3)" in out.message, out.message
        time.sleep(0.2)
        assert dict(sim.received).get("SET_POSITION_TARGET_LOCAL_NED", 0) == \
            before.get("SET_POSITION_TARGET_LOCAL_NED", 0)
        assert bridge.status().plan_cells == 0
    finally:
        bridge.close()
        sim.stop()


def test_plan_starting_at_the_vehicle_cell_flies_as_before():
    sim, bridge, track = fly_row0_until_mid_leg()
    progress: list[int] = []
    try:
        at = track.mark()
        bridge.on_progress.append(lambda st: progress.append(st.cells_reached))
        out = bridge.submit_plan([(2, 0), (2, 1), (2, 2)])
        assert out.ok, out.message
        assert wait_until(lambda: "plan complete: 3 cells" in bridge.status().status_text, 10.0)
        flown = track.points[at:]
        assert_track_follows(flown, [(6.0, 1.0), CENTRE, (5.0, 5.0)])
        assert math.dist(flown[-1], (5.0, 5.0)) <= TOL
        # the first cell is the one it is in: reached at its centre, then one per cell
        steps = [c for i, c in enumerate(progress) if i == 0 or c != progress[i - 1]]
        assert steps == [1, 2, 3] and bridge.status().cells_reached == 3, progress
    finally:
        close(sim, bridge, track)


def test_start_on_the_ground_refuses_a_plan_away_from_the_vehicle_and_arms_nothing():
    sim = ready_sim()
    bridge = start_bridge(sim, "offboard")
    try:
        assert bridge.submit_plan([(2, 0), (3, 0)]).ok  # accepted for later: checked on start
        out = bridge.start()
        assert not out.ok and "plan starts at (2, 0), not at or next to the vehicle's cell (0, 0)" \
            in out.message and "nothing flown" in out.message
        time.sleep(0.2)
        assert not sim.snapshot()["armed"] and sim.received.get("SET_POSITION_TARGET_LOCAL_NED", 0) == 0
        assert bridge.status().replan_needed and bridge.status().plan_cells == 0
    finally:
        bridge.close()
        sim.stop()


def test_mission_mode_replacement_starts_at_the_vehicle_cell_centre_or_is_refused():
    # PX4 flies from wherever the vehicle is straight to a mission's first item: the bridge
    # makes that item the centre of the vehicle's cell, and refuses a plan that starts further
    # than a 4-neighbour from it (the mission in flight carries on). The vehicle has PX4 SIH's
    # acceleration (the sim's default, 3 m/s^2)
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    bridge = start_bridge(sim, "mission", limits=dict(max_speed_m_s=2.0), acceptance_radius_m=0.2, param_check="off")
    track = Track(sim)
    try:
        assert bridge.submit_plan(ROW0).ok
        # paused (sim time stands still) in cell (2, 0) past x 4.6 until both plans are handed over
        paused = sim.pause_when(lambda ned: ned[1] >= 4.6 and abs(ned[0] - 1.0) < 0.3)
        assert bridge.start().ok
        assert paused.wait(60.0), (bridge.status(), track.points[-1:])
        assert 4.6 <= track.point_now()[0] <= 5.6, track.point_now()
        before = list(sim.snapshot()["mission"])
        far = bridge.submit_plan([(0, 1), (0, 2)])
        assert not far.ok and "plan starts at (0, 1), not at or next to the vehicle's cell (2, 0)" in far.message
        assert bridge.status().replan_needed.startswith("plan starts at (0, 1)")
        assert sim.snapshot()["mission"] == before  # nothing uploaded: row 0 flies on
        out = bridge.submit_plan([(2, 1), (2, 2)])
        sim.resume()
        assert out.ok, out.message
        frame = bridge._frame.field
        pts = [frame.geo_to_enu(it.x / 1e7, it.y / 1e7) for it in sim.snapshot()["mission"][1:]]
        # the anchor (the centre of cell (2, 0)), then the plan's cells
        assert [(round(x, 2), round(y, 2)) for x, y in pts] == [(5.0, 1.0), (5.0, 3.0), (5.0, 5.0)]
        assert bridge.status().replan_needed == ""
        assert wait_until(lambda: bridge.status().cells_reached == 2, 20.0), bridge.status()
        mark = next(i for i, p in enumerate(track.points) if p[1] > 2.0)  # left row 0 northwards
        x_at_exit = track.points[mark][0]
        # into (2, 1) through the middle of its south face, not by a corner: at the 0.2 m item
        # PX4's 3 m/s^2 turns a 1.1 m/s eastward run north in about 0.4 m (a vehicle without the
        # limit left within 0.3 m of the centre; a corner cut would leave at x 6 or beyond)
        assert abs(x_at_exit - 5.0) < 0.7, f"left cell (2, 0) at x = {x_at_exit:.2f}, not through the middle of its face"
    finally:
        track.stop()
        bridge.close()
        sim.stop()


def fly_row0_with_px4s_acceleration():
    """The bridge's defaults (the stop bound, the edge inset) at the demo's 2 m/s, the vehicle
    with PX4 SIH's acceleration (the sim's default 3 m/s^2): flying row 0, it returns once it is
    past the centre of cell (2, 0) and going east."""
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    bridge = start_bridge(sim, "offboard", limits=dict(max_speed_m_s=2.0), param_check="off")
    track = Track(sim)
    assert bridge.submit_plan(ROW0).ok
    assert bridge.start().ok
    assert wait_until(lambda: bool(track.points) and 5.3 <= track.points[-1][0] <= 5.7
                      and abs(track.points[-1][1] - 1.0) < 0.1, 20.0, period_s=0.001), track.points[-1:]
    return sim, bridge, track


def test_a_plan_from_a_neighbour_with_px4s_acceleration_brakes_along_the_row_then_turns_at_the_centre():
    # PX4 cannot stop on the spot: the vehicle runs on east along row 0 (cells of the plan in
    # flight, which the stop bound lets it stop inside), comes back to the centre of (2, 0), and
    # only then goes north: never a diagonal out of the row
    sim, bridge, track = fly_row0_with_px4s_acceleration()
    try:
        at = track.mark()
        speed = math.hypot(sim.vel[0], sim.vel[1])  # its horizontal speed as the plan arrives
        out = bridge.submit_plan([(2, 1), (2, 2), (3, 2)])
        assert out.ok, out.message
        assert wait_until(lambda: "plan complete: 3 cells" in bridge.status().status_text, 20.0), \
            bridge.status().status_text
        flown = track.points[at:]
        north = next(i for i, (_, y) in enumerate(flown) if y > 1.0 + TOL)  # first off the row
        along_row, after = flown[:north], flown[north:]
        overshoot = max(x for x, _ in along_row) - flown[0][0]
        assert overshoot <= speed ** 2 / (2 * 3.0) + 0.3, (speed, overshoot)  # braking at 3 m/s^2, and its reaction
        assert max(x for x, _ in along_row) < 8.0  # inside cell (3, 0), of the plan it was flying
        assert min(math.dist(p, CENTRE) for p in along_row) <= 0.25  # back at the centre first
        assert all(abs(x - 5.0) <= 0.5 for x, y in after if y < 5.0 - 0.5), \
            max(after, key=lambda p: abs(p[0] - 5.0))  # up column 2, not across (3, 1)
        assert math.dist(flown[-1], (7.0, 5.0)) <= 0.25
    finally:
        close(sim, bridge, track)


def test_a_plan_two_cells_away_with_px4s_acceleration_holds_at_the_cell_centre():
    sim, bridge, track = fly_row0_with_px4s_acceleration()
    try:
        at = track.mark()
        out = bridge.submit_plan([(2, 2), (2, 3)])
        assert not out.ok and "holding at the centre of cell (2, 0)" in out.message, out.message
        assert wait_until(lambda: bool(track.points) and math.dist(track.points[-1], CENTRE) <= 0.15, 10.0), \
            track.points[-1:]
        time.sleep(1.0)
        flown = track.points[at:]
        assert all(abs(y - 1.0) <= TOL for _, y in flown)  # braked and came back along the row
        assert max(x for x, _ in flown) < 8.0 and math.dist(flown[-1], CENTRE) <= 0.15
        assert bridge.status().holding and sim.snapshot()["mode"] == "OFFBOARD"
    finally:
        close(sim, bridge, track)
