"""The localizer's velocity to PX4 (vision_velocity.py, vision.py, bridge_vision.py): the filter
against a known motion, and what goes on the link, through real MAVLink 2 bytes decoded as PX4's
mavlink_receiver reads ODOMETRY (velocity in child_frame_id, all three finite or none)."""

from __future__ import annotations

import math
import random

import pytest
from test_bridge_vision import Stream, pose

from skypilot.mavlink import BridgeConfig
from skypilot.mavlink.vision import (
    MAV_FRAME_BODY_FRD,
    MAV_FRAME_LOCAL_NED,
    VZ_VARIANCE_M2_S2,
    FieldBounds,
    Track,
    VisionConfig,
    carry_velocity,
    odometry_from_pose,
)
from skypilot.mavlink.vision_velocity import MIN_UPDATES, Velocity, VelocityFilter

BOUNDS = FieldBounds(0.0, 0.0, 20.0, 20.0)


def fed(motion, seconds: float = 3.0, rate_hz: float = 10.0, sigma_m: float = 0.0, seed: int = 0) -> VelocityFilter:
    """A filter fed poses of ``motion(t) -> (x, y)`` at ``rate_hz``, each off by N(0, sigma_m)."""
    rng, f = random.Random(seed), VelocityFilter()
    for i in range(int(seconds * rate_hz) + 1):
        t = 100.0 + i / rate_hz
        x, y = motion(t - 100.0)
        f.add(x + rng.gauss(0, sigma_m), y + rng.gauss(0, sigma_m), 0.0004, 0.0004, t)
    return f


def test_a_steady_motion_gives_its_velocity_and_a_sigma_that_covers_the_error() -> None:
    f = fed(lambda t: (3.0 + 1.5 * t, 7.0 - 0.5 * t))
    v = f.estimate()
    assert v is not None and (v.vx, v.vy) == (pytest.approx(1.5, abs=0.01), pytest.approx(-0.5, abs=0.01))
    assert v.stamp_s == pytest.approx(103.0)
    errors, ratios = [], []
    for seed in range(40):  # noisy poses (0.03 m): the error is small and its sigma honest
        v = fed(lambda t: (3.0 + 1.5 * t, 7.0), sigma_m=0.03, seed=seed).estimate()
        assert v is not None
        errors.append(abs(v.vx - 1.5))
        ratios.append(abs(v.vx - 1.5) / math.sqrt(v.var_vx))
    assert sorted(errors)[37] < 0.4 and sorted(ratios)[37] < 2.5  # p95 of 40


def test_a_turn_is_followed_within_half_a_second() -> None:
    def turn(t: float) -> tuple[float, float]:  # east at 2 m/s, then north at 2 m/s from t = 1.5 s
        return (3.0 + 2.0 * min(t, 1.5), 7.0 + 2.0 * max(t - 1.5, 0.0))
    v = fed(turn, seconds=2.0).estimate()
    assert v is not None and abs(v.vx) < 0.3 and v.vy == pytest.approx(2.0, abs=0.3)


def test_no_estimate_until_enough_poses_and_a_gap_or_a_stamp_going_back_starts_again() -> None:
    f = VelocityFilter()
    for i in range(MIN_UPDATES):
        f.add(3.0 + 0.1 * i, 7.0, 0.0004, 0.0004, 100.0 + 0.1 * i)
        assert f.estimate() is None
    f.add(3.3, 7.0, 0.0004, 0.0004, 100.3)
    assert f.estimate() is not None
    f.add(4.0, 7.0, 0.0004, 0.0004, 101.0)  # 0.7 s later: nothing shared with before
    assert f.estimate() is None and f.restarts == 1
    f.add(4.0, 7.0, 0.0004, 0.0004, 100.9)  # back in time
    assert f.estimate() is None and f.restarts == 2
    f.add(math.nan, 7.0, 0.0004, 0.0004, 101.0)  # not a pose: ignored
    assert f.restarts == 2


