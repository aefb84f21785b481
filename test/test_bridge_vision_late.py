"""A pose's age at the send instant (``skypilot.mavlink.vision_late``): PX4 fuses each pose as the
position of its arrival, so the part of a late pose's age the carry did not cover (the bridge's track
of PX4's positions stops at the last LOCAL_POSITION_NED it took in) is extrapolated by PX4's own
velocity, and a pose with more than ``LATE_UNCOVERED_S`` uncovered is not sent. s21 m4: a pose 0.60 s
late went out uncarried after 0.42 s without one, EKF2 restarted vision with a reset to it, its
estimate jumped 0.78 m back along the row and the vehicle ran 0.24 m into the no-fly cell. Through
real MAVLink 2 bytes."""

from __future__ import annotations

import pytest
from test_bridge_vision import Stream, pose

from skypilot.mavlink import BridgeConfig
from skypilot.mavlink.vision import VisionConfig
from skypilot.mavlink.vision_late import LATE_UNCOVERED_S

SPEED = 1.0  # m/s east: the default speed limit (a faster displacement is no flight)


def _stream(fuses: bool = True) -> Stream:
    s = Stream(fuses)
    s.config = BridgeConfig(vision=VisionConfig("on"), origin_lat=47.4, origin_lon=8.5)  # vision_max_age_s 1
    return s


def _true_x(t: float) -> float:
    return 3.0 + SPEED * (t - 99.0)


def _track_until(s: Stream, t_end: float) -> None:
    """PX4's own position and velocity (ENU, its estimate = the truth here) every 50 ms from 99.0 s
    to ``t_end``; after that the link thread took nothing in (the flight chain starved)."""
    t = 99.0
    while t <= t_end + 1e-9:
        s.vision.track.add(t, _true_x(t), 7.0, SPEED, 0.0)
        t += 0.05


def _east(s: Stream) -> float:
    return s.link.got[-1].y  # ODOMETRY y is east


def test_m4_a_late_pose_past_the_track_is_not_sent_as_the_position_of_now() -> None:
    # the pose was made at 99.9 s; PX4's positions stop at 100.0 s; it goes out at 100.5 s: on the old
    # bridge carried to 100.0 s only and sent 0.5 m behind the vehicle (PX4 resets to it after a gap)
    s = _stream()
    _track_until(s, 100.0)
    out = s.send_vision(pose(x=_true_x(99.9), stamp=99.9), now_s=100.5)
    assert not out.ok and "past PX4's latest position" in out.message
    assert s.link.got == []
    assert "1 too late to carry" in s.vision.report(100.5)[1]


def test_the_part_past_the_track_is_extrapolated_by_px4s_own_velocity() -> None:
    s = _stream()
    _track_until(s, 100.0)
    now = 100.0 + LATE_UNCOVERED_S - 0.05
    assert s.send_vision(pose(x=_true_x(99.9), stamp=99.9), now_s=now).ok
    assert _east(s) == pytest.approx(_true_x(now), abs=0.01)  # old bridge: 0.2 m behind
    assert s.link.got[-1].time_usec == round(now * 1e6)


def test_a_pose_stamped_after_the_track_is_extrapolated_from_its_stamp() -> None:
    s = _stream()
    _track_until(s, 100.0)
    assert s.send_vision(pose(x=_true_x(100.1), stamp=100.1), now_s=100.3).ok
    odo = s.link.got[-1]
    assert odo.y == pytest.approx(_true_x(100.3), abs=0.01)  # old bridge: as made, 0.2 m behind
    assert odo.pose_covariance[6] == pytest.approx(0.0025 + (0.3 * 0.2) ** 2)  # less sure by its age


def test_a_fresh_pose_with_the_track_up_to_date_goes_out_as_carried() -> None:
    s = _stream()
    _track_until(s, 100.5)
    assert s.send_vision(pose(x=_true_x(100.3), stamp=100.3), now_s=100.5).ok
    assert _east(s) == pytest.approx(_true_x(100.5), abs=1e-6)


def test_before_px4_fuses_a_position_nothing_is_carried_and_a_late_pose_is_not_sent() -> None:
    s = _stream(fuses=False)
    _track_until(s, 100.5)
    assert s.send_vision(pose(x=3.0, stamp=100.4), now_s=100.5).ok
    assert (_east(s), s.link.got[-1].time_usec) == (pytest.approx(3.0), 100_400_000)  # as made, its stamp
    assert not s.send_vision(pose(x=3.0, stamp=100.1), now_s=100.5).ok  # old bridge: sent as made, 0.4 s old
    assert len(s.link.got) == 1


def test_a_velocity_faster_than_flight_is_no_motion_to_extrapolate_by() -> None:
    s = _stream()
    for i in range(21):  # PX4's estimate says 5 m/s: dead reckoning, not the vehicle
        s.vision.track.add(99.0 + 0.05 * i, 3.0, 7.0, 5.0, 0.0)
    assert s.send_vision(pose(x=3.0, stamp=100.1), now_s=100.2).ok
    assert _east(s) == pytest.approx(3.0)


def test_a_refused_late_pose_does_not_end_a_gap() -> None:
    s = _stream()
    _track_until(s, 100.0)
    assert s.send_vision(pose(x=_true_x(100.0), stamp=100.0), now_s=100.0).ok
    assert not s.send_vision(pose(x=_true_x(100.3), stamp=100.3), now_s=100.7).ok  # 0.7 s uncovered
    _track_until(s, 101.0)
    assert s.send_vision(pose(x=_true_x(101.0), stamp=101.0), now_s=101.0).ok
    assert s.link.got[-1].reset_counter == 1  # the first pose sent after 1 s: PX4 resets to it
