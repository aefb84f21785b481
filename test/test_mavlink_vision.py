"""vision.py: the localizer's pose in field ENU -> the ODOMETRY PX4 9ececfd decodes
(docs/px4_vision.md), the refusals, the auto decision and the EKF2 advice."""

from __future__ import annotations

import math

import pytest
from pymavlink.dialects.v20 import common as mavlink2

from skypilot.mavlink import BridgeConfig
from skypilot.mavlink.bridge_types import HEALTH_ERROR, HEALTH_OK, HEALTH_WARN
from skypilot.mavlink.bridge_vision import VisionStream
from skypilot.mavlink.frames import GeoPoint
from skypilot.mavlink.params import check_vision_params
from skypilot.mavlink.vision import (
    FieldBounds,
    Track,
    VisionConfig,
    VisionPose,
    VisionRefused,
    VisionStale,
    carry_forward,
    odometry_from_pose,
    origin_matches,
    origin_message,
    vision_wanted,
)
from skypilot.validation import ValidationError

FIELD = FieldBounds(0.0, 0.0, 20.0, 20.0)
NOW = 1000.0


def pose(**kw: float) -> VisionPose:
    values = {"x": 3.0, "y": 7.0, "z": 0.8, "var_x": 0.01, "var_y": 0.04, "cov_xy": 0.005, "stamp_s": NOW - 0.05}
    values.update(kw)
    return VisionPose(**values)


def wire(msg):
    """Through real MAVLink 2 bytes and back, as PX4 would receive it."""
    mav = mavlink2.MAVLink(None, srcSystem=1, srcComponent=191)
    return mav.decode(bytearray(msg.pack(mav)))


def test_the_pose_goes_out_in_px4_local_ned_as_vision_with_its_covariance() -> None:
    mav = mavlink2.MAVLink(None, srcSystem=1, srcComponent=191)
    got = wire(odometry_from_pose(pose(), NOW, 0.5, FIELD).encode(mav))
    assert got.get_type() == "ODOMETRY"
    assert (got.x, got.y, got.z) == pytest.approx((7.0, 3.0, -0.8))  # north = ENU y, east = ENU x
    assert got.frame_id == mavlink2.MAV_FRAME_LOCAL_NED
    assert got.child_frame_id == mavlink2.MAV_FRAME_BODY_FRD
    assert got.estimator_type == mavlink2.MAV_ESTIMATOR_TYPE_VISION
    assert got.time_usec == int(round((NOW - 0.05) * 1e6))
    cov = got.pose_covariance
    assert (cov[0], cov[1], cov[6]) == pytest.approx((0.04, 0.005, 0.01))  # north, north-east, east
    assert cov[11] == pytest.approx(1.0)
    assert math.isnan(got.q[0]) and math.isnan(got.vx) and math.isnan(got.velocity_covariance[0])
    assert got.quality == 100


@pytest.mark.parametrize("field, value, words", [
    ("x", math.nan, "not finite"), ("y", math.inf, "not finite"), ("z", -math.inf, "not finite"),
    ("var_x", math.nan, "not finite"), ("stamp_s", math.nan, "not finite"),
    ("x", 1e9, "outside the field"), ("y", -71.0, "outside the field"), ("z", 1e6, "z"),
    ("var_y", -0.1, "covariance"), ("cov_xy", 1.0, "covariance"), ("var_x", 1e7, "variance"),
])
def test_a_malformed_or_impossible_pose_is_refused_saying_why(field: str, value: float, words: str) -> None:
    with pytest.raises(VisionRefused, match=words) as caught:
        odometry_from_pose(pose(**{field: value}), NOW, 0.5, FIELD)
    assert not isinstance(caught.value, VisionStale)
    assert "\n" not in caught.value.one_line()


@pytest.mark.parametrize("stamp, words", [(NOW - 0.8, "0.80 s old"), (NOW + 3.0, "in the future")])
def test_a_stale_pose_is_refused_as_stale(stamp: float, words: str) -> None:
    with pytest.raises(VisionStale, match=words):
        odometry_from_pose(pose(stamp_s=stamp), NOW, 0.5, FIELD)


def test_a_pose_just_outside_the_field_still_goes() -> None:
    odo = odometry_from_pose(pose(x=-3.0, y=22.5), NOW, 0.5, FIELD)
    assert (odo.x, odo.y) == (22.5, -3.0)


@pytest.mark.parametrize("mode, ev_ctrl, sent", [
    ("on", None, True), ("on", 0, True), ("off", 15, False), ("auto", None, False),
    ("auto", 0, False), ("auto", 1, True), ("auto", 15, True), ("auto", 14, False),
])
def test_auto_sends_when_ekf2_ev_ctrl_fuses_horizontal_position(mode: str, ev_ctrl: float | None, sent: bool) -> None:
    assert vision_wanted(mode, ev_ctrl)[0] is sent


