"""Has the autopilot's horizontal position estimate settled? A vehicle that stands on the
ground does not move, so while disarmed every move of the estimate is the estimator's own.

PX4 (measured on SIH 9ececfd, docs/px4.md) streams LOCAL_POSITION_NED from boot, but until its
estimator fuses a horizontal position (ESTIMATOR_STATUS without POS_HORIZ_REL / POS_HORIZ_ABS,
with CONST_POS_MODE) the position walks off by metres to hundreds of metres; once aided it
still converges by 1-6 m over 5-8 s, and PX4 allows arming 2 s into that. A start cell checked,
or an offboard plan anchored, on such an estimate lands in the wrong cell or outside the field.

The field is tied to PX4's local frame by HOME_POSITION (lat/lon and local NED). PX4 takes its first
home from raw GNSS before it has a local position (commander HomePosition.cpp setHomePosition: x/y/z
are filled only from a valid local position, and the MAVLink stream sends the zeroed fields with
the lat/lon), and sends the home with its local part about 2 s after the estimator fuses one. With
vision and GPS off (the local frame is the field's, the vehicle metres from its origin) that stale
home put the vehicle 4.3 m off, settled and still, for 2.2 s: the PX4 tier's vision tests refused
their plans "not next to the vehicle's cell (2, 3)" (sessions 20-21). So the home must also agree
with the vehicle's own global position (GLOBAL_POSITION_INT, from the same estimator as its local
one): ``home_offset_m`` is how far the vehicle's local position, placed by the home, lies from its
global one; farther than ``HOME_AGREE_M`` the disarmed position is not valid either.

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
# a home whose two parts place the vehicle farther apart than this is not PX4's home with a local part
# (a consistent one: the same estimator's local and global position, a few cm apart; the stale one
# was 4.3 m off on PX4 SIH, and 1.4 m at least at the demo's start cell)
HOME_AGREE_M = 0.3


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
        self.home_offset_m = 0.0          # the home's local part against the global position (0: no evidence)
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

    def on_home_offset(self, offset_m: float) -> None:
        """How far the vehicle's local position, placed by the current home, lies from its own
        global position (the bridge measures it while disarmed; non-finite: disagrees)."""
        with self._lock:
            self.home_offset_m = offset_m

    def home_agrees(self) -> bool:
        return math.isfinite(self.home_offset_m) and self.home_offset_m <= HOME_AGREE_M

    def valid(self) -> bool:
        """The disarmed position may be used: the estimator said it fuses a horizontal position
        (not seen yet: unknown, so not valid) and the home places it where its global position is."""
        return self.seen and self.aiding and self.home_agrees()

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
        if not self.home_agrees():
            return (f"HOME_POSITION places the vehicle {self.home_offset_m:.2f} m from its own global "
                    f"position (over {HOME_AGREE_M:g} m: PX4's first home from GNSS, before its local "
                    "position; waiting for the home PX4 sets with one)")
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
