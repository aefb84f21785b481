"""Is the autopilot ready to arm? PX4 refuses to arm for about 30 s after boot (its estimator
settles) and says so in SYS_STATUS: ``MAV_SYS_STATUS_PREARM_CHECK`` is healthy while the
vehicle could arm in its current mode. The bridge waits for that bit (bounded, with progress
in the log) before it arms, and retries an arm that PX4 answers TEMPORARILY_REJECTED until the
same deadline.

An autopilot that sends no SYS_STATUS within 2 s is not waited for (the arm itself answers).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

from pymavlink.dialects.v20 import common as mavlink2

log = logging.getLogger("skypilot.mavlink.bridge")
PREARM_CHECK = mavlink2.MAV_SYS_STATUS_PREARM_CHECK


@dataclass
class ArmReadiness:
    seen: bool = False       # a SYS_STATUS arrived
    ready: bool = False      # ... and its pre-arm bit was healthy
    since: float = 0.0       # when ``ready`` last changed

    def on_sys_status(self, msg) -> None:
        ready = bool(msg.onboard_control_sensors_health & PREARM_CHECK)
        if ready != self.ready or not self.seen:
            self.since = time.monotonic()
        self.seen, self.ready = True, ready

    def wait(self, deadline: float, go_on: Callable[[], bool], why: Callable[[], str],
             log_every_s: float = 5.0) -> str:
        """Wait until ready, the deadline, or ``go_on()`` turns false; "" when ready (or
        nothing to wait for), else why not. Logs progress every ``log_every_s``."""
        first = min(deadline, time.monotonic() + 2.0)  # SYS_STATUS comes at 1 Hz or so
        while not self.seen and time.monotonic() < first and go_on():
            time.sleep(0.02)
        if not self.seen or self.ready:
            return ""
        start = next_log = time.monotonic()
        log.info("waiting for the autopilot to allow arming (pre-arm checks failing%s)", _why(why))
        while not self.ready:
            now = time.monotonic()
            if now >= deadline:
                return f"the autopilot still refuses to arm after {now - start:.0f} s{_why(why)}"
            if not go_on():
                return "the wait for the autopilot to allow arming was stopped"
            if now >= next_log + log_every_s:
                next_log = now
                log.info("still waiting for the autopilot to allow arming (%.0f s of %.0f s)%s",
                         now - start, deadline - start, _why(why))
            time.sleep(0.05)
        log.info("the autopilot allows arming after %.1f s", time.monotonic() - start)
        return ""


def _why(why: Callable[[], str]) -> str:
    text = why()
    return f": {text}" if text else ""
