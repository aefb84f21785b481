"""The bridge against real PX4 SITL (SIH quadrotor): what the simulator only imitates.

Each test starts a fresh PX4 (conftest.py) and waits on conditions with deadlines; PX4 runs in
lockstep at real time, so a test takes as long as the flight (PX4 allows arming 23-36 s after
boot). Skipped without PX4_SITL_DIR.
"""

from __future__ import annotations

import importlib.util
import math
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from skypilot.mavlink import BridgeConfig, LinkConfig, SafetyLimits, VehicleBridge
from skypilot.mavlink.mission import missions_equal, waypoint_mission

pytestmark = pytest.mark.px4
ORIGIN = (47.397742, 8.545594)  # the demo's field origin (as in conftest.py)
REPO = Path(__file__).resolve().parents[2]


def wait_for(pred, timeout_s: float, period_s: float = 0.2) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(period_s)
    return bool(pred())


def open_bridge(px4, link_mode: str = "offboard", gcs_heartbeat: bool = True, **kw) -> VehicleBridge:
    cfg = BridgeConfig(link=LinkConfig(url=px4.url, gcs_heartbeat=gcs_heartbeat),
                       link_mode=link_mode, origin_lat=ORIGIN[0], origin_lon=ORIGIN[1],
                       limits=SafetyLimits(max_speed_m_s=2.0), **kw)
    bridge = VehicleBridge(cfg).open()
    assert bridge.wait_ready(30.0), f"no PX4 on {px4.url} (log {px4.log})"
    return bridge


def test_status_locks_on_and_prints_the_vehicle(px4_factory):
    px4 = px4_factory()
    out = subprocess.run([sys.executable, "-m", "skypilot.cli", "mavlink", "status", "--url", px4.url,
                          "--connect-timeout", "30"], capture_output=True, text=True, timeout=90)
    assert out.returncode == 0, out.stdout + out.stderr
    assert re.search(rf"autopilot {px4.sysid}/1 at 127\.0\.0\.1:\d+: [A-Z.]+, disarmed", out.stdout), out.stdout
    assert "locked on: HEARTBEAT (autopilot type 12)" in out.stdout
    # right after boot PX4 has no horizontal position yet: the bridge gives none (estimate.py)
    assert re.search(r"position ENU \(from home\) -?\d", out.stdout) or \
        "position unknown: no HOME_POSITION yet, or the autopilot has no horizontal" in out.stdout, out.stdout


def test_mission_upload_round_trips(px4_factory):
    px4 = px4_factory()
    bridge = open_bridge(px4, link_mode="mission", arm_timeout_s=0.0)
    try:
        # 89 items as the issue measured: the speed item and a lawnmower over 88 points
        points = [(ORIGIN[0] + 1e-5 * r, ORIGIN[1] + 1.5e-5 * (c if r % 2 == 0 else 10 - c))
                  for r in range(8) for c in range(11)]
        items = waypoint_mission(points, 1.5, 0.3, speed_m_s=2.0, yaw_deg=90.0)
        assert len(items) == 89
        up = bridge.missions.upload(items)
        assert up.ok, up.message
        result, got = bridge.missions.download()
        assert result.ok, result.message
        assert missions_equal(got, items), "read-back differs from the upload"
        # and the bridge's own path: a plan checked, uploaded and verified
        out = bridge.submit_plan([(1, 1), (2, 1), (2, 2)])
        assert out.ok and "verified" in out.message, out.message
    finally:
        bridge.close()


def test_arm_refused_before_the_estimator_is_ready_then_allowed(px4_factory):
    px4 = px4_factory()
    bridge = open_bridge(px4, link_mode="mission", arm_timeout_s=0.0)
    try:
        early = bridge.arm()
        assert not early.ok
        # PX4's own words, not a bare TEMPORARILY_REJECTED
        assert "Arming denied" in early.message or "No valid" in early.message, early.message
        bridge.config.arm_timeout_s = 90.0
        armed = bridge.arm()
        after_s = time.monotonic() - px4.started
        assert armed.ok, armed.message
        assert 10.0 < after_s < 90.0, after_s
        assert wait_for(lambda: bridge.status().armed, 5.0)
        assert bridge.disarm().ok
    finally:
        bridge.close()


