"""The core stamped history (lookups at a stamp) and the scan-pose pairing built on it."""

from __future__ import annotations

import math

import pytest

from skypilot.errors import RefusedInputError
from skypilot.localization.stamped_history import StampedHistory, StampError, lerp_xy
from skypilot.perception.scan_pairing import Pose2D, ScanPosePairing


def test_out_of_order_stamps_are_kept_in_time_order_and_a_repeat_replaces():
    h: StampedHistory[str] = StampedHistory()
    for stamp, value in ((3.0, "c"), (1.0, "a"), (2.0, "b"), (5.0, "e"), (4.0, "d")):
        h.add(stamp, value)
    assert [(e.stamp, e.value) for e in h] == [(1.0, "a"), (2.0, "b"), (3.0, "c"), (4.0, "d"), (5.0, "e")]
    h.add(2.0, "B")
    assert len(h) == 5 and h.nearest(2.0).value == "B"
    assert h.oldest.stamp == 1.0 and h.newest.stamp == 5.0


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_stamp_that_is_not_finite_is_refused_and_changes_nothing(bad):
    h: StampedHistory[int] = StampedHistory()
    h.add(1.0, 1)
    with pytest.raises(StampError, match="finite"):
        h.add(bad, 2)
    assert [(e.stamp, e.value) for e in h] == [(1.0, 1)]


def test_bounds_drop_the_oldest_stamps_by_count_and_by_horizon():
    by_count: StampedHistory[int] = StampedHistory(max_len=3)
    for stamp in (5, 1, 4, 2, 3):  # the oldest stamps go, whatever order they came in
        by_count.add(stamp, stamp)
    assert [e.stamp for e in by_count] == [3, 4, 5]
    by_time: StampedHistory[int] = StampedHistory(horizon=1.0)
    for stamp in (0.0, 0.5, 1.0, 1.6):
        by_time.add(stamp, 0)
    assert [e.stamp for e in by_time] == [1.0, 1.6]  # 0.6 and more behind the newest kept, 1.1 dropped
    with pytest.raises(RefusedInputError, match="max_len"):
        StampedHistory(max_len=0)
    with pytest.raises(RefusedInputError, match="horizon"):
        StampedHistory(horizon=math.nan)


def test_nearest_within_a_max_gap():
    h: StampedHistory[str] = StampedHistory()
    assert h.nearest(1.0) is None
    for stamp, value in ((10.0, "a"), (20.0, "b")):
        h.add(stamp, value)
    assert h.nearest(14.0).value == "a" and h.nearest(16.0).value == "b"
    assert h.nearest(15.0).value == "a"  # equally near: the older
    assert h.nearest(30.0, max_gap=10.0).value == "b" and h.nearest(30.1, max_gap=10.0) is None
    assert h.nearest(-5.0, max_gap=1.0) is None


def test_bracket_is_strict():
    h: StampedHistory[int] = StampedHistory()
    for stamp in (1.0, 2.0, 3.0):
        h.add(stamp, int(stamp))
    before, after = h.bracket(2.0)
    assert (before.stamp, after.stamp) == (1.0, 3.0)
    assert h.bracket(0.5)[0] is None and h.bracket(3.5)[1] is None


def test_interpolated_between_neighbours_with_a_max_span_and_held_at_the_ends():
    h: StampedHistory[tuple[float, float]] = StampedHistory()
    assert h.interpolated(0.0, lerp_xy) is None
    for stamp, xy in ((0.0, (0.0, 0.0)), (1.0, (10.0, 2.0)), (3.0, (10.0, 4.0))):
        h.add(stamp, xy)
    assert h.interpolated(0.25, lerp_xy) == pytest.approx((2.5, 0.5))
    assert h.interpolated(1.0, lerp_xy) == (10.0, 2.0)  # an exact stamp: its value
    assert h.interpolated(2.0, lerp_xy, max_span=1.5) is None  # neighbours 2 s apart: a gap
    assert h.interpolated(0.5, lerp_xy, max_span=1.5) == pytest.approx((5.0, 1.0))
    assert h.interpolated(3.2, lerp_xy, hold=0.3) == (10.0, 4.0) and h.interpolated(3.4, lerp_xy, hold=0.3) is None
    assert h.interpolated(-0.3, lerp_xy, hold=0.3) == (0.0, 0.0) and h.interpolated(-0.4, lerp_xy, hold=0.3) is None
    assert h.interpolated(0.5, lambda a, b, w: None) is None  # a blend may refuse


def test_pairing_takes_a_pose_within_the_skew_else_interpolates_on_a_leg_not_across_a_turn():
    pairing: ScanPosePairing[str] = ScanPosePairing(max_skew_ns=5_000_000, max_turn_rad=0.1)
    assert pairing.pose_at(100) is None
    pairing.add_pose(400_000_000_000, Pose2D(3.0, 11.0, 0.0))
    pairing.add_pose(400_100_000_000, Pose2D(3.2, 11.0, 0.05))
    assert pairing.pose_at(400_004_000_000) == (3.0, 11.0, 0.0)  # within 5 ms: that fix
    assert pairing.pose_at(400_050_000_000) == pytest.approx((3.1, 11.0, 0.025))
    assert pairing.pose_at(0) == (3.2, 11.0, 0.05)  # unstamped: the newest
    pairing.add_pose(400_200_000_000, Pose2D(3.2, 11.0, math.pi / 2))
    assert pairing.pose_at(400_150_000_000) is None  # across the turn
    pairing.add_pose(401_000_000_000, Pose2D(5.0, 11.0, math.pi / 2))
    assert pairing.pose_at(400_600_000_000) is None  # fixes 0.8 s apart: no bracket


def test_pairing_scans_wait_for_their_pose_and_are_given_up_when_none_can_come():
    pairing: ScanPosePairing[str] = ScanPosePairing(max_skew_ns=5_000_000, max_turn_rad=0.1, max_waiting=3)
    for k, name in enumerate("abcd"):  # the fourth pushes the first out of the full queue
        out = pairing.add_scan(1_000_000_000 + k * 50_000_000, name)
        assert out.paired == [] and out.unposed == (1 if name == "d" else 0)
    assert [s for _t, s in pairing.waiting] == ["b", "c", "d"]
    out = pairing.add_pose(1_100_000_000, Pose2D(1.0, 2.0, 0.0))  # scan c's instant
    assert [(p.scan, p.pose) for p in out.paired] == [("c", (1.0, 2.0, 0.0))] and out.unposed == 0
    out = pairing.add_pose(1_700_000_000, Pose2D(2.0, 2.0, 0.0))
    # b (1.05 s) is older than every pose and 0.65 s behind this one: given up; d (1.15 s) sits
    # between two poses 0.6 s apart (more than the 0.5 s bracket) and 0.55 s behind: given up
    assert out.paired == [] and out.unposed == 2 and len(pairing.waiting) == 0
    out = pairing.add_scan(1_400_000_000, "e")  # between the two poses, but 0.6 s apart: waits
    assert out.paired == [] and len(pairing.waiting) == 1
    out = pairing.add_pose(1_500_000_000, Pose2D(1.5, 2.0, 0.0))
    assert [(p.scan, p.pose) for p in out.paired] == [("e", pytest.approx((1.375, 2.0, 0.0)))]