def test_the_global_origin_message_and_its_confirmation() -> None:
    mav = mavlink2.MAVLink(None, srcSystem=1, srcComponent=191)
    origin = GeoPoint(47.397742, 8.545594, 488.0)
    got = wire(origin_message(mav, 1, origin))
    assert (got.target_system, got.latitude, got.longitude, got.altitude) == (1, 473977420, 85455940, 488000)
    assert origin_matches(473977421, 85455939, origin)
    assert not origin_matches(473977520, 85455940, origin)  # 1.1 m north: another origin


def test_the_ekf2_advice_for_a_companion_localizer() -> None:
    good = {"EKF2_EV_CTRL": 1.0, "EKF2_GPS_CTRL": 0.0, "EKF2_EVP_NOISE": 0.05}
    assert check_vision_params(good, "on") == []
    defaults = {"EKF2_EV_CTRL": 15.0, "EKF2_GPS_CTRL": 7.0, "EKF2_EVP_NOISE": 0.1}  # PX4's
    problems = check_vision_params(defaults, "on")
    assert [p.split("=")[0] for p in problems] == ["EKF2_EV_CTRL", "EKF2_GPS_CTRL"]
    assert check_vision_params(defaults, "off") == []
    assert check_vision_params({"EKF2_EV_CTRL": 0.0, "EKF2_GPS_CTRL": 7.0}, "auto") == []  # auto: not sent
    assert "EKF2_EVP_NOISE" in check_vision_params({**good, "EKF2_EVP_NOISE": 0.5}, "on")[0]
    assert "EKF2_EV_CTRL=None" in check_vision_params({"EKF2_GPS_CTRL": 0.0}, "on")[0]


def test_the_ekf2_advice_asks_for_vision_velocity_fusion_where_the_bridge_sends_a_velocity() -> None:
    base = {"EKF2_GPS_CTRL": 0.0, "EKF2_EVP_NOISE": 0.05}
    # bit 2 (velocity) without a velocity sent does nothing in PX4: px4_sitl.sh --vision sets 5
    assert check_vision_params({**base, "EKF2_EV_CTRL": 5.0}, "on") == []
    assert check_vision_params({**base, "EKF2_EV_CTRL": 5.0}, "on", velocity=True) == []
    assert check_vision_params({**base, "EKF2_EV_CTRL": 13.0}, "on", yaw=True, velocity=True) == []
    assert check_vision_params({**base, "EKF2_EV_CTRL": 9.0}, "on", yaw=True) == []
    missing = check_vision_params({**base, "EKF2_EV_CTRL": 1.0}, "on", velocity=True)
    assert len(missing) == 1 and "EKF2_EV_CTRL=1 (want 5" in missing[0] and "velocity" in missing[0]
    height = check_vision_params({**base, "EKF2_EV_CTRL": 7.0}, "on", velocity=True)
    assert len(height) == 1 and "EKF2_EV_CTRL=7 (want 5" in height[0] and "no height" in height[0]
    assert "want 13" in check_vision_params({**base, "EKF2_EV_CTRL": 5.0}, "on", yaw=True, velocity=True)[0]


def test_vision_without_an_origin_is_one_line_naming_it() -> None:
    with pytest.raises(ValidationError, match="vision on needs origin_lat and origin_lon"):
        BridgeConfig(vision=VisionConfig("on")).validate()
    BridgeConfig(vision=VisionConfig("on"), origin_lat=47.4, origin_lon=8.5).validate()
    with pytest.raises(Exception, match="vision must be one of off, auto, on"):
        VisionConfig("sometimes").validate()
    with pytest.raises(ValidationError, match="vision_max_age_s"):
        VisionConfig("on", max_age_s=math.nan).validate()


def test_the_stream_state_reads_as_health() -> None:
    v = VisionStream()
    assert v.report(0.0) == (HEALTH_OK, "")  # off
    v.reason, v.wanted, v.origin_sent_at = "vision on", True, 0.0
    assert v.report(1.0)[0] == HEALTH_OK
    assert v.report(20.0) == (HEALTH_WARN, "vision: PX4 has not confirmed the global origin (0 poses sent (0 carried), 0 refused)")
    v.origin_confirmed, v.sent, v.last_sent_at = True, 5, 19.5
    assert v.report(20.0) == (HEALTH_OK, "vision to PX4: 5 poses sent (0 carried), 0 refused, origin confirmed")
    v.ages.extend([0.04, 0.06, 0.3])
    assert v.report(20.0)[1].endswith("origin confirmed, age p50 60 ms, max 300 ms")
    assert v.report(21.0)[0] == HEALTH_WARN  # silent for 1.5 s
    assert v.report(21.6)[0] == HEALTH_ERROR and v.report(21.6)[1].startswith("vision lost: no pose for 2.1 s")
    v.refused, v.refusal_level, v.last_refusal = 1, HEALTH_ERROR, "pose not finite: x nan"
    assert v.report(19.6) == (HEALTH_ERROR, "vision pose not sent: pose not finite: x nan (5 poses sent (0 carried), 1 refused)")


