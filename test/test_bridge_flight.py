"""The bridge's flight behaviour against the simulated PX4 (issue 21 items 2, 3, 5, 6; issue 23
item 15): take-off altitude 0 = the configured one, the height source and its policy, the
ceiling on every height the vehicle reports, the take-off above the home PX4 sets at arming,
waiting for the autopilot to allow arming, the progress watchdog (vehicle stopped mid-leg, or
on the ground while flying), and straight runs flown as one leg.

The simulator is set up as the product asks of PX4 (``PRODUCT``: range finder as height
reference, estimator settled) unless a test is about exactly that."""

from __future__ import annotations

import math
import threading
import time

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.bridge_types import HEALTH_ERROR
from skypilot.mavlink.watchdog import WatchdogConfig
from skypilot.sim.faults import FaultConfig

RANGE_REFERENCE = {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}
PRODUCT = {"estimator_startup_s": 0.0, "params": RANGE_REFERENCE}
ROW = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0)]
# tests of where the legs end set offboard_edge_inset_m 0: the walk then stops on the planned
# points (with it, 0.5 m short of a stop whose overshoot would leave the plan: test_land_from_a_stop)


def height_above_home(sim) -> float:
    """The vehicle's true height above the home PX4 set (NED z is down)."""
    return sim.home_ned[2] - sim.snapshot()["pos_ned"][2]


def test_takeoff_altitude_zero_means_the_configured_altitude():
    sim = start_sim(max_speed_m_s=20.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", altitude_m=1.3, param_check="off",
                          offboard_warmup_s=1.0)
    try:
        out = bridge.takeoff(0.0)
        assert out.ok, out.message
        assert "1.30 m" in out.message
        assert wait_until(lambda: abs(height_above_home(sim) - 1.3) < 0.1, 10.0), height_above_home(sim)
    finally:
        bridge.close()
        sim.stop()


def test_a_low_flight_without_a_range_finder_reference_is_refused_with_what_to_set():
    sim = start_sim(estimator_startup_s=0.0)  # PX4's default height source (GNSS)
    bridge = start_bridge(sim, "offboard", param_check="off")
    try:
        out = bridge.takeoff(0.8)
        assert not out.ok
        assert "below the safe 2.50 m without a range-finder height reference" in out.message
        assert "EKF2_HGT_REF 1" in out.message and "set EKF2_HGT_REF 2" in out.message
        assert not sim.snapshot()["armed"]
        assert bridge.submit_plan(ROW).ok
        out = bridge.start()
        assert not out.ok and "EKF2_HGT_REF" in out.message
        assert not sim.snapshot()["armed"]
    finally:
        bridge.close()
        sim.stop()


def test_raise_policy_flies_at_the_safe_minimum_and_says_so():
    sim = start_sim(max_speed_m_s=20.0, max_climb_m_s=10.0, estimator_startup_s=0.0,
                    baro_bias_m=0.0, baro_swing_m=0.0)
    bridge = start_bridge(sim, "offboard", param_check="off", height_policy="raise",
                          safe_altitude_m=2.0, offboard_warmup_s=1.0)
    try:
        assert wait_until(bridge.height_checked.is_set, 5.0)
        st = bridge.status()
        assert st.flight_altitude_m == 2.0 and "GNSS" in st.height_source
        out = bridge.takeoff(0.0)
        assert out.ok, out.message
        assert "2.00 m" in out.message
        assert wait_until(lambda: abs(height_above_home(sim) - 2.0) < 0.1, 10.0)
    finally:
        bridge.close()
        sim.stop()


