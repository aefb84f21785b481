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
* only at right-angle turns (80-100 deg): straight on PX4 flies through at any radius, and a
  reversal has no speed to gain (tan 0) but would be accepted short of its cell's centre;
* where it can, no larger than the next item's: when PX4 takes the next item the vehicle is up to the turn's
  radius off the new leg's line, and farther off it than the new item's radius PX4 is "off track"
  (``FlightTaskAuto::_getCurrentState``) and first flies to the nearest point of the line, the
  corner itself (s19 m3: a 0.8 m turn before a 0.3 m reversal; PX4 went back to the corner, the
  bridge saw no progress for 3 s and resumed). So an item after a turn that flies on (straight or
  turning again) is raised to the turn's radius within its own bounds. The last item and a
  reversal keep ``base_m`` (raised, PX4 would end the mission, or turn back, 0.8 m short of their
  centres); a turn before one of them keeps its radius all the same: lowering it would only move
  the same detour to the turn before (a chain of turns back to the first), and PX4's detour there
  is back to the corner, inside its cell, the bridge's resume its cure (m3: on its first try).

Beyond the corner, along the incoming leg, nothing grows: PX4 starts the turn earlier, at 1.1 m/s
with 0.8 m left to the corner, and stops that in 0.2 m at its 3 m/s^2. Pure logic
(docs/px4_mission_mode.md, session 19).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from .legs import room_in_cell

Point = tuple[float, float]
RIGHT_ANGLE_TOL_DEG = 10.0


def turn_angle_deg(prev: Point, corner: Point, nxt: Point) -> float | None:
    """How far the path ``prev -> corner -> nxt`` turns at ``corner`` (0 straight on, 180 back),
    or None when a leg has no length."""
    ax, ay = corner[0] - prev[0], corner[1] - prev[1]
    bx, by = nxt[0] - corner[0], nxt[1] - corner[1]
    if math.hypot(ax, ay) < 1e-9 or math.hypot(bx, by) < 1e-9:
        return None
    return abs(math.degrees(math.atan2(ax * by - ay * bx, ax * bx + ay * by)))


def acceptance_radii(points: Sequence[Point], base_m: float, turn_m: float, resolution: float,
                     origin: Point = (0.0, 0.0), margin_m: float = 0.2) -> list[float]:
    """The acceptance radius of each mission item flying to ``points`` (field ENU, in order; the
    vehicle flies to ``points[0]`` from wherever it is): ``base_m``, or at a right-angle turn up to
    ``turn_m`` within the bounds above (never below ``base_m``). ``turn_m`` 0: ``base_m`` everywhere."""
    radii = [base_m] * len(points)
    if turn_m <= base_m:
        return radii
    bound = [0.0] * len(points)  # the largest radius an item that flies on may have
    turn = [False] * len(points)
    for i in range(1, len(points) - 1):
        prev, corner, nxt = points[i - 1], points[i], points[i + 1]
        angle = turn_angle_deg(prev, corner, nxt)
        if angle is None or angle > 90.0 + RIGHT_ANGLE_TOL_DEG:
            continue  # a reversal (or no leg): stays at base_m
        room = room_in_cell(corner, resolution, origin) - margin_m
        bound[i] = max(base_m, min(turn_m, room, 0.4 * min(math.dist(prev, corner), math.dist(corner, nxt))))
        if abs(angle - 90.0) <= RIGHT_ANGLE_TOL_DEG:
            turn[i], radii[i] = True, bound[i]
    for i in range(1, len(points) - 1):  # the item after a turn that flies on: raised to it, within its bound
        if turn[i] and bound[i + 1] > 0.0:
            radii[i + 1] = max(radii[i + 1], min(radii[i], bound[i + 1]))
    return radii
