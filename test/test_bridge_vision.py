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
    s.fuses = False  # before PX4 fuses a position nothing is carried
    assert s.send_vision(pose(stamp=100.2), now_s=100.5).ok
    assert (s.link.got[-1].y, s.link.got[-1].time_usec) == (pytest.approx(3.0), 100_200_000)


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
