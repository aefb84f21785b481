"""Bringing the vehicle to a stop inside a cell before a land (pure logic, the caller's clock).

PX4's AUTO.LAND commanded while the vehicle moves brakes on its own: on PX4 SIH from 1.6-1.8
m/s it drifted 1.2-1.5 m on (SIH truth, docs/px4.md section 10), into obstacle cells and out of
the field. So a land in flight first ends the walk on a stop the vehicle can still make inside
a cell of the plan (``stop_choice``: with the walk's own stop bound, ``offboard.stop_speed``),
and waits until the vehicle is still (``still_window``), then lands.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from .offboard import stop_speed

Point = tuple[float, float]


@dataclass(frozen=True)
class StopCandidate:
    point: Point      # a stop on the way (horizontal, any frame the caller uses throughout)
    margin_m: float   # how far beyond it the vehicle may still come to a stop
    reaction_s: float = 0.0  # ... braking after this long (offboard.stop_speed)


def stop_choice(vehicle: Point, setpoint: Point, speed_m_s: float,
                candidates: Sequence[StopCandidate], decel_m_s2: float) -> int:
    """Index of the first of ``candidates`` (in the order flown) that lies ahead of the
    setpoint (the walk goes on forward, never back) and that a vehicle at ``vehicle``, commanded
    ``speed_m_s``, can stop at braking at ``decel_m_s2``, within its margin:
    ``speed <= stop_speed(distance, margin, reaction)``. None qualifies: the last (the run's end, which
    the walk's bound already keeps reachable). ``decel_m_s2`` 0 (no bound): the first ahead."""
    if not candidates:
        raise ValueError("no stop to choose from")
    last = candidates[-1].point
    ux, uy = last[0] - setpoint[0], last[1] - setpoint[1]
    length = math.hypot(ux, uy)
    for i, c in enumerate(candidates):
        if length > 1e-9 and ((c.point[0] - setpoint[0]) * ux + (c.point[1] - setpoint[1]) * uy) < 0:
            continue  # behind the setpoint: the walk would turn back
        if decel_m_s2 <= 0:
            return i
        d = math.dist(vehicle, c.point)
        if speed_m_s <= stop_speed(d, c.margin_m, decel_m_s2, c.reaction_s):
            return i
    return len(candidates) - 1