def test_the_ceiling_holds_for_the_range_finder_when_the_estimate_reads_low():
    sim = start_sim(max_speed_m_s=20.0, max_climb_m_s=10.0, estimator_startup_s=0.0,
                    baro_bias_m=0.0, baro_swing_m=0.0)
    bridge = start_bridge(sim, "offboard", param_check="off", height_policy="off",
                          altitude_m=2.5, offboard_warmup_s=1.0)
    try:
        assert bridge.takeoff(2.5).ok
        assert wait_until(lambda: abs(bridge.status().position_enu[2] - 2.5) < 0.05, 10.0)
        assert not bridge.status().geofence_breach
        with sim._lock:  # the estimate drifts 1 m low: it holds 2.5 m, the truth is 3.5 m
            sim.config.baro_bias_m = 1.0
        assert wait_until(lambda: bridge.status().geofence_breach, 10.0), bridge.status().status_text
        assert "above 3 m" in bridge.status().status_text
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 5.0)
    finally:
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("altitude_m, tol_m, sim_kw, bridge_kw", [
    # on the ground the estimate reads 0.6 m low: PX4 re-sets home there at arming
    (1.0, (0.05, 0.1), {"estimator_startup_s": 0.0, "baro_bias_m": 0.6, "baro_swing_m": 0.0},
     {"height_policy": "off", "mission_takeoff": "auto"}),
    # while the estimator settles PX4 re-sends a home 1-2 m low; the home PX4 sets at arming
    # comes on its stream later than the arm's ACK: a target from the last home heard before
    # the ACK lay below the vehicle, and PX4 never climbed
    (0.8, (0.15, 0.15), {"estimator_startup_s": 2.5, "home_jitter_m": 2.0, "params": RANGE_REFERENCE},
     {"arm_timeout_s": 30.0, "mission_takeoff": "auto"}),
], ids=["home-re-set-at-arming", "home-from-before-arming"])
def test_mission_takeoff_climbs_above_the_home_px4_sets_at_arming(altitude_m, tol_m, sim_kw, bridge_kw):
    # PX4's AUTO.TAKEOFF (mission_takeoff "auto"): its AMSL target
    sim = start_sim(max_speed_m_s=20.0, max_climb_m_s=10.0, **sim_kw)
    bridge = start_bridge(sim, "mission", param_check="off", **bridge_kw)
    try:
        out = bridge.takeoff(altitude_m)
        assert out.ok, out.message
        if "baro_bias_m" in sim_kw:
            assert sim.home_ned[2] > 0.5  # home moved at arming
        assert abs(sim.takeoff_alt - (altitude_m - sim.home_ned[2])) < tol_m[0], (sim.takeoff_alt, sim.home_ned)
        # AUTO.LOITER once the take-off is done (the sim switches when within its acceptance)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 10.0)
        assert wait_until(lambda: abs(height_above_home(sim) - altitude_m) < tol_m[1], 5.0), height_above_home(sim)
    finally:
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("takeoff", ["offboard", "auto"])
def test_a_mission_starts_once_every_height_says_the_take_off_climbed(takeoff):
    # PX4 SIH (session 12 m3): at take-off the estimate rose to 0.72 m while the range finder
    # read 0.20 m; the mission started on the estimate and the watchdog called the range
    # finder's 0.20 m too low: landed after 1 s. The start now waits until every height is up
    # (the estimate came back to the truth 0.5 s later on PX4), whichever mode flies the take-off.
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=1.0, estimator_startup_s=0.0,
                    baro_bias_m=0.0, baro_swing_m=0.0)
    bridge = start_bridge(sim, "mission", param_check="off", height_policy="off",
                          limits={"max_speed_m_s": 2.0}, mission_takeoff=takeoff,
                          progress=WatchdogConfig(timeout_s=10.0, action="land"))
    result = []
    try:
        assert bridge.submit_plan(ROW).ok
        starter = threading.Thread(target=lambda: result.append(bridge.start()), daemon=True)
        starter.start()
        assert wait_until(lambda: height_above_home(sim) > 0.1, 15.0)
        with sim._lock:  # climbing: the truth is now 0.6 m below what the estimate says
            sim.config.baro_bias_m = -0.6
        # take-off done (AUTO.TAKEOFF: PX4 holds in AUTO.LOITER; OFFBOARD: at its setpoint)
        assert wait_until(lambda: bridge.heights()["estimate"] > 0.75 and sim.snapshot()["mode"]
                          == ("AUTO.LOITER" if takeoff == "auto" else "OFFBOARD"), 10.0)
        assert wait_until(lambda: bridge.heights()["range finder"] < 0.25, 2.0), bridge.heights()
        assert bridge.heights()["estimate"] > 0.7
        # the old bridge flew the mission now and stopped it 1 s later as too low
        assert not wait_until(lambda: bool(bridge.status().stalled), 3.0), bridge.status().stalled
        assert sim.snapshot()["mode"] != "AUTO.MISSION"  # still waiting for the climb
        with sim._lock:  # the estimate comes back to the truth, as EKF2's reset did
            sim.config.baro_bias_m = 0.0
        starter.join(30.0)
        assert result and result[0].ok, result
        assert wait_until(lambda: bridge.status().cells_reached >= 3, 30.0), bridge.status()
        assert not bridge.status().stalled
    finally:
        bridge.close()
        sim.stop()


