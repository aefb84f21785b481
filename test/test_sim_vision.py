"""The simulated PX4's horizontal position source (skypilot.sim.sim_vision): GNSS with the error PX4
SIH showed (0.4-1.2 m), external vision (ODOMETRY about the global origin the companion sets, with
EKF2_EV_DELAY), and no source at all (GPS off, no vision: no position, arming refused).

The vehicle is stepped by hand (no socket, no thread): ``_physics`` at 50 Hz of sim time, and the
companion's messages go through the vehicle's own decoder (``codec.unpack`` then ``_handle``)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pymavlink.dialects.v20 import common as mavlink2

from skypilot.grid import GridMap
from skypilot.mavlink import px4
from skypilot.mavlink.frames import FieldFrame
from skypilot.mavlink.vision import FieldBounds, VisionPose, odometry_from_pose, origin_message
from skypilot.sim.sim_config import PX4_SITL_HOME, SimConfig
from skypilot.sim.vehicle import SimVehicle

FIELD = FieldFrame(geo_origin=PX4_SITL_HOME)  # the demo's: the global origin the bridge sends
HOME_ENU = (1.0, 1.0)  # SIH's home: the centre of cell (0, 0)
BOUNDS = FieldBounds(0.0, 0.0, 20.0, 20.0)
COMPANION = mavlink2.MAVLink(None, 1, 191)
DT = 0.02


def vehicle(**params) -> tuple[SimVehicle, list]:
    lat, lon = FIELD.enu_to_geo(*HOME_ENU)
    v = SimVehicle(SimConfig(home=type(PX4_SITL_HOME)(lat, lon, PX4_SITL_HOME.alt_m), estimator_startup_s=0.0,
                             params={k: float(x) for k, x in params.items()}))
    sent: list = []
    v._send = sent.append  # what it would put on the link
    return v, sent


def deliver(v: SimVehicle, msg) -> None:
    for m in v.codec.unpack(bytes(msg.pack(COMPANION))):
        v._handle(m)


def run(v: SimVehicle, seconds: float, each=None) -> None:
    for _ in range(int(round(seconds / DT))):
        v._physics(DT, 0.0)
        if each is not None:
            each()


def truth_enu(v: SimVehicle) -> tuple[float, float]:
    n, e, _ = v.truth_ned()
    return HOME_ENU[0] + e, HOME_ENU[1] + n


def estimate_enu(v: SimVehicle) -> tuple[float, float]:
    n, e, _ = v.estimate_ned()
    return HOME_ENU[0] + e, HOME_ENU[1] + n


def odometry(x: float, y: float, stamp_s: float = 100.0):
    pose = VisionPose(x, y, 0.0, 0.01, 0.01, 0.0, stamp_s)
    return odometry_from_pose(pose, stamp_s, 0.5, BOUNDS).encode(COMPANION)


def test_on_gnss_the_estimate_is_0_4_to_1_2_m_off_the_truth_and_the_truth_stays_put():
    v, _ = vehicle()
    assert v.horizontal_source() == "gps"
    errors = []
    run(v, 10.0)
    run(v, 120.0, each=lambda: errors.append(math.dist(estimate_enu(v), truth_enu(v))))
    assert 0.4 - 0.05 <= min(errors) and max(errors) <= 1.2 + 0.05
    assert max(errors) - min(errors) > 0.5  # it swings, as on SIH
    assert truth_enu(v) == pytest.approx(HOME_ENU, abs=1e-9)  # standing: only the estimate moved
    assert v.position_valid() and not v.prearm_failure()


def test_gps_off_and_no_vision_has_no_position_and_arming_is_refused_with_px4s_reason():
    v, _ = vehicle(EKF2_GPS_CTRL=0)
    run(v, 1.0)
    assert v.horizontal_source() == "none" and not v.position_valid()
    names = [name for name, _text, _c in v.prearm_checks()]
    assert "check_modes_local_pos" in names and "check_modes_global_pos" in names
    assert v._arm_disarm(True, False) == px4.MAV_RESULT_TEMPORARILY_REJECTED and not v.armed


def test_the_global_origin_is_taken_and_answered():
    v, sent = vehicle(EKF2_GPS_CTRL=0)
    deliver(v, origin_message(COMPANION, 1, PX4_SITL_HOME))
    assert v.global_origin is not None and v.global_origin.lat_e7 == PX4_SITL_HOME.lat_e7
    answers = [m for m in sent if m.get_type() == "GPS_GLOBAL_ORIGIN"]
    assert answers and (answers[-1].latitude, answers[-1].longitude) == (PX4_SITL_HOME.lat_e7, PX4_SITL_HOME.lon_e7)


def test_with_vision_the_estimate_follows_the_vision_sample_about_the_global_origin():
    v, _ = vehicle(EKF2_GPS_CTRL=0, EKF2_EV_CTRL=1)
    deliver(v, origin_message(COMPANION, 1, PX4_SITL_HOME))
    # the localizer says the vehicle is 0.3 m north of where it truly is (field ENU)
    run(v, 2.0, each=lambda: deliver(v, odometry(HOME_ENU[0], HOME_ENU[1] + 0.3)))
    assert v.horizontal_source() == "vision" and v.position_valid() and not v.prearm_failure()
    ex, ey = estimate_enu(v)
    assert (ex, ey) == (pytest.approx(1.0, abs=0.01), pytest.approx(1.3, abs=0.01))
    assert truth_enu(v) == pytest.approx(HOME_ENU, abs=1e-9)
    assert v.vision_fused > 0


def test_a_sample_older_than_ekf2_ev_delay_shows_as_an_error_along_the_track():
    def flown(latency_s: float, delay_ms: float) -> float:
        v, _ = vehicle(EKF2_GPS_CTRL=0, EKF2_EV_CTRL=1, EKF2_EV_DELAY=delay_ms)
        deliver(v, origin_message(COMPANION, 1, PX4_SITL_HOME))
        track: list[tuple[float, float]] = []

        def step() -> None:  # the truth moves north at 1 m/s; the localizer is exact but latency_s late
            v.pos[0] += 1.0 * DT
            track.append(truth_enu(v))
            late = track[max(0, len(track) - 1 - int(round(latency_s / DT)))]
            deliver(v, odometry(*late))
        run(v, 3.0, each=step)
        return estimate_enu(v)[1] - truth_enu(v)[1]  # north: + ahead of the truth, - behind

    assert flown(0.1, 100.0) == pytest.approx(0.0, abs=0.03)  # the delay PX4 is told is the real one
    assert flown(0.2, 0.0) == pytest.approx(-0.2, abs=0.03)   # told 0, the pose is 0.2 s (0.2 m) behind


def test_vision_is_not_fused_when_ekf2_ev_ctrl_says_no_nor_when_malformed_and_times_out_after_a_second():
    v, _ = vehicle(EKF2_GPS_CTRL=0, EKF2_EV_CTRL=0)
    run(v, 0.5, each=lambda: deliver(v, odometry(*HOME_ENU)))
    assert v.horizontal_source() == "none" and v.vision_fused == 0
    v, _ = vehicle(EKF2_GPS_CTRL=0, EKF2_EV_CTRL=1)
    bad = COMPANION.odometry_encode(0, 1, 12, math.nan, 0.0, 0.0, [math.nan, 0, 0, 0], *[math.nan] * 6,
                                    [0.0] * 21, [0.0] * 21, 0, 2, 100)
    deliver(v, bad)
    assert v.vision_refused == 1 and v.horizontal_source() == "none"
    deliver(v, odometry(*HOME_ENU))
    assert v.horizontal_source() == "vision"
    run(v, 1.2)  # no more samples
    assert v.horizontal_source() == "none" and not v.position_valid()


def test_collisions_are_counted_by_the_truth_not_the_estimate():
    obstacles = np.zeros((10, 10), dtype=bool)
    obstacles[1, 2] = True  # cell (2, 1): ENU x 4-6, y 2-4
    lat, lon = FIELD.enu_to_geo(*HOME_ENU)
    v = SimVehicle(SimConfig(home=type(PX4_SITL_HOME)(lat, lon, PX4_SITL_HOME.alt_m), estimator_startup_s=0.0,
                             truth_map=GridMap(obstacles=obstacles, resolution=2.0), truth_home_enu=HOME_ENU,
                             gps_error_m=0.0, gps_error_swing_m=0.0))
    v.landed = False
    v.nav_error = [-0.8, 0.0]  # the estimate 0.8 m south of the truth
    v.pos = [0.7, 3.5, -0.8]  # estimate ENU (4.5, 1.7): free cell (2, 0); truth ENU (4.5, 2.5): cell (2, 1)
    v._check_collision(0.0)
    assert v.collisions == 1 and v.collision_cells == ((2, 1),)


def test_its_truth_goes_out_as_sih_sends_it_and_sih_truth_decodes_the_truth_not_the_estimate():
    import socket

    from skypilot.sim.sih_truth import TruthDecoder, TruthStream

    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as rx:
        rx.bind(("127.0.0.1", 0))
        rx.settimeout(5.0)
        lat, lon = FIELD.enu_to_geo(*HOME_ENU)
        v = SimVehicle(SimConfig(home=type(PX4_SITL_HOME)(lat, lon, PX4_SITL_HOME.alt_m), estimator_startup_s=0.0,
                                 truth_url=f"udpout:127.0.0.1:{rx.getsockname()[1]}"))
        v.nav_error = [0.6, -0.4]
        v.pos = [5.0, 7.0, -0.8]
        v.yaw = math.pi / 2  # NED yaw: facing east
        v._send_truth()
        poses = TruthStream(TruthDecoder(FIELD, ground_alt_m=PX4_SITL_HOME.alt_m)).feed(rx.recv(4096))
        v.stop()
    assert len(poses) == 1
    p = poses[0]
    assert (p.x, p.y) == (pytest.approx(HOME_ENU[0] + 7.4, abs=0.02), pytest.approx(HOME_ENU[1] + 4.4, abs=0.02))
    assert p.z == pytest.approx(-v.truth_ned()[2], abs=0.01)  # the true height (the estimate reads 0.8)
    assert estimate_enu(v) != pytest.approx((p.x, p.y), abs=0.3)