def test_a_late_pose_is_carried_by_px4s_own_displacement_to_the_send_instant() -> None:
    track = Track()
    for i in range(11):  # PX4 flies east at 2 m/s from x = 1, sampled every 50 ms
        track.add(100.0 + 0.05 * i, 1.0 + 0.1 * i, 3.0)
    late = pose(x=1.21, y=3.02, stamp_s=100.1)  # made where PX4 was 0.4 s before its latest sample
    carried = carry_forward(late, track, 100.6, max_speed_m_s=3.0)
    assert (carried.x, carried.y, carried.stamp_s) == pytest.approx((2.01, 3.02, 100.6))
    assert carried.var_x == pytest.approx(late.var_x + (0.3 * 0.5) ** 2)  # PX4's velocity error over 0.5 s
    assert track.at(100.125) == pytest.approx((1.25, 3.0))


@pytest.mark.parametrize("stamp, speed", [(99.0, 3.0), (100.6, 3.0), (100.1, 1.0)])
def test_a_pose_outside_the_track_or_a_jump_faster_than_flight_is_not_carried(stamp: float, speed: float) -> None:
    track = Track()
    for i in range(11):
        track.add(100.0 + 0.05 * i, 1.0 + 0.1 * i, 3.0)
    late = pose(stamp_s=stamp)
    assert carry_forward(late, track, 101.0, max_speed_m_s=speed) is late  # 2 m/s > 1 m/s: dead-reckoning


def test_the_track_keeps_its_horizon_in_order_and_refuses_what_is_no_position() -> None:
    track = Track(horizon_s=1.0)
    for t in (0.0, 0.5, 1.0, 1.6):
        track.add(t, t, 0.0)
    track.add(1.2, 9.0, 9.0)       # out of order
    track.add(1.7, math.nan, 0.0)  # not a position
    assert track.at(0.4) is None and track.at(1.3) == pytest.approx((1.3, 0.0))
    assert track.latest() == (1.6, (1.6, 0.0))


def test_with_yaw_on_the_heading_goes_as_a_yaw_only_ned_attitude() -> None:
    mav = mavlink2.MAVLink(None, srcSystem=1, srcComponent=191)
    east = pose(yaw=0.0, var_yaw=1e6)  # facing east (ENU yaw 0) = NED yaw 90 deg; variance unknown
    got = wire(odometry_from_pose(east, NOW, 0.5, FIELD, math.radians(1.0)).encode(mav))
    assert tuple(got.q) == pytest.approx((math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)), abs=1e-6)
    assert got.pose_covariance[20] == pytest.approx(math.radians(1.0) ** 2)  # the configured sigma
    north = pose(yaw=math.pi / 2, var_yaw=1e-5)
    got = wire(odometry_from_pose(north, NOW, 0.5, FIELD, math.radians(1.0)).encode(mav))
    assert tuple(got.q) == pytest.approx((1.0, 0.0, 0.0, 0.0), abs=1e-6)
    assert got.pose_covariance[20] == pytest.approx(1e-5)  # the pose's own
    assert math.isnan(wire(odometry_from_pose(north, NOW, 0.5, FIELD).encode(mav)).q[0])  # yaw off
    with pytest.raises(VisionRefused, match="yaw"):
        odometry_from_pose(pose(yaw=math.inf), NOW, 0.5, FIELD, math.radians(1.0))
    assert check_vision_params({"EKF2_EV_CTRL": 9.0, "EKF2_GPS_CTRL": 0.0}, "on", yaw=True) == []
    assert "want 9" in check_vision_params({"EKF2_EV_CTRL": 1.0, "EKF2_GPS_CTRL": 0.0}, "on", yaw=True)[0]


@pytest.mark.parametrize("var_x, var_y, cov_xy, sigma", [
    (0.04, 0.01, 0.0, 0.2), (0.01, 0.04, 0.0, 0.2), (0.0, 0.0, 0.0, 0.0),
    (0.05, 0.05, 0.04, 0.3),  # correlated: eigenvalues 0.09 and 0.01
    (400.0, 0.0025, 0.0, 20.0),
])
def test_horizontal_sigma_is_the_least_certain_axis(var_x: float, var_y: float, cov_xy: float, sigma: float) -> None:
    from skypilot.mavlink.vision import horizontal_sigma
    assert horizontal_sigma(var_x, var_y, cov_xy) == pytest.approx(sigma)


def test_check_sigma_passes_an_honest_fix_and_refuses_an_unsure_or_nan_one() -> None:
    from skypilot.mavlink.vision import VisionUncertain, check_sigma
    check_sigma(VisionPose(1.0, 1.0, 0.8, 1e-3, 1e-3, 0.0, NOW), 0.3)  # 0.03 m: s15's honest fixes
    for var in (400.0, 0.1, math.nan):
        with pytest.raises(VisionUncertain, match="vision_max_sigma_m 0.3"):
            check_sigma(VisionPose(1.0, 1.0, 0.8, 1e-3, var, 0.0, NOW), 0.3)


@pytest.mark.parametrize("sigma", [0.0, -1.0, math.nan, 1e3])
def test_vision_max_sigma_m_out_of_range_is_a_one_line_error(sigma: float) -> None:
    with pytest.raises(ValidationError, match="vision_max_sigma_m"):
        VisionConfig("on", max_sigma_m=sigma).validate()