def test_takeoff_waits_for_the_autopilot_to_allow_arming_then_arms():
    # PX4 refuses to arm until its estimator settles (here 2.5 s after boot)
    sim = start_sim(max_speed_m_s=20.0, max_climb_m_s=10.0, estimator_startup_s=2.5,
                    params=RANGE_REFERENCE)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          arm_timeout_s=30.0)
    try:
        assert not bridge.readiness.ready
        out = bridge.takeoff(0.0)
        assert out.ok, out.message
        assert sim.snapshot()["armed"] and sim.sim_time >= 2.5
    finally:
        bridge.close()
        sim.stop()


def test_arming_gives_up_at_its_deadline_with_the_autopilots_reason():
    sim = start_sim(estimator_startup_s=600.0, params=RANGE_REFERENCE)
    bridge = start_bridge(sim, "offboard", param_check="off", arm_timeout_s=1.5)
    try:
        out = bridge.takeoff(0.0)
        assert not out.ok
        assert "still refuses to arm" in out.message
        assert "no valid local position estimate" in out.message.lower()  # PX4's own reason
        assert not sim.snapshot()["armed"]
    finally:
        bridge.close()
        sim.stop()


def _fly_row_until(sim, bridge, x_min: float) -> None:
    assert bridge.submit_plan(ROW).ok
    out = bridge.start()
    assert out.ok, out.message
    assert wait_until(lambda: sim.snapshot()["pos_ned"][1] > x_min, 15.0), sim.snapshot()


def test_a_vehicle_stopped_mid_leg_is_an_error_then_held_and_landed():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0},
                          progress=WatchdogConfig(timeout_s=1.0, action="land"))
    try:
        _fly_row_until(sim, bridge, 3.5)
        with sim._lock:
            sim.config.max_speed_m_s = 0.0  # the vehicle no longer moves horizontally
        assert wait_until(lambda: bool(bridge.status().stalled), 10.0)
        st = bridge.status()
        assert "no progress toward" in st.stalled
        assert st.health[0] == HEALTH_ERROR and st.health[1].startswith("flight stalled")
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 5.0), sim.snapshot()["mode"]
        assert [m for _, m in sim.mode_changes][-2:] == ["AUTO.LOITER", "AUTO.LAND"]
        assert bridge.status().state == "landing"
        assert not bridge.status().plan_active
    finally:
        bridge.close()
        sim.stop()


def test_a_vehicle_held_short_of_each_target_counts_as_arrived_and_the_plan_goes_on():
    # PX4 after hard braking held the vehicle 0.4-0.9 m short of a still setpoint for 8 s: the
    # 0.3 m arrival never came and the watchdog landed the flight. Hovering within the settle
    # radius (0.6 m) with the setpoint on the target is arrival: the plan flies to its end.
    sim = start_sim(FaultConfig(hold_short_m=0.45), max_speed_m_s=4.0, max_climb_m_s=10.0,
                    **PRODUCT)
    plan = [*ROW, (4, 1), (4, 2)]  # a run, a corner, a run
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0}, offboard_edge_inset_m=0.0,
                          progress=WatchdogConfig(timeout_s=3.0, action="land"))
    try:
        assert bridge.submit_plan(plan).ok
        out = bridge.start()
        assert out.ok, out.message
        assert wait_until(lambda: bridge.status().cells_reached >= len(plan) - 1
                          or bool(bridge.status().stalled), 60.0), bridge.status()
        assert not bridge.status().stalled, bridge.status().stalled
        assert wait_until(lambda: "plan complete" in bridge.status().status_text, 10.0), bridge.status()
        x, y, _ = bridge.position_enu()
        end = bridge._frame.field.cell_to_enu((4, 2))
        assert 0.3 < math.hypot(x - end[0], y - end[1]) < 0.6  # it did stop short of the end
        assert not bridge.status().stalled and sim.snapshot()["mode"] != "AUTO.LAND"
    finally:
        bridge.close()
        sim.stop()


