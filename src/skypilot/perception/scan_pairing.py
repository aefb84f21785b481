"""Each radar scan paired with the vehicle's pose at the scan's own instant.

The localizer stamps its fix with the scan's stamp, so a scan's pose usually arrives after the
scan: a scan waits (a few, bounded) until a fix stamped within ``max_skew`` of it comes, or two
fixes bracket it closely enough to interpolate. A pose one radar period away would smear the
map by a period's flight (0.2 m at 4 m/s). Stamps are integer nanoseconds; 0 is "unstamped"
and takes the newest pose.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Generic, NamedTuple, TypeVar

from skypilot.localization.stamped_history import StampedHistory

S = TypeVar("S")  # the scan type (the pairing never looks inside)


class Pose2D(NamedTuple):
    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class Paired(Generic[S]):
    stamp: int
    scan: S
    pose: Pose2D


@dataclass
class Pairing(Generic[S]):
    """What one scan or pose brought: scans now paired (oldest first), and how many waiting
    scans were given up (no pose came for them, or the queue was full)."""

    paired: list[Paired[S]] = field(default_factory=list)
    unposed: int = 0


def _blend_pose(max_turn_rad: float):
    def blend(a: Pose2D, b: Pose2D, w: float) -> Pose2D | None:
        turn = math.remainder(b.yaw - a.yaw, 2 * math.pi)
        if abs(turn) > max_turn_rad:
            # A multirotor turns on the spot at a corner: the heading between two fixes across
            # a turn is not their mean, and beams cast at a guessed heading map false obstacles.
            return None
        return Pose2D(a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.yaw + w * turn)
    return blend


class ScanPosePairing(Generic[S]):
    """Poses kept by stamp (the last ``max_poses``), scans waiting for theirs (``max_waiting``)."""

    def __init__(self, max_skew_ns: int, max_turn_rad: float, max_poses: int = 100, max_waiting: int = 20,
                 max_bracket_ns: int = 500_000_000) -> None:
        self.max_skew_ns, self.max_bracket_ns = max_skew_ns, max_bracket_ns
        self.poses: StampedHistory[Pose2D] = StampedHistory(max_len=max_poses)
        self.waiting: deque[tuple[int, S]] = deque(maxlen=max_waiting)
        self._blend = _blend_pose(max_turn_rad)

    def pose_at(self, stamp: int) -> Pose2D | None:
        """The pose of ``stamp``: one stamped within ``max_skew_ns`` of it, else interpolated
        between the two either side (at most ``max_bracket_ns`` apart, not across a turn);
        None while neither exists. Unstamped (0): the newest."""
        newest = self.poses.newest
        if newest is None:
            return None
        if stamp == 0:
            return newest.value
        near = self.poses.nearest(stamp, self.max_skew_ns)
        if near is not None:
            return near.value
        return self.poses.interpolated(stamp, self._blend, max_span=self.max_bracket_ns)

    def add_scan(self, stamp: int, scan: S) -> Pairing[S]:
        """A scan: paired at once, or left to wait for its pose (a full queue gives up its oldest)."""
        pose = self.pose_at(stamp)
        if pose is not None:
            return Pairing([Paired(stamp, scan, pose)])
        full = len(self.waiting) == self.waiting.maxlen
        self.waiting.append((stamp, scan))
        return Pairing(unposed=int(full))

    def add_pose(self, stamp: int, pose: Pose2D) -> Pairing[S]:
        """A pose: the waiting scans it pairs, and those no pose will bracket any more (more than
        ``max_bracket_ns`` older than it) given up."""
        self.poses.add(stamp, pose)
        out: Pairing[S] = Pairing()
        still: deque[tuple[int, S]] = deque(maxlen=self.waiting.maxlen)
        for scan_stamp, scan in self.waiting:
            match = self.pose_at(scan_stamp)
            if match is not None:
                out.paired.append(Paired(scan_stamp, scan, match))
            elif stamp - scan_stamp > self.max_bracket_ns:
                out.unposed += 1
            else:
                still.append((scan_stamp, scan))
        self.waiting = still
        return out
