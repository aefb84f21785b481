"""The bridge's vision stream against the simulated PX4 over a real UDP MAVLink link, GPS off:
the origin sent and confirmed, no position until the poses flow, PX4's position from them, a
refused pose on the health, and the EKF2 advice for a companion localizer."""

from __future__ import annotations

import math
import threading
import time

from test_mavlink_support import wait_until

from skypilot.mavlink import BridgeConfig, LinkConfig, VehicleBridge
from skypilot.mavlink.bridge_types import HEALTH_ERROR
from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.mavlink.vision import VisionConfig, VisionPose
from skypilot.sim.sim_config import PX4_SITL_HOME, SimConfig
from skypilot.sim.vehicle import SimVehicle

FIELD = FieldFrame(geo_origin=PX4_SITL_HOME)
HOME_ENU = (3.0, 3.0)  # cell (1, 1)
GPS_OFF = {"EKF2_GPS_CTRL": 0.0, "EKF2_EV_CTRL": 1.0, "EKF2_EV_DELAY": 10.0, "EKF2_HGT_REF": 2.0,
           "EKF2_RNG_CTRL": 2.0, "EKF2_EVP_NOISE": 0.05}


def _sim(**params: float) -> SimVehicle:
    lat, lon = FIELD.enu_to_geo(*HOME_ENU)
    return SimVehicle(SimConfig(url="udpin:127.0.0.1:0", home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m),
                                estimator_startup_s=0.0, params={**GPS_OFF, **params})).start()


def _bridge(sim: SimVehicle) -> VehicleBridge:
    return VehicleBridge(BridgeConfig(
        link=LinkConfig(url=sim.url_for_client), link_mode="offboard", origin_lat=PX4_SITL_HOME.lat_deg,
        origin_lon=PX4_SITL_HOME.lon_deg, vision=VisionConfig("on"))).open()


class Poses:
    """The localizer's stand-in: the vehicle's home pose, stamped now, at 10 Hz."""

    def __init__(self, bridge: VehicleBridge) -> None:
        self.bridge, self.stop = bridge, threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self) -> None:
        while not self.stop.wait(0.1):
            now = time.time()
            self.bridge.send_vision(VisionPose(HOME_ENU[0], HOME_ENU[1], 0.0, 1e-3, 1e-3, 0.0, now), now)

    def close(self) -> None:
        self.stop.set()
        self.thread.join(2.0)


def test_gps_off_px4_gets_its_position_from_the_poses_the_bridge_sends() -> None:
    sim = _sim()
    bridge = _bridge(sim)
    poses = None
    try:
        assert wait_until(lambda: bridge.vision.decided and bridge.flies_on_vision, 15.0), bridge.status().vision
        assert wait_until(lambda: bridge.vision.origin_confirmed, 10.0), bridge.status().vision
        assert sim.global_origin is not None and sim.global_origin.lat_e7 == PX4_SITL_HOME.lat_e7
        # GPS off, no pose yet: no position, once PX4 has said so. Its first ESTIMATOR_STATUS goes
        # to nobody when the bridge's first datagram comes after it (udpin), and until the next, 1 s
        # on, the bridge takes LOCAL_POSITION_NED as valid (PX4 sends it unaided too): 7 of 10 failed
        # here with the bridge opened 0.2 s late, as under load
        assert wait_until(lambda: bridge.estimate.seen, 5.0), "no ESTIMATOR_STATUS from the sim"
        assert not sim.position_valid() and bridge.position_enu() is None
        poses = Poses(bridge)
        # PX4 says it is aided in its next ESTIMATOR_STATUS (1 Hz) after the first fused pose: 0-1 s
        # on, so 1-10 poses in, by where in that second the poses began (a late start under load:
        # "1 > 5" when the count was asserted at the first aided status). Wait for all of it.
        assert wait_until(lambda: bridge.estimate.aiding and bridge.position_enu() is not None
                          and sim.vision_fused > 5 and bridge.vision.sent > 5, 15.0), \
            (bridge.estimate.aiding, sim.vision_fused, bridge.vision.sent)
        x, y, _ = bridge.position_enu()
        assert math.dist((x, y), HOME_ENU) < 0.2, (x, y)
        assert "origin confirmed" in bridge.status().vision
    finally:
        if poses is not None:
            poses.close()
        bridge.close()
        sim.stop()


