"""What the autopilot says, as the vehicle bridge keeps it: a mixin of ``VehicleBridge``.

Every message the link thread hands over (``_on_message``, which must stay short and never
block) updates the telemetry snapshot in PX4's local NED (position, velocity, attitude, home,
range, battery, mission progress, PX4's own texts); ``status()`` reads it out in field ENU as
one ``VehicleStatus`` and ``_emit_progress`` gives that to the node's callbacks. The snapshot's
attributes are set in ``VehicleBridge.__init__``.
"""

from __future__ import annotations

import logging
import math
import time

from .autopilot_reports import AutopilotReports, log_report
from .bridge_state import BridgeState
from .bridge_types import VehicleStatus
from .frames import GeoPoint, LocalFrameLink, attitude_enu_from_px4_euler, yaw_ned_to_enu
from .height import range_height
from .px4 import MAV_MODE_FLAG_SAFETY_ARMED, mode_name

log = logging.getLogger("skypilot.mavlink.bridge")
S = BridgeState
Ned = tuple[float, float, float]


class BridgeTelemetry:
    """The telemetry snapshot and the status read from it, for ``VehicleBridge``."""

    # declared for the type checker (set in VehicleBridge.__init__, updated here)
    _armed: bool
    _custom_mode: int
    _mode_current: bool
    _pos_ned: Ned | None
    _vel_ned: Ned
    _yaw_ned: float
    _att: tuple[float, float, float, float]
    _battery: tuple[float, float]
    _landed_state: int
    _range: float
    _global_alt: float
    _global_latlon: tuple[float, float] | None = None  # GLOBAL_POSITION_INT's (deg): the home's check
    _home_agreed = False  # a home has agreed with the global position (the field's origin may be fixed)
    _first_home: GeoPoint | None
    _home: GeoPoint | None
    _home_ned: Ned
    _home_count: int
    _home_heard_at: float
    _frame: LocalFrameLink | None
    _statustext: str
    _cells_reached: int

    def _on_message(self, msg) -> None:  # link thread: keep short, never block
        t = msg.get_type()
        if t == "HEARTBEAT":
            self._armed = bool(msg.base_mode & MAV_MODE_FLAG_SAFETY_ARMED)
            was, self._custom_mode = self._custom_mode, msg.custom_mode
            # a mode from before a link loss is history, not a transition seen now
            if (self._mode_current and mode_name(was) == "OFFBOARD"
                    and mode_name(msg.custom_mode) != "OFFBOARD"):
                self._left_offboard(mode_name(msg.custom_mode))
            self._mode_current = True
        elif t == "LOCAL_POSITION_NED":
            if not (math.isfinite(msg.x) and math.isfinite(msg.y)):
                return  # no position: a NaN would pass every "farther than" check downstream
            self._pos_ned = (msg.x, msg.y, msg.z)
            self.vision.track.add(time.time(), msg.y, msg.x, msg.vy, msg.vx)  # ENU; the pose clock is wall-clock
            self._vel_ned = (msg.vx, msg.vy, msg.vz)
            if not self._armed:  # standing: every move is the estimator's own
                self.estimate.on_position(msg.x, msg.y, speed_m_s=math.hypot(msg.vx, msg.vy))
            self._check_breach()
        elif t == "ATTITUDE":
            self._yaw_ned = msg.yaw
            self._att = attitude_enu_from_px4_euler(msg.roll, msg.pitch, msg.yaw)
        elif t == "GLOBAL_POSITION_INT":
            self._global_alt = msg.alt / 1000.0
            self._global_heard.heard(time.monotonic())
            self._global_latlon = (msg.lat * 1e-7, msg.lon * 1e-7)
            self._check_home()
        elif t == "HOME_POSITION":
            self._home_count += 1
            self._home_heard_at = time.monotonic()
            home = GeoPoint.from_e7(msg.latitude, msg.longitude, msg.altitude / 1000.0)
            if home != self._home or (msg.x, msg.y, msg.z) != self._home_ned:
                old_home = self._home
                with self._lock:
                    self._home, self._home_ned = home, (msg.x, msg.y, msg.z)
                    self._frame = self._link_frame(home, self._home_ned)
                origin = self._frame.field.geo_origin
                # PX4 re-sends a home that wanders with its estimate before arming: log moves
                moved = old_home is None or abs(home.alt_m - old_home.alt_m) > 0.3 \
                    or abs(home.lat_deg - old_home.lat_deg) + abs(home.lon_deg - old_home.lon_deg) > 2e-6
                (log.info if moved else log.debug)(
                    "home %.7f, %.7f, %.1f m AMSL; field origin %.7f, %.7f",
                    home.lat_deg, home.lon_deg, home.alt_m, origin.lat_deg, origin.lon_deg)
                self._check_home()
        elif t == "ESTIMATOR_STATUS":
            self.estimate.on_estimator_status(msg.flags)
        elif t == "GPS_GLOBAL_ORIGIN":
            self._on_global_origin(msg)
        elif t == "EXTENDED_SYS_STATE":
            self._landed_state = msg.landed_state
        elif t == "DISTANCE_SENSOR":
            self._range = range_height(msg)
            self._range_heard.heard(time.monotonic())
        elif t == "SYS_STATUS":
            self.readiness.on_sys_status(msg)
            remaining = msg.battery_remaining / 100.0 if msg.battery_remaining >= 0 else math.nan
            self._battery = (remaining, msg.voltage_battery / 1000.0
                             if msg.voltage_battery != 65535 else math.nan)
        elif t in ("MISSION_CURRENT", "MISSION_ITEM_REACHED"):
            if self.progress.on_message(msg) and self.config.link_mode == "mission":
                if t == "MISSION_ITEM_REACHED":
                    self._item_reached(msg.seq)
                if t == "MISSION_ITEM_REACHED":
                    log.info("mission item %d reached (%d cells)", msg.seq, self._cells_reached)
                    if self.progress.done and self._plan:
                        self._status = f"plan complete: {self._cells_reached} cells reached"
                self._emit_progress()
        elif t in AutopilotReports.TYPES:  # PX4's texts joined from chunks, its events decoded
            for report in self.autopilot_reports.feed(msg):
                self._statustext = log_report(report, log)


    def _check_home(self) -> None:
        """While disarmed: does the home place the vehicle where its own global position is?
        (``estimate.py``: PX4's first home, from GNSS before its local position, does not.)
        Armed, the home PX4 set at arming is its own and the vehicle's moves are real."""
        frame, ned, g = self._frame, self._pos_ned, self._global_latlon
        if frame is None or ned is None or g is None or self._armed:
            return
        x, y, _ = frame.local_ned_to_enu(*ned)
        gx, gy = frame.field.geo_to_enu(*g)
        was = self.estimate.home_agrees()
        self.estimate.on_home_offset(math.hypot(x - gx, y - gy))
        if self.estimate.home_agrees():
            self._home_agreed = True
        elif not self._home_agreed:
            self._first_home = None  # no field origin from it (none configured): the next home's
        if was != self.estimate.home_agrees():
            (log.warning if was else log.info)(
                "the home places the vehicle %.2f m from its global position (%s)", self.estimate.home_offset_m,
                "agrees" if not was else "PX4's home without a local part: its position is not used until it does")

    def _emit_progress(self) -> None:
        if self.on_progress:
            st = self.status()
            for cb in list(self.on_progress):
                try:
                    cb(st)
                except Exception:
                    log.exception("progress callback failed")

    def _px4_fuses_position(self) -> bool:
        return self.estimate.seen and self.estimate.aiding

    @property
    def attitude_heard(self) -> bool:
        """An ATTITUDE came from the autopilot (``status().attitude_enu`` is its, not the default)."""
        return math.isfinite(self._yaw_ned)

    def position_enu(self) -> tuple[float, float, float] | None:
        """The vehicle in field ENU; None without a home or a position, or while disarmed
        before the autopilot fuses a horizontal position (PX4's estimate then walks off by
        metres: ``estimate.py``)."""
        frame, ned = self._frame, self._pos_ned
        if frame is None or ned is None or (not self._armed and not self.estimate.valid()):
            return None
        return frame.local_ned_to_enu(*ned)

    def status(self) -> VehicleStatus:
        pos = self.position_enu()
        v = self._vel_ned
        vision = self.vision.report(time.monotonic())
        with self._lock:
            return VehicleStatus(
                connected=self.link.connected, armed=self._armed,
                flight_mode=mode_name(self._custom_mode) if self.link.connected or self._custom_mode else "",
                link_mode=self.config.link_mode,
                position_enu=pos if pos is not None else (math.nan,) * 3,
                velocity_enu=(v[1], v[0], -v[2]),
                heading_enu=yaw_ned_to_enu(self._yaw_ned) if math.isfinite(self._yaw_ned) else math.nan,
                attitude_enu=self._att, battery_remaining=self._battery[0],
                battery_voltage=self._battery[1],
                mission_current=self.progress.current if self.config.link_mode == "mission" else self._next_cell,
                mission_total=self.progress.total if self.config.link_mode == "mission" else len(self._plan),
                cells_reached=self._cells_reached, plan_cells=len(self._plan),
                # a plan told to stop is not active, though its thread may take a step to end;
                # nor is the walk to the cell's centre after a refused plan (REPLAN_HOLD: the
                # same thread, no plan; it said True for >1 s at load 10, cc38)
                plan_active=(self._fly_thread is not None and self._fly_thread.is_alive()
                             and not self._fly_stop.is_set() and self.machine.effective is not S.REPLAN_HOLD),
                holding=self.machine.holding or mode_name(self._custom_mode) == "AUTO.LOITER",
                home_known=self._frame is not None, status_text=self._status,
                replan_needed=self._replan_needed,
                last_statustext=self._statustext, param_warnings=self._param_warnings,
                stats=self.link.stats.as_dict(), state=self.machine.state.value,
                link_lost=self.machine.state is S.LINK_LOST,
                geofence_breach=self.machine.effective is S.BREACH,
                failsafe=self.machine.effective is S.FAILSAFE, fault=self._fault,
                field_problem=self.field_problem, field_pending=self.field_pending,
                stalled=self._stalled, height_source=self._height_source.describe()
                if self.height_checked.is_set() else "", flight_altitude_m=self.flight_altitude(),
                vision=vision[1], vision_level=vision[0])

    def _item_reached(self, seq: int) -> None:
        """Mission item ``seq`` reached (by PX4, or passed over by the bridge): every plan point
        of its leg counts, when it is a waypoint (``progress.numbers``; a DO item has none)."""
        with self._lock:
            self.progress.reached.add(seq)
            if (k := self.progress.numbers.waypoint(seq)) is not None:
                self.leg_progress.item_reached(k)
            self._cells_reached = self.leg_progress.count

