"""mission_demo ends when the flight does: a stalled-and-landed (or disarmed) vehicle ends the
demo's CoverageSearch goal (the executive sees the bridge end it) with its reason and MISSION
INCOMPLETE, not a wait for the whole timeout."""

from __future__ import annotations

import threading

import numpy as np
import pytest
from skypilot_bringup.mission_demo import run_mission
from skypilot_msgs.msg import VehicleState

from skypilot.executive_progress import VehicleSnapshot, bridge_ended
from skypilot.grid import GridMap, save_map

pytestmark = pytest.mark.ros


def _state(**kw) -> VehicleState:
    msg = VehicleState()
    for k, v in kw.items():
        setattr(msg, k, v)
    return msg


def _snapshot(msg: VehicleState):
    # as coverage_executive reads a VehicleState
    return VehicleSnapshot(connected=True, armed=msg.armed, mode=msg.flight_mode, holding=msg.holding,
                           bridge_state=msg.bridge_state, reason=msg.health_message or msg.status_text)


def test_bridge_ended_names_the_bridges_reason_and_ignores_a_flight_going_on():
    flying = _state(armed=True, bridge_state="flying", flight_mode="OFFBOARD")
    assert bridge_ended(_snapshot(flying)) == ""
    assert bridge_ended(_snapshot(_state(armed=True, bridge_state="replan_hold"))) == ""
    stalled = _state(armed=True, bridge_state="landing", flight_mode="AUTO.LAND",
                     health_message="flight stalled: no progress toward (17.00, 13.00, 0.86) m")
    assert bridge_ended(_snapshot(stalled)) == \
        "the bridge is landing: flight stalled: no progress toward (17.00, 13.00, 0.86) m"


def _external_vehicle(**kw):
    from skypilot.mavlink.frames import FieldFrame, GeoPoint
    from skypilot.sim.vehicle import PX4_SITL_HOME, SimConfig, SimVehicle
    frame = FieldFrame(geo_origin=PX4_SITL_HOME, resolution=2.0, origin=(0.0, 0.0))
    lat, lon = frame.enu_to_geo(1.0, 1.0)
    return SimVehicle(SimConfig(url="udpin:127.0.0.1:0", home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m),
                                **kw)).start()


def _stop_after(vehicle, metres: float, stop: threading.Event) -> None:
    """Once the vehicle has flown ``metres`` from home it stops moving sideways (mid-leg)."""
    while not stop.wait(0.05):
        n, e, _ = vehicle.snapshot()["pos_ned"]
        if vehicle.snapshot()["armed"] and np.hypot(n, e) >= metres:
            with vehicle._lock:
                vehicle.config.max_speed_m_s = 0.0
            return


@pytest.mark.slow  # about 30 s: take-off, a few cells, the 8 s watchdog, the landing
def test_a_stalled_and_landed_flight_ends_the_demo_with_its_reason(tmp_path):
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True
    obstacles[0, 4] = obstacles[4, 0] = True
    save_map(GridMap(obstacles=obstacles, resolution=2.0), tmp_path / "field.yaml")
    vehicle = _external_vehicle(max_speed_m_s=4.0, estimator_startup_s=0.0,
                                params={"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2})
    stop = threading.Event()
    stopper = threading.Thread(target=_stop_after, args=(vehicle, 4.5, stop), daemon=True)
    stopper.start()
    try:
        report = run_mission(str(tmp_path / "field.yaml"), (0, 0), "", time_scale=1.0, speed=2.0,
                             timeout_s=300.0, out_dir=None, quiet=True, record="",
                             autopilot=vehicle.url_for_client)
    finally:
        stop.set()
        vehicle.stop()
    assert vehicle.config.max_speed_m_s == 0.0  # the stop happened mid-flight
    assert "no progress toward" in report.ended, report.ended
    assert any(m.startswith("flight ended: the bridge is") for m in report.messages), report.messages
    assert not report.covered
