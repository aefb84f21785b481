"""Has the autopilot's horizontal position estimate settled? A vehicle that stands on the
ground does not move, so while disarmed every move of the estimate is the estimator's own.

PX4 (measured on SIH 9ececfd, docs/px4.md) streams LOCAL_POSITION_NED from boot, but until its
estimator fuses a horizontal position (ESTIMATOR_STATUS without POS_HORIZ_REL / POS_HORIZ_ABS,
with CONST_POS_MODE) the position walks off by metres to hundreds of metres; once aided it
still converges by 1-6 m over 5-8 s, and PX4 allows arming 2 s into that. A start cell checked,
or an offboard plan anchored, on such an estimate lands in the wrong cell or outside the field.

``EstimateWatch`` says the position is *valid* while disarmed once ESTIMATOR_STATUS reports a
horizontal position, and not before: until the estimator's first word the position is *unknown*,
not taken at its word (PX4 streams LOCAL_POSITION_NED from boot and ESTIMATOR_STATUS at 1 Hz, so
a bridge that connects mid-start-up hears up to a second of walking positions first; an autopilot
that never sends ESTIMATOR_STATUS is never trusted on the ground and its start is refused with
that reason). It is *settled* once it has been valid for ``window_s``, every disarmed position in the last
``window_s`` lies within ``tolerance_m`` of their mean and every velocity it reported there is
under ``speed_m_s`` (``still_window``, the landing's test too): on PX4 SIH (s14 r3) the estimate said 0.5-0.8 m/s for the vehicle standing
still while its position moved 0.15 m in 2 s, and at the take-off PX4 flew the vehicle 1.3 m
west, 0.27 m out of the field, correcting a move that was never made. Armed, both are true: in
the air the vehicle's moves are real and the bridge must keep its position.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from pymavlink.dialects.v20 import common as mavlink2

from .still_window import StillWindow, WindowConfig

log = logging.getLogger("skypilot.mavlink.bridge")

HORIZONTAL = mavlink2.ESTIMATOR_POS_HORIZ_REL | mavlink2.ESTIMATOR_POS_HORIZ_ABS
CONST_POS_MODE = mavlink2.ESTIMATOR_CONST_POS_MODE


def horizontal_aiding(flags: int) -> bool:
    """ESTIMATOR_STATUS flags: a horizontal position is fused (not PX4's constant-position mode)."""
    return bool(flags & HORIZONTAL) and not flags & CONST_POS_MODE


@dataclass(frozen=True)
class SettleConfig:
    window_s: float = 2.0      # the estimate must hold still this long ...
    tolerance_m: float = 0.25  # ... every position within this of the window's mean
    speed_m_s: float = 0.3     # ... and every reported horizontal speed below this

    def window(self) -> WindowConfig:
        return WindowConfig(self.window_s, self.tolerance_m, self.speed_m_s)


class EstimateWatch:
    def __init__(self, config: SettleConfig | None = None) -> None:
        self.config = config or SettleConfig()
        self._lock = threading.Lock()
        self.seen = False                 # an ESTIMATOR_STATUS arrived
        self.aiding = False               # ... and it reported a horizontal position
        self.aiding_since = 0.0
        self._still = StillWindow(self.config.window())  # the disarmed positions and speeds

    def on_estimator_status(self, flags: int, now: float | None = None) -> None:
        aiding = horizontal_aiding(flags)
        with self._lock:
            if aiding and not (self.seen and self.aiding):
                self.aiding_since = time.monotonic() if now is None else now
            self.seen, self.aiding = True, aiding
            if not aiding:
                self._still.clear()

    def on_position(self, north: float, east: float, now: float | None = None,
                    speed_m_s: float = 0.0) -> None:
        """A disarmed position sample (the bridge feeds only those), with the horizontal
        speed the estimate reports with it."""
        with self._lock:
            self._still.add(time.monotonic() if now is None else now, north, east, speed_m_s)

    def valid(self) -> bool:
        """The disarmed position may be used: the estimator said it fuses a horizontal position
        (not seen yet: unknown, so not valid)."""
        return self.seen and self.aiding

    def spread_m(self, now: float | None = None) -> float:
        """Largest distance of a position of the last ``window_s`` from their mean; inf when
        the samples do not cover the window."""
        with self._lock:
            return self._still.spread_m(time.monotonic() if now is None else now)

    def speed_m_s(self, now: float | None = None) -> float:
        """The highest horizontal speed reported in the last ``window_s`` (0 with none)."""
        with self._lock:
            return self._still.speed_m_s(time.monotonic() if now is None else now)

    def settled(self, now: float | None = None) -> bool:
        t = time.monotonic() if now is None else now
        if not self.valid() or t - self.aiding_since < self.config.window_s:
            return False
        return self.spread_m(t) <= self.config.tolerance_m and self.speed_m_s(t) < self.config.speed_m_s

    def describe(self) -> str:
        if not self.seen:
            return "no ESTIMATOR_STATUS from the autopilot yet (its position is unknown until its estimator reports one)"
        if not self.aiding:
            return "no horizontal position fused yet (ESTIMATOR_STATUS)"
        spread = self.spread_m()
        if math.isinf(spread):
            return "too few positions yet"
        return (f"the estimate still moves {spread:.2f} m in {self.config.window_s:g} s and says "
                f"{self.speed_m_s():.2f} m/s (standing still; settled within "
                f"{self.config.tolerance_m:g} m and under {self.config.speed_m_s:g} m/s)")

    def wait(self, deadline: float, go_on: Callable[[], bool], log_every_s: float = 5.0) -> str:
        """Wait until settled, the deadline, or ``go_on()`` turns false; "" when settled (or, at
        the deadline, when too few positions have come to judge), else why not. Logs progress
        every ``log_every_s``."""
        if self.settled():
            return ""
        start = next_log = time.monotonic()
        log.info("waiting for the autopilot's position estimate to settle (%s)", self.describe())
        while not self.settled():
            now = time.monotonic()
            if now >= deadline:
                if (self.valid() or not self.seen) and math.isinf(self.spread_m(now)):
                    # no evidence either way (a link just up, a wait of 0 s: the terminal's one
                    # arm, before PX4's 1 Hz ESTIMATOR_STATUS came round): not refused; the
                    # position stays unknown (``valid``), so nothing is placed by it
                    log.warning("the position estimate could not be judged (%s); going on",
                                self.describe())
                    return ""
                return (f"the autopilot's position estimate has not settled after {now - start:.0f} s: "
                        f"{self.describe()}")
            if not go_on():
                return "the wait for the position estimate to settle was stopped"
            if now >= next_log + log_every_s:
                next_log = now
                log.info("still waiting for the position estimate to settle (%.0f s): %s",
                         now - start, self.describe())
            time.sleep(0.05)
        log.info("the autopilot's position estimate settled after %.1f s", time.monotonic() - start)
        return ""