def test_at_a_turn_the_next_run_starts_before_the_vehicle_reaches_the_corner():
    # PX4 trails a stopping setpoint by ~0.6 m and took 0.8 s (median) more to come within 0.3 m
    # of a corner: 45-55 s of a 170-200 s demo. The next run starts once the vehicle is within
    # the turn radius (0.8 m), inside the corner's cell; the setpoint still stops on the corner.
    # Once on the row the vehicle here holds 0.7 m short of every setpoint: beyond the 0.6 m
    # settle radius, so before this it never arrived at the first corner.
    sim = start_sim(FaultConfig(), max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    plan = [*ROW, (4, 1), (4, 2), (3, 2), (2, 2)]  # a run, a corner, a run, a corner, a run
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0}, offboard_edge_inset_m=0.0,
                          progress=WatchdogConfig(timeout_s=60.0, action="land"))
    commanded = []  # (target, setpoint when it was commanded), ENU
    set_target = bridge.offboard.set_target

    def record(target, yaw=None, **kw):
        sp = bridge.offboard.setpoint
        commanded.append((bridge._frame.local_ned_to_enu(*target),
                          None if sp is None else bridge._frame.local_ned_to_enu(*sp)))
        set_target(target, yaw, **kw)

    bridge.offboard.set_target = record
    track = []
    try:
        assert bridge.submit_plan(plan).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 20.0), bridge.status()
        with sim._lock:
            sim.faults.hold_short_m = 0.7
        deadline = time.monotonic() + 40.0
        while bridge.status().cells_reached < len(plan) - 1 and time.monotonic() < deadline:
            n, e, _ = sim.snapshot()["pos_ned"]
            track.append((e, n))
            time.sleep(0.02)
        # every corner passed; the end (held 0.7 m short, not hovering within 0.6 m) is not
        assert bridge.status().cells_reached == len(plan) - 1, bridge.status()
        assert not bridge.status().stalled
        ends = [(round(t[0], 2), round(t[1], 2)) for t, _ in commanded]
        assert ends[-3:] == [(9.0, 1.0), (9.0, 5.0), (5.0, 5.0)], ends
        for (_, sp), (prev, _) in zip(commanded[-2:], commanded[-3:-1]):
            assert sp is not None and math.dist(sp[:2], prev[:2]) < 1e-6  # it stopped on the corner
        cells = set(plan)
        outside = [p for p in track if (int(p[0] // 2), int(p[1] // 2)) not in cells]
        assert not outside, outside[:5]  # the vehicle never left the plan's cells
    finally:
        bridge.close()
        sim.stop()


def test_into_a_corner_after_a_short_leg_the_setpoint_slows_so_the_vehicle_can_stop_in_its_cell():
    # PX4 SIH (session 12 o4): after a 2 m leg the vehicle reached a corner at 1.9 m/s and
    # stopped 1.3 m past it, 0.27 m into an obstacle cell (SIH truth). The walk into a stop is
    # now at most sqrt(2 a (d + margin)): a the deceleration PX4 achieves, margin the room in
    # the stop's cell less the clearance. (The simulated vehicle has no lag of its own.)
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    plan = [(0, 0), (1, 0), (1, 1), (1, 2), (1, 3)]  # 2 m east, a corner, 6 m north
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0}, offboard_edge_inset_m=0.0)
    margins = []
    set_target = bridge.offboard.set_target

    def record(target, yaw=None, margin_m=0.0, **kw):
        margins.append((bridge._frame.local_ned_to_enu(*target), margin_m))
        set_target(target, yaw, margin_m, **kw)

    bridge.offboard.set_target = record
    samples = []  # (horizontal distance of the setpoint to its target, its speed, target)
    try:
        assert bridge.submit_plan(plan).ok
        assert bridge.start().ok
        deadline = time.monotonic() + 30.0
        while bridge.status().cells_reached < len(plan) and time.monotonic() < deadline:
            with bridge.offboard._lock:
                sp, target, vel = bridge.offboard._setpoint, bridge.offboard._target, bridge.offboard._velocity
            if sp is not None and target is not None:
                samples.append((math.hypot(sp[0] - target[0], sp[1] - target[1]),
                                math.hypot(vel[0], vel[1]), target))
            time.sleep(0.005)
        assert bridge.status().cells_reached == len(plan), bridge.status()
        corner = (3.0, 1.0)
        stops = {(round(t[0], 2), round(t[1], 2)): m for t, m in margins}
        # beyond the corner (2, 0) and the end (1, 4) are no plan cells: the edge clearance
        # (0.65 m, PX4's estimate error) leaves 0.35 m of the 1 m to the cells' edges
        assert stops[corner] == pytest.approx(0.35) and stops[(3.0, 7.0)] == pytest.approx(0.35)
        a = bridge.config.offboard_stop_decel_m_s2
        assert a == 0.8
        to_corner = [(d, v) for d, v, t in samples
                     if math.dist(bridge._frame.local_ned_to_enu(*t)[:2], corner) < 1e-6 and d < 1.0]
        assert to_corner and max(v for _, v in to_corner) > 0.5  # it moved toward the corner
        # the old walk: 2 m/s 1 m before the corner (braking at 2 m/s^2 only); now at most
        # sqrt(2 * 0.8 * (1 + 0.35)) = 1.47 m/s there, and 0.75 m/s on the corner
        for d, v in to_corner:
            assert v <= math.sqrt(2 * a * (d + 0.35)) + 0.05, (d, v)
    finally:
        bridge.close()
        sim.stop()


def test_a_vehicle_on_the_ground_while_flying_is_an_error_and_is_landed():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0},
                          progress=WatchdogConfig(timeout_s=30.0, landed_s=0.5, action="hold"))
    try:
        _fly_row_until(sim, bridge, 3.5)
        with sim._lock:  # touched down: it cannot move or climb any more
            sim.config.max_speed_m_s = 0.0
            sim.config.max_climb_m_s = 0.0
            sim.pos[2] = sim._ground_z()
        assert wait_until(lambda: bool(bridge.status().stalled), 10.0)
        st = bridge.status()
        assert "on the ground" in st.stalled or "height below" in st.stalled, st.stalled
        assert st.health[0] == HEALTH_ERROR
        # a hold does not lift a vehicle off the ground: it is landed, and PX4 disarms it
        assert wait_until(lambda: not sim.snapshot()["armed"], 15.0), sim.snapshot()
    finally:
        bridge.close()
        sim.stop()


