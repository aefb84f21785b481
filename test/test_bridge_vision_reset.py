"""ODOMETRY's reset_counter: the bridge steps it on the first pose after a gap, so PX4's EKF2 resets
its position to that pose instead of gating it by its own dead reckoning (s18 s6: 3 s of accurate
poses rejected after a 1.4 s stall). Through real MAVLink 2 bytes, as PX4's mavlink_receiver reads it."""

from __future__ import annotations

from test_bridge_vision import Stream, pose

from skypilot.mavlink.bridge_vision import RESET_AFTER_GAP_S


def _send(s: Stream, t: float, x: float = 3.0) -> int:
    assert s.send_vision(pose(x=x, stamp=t), now_s=t).ok
    return s.link.got[-1].reset_counter


def test_poses_that_flow_keep_the_counter_and_the_first_after_a_gap_steps_it() -> None:
    s = Stream(fuses=False)
    assert [_send(s, 100.0 + 0.1 * i) for i in range(5)] == [0] * 5
    t = 100.4 + RESET_AFTER_GAP_S + 0.2  # a stall of the flight chain
    assert _send(s, t, x=5.0) == 1
    assert [_send(s, t + 0.1 * i) for i in range(1, 4)] == [1, 1, 1]  # one reset per gap
    assert _send(s, t + 0.3 + RESET_AFTER_GAP_S + 0.1) == 2
    assert "2 resets after a gap" in s.vision.report(t + 1.0)[1]


def test_a_gap_just_under_the_limit_steps_nothing() -> None:
    s = Stream(fuses=False)
    _send(s, 100.0)
    assert _send(s, 100.0 + RESET_AFTER_GAP_S - 0.05) == 0


def test_refused_poses_do_not_end_a_gap() -> None:
    s = Stream(fuses=False)
    _send(s, 100.0)
    assert not s.send_vision(pose(stamp=100.8, var=400.0), now_s=100.8).ok  # too uncertain: not sent
    assert _send(s, 100.9) == 1


def test_the_counter_wraps_as_the_uint8_it_is() -> None:
    s = Stream(fuses=False)
    s.vision.reset_counter = 255
    _send(s, 100.0)
    assert _send(s, 101.0) == 0 and s.vision.reset_counter == 256


def _px4_at(s: Stream, t: float, x: float, y: float = 7.0) -> None:
    s.vision.track.add(t, x, y)  # PX4's own position (ENU) by the stream's clock


def test_three_poses_in_a_row_far_from_px4s_position_step_the_counter_once() -> None:
    # s19 s11: accurate poses every 0.03 s, PX4's estimate 0.65-1.64 m off them, rejected by its gate for ~1 s
    s = Stream(fuses=False)
    counters = []
    for i in range(7):
        t = 100.0 + 0.1 * i
        _px4_at(s, t, 3.0 + 0.8)  # PX4 0.8 m east of every pose
        counters.append(_send(s, t))
    assert counters == [0, 0, 1, 1, 1, 2, 2]  # the 3rd and the 6th pose in a row
    assert s.vision.reset_counter == 2


def test_a_pose_that_agrees_ends_the_run_and_small_offsets_step_nothing() -> None:
    s = Stream(fuses=False)
    offsets = [0.8, 0.8, 0.1, 0.8, 0.8, 0.4, 0.4, 0.4]
    counters = []
    for i, off in enumerate(offsets):
        t = 100.0 + 0.1 * i
        _px4_at(s, t, 3.0 + off)
        counters.append(_send(s, t))
    assert counters == [0] * len(offsets)
