"""Is the vehicle (or its estimate) still? One sliding-window test, the caller's clock.

Used twice: the estimate settled on the ground before a start (``estimate.EstimateWatch``) and
the vehicle stopped before a land (``bridge_landing``). Both ask the same of the last
``window_s``: the samples cover it, every position lies within ``radius_m`` of their mean, and
every horizontal speed the autopilot reported with them is under ``speed_m_s``. Positions alone
were not enough on PX4 SIH: standing on the ground the estimate said 0.5-0.8 m/s while its
position moved 0.15 m in 2 s (s14 r3), and a position stream that stalls looks still.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ..validation import check_number


@dataclass(frozen=True)
class WindowConfig:
    window_s: float = 1.0   # still over this long ...
    radius_m: float = 0.05  # ... every position within this of the window's mean
    speed_m_s: float = 0.5  # ... and every reported horizontal speed below this

    def validate(self) -> None:
        check_number("still_window_s", self.window_s, 0.0, 60.0, lo_open=True)
        check_number("still_radius_m", self.radius_m, 0.0, 10.0, lo_open=True)
        check_number("still_speed_m_s", self.speed_m_s, 0.0, 100.0, lo_open=True)


class StillWindow:
    """Fed (t, north, east, reported speed); judged on the last ``window_s`` before ``t``."""

    def __init__(self, config: WindowConfig) -> None:
        self.config = config
        self._samples: deque[tuple[float, float, float, float]] = deque()

    def add(self, t: float, north: float, east: float, speed_m_s: float = 0.0) -> None:
        self._samples.append((t, north, east, speed_m_s))
        while len(self._samples) > 1 and t - self._samples[1][0] >= 2 * self.config.window_s:
            self._samples.popleft()  # the oldest kept is at least a window old

    def clear(self) -> None:
        self._samples.clear()

    def _window(self, t: float) -> list[tuple[float, float, float, float]]:
        return [s for s in self._samples if s[0] >= t - self.config.window_s]

    def spread_m(self, t: float) -> float:
        """Largest distance of a position of the window from their mean; inf when the samples
        do not cover the window."""
        window = self._window(t)
        if not window or self._samples[0][0] > t - self.config.window_s:
            return math.inf
        mn = sum(s[1] for s in window) / len(window)
        me = sum(s[2] for s in window) / len(window)
        return max(math.hypot(s[1] - mn, s[2] - me) for s in window)

    def speed_m_s(self, t: float) -> float:
        """The highest horizontal speed reported in the window (0 with none)."""
        return max((s[3] for s in self._window(t)), default=0.0)

    def still(self, t: float) -> bool:
        return self.spread_m(t) <= self.config.radius_m and self.speed_m_s(t) < self.config.speed_m_s
