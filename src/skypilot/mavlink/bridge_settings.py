"""Settings of the vehicle bridge that change while it runs: the speed limit (a runtime
parameter of the node) and the field's geometry (the map's, which arrives after the bridge
starts). ``VehicleBridge`` (``skypilot.mavlink.bridge``) mixes this in.

Until the field is known (``field_pending``), or while the node finds its explicit field
parameters disagree with the map (``field_problem``, an error on /diagnostics), plans, take-offs
and starts are refused with the reason.
"""

from __future__ import annotations

import logging
import math
import threading
from dataclasses import replace

from ..validation import ValidationError
from .bridge_types import BridgeConfig, check_start_cell
from .frames import FieldFrame, GeoPoint, LocalFrameLink
from .offboard import OffboardConfig, OffboardStreamer
from .safety import BreachMonitor, SafetyLimits

log = logging.getLogger("skypilot.mavlink.bridge")


class BridgeSettings:
    """The speed limit and the field, for ``VehicleBridge``."""

    # declared for the type checker (VehicleBridge.__init__ sets them); no class defaults
    config: BridgeConfig
    breach: BreachMonitor
    offboard: OffboardStreamer
    _lock: threading.RLock
    _fly_thread: threading.Thread | None
    _home: GeoPoint | None
    _home_ned: tuple[float, float, float]
    _frame: LocalFrameLink | None
    _first_home: GeoPoint | None
    field_problem: str
    field_pending: str

    def set_max_speed(self, speed_m_s: float) -> None:
        """The speed limit for what is flown from now on: the offboard setpoint's walk at
        once, a mission's DO_CHANGE_SPEED from its next upload. ValidationError outside
        (0, MAX_SPEED_LIMIT_M_S]."""
        OffboardConfig(self.config.offboard_rate_hz, self.config.offboard_warmup_s,
                       speed_m_s).validate()
        with self._lock:
            self.config.limits = replace(self.config.limits, max_speed_m_s=float(speed_m_s))
            self.breach.limits = self.config.limits
            # the stream thread reads its config each tick: one assignment, never half a change
            self.offboard.config = replace(self.offboard.config, max_speed_m_s=float(speed_m_s))
        log.info("speed limit now %.2f m/s", speed_m_s)

    def field_geometry(self) -> tuple[int, int, float, tuple[float, float]]:
        lim = self.config.limits
        return lim.field_width, lim.field_height, lim.resolution, lim.origin

    def set_field(self, width: int, height: int, resolution: float,
                  origin: tuple[float, float]) -> None:
        """Adopt the field (the map's geometry): geofence, plan checks and the cell <-> ENU
        frame, and clear ``field_problem`` and ``field_pending``. ValidationError for a bad geometry, or for another
        one while a plan is flying (its cells would mean other places)."""
        limits = replace(self.config.limits, field_width=int(width), field_height=int(height),
                         resolution=float(resolution), origin=(float(origin[0]), float(origin[1])))
        limits.validate()
        check_start_cell(self.config.start_cell, limits)
        flying = self._fly_thread is not None and self._fly_thread.is_alive()
        if flying and self.field_geometry() != self._geometry_of(limits):
            raise ValidationError("the field cannot change while a plan is flying")
        with self._lock:
            self.config.limits = limits
            self.breach.limits = limits
            if self._home is not None:
                self._frame = self._link_frame(self._home, self._home_ned)
        self.field_problem = self.field_pending = ""
        log.info("field %dx%d cells of %g m, cell (0, 0) at (%g, %g) m", width, height,
                 resolution, *origin)

    @staticmethod
    def _geometry_of(lim: SafetyLimits) -> tuple[int, int, float, tuple[float, float]]:
        return lim.field_width, lim.field_height, lim.resolution, lim.origin

    def _link_frame(self, home: GeoPoint, home_ned: tuple[float, float, float]) -> LocalFrameLink:
        """The field's cells <-> PX4's local NED, through HOME_POSITION (and the configured
        geodetic origin, if any). Without one the field's origin is the first home heard, for
        good: PX4 re-sets home at arming, and the field must not move with it."""
        if not math.isnan(self.config.origin_lat):
            origin = GeoPoint(self.config.origin_lat, self.config.origin_lon, home.alt_m)
        else:
            if self._first_home is None:
                self._first_home = home
            origin = self._first_home
        field_frame = FieldFrame(origin, self.config.limits.resolution, self.config.limits.origin)
        return LocalFrameLink(field_frame, home, home_ned)
