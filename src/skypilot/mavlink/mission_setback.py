"""Mission mode: a right-angle turn after a long leg is set back along that leg where the room
beyond the turn is short (the field's edge, an obstacle, a no-fly cell: any cell not the plan's).

On PX4 9ececfd SIH every mission carried the vehicle past the new leg's line at the first turn of
the demo, (19, 1) after the 16 m row 0, toward the east edge 1 m beyond the corner: 0.15-1.02 m in
s20 m1-m8 (m1 0.03 m outside the field), against p90 0.36-0.57 m at the turns after legs of 2-10 m
(``/work/px4/s21/p1/ana``; docs/px4_mission_mode.md, session 21). PX4's own trajectory setpoint
stays inside the corner (at most 0.1 m past it); the vehicle is what goes on, and PX4's estimate
says so as well as SIH's truth. From the ulog (``vehicle_local_position_setpoint``): on a long leg
at 2 m/s PX4's velocity controller holds 1.3-1.7 m/s^2 of forward thrust in its integrator (SIH's
drag, about 1 m/s^2 per m/s); at the turn the speed drops to 0.5-1.1 m/s and the drag with it, but
the integrator unwinds at MPC_XY_VEL_I_ACC's pace, so the vehicle keeps 0.5 m/s along the old leg
for a second while PX4 asks it to stop (its setpoint held at x 18.87). Legs of 10 m or less are at
cruise too briefly to wind it up. A turn's speed does not change this (s19 m1 / m2 with 0.3 m
there, 0.67 m/s: 0.84 and 0.56 m past the line).

The mission cannot reach PX4's integrator, but it can move the line: the turn's item goes back
along the incoming leg by what the expected overshoot plus ``margin_m`` lacks of the room beyond,
at most so far that the item stays ``base_m + margin_m`` inside its own cell (the radius there is
then bounded by ``acceptance_radii``'s own rule, on the item's new place). The expected overshoot
is ``LONG_LEG_OVERSHOOT_M`` after a leg of at least ``LONG_LEG_M``, else ``SHORT_LEG_OVERSHOOT_M``
(which the room of half a cell always holds: nothing moves). Only the mission's items move; the
plan's points (the cells and what the bridge watches) stay the cells' centres.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence

from .mission_turns import RIGHT_ANGLE_TOL_DEG, turn_angle_deg

Point = tuple[float, float]
Cell = tuple[int, int]

LONG_LEG_M = 12.0             # 6 s or more at 2 m/s: s20's 16 m row; its legs of 2-10 m stayed p90 0.57 m
LONG_LEG_OVERSHOOT_M = 1.3    # after the 16 m row: s20 m1-m8 at most 1.02 m; s21 m2-m4 0.85-1.17 m past the set-back line
SHORT_LEG_OVERSHOOT_M = 0.6   # s20 m1-m8 after 2-10 m legs: p90 0.36-0.57 m (two of 150 turns 1.03, 1.18)
MAX_ROOM_CELLS = 3            # counting free cells beyond stops here (more room than any overshoot)


def _cell_of(p: Point, resolution: float, origin: Point) -> Cell:
    return math.floor((p[0] - origin[0]) / resolution), math.floor((p[1] - origin[1]) / resolution)


def _to_edge(p: Point, u: Point, resolution: float, origin: Point) -> float:
    """How far ``p`` is from the edge of its cell along the axis direction ``u`` (a unit vector
    along x or y)."""
    axis = 0 if abs(u[0]) > abs(u[1]) else 1
    x = (p[axis] - origin[axis]) / resolution
    frac = x - math.floor(x)
    return (1.0 - frac) * resolution if u[axis] > 0 else frac * resolution


def room_beyond(corner: Point, u: Point, free: Collection[Cell], resolution: float,
                origin: Point = (0.0, 0.0)) -> float:
    """How far the vehicle may go on from ``corner`` along ``u`` (an axis direction) and stay in
    ``free`` cells: to its own cell's edge, and on through each free cell beyond (up to
    ``MAX_ROOM_CELLS``)."""
    room = _to_edge(corner, u, resolution, origin)
    cx, cy = _cell_of(corner, resolution, origin)
    step = (1, 0) if u[0] > 0.5 else (-1, 0) if u[0] < -0.5 else (0, 1) if u[1] > 0 else (0, -1)
    for k in range(1, MAX_ROOM_CELLS + 1):
        if (cx + step[0] * k, cy + step[1] * k) not in free:
            break
        room += resolution
    return room


def set_back_turns(points: Sequence[Point], free: Collection[Cell], resolution: float,
                   origin: Point = (0.0, 0.0), base_m: float = 0.3, margin_m: float = 0.2) -> list[Point]:
    """``points`` (field ENU, the mission's items in order) with each right-angle turn after a
    long leg moved back along that leg as above; every other point as it was. ``free``: the cells
    the vehicle may be in (the plan's)."""
    out = list(points)
    for i in range(1, len(points) - 1):
        prev, corner, nxt = points[i - 1], points[i], points[i + 1]
        angle = turn_angle_deg(prev, corner, nxt)
        leg = math.dist(prev, corner)
        dx, dy = corner[0] - prev[0], corner[1] - prev[1]
        axis_aligned = min(abs(dx), abs(dy)) < 1e-6
        if angle is None or abs(angle - 90.0) > RIGHT_ANGLE_TOL_DEG or not axis_aligned:
            continue
        u = (dx / leg, dy / leg)
        expected = LONG_LEG_OVERSHOOT_M if leg >= LONG_LEG_M else SHORT_LEG_OVERSHOOT_M
        lack = expected + margin_m - room_beyond(corner, u, free, resolution, origin)
        # the item stays inside its own cell by the smallest radius and the margin, and on its leg
        most = min(_to_edge(corner, (-u[0], -u[1]), resolution, origin) - base_m - margin_m, 0.25 * leg)
        back = min(lack, most)
        if back > 1e-6:
            out[i] = (corner[0] - u[0] * back, corner[1] - u[1] * back)
    return out
