"""A vehicle that speaks PX4's side of MAVLink over UDP, for testing the bridge without SITL.

Written from the MAVLink and PX4 documentation (no PX4 code): what a companion computer sees
from PX4 on its MAVLink instance. Modelled:

* HEARTBEAT (1 Hz) with PX4 custom modes and the armed flag; LOCAL_POSITION_NED, ATTITUDE,
  GLOBAL_POSITION_INT at ``telemetry_hz``; SYS_STATUS (battery), EXTENDED_SYS_STATE (landed
  state), HOME_POSITION, MISSION_CURRENT (1 Hz and on change), MISSION_ITEM_REACHED
  (repeated ``reached_repeats`` times, as PX4 does), STATUSTEXT explaining refusals.
* Commands (COMMAND_LONG -> COMMAND_ACK to the sender): arm/disarm (400) with pre-arm checks,
  DO_SET_MODE (176), NAV_TAKEOFF (22, param7 AMSL; accepted disarmed, lifts off once armed),
  NAV_LAND (21), NAV_RETURN_TO_LAUNCH (20),
  DO_SET_MISSION_CURRENT (224), REQUEST_MESSAGE (512, AUTOPILOT_VERSION included),
  GET/SET_MESSAGE_INTERVAL (510/511: every streamed message has its own rate),
  REQUEST_AUTOPILOT_CAPABILITIES (520 -> AUTOPILOT_VERSION); anything else UNSUPPORTED.
  As PX4 does, every command is answered: NaN in a param the command does not use is ignored
  (PX4 rounds with lroundf and reads only what it needs), NaN where a value is needed is
  DENIED with a STATUSTEXT, and any failure while handling one is ACKed FAILED.
* SYS_STATUS with PX4's sensor bits (present / enabled / healthy: gyro, accel, mag, baro,
  GPS, AHRS, battery, motor outputs; RC absent) and MAV_SYS_STATUS_PREARM_CHECK while the
  vehicle could arm in its current mode (PX4's ``can_arm_mode_flags``).
* Hostile input: non-finite setpoints, mission values and parameter values are ignored or
  refused, never taken into the state; the loop survives any exception (logged, counted).
* OFFBOARD: refused (TEMPORARILY_REJECTED) until setpoints have streamed at > 2 Hz for 1 s;
  once in it, losing the stream for COM_OF_LOSS_T triggers the COM_OBL_RC_ACT failsafe.
* The mission protocol as PX4 implements it: one upload at a time (a second partner gets
  MAV_MISSION_ERROR), a repeated MISSION_COUNT before item 0 is a lost request, re-requests
  every 250 ms, abort after 5 s of silence, items from others ignored, frames checked
  (LOCAL_NED -> MAV_MISSION_UNSUPPORTED_FRAME), a duplicate last item re-ACKed, the new mission
  activated only after the last item (the old one survives a failed upload); download; clear.
* Kinematics: first-order point mass limited to ``max_speed_m_s`` / ``max_climb_m_s``, with
  ``time_scale`` to run faster than real time. Data-link loss (NAV_DLL_ACT after
  COM_DL_LOSS_T without a peer HEARTBEAT) and a horizontal geofence (GF_MAX_HOR_DIST,
  GF_ACTION). Parameters over PARAM_REQUEST_READ / PARAM_SET / PARAM_REQUEST_LIST.

Not modelled: attitude dynamics, wind, EKF, RC, sensors and their failures, mission types
other than 0 (fence/rally uploads are answered MAV_MISSION_UNSUPPORTED), MAVLink routing
between several links, MAV_CMD_MISSION_START, partial mission upload, COMMAND_INT.
"""

from __future__ import annotations

import logging
import math
from collections import Counter
import struct
import threading
import time
from dataclasses import dataclass, field

from skypilot.mavlink import px4
from skypilot.mavlink.codec import FrameCodec, load_signing_key, new_mavlink
from skypilot.mavlink.frames import GeoPoint, LocalProjection
from skypilot.mavlink.mission import MissionItem
from skypilot.mavlink.transport import UdpTransport, parse_url
from skypilot.validation import ValidationError, check_int, check_number

from .faults import FaultConfig, FaultyTransport

log = logging.getLogger("skypilot.sim.vehicle")

# PX4 SITL's default home (the Zurich field it spawns on)
PX4_SITL_HOME = GeoPoint(47.397742, 8.545594, 488.0)

PARAM_REAL32, PARAM_INT32 = 9, 6  # MAV_PARAM_TYPE

# PX4 parameters the sim uses, with PX4's defaults (commander/navigator/geofence params)
DEFAULT_PARAMS: dict[str, tuple[float, int]] = {
    "COM_OF_LOSS_T": (1.0, PARAM_REAL32),
    "COM_OBL_RC_ACT": (0, PARAM_INT32),     # 0 position (no RC: hold), 3 RTL, 4 land, 5 hold
    "COM_DL_LOSS_T": (10, PARAM_INT32),
    "NAV_DLL_ACT": (0, PARAM_INT32),        # 0 disabled, 1 hold, 2 RTL, 3 land
    "GF_ACTION": (2, PARAM_INT32),          # 1 warn, 2 hold, 3 RTL, 4 terminate, 5 land
    "GF_MAX_HOR_DIST": (0.0, PARAM_REAL32),  # 0 = off
    "NAV_ACC_RAD": (10.0, PARAM_REAL32),
    "NAV_MC_ALT_RAD": (0.8, PARAM_REAL32),
    "MIS_TAKEOFF_ALT": (2.5, PARAM_REAL32),
    "MPC_XY_CRUISE": (5.0, PARAM_REAL32),
    "MPC_LAND_SPEED": (0.7, PARAM_REAL32),
    "COM_DISARM_LAND": (2.0, PARAM_REAL32),
    "COM_DISARM_PRFLT": (10.0, PARAM_REAL32),
}

