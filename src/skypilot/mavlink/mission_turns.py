"""Mission mode: a larger acceptance radius at the items where the path turns a right angle.

PX4 9ececfd plans the speed through a mission item from its acceptance radius: at most
sqrt(MPC_ACC_HOR x MPC_XY_TRAJ_P x radius x tan(angle / 2)) (``computeMaxSpeedInWaypoint`` in
``TrajectoryConstraints``), 0.67 m/s at a right angle with the bridge's 0.3 m, and 2 m legs between
two turns took 3.3-4.2 s on SIH (s18 m2, m4). With ``turn_m`` 0.8: 1.10 m/s. The navigator takes the
next item once the vehicle is within the radius, and the trajectory turns there, inside the circle:
the cut of the corner lies in the triangle between the two points ``radius`` along the legs, so

* the radius stays ``margin`` inside the corner's cell (``room_in_cell``): the vehicle is in the
  corner's cell when PX4 reports it reached (its cells are counted then), and the cut never leaves it;
* at most 0.4 of the shorter leg (a sweep's short steps keep their spacing, and PX4 takes an item
  within the radius of the next as overlapping: no speed at all);
* the inside of the cut, the chord, stays radius / sqrt(2) from the corner, so at least
  sqrt(2) x (half a cell) - 0.8 / sqrt(2) = 0.85 m from the cell diagonally inside the turn on a 2 m
  grid, the one the cut heads for (an obstacle there is no nearer than that);
* at right-angle turns (80-100 deg) and straight on (within 10 deg): a reversal has no speed to gain
  (tan 0) but would be accepted short of its cell's centre. Straight on PX4 flies through at any
  radius, but PX4 judges its line by the CURRENT item's radius (``_getCurrentState``): with 0.3 m
  a vehicle 0.3-0.55 m behind the previous item (PX4's estimate drifting after take-off) is
  "previous in front" and PX4 flies back to that item first, crawling (s21 m1, m5: 4-6 s stood
  2.4 m short of item 2 until the bridge's resume), and one passing 0.31 m beside the item never
  takes it: "target behind", PX4 turned back and looped 1.4 m south, out of the field (s21 m5,
  truth 0.41 m outside). Raised, the item is passed and taken as a turn's is;
* no larger than the next item's, and the next item raised to it where it can: when PX4 takes a
  turn item the vehicle is up to the turn's radius off the new leg's line (its radius x sin(angle)
  in general), and farther off it than the new item's radius PX4 is "off track"
  (``FlightTaskAuto::_getCurrentState``) and flies for the nearest point of the line first, the
  corner itself: s19 m3 (a 0.8 m turn before a 0.3 m reversal) flew back to the corner and stood
  until the bridge resumed; s19 m7 (a 0.8 m turn before the last item, 0.3 m, beside the west edge)
  flew for that point at its turning speed, its setpoint 0.4 m past the new line toward the edge,
  and by SIH's truth 0.14 m outside the field at the leg's end. So the item after a turn is raised
  to the turn's radius within its own bounds, whatever it is: straight on, another turn, a
  reversal (PX4 then turns back up to 0.8 m short of its centre, 0.2 m inside its cell, braking
  toward the centre) or the last item (the mission ends up to 0.8 m short of its centre, inside
  its cell; PX4 loiters where it was then). Where the next item's bounds keep it smaller (a 1 m
  step, a point off its cell's centre), the turn is lowered to it, and so on backwards: a turn
  never puts PX4 off track.
* the first item of a mission uploaded in flight (``first_flown``) likewise, within its bounds: PX4
  has no previous item then and takes the vehicle's position at the switch for the line's start
  (``FlightTaskAuto::_evaluateTriplets``), while the vehicle still carries the old leg's speed across
  it; with 0.3 m PX4 was off track within a second and stood 1.6-1.9 m short, its setpoint held, until
  the bridge's resume (s20 m1 at (7, 3), s21 m3 at (7, 3): 0.40 m off the line at 98.0 s).

Beyond the corner, along the incoming leg: PX4 on track starts the turn earlier, at 1.1 m/s with
0.8 m left to the corner, and stops that in 0.2 m at its 3 m/s^2 (its L1 point 5 m along the new
leg, ``PositionSmoothing::_getL1Point``); off track (m7) it aimed at the corner itself and went
0.4 m past the line. Pure logic (docs/px4_mission_mode.md, sessions 19 and 20).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from .legs import room_in_cell

Point = tuple[float, float]
RIGHT_ANGLE_TOL_DEG = 10.0
STRAIGHT_TOL_DEG = 10.0  # straight on: the larger radius changes no path, only how near PX4 must pass


def turn_angle_deg(prev: Point, corner: Point, nxt: Point) -> float | None:
    """How far the path ``prev -> corner -> nxt`` turns at ``corner`` (0 straight on, 180 back),
    or None when a leg has no length."""
    ax, ay = corner[0] - prev[0], corner[1] - prev[1]
    bx, by = nxt[0] - corner[0], nxt[1] - corner[1]
    if math.hypot(ax, ay) < 1e-9 or math.hypot(bx, by) < 1e-9:
        return None
    return abs(math.degrees(math.atan2(ax * by - ay * bx, ax * bx + ay * by)))


def acceptance_radii(points: Sequence[Point], base_m: float, turn_m: float, resolution: float,
                     origin: Point = (0.0, 0.0), margin_m: float = 0.2,
                     first_flown: int | None = None) -> list[float]:
    """The acceptance radius of each mission item flying to ``points`` (field ENU, in order; the
    vehicle flies to ``points[0]`` from wherever it is): ``base_m``, or at a right-angle turn up to
    ``turn_m`` within the bounds above (never below ``base_m``); ``first_flown``: the index of the
    point a mission uploaded in flight flies first, raised as a turn's follower is. ``turn_m`` 0:
    ``base_m`` everywhere."""
    n = len(points)
    radii = [base_m] * n
    if turn_m <= base_m:
        return radii
    bound = [0.0] * n  # the largest radius each item may have (0: none above base_m)
    offset = [0.0] * n  # how far off the next leg PX4 is per metre of radius when it takes the item
    for i in range(1, n):
        prev, here = points[i - 1], points[i]
        legs = [math.dist(prev, here)] + ([math.dist(here, points[i + 1])] if i + 1 < n else [])
        if min(legs) < 1e-9:
            continue  # a point repeated: no leg, stays at base_m
        room = room_in_cell(here, resolution, origin) - margin_m
        bound[i] = max(base_m, min(turn_m, room, 0.4 * min(legs)))
        angle = turn_angle_deg(prev, here, points[i + 1]) if i + 1 < n else None
        if angle is not None:
            offset[i] = math.sin(math.radians(angle))
            if abs(angle - 90.0) <= RIGHT_ANGLE_TOL_DEG or angle <= STRAIGHT_TOL_DEG:
                radii[i] = bound[i]
    if first_flown is not None and 0 < first_flown < n and bound[first_flown] > 0.0:
        radii[first_flown] = max(radii[first_flown], bound[first_flown])  # in flight: on track from the switch
    for i in range(1, n - 1):  # the item after one PX4 takes off its next leg: raised, within its bound
        need = radii[i] * offset[i]
        if need > radii[i + 1] and bound[i + 1] > 0.0:
            radii[i + 1] = min(need, bound[i + 1])
    for i in range(n - 2, 0, -1):  # where that was not enough, the item itself lowered (never below base_m)
        if radii[i] * offset[i] > radii[i + 1] + 1e-9:
            radii[i] = max(base_m, radii[i + 1] / offset[i])
    return radii
