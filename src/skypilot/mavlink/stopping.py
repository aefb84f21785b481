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


# PX4 SIH, session 22 (S1; test_offboard_flight_lands_and_disarms on GPS, ulog in docs/bridge.md):
# told to stop on (7, 5) for a land, PX4 held the vehicle still 0.56 m off it for 6 s, its velocity
# estimate 0.48 m/s off the vehicle's (its position loop is proportional only: a standing offset
# of bias / MPC_XY_P); AUTO.LAND from there drifted 0.28 m on, 0.12 m into the obstacle beside the
# cell. A land therefore starts within ON_STOP_M of its stop, the setpoint pulled beyond the stop
# by what PX4 holds it off (the integral PX4's position loop lacks), at most MAX_PULLS times.
ON_STOP_M = 0.25
MAX_PULLS = 2


def pull_beyond(aim: Point, stop: Point, vehicle: Point, bound_m: float) -> Point:
    """The setpoint that brings a vehicle held still at ``vehicle`` (aimed at ``aim``) onto
    ``stop``: ``aim`` moved by the offset still standing (``stop - vehicle``), kept within
    ``bound_m`` of ``stop`` (the room its cell leaves: a vehicle that then follows the setpoint
    exactly stays in the cell)."""
    x = aim[0] + stop[0] - vehicle[0]
    y = aim[1] + stop[1] - vehicle[1]
    d, bound = math.hypot(x - stop[0], y - stop[1]), max(0.0, bound_m)
    if d > bound:
        x, y = stop[0] + (x - stop[0]) * bound / d, stop[1] + (y - stop[1]) * bound / d
    return (x, y)