def test_a_fix_that_jumps_is_skipped_and_three_in_a_row_restart_there() -> None:
    f = fed(lambda t: (3.0 + 1.0 * t, 7.0), seconds=1.0)
    f.add(6.0, 7.0, 0.0004, 0.0004, 101.1)  # 1.9 m off the track
    v = f.estimate()
    assert f.skips == 1 and v is not None and v.vx == pytest.approx(1.0, abs=0.05)
    f.add(6.1, 7.0, 0.0004, 0.0004, 101.2)
    f.add(6.2, 7.0, 0.0004, 0.0004, 101.3)
    assert f.restarts == 1 and f.estimate() is None


def test_the_odometry_carries_the_velocity_in_local_ned_with_its_variances() -> None:
    v = Velocity(1.5, -0.5, 0.04, 0.09, 100.0)  # ENU: east 1.5, north -0.5
    odo = odometry_from_pose(pose(stamp=100.0), 100.0, 0.5, BOUNDS, velocity=v)
    assert odo.velocity == (-0.5, 1.5, 0.0)  # NED
    assert (odo.velocity_covariance[0], odo.velocity_covariance[6], odo.velocity_covariance[11]) == (
        0.09, 0.04, VZ_VARIANCE_M2_S2)
    bad = odometry_from_pose(pose(stamp=100.0), 100.0, 0.5, BOUNDS, velocity=Velocity(math.nan, 0, 0.04, 0.04, 100))
    assert bad.velocity is None  # the pose goes, the velocity does not


def test_the_bridge_sends_the_filtered_velocity_and_px4_reads_it_as_ned() -> None:
    s = Stream(fuses=False)
    for i in range(8):  # east at 1 m/s, 10 Hz
        assert s.send_vision(pose(x=3.0 + 0.1 * i, stamp=100.0 + 0.1 * i), now_s=100.0 + 0.1 * i).ok
    first, last = s.link.got[0], s.link.got[-1]
    assert first.child_frame_id == MAV_FRAME_BODY_FRD and math.isnan(first.vx)  # no estimate yet
    assert last.child_frame_id == MAV_FRAME_LOCAL_NED
    assert (last.vx, last.vy, last.vz) == (pytest.approx(0.0, abs=0.02), pytest.approx(1.0, abs=0.02), 0.0)
    assert 0 < last.velocity_covariance[6] < 0.25 and last.velocity_covariance[11] == VZ_VARIANCE_M2_S2
    assert s.vision.with_velocity == 8 - MIN_UPDATES  # the first starts the filter
    assert "with velocity" in s.vision.report(100.7)[1]


def test_vision_velocity_off_sends_none() -> None:
    s = Stream(fuses=False)
    s.config = BridgeConfig(vision=VisionConfig("on", velocity=False), origin_lat=47.4, origin_lon=8.5)
    for i in range(8):
        s.send_vision(pose(x=3.0 + 0.1 * i, stamp=100.0 + 0.1 * i), now_s=100.0 + 0.1 * i)
    assert all(math.isnan(m.vx) and m.child_frame_id == MAV_FRAME_BODY_FRD for m in s.link.got)
    assert s.vision.with_velocity == 0


def test_a_late_velocity_is_carried_by_px4s_own_change_of_velocity() -> None:
    """The vehicle turns from east to north between the pose's stamp and its sending: PX4's IMU
    saw it (its own velocity in the track), the pose's velocity is moved by that change."""
    track = Track()
    for i in range(11):  # PX4: east 1 m/s until 100.2, then north 1 m/s
        t = 100.0 + 0.05 * i
        track.add(t, 3.0, 7.0, 1.0 if t <= 100.2 else 0.0, 0.0 if t <= 100.2 else 1.0)
    carried = carry_velocity(Velocity(0.9, 0.0, 0.04, 0.04, 100.1), track, now_s=100.5)
    assert (carried.vx, carried.vy, carried.stamp_s) == (pytest.approx(-0.1), pytest.approx(1.0), 100.5)
    no_velocity = Track()
    for i in range(11):
        no_velocity.add(100.0 + 0.05 * i, 3.0, 7.0)
    assert carry_velocity(Velocity(0.9, 0.0, 0.04, 0.04, 100.1), no_velocity, 100.5).vx == 0.9


