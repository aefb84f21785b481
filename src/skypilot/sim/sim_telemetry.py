"""``SimVehicle``'s telemetry: HEARTBEAT and the streamed messages, AUTOPILOT_VERSION."""

from __future__ import annotations

import math

from skypilot.mavlink import px4

from .sim_config import CAP, MAV_SYS_STATUS_PREARM_CHECK, SENSOR_BITS


class TelemetryMixin:
    """HEARTBEAT, streamed telemetry and AUTOPILOT_VERSION (mixed into ``SimVehicle``)."""

    # PX4's heading error in what it reports (ATTITUDE, GLOBAL_POSITION_INT's hdg), radians; the vehicle
    # flies and the radar sees by its true heading. s21 m7 on PX4 SIH with GNSS off: PX4's yaw jumped
    # 13.8 deg off SIH's truth within one scan and the localizer, fitting with it, lost its lock. 0: none
    heading_error_rad: float = 0.0

    def reported_yaw(self) -> float:
        return self.yaw + self.heading_error_rad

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
        x, y, z = self.estimate_ned()
        vx, vy, vz = self.vel
        self._send(self.mav.local_position_ned_encode(self._boot_ms(), x, y, z, vx, vy, vz))

    def _send_attitude(self) -> None:
        if not self.estimator_ready():  # PX4 sends no attitude before EKF2 has one (~34 s)
            return
        self._send(self.mav.attitude_encode(self._boot_ms(), 0.0, 0.0, self.reported_yaw(), 0.0, 0.0, 0.0))

    def _send_global_position(self) -> None:
        if not self.estimator_ready():  # nor a global position
            return
        x, y, z = self.estimate_ned()
        vx, vy, vz = self.vel
        lat, lon = self.proj.reproject(x, y)
        hdg = int(math.degrees(self.reported_yaw()) % 360 * 100)
        self._send(self.mav.global_position_int_encode(
            self._boot_ms(), int(round(lat * 1e7)), int(round(lon * 1e7)),
            int((self.config.home.alt_m - z) * 1000), int((self.home_ned[2] - z) * 1000),
            int(vx * 100), int(vy * 100), int(vz * 100), hdg))

    def _send_sys_status(self) -> None:
        """PX4's SYS_STATUS: a sensor is present when fitted, healthy unless it has an error or
        warning, enabled when present or unhealthy; PREARM_CHECK while armable in this mode."""
        S = SENSOR_BITS
        present = S["gyro"] | S["accel"] | S["mag"] | S["baro"] | S["gps"] | S["ahrs"] \
            | S["battery"] | S["motors"] | S["attitude"] | S["position"]
        health = present | S["rc"]  # no RC fitted and none required: no warning, so "healthy"
        if self.battery_pct < 15:
            health &= ~S["battery"]
        if not self.position_valid():  # PX4: local_position_estimate -> XY_POSITION_CONTROL
            health &= ~S["position"]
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
        h, (x, y, z) = self.home, self.home_ned
        if not self.home_has_local():  # PX4's first home: the GNSS fix, local 0 (sim_estimator.py)
            h, (x, y, z) = self.gnss_home(), (0.0, 0.0, 0.0)
        self._send(self.mav.home_position_encode(h.lat_e7, h.lon_e7, int(round(h.alt_m * 1000)),
                                                 x, y, z, [1.0, 0.0, 0.0, 0.0],
                                                 0.0, 0.0, 0.0, self._boot_ms() * 1000))

    def _send_mission_current(self) -> None:
        state = (1 if not self.mission else 5 if self.mission_done else
                 3 if self.mode.name == "AUTO.MISSION" else 2)
        self._send(self.mav.mission_current_encode(self.mission_current, len(self.mission), state, 0))

    def _send_slow(self) -> None:
        for mid in (1, 245, 242, 42):
            self._streams[mid]()
