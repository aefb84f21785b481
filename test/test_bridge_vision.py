"""The bridge's vision stream (bridge_vision.py) on its own: what goes on the link for a pose,
a refused pose and a late pose, through real MAVLink 2 bytes."""

from __future__ import annotations

import math
import threading

import pytest
from pymavlink.dialects.v20 import common as mavlink2

from skypilot.mavlink import BridgeConfig
from skypilot.mavlink.bridge_types import HEALTH_ERROR, HEALTH_WARN
from skypilot.mavlink.bridge_vision import BridgeVision, VisionStream
from skypilot.mavlink.vision import VisionConfig, VisionPose


class RecordingLink:
    """The link's sending side: every frame packed and decoded back as PX4 would read it."""

    connected = True
    target_system = 1

    def __init__(self) -> None:
        self.mav = mavlink2.MAVLink(None, srcSystem=1, srcComponent=191)
        self.reader = mavlink2.MAVLink(None)
        self.got: list = []

    def send(self, msg) -> None:
        self.got.append(self.reader.decode(bytearray(msg.pack(self.mav))))


class Stream(BridgeVision):
    def __init__(self, fuses: bool = True) -> None:
        self.config = BridgeConfig(vision=VisionConfig("on", max_age_s=0.5), origin_lat=47.4, origin_lon=8.5)
        self.link = RecordingLink()  # type: ignore[assignment]
        self.vision = VisionStream()
        self.vision.wanted, self.vision.reason = True, "vision on"
        self._lock = threading.RLock()
        self.fuses = fuses

    def _px4_fuses_position(self) -> bool:
        return self.fuses


def pose(x: float = 3.0, y: float = 7.0, stamp: float = 100.0, **kw: float) -> VisionPose:
    return VisionPose(x, y, 0.8, kw.get("var", 0.0025), kw.get("var", 0.0025), 0.0, stamp)


def flying_east(stream: Stream) -> None:
    """PX4's own position: east at 1 m/s from x = 3 over 100.0-100.5 s (ENU; the default speed
    limit is 1 m/s, and a displacement faster than 1.5 x that is no flight)."""
    for i in range(11):
        stream.vision.track.add(100.0 + 0.05 * i, 3.0 + 0.05 * i, 7.0)


def test_a_late_pose_goes_out_carried_to_now_and_a_fresh_one_as_made() -> None:
    s = Stream()
    flying_east(s)
    assert s.send_vision(pose(stamp=100.2), now_s=100.5).ok
    odo = s.link.got[-1]
    assert (odo.x, odo.y) == pytest.approx((7.0, 3.3), abs=1e-5)  # north, east + PX4's 0.3 m since the stamp
    assert odo.time_usec == 100_500_000
    s.fuses = False  # before PX4 fuses a position nothing is carried (and a pose over 0.25 s late is not sent)
    assert s.send_vision(pose(stamp=100.35), now_s=100.5).ok
    assert (s.link.got[-1].y, s.link.got[-1].time_usec) == (pytest.approx(3.0), 100_350_000)


def test_a_pose_up_to_a_second_late_goes_out_by_default_carried_and_less_sure() -> None:
    """PX4 stops fusing vision 0.4 s after its last pose (ev_control.cpp 79-89): a pose 0.8 s
    late, carried by PX4's displacement, is sent with the defaults; one 1.2 s late is not."""
    s = Stream()
    s.config = BridgeConfig(vision=VisionConfig("on"), origin_lat=47.4, origin_lon=8.5)
    for i in range(21):  # PX4 east at 1 m/s from x = 3 over 99.5-100.5 s
        s.vision.track.add(99.5 + 0.05 * i, 3.0 + 0.05 * i, 7.0)
    assert s.send_vision(pose(x=3.2, stamp=99.7), now_s=100.5).ok  # 0.80 s old (the old default 0.5: refused)
    odo = s.link.got[-1]
    assert odo.y == pytest.approx(3.2 + 0.8) and odo.time_usec == 100_500_000
    assert odo.pose_covariance[0] == pytest.approx(0.0025 + (0.3 * 0.8) ** 2)
    out = s.send_vision(pose(stamp=99.3), now_s=100.5)
    assert not out.ok and "1.20 s old (vision_max_age_s 1)" in out.message


