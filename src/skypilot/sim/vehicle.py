"""A vehicle that speaks PX4's side of MAVLink over UDP, for testing the bridge without SITL.

Written from the MAVLink and PX4 documentation and made to behave as real PX4 SIH was measured
(no PX4 code): PX4's telemetry streams and reports (STATUSTEXT only to a GCS heartbeat, EVENTs
to every peer), its estimator start-up and height error (``sim_estimator``), the commands a
companion sends (every one answered, pre-arm checks, NaN handling as PX4 does), OFFBOARD entry
and stream-loss failsafe, the mission protocol, a first-order point mass with ``time_scale``,
data-link loss, a geofence and parameters. Hostile input never enters the state; the loop
survives any exception (logged, counted). What is and is not modelled, in full:
docs/bridge.md ("The simulated PX4").
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections import Counter
from collections.abc import Callable

from skypilot.mavlink import px4
from skypilot.mavlink.codec import FrameCodec, load_signing_key, new_mavlink
from skypilot.mavlink.frames import LocalProjection
from skypilot.mavlink.mission import MissionItem
from skypilot.mavlink.transport import UdpTransport, parse_url

from .faults import FaultConfig, FaultyTransport
from .sim_commands import CommandsMixin
from .sim_config import (  # noqa: F401 (re-exported)
    CAP,
    DEFAULT_PARAMS,
    DO_COMMANDS,
    GLOBAL_FRAMES,
    MAV_CMD_GET_MESSAGE_INTERVAL,
    MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES,
    MAV_CMD_SET_MESSAGE_INTERVAL,
    MAV_SYS_STATUS_PREARM_CHECK,
    MSG_AUTOPILOT_VERSION,
    NAV_COMMANDS,
    PARAM_INT32,
    PARAM_REAL32,
    PX4_SITL_HOME,
    SENSOR_BITS,
    SimConfig,
    _Upload,
)
from .sim_estimator import EstimatorMixin
from .sim_mission import MissionProtocolMixin
from .sim_physics import PhysicsMixin
from .sim_reports import ReportsMixin
from .sim_telemetry import TelemetryMixin
from .sim_vision import HorizontalSourceMixin

PAUSE_STEP_S = 0.005  # sim time per physics step while a pause is armed (2 cm at 4 m/s)

log = logging.getLogger("skypilot.sim.vehicle")


class SimVehicle(CommandsMixin, MissionProtocolMixin, PhysicsMixin, TelemetryMixin, ReportsMixin,
                 EstimatorMixin, HorizontalSourceMixin):
    """``SimVehicle(SimConfig(url=...)).start()``; ``stop()``. Thread-safe read accessors."""

    def __init__(self, config: SimConfig | None = None, faults: FaultConfig | None = None) -> None:
        self.config = config or SimConfig()
        self.config.validate()
        self.faults = faults or FaultConfig()
        self.faults.validate()
        key = load_signing_key(self.config.signing_key_file) if self.config.signing_key_file else None
        self.codec = FrameCodec(new_mavlink(self.config.sysid, self.config.compid, key))
        self.mav = self.codec.mav
        self.params: dict[str, list] = {k: [v, t] for k, (v, t) in DEFAULT_PARAMS.items()}
        for k, v in self.config.params.items():
            self.params[k][0] = v
        self.proj = LocalProjection(self.config.home)  # the estimator's origin
        self.home = self.config.home                  # re-set at arming, as PX4 does
        self.home_ned = [0.0, 0.0, 0.0]
        self._lock = threading.RLock()
        self._running = threading.Event()
        self._thread: threading.Thread | None = None
        self.transport: FaultyTransport | None = None
        # vehicle state (NED, metres, sim seconds)
        self.pos = [0.0, 0.0, 0.0]
        self.vel = [0.0, 0.0, 0.0]
        self.yaw = 0.0
        self.armed = False
        self.landed = True
        self.mode = px4.PX4_MODES["AUTO.LOITER"]
        self.battery_pct = 100.0
        self.failsafe = ""
        self.hold_pos = [0.0, 0.0, 0.0]
        # AUTO.LAND from a moving vehicle: the horizontal velocity it carries on with, braking
        # at land_brake_m_s2 (as PX4 SIH did); and each mode change's horizontal speed (tests)
        self.land_drift = (0.0, 0.0)
        self.mode_change_speeds: list[tuple[str, float]] = []
        self.takeoff_alt = 2.5
        self.speed_override: float | None = None
        self.sim_time = 0.0
        self.armed_at = 0.0
        self.landed_since = 0.0
        # offboard
        self.setpoint: tuple[float, float, float] | None = None
        self.setpoint_yaw: float | None = None
        self.last_setpoint = -1e9  # when the last setpoint arrived (monotonic)
        self.setpoints_received = 0
        # mission
        self.mission: list[MissionItem] = []
        self.mission_current = 0
        self.mission_done = False
        self._wp_hold_until: float | None = None
        self._leg_from: list[float] | None = None  # the previous item reached: its leg's start (sim_physics)
        self._upload: _Upload | None = None
        self._last_upload: tuple[tuple[int, int], int, float] | None = None
        self._reached_queue: list[list[int]] = []  # [seq, repeats left]
        # peers and bookkeeping
        self.peer_heartbeat: dict[tuple[int, int], float] = {}
        self.events: list[tuple[float, str]] = []
        self.statustexts: list[str] = []
        self.pending_acks: list[tuple[float, int, tuple[int, int]]] = []
        self.mode_changes: list[tuple[float, str]] = []
        self._deferred: dict[tuple[int, tuple[int, int]], object] = {}
        self._dl_lost = False
        self.rx_count = 0
        self.received: Counter[str] = Counter()  # message types heard (tests: "nothing sent")
        self.rejected: Counter[str] = Counter()  # hostile input refused, by kind (tests)
        self.loop_errors = 0
        self._pause_where: Callable[[list[float]], bool] | None = None  # pause_when
        self.paused = threading.Event()
        self._rx_address: object = None  # where the datagram being handled came from
        self._rx_time: float | None = None  # when it arrived (monotonic); None: not from the link
        self._init_reports()
        self._init_streams()
        self._init_horizontal_source()
        self.pos[2] = self._ground_z()  # standing on the ground, as the estimate has it

    def _init_streams(self) -> None:
        # Streamed messages: id -> sender, and id -> interval in seconds (None: off), which
        # SET_MESSAGE_INTERVAL changes as on PX4
        self._streams = {
            32: self._send_local_position, 30: self._send_attitude,
            33: self._send_global_position, 1: self._send_sys_status,
            245: self._send_extended_sys_state, 242: self._send_home,
            42: self._send_mission_current, 132: self._send_distance_sensor,
            230: self._send_estimator_status, 49: self._send_gps_global_origin, 115: self._send_truth}
        tel = 1.0 / self.config.telemetry_hz
        self._default_interval: dict[int, float] = {32: tel, 30: tel, 33: tel, 1: 1.0, 245: 1.0,
                                                     242: 1.0, 42: 1.0, 132: 0.1, 230: 1.0, 49: 1.0}
        self.intervals: dict[int, float | None] = dict(self._default_interval)
        self._next_due: dict[int, float] = {}

    # --- lifecycle ---
    def start(self) -> SimVehicle:
        inner = UdpTransport(parse_url(self.config.url), multi_peer=True, stamp_arrival=True)
        self.transport = FaultyTransport(inner, self.faults)
        self._running.set()
        self._thread = threading.Thread(target=self._run, name="sim-vehicle", daemon=True)
        self._thread.start()
        log.info("sim vehicle %d/%d on %s (local %s)", self.config.sysid, self.config.compid,
                 self.config.url, self.local_address)
        return self

    def stop(self) -> None:
        self._running.clear()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        if self.transport is not None:
            self.transport.close()
        if self._truth_socket is not None:
            self._truth_socket.close()

    def __enter__(self) -> SimVehicle:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def local_address(self) -> tuple[str, int]:
        assert self.transport is not None
        return self.transport.local_address

    @property
    def url_for_client(self) -> str:
        """A URL a bridge can use to reach this vehicle (when it listens with udpin)."""
        host, port = self.local_address
        return f"udpout:{'127.0.0.1' if host in ('0.0.0.0', '') else host}:{port}"

    def param(self, name: str) -> float:
        return self.params[name][0]

    def snapshot(self) -> dict:
        with self._lock:
            return {"mode": self.mode.name, "armed": self.armed, "landed": self.landed,
                    "pos_ned": tuple(self.pos), "truth_ned": tuple(self.truth_ned()),
                    "mission": list(self.mission),
                    "mission_current": self.mission_current, "failsafe": self.failsafe,
                    "mission_done": self.mission_done}

    def send_raw(self, data: bytes) -> None:
        """Put raw bytes on the link (tests: garbage, truncated frames)."""
        assert self.transport is not None
        self.transport.inner.send(data)

    # --- main loop ---
    @property
    def alive(self) -> bool:
        """The vehicle's thread is running (a CLI watching it exits when it is not)."""
        return self._thread is not None and self._thread.is_alive()

    # datagrams read per loop turn at most: everything that has arrived is heard before the
    # timeouts are judged, but a flood cannot stop the physics and the telemetry
    RX_BURST = 64

    def _run(self) -> None:
        cfg = self.config
        now = time.monotonic()
        next_phys = next_hb = now
        last_phys = now
        while self._running.is_set():
            assert self.transport is not None
            try:
                now = time.monotonic()
                wait = max(0.0, min(next_phys, next_hb, *self._next_due.values()) - now)
                data = self.transport.recv(min(wait, 0.005))
                self.transport.poll()
                with self._lock:
                    # PX4's receiver thread hears each datagram when it comes; this loop may have
                    # been kept from running (a busy machine): read what is queued, each stamped
                    # with its arrival, before the offboard and link timeouts below look at it
                    for _ in range(self.RX_BURST):
                        if data:
                            self._take(data)
                        data = self.transport.recv(0.0)
                        if not data:
                            break
                    now = time.monotonic()
                    if now >= next_phys:
                        dt = (now - last_phys) * cfg.time_scale
                        last_phys = now
                        self._physics_paused(min(dt, 0.2 * cfg.time_scale), now)
                        next_phys = now + 1.0 / cfg.physics_hz
                    self._service_timers(now)
                    self._service_events(now)
                    self._service_home()
                    self._send_streams(now)
                    if now >= next_hb:
                        self._send_heartbeat()
                        next_hb = now + 1.0 / cfg.heartbeat_hz
            except Exception:  # a vehicle does not stop flying on a bug: log, go on
                self.loop_errors += 1
                if self.loop_errors <= 10 or self.loop_errors % 1000 == 0:
                    log.exception("sim loop error %d", self.loop_errors)
                time.sleep(0.001)

    # --- a test's pause: sim time stands still at a place, at any load ---
    def pause_when(self, where: Callable[[list[float]], bool]) -> threading.Event:
        """Stop the physics at the first step after which ``where(pos_ned)`` holds (sim time
        stands still, the vehicle where it is with its velocity; streams, commands and setpoints go
        on) until ``resume()``. Meanwhile each physics step is cut into ``PAUSE_STEP_S`` of sim
        time, so a loop kept from running (a loaded machine: steps of up to 0.2 s, 0.8 m at 4 m/s)
        cannot jump over the place. Returns ``paused``, set when it has paused."""
        with self._lock:
            self.paused.clear()
            self._pause_where = where
        return self.paused

    def resume(self) -> None:
        with self._lock:
            self._pause_where = None
            self.paused.clear()

    def _physics_paused(self, dt: float, now: float) -> None:
        where = self._pause_where
        if where is None:
            self._physics(dt, now)
            return
        while dt > 1e-9 and not self.paused.is_set():
            h = min(dt, PAUSE_STEP_S * self.config.time_scale)
            self._physics(h, now)
            dt -= h
            if where(self.pos):
                self.paused.set()

    def _take(self, data: bytes) -> None:
        """Handle one datagram's messages (the lock held), stamped with where and when it came."""
        assert self.transport is not None
        self._rx_address, self._rx_time = self.transport.last_source, self.transport.last_arrival
        try:
            for msg in self.codec.unpack(data):
                try:
                    self._handle(msg)
                except Exception:
                    self.loop_errors += 1
                    log.exception("sim failed handling %s", msg.get_type())
        finally:
            self._rx_time = None

    def _send_streams(self, now: float) -> None:
        for mid, interval in self.intervals.items():
            if interval is None:
                continue
            due = self._next_due.get(mid, now)
            if now >= due:
                self._streams[mid]()
                # keep the phase (a 50 Hz stream stays 50 Hz), but never fall behind by more
                self._next_due[mid] = max(due + interval, now)

    # --- output helpers ---
    def _send(self, msg) -> None:
        if self.transport is not None:
            self.transport.send(self.codec.pack(msg))

    def _ack(self, command: int, result: int, to: tuple[int, int], progress: int = 0) -> None:
        if self.faults.ack_drop.get(command, 0) > 0:  # lost on the way (FaultConfig.ack_drop)
            self.faults.ack_drop[command] -= 1
            self.events.append((time.monotonic(), f"ACK of command {command} dropped"))
            return
        self._send(self.mav.command_ack_encode(command, result, progress, 0, to[0], to[1]))

    def _mission_ack(self, to: tuple[int, int], code: int, mission_type: int = 0) -> None:
        self._send(self.mav.mission_ack_encode(to[0], to[1], code, mission_type))

    def _set_mode(self, name: str, why: str = "") -> None:
        mode = px4.PX4_MODES[name]
        if mode != self.mode:
            self.mode = mode
            self.mode_changes.append((time.monotonic(), name))
            self.mode_change_speeds.append((name, math.hypot(self.vel[0], self.vel[1])))
            self.land_drift = ((self.vel[0], self.vel[1]) if name == "AUTO.LAND"
                               and self.config.land_brake_m_s2 > 0 else (0.0, 0.0))
            self.events.append((time.monotonic(), f"mode {name}{': ' + why if why else ''}"))
            if name in ("AUTO.LOITER", "AUTO.TAKEOFF"):
                self.hold_pos = list(self.pos)
            # PX4 9ececfd's cruise speed: reset by loiter, land, RTL and take-off; a mission's
            # activation resets it and replays the last DO_CHANGE_SPEED before its current item
            # (MissionBase::on_activation, replayCachedSpeedChangeItems): a mission started at
            # item 1 or 2 still flies at its speed; an upload in flight leaves it as it is
            if name == "AUTO.MISSION":
                self.speed_override = self._speed_before(self.mission_current)
            elif name in ("AUTO.LOITER", "AUTO.LAND", "AUTO.RTL", "AUTO.TAKEOFF"):
                self.speed_override = None
            if self.config.mode_heartbeat:  # PX4: its 1 Hz stream only (sim_config)
                self._send_heartbeat()

    def _speed_before(self, seq: int) -> float | None:
        """The speed of the last DO_CHANGE_SPEED item before item ``seq`` (None: none)."""
        speeds = [it.param2 for it in self.mission[:max(seq, 0)]
                  if it.command == px4.MAV_CMD_DO_CHANGE_SPEED and math.isfinite(it.param2) and it.param2 > 0]
        return speeds[-1] if speeds else None

    # --- input ---
    def _handle(self, msg) -> None:
        src = (msg.get_srcSystem(), msg.get_srcComponent())
        self.rx_count += 1
        mtype = msg.get_type()
        self.received[mtype] += 1
        tgt_sys = getattr(msg, "target_system", None)
        tgt_comp = getattr(msg, "target_component", None)
        if tgt_sys not in (None, 0, self.config.sysid):
            return
        if tgt_comp not in (None, 0, self.config.compid):
            return
        if mtype == "HEARTBEAT":
            self._note_heartbeat(msg, self._rx_address)
            if src not in self.peer_heartbeat:
                self._send_heartbeat()  # answer a new peer now rather than within a second
            self.peer_heartbeat[src] = time.monotonic()
            return
        handler = getattr(self, "_on_" + mtype.lower(), None)
        if handler is not None:
            handler(msg, src)
