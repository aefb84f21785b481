"""The simulated PX4's EKF2 innovation gate on vision and its resets (sim_vision._vision_gate), as
PX4 9ececfd: after a gap in which its dead reckoning drifted, accurate samples are rejected until
its 1-s "fusion failing" reset (s18 s6 on PX4 SIH: 3 s of accurate poses rejected after a 1.4 s
stall), unless the sample's reset_counter changed: then it resets to the sample at once."""

from __future__ import annotations

import math
from dataclasses import replace

from test_sim_vision import BOUNDS, COMPANION, DT, HOME_ENU, deliver, estimate_enu, run, truth_enu, vehicle

from skypilot.mavlink.vision import VisionPose, odometry_from_pose, origin_message
from skypilot.sim.sim_config import PX4_SITL_HOME


def _sample(xy: tuple[float, float], reset_counter: int = 0):
    odo = odometry_from_pose(VisionPose(xy[0], xy[1], 0.0, 0.0025, 0.0025, 0.0, 100.0), 100.0, 0.5, BOUNDS)
    return replace(odo, reset_counter=reset_counter).encode(COMPANION)


def _drifted(gap_s: float = 0.6, drift_m: float = 3.0):
    """Fusing accurate samples at home, then none for ``gap_s`` while the estimate drifts
    ``drift_m`` east of the truth (PX4's dead reckoning in a stall)."""
    v, _ = vehicle(EKF2_GPS_CTRL=0, EKF2_EV_CTRL=1)
    deliver(v, origin_message(COMPANION, 1, PX4_SITL_HOME))
    run(v, 1.0, each=lambda: deliver(v, _sample(truth_enu(v))))
    assert math.dist(estimate_enu(v), truth_enu(v)) < 0.01
    run(v, gap_s)
    _drift(v, drift_m)
    return v


def _drift(v, east_m: float) -> None:
    """The estimate (and the dead reckoning it follows) moved ``east_m`` off the truth."""
    v.nav_error[1] += east_m
    v.pos[1] += east_m
    v._vision_target = (v._vision_target[0], v._vision_target[1] + east_m)


def _error_after(v, seconds: float, counter: int = 0) -> float:
    run(v, seconds, each=lambda: deliver(v, _sample(truth_enu(v), counter)))
    return math.dist(estimate_enu(v), truth_enu(v))


def test_after_a_drift_accurate_samples_are_rejected_until_the_fusion_failing_reset():
    v = _drifted()
    rejected = v.vision_rejected
    assert _error_after(v, 0.3) > 2.9  # the gate keeps the estimate where it drifted
    assert v.vision_rejected > rejected
    assert _error_after(v, 0.3) < 0.05  # 1 s after the last fused sample: reset to vision
    assert v.vision_resets >= 2  # the start and this one


def test_a_stepped_reset_counter_resets_to_the_first_sample_after_the_gap():
    v = _drifted()
    resets = v.vision_resets
    assert _error_after(v, DT, counter=1) < 0.05
    assert v.vision_resets == resets + 1 and v.vision_rejected == 0


def test_samples_within_the_gate_are_fused_as_before():
    v = _drifted(drift_m=0.3)  # 0.3 m: inside 5 sigma
    assert _error_after(v, 0.5) < 0.05 and v.vision_rejected == 0


def test_a_gate_of_its_own_is_ekf2_evp_gate():
    v, _ = vehicle(EKF2_GPS_CTRL=0, EKF2_EV_CTRL=1, EKF2_EVP_GATE=50.0)
    deliver(v, origin_message(COMPANION, 1, PX4_SITL_HOME))
    run(v, 1.0, each=lambda: deliver(v, _sample(HOME_ENU)))
    run(v, 0.6)
    _drift(v, 3.0)
    assert _error_after(v, 0.3) < 0.2 and v.vision_rejected == 0  # fused (the EKF gain: tau 0.1 s)


def _status_ratio(v) -> float:
    v._send_estimator_status()
    return float(v._send.__self__[-1].pos_horiz_ratio)  # the list the vehicle sends to


def test_estimator_status_says_how_far_over_its_gate_the_last_sample_was():
    # PX4 9ececfd: ESTIMATOR_STATUS pos_horiz_ratio is the square root of the EV position test ratio
    # while vision fuses (ekf_helper.cpp 351-354): over 1 for a rejected sample. The bridge reads it
    # to tell PX4 gating good poses (vision_reset)
    v = _drifted()
    _error_after(v, 0.1)
    assert v.vision_rejected > 0 and _status_ratio(v) > 1.0
    v2 = _drifted(drift_m=0.3)
    _error_after(v2, 0.1)
    assert 0.0 < _status_ratio(v2) < 1.0
    _error_after(v, DT, counter=1)  # a stepped counter: reset, nothing over the gate
    assert _status_ratio(v) == 0.0 and v.vision_counter_resets == 1
