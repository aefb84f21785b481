"""PX4's first home has no local part (issue 21; the PX4 tier's vision tests, sessions 20-21).

PX4 takes its first home from raw GNSS before its estimator has a local position (commander
HomePosition.cpp: x/y/z are filled only from a valid local position; the MAVLink stream sends the
zeroed fields with the lat/lon) and re-sets it with the local part about 2 s after the estimator
fuses one. With vision and GPS off the local frame is the field's, so that home, tied to local
(0, 0, 0), put the vehicle standing at cell (1, 1) 4.3 m off, in cell (3, 2), settled: traced on
PX4 SIH (/work/px4/s21/p2/diag/a/t7, 1 start of 8; the tier refused its plan "not at or next to the
vehicle's cell (2, 3)" in 2 of 3 runs). The home must place the vehicle where its own global
position (GLOBAL_POSITION_INT) is before the disarmed position is used (``estimate.py``)."""

from __future__ import annotations

import math
import time

from test_mavlink_support import FAST, RANGE_HEIGHT, start_bridge

from skypilot.mavlink import BridgeConfig, LinkConfig, SafetyLimits, VehicleBridge
from skypilot.mavlink.estimate import HOME_AGREE_M, EstimateWatch
from skypilot.mavlink.frames import GeoPoint, LocalProjection
from skypilot.mavlink.safety import vehicle_cell
from skypilot.sim.sim_config import SimConfig
from skypilot.sim.sim_estimator import FLAGS_AIDED
from skypilot.sim.vehicle import SimVehicle

ORIGIN = (47.397742, 8.545594)  # the field origin the bridge sent PX4 as its global origin (vision)
FIELD = {"field_width": 6, "field_height": 6, "origin": (-1.0, -1.0)}  # home: cell (0, 0)'s centre


class _Msg:
    def __init__(self, kind: str, **fields) -> None:
        self._kind = kind
        self.__dict__.update(fields)

    def get_type(self) -> str:
        return self._kind


def _geo(north: float, east: float) -> tuple[float, float]:
    return LocalProjection(GeoPoint(*ORIGIN)).reproject(north, east)


def _home(lat: float, lon: float, x: float, y: float, z: float) -> _Msg:
    return _Msg("HOME_POSITION", latitude=round(lat * 1e7), longitude=round(lon * 1e7), altitude=32000, x=x, y=y, z=z)


def _vehicle(bridge: VehicleBridge, north: float, east: float) -> None:
    """PX4's estimate with vision: local NED about the global origin, and its lat/lon from it."""
    lat, lon = _geo(north, east)
    bridge._on_message(_Msg("LOCAL_POSITION_NED", x=north, y=east, z=-0.07, vx=0.0, vy=0.0, vz=0.0))
    bridge._on_message(_Msg("GLOBAL_POSITION_INT", lat=round(lat * 1e7), lon=round(lon * 1e7), alt=32000))


def _bridge() -> VehicleBridge:
    return VehicleBridge(BridgeConfig(link=LinkConfig(url="udpin:127.0.0.1:0"), origin_lat=ORIGIN[0],
                                      origin_lon=ORIGIN[1], limits=SafetyLimits(max_speed_m_s=2.0)))


def test_the_watch_needs_the_home_to_agree_before_the_position_is_valid():
    w = EstimateWatch()
    w.on_estimator_status(FLAGS_AIDED, now=0.0)
    assert w.valid()  # no evidence against the home yet
    w.on_home_offset(4.3)
    assert not w.valid() and "HOME_POSITION places the vehicle 4.30 m from its own global position" in w.describe()
    w.on_home_offset(HOME_AGREE_M * 0.5)
    assert w.valid()
    w.on_home_offset(math.nan)
    assert not w.valid()


def test_px4s_first_home_without_a_local_part_places_nothing_until_the_home_with_one_comes():
    bridge = _bridge()
    # trial t7 on PX4 SIH: the vehicle at cell (1, 1)'s centre, NED (2.95, 2.98); the home from
    # GNSS 47.3977671, 8.5456375 with local (0, 0, 0), while the estimator already fuses vision
    bridge._on_message(_Msg("ESTIMATOR_STATUS", flags=FLAGS_AIDED))
    bridge._on_message(_home(47.3977671, 8.5456375, 0.0, 0.0, 0.0))
    _vehicle(bridge, 2.95, 2.98)
    # the old bridge: ENU (6.25, 5.75), cell (3, 2), a valid position to check a plan against
    assert bridge.position_enu() is None, bridge.position_enu()
    assert not bridge.estimate.valid() and "from its own global position" in bridge.estimate.describe()
    # 2.2 s later PX4's home with its local part: the vehicle is where it stands
    bridge._on_message(_home(47.3977687, 8.5456336, 2.98, 2.98, -0.15))
    _vehicle(bridge, 2.95, 2.98)
    pos = bridge.position_enu()
    assert pos is not None and math.dist(pos[:2], (2.98, 2.95)) < 0.1, pos
    assert vehicle_cell(bridge.config.limits, pos[0], pos[1]) == (1, 1)


def test_a_home_that_agrees_is_used_at_once_and_the_check_waits_while_armed():
    bridge = _bridge()
    bridge._on_message(_Msg("ESTIMATOR_STATUS", flags=FLAGS_AIDED))
    lat, lon = _geo(3.0, 3.0)
    bridge._on_message(_home(lat, lon, 3.0, 3.0, -0.1))
    _vehicle(bridge, 3.02, 2.97)
    pos = bridge.position_enu()
    assert pos is not None and math.dist(pos[:2], (2.97, 3.02)) < 0.05, pos
    # armed, the home PX4 set at arming is its own: not judged (the position is used as before)
    bridge._armed = True
    bridge._on_message(_home(lat, lon, 0.0, 0.0, 0.0))
    _vehicle(bridge, 5.0, 3.0)
    assert bridge.position_enu() is not None and bridge.estimate.home_agrees()


def test_the_sim_sends_px4s_gnss_home_first_and_the_bridge_places_nothing_by_it():
    """The simulated PX4 learnt it (sim_estimator.home_has_local): for home_local_delay_s after
    its estimator's first position, HOME_POSITION is the GNSS fix (1 m off here) with local
    (0, 0, 0). The old bridge placed the standing vehicle 1 m off PX4's own estimate in that
    window (and took that home for the field's origin when none is configured, for good)."""
    sim = SimVehicle(SimConfig(url="udpin:127.0.0.1:0", params=RANGE_HEIGHT, estimator_startup_s=1.0,
                               position_wander_m=0.0, position_settle_error_m=0.0, gps_error_m=1.0,
                               gps_error_swing_m=0.0, home_local_delay_s=2.0, **FAST)).start()
    bridge = start_bridge(sim, "offboard", limits=FIELD, param_check="off")
    try:
        deadline, placed, off = time.monotonic() + 6.0, 0, []
        while time.monotonic() < deadline:
            pos, est = bridge.position_enu(), sim.pos  # est: PX4's estimate, NED from the sim's home
            if pos is not None:  # the sim's home is the centre of cell (0, 0): field ENU (0, 0)
                placed += 1
                if math.hypot(pos[0] - est[1], pos[1] - est[0]) > 0.3:
                    off.append((round(pos[0], 2), round(pos[1], 2), round(est[1], 2), round(est[0], 2)))
            time.sleep(0.05)
        assert placed > 20 and not off, (placed, off[:3], bridge.estimate.describe())
    finally:
        bridge.close()
        sim.stop()
