"""In the air on vision, the poses stop: the bridge lands at once, while PX4 still dead-reckons a
position (issue 21, session 22, T1; P2's proposal, the lead's 11:38). s21 m7 on PX4 SIH: no pose
for 4.6 s, PX4 declared no local position, its descend failsafe came down 1.59 m outside the field
and refused the bridge's land. ``BridgeConfig.vision_lost_action`` "land" (default): no pose sent for
``LOST_AFTER_S`` (2 s) in flight -> an ERROR ("vision lost"), hold, land where it is; "off": the old
bridge, which flew on on PX4's dead reckoning (the sim's: EKF2_NOAID_TOUT 5 s, then no position)."""

from __future__ import annotations

import time

import pytest
from test_bridge_vision_landing import FIELD, GPS_OFF, TruthPoses
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.bridge_vision import LOST_AFTER_S
from skypilot.mavlink.frames import GeoPoint
from skypilot.mavlink.vision import VisionConfig
from skypilot.sim.sim_config import PX4_SITL_HOME

ROW = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 0)]


def _fly_until_the_poses_stop(action: str):
    lat, lon = FIELD.enu_to_geo(1.0, 1.0)  # home at cell (0, 0)'s centre
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, estimator_startup_s=0.0, params=GPS_OFF,
                    home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m))
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0, altitude_m=1.5,
                          limits={"max_speed_m_s": 1.0}, origin_lat=PX4_SITL_HOME.lat_deg,
                          origin_lon=PX4_SITL_HOME.lon_deg, vision=VisionConfig("on"),
                          vision_lost_action=action)
    poses = TruthPoses(sim, bridge, 1)
    assert wait_until(lambda: bridge.position_enu() is not None, 15.0), bridge.status().vision
    assert bridge.submit_plan(ROW).ok and bridge.start().ok
    assert wait_until(lambda: bridge.status().cells_reached >= 2, 60.0), bridge.status()
    poses.close()  # the localizer stops mid-row
    return sim, bridge, time.monotonic()


def test_the_poses_stopping_in_flight_land_the_vehicle_before_px4_loses_its_position():
    sim, bridge, stopped = _fly_until_the_poses_stop("land")
    try:
        assert wait_until(lambda: bridge.status().stalled.startswith("vision lost"), LOST_AFTER_S + 3.0), \
            bridge.status()
        assert time.monotonic() - stopped < LOST_AFTER_S + 1.5
        st = bridge.status()
        assert st.health[0] == 2 and "vision lost: no pose sent to PX4" in st.stalled, st.health
        assert st.cells_reached < len(ROW)
        # PX4 told to land well before its own dead reckoning runs out (EKF2_NOAID_TOUT 5 s)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 3.0), sim.snapshot()["mode"]
        assert time.monotonic() - stopped < sim.param("EKF2_NOAID_TOUT") * 1e-6
        assert wait_until(lambda: not sim.snapshot()["armed"], 60.0), sim.snapshot()
        n, e, _ = sim.snapshot()["truth_ned"]
        off_n, off_e = sim._origin_offset
        x, y = e - off_e, n - off_n
        assert 0.0 <= x <= 12.0 and 0.0 <= y <= 2.0, (x, y)  # down on row 0, inside the field
    finally:
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("action", ["off"])
def test_with_the_policy_off_the_bridge_flies_on_without_poses(action):
    # the bridge before this change: nothing but the health's ERROR; PX4 flies on, dead-reckoning
    sim, bridge, stopped = _fly_until_the_poses_stop(action)
    try:
        assert wait_until(lambda: time.monotonic() - stopped > LOST_AFTER_S + 1.5, 10.0)
        assert not bridge.status().stalled
        assert sim.snapshot()["mode"] == "OFFBOARD" and sim.snapshot()["armed"]
    finally:
        bridge.close()
        sim.stop()