def test_replan_policy_holds_and_asks_for_a_plan_from_where_the_vehicle_is():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0},
                          progress=WatchdogConfig(timeout_s=1.0, action="replan"))
    try:
        _fly_row_until(sim, bridge, 3.5)
        with sim._lock:
            sim.config.max_speed_m_s = 0.0
        assert wait_until(lambda: bridge.status().state == "replan_hold", 10.0), bridge.status().state
        assert bridge.status().replan_needed.startswith("flight stalled")
        assert sim.snapshot()["mode"] == "AUTO.LOITER"
        with sim._lock:
            sim.config.max_speed_m_s = 4.0
        # a plan from the vehicle's cell flies at once and the error is history
        assert bridge.submit_plan([(1, 0), (1, 1)]).ok
        assert wait_until(lambda: bridge.status().state == "awaiting_plan", 15.0), bridge.status()
        assert not bridge.status().stalled
    finally:
        bridge.close()
        sim.stop()


def test_a_straight_row_is_flown_as_one_leg_with_velocity_feed_forward():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0}, offboard_edge_inset_m=0.0)
    targets = []
    set_target = bridge.offboard.set_target

    def record(target, yaw=None, **kw):
        targets.append(target)
        set_target(target, yaw, **kw)

    bridge.offboard.set_target = record
    speeds = []
    try:
        assert bridge.submit_plan(ROW + [(4, 1)]).ok
        assert bridge.start().ok
        assert wait_until(lambda: sim.snapshot()["pos_ned"][1] > 2.5, 10.0, period_s=0.002)
        samples = []  # (time, east) from the centre of cell (1, 0) to that of (4, 0)
        while (east := sim.snapshot()["pos_ned"][1]) < 8.5:
            samples.append((time.monotonic(), east))
            time.sleep(0.01)
        # the speed over every 0.3 s window (the sim's own velocity steps tick by tick)
        for i, (t0, e0) in enumerate(samples):
            later = [(t, e) for t, e in samples[i:] if t - t0 >= 0.3]
            if later:
                speeds.append((later[0][1] - e0) / (later[0][0] - t0))
        assert wait_until(lambda: bridge.status().cells_reached == 6, 15.0), bridge.status()
        # the row (1, 0) .. (4, 0) is one target, the turn north another: 2, not 5
        centres = {(2 * x + 1.0, 2 * y + 1.0) for x, y in ROW[1:] + [(4, 1)]}
        enu = [bridge._frame.local_ned_to_enu(*t) for t in targets]
        commanded = [(round(x, 2), round(y, 2)) for x, y, _ in enu if (round(x, 2), round(y, 2)) in centres]
        assert commanded == [(9.0, 1.0), (9.0, 3.0)], commanded
        # between the first and the last cell of the row the vehicle never stopped
        assert speeds and min(speeds) > 1.0, min(speeds)
    finally:
        bridge.close()
        sim.stop()