def test_refused_arm_carries_px4_reason_without_a_gcs(px4_factory):
    # NAV_DLL_ACT 2: PX4 wants a data link (a GCS heartbeat) to arm; the bridge sends none here
    px4 = px4_factory("NAV_DLL_ACT=2")
    bridge = open_bridge(px4, link_mode="mission", gcs_heartbeat=False, arm_timeout_s=45.0)
    try:
        out = bridge.arm()
        assert not out.ok
        assert "No connection to the ground control station" in out.message, out.message
    finally:
        bridge.close()


def _fly(bridge: VehicleBridge, plan, timeout_s: float = 150.0):
    out = bridge.submit_plan(plan)
    assert out.ok, out.message
    started = bridge.start()
    assert started.ok, started.message
    return wait_for(lambda: bridge.status().cells_reached >= len(plan), timeout_s)


def _landed_and_disarmed(bridge: VehicleBridge, timeout_s: float = 60.0) -> bool:
    return wait_for(lambda: not bridge.status().armed, timeout_s)


def _truth(px4, since_wall: float, cells, offboard_only: bool = True):
    """SIH's ground truth of the flight logged after ``since_wall`` against a 10 x 10 field whose
    only free cells are ``cells`` (scripts/px4_truth.py: every other cell counts as an
    obstacle), the whole airborne flight or (``offboard_only``) while PX4 was in OFFBOARD;
    None when PX4 wrote no such log."""
    spec = importlib.util.spec_from_file_location("px4_truth", REPO / "scripts" / "px4_truth.py")
    truth = sys.modules.setdefault("px4_truth", importlib.util.module_from_spec(spec))
    spec.loader.exec_module(truth)  # registered first: its dataclasses look their module up
    logs = [p for p in (px4.log.parent / "log").glob("*/*.ulg") if p.stat().st_mtime > since_wall]
    if not logs:
        return None
    import numpy as np

    from skypilot.grid import GridMap
    obstacles = np.ones((10, 10), bool)
    for x, y in cells:
        obstacles[y, x] = False
    grid = GridMap(obstacles)
    points = truth.truth_points(str(max(logs, key=lambda p: p.stat().st_mtime)), ORIGIN, 0.3,
                                offboard_only)
    return truth.classify(points, grid, set())


def test_offboard_flight_lands_and_disarms(px4_factory):
    px4 = px4_factory(home_cell=(1, 1))
    bridge = open_bridge(px4, altitude_m=1.5, arm_timeout_s=90.0)
    since = time.time()
    try:
        plan = [(1, 1), (2, 1), (3, 1), (3, 2)]  # 4 m east, a corner, 2 m north
        assert _fly(bridge, plan), bridge.status().status_text
        st = bridge.status()
        assert math.floor(st.position_enu[0] / 2) == 3 and math.floor(st.position_enu[1] / 2) == 2
        assert 1.0 < st.position_enu[2] < 2.0, st.position_enu
        assert bridge.land().ok
        assert _landed_and_disarmed(bridge), bridge.status()
        assert bridge.status().position_enu[2] < 0.5
    finally:
        bridge.close()
    # by SIH's own truth the vehicle never left the plan's cells, from the take-off through the
    # landing (the corner included; the land comes from a stop: bridge_landing)
    assert wait_for(lambda: _truth(px4, since, plan) is not None, 20.0), "PX4 wrote no flight log"
    report = _truth(px4, since, plan, offboard_only=False)
    assert report.airborne_samples > 50 and report.entries == 0, \
        f"{report.line()}; in OFFBOARD alone: {_truth(px4, since, plan).line()}"