MAV_CMD_GET_MESSAGE_INTERVAL, MAV_CMD_SET_MESSAGE_INTERVAL = 510, 511
MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES = 520
MSG_AUTOPILOT_VERSION = 148
_M = px4.mavlink2
SENSOR_BITS = {"gyro": _M.MAV_SYS_STATUS_SENSOR_3D_GYRO, "accel": _M.MAV_SYS_STATUS_SENSOR_3D_ACCEL,
               "mag": _M.MAV_SYS_STATUS_SENSOR_3D_MAG,
               "baro": _M.MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE,
               "gps": _M.MAV_SYS_STATUS_SENSOR_GPS, "ahrs": _M.MAV_SYS_STATUS_AHRS,
               "battery": _M.MAV_SYS_STATUS_SENSOR_BATTERY,
               "motors": _M.MAV_SYS_STATUS_SENSOR_MOTOR_OUTPUTS,
               "rc": _M.MAV_SYS_STATUS_SENSOR_RC_RECEIVER}
MAV_SYS_STATUS_PREARM_CHECK = _M.MAV_SYS_STATUS_PREARM_CHECK
CAP = {name: getattr(_M, "MAV_PROTOCOL_CAPABILITY_" + name) for name in (
    "MISSION_FLOAT", "MISSION_INT", "PARAM_ENCODE_BYTEWISE", "SET_POSITION_TARGET_LOCAL_NED",
    "MAVLINK2")}

NAV_COMMANDS = {16, 17, 19, 20, 21, 22}
DO_COMMANDS = {178, 177, 183, 189, 206, 2000, 3000}
GLOBAL_FRAMES = {px4.MAV_FRAME_GLOBAL, px4.MAV_FRAME_GLOBAL_RELATIVE_ALT, px4.MAV_FRAME_GLOBAL_INT,
                 px4.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT}


@dataclass
class SimConfig:
    url: str = "udpout:127.0.0.1:14540"  # like PX4 SITL's onboard link
    sysid: int = 1
    compid: int = 1
    home: GeoPoint = PX4_SITL_HOME
    physics_hz: float = 50.0
    telemetry_hz: float = 10.0
    heartbeat_hz: float = 1.0
    max_speed_m_s: float = 5.0
    max_climb_m_s: float = 3.0
    time_scale: float = 1.0
    mission_rerequest_s: float = 0.25
    mission_timeout_s: float = 5.0
    max_mission_items: int = 2000
    reached_repeats: int = 3
    legacy_mission_request: bool = False  # send deprecated MISSION_REQUEST instead of _INT
    battery_drain_pct_s: float = 0.02
    signing_key_file: str = ""
    params: dict[str, float] = field(default_factory=dict)  # overrides of DEFAULT_PARAMS

    def validate(self) -> None:
        """Every setting finite and in range (ValidationError naming it): a NaN time scale
        or a sysid of 300 used to kill the sim's thread while its owner carried on."""
        parse_url(self.url)
        check_int("sysid", self.sysid, 1, 255)
        check_int("compid", self.compid, 1, 255)
        check_number("home latitude", self.home.lat_deg, -90.0, 90.0)
        check_number("home longitude", self.home.lon_deg, -180.0, 180.0)
        check_number("home altitude", self.home.alt_m, -1000.0, 10000.0)
        check_number("physics_hz", self.physics_hz, 1.0, 1000.0)
        check_number("telemetry_hz", self.telemetry_hz, 0.1, 500.0)
        check_number("heartbeat_hz", self.heartbeat_hz, 0.1, 50.0)
        check_number("max_speed_m_s", self.max_speed_m_s, 0.0, 100.0, lo_open=True)
        check_number("max_climb_m_s", self.max_climb_m_s, 0.0, 100.0, lo_open=True)
        check_number("time_scale", self.time_scale, 0.0, 100.0, lo_open=True)
        check_number("mission_rerequest_s", self.mission_rerequest_s, 0.0, 10.0, lo_open=True)
        check_number("mission_timeout_s", self.mission_timeout_s, 0.0, 600.0, lo_open=True)
        check_int("max_mission_items", self.max_mission_items, 1, 65535)
        check_int("reached_repeats", self.reached_repeats, 0, 100)
        check_number("battery_drain_pct_s", self.battery_drain_pct_s, 0.0, 100.0)
        unknown = set(self.params) - set(DEFAULT_PARAMS)
        if unknown:
            raise ValidationError(f"unknown sim parameters: {sorted(unknown)}")
        for name, value in self.params.items():
            check_number(f"parameter {name}", value)


@dataclass
class _Upload:
    partner: tuple[int, int]
    count: int
    items: list[MissionItem] = field(default_factory=list)
    last_request: float = 0.0
    last_activity: float = 0.0


