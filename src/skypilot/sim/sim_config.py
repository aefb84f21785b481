"""The simulated vehicle's settings and PX4 constants: ``SimConfig``, the PX4 parameters
it models (``DEFAULT_PARAMS``), SYS_STATUS sensor bits and mission item rules."""

from __future__ import annotations

from dataclasses import dataclass, field

from skypilot.grid import GridMap
from skypilot.mavlink import px4
from skypilot.mavlink.frames import GeoPoint
from skypilot.mavlink.mission import MissionItem
from skypilot.mavlink.transport import parse_url
from skypilot.validation import ValidationError, check_int, check_number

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
    "EKF2_HGT_REF": (1, PARAM_INT32),       # 0 baro, 1 GNSS, 2 range finder, 3 vision
    "EKF2_RNG_CTRL": (1, PARAM_INT32),      # 0 off, 1 conditional, 2 enabled
    # the horizontal position source (sim_vision.py): GNSS and external vision, as PX4 9ececfd
    "EKF2_GPS_CTRL": (7, PARAM_INT32),      # bit 0 lat/lon
    "EKF2_EV_CTRL": (15, PARAM_INT32),      # bit 0 horizontal position
    "EKF2_EV_DELAY": (0.0, PARAM_REAL32),   # ms: the age PX4 gives each vision sample
    "EKF2_EVP_NOISE": (0.1, PARAM_REAL32),
    "EKF2_EVP_GATE": (5.0, PARAM_REAL32),   # SD: the vision position's innovation gate (sim_vision)
    "EKF2_EV_NOISE_MD": (0, PARAM_INT32),
    "EKF2_NOAID_TOUT": (5000000, PARAM_INT32),  # us of dead reckoning before the position is invalid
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
               "attitude": _M.MAV_SYS_STATUS_SENSOR_ATTITUDE_STABILIZATION,
               "position": _M.MAV_SYS_STATUS_SENSOR_XY_POSITION_CONTROL,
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
    # a HEARTBEAT at once on every mode change: kind, off by default (session 22). PX4 9ececfd
    # sends its 1 Hz stream only, so a mode it took shows up to 1 s later (the tier at 39cf21c); a
    # test about something else that needs the mode at once sets True and says why
    mode_heartbeat: bool = False
    max_speed_m_s: float = 5.0
    max_climb_m_s: float = 3.0
    # horizontal acceleration limit (m/s^2; 0: none, full speed in one physics step). PX4 SIH's
    # truth in OFFBOARD: p95 2.4-2.5, p99 2.9-3.0 m/s^2 (MPC_ACC_HOR 3); mission mode p99 1.9.
    # On by default at PX4's OFFBOARD figure (session 20): a vehicle that stops on the spot hid
    # what PX4 does (2.7 m of braking from 4 m/s); a test of the commanded geometry alone sets
    # 0 and says so (test_bridge_reanchor), docs/px4.md section 12 session 20 (F1)
    max_acc_m_s2: float = 3.0
    time_scale: float = 1.0
    mission_rerequest_s: float = 0.25
    mission_timeout_s: float = 5.0
    max_mission_items: int = 2000
    reached_repeats: int = 3
    legacy_mission_request: bool = False  # send deprecated MISSION_REQUEST instead of _INT
    battery_drain_pct_s: float = 0.02
    signing_key_file: str = ""
    # PX4's start-up and height estimate (sim_estimator.py); the defaults are PX4 SIH as
    # measured. Tests of something else may set estimator_startup_s 0 and the errors 0.
    estimator_startup_s: float = 30.0   # arming refused this long after boot (sim seconds)
    baro_bias_m: float = 0.5            # height error without the range finder as reference
    baro_swing_m: float = 1.6
    baro_period_s: float = 60.0
    range_error_m: float = 0.1          # height error with it
    home_jitter_m: float = 1.5          # pre-arm homes' altitude low by 0.5-1 x this
    position_wander_m: float = 50.0     # horizontal estimate this far off at the start-up's end
    position_settle_error_m: float = 3.0  # ... and this far off once aided, converging
    position_settle_s: float = 6.0      # ... to 5 % of it in this time (sim seconds)
    # with a start-up, HOME_POSITION is the GNSS fix with local (0, 0, 0) until this long after the
    # estimator first has a position (PX4 SIH 9ececfd: 2.0-2.4 s, P2 s21; sim_estimator.py)
    home_local_delay_s: float = 2.2
    range_finder: bool = True           # SIH has one: DISTANCE_SENSOR at 10 Hz
    # the estimate's horizontal error on GNSS, PX4 SIH against its truth: 0.4-1.2 m (sim_vision.py)
    gps_error_m: float = 0.8
    gps_error_swing_m: float = 0.4
    gps_error_period_s: float = 40.0
    # where its truth goes as PX4 SIH sends it (HIL_STATE_QUATERNION, 25 Hz): "" none, or
    # udpout:HOST:PORT (SIH: 127.0.0.1:19410 + instance; the sih_truth node listens there)
    truth_url: str = ""
    # AUTO.LAND commanded while moving: PX4 SIH carried on 1.2-1.5 m from 1.6-1.8 m/s (about
    # 1 m/s^2 of braking) before it came down where it stopped (docs/px4.md section 10); 0: it
    # stops at once
    land_brake_m_s2: float = 1.0
    # PX4 on vision position alone: its velocity estimate lags the truth (PX4 SIH: p95 0.46-0.54
    # m/s off, 0.7 m/s in a gap's turn, docs/px4_vision.md section 9), and in a vision gap it
    # dead-reckons on that. The estimate's velocity is ``1 - ev_velocity_lag`` of the true one
    # unless vision velocity is fused (EKF2_EV_CTRL bit 2: then the sample's error); 0: no lag
    ev_velocity_lag: float = 0.0
    params: dict[str, float] = field(default_factory=dict)  # overrides of DEFAULT_PARAMS
    # The world as it is (the truth map, unmapped obstacles included): flying into one of its
    # obstacle cells counts a collision (``collisions``). None: no world, nothing to hit.
    truth_map: GridMap | None = None
    truth_home_enu: tuple[float, float] = (0.0, 0.0)  # ENU metres of home (NED 0, 0) on truth_map

    def validate(self) -> None:
        """Every setting finite and in range (ValidationError naming it), checked before the
        sim's thread starts: a bad value must stop the caller, not the thread alone."""
        parse_url(self.url)
        if self.truth_url and parse_url(self.truth_url).scheme != "udpout":
            raise ValidationError(f"truth_url must be udpout:HOST:PORT, got {self.truth_url!r}")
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
        check_number("max_acc_m_s2", self.max_acc_m_s2, 0.0, 100.0)
        check_number("time_scale", self.time_scale, 0.0, 100.0, lo_open=True)
        check_number("mission_rerequest_s", self.mission_rerequest_s, 0.0, 10.0, lo_open=True)
        check_number("mission_timeout_s", self.mission_timeout_s, 0.0, 600.0, lo_open=True)
        check_int("max_mission_items", self.max_mission_items, 1, 65535)
        check_int("reached_repeats", self.reached_repeats, 0, 100)
        check_number("battery_drain_pct_s", self.battery_drain_pct_s, 0.0, 100.0)
        check_number("estimator_startup_s", self.estimator_startup_s, 0.0, 3600.0)
        check_number("baro_bias_m", self.baro_bias_m, -100.0, 100.0)
        check_number("baro_swing_m", self.baro_swing_m, -100.0, 100.0)
        check_number("baro_period_s", self.baro_period_s, 0.1, 1e6)
        check_number("range_error_m", self.range_error_m, -10.0, 10.0)
        check_number("home_jitter_m", self.home_jitter_m, 0.0, 100.0)
        check_number("position_wander_m", self.position_wander_m, 0.0, 1e5)
        check_number("position_settle_error_m", self.position_settle_error_m, 0.0, 1e3)
        check_number("position_settle_s", self.position_settle_s, 0.0, 3600.0)
        check_number("home_local_delay_s", self.home_local_delay_s, 0.0, 3600.0)
        check_number("land_brake_m_s2", self.land_brake_m_s2, 0.0, 100.0)
        check_number("ev_velocity_lag", self.ev_velocity_lag, 0.0, 1.0)
        check_number("gps_error_m", self.gps_error_m, 0.0, 100.0)
        check_number("gps_error_swing_m", self.gps_error_swing_m, 0.0, 100.0)
        check_number("gps_error_period_s", self.gps_error_period_s, 0.1, 1e6)
        if self.truth_map is not None and not isinstance(self.truth_map, GridMap):
            raise ValidationError(f"truth_map must be a GridMap, got {type(self.truth_map).__name__}")
        for i, v in enumerate(self.truth_home_enu):
            check_number(f"truth_home_enu[{i}]", v, -1e7, 1e7)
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

