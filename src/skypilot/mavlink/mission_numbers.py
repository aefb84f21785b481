"""Mission mode: which mission item flies to which waypoint, one explicit mapping.

The bridge's missions are NAV_WAYPOINT items (one per leg end, ``mission_legs``) with
DO_CHANGE_SPEED items among them: one first, so the speed limit travels with the mission, and
(``mission_speed``) one before and after a slowed stretch. PX4 speaks in item numbers (its
MISSION_CURRENT, MISSION_ITEM_REACHED, MISSION_SET_CURRENT); the bridge's progress, legs, nudge,
resume and watch speak in waypoints (the k-th NAV_WAYPOINT, which flies to plan point
``MissionLegs.ends[k]``). Until session 22 every reader wrote "waypoint k is item k + 1" itself;
a speed item in mid-mission would have shifted every later number under all of them at once.
This object is built from the items uploaded (``of``) and is the one place that knows the
numbering. Pure logic.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from .px4 import MAV_CMD_NAV_WAYPOINT


class NumberedItem(Protocol):
    """What ``of`` reads of a mission item (``mission.MissionItem``; not imported: mission.py's
    MissionProgress holds a MissionNumbers, and the two modules must not import each other)."""

    @property
    def seq(self) -> int: ...

    @property
    def command(self) -> int: ...


@dataclass(frozen=True)
class MissionNumbers:
    """``waypoint_seqs[k]``: the item number of waypoint ``k``; ``total``: items in the mission.
    The default (no mission) maps nothing."""

    waypoint_seqs: tuple[int, ...] = ()
    total: int = 0

    def __post_init__(self) -> None:
        seqs = self.waypoint_seqs
        if any(b <= a for a, b in zip(seqs, seqs[1:])) or any(not 0 <= s < self.total for s in seqs):
            raise ValueError(f"waypoint item numbers {seqs} are not increasing within 0..{self.total - 1}")

    @staticmethod
    def of(items: Sequence[NumberedItem]) -> MissionNumbers:
        """The numbering of a mission as uploaded: its NAV_WAYPOINT items, in order."""
        return MissionNumbers(tuple(it.seq for it in items if it.command == MAV_CMD_NAV_WAYPOINT),
                              len(items))

    @property
    def waypoints(self) -> int:
        return len(self.waypoint_seqs)

    def seq(self, k: int) -> int:
        """The item number of waypoint ``k``."""
        if not 0 <= k < len(self.waypoint_seqs):
            raise IndexError(f"waypoint {k} of a mission of {len(self.waypoint_seqs)} waypoints")
        return self.waypoint_seqs[k]

    def waypoint(self, seq: int) -> int | None:
        """The waypoint item ``seq`` is, or None (a DO item, or no such item)."""
        seqs = self.waypoint_seqs
        k = bisect_left(seqs, seq)
        return k if k < len(seqs) and seqs[k] == seq else None

    def start_seq(self, k: int) -> int:
        """Where to set the mission current for waypoint ``k`` so that the DO items directly
        before it (its speed) run first: the item after the previous waypoint."""
        self.seq(k)  # (a waypoint that is not there: IndexError)
        return self.waypoint_seqs[k - 1] + 1 if k > 0 else 0

    def after(self, seq: int) -> int | None:
        """The item after ``seq`` (PX4 runs a DO item there and goes on), None after the last."""
        return seq + 1 if seq + 1 < self.total else None

    def is_last(self, seq: int) -> bool:
        return seq + 1 >= self.total