def test_px4s_own_change_of_velocity_carries_the_filter_through_a_turn() -> None:
    """East at 2 m/s, turned to north at 2 m/s between t = 1.0 and 1.4 s (about 7 m/s^2): with
    PX4's change of velocity between the poses (its IMU saw the turn) the filter is on the new
    velocity at the turn's end; without it, it lags (constant velocity)."""
    def velocity(t: float) -> tuple[float, float]:
        f = min(max((t - 1.0) / 0.4, 0.0), 1.0)
        return 2.0 * (1 - f), 2.0 * f

    aided, plain = VelocityFilter(), VelocityFilter()
    x, y, step = 3.0, 7.0, 0.001
    for i in range(15):  # 10 Hz up to t = 1.4 s
        t = i / 10
        if i:
            for k in range(100):  # the true position, integrated finely
                vx, vy = velocity(t - 0.1 + (k + 0.5) * step)
                x, y = x + vx * step, y + vy * step
        before, after = velocity(max(t - 0.1, 0.0)), velocity(t)
        aided.add(x, y, 0.0004, 0.0004, 100.0 + t, (after[0] - before[0], after[1] - before[1]) if i else None)
        plain.add(x, y, 0.0004, 0.0004, 100.0 + t)
    a, p = aided.estimate(), plain.estimate()
    assert a is not None and p is not None
    assert math.hypot(a.vx - 0.0, a.vy - 2.0) < 0.1
    assert math.hypot(p.vx - 0.0, p.vy - 2.0) > 0.4  # the constant-velocity filter is still turning


def test_the_bridge_feeds_the_filter_px4s_change_of_velocity_between_the_poses_stamps() -> None:
    s = Stream(fuses=False)
    for i in range(41):  # PX4: east 1 m/s until 100.5, then north 1 m/s (its own velocity, 20 Hz)
        t = 100.0 + 0.025 * i
        s.vision.track.add(t, 3.0, 7.0, 1.0 if t < 100.5 else 0.0, 0.0 if t < 100.5 else 1.0)
    assert s.vision.track.velocity_change(100.4, 100.6) == (pytest.approx(-1.0), pytest.approx(1.0))
    assert s.vision.track.velocity_change(100.4) == (pytest.approx(-1.0), pytest.approx(1.0))
    assert s.vision.track.velocity_change(99.0, 100.6) is None
    for i in range(6):  # poses east at 1 m/s to 100.5, then one north
        t = 100.0 + 0.1 * i
        s.send_vision(pose(x=3.0 + 0.1 * i, stamp=t), now_s=t)
    s.send_vision(pose(x=3.5, y=7.1, stamp=100.6), now_s=100.6)
    v = s.vision.velocity.estimate()
    assert v is not None and math.hypot(v.vx, v.vy - 1.0) < 0.3


def test_a_velocity_older_than_its_limit_is_not_sent_but_the_pose_is() -> None:
    """A pose 0.5 s late goes out carried; its velocity does not (carried by PX4's own change of
    velocity that far it would hand PX4 its own dead-reckoning error)."""
    s = Stream()
    for i in range(25):  # PX4's own positions east at 1 m/s to 101.2 s: the late poses are carried
        s.vision.track.add(100.0 + 0.05 * i, 3.0 + 0.05 * i, 7.0)
    for i in range(6):  # east at 1 m/s, 10 Hz, sent at once
        s.send_vision(pose(x=3.0 + 0.1 * i, stamp=100.0 + 0.1 * i), now_s=100.0 + 0.1 * i)
    assert s.link.got[-1].child_frame_id == MAV_FRAME_LOCAL_NED
    assert s.send_vision(pose(x=3.6, stamp=100.6), now_s=100.85).ok  # 0.25 s late: velocity sent
    assert not math.isnan(s.link.got[-1].vx)
    assert s.send_vision(pose(x=3.7, stamp=100.7), now_s=101.2).ok  # 0.5 s late: pose only
    late = s.link.got[-1]
    assert math.isnan(late.vx) and late.child_frame_id == MAV_FRAME_BODY_FRD