class SimVehicle:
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
        self.proj = LocalProjection(self.config.home)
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
        self.takeoff_alt = 2.5
        self.speed_override: float | None = None
        self.sim_time = 0.0
        self.armed_at = 0.0
        self.landed_since = 0.0
        # offboard
        self.setpoint: tuple[float, float, float] | None = None
        self.setpoint_yaw: float | None = None
        self.last_setpoint = -1e9
        self.stream_since = -1e9
        self.setpoints_received = 0
        # mission
        self.mission: list[MissionItem] = []
        self.mission_current = 0
        self.mission_done = False
        self._wp_hold_until: float | None = None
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
        # streamed messages: id -> sender, and id -> interval in seconds (None: off), which
        # SET_MESSAGE_INTERVAL changes as on PX4
        self._streams = {
            32: self._send_local_position, 30: self._send_attitude,
            33: self._send_global_position, 1: self._send_sys_status,
            245: self._send_extended_sys_state, 242: self._send_home,
            42: self._send_mission_current}
        tel = 1.0 / self.config.telemetry_hz
        self._default_interval: dict[int, float] = {32: tel, 30: tel, 33: tel, 1: 1.0, 245: 1.0,
                                                     242: 1.0, 42: 1.0}
        self.intervals: dict[int, float | None] = dict(self._default_interval)
        self._next_due: dict[int, float] = {}

    # --- lifecycle ---
    def start(self) -> "SimVehicle":
        inner = UdpTransport(parse_url(self.config.url), multi_peer=True)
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

    def __enter__(self) -> "SimVehicle":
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
                    "pos_ned": tuple(self.pos), "mission": list(self.mission),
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
                if data:
                    for msg in self.codec.unpack(data):
                        with self._lock:
                            try:
                                self._handle(msg)
                            except Exception:
                                self.loop_errors += 1
                                log.exception("sim failed handling %s", msg.get_type())
                self.transport.poll()
                now = time.monotonic()
                with self._lock:
                    if now >= next_phys:
                        dt = (now - last_phys) * cfg.time_scale
                        last_phys = now
                        self._physics(min(dt, 0.2 * cfg.time_scale), now)
                        next_phys = now + 1.0 / cfg.physics_hz
                    self._service_timers(now)
                    self._send_streams(now)
                    if now >= next_hb:
                        self._send_heartbeat()
                        next_hb = now + 1.0 / cfg.heartbeat_hz
            except Exception:  # a vehicle does not stop flying on a bug: log, go on
                self.loop_errors += 1
                if self.loop_errors <= 10 or self.loop_errors % 1000 == 0:
                    log.exception("sim loop error %d", self.loop_errors)
                time.sleep(0.001)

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

    def _text(self, text: str, severity: int = 4) -> None:
        """STATUSTEXT (4 = WARNING, 6 = INFO) and the event log; the wire holds 50 chars."""
        self.statustexts.append(text)
        self.events.append((time.monotonic(), text))
        log.info("sim: %s", text)
        self._send(self.mav.statustext_encode(severity, text.encode()[:50]))

    def _ack(self, command: int, result: int, to: tuple[int, int], progress: int = 0) -> None:
        self._send(self.mav.command_ack_encode(command, result, progress, 0, to[0], to[1]))

    def _mission_ack(self, to: tuple[int, int], code: int, mission_type: int = 0) -> None:
        self._send(self.mav.mission_ack_encode(to[0], to[1], code, mission_type))

    def _set_mode(self, name: str, why: str = "") -> None:
        mode = px4.PX4_MODES[name]
        if mode != self.mode:
            self.mode = mode
            self.mode_changes.append((time.monotonic(), name))
            self.events.append((time.monotonic(), f"mode {name}{': ' + why if why else ''}"))
            if name in ("AUTO.LOITER", "AUTO.TAKEOFF"):
                self.hold_pos = list(self.pos)
            self._send_heartbeat()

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
            if src not in self.peer_heartbeat:
                self._send_heartbeat()  # answer a new peer now rather than within a second
            self.peer_heartbeat[src] = time.monotonic()
            return
        handler = getattr(self, "_on_" + mtype.lower(), None)
        if handler is not None:
            handler(msg, src)

    def _on_set_position_target_local_ned(self, msg, src) -> None:
        if msg.coordinate_frame not in (px4.MAV_FRAME_LOCAL_NED, px4.MAV_FRAME_BODY_NED):
            return  # PX4 ignores other frames for this message
        now = time.monotonic()
        if now - self.last_setpoint > 0.5:  # below 2 Hz: a new stream starts
            self.stream_since = now
        self.last_setpoint = now
        self.setpoints_received += 1
        if msg.type_mask & 0b111 == 0 and not all(math.isfinite(v) and abs(v) < 1e6
                                                  for v in (msg.x, msg.y, msg.z)):
            # PX4 does not fly to NaN (or 1000 km away); the stream still proves the sender alive
            self.rejected["non-finite setpoint"] += 1
        elif msg.type_mask & 0b111 == 0:  # position used
            if msg.coordinate_frame == px4.MAV_FRAME_BODY_NED:
                c, s = math.cos(self.yaw), math.sin(self.yaw)
                self.setpoint = (self.pos[0] + c * msg.x - s * msg.y,
                                 self.pos[1] + s * msg.x + c * msg.y, self.pos[2] + msg.z)
            else:
                self.setpoint = (msg.x, msg.y, msg.z)
        self.setpoint_yaw = None if msg.type_mask & 1024 or not math.isfinite(msg.yaw) else msg.yaw

    def offboard_signal_ok(self, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        return now - self.last_setpoint < 0.5 and now - self.stream_since >= 1.0

    def _on_command_long(self, msg, src) -> None:
        cmd = msg.command
        if cmd in self.faults.command_nack:
            self._text(f"sim: injected NACK for command {cmd}")
            self._ack(cmd, self.faults.command_nack[cmd], src)
            return
        delay = self.faults.command_in_progress_s.get(cmd)
        if delay:
            self._ack(cmd, px4.MAV_RESULT_IN_PROGRESS, src, 0)
            self.pending_acks.append((time.monotonic() + delay, cmd, src))
            self._deferred[(cmd, src)] = msg
            return
        self._ack(cmd, self._execute_safely(msg), src)

    def _execute_safely(self, msg) -> int:
        """Every command gets an ACK: a failure while handling it is FAILED, not silence."""
        try:
            return self._execute(msg)
        except Exception as exc:
            self.loop_errors += 1
            log.exception("sim failed executing command %s", getattr(msg, "command", "?"))
            self._text(f"Command {getattr(msg, 'command', '?')} failed: {type(exc).__name__}")
            return px4.MAV_RESULT_FAILED

    def _needed(self, msg, index: int, what: str) -> int | None:
        """Param ``index`` rounded as PX4's lroundf does; None (and a STATUSTEXT) when the
        command needs it and it is NaN or infinite."""
        value = getattr(msg, f"param{index}")
        if math.isfinite(value) and abs(value) < 2**31:
            return int(math.floor(value + 0.5))
        self._text(f"Command {msg.command} denied: param{index} ({what}) is {value}")
        self.rejected["command param"] += 1
        return None

    @staticmethod
    def _optional(value: float, default: int = 0) -> int:
        """An optional param: NaN or infinite reads as ``default`` (unused)."""
        return int(math.floor(value + 0.5)) if math.isfinite(value) and abs(value) < 2**31 else default

    def _execute(self, msg) -> int:
        cmd = msg.command
        R = px4
        if cmd == R.MAV_CMD_COMPONENT_ARM_DISARM:
            action = self._needed(msg, 1, "arm")
            if action not in (0, 1):
                if action is not None:
                    self._text(f"Arming denied: param1 {msg.param1} is neither 0 nor 1")
                return R.MAV_RESULT_DENIED
            return self._arm_disarm(action == 1, self._optional(msg.param2) == 21196)
        if cmd == R.MAV_CMD_DO_SET_MODE:
            base = self._needed(msg, 1, "base mode")
            main = self._needed(msg, 2, "custom main mode") if base is not None else None
            if base is None or main is None:
                return R.MAV_RESULT_DENIED
            if not base & R.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED:
                self._text("Mode change denied: custom mode flag not set")
                return R.MAV_RESULT_DENIED
            return self._request_mode(main & 0xFF, self._optional(msg.param3) & 0xFF)
        if cmd == R.MAV_CMD_NAV_TAKEOFF:
            # PX4 switches to Takeoff even when disarmed; arming then lifts off
            alt = msg.param7 - self.config.home.alt_m if math.isfinite(msg.param7) else \
                self.param("MIS_TAKEOFF_ALT")
            self.takeoff_alt = max(0.3, alt)
            self._set_mode("AUTO.TAKEOFF")
            return R.MAV_RESULT_ACCEPTED
        if cmd == R.MAV_CMD_NAV_LAND:
            self._set_mode("AUTO.LAND")
            return R.MAV_RESULT_ACCEPTED
        if cmd == R.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            self._set_mode("AUTO.RTL")
            return R.MAV_RESULT_ACCEPTED
        if cmd == R.MAV_CMD_DO_SET_MISSION_CURRENT:
            seq = self._needed(msg, 1, "mission item")
            if seq is None:
                return R.MAV_RESULT_DENIED
            if not 0 <= seq < len(self.mission):
                self._text(f"Mission current {seq} invalid ({len(self.mission)} items)")
                return R.MAV_RESULT_DENIED
            self.mission_current, self.mission_done = seq, False
            self._wp_hold_until = None
            self._send_mission_current()
            return R.MAV_RESULT_ACCEPTED
        if cmd == R.MAV_CMD_REQUEST_MESSAGE:
            mid = self._needed(msg, 1, "message id")
            if mid is None:
                return R.MAV_RESULT_DENIED
            if mid in self._streams:
                self._streams[mid]()
            elif mid == 0:
                self._send_heartbeat()
            elif mid == MSG_AUTOPILOT_VERSION:
                self._send_autopilot_version()
            else:
                return R.MAV_RESULT_UNSUPPORTED
            return R.MAV_RESULT_ACCEPTED
        if cmd == MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
            self._send_autopilot_version()  # param1 (1: request) is not needed to answer
            return R.MAV_RESULT_ACCEPTED
        if cmd == MAV_CMD_SET_MESSAGE_INTERVAL:
            return self._set_message_interval(msg)
        if cmd == MAV_CMD_GET_MESSAGE_INTERVAL:
            mid = self._needed(msg, 1, "message id")
            if mid is None:
                return R.MAV_RESULT_DENIED
            interval = self.intervals.get(mid, 0.0) if mid in self._streams else 0.0
            us = -1 if interval is None else int(round(interval * 1e6))  # 0: not available
            self._send(self.mav.message_interval_encode(mid & 0xFFFF, us))
            return R.MAV_RESULT_ACCEPTED
        return R.MAV_RESULT_UNSUPPORTED

    def _set_message_interval(self, msg) -> int:
        """param1 message id, param2 interval in us: -1 stop, 0 default, > 0 that interval."""
        R = px4
        mid = self._needed(msg, 1, "message id")
        us = self._needed(msg, 2, "interval") if mid is not None else None
        if mid is None or us is None:
            return R.MAV_RESULT_DENIED
        if mid not in self._streams:
            self._text(f"Message interval: message {mid} not streamed")
            return R.MAV_RESULT_FAILED
        if us == -1:
            self.intervals[mid] = None
        elif us == 0:
            self.intervals[mid] = self._default_interval[mid]
        elif us > 0:
            self.intervals[mid] = max(us * 1e-6, 0.001)  # at most 1 kHz
        else:
            self._text(f"Message interval: {us} us is not an interval")
            return R.MAV_RESULT_DENIED
        self._next_due.pop(mid, None)
        return R.MAV_RESULT_ACCEPTED

    def _arm_disarm(self, arm: bool, forced: bool) -> int:
        R = px4
        if not arm:
            if not self.armed:
                return R.MAV_RESULT_ACCEPTED
            if not self.landed and not forced:
                self._text("Disarming denied: not landed")
                return R.MAV_RESULT_DENIED
            self._disarm("commanded")
            return R.MAV_RESULT_ACCEPTED
        if self.armed:
            return R.MAV_RESULT_ACCEPTED
        reason = self.prearm_failure()
        if reason and not forced:
            self._text(f"Arming denied: {reason}")
            return R.MAV_RESULT_DENIED
        self.armed = True
        self.armed_at = self.sim_time
        self.landed_since = self.sim_time
        self._text("Armed", 6)
        self._send_heartbeat()
        return R.MAV_RESULT_ACCEPTED

    def prearm_failure(self) -> str:
        """Why arming in the current mode would be denied; "" when armable."""
        if self.faults.preflight_fail:
            return self.faults.preflight_fail
        if self.battery_pct < 15:
            return "low battery"
        if self.mode.name == "OFFBOARD" and not self.offboard_signal_ok():
            return "no offboard signal"
        if self.mode.name == "AUTO.MISSION" and not self.mission:
            return "no valid mission"
        if self.mode.name in ("AUTO.LAND", "AUTO.RTL"):
            return f"not armable in {self.mode.name}"
        return ""

    def _disarm(self, why: str) -> None:
        self.armed = False
        self.vel = [0.0, 0.0, 0.0]
        self._text(f"Disarmed: {why}", 6)
        self._send_heartbeat()

    def _request_mode(self, main: int, sub: int) -> int:
        R = px4
        name = px4.mode_name((main << 16) | (sub << 24))
        if name.startswith("UNKNOWN") or name == "AUTO.READY":
            self._text(f"Mode change denied: unknown mode {main}/{sub}")
            return R.MAV_RESULT_DENIED
        if name in ("MANUAL", "ALTCTL", "POSCTL", "STABILIZED", "ACRO"):
            self._text(f"{name} denied: no RC")
            return R.MAV_RESULT_TEMPORARILY_REJECTED
        if name == "OFFBOARD" and not self.offboard_signal_ok():
            self._text("Offboard denied: no offboard signal")
            return R.MAV_RESULT_TEMPORARILY_REJECTED
        if name == "AUTO.MISSION" and not self.mission:
            self._text("Mission denied: no valid mission")
            return R.MAV_RESULT_TEMPORARILY_REJECTED
        if name == "OFFBOARD" and self.setpoint is None:
            self.setpoint = tuple(self.pos)  # type: ignore[assignment]
        self.failsafe = ""
        if name == "AUTO.MISSION" and self.mission_done:
            self.mission_current, self.mission_done = 0, False
        self._set_mode(name, "commanded")
        return R.MAV_RESULT_ACCEPTED

    # --- parameters ---
    def _param_value(self, name: str, to_index: int | None = None) -> None:
        value, ptype = self.params[name]
        names = sorted(self.params)
        if ptype == PARAM_INT32:  # PX4 sends integers byte-wise in the float field
            wire = struct.unpack("<f", struct.pack("<i", int(value)))[0]
        else:
            wire = float(value)
        self._send(self.mav.param_value_encode(name.encode(), wire, ptype, len(names),
                                               names.index(name)))

    def _on_param_request_read(self, msg, src) -> None:
        name = msg.param_id.rstrip("\x00") if isinstance(msg.param_id, str) else \
            msg.param_id.decode().rstrip("\x00")
        names = sorted(self.params)
        if msg.param_index >= 0 and not name:
            if msg.param_index < len(names):
                self._param_value(names[msg.param_index])
            return
        if name in self.params:
            self._param_value(name)

    def _on_param_request_list(self, msg, src) -> None:
        for name in sorted(self.params):
            self._param_value(name)

    def _on_param_set(self, msg, src) -> None:
        name = msg.param_id.rstrip("\x00") if isinstance(msg.param_id, str) else \
            msg.param_id.decode().rstrip("\x00")
        if name not in self.params:
            return
        ptype = self.params[name][1]
        if ptype == PARAM_INT32:
            value = struct.unpack("<i", struct.pack("<f", msg.param_value))[0]
        else:
            value = msg.param_value
        if math.isfinite(value):
            self.params[name][0] = value
        else:  # refused: the answer carries the value kept
            self.rejected["non-finite parameter"] += 1
            self._text(f"Parameter {name}: {value} refused")
        self._param_value(name)

    # --- mission protocol (vehicle side) ---
    def _request_item(self, up: _Upload, now: float) -> None:
        seq = len(up.items)
        if self.config.legacy_mission_request:
            self._send(self.mav.mission_request_encode(up.partner[0], up.partner[1], seq, 0))
        else:
            self._send(self.mav.mission_request_int_encode(up.partner[0], up.partner[1], seq, 0))
        up.last_request = now

    def _on_mission_count(self, msg, src) -> None:
        now = time.monotonic()
        if getattr(msg, "mission_type", 0) != 0:
            self._mission_ack(src, px4.MAV_MISSION_UNSUPPORTED, msg.mission_type)
            return
        up = self._upload
        if up is not None:
            if up.partner == src and not up.items and msg.count == up.count:
                self._request_item(up, now)  # our first request was lost
                return
            self._text("Mission upload busy: transfer in progress")
            self._mission_ack(src, px4.MAV_MISSION_ERROR)
            return
        if self.faults.mission_nack is not None:
            code, self.faults.mission_nack = self.faults.mission_nack, None
            self._text(f"sim: injected mission NACK {code}")
            self._mission_ack(src, code)
            return
        if msg.count == 0:
            self._set_mission([])
            self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)
            return
        if msg.count > self.config.max_mission_items:
            self._text(f"Mission rejected: {msg.count} items, max {self.config.max_mission_items}")
            self._mission_ack(src, px4.MAV_MISSION_NO_SPACE)
            return
        self._upload = _Upload(src, msg.count, last_activity=now)
        self._request_item(self._upload, now)

    def _on_mission_item(self, msg, src) -> None:
        # deprecated float item: PX4 still accepts it; treat lat/lon as degrees
        if msg.frame in (px4.MAV_FRAME_GLOBAL, px4.MAV_FRAME_GLOBAL_RELATIVE_ALT):
            x, y = int(round(msg.x * 1e7)), int(round(msg.y * 1e7))
        else:
            x, y = int(msg.x), int(msg.y)
        item = MissionItem(msg.seq, msg.command, msg.frame, msg.param1, msg.param2, msg.param3,
                           msg.param4, x, y, msg.z, msg.autocontinue, msg.current,
                           getattr(msg, "mission_type", 0))
        self._receive_item(item, src)

    def _on_mission_item_int(self, msg, src) -> None:
        self._receive_item(MissionItem.from_msg(msg), src)

    def _receive_item(self, item: MissionItem, src) -> None:
        now = time.monotonic()
        up = self._upload
        if up is None:
            last = self._last_upload
            if last and last[0] == src and item.seq == last[1] - 1 and now - last[2] < 10.0:
                self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)  # our ACK was lost
            return
        if src != up.partner or item.mission_type != 0:
            return  # PX4 only listens to its transfer partner
        expected = len(up.items)
        if item.seq < expected:
            return  # a duplicate of an item we have: ignore (re-requesting would echo it)
        if item.seq > expected:
            self._request_item(up, now)  # out of order: drop and ask again
            return
        error = self._check_item(item)
        if error is not None:
            self._text(f"Mission item {item.seq} rejected: code {error}")
            self._mission_ack(src, error)
            self._upload = None  # the old mission stays
            return
        up.items.append(item)
        up.last_activity = now
        if len(up.items) < up.count:
            self._request_item(up, now)
            return
        self._upload = None
        self._set_mission(up.items)
        self._last_upload = (src, up.count, now)
        self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)
        self._text(f"Mission accepted: {up.count} items", 6)

    @staticmethod
    def _check_item(item: MissionItem) -> int | None:
        if not math.isfinite(item.z):
            return 12  # MAV_MISSION_INVALID_PARAM7
        if item.command in NAV_COMMANDS:
            if item.frame not in GLOBAL_FRAMES:
                return px4.MAV_MISSION_UNSUPPORTED_FRAME
            if item.frame in GLOBAL_FRAMES and not (-90e7 <= item.x <= 90e7 and -180e7 <= item.y <= 180e7):
                return 10  # MAV_MISSION_INVALID_PARAM5_X
            return None
        if item.command in DO_COMMANDS:
            if item.frame not in GLOBAL_FRAMES | {px4.MAV_FRAME_MISSION}:
                return px4.MAV_MISSION_UNSUPPORTED_FRAME
            return None
        return px4.MAV_MISSION_UNSUPPORTED

    def _set_mission(self, items: list[MissionItem]) -> None:
        self.mission = list(items)
        self.mission_current, self.mission_done = 0, False
        self._wp_hold_until = None
        self.speed_override = None
        if not items and self.mode.name == "AUTO.MISSION":
            self._set_mode("AUTO.LOITER", "mission cleared")
        self._send_mission_current()

    def _on_mission_request_list(self, msg, src) -> None:
        mt = getattr(msg, "mission_type", 0)
        count = len(self.mission) if mt == 0 else 0
        self._send(self.mav.mission_count_encode(src[0], src[1], count, mt))

    def _on_mission_request_int(self, msg, src) -> None:
        if getattr(msg, "mission_type", 0) != 0:
            return
        if not 0 <= msg.seq < len(self.mission):
            self._mission_ack(src, px4.MAV_MISSION_INVALID_SEQUENCE)
            return
        it = self.mission[msg.seq]
        cur = 1 if msg.seq == self.mission_current else 0
        self._send(self.mav.mission_item_int_encode(
            src[0], src[1], it.seq, it.frame, it.command, cur, it.autocontinue, it.param1,
            it.param2, it.param3, it.param4, it.x, it.y, it.z, it.mission_type))

    _on_mission_request = _on_mission_request_int

    def _on_mission_ack(self, msg, src) -> None:
        pass  # end of a download; nothing to keep

    def _on_mission_clear_all(self, msg, src) -> None:
        if getattr(msg, "mission_type", 0) != 0:
            self._mission_ack(src, px4.MAV_MISSION_UNSUPPORTED, msg.mission_type)
            return
        if self._upload is not None:
            self._mission_ack(src, px4.MAV_MISSION_ERROR)
            return
        self._set_mission([])
        self._mission_ack(src, px4.MAV_MISSION_ACCEPTED)

    def _on_mission_set_current(self, msg, src) -> None:
        if 0 <= msg.seq < len(self.mission):
            self.mission_current, self.mission_done = msg.seq, False
            self._send_mission_current()

    # --- timers ---
    def _service_timers(self, now: float) -> None:
        up = self._upload
        if up is not None:
            if now - up.last_activity > self.config.mission_timeout_s:
                self._text("Mission upload timeout: operation aborted")
                self._mission_ack(up.partner, 15)  # MAV_MISSION_OPERATION_CANCELLED
                self._upload = None
            elif now - up.last_request > self.config.mission_rerequest_s:
                self._request_item(up, now)
        for due, cmd, src in list(self.pending_acks):
            if now >= due:
                self.pending_acks.remove((due, cmd, src))
                msg = self._deferred.pop((cmd, src), None)
                if msg is not None:
                    self._ack(cmd, self._execute_safely(msg), src)
        if self._reached_queue:
            for entry in list(self._reached_queue):
                self._send(self.mav.mission_item_reached_encode(entry[0]))
                entry[1] -= 1
                if entry[1] <= 0:
                    self._reached_queue.remove(entry)
        # failsafes (wall clock: these are link timeouts, not flight dynamics)
        if self.mode.name == "OFFBOARD" and now - self.last_setpoint > self.param("COM_OF_LOSS_T"):
            self._failsafe("offboard signal lost", int(self.param("COM_OBL_RC_ACT")),
                           {3: "AUTO.RTL", 4: "AUTO.LAND"})
        dll = int(self.param("NAV_DLL_ACT"))
        if dll and self.armed and self.peer_heartbeat:
            silent = now - max(self.peer_heartbeat.values())
            if silent > self.param("COM_DL_LOSS_T") and not self._dl_lost:
                self._dl_lost = True
                self._failsafe("data link lost", dll, {2: "AUTO.RTL", 3: "AUTO.LAND"})
            elif silent < 1.0:
                self._dl_lost = False

    def _failsafe(self, why: str, action: int, mapping: dict[int, str]) -> None:
        """Run a failsafe action; actions not in ``mapping`` hold (no RC here, so PX4's
        position/altitude/manual fallbacks end in hold too). Offboard-loss 6/7 disarm."""
        self.failsafe = why
        if why.startswith("offboard") and action in (6, 7):
            self._text(f"Failsafe: {why} -> disarm", 2)
            self._disarm("failsafe")
            self._set_mode("AUTO.LOITER", why)
            return
        target = mapping.get(action, "AUTO.LOITER")
        self._text(f"Failsafe: {why} -> {target}", 2)
        self._set_mode(target, "failsafe")

    # --- physics ---
    def _physics(self, dt: float, now: float) -> None:
        self.sim_time += dt
        if self.armed:
            self.battery_pct = max(0.0, self.battery_pct - self.config.battery_drain_pct_s * dt)
        if not self.armed:
            self.vel = [0.0, 0.0, 0.0]
            return
        target, speed = self._target()
        if target is None:
            target = self.pos
        new = self._step(target, speed, dt)
        self.vel = [(n - p) / dt if dt > 0 else 0.0 for n, p in zip(new, self.pos)]
        self.pos = new
        if self.pos[2] > 0.0:
            self.pos[2] = 0.0
        horiz = math.hypot(self.vel[0], self.vel[1])
        if self.setpoint_yaw is not None and self.mode.name == "OFFBOARD":
            self.yaw = self.setpoint_yaw
        elif horiz > 0.2:
            self.yaw = math.atan2(self.vel[1], self.vel[0])
        was_landed = self.landed
        self.landed = self.pos[2] > -0.05 and self.vel[2] >= -0.01
        if self.landed and not was_landed:
            self.landed_since = self.sim_time
            self.events.append((now, "landed"))
        if self.landed:
            if self.mode.name == "AUTO.LAND":
                if self.sim_time - self.landed_since > self.param("COM_DISARM_LAND"):
                    self._disarm("landed")
            elif (self.mode.name != "OFFBOARD" and self.sim_time - max(self.landed_since, self.armed_at)
                  > self.param("COM_DISARM_PRFLT")):
                self._disarm("auto disarm: no takeoff")
        self._check_geofence()

    def _check_geofence(self) -> None:
        limit = self.param("GF_MAX_HOR_DIST")
        if limit > 0 and math.hypot(self.pos[0], self.pos[1]) > limit and not self.failsafe:
            action = int(self.param("GF_ACTION"))
            if action == 1:
                return
            self._failsafe("geofence breached", action, {3: "AUTO.RTL", 5: "AUTO.LAND"})

    def _step(self, target, speed: float, dt: float) -> list[float]:
        dx, dy = target[0] - self.pos[0], target[1] - self.pos[1]
        dz = target[2] - self.pos[2]
        d = math.hypot(dx, dy)
        step = speed * dt
        if d > step:
            dx, dy = dx * step / d, dy * step / d
        zstep = (self.param("MPC_LAND_SPEED") if self.mode.name == "AUTO.LAND"
                 else self.config.max_climb_m_s) * dt
        dz = max(-zstep, min(zstep, dz))
        return [self.pos[0] + dx, self.pos[1] + dy, self.pos[2] + dz]

    def _target(self) -> tuple[list[float] | tuple[float, ...] | None, float]:
        cruise = min(self.config.max_speed_m_s,
                     self.speed_override if self.speed_override else self.config.max_speed_m_s)
        name = self.mode.name
        if name == "OFFBOARD":
            return self.setpoint, self.config.max_speed_m_s
        if name == "AUTO.TAKEOFF":
            if self.pos[2] <= -self.takeoff_alt + 0.05:
                self._set_mode("AUTO.LOITER", "takeoff complete")
            return [self.hold_pos[0], self.hold_pos[1], -self.takeoff_alt], cruise
        if name == "AUTO.LAND":
            return [self.pos[0], self.pos[1], 0.0], cruise
        if name == "AUTO.RTL":
            if math.hypot(self.pos[0], self.pos[1]) < 0.3:
                self._set_mode("AUTO.LAND", "home reached")
            return [0.0, 0.0, self.pos[2]], cruise
        if name == "AUTO.MISSION":
            return self._mission_target(), cruise
        if self.landed and name == "AUTO.LOITER":
            return None, cruise
        return self.hold_pos, cruise

    def _item_ned(self, it: MissionItem) -> list[float]:
        n, e = self.proj.project(it.x / 1e7, it.y / 1e7)
        alt = it.z if it.frame in (px4.MAV_FRAME_GLOBAL_RELATIVE_ALT,
                                   px4.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT) else it.z - self.config.home.alt_m
        return [n, e, -alt]

    def _mission_target(self) -> list[float] | None:
        if self.mission_done or not self.mission:
            return self.hold_pos
        # non-positional items execute at once
        while self.mission_current < len(self.mission):
            it = self.mission[self.mission_current]
            if it.command == px4.MAV_CMD_DO_CHANGE_SPEED:
                if math.isfinite(it.param2) and it.param2 > 0:
                    self.speed_override = it.param2
                self._advance(reached=False)
                continue
            break
        if self.mission_done:
            return self.hold_pos
        it = self.mission[self.mission_current]
        if it.command == px4.MAV_CMD_NAV_LAND:
            self._set_mode("AUTO.LAND", "mission land item")
            return None
        if it.command == px4.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            self._set_mode("AUTO.RTL", "mission RTL item")
            return None
        tgt = self._item_ned(it)
        if it.command == px4.MAV_CMD_NAV_TAKEOFF:
            tgt = [self.pos[0], self.pos[1], tgt[2]]
        if self.pos[2] > 0.5 * tgt[2]:
            return [self.pos[0], self.pos[1], tgt[2]]  # implicit takeoff: climb first
        acc = it.param2 if math.isfinite(it.param2) and it.param2 > 0 else self.param("NAV_ACC_RAD")
        horiz = math.hypot(tgt[0] - self.pos[0], tgt[1] - self.pos[1])
        if horiz <= acc and abs(tgt[2] - self.pos[2]) <= self.param("NAV_MC_ALT_RAD"):
            if self._wp_hold_until is None:
                hold = it.param1 if math.isfinite(it.param1) else 0.0
                self._wp_hold_until = self.sim_time + min(max(0.0, hold), 3600.0)
            if self.sim_time >= self._wp_hold_until:
                self._wp_hold_until = None
                self._advance(reached=True)
        return tgt

    def _advance(self, reached: bool) -> None:
        seq = self.mission_current
        if reached:
            self._reached_queue.append([seq, max(1, self.config.reached_repeats)])
        if seq + 1 >= len(self.mission):
            self.mission_done = True
            self.hold_pos = list(self.pos)
            self._text("Mission finished, loitering", 6)
        else:
            self.mission_current = seq + 1
        self._send_mission_current()

    # --- telemetry ---
    def _base_mode(self) -> int:
        bm = px4.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
        if self.armed:
            bm |= px4.MAV_MODE_FLAG_SAFETY_ARMED
        return bm

    def _send_heartbeat(self) -> None:
        status = 5 if self.failsafe else (4 if self.armed else 3)  # CRITICAL/ACTIVE/STANDBY
        self._send(self.mav.heartbeat_encode(px4.MAV_TYPE_QUADROTOR, px4.MAV_AUTOPILOT_PX4,
                                             self._base_mode(), self.mode.custom_mode, status))

    def _boot_ms(self) -> int:
        return int(self.sim_time * 1000) & 0xFFFFFFFF

    def _send_local_position(self) -> None:
        x, y, z = self.pos
        vx, vy, vz = self.vel
        self._send(self.mav.local_position_ned_encode(self._boot_ms(), x, y, z, vx, vy, vz))

    def _send_attitude(self) -> None:
        self._send(self.mav.attitude_encode(self._boot_ms(), 0.0, 0.0, self.yaw, 0.0, 0.0, 0.0))

    def _send_global_position(self) -> None:
        x, y, z = self.pos
        vx, vy, vz = self.vel
        lat, lon = self.proj.reproject(x, y)
        hdg = int(math.degrees(self.yaw) % 360 * 100)
        self._send(self.mav.global_position_int_encode(
            self._boot_ms(), int(round(lat * 1e7)), int(round(lon * 1e7)),
            int((self.config.home.alt_m - z) * 1000), int(-z * 1000),
            int(vx * 100), int(vy * 100), int(vz * 100), hdg))

    def _send_sys_status(self) -> None:
        """PX4's SYS_STATUS: a sensor is present when fitted, healthy unless it has an error or
        warning, enabled when present or unhealthy; PREARM_CHECK while armable in this mode."""
        S = SENSOR_BITS
        present = S["gyro"] | S["accel"] | S["mag"] | S["baro"] | S["gps"] | S["ahrs"] \
            | S["battery"] | S["motors"]
        health = present | S["rc"]  # no RC fitted and none required: no warning, so "healthy"
        if self.battery_pct < 15:
            health &= ~S["battery"]
        if not self.prearm_failure():
            health |= MAV_SYS_STATUS_PREARM_CHECK
        enabled = present | (~health & (present | S["rc"]))
        volts = 12.0 + 4.8 * self.battery_pct / 100.0  # a 4S pack
        self._send(self.mav.sys_status_encode(present, enabled, health, 100, int(volts * 1000),
                                              -1, int(self.battery_pct), 0, 0, 0, 0, 0, 0))

    def _send_extended_sys_state(self) -> None:
        landed_state = 1 if self.landed else (4 if self.mode.name == "AUTO.LAND" else 2)
        self._send(self.mav.extended_sys_state_encode(0, landed_state))

    def _send_autopilot_version(self) -> None:
        # what this sim implements, in PX4's encoding of the version (major.minor.patch.type)
        caps = (CAP["MISSION_FLOAT"] | CAP["MISSION_INT"] | CAP["PARAM_ENCODE_BYTEWISE"]
                | CAP["SET_POSITION_TARGET_LOCAL_NED"] | CAP["MAVLINK2"])
        version = (1 << 24) | (15 << 16) | (0 << 8) | 255  # 1.15.0 official
        self._send(self.mav.autopilot_version_encode(
            caps, version, version, 0, 0, [0] * 8, [0] * 8, [0] * 8, 0, 0,
            0x5350000000000000 | self.config.sysid))

    def _send_home(self) -> None:
        h = self.config.home
        self._send(self.mav.home_position_encode(h.lat_e7, h.lon_e7, int(h.alt_m * 1000),
                                                 0.0, 0.0, 0.0, [1.0, 0.0, 0.0, 0.0],
                                                 0.0, 0.0, 0.0, self._boot_ms() * 1000))

    def _send_mission_current(self) -> None:
        state = (1 if not self.mission else 5 if self.mission_done else
                 3 if self.mode.name == "AUTO.MISSION" else 2)
        self._send(self.mav.mission_current_encode(self.mission_current, len(self.mission), state, 0))

    def _send_slow(self) -> None:
        for mid in (1, 245, 242, 42):
            self._streams[mid]()