@pytest.mark.parametrize("bad, level", [
    (pose(x=math.nan), HEALTH_ERROR), (pose(y=1e9), HEALTH_ERROR), (pose(var=-1.0), HEALTH_ERROR),
    (pose(stamp=99.0), HEALTH_WARN),
])
def test_a_refused_pose_sends_nothing_and_shows_in_the_health(bad: VisionPose, level: int) -> None:
    s = Stream()
    out = s.send_vision(bad, now_s=100.0)
    assert not out.ok and s.link.got == []
    got_level, words = s.vision.report(0.0)
    assert got_level == level and out.message in words
    assert s.send_vision(pose(stamp=100.0), now_s=100.0).ok  # the next good pose clears it
    assert s.vision.report(0.0)[0] == 0 and len(s.link.got) == 1


def uncertain_pose(var_x: float = 0.0025, var_y: float = 400.0, cov_xy: float = 0.0) -> VisionPose:
    """A well-formed pose the localizer is unsure of along one axis (s15 w4's landing stop: 400 m^2)."""
    return VisionPose(3.0, 7.0, 0.8, var_x, var_y, cov_xy, 100.0)


@pytest.mark.parametrize("var_x, var_y, cov_xy", [
    (0.0025, 400.0, 0.0), (400.0, 0.0025, 0.0), (0.1, 0.1, 0.0),  # sigma 20 m, 20 m, 0.32 m
    (0.05, 0.05, 0.049),  # each axis 0.22 m, but along the diagonal 0.32 m
])
def test_a_pose_less_sure_than_vision_max_sigma_m_is_not_sent_but_counted_with_a_warn(
        var_x: float, var_y: float, cov_xy: float) -> None:
    import time
    s = Stream()  # vision_max_sigma_m 0.3 by default
    s.vision.origin_confirmed = True
    out = s.send_vision(uncertain_pose(var_x, var_y, cov_xy), now_s=100.0)
    assert not out.ok and "vision_max_sigma_m" in out.message and s.link.got == []
    assert (s.vision.refused, s.vision.uncertain) == (1, 1)
    level, words = s.vision.report(time.monotonic())
    assert level == HEALTH_WARN and "1 refused (1 above vision_max_sigma_m)" in words
    assert s.send_vision(pose(stamp=100.0), now_s=100.0).ok and len(s.link.got) == 1
    level, words = s.vision.report(time.monotonic())  # the next good pose goes, the drop still shows
    assert level == HEALTH_WARN and "too uncertain" in words
    s.vision.last_uncertain_at -= 2.5  # and goes once the drops have stopped for 2 s
    assert s.vision.report(time.monotonic())[0] == 0


def test_vision_max_sigma_m_is_the_bridges_setting() -> None:
    s = Stream()
    s.config = BridgeConfig(vision=VisionConfig("on", max_sigma_m=25.0), origin_lat=47.4, origin_lon=8.5)
    assert s.send_vision(uncertain_pose(), now_s=100.0).ok  # 20 m under a 25 m gate
    assert s.vision.uncertain == 0 and len(s.link.got) == 1


@pytest.mark.parametrize("bad", [
    uncertain_pose(var_y=math.nan), uncertain_pose(var_y=math.inf), uncertain_pose(cov_xy=math.nan),
    uncertain_pose(var_y=1e7),
])
def test_a_non_finite_or_absurd_covariance_is_an_error_not_an_uncertain_pose(bad: VisionPose) -> None:
    s = Stream()
    out = s.send_vision(bad, now_s=100.0)
    assert not out.ok and s.link.got == [] and s.vision.uncertain == 0
    assert s.vision.report(0.0)[0] == HEALTH_ERROR
