"""The vehicle bridge: everything the ``mavlink_bridge`` node does, without ROS.

It owns the link, keeps a telemetry snapshot in ENU, enforces the safety limits on every plan
and waypoint, and flies plans either as a PX4 mission (``link_mode = "mission"``: upload,
read back, AUTO.MISSION) or cell by cell in OFFBOARD (``link_mode = "offboard"``: stream
setpoints, wait for each cell, advance). Breach of the geofence or loss of the link stops the
plan and holds; a returning link is reported and the vehicle kept in hold until ``start()``.

Offboard plans are flown from the vehicle's own cell, whenever they arrive (mid-leg included):
the setpoint's walk toward the old target is frozen, the vehicle goes back to the centre of the
cell it is in, axis-aligned, and only then flies the plan, which must start at that cell or a
4-neighbour of it (``safety.reanchor_check``). A plan computed from a cell the vehicle has
already left is refused, the vehicle holds at the centre, and ``VehicleStatus.replan_needed``
says why (the node asks the planner for a new plan). So every commanded leg stays inside one
free cell or two 4-adjacent free cells of the plan, never across a corner.

Every action returns an ``Outcome`` (ok + a sentence saying what happened), which the node
turns into service responses and the CLI into exit codes.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

from ..validation import ValidationError, check_number
from .commands import CommandClient, CommandResult, CommandTimeouts
from .frames import (FieldFrame, GeoPoint, LocalFrameLink, attitude_enu_from_px4_euler,
                     yaw_ned_to_enu)
from .link import LinkConfig, MavLink
from .mission import (MissionClient, MissionItem, MissionProgress, MissionTimeouts,
                      missions_equal, waypoint_mission)
from .offboard import OffboardConfig, OffboardStreamer
from .params import SAFETY_PARAMS, check_safety_params, read_param
from .px4 import MAV_MODE_FLAG_SAFETY_ARMED, MAV_RESULT_TEMPORARILY_REJECTED, mode_name
from .safety import (BreachMonitor, Cell, PlanCheck, SafetyLimits, anchor_legs, check_cells,
                     check_points, reanchor_check, vehicle_cell)

log = logging.getLogger("skypilot.mavlink.bridge")

LINK_MODES = ("mission", "offboard")


@dataclass(frozen=True)
class Outcome:
    ok: bool
    message: str

    def __bool__(self) -> bool:
        return self.ok


@dataclass
class BridgeConfig:
    link: LinkConfig = field(default_factory=LinkConfig)
    link_mode: str = "mission"
    limits: SafetyLimits = field(default_factory=SafetyLimits)
    origin_lat: float = math.nan   # geodetic ENU origin of the field; NaN: use HOME_POSITION
    origin_lon: float = math.nan
    altitude_m: float = 0.8
    acceptance_radius_m: float = 0.3
    hold_s: float = 0.0
    mission: MissionTimeouts = field(default_factory=MissionTimeouts)
    commands: CommandTimeouts = field(default_factory=CommandTimeouts)
    offboard_rate_hz: float = 20.0
    offboard_warmup_s: float = 1.5
    verify_upload: bool = True     # read the mission back and compare before flying it
    param_check: str = "warn"      # "warn", "refuse" (arming) or "off"
    auto_start: bool = False       # fly a new plan at once when already airborne
    watchdog_s: float = 0.0        # > 0: heartbeats stop unless feed_watchdog() is called this often

    def validate(self) -> None:
        """Every setting checked at load (ValidationError, a ValueError, naming it)."""
        self.link.validate()
        self.limits.validate()
        self.mission.validate()
        self.commands.validate()
        OffboardConfig(self.offboard_rate_hz, self.offboard_warmup_s,
                       self.limits.max_speed_m_s).validate()
        if self.link_mode not in LINK_MODES:
            raise ValueError(f"link_mode must be one of {LINK_MODES}, got {self.link_mode!r}")
        if self.param_check not in ("warn", "refuse", "off"):
            raise ValueError("param_check must be warn, refuse or off")
        check_number("acceptance_radius_m", self.acceptance_radius_m, 0.0,
                     self.limits.resolution / 2, lo_open=True)  # at most half a cell
        check_number("altitude_m", self.altitude_m, self.limits.min_altitude_m,
                     self.limits.max_altitude_m)
        check_number("hold_s", self.hold_s, 0.0, 3600.0)
        check_number("watchdog_s", self.watchdog_s, 0.0, 600.0)
        # NaN (both) means "the field origin is PX4's HOME_POSITION"; anything else is a place
        lat, lon = self.origin_lat, self.origin_lon
        if isinstance(lat, float) and isinstance(lon, float) and math.isnan(lat) and math.isnan(lon):
            return
        if isinstance(lat, float) and math.isnan(lat) or isinstance(lon, float) and math.isnan(lon):
            raise ValidationError("origin_lat and origin_lon must both be set, or both NaN "
                                  "(use HOME_POSITION)")
        check_number("origin_lat", lat, -90.0, 90.0)
        check_number("origin_lon", lon, -180.0, 180.0)


@dataclass(frozen=True)
class VehicleStatus:
    """A snapshot for the node to publish; positions in field ENU metres."""

    connected: bool = False
    armed: bool = False
    flight_mode: str = ""
    link_mode: str = ""
    position_enu: tuple[float, float, float] = (math.nan, math.nan, math.nan)
    velocity_enu: tuple[float, float, float] = (0.0, 0.0, 0.0)
    heading_enu: float = math.nan
    attitude_enu: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)  # w, x, y, z (FLU)
    battery_remaining: float = math.nan  # fraction 0..1
    battery_voltage: float = math.nan
    mission_current: int = 0
    mission_total: int = 0
    cells_reached: int = 0
    plan_cells: int = 0
    plan_active: bool = False
    holding: bool = False
    home_known: bool = False
    status_text: str = ""
    replan_needed: str = ""   # why the last offboard plan was refused at the vehicle's cell
    last_statustext: str = ""
    param_warnings: tuple[str, ...] = ()
    stats: dict = field(default_factory=dict)


class VehicleBridge:
    def __init__(self, config: BridgeConfig) -> None:
        config.validate()
        self.config = config
        self.link = MavLink(config.link)
        self.commands = CommandClient(self.link, config.commands)
        self.missions = MissionClient(self.link, config.mission, self.commands)
        self.offboard = OffboardStreamer(self.link, OffboardConfig(
            config.offboard_rate_hz, config.offboard_warmup_s, config.limits.max_speed_m_s))
        self.breach = BreachMonitor(config.limits)
        self.progress = MissionProgress()
        self._lock = threading.RLock()
        self._pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="bridge-react")
        self._frame: LocalFrameLink | None = None
        self._home: GeoPoint | None = None
        self._armed = False
        self._custom_mode = 0
        self._mode_current = False  # _custom_mode came from a HEARTBEAT since the link was last up
        self._pos_ned: tuple[float, float, float] | None = None
        self._vel_ned = (0.0, 0.0, 0.0)
        self._yaw_ned = math.nan
        self._att = (1.0, 0.0, 0.0, 0.0)
        self._battery = (math.nan, math.nan)
        self._status = "starting"
        self._statustext = ""
        self._param_warnings: tuple[str, ...] = ()
        self._plan: list[tuple[float, float]] = []   # ENU targets of the accepted plan
        self._plan_cells: list[Cell] = []             # the cell of each target
        self._replan_needed = ""
        self._holding_for_plan = False
        self._next_cell = 0
        self._cells_reached = 0
        self._uploaded: list[MissionItem] = []
        self._fly_thread: threading.Thread | None = None
        self._fly_stop = threading.Event()
        self._paused = False
        self._was_lost = False
        self._flying_wanted = False  # start() was called and nothing has stopped it since
        self.on_progress: list[Callable[[VehicleStatus], None]] = []
        self.link.add_handler(self._on_message)
        self.link.on_connection_change.append(self._on_connection)
        self._fed = time.monotonic()
        if config.watchdog_s > 0:
            # our HEARTBEAT says "the companion is alive": only while its owner (the node's
            # executor) is, so a wedged ROS graph shows on the autopilot side as a lost companion
            self.link.health_check = lambda: time.monotonic() - self._fed < config.watchdog_s

    # --- lifecycle ---
    def open(self) -> "VehicleBridge":
        """Open the link (the thread starts; discovery and checks follow on connect)."""
        self.link.start()
        return self

    def close(self) -> None:
        self._stop_flying()
        self.offboard.stop()
        self._pool.shutdown(wait=False, cancel_futures=True)
        self.link.close()

    def __enter__(self) -> "VehicleBridge":
        return self.open()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def feed_watchdog(self) -> None:
        self._fed = time.monotonic()

    def wait_ready(self, timeout_s: float) -> bool:
        """Connected and HOME_POSITION known (needed to place anything)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.link.connected and self._frame is not None and self._pos_ned is not None:
                return True
            time.sleep(0.02)
        return False

    # --- telemetry ---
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
            self._pos_ned = (msg.x, msg.y, msg.z)
            self._vel_ned = (msg.vx, msg.vy, msg.vz)
            self._check_breach()
        elif t == "ATTITUDE":
            self._yaw_ned = msg.yaw
            self._att = attitude_enu_from_px4_euler(msg.roll, msg.pitch, msg.yaw)
        elif t == "HOME_POSITION":
            home = GeoPoint.from_e7(msg.latitude, msg.longitude, msg.altitude / 1000.0)
            if home != self._home:
                self._home = home
                origin = home if math.isnan(self.config.origin_lat) else GeoPoint(
                    self.config.origin_lat, self.config.origin_lon, home.alt_m)
                field_frame = FieldFrame(origin, self.config.limits.resolution,
                                         self.config.limits.origin)
                self._frame = LocalFrameLink(field_frame, home, (msg.x, msg.y, msg.z))
                log.info("home %.7f, %.7f, %.1f m AMSL; field origin %.7f, %.7f",
                         home.lat_deg, home.lon_deg, home.alt_m, origin.lat_deg, origin.lon_deg)
        elif t == "SYS_STATUS":
            remaining = msg.battery_remaining / 100.0 if msg.battery_remaining >= 0 else math.nan
            self._battery = (remaining, msg.voltage_battery / 1000.0
                             if msg.voltage_battery != 65535 else math.nan)
        elif t in ("MISSION_CURRENT", "MISSION_ITEM_REACHED"):
            if self.progress.on_message(msg) and self.config.link_mode == "mission":
                with self._lock:
                    self._cells_reached = self.progress.cells_reached
                if t == "MISSION_ITEM_REACHED":
                    log.info("mission item %d reached (%d cells)", msg.seq, self._cells_reached)
                    if self.progress.done and self._plan:
                        self._status = f"plan complete: {self._cells_reached} cells reached"
                self._emit_progress()
        elif t == "STATUSTEXT":
            text = msg.text if isinstance(msg.text, str) else msg.text.decode("utf-8", "replace")
            self._statustext = text.rstrip("\x00")
            log.info("PX4: %s", self._statustext)

    def _left_offboard(self, mode: str) -> None:
        """PX4 left OFFBOARD on its own (offboard-loss failsafe, a pilot, a GCS) while we were
        flying a plan: say so (the node turns /diagnostics WARN), stop streaming, and hold
        the plan until ``start()``; "flying ... in OFFBOARD" would be a lie from here on."""
        flying = (self._fly_thread is not None and self._fly_thread.is_alive()
                  and not self._fly_stop.is_set())
        # every mode change of ours (hold, land, RTL, breach, plan complete) first stops the
        # plan and the stream; one that finds either still running came from elsewhere
        if self.config.link_mode != "offboard" or not (flying or self.offboard.streaming):
            return
        self._status = (f"PX4 left OFFBOARD for {mode} while the bridge was flying (failsafe, "
                        "pilot or GCS): plan paused; call start to resume")
        self._paused = True
        self._flying_wanted = False
        self._fly_stop.set()
        self._pool.submit(self.offboard.stop)
        log.warning(self._status)
        self._pool.submit(self._emit_progress)

    def _emit_progress(self) -> None:
        if self.on_progress:
            st = self.status()
            for cb in list(self.on_progress):
                try:
                    cb(st)
                except Exception:
                    log.exception("progress callback failed")

    def position_enu(self) -> tuple[float, float, float] | None:
        frame, ned = self._frame, self._pos_ned
        if frame is None or ned is None:
            return None
        return frame.local_ned_to_enu(*ned)

    def status(self) -> VehicleStatus:
        pos = self.position_enu()
        v = self._vel_ned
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
                plan_active=self._fly_thread is not None and self._fly_thread.is_alive(),
                holding=self._paused or mode_name(self._custom_mode) == "AUTO.LOITER",
                home_known=self._frame is not None, status_text=self._status,
                replan_needed=self._replan_needed,
                last_statustext=self._statustext, param_warnings=self._param_warnings,
                stats=self.link.stats.as_dict())

    # --- link events ---
    def _on_connection(self, up: bool) -> None:
        if not up:
            self._was_lost = True
            self._mode_current = False
            if self.config.link_mode == "offboard":
                # our setpoints cannot arrive: stop, and let PX4's offboard-loss failsafe hold
                with self._lock:
                    flying = self._fly_thread is not None and self._fly_thread.is_alive()
                    self._paused = self._paused or flying or self.offboard.streaming
                self._flying_wanted = False
                self._fly_stop.set()
                self._pool.submit(self.offboard.stop)
                self._status = "link lost: plan paused; PX4 holds on its offboard-loss failsafe"
            else:
                # the uploaded mission passed the geofence check; PX4 flies on, or acts per NAV_DLL_ACT
                self._status = "link lost: PX4 continues the checked mission (or acts per NAV_DLL_ACT)"
            log.warning(self._status)
            self._emit_progress()
        else:
            self._pool.submit(self._after_connect)

    def _after_connect(self) -> None:
        self.commands.request_message(242)  # HOME_POSITION (PX4 also streams it)
        if self.config.param_check != "off" and not self._param_warnings:
            values = {name: read_param(self.link, name) for name in SAFETY_PARAMS}
            self._param_warnings = tuple(check_safety_params(values))
            for w in self._param_warnings:
                log.warning("PX4 parameter check: %s", w)
        if self._was_lost:
            if self._paused and self._armed:
                res = self.commands.set_mode("hold")
                self._status = ("link restored: holding; call start to resume"
                                if res.ok else f"link restored; hold failed: {res.describe()}")
            else:
                self._status = "link restored"
            if self._uploaded:  # the mission may have changed while we were away
                result, items = self.missions.download()
                if result.ok and not missions_equal(items, self._uploaded):
                    self._status += "; mission on vehicle differs from ours"
                    log.warning("mission on vehicle differs from the one uploaded")
            log.warning(self._status)
            self._emit_progress()
        else:
            self._status = "connected"

    # --- safety ---
    def _check_breach(self) -> None:
        if not self._armed:
            return
        pos = self.position_enu()
        if pos is None:
            return
        action = self.breach.update(*pos)
        if action is not None:
            log.error("geofence breach: %s -> %s", self.breach.reason, action)
            self._status = f"geofence breach: {self.breach.reason}; {action}"
            self._paused = True
            self._flying_wanted = False
            self._fly_stop.set()
            self._pool.submit(self._react, action)

    def _react(self, action: str) -> None:
        self.offboard.stop()
        self.commands.set_mode(action)

    def check_plan(self, cells: Sequence[tuple[int, int]],
                   altitude_m: float | None = None) -> PlanCheck:
        return check_cells(self.config.limits, list(cells),
                           self.config.altitude_m if altitude_m is None else altitude_m)

    # --- plans ---
    def submit_plan(self, cells: Sequence[tuple[int, int]]) -> Outcome:
        """Validate a whole cell plan; nothing is sent unless every cell passes."""
        cells = [(int(c[0]), int(c[1])) for c in cells]
        if (refused := self._refusal(self.check_plan(cells), "plan")) is not None:
            return refused
        frame = self._frame.field
        targets = [frame.cell_to_enu(c) for c in cells]
        return self._accept_targets(targets, cells, f"{len(cells)} cells")

    def submit_points(self, points: Sequence[tuple[float, float]]) -> Outcome:
        """Validate a whole plan of ENU points (``PathPlan.waypoints``: from the start cell,
        cell centres plus sub-cell sweeps); steps longer than one cell are refused like cell
        jumps. Nothing is sent unless all pass. In offboard the first point must lie in the
        vehicle's cell or a 4-neighbour of it, as a cell plan's first cell must.

        What keeps the legs between points clear of obstacles is the planner, not this check
        (the bridge has no map): ``skypilot.session.plan_waypoints`` puts consecutive points in
        the same cell or in two 4-adjacent cells of a walk that passed the validator (centres of
        that walk, and ``planners.mission.oriented_sweep``'s k x k sweeps inside one focus cell),
        so each leg lies in the rectangle of at most two free cells."""
        pts = [(float(x), float(y)) for x, y in points]
        step = self.config.limits.resolution * (1.0 + 1e-6)
        check = check_points(self.config.limits, pts, self.config.altitude_m, max_step_m=step)
        if (refused := self._refusal(check, "plan")) is not None:
            return refused
        return self._accept_targets(pts, self._cells_of(pts), f"{len(pts)} waypoints")

    def submit_waypoint(self, x: float, y: float) -> Outcome:
        check = check_points(self.config.limits, [(x, y)], self.config.altitude_m)
        if (refused := self._refusal(check, "waypoint")) is not None:
            return refused
        return self._accept_targets([(x, y)], self._cells_of([(x, y)]),
                                    f"waypoint ({x:.2f}, {y:.2f})")

    def _cells_of(self, points: Sequence[tuple[float, float]]) -> list[Cell]:
        frame = self._frame.field
        return [frame.enu_to_cell(x, y) for x, y in points]

    def _refusal(self, check: PlanCheck, what: str) -> Outcome | None:
        """Why ``what`` cannot be flown (a failed safety check, no home yet), or None."""
        if not check.ok:
            log.warning(check.message)
            self._status = check.message
            return Outcome(False, check.message)
        if self._frame is None:
            return Outcome(False, f"{what} refused: no HOME_POSITION from the vehicle yet")
        return None

    def _accept_targets(self, targets: list[tuple[float, float]], cells: list[Cell],
                        what: str) -> Outcome:
        assert self._frame is not None
        was_flying = self._fly_thread is not None and self._fly_thread.is_alive()
        self._replan_needed = ""  # a new plan answers the last refusal (or is refused anew)
        if self.config.link_mode == "mission":
            frame = self._frame.field
            anchored = self._mission_anchor(targets, cells)
            if isinstance(anchored, Outcome):
                return anchored
            targets, cells, n_anchor = anchored
            items = waypoint_mission([frame.enu_to_geo(x, y) for x, y in targets],
                                     self.config.altitude_m, self.config.acceptance_radius_m,
                                     self.config.hold_s, self.config.limits.max_speed_m_s)
            result = self.missions.upload(items)
            if not result.ok:
                self._status = f"mission upload failed: {result.message}"
                return Outcome(False, self._status)
            if self.config.verify_upload:
                got_result, got = self.missions.download()
                if not got_result.ok or not missions_equal(got, items):
                    self._status = f"mission read-back mismatch ({got_result.message})"
                    return Outcome(False, self._status)
            with self._lock:
                self._uploaded = items
                self._plan, self._plan_cells = targets, cells
                self._cells_reached = 0
                # DO_CHANGE_SPEED, then the anchor (the vehicle's cell centre), then the plan
                self.progress.reset(len(items), first_waypoint_seq=1 + n_anchor)
            self._status = (f"mission of {what} uploaded ({len(items)} items, "
                            f"{result.elapsed_s:.2f} s{', verified' if self.config.verify_upload else ''})")
            log.info(self._status)
            if self._flying_wanted or (self.config.auto_start and self._armed):
                return self.start()  # receding horizon: the new plan replaces the old in flight
            return Outcome(True, self._status)
        # offboard: keep the targets; fly them now if we were flying, else on start() (which
        # re-anchors at the vehicle's cell and may still refuse them)
        self._stop_flying()
        with self._lock:
            self._plan, self._plan_cells = targets, cells
            self._next_cell = 0
            self._cells_reached = 0
        self._status = f"plan of {what} accepted for offboard"
        log.info(self._status)
        if was_flying or self._flying_wanted or (self.config.auto_start and self._armed):
            return self.start()
        return Outcome(True, self._status)

    def _mission_anchor(self, targets: list[tuple[float, float]], cells: list[Cell]
                        ) -> tuple[list[tuple[float, float]], list[Cell], int] | Outcome:
        """Mission mode: PX4 flies from wherever the vehicle is straight to the first item, so
        the mission starts with the centre of the vehicle's cell (a leg inside that cell) and
        the plan must start at or next to that cell (``reanchor_check``). If the vehicle moves
        on into the old plan's next cell during the upload, the leg back to the centre still
        lies in the rectangle of two 4-adjacent free cells. A refused plan leaves the mission in
        flight (validated and anchored when it was accepted) and says a replan is needed.
        Returns (targets, cells, anchor items), or the refusal. No position yet: as given."""
        pos = self.position_enu()
        if pos is None:
            return targets, cells, 0
        frame = self._frame.field
        cell = vehicle_cell(self.config.limits, pos[0], pos[1])
        if cell is None:
            reason = f"vehicle at ({pos[0]:.2f}, {pos[1]:.2f}) m is not in a cell of the field"
        else:
            reason = reanchor_check(cells, cell)
        if reason is not None:
            self._replan_needed = reason
            self._status = f"plan refused: {reason}; the mission in flight carries on; replan needed"
            log.warning(self._status)
            self._emit_progress()
            return Outcome(False, self._status)
        assert cell is not None
        centre = frame.cell_to_enu(cell)
        if cells and cells[0] == cell and math.dist(targets[0], centre) < 1e-6:
            return targets, cells, 0  # the plan starts with the anchor itself
        return [centre, *targets], [cell, *cells], 1

    # --- commands ---
    def _cmd(self, res: CommandResult, what: str) -> Outcome:
        text = f"{what}: {res.result_name}"
        if res.status_text:
            text += f" ({' | '.join(res.status_text)})"
        self._status = text
        return Outcome(res.ok, text)

    def _need_link(self) -> Outcome | None:
        if not self.link.connected:
            return Outcome(False, "no link to the autopilot")
        return None

    def _engage_offboard(self, hold_ned: tuple[float, float, float] | None = None) -> Outcome:
        """Stream setpoints (at the current position), wait warmup_s, switch to OFFBOARD."""
        if self._pos_ned is None:
            return Outcome(False, "offboard refused: no position from the vehicle yet")
        if mode_name(self._custom_mode) == "OFFBOARD" and self.offboard.streaming:
            return Outcome(True, "already in OFFBOARD")
        start_at = hold_ned or self._pos_ned
        yaw = self._yaw_ned if math.isfinite(self._yaw_ned) else 0.0
        if not self.offboard.streaming:
            self.offboard.start(start_at, yaw)
        wait = self.config.offboard_warmup_s - self.offboard.streaming_for_s
        if wait > 0:
            time.sleep(wait)  # PX4 wants proof of life before it accepts OFFBOARD
        res = self.commands.set_mode("offboard")
        if res.result == MAV_RESULT_TEMPORARILY_REJECTED and self.link.connected:
            # PX4 has not seen enough of the stream yet (link latency, a busy companion): one
            # more warm-up, then ask again; a second refusal stands
            time.sleep(self.config.offboard_warmup_s / 2)
            res = self.commands.set_mode("offboard")
        if not res.ok:
            self.offboard.stop()
        return self._cmd(res, "OFFBOARD")

    def arm(self) -> Outcome:
        if (bad := self._need_link()) is not None:
            return bad
        if self.config.param_check == "refuse" and self._param_warnings:
            return Outcome(False, "arming refused by param_check: " + "; ".join(self._param_warnings))
        if self.config.link_mode == "offboard":
            engaged = self._engage_offboard()
            if not engaged:
                return engaged
        res = self.commands.arm(True)
        return self._cmd(res, "arm")

    def disarm(self) -> Outcome:
        res = self.commands.arm(False)
        if res.ok:
            self.offboard.stop()
        return self._cmd(res, "disarm")

    def takeoff(self, altitude_m: float) -> Outcome:
        lim = self.config.limits
        if not (math.isfinite(altitude_m) and lim.min_altitude_m <= altitude_m <= lim.max_altitude_m):
            return Outcome(False, f"takeoff refused: {altitude_m} m outside "
                                  f"[{lim.min_altitude_m}, {lim.max_altitude_m}] m")
        if (bad := self._need_link()) is not None:
            return bad
        if self._frame is None or self._home is None or self._pos_ned is None:
            return Outcome(False, "takeoff refused: no HOME_POSITION yet")
        if self.config.link_mode == "offboard":
            armed = self.arm() if not self._armed else Outcome(True, "armed")
            if not armed:
                return armed
            n, e, _ = self._pos_ned
            self.offboard.set_target((n, e, self._frame.home_ned[2] - altitude_m))
            self._paused = False
            self._status = f"taking off to {altitude_m:.2f} m in OFFBOARD"
            return Outcome(True, self._status)
        if not self._armed:
            armed = self.arm()
            if not armed:
                return armed
        return self._cmd(self.commands.takeoff(self._home.alt_m + altitude_m),
                         f"takeoff to {altitude_m:.2f} m")

    def _stop_and_set_mode(self, mode: str, label: str) -> Outcome:
        """Stop flying the plan (and the setpoint stream), then hand PX4 a mode of its own."""
        self._paused = True
        self._flying_wanted = False
        self._replan_needed = ""
        self._stop_flying()
        self.offboard.stop()
        return self._cmd(self.commands.set_mode(mode), label)

    def hold(self) -> Outcome:
        return self._stop_and_set_mode("hold", "hold")

    def land(self) -> Outcome:
        return self._stop_and_set_mode("land", "land")

    def rtl(self) -> Outcome:
        return self._stop_and_set_mode("rtl", "RTL")

    def clear_mission(self) -> Outcome:
        self._flying_wanted = False
        self._replan_needed = ""
        self._stop_flying()
        with self._lock:
            self._plan, self._plan_cells, self._uploaded, self._next_cell = [], [], [], 0
        result = self.missions.clear()
        self._status = f"clear mission: {result.message}"
        return Outcome(result.ok, self._status)

    def start(self) -> Outcome:
        """Fly the accepted plan (resume from the next unreached cell after a hold); later
        plans then fly as they arrive, until hold, land, RTL, clear, breach or link loss.
        In offboard the plan is flown from the centre of the vehicle's cell; one that does not
        start there or next to it is refused (``replan_needed``) and, while flying plans, the
        vehicle holds at that centre for the next one."""
        self._replan_needed = ""
        self._holding_for_plan = False
        out = self._start()
        if self._holding_for_plan:
            self._flying_wanted = True  # holding in OFFBOARD: the replan flies as it arrives
        elif out.ok or not self._replan_needed:
            # any other refusal at the vehicle's cell keeps flying_wanted as it was: between
            # plans in flight the replan flies as it arrives; on the ground nothing starts
            self._flying_wanted = out.ok
        return out

    def _start(self) -> Outcome:
        if (bad := self._need_link()) is not None:
            return bad
        if not self._plan:
            return Outcome(False, "start refused: no accepted plan")
        self._paused = False
        self.breach.breach_since = None
        if self.config.link_mode == "mission":
            # arm first (in hold on the ground), then Mission: older PX4 releases only engage
            # Mission when armed, newer ones accept either order
            was_armed = self._armed
            if not was_armed:
                armed = self.arm()
                if not armed:
                    return armed
            mode = self._cmd(self.commands.set_mode("mission"), "AUTO.MISSION")
            if not mode:
                if not was_armed:
                    self.commands.arm(False)  # do not leave it armed on the ground
                return mode
            self._status = f"flying mission of {len(self._plan)} cells"
            return Outcome(True, self._status)
        if self._frame is None:
            return Outcome(False, "start refused: no HOME_POSITION yet")
        self._stop_flying()
        anchor = self._freeze_at_vehicle_cell()
        if anchor is None:
            pos = self.position_enu()
            where = "no position yet" if pos is None else f"at ({pos[0]:.2f}, {pos[1]:.2f}) m"
            return Outcome(False, f"start refused: vehicle {where}, not in a cell of the field")
        in_offboard = (self._armed and mode_name(self._custom_mode) == "OFFBOARD"
                       and self.offboard.streaming)
        reason = (reanchor_check(self._plan_cells[self._next_cell:], anchor)
                  if self._next_cell < len(self._plan) else None)
        if reason is not None:
            return self._refuse_at_cell(anchor, reason, hold=in_offboard)
        if not in_offboard:
            engaged = self.arm() if not self._armed else self._engage_offboard()
            if not engaged:
                return engaged
        self._fly_stop.clear()
        self._fly_thread = threading.Thread(target=self._fly_offboard, args=(anchor,),
                                            name="offboard-plan", daemon=True)
        self._fly_thread.start()
        self._status = (f"flying {len(self._plan) - self._next_cell} cells in OFFBOARD "
                        f"from cell ({anchor[0]}, {anchor[1]})")
        return Outcome(True, self._status)

    def _freeze_at_vehicle_cell(self) -> Cell | None:
        """End the setpoint's walk toward the old target and return the vehicle's cell (None:
        no position, or outside the field). The setpoint leads the vehicle: when it has already
        crossed into another cell, it is put back on the vehicle, so that the way to the centre
        (``anchor_legs``) is commanded from inside the vehicle's cell."""
        pos, ned = self.position_enu(), self._pos_ned
        if pos is None or ned is None:
            return None
        limits = self.config.limits
        cell = vehicle_cell(limits, pos[0], pos[1])
        sp = self.offboard.setpoint if self.offboard.streaming else None
        if sp is not None:
            sp_enu = self._frame.local_ned_to_enu(*sp)
            self.offboard.freeze(None if vehicle_cell(limits, sp_enu[0], sp_enu[1]) == cell
                                 else ned)
        return cell

    def _refuse_at_cell(self, anchor: Cell, reason: str, hold: bool) -> Outcome:
        """The plan does not start at or next to the vehicle's cell: drop it, hold at that
        cell's centre (in OFFBOARD) or where PX4 holds, and say a replan is needed."""
        with self._lock:
            self._plan, self._plan_cells, self._next_cell = [], [], 0
        self._replan_needed = reason
        self._paused = True
        cell = f"({anchor[0]}, {anchor[1]})"
        self._holding_for_plan = hold
        if hold:
            self._fly_stop.clear()
            self._fly_thread = threading.Thread(target=self._fly_offboard, args=(anchor, False),
                                                name="offboard-hold", daemon=True)
            self._fly_thread.start()
            then = f"holding at the centre of cell {cell}; replan needed"
        else:
            then = "nothing flown; replan needed"
        self._status = f"plan refused: {reason}; {then}"
        log.warning(self._status)
        self._emit_progress()
        return Outcome(False, self._status)

    def _stop_flying(self) -> None:
        self._fly_stop.set()
        t = self._fly_thread
        if t is not None and t is not threading.current_thread():
            t.join(timeout=2.0)
        self._fly_thread = None

    def _fly_offboard(self, anchor: Cell, fly_plan: bool = True) -> None:
        """Climb where we are, go back to the centre of ``anchor`` (the vehicle's cell) on
        axis-aligned legs inside it, then fly the plan cell by cell; ``fly_plan=False`` stops at
        the centre and holds there (the stream keeps the last setpoint)."""
        frame = self._frame
        assert frame is not None
        alt = self.config.altitude_m
        acc = self.config.acceptance_radius_m
        here = self._setpoint_enu() or self.position_enu()
        if here is None:
            return
        # climb where we are before the first cell
        pos = self.position_enu()
        if pos is not None and pos[2] < alt - 0.2:
            if not fly_plan:
                return  # a refused plan takes nothing off: hold where the freeze left it
            if not self._goto(frame, (here[0], here[1], alt), acc):
                return
        # re-anchor: the plan's first leg is axis-aligned only from the centre of this cell.
        # exact: the setpoint reaches each corner, so the streamed legs are the legs planned.
        centre = frame.field.cell_to_enu(anchor)
        for x, y in anchor_legs((here[0], here[1]), centre):
            if not self._goto(frame, (x, y, alt), acc, exact=True):
                return
        if not fly_plan:
            log.info("holding at the centre of cell (%d, %d)", *anchor)
            return
        with self._lock:
            # a plan that starts with this cell: its centre is where we are
            i = self._next_cell
            skip = (i < len(self._plan) and self._plan_cells[i] == anchor
                    and math.dist(self._plan[i], centre) < 1e-6)
            if skip:
                self._next_cell += 1
                self._cells_reached += 1
        if skip:
            self._emit_progress()
        while self._next_cell < len(self._plan):
            x, y = self._plan[self._next_cell]
            if not self._goto(frame, (x, y, alt), acc):
                return
            with self._lock:
                self._next_cell += 1
                self._cells_reached += 1
            self._emit_progress()
        self._status = f"plan complete: {self._cells_reached} cells reached; holding"
        log.info(self._status)
        self._paused = True
        self._fly_stop.set()  # the mode change below is ours, not PX4 leaving OFFBOARD
        self.offboard.stop()
        self.commands.set_mode("hold")
        self._emit_progress()

    def _setpoint_enu(self) -> tuple[float, float, float] | None:
        sp = self.offboard.setpoint if self.offboard.streaming else None
        return None if sp is None or self._frame is None else self._frame.local_ned_to_enu(*sp)

    def _goto(self, frame: LocalFrameLink, enu: tuple[float, float, float], acc: float,
              exact: bool = False) -> bool:
        """Stream toward ``enu`` until the vehicle is within ``acc`` of it (and, ``exact``, the
        setpoint is on it: the next leg then starts exactly there)."""
        target_ned = frame.enu_to_local_ned(*enu)
        self.offboard.set_target(target_ned)  # heading stays as it was when offboard began
        while not self._fly_stop.is_set():
            pos = self.position_enu()
            if pos is not None and math.hypot(pos[0] - enu[0], pos[1] - enu[1]) <= acc \
                    and abs(pos[2] - enu[2]) <= 0.3 \
                    and (not exact or self.offboard.setpoint == target_ned):
                return True
            self._fly_stop.wait(0.005)
        return False