PLAN_32 = [(x if y % 2 else 9 - x, y) for y in range(1, 5) for x in range(1, 9)]  # 32 cells


def _three_cells_into_the_32_cell_plan(px4, link_mode: str = "offboard") -> VehicleBridge:
    """A bridge flying PLAN_32 on ``px4``, 3 cells in (the caller closes it)."""
    bridge = open_bridge(px4, link_mode=link_mode, altitude_m=1.5, arm_timeout_s=90.0)
    try:
        assert bridge.submit_plan(PLAN_32).ok
        assert bridge.start().ok, bridge.status().status_text
        assert wait_for(lambda: bridge.status().cells_reached >= 3, 120.0), bridge.status().status_text
    except BaseException:
        bridge.close()
        raise
    return bridge


def test_vehicle_landed_by_px4_mid_leg_is_detected(px4_factory):
    px4 = px4_factory(home_cell=(1, 1))
    bridge = _three_cells_into_the_32_cell_plan(px4)
    try:
        plan = PLAN_32
        px4.command("commander", "land")  # PX4 lands on its own, mid-leg
        landed_at = time.monotonic()
        limit = bridge.config.progress.timeout_s + bridge.config.progress.landed_s
        assert wait_for(lambda: bridge.status().health[0] != 0 and bridge.status().state != "flying",
                        limit), (bridge.status().state, bridge.status().status_text)
        st = bridge.status()
        print(f"reported {time.monotonic() - landed_at:.1f} s after PX4 began to land: {st.status_text}")
        assert st.cells_reached < len(plan)
        assert "AUTO.LAND" in st.status_text or st.stalled, st.status_text  # says what happened
        assert _landed_and_disarmed(bridge, 60.0), bridge.status()
        assert bridge.status().state != "flying"  # nothing flies on once PX4 has landed it
    finally:
        bridge.close()


def test_vehicle_stopped_mid_leg_in_mission_mode_is_detected_and_landed(px4_factory):
    # in AUTO.MISSION PX4 honours the speed limit 0 (measured: stopped within ~1 s; in OFFBOARD
    # the vehicle flew on, docs/px4.md)
    px4 = px4_factory(home_cell=(1, 1))
    bridge = _three_cells_into_the_32_cell_plan(px4, link_mode="mission")
    try:
        plan = PLAN_32
        px4.param("MPC_XY_VEL_MAX", 0.0)  # the speed limit 0: PX4 stops the vehicle mid-leg
        stopped_at = time.monotonic()
        timeout = bridge.config.progress.timeout_s
        assert wait_for(lambda: bridge.status().stalled != "", timeout + 10.0), (
            bridge.status().state, bridge.status().status_text)
        detected_s = time.monotonic() - stopped_at
        st = bridge.status()
        print(f"stalled reported {detected_s:.1f} s after the speed limit 0: {st.stalled}")
        # the watchdog reports how long it saw no progress: past the timeout by at most its polling
        # slack (10 Hz; under load a few ticks), never less than the timeout
        said = re.search(r"no progress toward .* for (\d+\.\d) s", st.stalled)
        assert said and timeout <= float(said.group(1)) <= timeout + 1.0, st.stalled
        assert st.cells_reached < len(plan)
        assert st.health[0] == 2, st.health  # an ERROR on /diagnostics
        px4.param("MPC_XY_VEL_MAX", 12.0)  # PX4's own landing holds position with this limit
        assert _landed_and_disarmed(bridge, 90.0), bridge.status()  # the default policy: land
    finally:
        bridge.close()


