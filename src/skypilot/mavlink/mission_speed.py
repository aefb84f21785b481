"""Mission mode: the last stretch of a long leg into an edge turn is flown slower.

On PX4 9ececfd SIH the vehicle went on past the first turn of the demo, (19, 1) after the 16 m row
0 with the field's edge 1 m beyond it, by 0.15-1.02 m (s20, at the corner) and 0.77-1.31 m past the
set-back line (s21, ``mission_setback``): the trajectory setpoint stays inside the corner, but on
a long leg at 2 m/s PX4's velocity integrator winds up 1.3-1.7 m/s^2 of push against SIH's drag,
and in the turn, the speed and the drag down, it outlasts them for about a second (docs/
px4_mission_mode.md, session 21). The integrator follows the drag it holds against with PX4's
velocity loop's pace (MPC_XY_VEL_P_ACC / MPC_XY_VEL_I_ACC: 1.8 / 0.4, about 4.5 s), so only a
stretch flown slower for seconds lets it come down before the turn.

So a right-angle turn after a leg of ``SLOW_LEG_M`` or more with short room beyond it (what
``mission_setback`` calls short: less than the long-leg overshoot and its margin) splits its leg
at the plan point ``SLOW_STRETCH_M`` before the corner (a straight-on item, which PX4 passes at
cruise) and the corner's item is flown at ``SLOW_SPEED_M_S``: a DO_CHANGE_SPEED before it and one
back to cruise after it (``mission.waypoint_mission``'s ``speeds``). The split point is a plan
point, so waypoint ``k`` still flies to plan point ``ends[k]`` (``mission_legs``) and the legs
flown are the legs planned; the item numbers move, which ``mission_numbers`` carries. PX4 runs a
mission's DO_CHANGE_SPEED at once when the item before it is reached (its flight task takes the
command as an override, ``FlightTaskAuto::overrideCruiseSpeed``) and replays the last one before
its current item when AUTO.MISSION is engaged again (``MissionBase::on_activation``), so a
hold-and-resume on the slow stretch stays slow. Pure logic.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass

from .mission_legs import MissionLegs
from .mission_setback import LONG_LEG_OVERSHOOT_M, room_beyond
from .mission_turns import RIGHT_ANGLE_TOL_DEG, turn_angle_deg

Point = tuple[float, float]
Cell = tuple[int, int]

SLOW_LEG_M = 12.0       # as mission_setback.LONG_LEG_M: s20/s21's long-leg overshoots came after the 16 m row
SLOW_STRETCH_M = 6.0    # ~8 s slow: about the integrator's 4.5 s time constant once the speed is down
SLOW_SPEED_M_S = 0.7    # the drag held against, and so the integrator, to about a third of cruise's
# (on the simulated loop, sim_velocity_loop, the 14 m row of test_mission_speed: farthest east
# 19.43 m without, 19.25 with 6 m at 1.0 m/s, 19.14 at 0.7 m/s, 19.11 with 8 m at 0.7 m/s (+5 s))
ROOM_MARGIN_M = 0.2     # as mission_setback's margin


@dataclass(frozen=True)
class SlowedLegs:
    """``legs`` with the slow stretches split off; ``slowed``: the waypoints flown slow."""

    legs: MissionLegs
    slowed: frozenset[int] = frozenset()

    def speeds(self, cruise_m_s: float, slow_m_s: float = SLOW_SPEED_M_S) -> list[float]:
        """The speed of each waypoint's leg."""
        slow = min(slow_m_s, cruise_m_s)
        return [slow if k in self.slowed else cruise_m_s for k in range(len(self.legs.ends))]


def _edge_turn(prev: Point, corner: Point, nxt: Point, free: Collection[Cell], resolution: float,
               origin: Point) -> bool:
    """A right-angle turn at ``corner`` after an axis-aligned leg of ``SLOW_LEG_M`` or more, with
    less room beyond it along the leg than the long-leg overshoot and its margin."""
    angle = turn_angle_deg(prev, corner, nxt)
    leg = math.dist(prev, corner)
    dx, dy = corner[0] - prev[0], corner[1] - prev[1]
    if angle is None or abs(angle - 90.0) > RIGHT_ANGLE_TOL_DEG or leg < SLOW_LEG_M or min(abs(dx), abs(dy)) > 1e-6:
        return False
    room = room_beyond(corner, (dx / leg, dy / leg), free, resolution, origin)
    return room < LONG_LEG_OVERSHOOT_M + ROOM_MARGIN_M


def slow_edge_turns(plan: Sequence[Point], legs: MissionLegs, free: Collection[Cell], resolution: float,
                    origin: Point = (0.0, 0.0), stretch_m: float = SLOW_STRETCH_M) -> SlowedLegs:
    """``legs`` (over ``plan``'s points) with each edge turn's leg split at the last plan point at
    least ``stretch_m`` before the corner, the corner's waypoint slowed. ``free``: the plan's cells."""
    if stretch_m <= 0:
        raise ValueError(f"slow stretch {stretch_m} m: must be positive")
    ends, out, slowed = legs.ends, [], set()
    for k, end in enumerate(ends):
        if 1 <= k < len(ends) - 1 and _edge_turn(plan[ends[k - 1]], plan[end], plan[ends[k + 1]], free,
                                                 resolution, origin):
            split = [j for j in range(ends[k - 1] + 1, end) if math.dist(plan[j], plan[end]) >= stretch_m - 1e-6]
            if split:
                out.append(split[-1])
                slowed.add(len(out))
        out.append(end)
    return SlowedLegs(MissionLegs(tuple(out)), frozenset(slowed))
