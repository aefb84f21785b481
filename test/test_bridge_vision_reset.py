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
