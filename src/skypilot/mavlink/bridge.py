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

The code is split by responsibility: ``bridge_limits`` (the height source and the geofence), ``bridge_types`` (``Outcome``, ``BridgeConfig``,
``VehicleStatus``, re-exported here), ``bridge_plans`` (plan acceptance; ``bridge_plan_start``
its start, ``bridge_offboard_walk`` offboard flying; mixed into ``VehicleBridge``),
``bridge_state`` (the state machine: one ``BridgeState``, a table of allowed transitions, every
change logged "state A -> B (reason)"), ``bridge_telemetry`` (what PX4 says: the snapshot and
``status()``), ``bridge_link_events`` (link lost / restored, PX4 leaving OFFBOARD) and this module
(the bridge's own state, its lifecycle, and the commands: hold, land, RTL, clear, OFFBOARD).
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

from ..silence import SilenceWatch
from .autopilot_reports import AutopilotReports
from .bridge_landing import BridgeLanding
from .bridge_limits import BridgeLimits
from .bridge_link_events import BridgeLinkEvents
from .bridge_plans import BridgePlans
from .bridge_settings import BridgeSettings
from .bridge_state import BridgeState, BridgeStateMachine, settle
from .bridge_takeoff import BridgeFlightStart
from .bridge_telemetry import BridgeTelemetry
from .bridge_types import LINK_MODES, BridgeConfig, Outcome, VehicleStatus
from .bridge_vision import BridgeVision, VisionStream
from .bridge_watch import BridgeWatch
from .commands import CommandClient, CommandResult
from .estimate import EstimateWatch
from .frames import GeoPoint, LocalFrameLink
from .height import HeightSource
from .link import MavLink
from .mission import MissionClient, MissionItem, MissionProgress
from .mission_guard import LegGuard
from .mission_legs import LegProgress
from .mission_nudge import MissionNudge, NudgeConfig
from .mode_confirm import set_mode_confirmed
from .offboard import OffboardStreamer
from .own_hold import OwnHold
from .px4 import MAV_RESULT_TEMPORARILY_REJECTED, mode_name, px4_mode
from .readiness import ArmReadiness
from .safety import BreachMonitor, Cell
from .watchdog import MAV_LANDED_STATE_ON_GROUND, ProgressWatchdog

log = logging.getLogger("skypilot.mavlink.bridge")

__all__ = ["LINK_MODES", "BridgeConfig", "BridgeState", "Outcome", "VehicleBridge", "VehicleStatus"]
S = BridgeState
LANDED_STATE_LANDING = 4  # MAV_LANDED_STATE_LANDING: PX4 is coming down


class VehicleBridge(BridgeTelemetry, BridgeLinkEvents, BridgeFlightStart, BridgeWatch, BridgePlans, BridgeLanding,
                    BridgeSettings, BridgeVision, BridgeLimits):
    def __init__(self, config: BridgeConfig) -> None:
        config.validate()
        self.config = config
        self.link = MavLink(config.link)
        self.commands = CommandClient(self.link, config.commands)
        self.missions = MissionClient(self.link, config.mission, self.commands)
        self.offboard = OffboardStreamer(self.link, config.offboard_config())
        self.breach = BreachMonitor(config.limits)
        self.progress, self.leg_progress = MissionProgress(), LegProgress()  # items; plan points reached
        self._lock = threading.RLock()
        self._pool = ThreadPoolExecutor(max_workers=2, thread_name_prefix="bridge-react")
        self._frame: LocalFrameLink | None = None
        self._home: GeoPoint | None = None
        self._first_home: GeoPoint | None = None  # the field's origin when none is configured
        self._home_ned = (0.0, 0.0, 0.0)
        # why plans are refused (set by the node): the field disagrees with the map (an error),
        # or is not known yet (waiting for the map)
        self.field_problem = ""
        self.field_pending = ""
        self._armed = False
        self._custom_mode = 0
        self._mode_current = False  # _custom_mode came from a HEARTBEAT since the link was last up
        self._pos_ned: tuple[float, float, float] | None = None
        self._vel_ned = (0.0, 0.0, 0.0)
        self._yaw_ned = math.nan
        self._att = (1.0, 0.0, 0.0, 0.0)
        self._battery = (math.nan, math.nan)
        self._landed_state = 0               # EXTENDED_SYS_STATE (0: not reported)
        self._range, self._range_heard = math.nan, SilenceWatch(1.0, clock=self.link.clock)  # DISTANCE_SENSOR (m)
        self._home_count = 0                 # HOME_POSITION messages heard (PX4 re-sets it at arming)
        self._home_heard_at = 0.0            # monotonic time of the last HOME_POSITION
        self._global_alt, self._global_heard = math.nan, SilenceWatch(2.0, clock=self.link.clock)  # AMSL (m)
        self._armed_at = 0.0                 # monotonic time our last arm was accepted
        # SYS_STATUS: can the autopilot arm now? The localizer's pose to PX4 (bridge_vision.py)
        self.readiness, self.vision = ArmReadiness(), VisionStream()
        self.estimate, self._height_source = EstimateWatch(), HeightSource()  # settled on the ground?
        self.height_checked = threading.Event()  # the height parameters read (or not wanted)
        self._height_asked, self._height_warned = False, ""
        self.watchdog = ProgressWatchdog(config.progress, config.acceptance_radius_m + 0.05,
                                         config.limits.min_altitude_m / 2,
                                         settled_m=config.settle_radius_m + 0.05)
        self._stalled = ""                   # the watchdog's reason, until the next start
        # a mission item PX4 hovers short of: moved on by the bridge (mission_nudge.py)
        self.nudge = MissionNudge(NudgeConfig(config.limits.resolution, config.acceptance_radius_m,
                                              window_s=config.mission_nudge_s or 1.0))
        self.leg_guard = LegGuard(config.mission_leg_margin_m)  # off its leg: held, sent on
        self._guard_busy, self.own_hold = threading.Event(), OwnHold()  # a hold-and-resume runs; its hold
        self.accepted_target: tuple[float, float, float] | None = None  # arrived at (local NED)
        self._watch_stop = threading.Event()
        self._watch_thread: threading.Thread | None = None
        self.machine = BridgeStateMachine()  # holding / flying / link lost: bridge_state.py
        self._status_text = "starting"
        self._fault = False  # the status says a command, upload or hold failed
        self._statustext = ""
        self.autopilot_reports = AutopilotReports()  # what PX4 said (autopilot_reports.py)
        self._param_warnings: tuple[str, ...] = ()
        self.params_checked = config.param_check == "off"  # PX4's failsafe parameters read
        self._plan: list[tuple[float, float]] = []   # ENU targets of the accepted plan
        self._plan_cells: list[Cell] = []             # the cell of each target
        self._replan_needed = ""
        self._next_cell = self._cells_reached = 0  # the next plan point, and points reached
        self._uploaded: list[MissionItem] = []
        self._uploading = threading.Lock()  # held while a mission upload is in progress
        self._fly_thread: threading.Thread | None = None
        self.flying_run: tuple[tuple[float, float], int] | None = None  # offboard: the run flown
        self._fly_stop = threading.Event()
        # One command sequence at a time (start, takeoff, arm, the stops). A stop (hold, land,
        # RTL, clear, breach, failsafe, link loss) also bumps ``_stops`` at once, so a start or
        # a plan in progress gives up at its next step instead of flying on after it.
        self._command_lock = threading.RLock()
        self._stops = 0
        self._stopped_by = ""  # the last stop, for the refusal of what it overtook
        self.on_progress: list[Callable[[VehicleStatus], None]] = []
        self._fed = time.monotonic()
        self._wire_link(config.watchdog_s)

    def _wire_link(self, watchdog_s: float) -> None:
        """What the link tells the bridge, and what the bridge's HEARTBEAT says of its owner."""
        self.link.add_handler(self._on_message)
        self.link.add_handler(self.own_hold.on_message)  # PX4's reported mode: an event, not a poll
        self.link.on_connection_change.append(self._on_connection)
        if watchdog_s > 0:
            # our HEARTBEAT says "the companion is alive": only while its owner (the node's
            # executor) is, so a wedged ROS graph shows on the autopilot side as a lost companion
            self.link.health_check = lambda: time.monotonic() - self._fed < watchdog_s

    # --- state and status text ---
    @property
    def _status(self) -> str:
        return self._status_text

    @_status.setter
    def _status(self, text: str) -> None:
        self._status_text, self._fault = text, False

    def _fail(self, text: str) -> Outcome:
        """A failure the status should show as one (/diagnostics WARN while it stands)."""
        self._status_text, self._fault = text, True
        return Outcome(False, text)

    def _go(self, new: BridgeState, reason: str) -> bool:
        """Change state (``BridgeStateMachine.to``: logged, refused if not in the table)."""
        return self.machine.to(new, reason)

    def _preempt(self, label: str) -> None:
        """A stop: whatever began before it (a start, a plan arriving, a plan's last hold)
        gives up at its next step; the flying plan ends."""
        with self._lock:
            self._stops += 1
            self._stopped_by = label
            self._fly_stop.set()

    def _overtaken(self, since: int) -> Outcome | None:
        """A stop came after ``since`` (a value of ``_stops``): the refusal that says so."""
        if self._stops == since:
            return None
        return Outcome(False, f"start overtaken by {self._stopped_by}; nothing flown")

    def _go_unless_stopped(self, since: int, new: BridgeState, reason: str) -> bool:
        """``_go`` only if no stop came after ``since`` (atomic with ``_preempt``)."""
        with self._lock:
            return self._stops == since and self._go(new, reason)

    def _stop_wanting(self, reason: str) -> None:
        """Nothing flies on its own from here (clear, a refused start): held stays held."""
        if self.machine.flies_next_plan:
            self._go(settle(self.machine.holding, False), reason)

    # --- lifecycle ---
    def open(self) -> VehicleBridge:
        """Open the link (the thread starts; discovery and checks follow on connect)."""
        self.link.start()
        self._watch_thread = threading.Thread(target=self._watch, name="bridge-watchdog", daemon=True)
        self._watch_thread.start()
        return self

    def close(self) -> None:
        self._watch_stop.set()
        self._stop_flying()
        self.offboard.stop()
        self._pool.shutdown(wait=False, cancel_futures=True)
        self.link.close()

    def __enter__(self) -> VehicleBridge:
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

    # --- commands ---
    def _cmd(self, res: CommandResult, what: str) -> Outcome:
        text = f"{what}: {res.result_name}"
        if res.status_text:
            text += f" ({' | '.join(res.status_text)})"
        if not res.ok:
            return self._fail(text)
        self._status = text
        return Outcome(True, text)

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
        # a stream already running (warming up while PX4 was not ready to arm) restarts its
        # setpoint here: where the vehicle is now, never where the estimate said it was then
        self.offboard.start(start_at, yaw)
        wait = self.config.offboard_warmup_s - self.offboard.streaming_for_s
        if wait > 0:
            time.sleep(wait)  # PX4 wants proof of life before it accepts OFFBOARD
        res = self.commands.set_mode("offboard")
        for _ in range(3):
            # PX4 has not seen enough of the stream yet (link latency, a busy companion whose
            # 20 Hz stream thread starved past PX4's 0.5 s): ask again; the fourth refusal stands
            if res.result != MAV_RESULT_TEMPORARILY_REJECTED or not self.link.connected:
                break
            # a stream that runs but is not heard (seen on a loaded machine: alive for 3 s, "no
            # offboard signal") is replaced by a fresh one, warmed up again before asking
            log.warning("OFFBOARD refused for now (%s): restarting the setpoint stream",
                        " | ".join(res.status_text) or "no reason given")
            self.offboard.stop()
            self.offboard.start(self._pos_ned or start_at, yaw)
            time.sleep(self.config.offboard_warmup_s)
            res = self.commands.set_mode("offboard")
        if not res.ok:
            self.offboard.stop()
        return self._cmd(res, "OFFBOARD")

    def _stop_and_set_mode(self, mode: str, label: str, state: BridgeState,
                           stop_first: bool = False) -> Outcome:
        """Stop flying the plan (and the setpoint stream), then hand PX4 a mode of its own;
        ``stop_first`` (a land): an airborne vehicle is first brought to a stop in a cell
        (``bridge_landing``). The stop wins every race: a start or a new plan in progress gives
        up at its next step (``_preempt``), the plan's own last command (its hold at plan
        complete) goes out before ours (the join), and the command lock makes this mode the
        vehicle's last command (a stop that comes during the wait for stillness ends the wait)."""
        self._preempt(label)
        self._stop_flying()
        with self._command_lock:
            self._go(state, label)
            self._replan_needed = ""
            self._stop_flying()  # a start that was past its last check before the preempt
            if stop_first:
                self._stop_before_land()
            self.offboard.stop()
            return self._stop_mode(mode, label)

    def _stop_mode(self, mode: str, label: str) -> Outcome:
        """A stop's mode, asked for until PX4 answers or reports it taken (``mode_confirm``: an
        ACK lost on the way is no failed land; a command lost is asked for again, bounded)."""
        want = px4_mode(mode).name

        def taken() -> bool:
            if not self._mode_current:  # a mode from before a link loss says nothing
                return False
            return mode_name(self._custom_mode) == want or (
                want == "AUTO.LAND" and self._landed_state in (MAV_LANDED_STATE_ON_GROUND, LANDED_STATE_LANDING))

        answer = set_mode_confirmed(lambda: self.commands.set_mode(mode), taken, lambda: self.link.connected)
        text = f"{label}: {answer.describe(want, mode_name(self._custom_mode))}"
        if answer.result.status_text:
            text += f" ({' | '.join(answer.result.status_text)})"
        (log.info if answer.result.ok else log.warning)("%s", text)
        if not answer.ok:
            return self._fail(text)
        self._status = text
        return Outcome(True, text)

    def leave(self, action: str = "land") -> Outcome:
        """The bridge is going away (deactivated, shut down) with the vehicle perhaps in the
        air: with the link up it lands it (``action`` "land") or holds it ("hold"), and logs
        what it did and what the operator must do; with the link down it can do nothing and
        says so. A disarmed vehicle is left as it is."""
        if not self.link.connected:
            text = ("bridge going down without a link: the vehicle is left to PX4's failsafes "
                    "(offboard loss, data-link loss); the operator must land it (GCS or RC)")
            log.warning(text)
            return Outcome(False, text)
        if not self._armed:
            return Outcome(True, "bridge going down; the vehicle is disarmed")
        if action == "land":
            out = self.land()
            text = (f"bridge going down: {out.message}; PX4 disarms the vehicle on touch-down "
                    "(COM_DISARM_LAND): check that it has" if out.ok else
                    f"bridge going down: {out.message}; the operator must land the vehicle now "
                    "(GCS or RC)")
        else:
            out = self.hold()
            text = (f"bridge going down: {out.message}; the vehicle holds, ARMED, in the air: the "
                    "operator must land it (~/land while the node lives, a GCS or RC); PX4 acts "
                    "only on its own failsafes")
        log.warning(text)
        self._status_text = text  # a failed land or hold stays a fault
        return Outcome(out.ok, text)

    def hold(self) -> Outcome:
        return self._stop_and_set_mode("hold", "hold", S.HOLDING)

    def land(self) -> Outcome:
        """Land; in flight from a stop inside a cell (``bridge_landing``), then AUTO.LAND."""
        return self._stop_and_set_mode("land", "land", S.LANDING, stop_first=True)

    def rtl(self) -> Outcome:
        return self._stop_and_set_mode("rtl", "RTL", S.RETURNING)

    def clear_mission(self) -> Outcome:
        self._preempt("clear mission")
        with self._command_lock:
            self._stop_wanting("clear mission")
            self._replan_needed = ""
            self._stop_flying()
            with self._lock:
                self._plan, self._plan_cells, self._uploaded, self._next_cell = [], [], [], 0
                self.leg_progress = LegProgress()
            result = self.missions.clear()
            self._status = f"clear mission: {result.message}"
            return Outcome(result.ok, self._status)