def test_a_mission_stopped_mid_leg_is_an_error_then_held_and_landed():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          progress=WatchdogConfig(timeout_s=1.0, action="land"))
    try:
        _fly_row_until(sim, bridge, 3.5)  # taken off first, then AUTO.MISSION
        assert sim.snapshot()["mode"] == "AUTO.MISSION"
        with sim._lock:
            sim.config.max_speed_m_s = 0.0
        assert wait_until(lambda: bool(bridge.status().stalled), 10.0)
        assert "no progress toward" in bridge.status().stalled
        assert bridge.status().health[0] == HEALTH_ERROR
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 5.0), sim.snapshot()["mode"]
    finally:
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("nudge_s", [1.0, 0.0])
def test_a_mission_item_px4_hovers_short_of_in_its_cell_is_moved_on(nudge_s, caplog):
    # PX4 on SIH hovered 0.75-0.9 m short of a mission item for the watchdog's whole 8 s and
    # never accepted it: 3 of 3 mission-mode demos stalled. Hovering inside the item's cell, the
    # cell is covered: the bridge sets the next item current (a WARN) and the plan flies to its
    # end. Without the nudge (0: the old behaviour) the same flight stalls at the first item.
    sim = start_sim(FaultConfig(hold_short_m=0.7), max_speed_m_s=4.0, max_climb_m_s=10.0,
                    **PRODUCT)
    plan = [*ROW, (4, 1), (4, 2)]  # a run, a corner, a run
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          mission_nudge_s=nudge_s,
                          progress=WatchdogConfig(timeout_s=4.0, action="land"))
    caplog.set_level("WARNING", logger="skypilot.mavlink.bridge")
    try:
        assert bridge.submit_plan(plan).ok
        out = bridge.start()
        assert out.ok, out.message
        assert wait_until(lambda: "plan complete" in bridge.status().status_text
                          or bool(bridge.status().stalled), 60.0), bridge.status()
        if nudge_s == 0.0:
            assert "no progress toward" in bridge.status().stalled
            return
        assert not bridge.status().stalled, bridge.status().stalled
        assert bridge.status().cells_reached == len(plan)
        nudged = [r.getMessage() for r in caplog.records if "PX4 stays" in r.getMessage()]
        assert nudged and all("inside its cell" in m for m in nudged), nudged
        # 0.7 m short as the fault holds it; with PX4's acceleration (the sim's 3 m/s^2) the
        # braking vehicle settles a centimetre or two either side of the point
        stays = [float(m.split("PX4 stays ")[1].split(" m from it")[0]) for m in nudged]
        assert any(0.65 <= d <= 0.75 for d in stays), nudged
        x, y, _ = bridge.position_enu()
        end = bridge._frame.field.cell_to_enu((4, 2))
        assert 0.5 < math.hypot(x - end[0], y - end[1]) < 1.0  # it did stop short of the end
        assert sim.snapshot()["mode"] == "AUTO.MISSION"
    finally:
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("margin_m", [0.3, 0.0], ids=["guard", "no-guard"])
def test_a_vehicle_px4_takes_off_its_legs_cells_in_a_mission_is_held_and_sent_on(margin_m, caplog):
    # On PX4 SIH (session 12) PX4's own trajectory walked the vehicle off a mission item: into
    # an obstacle cell (m5) and out of the field (m6, caught by the geofence). Pushed off the
    # row into a cell of no leg here, the vehicle is held (AUTO.LOITER) and sent on to its item
    # (AUTO.MISSION), and the mission flies to its end; without the guard (0, the old bridge)
    # nothing is done about it.
    sim = start_sim(max_speed_m_s=2.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          mission_leg_margin_m=margin_m,
                          progress=WatchdogConfig(timeout_s=30.0, action="land"))
    caplog.set_level("WARNING", logger="skypilot.mavlink.bridge")
    try:
        assert bridge.submit_plan(ROW).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 30.0), bridge.status()
        modes_before = len(sim.mode_changes)
        with sim._lock:  # 1.5 m north of row 0: in cell row 1, which no leg crosses
            sim.pos[0] += 1.5
        assert wait_until(lambda: "plan complete" in bridge.status().status_text
                          or bool(bridge.status().stalled), 60.0), bridge.status()
        after = [m for _, m in sim.mode_changes[modes_before:]]
        if margin_m == 0.0:  # it flew on
            assert "AUTO.LOITER" not in after[:1], after
            assert not any("outside the cells of its leg" in r.getMessage() for r in caplog.records)
            return
        assert after[:2] == ["AUTO.LOITER", "AUTO.MISSION"], after
        assert any("outside the cells of its leg" in r.getMessage() for r in caplog.records)
        assert any("held off the leg (hold ACCEPTED), on to item" in r.getMessage()
                   for r in caplog.records), [r.getMessage() for r in caplog.records]
        assert not bridge.status().stalled and bridge.status().cells_reached == len(ROW)
    finally:
        bridge.close()
        sim.stop()