def test_a_bad_pose_is_an_error_on_the_health_and_nothing_goes_to_px4() -> None:
    sim = _sim()
    bridge = _bridge(sim)
    try:
        assert wait_until(lambda: bridge.vision.decided and bridge.link.connected, 15.0)
        now = time.time()
        out = bridge.send_vision(VisionPose(math.nan, 3.0, 0.0, 1e-3, 1e-3, 0.0, now), now)
        assert not out.ok and "not finite" in out.message
        level, words = bridge.status().health
        assert level == HEALTH_ERROR and "vision pose not sent: pose not finite" in words
        assert sim.vision_fused == 0 and sim.vision_refused == 0  # nothing reached it
    finally:
        bridge.close()
        sim.stop()


def test_the_parameter_check_advises_the_ekf2_settings_for_a_companion_localizer() -> None:
    sim = _sim(EKF2_GPS_CTRL=7.0, EKF2_EV_CTRL=15.0)  # PX4's defaults
    bridge = _bridge(sim)
    try:
        assert wait_until(lambda: bridge.params_checked, 15.0)
        warnings = bridge.status().param_warnings
        assert any(w.startswith("EKF2_EV_CTRL=15") for w in warnings), warnings
        assert any(w.startswith("EKF2_GPS_CTRL=7") for w in warnings), warnings
    finally:
        bridge.close()
        sim.stop()


def test_px4_gating_trusted_poses_is_told_by_its_ratio_and_reset_by_the_bridge_before_its_own_second() -> None:
    # s19 s11 on PX4 SIH: the poses right, PX4's estimate 0.65-1.64 m off them and its EV test ratio
    # over 1 for about 1 s, twice, until its own "fusion failing" reset. The bridge asks ESTIMATOR_STATUS
    # at 10 Hz, sees the ratio, and steps reset_counter once three trusted poses agree
    sim = _sim()
    bridge = _bridge(sim)
    poses = None
    try:
        assert wait_until(lambda: bridge.vision.decided and bridge.link.connected, 15.0)
        poses = Poses(bridge)
        assert wait_until(lambda: sim.vision_fused > 10 and bridge.position_enu() is not None, 15.0)
        assert wait_until(lambda: abs((sim.intervals.get(230) or 0) - 0.1) < 1e-9, 5.0), sim.intervals.get(230)  # asked at 10 Hz
        assert bridge.vision.resets.gate_resets == 0 and sim.vision_counter_resets == 0
        with sim._lock:  # PX4's estimate 2.5 m north of the truth, its dead reckoning with it: its gate
            # (5 sigma, the sigma growing 0.3 m/s since the last fused sample) opens that far only after its 1 s
            sim.nav_error[0] += 2.5
            sim.pos[0] += 2.5
            sim._vision_target = (sim._vision_target[0] + 2.5, sim._vision_target[1])
        t0 = time.monotonic()
        assert wait_until(lambda: sim.vision_counter_resets >= 1, 5.0), (sim.vision_rejected, sim.ev_pos_ratio)
        took = time.monotonic() - t0
        assert sim.vision_resets - sim.vision_counter_resets <= 1  # the start's only: not PX4's own 1-s reset
        assert bridge.vision.resets.gate_resets >= 1 and sim.vision_rejected >= 3
        assert "resets while PX4 gated trusted poses" in bridge.status().vision
        x, y, _ = bridge.position_enu() or (math.nan, math.nan, 0.0)
        assert wait_until(lambda: math.dist(bridge.position_enu()[:2], HOME_ENU) < 0.2, 2.0), (x, y, took)
    finally:
        if poses is not None:
            poses.close()
        bridge.close()
        sim.stop()

