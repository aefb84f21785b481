"""The simulated PX4 on vision velocity (sim_vision.py): between samples it dead-reckons on its
velocity estimate; on vision position alone that lags the truth (``ev_velocity_lag``), with
EKF2_EV_CTRL bit 2 and a velocity in the sample it is the sample's. Stepped by hand as in
test_sim_vision.py; the companion's ODOMETRY is the bridge's encoding (vision.odometry_from_pose)."""

from __future__ import annotations

import math

import pytest
from test_sim_vision import BOUNDS, COMPANION, DT, FIELD, HOME_ENU, deliver, estimate_enu, truth_enu

from skypilot.mavlink.vision import VisionPose, odometry_from_pose, origin_message
from skypilot.mavlink.vision_velocity import Velocity
from skypilot.sim.sim_config import PX4_SITL_HOME, SimConfig
from skypilot.sim.vehicle import SimVehicle


def vehicle(lag: float, **params) -> SimVehicle:
    lat, lon = FIELD.enu_to_geo(*HOME_ENU)
    v = SimVehicle(SimConfig(home=type(PX4_SITL_HOME)(lat, lon, PX4_SITL_HOME.alt_m), estimator_startup_s=0.0,
                             ev_velocity_lag=lag, params={k: float(x) for k, x in params.items()}))
    v._send = lambda m: None
    deliver(v, origin_message(COMPANION, 1, PX4_SITL_HOME))
    return v


def odometry(x: float, y: float, velocity: tuple[float, float] | None):
    pose = VisionPose(x, y, 0.0, 0.01, 0.01, 0.0, 100.0)
    v = Velocity(velocity[0], velocity[1], 0.01, 0.01, 100.0) if velocity else None
    return odometry_from_pose(pose, 100.0, 0.5, BOUNDS, velocity=v).encode(COMPANION)


def gap_drift(ev_ctrl: int, lag: float, sent_velocity: tuple[float, float] | None, gap_s: float = 0.8) -> float:
    """East at 1 m/s, exact poses at 10 Hz for 3 s, then none for ``gap_s`` (inside PX4's 1 s
    vision timeout): the estimate minus the truth, east, at the gap's end."""
    v = vehicle(lag, EKF2_GPS_CTRL=0, EKF2_EV_CTRL=ev_ctrl)
    steps = int(round(3.0 / DT))
    for i in range(steps + int(round(gap_s / DT))):
        if i < steps and i % 5 == 0:
            deliver(v, odometry(*truth_enu(v), sent_velocity))
        v.pos[1] += 1.0 * DT  # NED east
        v.vel = [0.0, 1.0, 0.0]  # the truth's velocity this step (unarmed physics zeroes it after)
        v._physics(DT, 0.0)
    assert v.horizontal_source() == "vision"
    return estimate_enu(v)[0] - truth_enu(v)[0]


def test_on_vision_position_alone_px4_dead_reckons_a_gap_on_a_lagging_velocity() -> None:
    drift = gap_drift(ev_ctrl=1, lag=0.3, sent_velocity=None)
    assert drift == pytest.approx(-0.3 * (0.8 - 0.2), abs=0.05)  # 0.3 m/s behind for the gap less one hold
    assert gap_drift(ev_ctrl=1, lag=0.0, sent_velocity=None) == pytest.approx(0.0, abs=0.01)


def test_with_vision_velocity_fused_the_gap_drifts_by_the_sent_velocitys_error() -> None:
    assert gap_drift(ev_ctrl=5, lag=0.3, sent_velocity=(1.0, 0.0)) == pytest.approx(0.0, abs=0.02)
    assert gap_drift(ev_ctrl=5, lag=0.3, sent_velocity=(1.2, 0.0)) == pytest.approx(0.2 * 0.6, abs=0.04)


def test_a_velocity_is_not_fused_unless_ekf2_ev_ctrl_asks_for_it() -> None:
    v = vehicle(0.3, EKF2_GPS_CTRL=0, EKF2_EV_CTRL=1)
    deliver(v, odometry(*HOME_ENU, (1.0, 0.0)))
    assert v.vision_fused == 1 and v.vision_velocity_fused == 0
    assert gap_drift(ev_ctrl=1, lag=0.3, sent_velocity=(1.0, 0.0)) == pytest.approx(-0.18, abs=0.05)
    v = vehicle(0.3, EKF2_GPS_CTRL=0, EKF2_EV_CTRL=5)
    deliver(v, odometry(*HOME_ENU, (1.0, 0.0)))
    assert v.vision_velocity_fused == 1


def test_a_velocity_in_another_frame_or_with_a_nan_is_not_fused_as_px4_does_not() -> None:
    v = vehicle(0.0, EKF2_GPS_CTRL=0, EKF2_EV_CTRL=5)
    body = COMPANION.odometry_encode(0, 1, 12, 0.0, 0.0, 0.0, [math.nan, 0, 0, 0], 1.0, 0.0, 0.0,
                                     math.nan, math.nan, math.nan, [0.0] * 21, [0.0] * 21, 0, 2, 100)
    no_vz = COMPANION.odometry_encode(0, 1, 1, 0.0, 0.0, 0.0, [math.nan, 0, 0, 0], 1.0, 0.0, math.nan,
                                      math.nan, math.nan, math.nan, [0.0] * 21, [0.0] * 21, 0, 2, 100)
    deliver(v, body)
    deliver(v, no_vz)
    assert v.vision_fused == 2 and v.vision_velocity_fused == 0