def test_vehicle_held_by_px4_mid_leg_in_offboard_is_detected_and_nothing_flies_on(px4_factory):
    # A stop from outside in OFFBOARD: PX4 told to hold by its own commander (as a pilot's or a
    # GCS's mode switch would). Measured, neither a parameter stops the vehicle while it stays
    # in OFFBOARD: the speed limit 0 (MPC_XY_VEL_MAX) does not limit the setpoint's velocity
    # feed-forward, and a tilt limit of 0 (MPC_TILTMAX_AIR) left the attitude setpoint at
    # 10-19 degrees for 17 s (PX4 ulog); so the progress watchdog's own case is tested in mission
    # mode (speed limit 0, below) and on the simulator, and here the bridge must see the stop.
    px4 = px4_factory(home_cell=(1, 1))
    bridge = _three_cells_into_the_32_cell_plan(px4)
    try:
        plan = PLAN_32
        px4.command("commander", "mode", "auto:loiter")  # PX4 holds, mid-leg
        held_at = time.monotonic()
        timeout = bridge.config.progress.timeout_s
        assert wait_for(lambda: bridge.status().state != "flying", timeout), (
            bridge.status().state, bridge.status().status_text)
        st = bridge.status()
        print(f"reported {time.monotonic() - held_at:.1f} s after PX4 was told to hold: {st.status_text}")
        assert "PX4 left OFFBOARD for AUTO.LOITER" in st.status_text and st.health[0] != 0, st
        reached = st.cells_reached
        assert reached < len(plan) and not st.plan_active
        # nothing flies on: no cell is reached in the next 3 s (ends early if one is)
        assert not wait_for(lambda: bridge.status().cells_reached > reached, 3.0)
        assert bridge.status().flight_mode == "AUTO.LOITER"
        assert bridge.land().ok
        assert _landed_and_disarmed(bridge, 90.0), bridge.status()
    finally:
        bridge.close()


def _estimate_error(px4, since_wall: float) -> dict | None:
    """PX4's estimate against SIH's truth over the flight logged after ``since_wall``
    (scripts/px4_truth.py ``estimate_error``: airborne, horizontal)."""
    spec = importlib.util.spec_from_file_location("px4_truth", REPO / "scripts" / "px4_truth.py")
    truth = sys.modules.setdefault("px4_truth", importlib.util.module_from_spec(spec))
    spec.loader.exec_module(truth)
    logs = [p for p in (px4.log.parent / "log").glob("*/*.ulg") if p.stat().st_mtime > since_wall]
    return truth.estimate_error(str(max(logs, key=lambda p: p.stat().st_mtime)), 0.3) if logs else None


def test_offboard_flight_on_vision_stays_in_its_cells_by_the_truth(vision_flight):
    """GPS off, PX4's EKF2 on the companion's pose (here SIH's truth + 0.05 m noise standing in
    for the localizer) sent by the bridge: the global origin is confirmed, the flight stays in the
    plan's cells by SIH's truth from take-off to landing, and PX4's estimate is within 0.35 m of
    the truth at p95 (measured 0.29 m with GPS off and vision on, 0.49 m on GPS: docs/px4.md 12)."""
    flight = vision_flight("offboard")
    px4, bridge, feeder = flight.px4, flight.bridge, flight.feeder
    assert wait_for(lambda: bridge.vision.origin_confirmed, 10.0), bridge.status().vision
    plan = [(1, 1), (2, 1), (3, 1), (3, 2), (2, 2)]
    assert _fly(bridge, plan), bridge.status().status_text
    assert bridge.land().ok
    assert _landed_and_disarmed(bridge), bridge.status()
    assert feeder.sent > 100 and feeder.refused == 0, (feeder.sent, feeder.refused, bridge.status().vision)
    flight.close()
    assert wait_for(lambda: _truth(px4, flight.since, plan) is not None, 20.0), "PX4 wrote no flight log"
    report = _truth(px4, flight.since, plan, offboard_only=False)
    assert report.airborne_samples > 50 and report.entries == 0, report.line()
    error = _estimate_error(px4, flight.since)
    assert error is not None and error["p95_m"] < 0.35, error
