"""Where the next scan should find the vehicle: a constant-velocity prior and a jump gate.

A drone crossing a 2 m cell in half a second moves 0.2-0.4 m between radar scans; seeding the
matcher with the last fix alone puts it at the edge of its capture range, and a fixed jump
gate would lock the localizer out for good once the vehicle had moved past it while scans were
rejected. Both scale with the time since the last fix instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from skypilot.errors import RefusedInputError
from skypilot.localization.stamped_history import StampedHistory, lerp_xy


@dataclass
class MotionPrior:
    max_speed_m_s: float = 5.0     # the fastest the vehicle can go: bounds what a fix may jump
    max_jump_m: float = 1.5        # allowed on top of max_speed x elapsed (noise, a bad prior)
    velocity_timeout_s: float = 1.0  # older fixes do not predict: hold the last position
    _t: float | None = None
    _xy: tuple[float, float] | None = None
    _v: tuple[float, float] = (0.0, 0.0)

    def reset(self, x: float, y: float, t: float | None = None) -> None:
        """A known position (an initial pose, /initialpose): no velocity."""
        self._t, self._xy, self._v = t, (x, y), (0.0, 0.0)

    @property
    def known(self) -> bool:
        return self._xy is not None

    def predict(self, t: float) -> tuple[float, float]:
        if self._xy is None:
            raise RefusedInputError("no position yet")
        if self._t is None:
            return self._xy
        dt = t - self._t
        if not 0 < dt <= self.velocity_timeout_s:
            return self._xy
        return (self._xy[0] + self._v[0] * dt, self._xy[1] + self._v[1] * dt)

    def since(self, t: float) -> float:
        """Seconds from the last timed position to ``t`` (0 before the first: an initial pose)."""
        return 0.0 if self._t is None else max(0.0, t - self._t)

    def allowed_jump(self, t: float) -> float:
        dt = 0.0 if self._t is None else max(0.0, t - self._t)
        return self.max_jump_m + self.max_speed_m_s * dt

    def accepts(self, t: float, x: float, y: float) -> bool:
        """Is a fix at (x, y) at time t plausible given the last one?"""
        if self._xy is None:
            return True
        return math.hypot(x - self._xy[0], y - self._xy[1]) <= self.allowed_jump(t)

    def update(self, t: float, x: float, y: float) -> None:
        if self._xy is not None and self._t is not None and 0 < t - self._t <= self.velocity_timeout_s:
            dt = t - self._t
            v = ((x - self._xy[0]) / dt, (y - self._xy[1]) / dt)
            speed = math.hypot(*v)
            if speed > self.max_speed_m_s:  # a noisy pair: keep the direction, cap the speed
                v = (v[0] * self.max_speed_m_s / speed, v[1] * self.max_speed_m_s / speed)
            self._v = v
        else:
            self._v = (0.0, 0.0)
        self._t, self._xy = t, (x, y)


@dataclass
class PriorTrack:
    """The autopilot's own position estimate over the last seconds, by stamp, so each scan is
    seeded with where the vehicle was when the scan was cast: the newest estimate is the wrong
    seed for a scan that waited (a backlog of 0.25 s at 4 m/s is a metre, beyond the matcher's
    capture range). AMCL does the same with its tf lookup of odometry at the scan's stamp."""

    horizon_s: float = 2.0         # estimates kept this long behind the newest
    max_extrapolate_s: float = 0.3  # a scan newer than the newest estimate by more: no seed from here
    _history: StampedHistory[tuple[float, float]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._history = StampedHistory(horizon=self.horizon_s)

    def add(self, t: float, x: float, y: float) -> None:
        """One estimate; stamps may arrive out of order, a repeated stamp replaces its estimate."""
        self._history.add(t, (x, y))

    @property
    def newest(self) -> float | None:
        last = self._history.newest
        return last.stamp if last is not None else None

    def at(self, t: float) -> tuple[float, float] | None:
        """The estimate at ``t``: interpolated between the two either side, held from the nearest
        end within ``max_extrapolate_s`` outside the kept history (past the newest: held, as a
        velocity from two noisy estimates overshoots); None further out (stale, or older than all)."""
        return self._history.interpolated(t, lerp_xy, hold=self.max_extrapolate_s)
