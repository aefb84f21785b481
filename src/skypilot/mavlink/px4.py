"""PX4 flight modes as MAVLink carries them, and the MAVLink numbers this package uses.

PX4 packs its mode into ``HEARTBEAT.custom_mode``: main mode in bits 16-23, sub mode in bits
24-31 (px4_custom_mode.h). A mode is requested with ``MAV_CMD_DO_SET_MODE`` (176), param1 =
``MAV_MODE_FLAG_CUSTOM_MODE_ENABLED`` (1), param2 = main mode, param3 = sub mode.
"""

from __future__ import annotations

from dataclasses import dataclass

from pymavlink.dialects.v20 import common as mavlink2

from skypilot.errors import RefusedInputError

# --- MAVLink enums we speak (numbers from common.xml, named as PX4 users know them) ---
MAV_TYPE_QUADROTOR = mavlink2.MAV_TYPE_QUADROTOR
MAV_TYPE_GCS = mavlink2.MAV_TYPE_GCS
MAV_TYPE_ONBOARD_CONTROLLER = mavlink2.MAV_TYPE_ONBOARD_CONTROLLER  # 18
MAV_AUTOPILOT_PX4 = mavlink2.MAV_AUTOPILOT_PX4                      # 12
MAV_AUTOPILOT_INVALID = mavlink2.MAV_AUTOPILOT_INVALID              # 8
MAV_COMP_ID_AUTOPILOT1 = 1
MAV_COMP_ID_ONBOARD_COMPUTER = 191
MAV_MODE_FLAG_SAFETY_ARMED = mavlink2.MAV_MODE_FLAG_SAFETY_ARMED    # 128
MAV_MODE_FLAG_CUSTOM_MODE_ENABLED = mavlink2.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED  # 1

MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_RETURN_TO_LAUNCH = 20
MAV_CMD_NAV_LAND = 21
MAV_CMD_NAV_TAKEOFF = 22
MAV_CMD_DO_CHANGE_SPEED = 178
MAV_CMD_DO_SET_MODE = 176
MAV_CMD_DO_SET_MISSION_CURRENT = 224
MAV_CMD_COMPONENT_ARM_DISARM = 400
MAV_CMD_REQUEST_MESSAGE = 512

MAV_FRAME_GLOBAL = 0
MAV_FRAME_LOCAL_NED = 1
MAV_FRAME_MISSION = 2
MAV_FRAME_GLOBAL_RELATIVE_ALT = 3
MAV_FRAME_GLOBAL_INT = 5
MAV_FRAME_GLOBAL_RELATIVE_ALT_INT = 6
MAV_FRAME_BODY_NED = 8

MAV_RESULT_NAMES = {
    0: "ACCEPTED", 1: "TEMPORARILY_REJECTED", 2: "DENIED", 3: "UNSUPPORTED", 4: "FAILED",
    5: "IN_PROGRESS", 6: "CANCELLED", -1: "NO_ACK",
}
MAV_RESULT_ACCEPTED, MAV_RESULT_TEMPORARILY_REJECTED, MAV_RESULT_DENIED = 0, 1, 2
MAV_RESULT_UNSUPPORTED, MAV_RESULT_FAILED, MAV_RESULT_IN_PROGRESS = 3, 4, 5

MAV_MISSION_RESULT_NAMES = {
    0: "MAV_MISSION_ACCEPTED", 1: "MAV_MISSION_ERROR", 2: "MAV_MISSION_UNSUPPORTED_FRAME",
    3: "MAV_MISSION_UNSUPPORTED", 4: "MAV_MISSION_NO_SPACE", 5: "MAV_MISSION_INVALID",
    6: "MAV_MISSION_INVALID_PARAM1", 7: "MAV_MISSION_INVALID_PARAM2",
    8: "MAV_MISSION_INVALID_PARAM3", 9: "MAV_MISSION_INVALID_PARAM4",
    10: "MAV_MISSION_INVALID_PARAM5_X", 11: "MAV_MISSION_INVALID_PARAM6_Y",
    12: "MAV_MISSION_INVALID_PARAM7", 13: "MAV_MISSION_INVALID_SEQUENCE",
    14: "MAV_MISSION_DENIED", 15: "MAV_MISSION_OPERATION_CANCELLED",
}
MAV_MISSION_ACCEPTED, MAV_MISSION_ERROR, MAV_MISSION_UNSUPPORTED_FRAME = 0, 1, 2
MAV_MISSION_UNSUPPORTED, MAV_MISSION_NO_SPACE, MAV_MISSION_INVALID_SEQUENCE = 3, 4, 13
MAV_MISSION_DENIED = 14

