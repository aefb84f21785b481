"""Straight runs of a plan, flown as one leg each in OFFBOARD.

Cell by cell, the vehicle stopped on every cell centre (a 0.3 m arrival test per cell: about
2.3 cells per 10 s on PX4 at 2 m/s). Consecutive plan points that lie in order on one ray are
one straight run; the setpoint walks to the run's end without stopping, and each point on the
way counts as reached when the vehicle passes it. The legs flown are the legs planned: a run is
the union of its steps, so it lies in the same cells.

At a turn the setpoint still stops on the corner (the commanded legs are the legs planned), but
the next run starts as soon as the vehicle is within ``turn_radius`` of the corner, without
waiting for it to reach the corner or hover: from there, anywhere inside the corner's cell, the
way to the next run's points stays inside the corner cell and the next run's cells.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence

Point = tuple[float, float]


def run_end(start: Point, points: Sequence[Point], i: int, tol: float = 1e-6) -> int:
    """Index of the last point of the straight run from ``start`` through ``points[i]``: the
    points ``i..j`` go on in one direction (a repeated point stays in the run)."""
    direction: Point | None = None
    last, j = start, i
    for k in range(i, len(points)):
        p = points[k]
        dx, dy = p[0] - last[0], p[1] - last[1]
        length = math.hypot(dx, dy)
        if length > 1e-9:
            d = (dx / length, dy / length)
            if direction is None:
                direction = d
            elif abs(d[0] - direction[0]) > tol or abs(d[1] - direction[1]) > tol:
                break
            last = p
        j = k
    return j


def passed(start: Point, end: Point, point: Point, pos: Point, acc: float, cross_tol: float) -> bool:
    """The vehicle at ``pos``, flying the run ``start -> end``, has reached ``point`` on it:
    within ``acc`` of it, or past it along the run and within ``cross_tol`` of the line."""
    if math.dist(pos, point) <= acc:
        return True
    dx, dy = end[0] - start[0], end[1] - start[1]
    length = math.hypot(dx, dy)
    if length < 1e-9:
        return False
    ux, uy = dx / length, dy / length
    along_pos = (pos[0] - start[0]) * ux + (pos[1] - start[1]) * uy
    along_pt = (point[0] - start[0]) * ux + (point[1] - start[1]) * uy
    cross = abs(-(pos[0] - start[0]) * uy + (pos[1] - start[1]) * ux)
    return along_pos >= along_pt - acc and cross <= cross_tol


def room_in_cell(point: Point, resolution: float, origin: Point = (0.0, 0.0)) -> float:
    """How far ``point`` is from the edge of its grid cell (0 on an edge): every position
    within this distance of it lies in the same cell."""
    room = math.inf
    for p, o in zip(point, origin):
        u = (p - o) / resolution
        room = min(room, (u - math.floor(u)) * resolution, (math.ceil(u) - u) * resolution)
    return max(room, 0.0)


def turn_radius(prev: Point, corner: Point, nxt: Point, radius_m: float, resolution: float,
                origin: Point = (0.0, 0.0)) -> float:
    """How close to ``corner`` (flown ``prev -> corner -> nxt``) the vehicle must come before the
    next run may start: ``radius_m``, at most 0.4 of the shorter leg (sub-cell sweeps keep
    their spacing) and never beyond the corner's own cell (``room_in_cell``). 0: no early turn."""
    legs = min(math.dist(prev, corner), math.dist(corner, nxt))
    if legs < 1e-9:
        return 0.0
    return max(0.0, min(radius_m, 0.4 * legs, room_in_cell(corner, resolution, origin)))


def cells_beyond(prev: Point, end: Point, resolution: float,
                 origin: Point = (0.0, 0.0)) -> list[tuple[int, int]]:
    """The cells a vehicle overshooting ``end`` (flown from ``prev``) enters first: the
    neighbour of ``end``'s cell on each axis the run moves along (one for the axis-aligned runs
    of a 4-connected plan). Empty for a run of no horizontal length."""
    cx = math.floor((end[0] - origin[0]) / resolution)
    cy = math.floor((end[1] - origin[1]) / resolution)
    dx, dy = end[0] - prev[0], end[1] - prev[1]
    out = []
    if abs(dx) > 1e-9:
        out.append((cx + (1 if dx > 0 else -1), cy))
    if abs(dy) > 1e-9:
        out.append((cx, cy + (1 if dy > 0 else -1)))
    return out


def overshoot_leaves(prev: Point, end: Point, known: Collection[tuple[int, int]], resolution: float,
                     origin: Point = (0.0, 0.0), after: Sequence[Point] = ()) -> bool:
    """Whether overshooting the stop ``end`` (flown from ``prev``) would enter a cell not in
    ``known`` (the plan's cells: beyond them, for all the bridge knows, an obstacle, the no-fly
    zone or outside). At a turn the overshoot is carried on beside the next run (``after``: its
    first points): PX4 SIH flew 0.9 m off the next run's line after a 0.9 m overshoot, so the
    cells beside those points, on the side of the old direction, count too."""
    dx, dy = end[0] - prev[0], end[1] - prev[1]
    ahead = cells_beyond(prev, end, resolution, origin)
    for q in after:
        ahead += cells_beyond((q[0] - dx, q[1] - dy), q, resolution, origin)
    return any(c not in known for c in ahead)


def stop_margin(prev: Point, end: Point, known: Collection[tuple[int, int]], resolution: float,
                origin: Point, clearance_m: float, edge_clearance_m: float,
                after: Sequence[Point] = ()) -> float:
    """How far beyond the stop ``end`` (flown from ``prev``) the vehicle may come to a stop:
    the room left in its cell (``room_in_cell``) less ``clearance_m``, or less the larger
    ``edge_clearance_m`` where an overshoot leaves ``known`` (``overshoot_leaves``).
    Overshooting into a cell of the plan is harmless; into any other it is not."""
    clearance = clearance_m
    if overshoot_leaves(prev, end, known, resolution, origin, after):
        clearance = max(clearance_m, edge_clearance_m)
    return room_in_cell(end, resolution, origin) - clearance


def inset_stop(prev: Point, end: Point, inset_m: float) -> Point:
    """Where the walk stops for the run ``prev -> end`` when an overshoot of ``end`` would leave
    the plan's cells: ``inset_m`` short of it along the run (at most 0.4 of the run), inside the
    end's cell, so the room the vehicle overshoots into grows by that much (PX4 SIH s14 r4, r6:
    1.2-1.3 m past such stops on PX4's estimate error and reaction, 0.2-0.3 m outside the field,
    where the bound allowed 0.35 m). The next run then starts there, inside the same cells."""
    d = math.dist(prev, end)
    if d < 1e-9 or inset_m <= 0:
        return end
    s = min(inset_m, 0.4 * d)
    return (end[0] - (end[0] - prev[0]) / d * s, end[1] - (end[1] - prev[1]) / d * s)
