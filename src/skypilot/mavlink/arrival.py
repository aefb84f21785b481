"""When has the vehicle arrived at an OFFBOARD target?

Within ``radius_m`` (the acceptance radius), or, once the streamed setpoint sits on the target,
within the looser ``settle_radius_m`` while the vehicle hovers: it has moved less than
``slow_m_s`` x ``window_s`` over the last ``window_s``. PX4 can hold a vehicle 0.4-0.9 m short of
a still setpoint for many seconds after hard braking (its velocity estimate biased; it then
reports a speed it does not have), so "slow" is measured from the positions, not the reported
velocity. At a turn of the plan (``turn_radius_m`` > 0, ``legs.turn_radius``) being within that
radius with the setpoint on the corner is enough: the next run starts while the vehicle is still
on its way. Pure logic on the caller's clock (docs/bridge.md).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ..validation import check_number

Point = tuple[float, float, float]


@dataclass(frozen=True)
class ArrivalConfig:
    radius_m: float = 0.3         # arrived within this (horizontally), at any speed
    settle_radius_m: float = 0.6  # or within this, hovering, with the setpoint on the target
    slow_m_s: float = 0.2         # hovering: moving less than this, on average ...
    window_s: float = 1.0         # ... over this long
    height_tol_m: float = 0.3     # and within this of the target's height

    def validate(self) -> None:
        check_number("acceptance_radius_m", self.radius_m, 0.0, 100.0, lo_open=True)
        check_number("settle_radius_m", self.settle_radius_m, self.radius_m, 100.0)
        check_number("settle_speed_m_s", self.slow_m_s, 0.0, 10.0)
        check_number("settle_window_s", self.window_s, 0.0, 60.0, lo_open=True)


class ArrivalTest:
    """Fed the vehicle's positions for one target; ``arrived`` says whether it counts as there."""

    def __init__(self, config: ArrivalConfig) -> None:
        self.config = config
        self._track: deque[tuple[float, Point]] = deque()

    def arrived(self, now: float, position: Point, target: Point, setpoint_on_target: bool,
                turn_radius_m: float = 0.0) -> bool:
        c = self.config
        self._track.append((now, position))
        while len(self._track) > 1 and now - self._track[1][0] >= c.window_s:
            self._track.popleft()  # keep one sample at least window_s old
        if abs(position[2] - target[2]) > c.height_tol_m:
            return False
        dist = math.hypot(position[0] - target[0], position[1] - target[1])
        if dist <= c.radius_m or (setpoint_on_target and dist <= turn_radius_m):
            return True
        if not setpoint_on_target or dist > c.settle_radius_m:
            return False
        t0, p0 = self._track[0]
        if now - t0 < c.window_s:
            return False  # not watched long enough to call it hovering
        return math.hypot(position[0] - p0[0], position[1] - p0[1]) < c.slow_m_s * (now - t0)