# SET_POSITION_TARGET_LOCAL_NED.type_mask: ignore velocity, acceleration and yaw rate,
# use position + yaw (0x09F8, MAVSDK's send_position_ned).
TYPE_MASK_POSITION_YAW = 2552
# position + velocity (feed-forward) + yaw: ignore acceleration and yaw rate (0x09C0)
TYPE_MASK_POSITION_VELOCITY_YAW = 2496
TYPE_MASK_POSITION = 3576


@dataclass(frozen=True)
class Px4Mode:
    name: str
    main: int
    sub: int = 0

    @property
    def custom_mode(self) -> int:
        return (self.main << 16) | (self.sub << 24)

    def set_mode_params(self) -> tuple[float, float, float]:
        """(param1, param2, param3) of MAV_CMD_DO_SET_MODE for this mode."""
        return float(MAV_MODE_FLAG_CUSTOM_MODE_ENABLED), float(self.main), float(self.sub)


PX4_MODES: dict[str, Px4Mode] = {m.name: m for m in (
    Px4Mode("MANUAL", 1), Px4Mode("ALTCTL", 2), Px4Mode("POSCTL", 3),
    Px4Mode("AUTO.READY", 4, 1), Px4Mode("AUTO.TAKEOFF", 4, 2), Px4Mode("AUTO.LOITER", 4, 3),
    Px4Mode("AUTO.MISSION", 4, 4), Px4Mode("AUTO.RTL", 4, 5), Px4Mode("AUTO.LAND", 4, 6),
    Px4Mode("ACRO", 5), Px4Mode("OFFBOARD", 6), Px4Mode("STABILIZED", 7),
)}

# The words our services and parameters use, mapped to PX4 modes.
MODE_ALIASES = {
    "mission": "AUTO.MISSION", "hold": "AUTO.LOITER", "loiter": "AUTO.LOITER",
    "rtl": "AUTO.RTL", "land": "AUTO.LAND", "takeoff": "AUTO.TAKEOFF", "offboard": "OFFBOARD",
    "position": "POSCTL",
}


def px4_mode(name: str) -> Px4Mode:
    """Look a mode up by PX4 name (``AUTO.LOITER``) or alias (``hold``)."""
    key = MODE_ALIASES.get(name.lower(), name.upper())
    try:
        return PX4_MODES[key]
    except KeyError:
        raise RefusedInputError(f"unknown PX4 mode {name!r}; known: {', '.join(PX4_MODES)}") from None


def decode_custom_mode(custom_mode: int) -> tuple[int, int]:
    return (custom_mode >> 16) & 0xFF, (custom_mode >> 24) & 0xFF


def mode_name(custom_mode: int) -> str:
    """PX4 mode name for a HEARTBEAT.custom_mode, or ``UNKNOWN(main,sub)``."""
    main, sub = decode_custom_mode(custom_mode)
    for m in PX4_MODES.values():
        if m.main == main and (m.sub == sub or m.main != 4):
            return m.name
    return f"UNKNOWN({main},{sub})"


def result_name(result: int) -> str:
    return MAV_RESULT_NAMES.get(result, f"MAV_RESULT({result})")


def mission_result_name(code: int) -> str:
    return MAV_MISSION_RESULT_NAMES.get(code, f"MAV_MISSION_RESULT({code})")
