"""Mission mode: a plan's straight runs uploaded as one NAV_WAYPOINT each, and which plan points
the mission has reached.

PX4 plans a mission's speed over its triplet (previous, current, next item) and always keeps the
room to stop at the next item (``PositionSmoothing::_getMaxXYSpeed`` / ``TrajectoryConstraints``,
PX4 9ececfd): with an item on every 2 m cell centre it never flew much faster than 1.2 m/s
(``computeMaxSpeedFromDistance`` over 2 m at the default jerk and acceleration) and slowed at
every item. One item at the end of each straight run (``legs.run_end``, the rule OFFBOARD flies
by) lets PX4 plan its speed over the whole run. The legs flown are the legs planned: a run is the
union of its steps, so it lies in the same cells. The first two points stay items of their own:
a mission uploaded in flight goes on from its second item when the vehicle is already in its
first cell (``BridgePlans._skip_own_cell``), and a leg from anywhere in that cell is inside the
two cells only when it ends in the 4-adjacent cell.

The points between two items count as reached as the vehicle passes them (``legs.passed``, as
in OFFBOARD), and every point of an item's leg once PX4 reports the item reached (or the bridge
moves the mission on past it). Pure logic (docs/px4_mission_mode.md, "session 18").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from .legs import passed, run_end

Point = tuple[float, float]


@dataclass(frozen=True)
class MissionLegs:
    """Waypoint item ``k`` (the k-th NAV_WAYPOINT, after the DO_CHANGE_SPEED) flies to plan
    point ``ends[k]``; its leg is the plan points after the previous item's end up to its own."""

    ends: tuple[int, ...] = ()

    def points(self, k: int) -> range:
        """Plan indices of item ``k``'s leg (empty for an item that is not there)."""
        if not 0 <= k < len(self.ends):
            return range(0)
        return range(self.ends[k - 1] + 1 if k > 0 else 0, self.ends[k] + 1)

    def span(self, first: int, last: int) -> range:
        """Plan indices from item ``first``'s end to item ``last``'s end (clipped to the items)."""
        if not self.ends:
            return range(0)
        lo = self.ends[min(max(first, 0), len(self.ends) - 1)]
        hi = self.ends[min(max(last, 0), len(self.ends) - 1)]
        return range(lo, hi + 1)


def mission_legs(points: Sequence[Point], straight: bool) -> MissionLegs:
    """An item for every point (``straight`` False), or one for each straight run's end after
    the first two points."""
    if not straight or len(points) <= 2:
        return MissionLegs(tuple(range(len(points))))
    ends, i = [0, 1], 2
    while i < len(points):
        j = run_end(points[i - 1], points, i)
        ends.append(j)
        i = j + 1
    return MissionLegs(tuple(ends))


@dataclass
class LegProgress:
    """Plan points reached in a mission of ``legs``; points before ``first_point`` (the anchor
    the bridge adds at the vehicle's cell) are not the plan's and are not counted."""

    legs: MissionLegs = field(default_factory=MissionLegs)
    first_point: int = 0
    reached: set[int] = field(default_factory=set)

    @property
    def count(self) -> int:
        return sum(1 for i in self.reached if i >= self.first_point)

    def item_reached(self, k: int) -> None:
        self.reached.update(self.legs.points(k))

    def passing(self, k: int, plan: Sequence[Point], pos: Point, acc: float,
                cross_tol: float) -> bool:
        """The vehicle at ``pos`` flies item ``k``'s leg: its points before the item's end that
        the vehicle has passed (``legs.passed``) count as reached. True when one more did."""
        leg = self.legs.points(k)
        if k < 1 or len(leg) < 2:
            return False
        start, end = plan[self.legs.ends[k - 1]], plan[self.legs.ends[k]]
        more = False
        for i in leg[:-1]:
            if i not in self.reached and passed(start, end, plan[i], pos, acc, cross_tol):
                self.reached.add(i)
                more = True
        return more
