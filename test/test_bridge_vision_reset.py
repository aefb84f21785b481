"""ODOMETRY's reset_counter (``skypilot.mavlink.vision_reset``): the bridge steps it on the first trusted
pose after a gap, and where PX4 says it gates trusted, consistent poses, so PX4's EKF2 resets its
position to the pose instead of gating it by its own dead reckoning (s18 s6: 3 s of accurate poses
rejected after a 1.4 s stall; s19 s11: 1 s, twice, with no gap); otherwise PX4 decides. Through real
MAVLink 2 bytes, as PX4's mavlink_receiver reads it."""

from __future__ import annotations

import time

from test_bridge_vision import Stream, pose

from skypilot.mavlink.vision_reset import CONSISTENT_M, REJECTING_S, RESET_AFTER_GAP_S


def _send(s: Stream, t: float, x: float = 3.0, var: float = 0.0025) -> int:
    assert s.send_vision(pose(x=x, stamp=t, var=var), now_s=t).ok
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


def _px4_rejecting(s: Stream, for_s: float = 1.0, ratio: float = 2.0) -> None:
    """PX4's ESTIMATOR_STATUS said its EV position test ratio is over 1 since ``for_s`` ago (and now)."""
    now = time.monotonic()
    s.vision.resets.on_ratio(ratio, now - for_s)
    s.vision.resets.on_ratio(ratio, now)


def _offsets(s: Stream, offsets: list[float], var: float = 0.0025) -> list[int]:
    counters = []
    for i, off in enumerate(offsets):
        t = 100.0 + 0.1 * i
        _px4_at(s, t, 3.0 + off)  # PX4 this far east of the pose
        counters.append(_send(s, t, var=var))
    return counters


def test_three_trusted_poses_far_from_px4_while_it_rejects_them_step_the_counter_once() -> None:
    # s19 s11: accurate poses every 0.03 s, PX4's estimate 0.65-1.64 m off them, rejected by its gate for ~1 s
    s = Stream(fuses=False)
    _px4_rejecting(s)
    assert _offsets(s, [0.8] * 7) == [0, 0, 1, 1, 1, 1, 1]  # the 3rd pose; then PX4's ratio must build up again
    _px4_rejecting(s)  # PX4 rejecting again for a while: the run of trusted poses goes on, the next one steps
    assert _offsets(s, [0.8] * 3) == [2, 2, 2]
    assert "2 resets while PX4 gated trusted poses" in s.vision.report(101.0)[1]


def test_poses_far_from_px4_while_it_takes_them_or_says_nothing_step_nothing() -> None:
    # 53f0d57 stepped here after 0.3 s: a wrong lock of the localizer too, where PX4 would wait 1 s
    s = Stream(fuses=False)
    assert _offsets(s, [0.8] * 7) == [0] * 7  # no ESTIMATOR_STATUS ratio: PX4 decides
    s.vision.resets.on_ratio(0.4, time.monotonic())
    assert _offsets(s, [0.8] * 7) == [0] * 7  # PX4 fuses them (ratio under 1)


def test_px4_rejecting_for_less_than_its_own_while_or_an_old_ratio_step_nothing() -> None:
    s = Stream(fuses=False)
    _px4_rejecting(s, for_s=REJECTING_S / 3)
    assert _offsets(s, [0.8] * 5) == [0] * 5
    s2 = Stream(fuses=False)
    s2.vision.resets.on_ratio(2.0, time.monotonic() - 3.0)  # rejecting since 3 s, but nothing said since
    assert _offsets(s2, [0.8] * 5) == [0] * 5


def test_untrusted_poses_never_overrule_px4() -> None:
    s = Stream(fuses=False)
    _px4_rejecting(s)
    assert _offsets(s, [0.8] * 5, var=0.2**2) == [0] * 5  # sigma 0.2 m: published, weighed, never forced


def test_a_localizer_that_jumps_is_not_forced_on_px4() -> None:
    # offsets that change by more than CONSISTENT_M between poses: the poses disagree with each other
    s = Stream(fuses=False)
    _px4_rejecting(s)
    jump = 0.8 + 2 * CONSISTENT_M
    assert _offsets(s, [0.8, jump, 0.8, jump, 0.8, jump]) == [0] * 6


def test_a_pose_that_agrees_ends_the_run_and_small_offsets_step_nothing() -> None:
    s = Stream(fuses=False)
    _px4_rejecting(s)
    assert _offsets(s, [0.8, 0.8, 0.1, 0.8, 0.8, 0.4, 0.4, 0.4]) == [0] * 8


def test_an_untrusted_first_pose_after_a_gap_steps_nothing_and_a_trusted_one_does() -> None:
    s = Stream(fuses=False)
    _send(s, 100.0)
    assert _send(s, 100.0 + RESET_AFTER_GAP_S + 0.2, var=0.2**2) == 0  # PX4 gates it, or resets itself
    assert _send(s, 101.5 + RESET_AFTER_GAP_S + 0.2) == 1
