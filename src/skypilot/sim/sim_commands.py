"""``SimVehicle``'s command side: offboard setpoints, COMMAND_LONG -> COMMAND_ACK, arming and
its pre-arm checks, mode requests, message intervals, and PX4 parameters."""

from __future__ import annotations

import logging
import math
import struct
import time

from skypilot.mavlink import px4
from skypilot.mavlink import px4_events as ev

from .sim_config import (
    MAV_CMD_GET_MESSAGE_INTERVAL,
    MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES,
    MAV_CMD_SET_MESSAGE_INTERVAL,
    MSG_AUTOPILOT_VERSION,
    PARAM_INT32,
)

log = logging.getLogger("skypilot.sim.vehicle")


class CommandsMixin:
    """Commands, arming, modes and parameters (mixed into ``SimVehicle``)."""

    # declared for the type checker (SimVehicle.__init__ sets them); no class defaults
    setpoint: tuple[float, float, float] | None
    setpoint_yaw: float | None
    last_setpoint: float
    _rx_time: float | None
    _wp_hold_until: float | None

    def _on_set_position_target_local_ned(self, msg, src) -> None:
        if msg.coordinate_frame not in (px4.MAV_FRAME_LOCAL_NED, px4.MAV_FRAME_BODY_NED):
            return  # PX4 ignores other frames for this message
        # stamped on arrival, as PX4's receiver publishes offboard_control_mode with the time
        # it heard the setpoint (not when this loop got round to it)
        now = self._rx_time if self._rx_time is not None else time.monotonic()
        self.last_setpoint = max(self.last_setpoint, now)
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
        """PX4's offboard check (9ececfd, commander offboardCheck.cpp): a setpoint heard less
        than COM_OF_LOSS_T before ``now`` (default: the arrival of the message being handled, a
        mode request judged when it came, as PX4's commander does; else now). PX4 asks nothing
        of the stream's rate or age: its docs' "> 2 Hz for a second" is advice, not a check."""
        if now is None:
            now = self._rx_time if self._rx_time is not None else time.monotonic()
        return now - self.last_setpoint < self.param("COM_OF_LOSS_T")

    def _on_command_long(self, msg, src) -> None:
        cmd = msg.command
        if self.faults.command_drop.get(cmd, 0) > 0:  # lost on the way in (FaultConfig.command_drop)
            self.faults.command_drop[cmd] -= 1
            self.events.append((time.monotonic(), f"command {cmd} dropped"))
            return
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
            # param7 AMSL; NaN: MIS_TAKEOFF_ALT above home (local z measured from the origin)
            alt = msg.param7 - self.config.home.alt_m if math.isfinite(msg.param7) else \
                self.param("MIS_TAKEOFF_ALT") - self.home_ned[2]
            # a target not above the vehicle: PX4 stays where it is (and auto-disarms)
            self.takeoff_alt = alt if alt > 0.1 - self.pos[2] else -self.pos[2]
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
        if self.mode.name in ("AUTO.LAND", "AUTO.RTL") and not forced:
            self._text(f"Arming denied: not armable in {self.mode.name}")
            return R.MAV_RESULT_DENIED
        failures = self.prearm_checks()
        if failures and not forced:
            # commander: every refused arm is TEMPORARILY_REJECTED, "Resolve system health
            # failures first"; the failing checks themselves are in its periodic report
            for name, text, _ in failures:
                if not name:  # a failure PX4 has no check event for here: a text of its own
                    self._text(f"Preflight Fail: {text}", 2)
            self._report_arm_denied()
            return R.MAV_RESULT_TEMPORARILY_REJECTED
        self.armed = True
        self.armed_at = self.sim_time
        self.landed_since = self.sim_time
        self._reset_home()
        self._text("Armed by external command", 6, tab=True)
        self._send_heartbeat()
        return R.MAV_RESULT_ACCEPTED

    def _mode_group(self) -> int:
        """PX4's navigation mode group bit of the current mode (its nav_state)."""
        return ev.mode_group(self.mode.name)

    def check_events(self) -> list[tuple[str, int, int, int, int]]:
        """PX4's arming check report, as measured on PX4 SITL: (event name, log level, mode
        groups in its arguments, health component index, mode groups it blocks). PX4 shows a
        check that blocks nothing with all mode groups (reportedModes), at info or warning."""
        ALL, OFFBOARD, MISSION = 0xFFFFFFFF, 1 << 14, 1 << 3
        out: list[tuple[str, int, int, int, int]] = []
        if not self.estimator_ready():  # EKF2 converging: no attitude, no position yet
            out.append(("check_modes_attitude", 2, ALL, 16, ALL))
        if not self.position_valid():  # converging, or no horizontal source (GNSS off, no vision)
            out += [("check_modes_local_pos", 3, ALL, 17, ALL),
                    ("check_modes_global_pos", 3, ALL, 24, ALL)]
        if not self.mission:
            out.append(("check_modes_mission", 6, MISSION, 20, MISSION))
        if not self.offboard_signal_ok():
            out.append(("check_modes_offboard_signal", 3, OFFBOARD, 20, OFFBOARD))
        out.append(("check_modes_manual_control", 4, ALL, 7, 0))  # no RC, none required
        if not self.gcs_heard_within(self.param("COM_DL_LOSS_T")):
            required = int(self.param("NAV_DLL_ACT")) > 0
            out.append(("check_rc_dl_no_dllink", 3 if required else 6, ALL, 12,
                        ALL if required else 0))
        return out

    def prearm_checks(self) -> list[tuple[str, str, int]]:
        """The failing checks that refuse arming in the current mode: (event name or "",
        text, health component index); empty when armable."""
        out: list[tuple[str, str, int]] = []
        if self.faults.preflight_fail:
            out.append(("", self.faults.preflight_fail, 20))
        group = self._mode_group()
        for name, _, _, component, blocks in self.check_events():
            if blocks & group:
                out.append((name, ev.EVENT_BY_NAME[name].message, component))
        if self.battery_pct < 15:
            out.append(("", "low battery", 11))
        if self.mode.name in ("AUTO.LAND", "AUTO.RTL"):
            out.append(("", f"not armable in {self.mode.name}", 0))
        return out

    def prearm_failure(self) -> str:
        """Why arming in the current mode would be refused; "" when armable."""
        failures = self.prearm_checks()
        return failures[0][1] if failures else ""

    def _disarm(self, why: str) -> None:
        self.armed = False
        self.vel = [0.0, 0.0, 0.0]
        self._text("Disarmed by external command" if why == "commanded" else f"Disarmed: {why}",
                   6, tab=why == "commanded")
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
        if name in self.faults.mode_nack:  # injected (FaultConfig.mode_nack)
            self._text(f"sim: injected refusal of {name}")
            return self.faults.mode_nack[name]
        if name == "OFFBOARD" and self.setpoint is None:
            self.setpoint = (self.pos[0], self.pos[1], self.pos[2])
        self.failsafe = ""
        if name == "AUTO.MISSION" and self.mission_done:
            self.mission_current, self.mission_done = 0, False
        self._set_mode(name, "commanded")
        return R.MAV_RESULT_ACCEPTED

    def _on_setup_signing(self, msg, src) -> None:
        """SETUP_SIGNING, as PX4 versions with signing take it: the key is stored and from
        then on every frame is signed and unsigned ones refused (MAV_SIGN_CFG 2). All zeros
        turns signing off."""
        key = bytes(msg.secret_key)
        signing = self.mav.signing
        if len(key) != 32 or not any(key):
            signing.secret_key, signing.sign_outgoing = None, False
            self._text("Signing disabled", 6)
            return
        signing.secret_key, signing.sign_outgoing, signing.link_id = key, True, 0
        signing.timestamp = max(signing.timestamp, int(msg.initial_timestamp))
        self._text("Signing key set", 6)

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
