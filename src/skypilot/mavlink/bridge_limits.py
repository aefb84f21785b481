"""The height source and the geofence for ``VehicleBridge`` (a mixin): the altitude plans fly at,
every height the vehicle reports, and the breach check on each position with its reaction."""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

from ..silence import SilenceWatch
from .bridge_state import BridgeState
from .bridge_types import BridgeConfig
from .commands import CommandClient
from .height import AltitudeDecision, HeightSource, decide_altitude, read_height_params
from .link import MavLink
from .offboard import OffboardStreamer
from .safety import BreachMonitor

log = logging.getLogger("skypilot.mavlink.bridge")

S = BridgeState


class BridgeLimits:
    """Height and geofence, for ``VehicleBridge``."""

    # declared for the type checker (VehicleBridge.__init__ and the other mixins set them)
    config: BridgeConfig
    link: MavLink
    commands: CommandClient
    offboard: OffboardStreamer
    breach: BreachMonitor
    height_checked: threading.Event
    _height_source: HeightSource
    _range_heard: SilenceWatch
    _range: float
    _armed: bool
    _pool: ThreadPoolExecutor
    _command_lock: threading.RLock
    _status: str
    position_enu: Callable[[], tuple[float, float, float] | None]  # VehicleBridge's
    _preempt: Callable[[str], None]  # VehicleBridge's
    _go: Callable[[BridgeState, str], bool]  # VehicleBridge's

    # --- height ---
    def _check_height_source(self) -> None:
        """Read the autopilot's height reference (``height``) once per bridge; log the verdict."""
        if self.config.height_policy != "off":
            self._height_source = read_height_params(self.link)
        self.height_checked.set()
        decision = self._altitude_decision(self.config.altitude_m)
        log.info("%s; flight altitude %s", self._height_source.describe(),
                 f"{decision.altitude_m:.2f} m" if decision.altitude_m is not None else "refused")
        if decision.message:
            log.warning("altitude %.2f m %s", self.config.altitude_m, decision.message)

    def _altitude_decision(self, requested_m: float) -> AltitudeDecision:
        return decide_altitude(requested_m, self._height_source, self.config.safe_altitude_m,
                               self.config.height_policy)

    def flight_altitude(self) -> float:
        """The altitude plans fly at: ``altitude_m``, or raised to the safe minimum on an
        imprecise height source (a refused one stays as configured: take-off refuses it)."""
        decided = self._altitude_decision(self.config.altitude_m).altitude_m
        return self.config.altitude_m if decided is None else decided

    def heights(self) -> dict[str, float]:
        """Every height the vehicle reports, metres: the estimate (above home) and the range
        finder (above the ground, NaN when silent for 1 s of the link's served time, at most
        1 + ``GRACE_S`` s of wall-clock time)."""
        pos = self.position_enu()
        return {"estimate": pos[2] if pos is not None else math.nan,
                "range finder": math.nan if self._range_heard.silent(time.monotonic()) else self._range}

    # --- safety ---
    def _check_breach(self) -> None:
        if not self._armed:
            return
        pos = self.position_enu()
        if pos is None:
            return
        # the ceiling holds for every height the vehicle reports, not the estimate alone
        known = [h for h in self.heights().values() if math.isfinite(h)]
        action = self.breach.update(pos[0], pos[1], max(known) if known else pos[2])
        if action is not None:
            log.error("geofence breach: %s -> %s", self.breach.reason, action)
            self._status = f"geofence breach: {self.breach.reason}; {action}"
            self._preempt("a geofence breach")
            self._go(S.BREACH, f"{self.breach.reason}; {action}")
            self._pool.submit(self._react, action)

    def _react(self, action: str) -> None:
        with self._command_lock:  # after a start in progress has given up (it was preempted)
            self.offboard.stop()
            self.commands.set_mode(action)