def test_a_mission_replanned_in_flight_goes_on_from_the_vehicles_cell_without_turning_back():
    # On PX4 each mission uploaded in flight began with the centre of the vehicle's own cell:
    # PX4 turned back to it at every replan (68 replans in 223 s at the end of one demo). The
    # vehicle is in that cell; the mission goes on from the next item instead.
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 1.0})
    try:
        assert bridge.submit_plan(ROW).ok
        assert bridge.start().ok
        # past the centre of cell (1, 0) (x 2..4 m, centre 3 m), on the way to (2, 0)
        assert wait_until(lambda: (p := bridge.position_enu()) is not None and 3.6 < p[0] < 3.9, 30.0)
        x0 = bridge.position_enu()[0]
        out = bridge.submit_plan([(1, 0), (2, 0), (3, 0), (4, 0)])  # the replan from its cell
        assert out.ok, out.message
        xs = []
        assert wait_until(lambda: xs.append(bridge.position_enu()[0]) or xs[-1] > 6.5, 20.0), xs[-5:]
        assert min(xs) > x0 - 0.1, (x0, min(xs))  # it never turned back (to within 0.3 m of 3 m)
        assert sim.snapshot()["mode"] == "AUTO.MISSION"
    finally:
        bridge.close()
        sim.stop()


def test_a_mission_uploaded_in_flight_marks_the_item_px4_is_to_fly_first():
    # PX4 9ececfd keeps the number of the item it flies across an upload unless an uploaded
    # item is marked current (mission_base.cpp 100-101): after a replan in flight it flew the
    # new mission's item of the old number from where it was, 1.2 s until the bridge set item
    # 2 (PX4 SIH s18 m2). The bridge marks the item to fly first: 1 on the ground; in flight,
    # from the vehicle's own first cell, item 2 (the next cell). The old bridge marked none.
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 1.0})
    try:
        assert bridge.submit_plan(ROW).ok
        assert [it.seq for it in sim.mission if it.current] == [1]
        assert bridge.start().ok
        assert wait_until(lambda: (p := bridge.position_enu()) is not None and 3.6 < p[0] < 3.9, 30.0)
        assert bridge.submit_plan([(1, 0), (2, 0), (3, 0), (4, 0)]).ok  # the replan from its cell
        assert [it.seq for it in sim.mission if it.current] == [2]
        assert wait_until(lambda: bridge.status().cells_reached == 4, 20.0), bridge.status()
    finally:
        bridge.close()
        sim.stop()
