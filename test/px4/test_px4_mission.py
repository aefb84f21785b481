"""Mission mode against real PX4 SITL (SIH quadrotor): a plan with corners beside cells that are
not the plan's, flown as a PX4 mission (AUTO.MISSION) to its end, landed and disarmed, and by
SIH's own ground truth never outside the plan's cells from take-off to landing
(docs/px4_mission_mode.md); the same on external vision, GPS off. Skipped without PX4_SITL_DIR
(conftest.py)."""

from __future__ import annotations

import math
import time

import pytest
from test_px4_sitl import (
    _estimate_error,
    _fly,
    _landed_and_disarmed,
    _truth,
    open_bridge,
    wait_for,
)

pytestmark = pytest.mark.px4

# an S over three rows: each of its four corners has a cell beyond it that is not the plan's
# ((4, 1), (4, 2), (0, 2), (0, 3)), where PX4's corner at speed took the vehicle on SIH
PLAN_S = [(1, 1), (2, 1), (3, 1), (3, 2), (2, 2), (1, 2), (1, 3), (2, 3), (3, 3)]


def test_a_mission_with_corners_flies_to_its_end_inside_the_plan_cells(px4_factory):
    px4 = px4_factory(home_cell=(1, 1))
    bridge = open_bridge(px4, link_mode="mission", altitude_m=1.5, arm_timeout_s=90.0)
    since = time.time()
    try:
        assert _fly(bridge, PLAN_S, timeout_s=180.0), bridge.status().status_text
        st = bridge.status()
        assert not st.stalled, st.stalled
        assert (math.floor(st.position_enu[0] / 2), math.floor(st.position_enu[1] / 2)) == (3, 3)
        assert bridge.land().ok
        assert _landed_and_disarmed(bridge), bridge.status()
    finally:
        bridge.close()
    assert wait_for(lambda: _truth(px4, since, PLAN_S) is not None, 20.0), "PX4 wrote no flight log"
    report = _truth(px4, since, PLAN_S, offboard_only=False)  # take-off to landing
    assert report.airborne_samples > 50 and report.entries == 0, report.line()


def test_a_mission_on_vision_with_gps_off_flies_to_its_end_inside_the_plan_cells(vision_flight):
    """The same S in AUTO.MISSION with PX4's EKF2 on the companion's pose (GPS off; SIH's truth +
    0.05 m noise at 10 Hz standing in for the radar localizer, as in the OFFBOARD vision test):
    to its end, landed and disarmed, no truth sample outside the plan's cells from take-off to
    landing, and PX4's estimate within 0.35 m of the truth at p95 (0.4-1.2 m on SIH's GNSS).
    (``--vision`` sets the take-off SIH needs with GPS off: MPC_TKO_RAMP_T 0.5, MPC_THR_HOVER 0.56.)"""
    flight = vision_flight("mission")
    px4, bridge, feeder = flight.px4, flight.bridge, flight.feeder
    assert _fly(bridge, PLAN_S, timeout_s=180.0), bridge.status().status_text
    assert not bridge.status().stalled, bridge.status().stalled
    assert bridge.land().ok
    assert _landed_and_disarmed(bridge), bridge.status()
    assert feeder.sent > 100, (feeder.sent, feeder.refused, bridge.status().vision)
    flight.close()
    assert wait_for(lambda: _truth(px4, flight.since, PLAN_S) is not None, 20.0), "PX4 wrote no flight log"
    report = _truth(px4, flight.since, PLAN_S, offboard_only=False)
    assert report.airborne_samples > 50 and report.entries == 0, report.line()
    error = _estimate_error(px4, flight.since)
    assert error is not None and error["p95_m"] < 0.35, error


def test_a_land_on_vision_once_the_poses_stop_comes_down_at_once_where_it_is(vision_flight, caplog):
    """The poses stop at the mission's end (the feeder closed: the radar's degenerate fixes in
    the demo's last cell, s16 q6 / q14): the land's settle does not wait out land_settle_s (8 s)
    and no way back is flown without poses; PX4 lands where it is and disarms. Where the truth
    comes down is PX4's blind descent, not the bridge's: s17 (1.5 m, 3.5 s without poses) it stayed
    in the plan's cells once and went 0.30 m into the cell beside once, so it is not asserted."""
    flight = vision_flight("mission")
    bridge = flight.bridge
    plan = [(1, 1), (2, 1), (3, 1)]
    assert _fly(bridge, plan, timeout_s=120.0), bridge.status().status_text
    flight.feeder.close()
    with caplog.at_level("INFO", logger="skypilot.mavlink.bridge"):
        t0 = time.monotonic()
        out = bridge.land()
        settled_s = time.monotonic() - t0
    assert out.ok, out.message
    assert "land: the poses stopped" in caplog.text or "land: no pose for over" in caplog.text, caplog.text
    assert "back through" not in caplog.text and settled_s < 6.0, (settled_s, caplog.text)
    assert _landed_and_disarmed(bridge), bridge.status()
