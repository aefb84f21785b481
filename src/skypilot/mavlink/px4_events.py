"""PX4's events (MAVLink EVENT, id 410): ids, the common ones by name, and decoding.

PX4 explains refusals and failsafes through the events protocol (mavlink/libevents). An event id
is 32 bits: the top 8 the component (PX4's autopilot namespace is 1), the low 24 the FNV-1a
32-bit hash of the event's name masked to 24 bits (PX4 ``events::ID(name)``,
platforms/common/include/px4_platform_common/events.h). So a name read in PX4's source gives its
id without PX4's generated JSON metadata; ``EVENT_NAMES`` below is such a table (names and
messages from PX4's commander; the ids were checked against a table measured on PX4 by others).

``log_levels`` packs the internal level in the high nibble and the external (what a user sees)
in the low one (events::Log: 0 emergency ... 4 warning, 6 info, 8 protocol). Arguments are
little-endian, packed, in the order the event's ``send`` gives them; health and arming check
events start with the navigation mode groups (uint32) and the health component index (uint8).
PX4 sends events on every link (no GCS needed), numbers them (``sequence``, uint16), announces
the latest with CURRENT_EVENT_SEQUENCE, and re-sends on REQUEST_EVENT.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

PX4_COMPONENT = 1
LOG_NAMES = ("emergency", "alert", "critical", "error", "warning", "notice", "info", "debug",
             "protocol", "disabled")
LOG_ERROR, LOG_WARNING, LOG_INFO, LOG_PROTOCOL = 3, 4, 6, 8


def event_id(name: str, component: int = PX4_COMPONENT) -> int:
    """PX4's ``events::ID(name)``: component << 24 | (FNV-1a-32(name) & 0xFFFFFF)."""
    value = 0x811C9DC5
    for byte in name.encode():
        value = ((value ^ byte) * 0x01000193) & 0xFFFFFFFF
    return (component << 24) | (value & 0xFFFFFF)


@dataclass(frozen=True)
class EventInfo:
    name: str
    message: str       # PX4's message; {1}, {2} ... are the arguments
    args: str = ""     # struct format of the arguments after the check prefix ("" none)
    check: bool = False  # a health/arming check event: uint32 modes + uint8 component first
    roles: tuple[str, ...] = ()  # per argument: "action" / "cause" / "reason" (PX4 enums), "metres" or ""


# Names and messages as PX4's commander sends them (the ids of arming denied, the summaries and
# the mode / data-link checks also seen on PX4 SITL 9ececfd here, /work/px4/FINDINGS.md) (HealthAndArmingChecks, Commander.cpp,
# failsafe/framework.cpp). Enumerations in arguments are shown as numbers.
_EVENTS = (
    EventInfo("commander_arm_denied_resolve_failures",
              "Arming denied: Resolve system health failures first"),
    EventInfo("commander_arming_check_summary", "Arming check summary event", "<BIII"),
    EventInfo("commander_health_summary", "Health report summary event", "<BIII"),
    EventInfo("check_rc_dl_no_dllink", "No connection to the ground control station", check=True),
    EventInfo("check_modes_mission", "No valid mission available", check=True),
    EventInfo("check_modes_home_position", "Home position not set", check=True),
    EventInfo("check_modes_manual_control", "No manual control input", check=True),
    EventInfo("check_modes_global_pos", "No valid global position estimate", check=True),
    EventInfo("check_modes_local_pos", "No valid local position estimate", check=True),
    EventInfo("check_modes_attitude", "No valid attitude estimate", check=True),
    EventInfo("check_modes_offboard_signal", "No offboard signal", check=True),
    EventInfo("check_estimator_vert_vel_not_stable", "Vertical velocity unstable", check=True),
    EventInfo("check_estimator_heading_not_stable", "Heading estimate not stable", check=True),
    EventInfo("check_estimator_high_accel_bias", "High Accelerometer Bias", check=True),
    EventInfo("check_imu_gyro_inconsistent", "Gyro inconsistent between IMUs", check=True),
    EventInfo("check_imu_accel_inconsistent", "Accel inconsistent between IMUs", check=True),
    EventInfo("check_system_usb_connected", "USB connected", check=True),
    EventInfo("commander_arm_denied_calibrating", "Arming denied: calibrating"),
    EventInfo("commander_arm_denied_throttle_center", "Arming denied: throttle above center"),
    EventInfo("commander_failsafe_enter", "{3}: switching to {2}", "<IBB",
              roles=("", "action", "cause")),
    EventInfo("commander_failsafe_enter_generic", "Failsafe activated: switching to {2}", "<IB",
              roles=("", "action")),
    EventInfo("commander_failsafe_enter_generic_hold",
              "Failsafe activated: switching to {2} in {3} seconds", "<IBH",
              roles=("", "action")),
    EventInfo("commander_failsafe_enter_hold", "{4}: switching to {2} in {3} seconds", "<IBHB",
              roles=("", "action", "", "cause")),
    EventInfo("commander_failsafe_enter_generic_warn", "Failsafe warning:", "<I"),
    EventInfo("commander_failsafe_enter_warn", "Failsafe warning: {2}", "<IB",
              roles=("", "cause")),
    EventInfo("commander_failsafe_enter_autopilot_disengaged",
              "Failsafe activated: Autopilot disengaged, switching to {2}", "<IB",
              roles=("", "action")),
    EventInfo("commander_failsafe_enter_low_bat", "Low battery level, return advised"),
    EventInfo("commander_failsafe_enter_crit_bat_warn", "Critical battery level, land now"),
    # what PX4 says in every flight (Commander.cpp, navigator's mission.cpp / mission_base.cpp)
    EventInfo("commander_armed_by", "Armed by {1}", "<B", roles=("reason",)),
    EventInfo("commander_disarmed_by", "Disarmed by {1}", "<B", roles=("reason",)),
    EventInfo("commander_takeoff_detected", "Takeoff detected"),
    EventInfo("commander_landing_detected", "Landing detected"),
    EventInfo("mission_execute", "Executing Mission"),
    EventInfo("mission_climb_before_start", "Climb to {1} above home", "<f", roles=("metres",)),
    EventInfo("mission_finished", "Mission finished, landed"),
    EventInfo("mission_finished_loiter", "Mission finished, loitering"),
)
EVENT_NAMES: dict[int, EventInfo] = {event_id(e.name): e for e in _EVENTS}
EVENT_BY_NAME: dict[str, EventInfo] = {e.name: e for e in _EVENTS}
_CHECK_PREFIX = "<IB"

# PX4's failsafe_action_t and failsafe_cause_t (src/lib/events/enums.json), for the messages
FAILSAFE_ACTIONS = {0: "none", 1: "warning", 2: "fallback: position", 3: "fallback: altitude",
                    4: "fallback: stabilized", 5: "hold", 6: "RTL", 7: "land", 8: "descend",
                    9: "disarm", 10: "terminate"}
FAILSAFE_CAUSES = {0: "generic", 1: "manual control loss", 2: "GCS connection loss",
                   3: "low battery level", 4: "critical battery level",
                   5: "emergency battery level", 6: "low remaining flight time"}
# PX4's arm_disarm_reason_t (the same enums.json): who armed or disarmed
ARM_DISARM_REASONS = {0: "transition to standby", 1: "RC", 2: "RC (switch)",
                      3: "internal command", 4: "external command", 5: "mission start",
                      6: "landing", 7: "auto preflight disarming", 8: "kill switch",
                      9: "lockdown", 10: "failure detector", 11: "shutdown request",
                      12: "unit tests", 13: "RC (button)", 14: "failsafe"}


# PX4's nav_state of each mode (vehicle_status): an arming check event's first argument is a
# bit mask of these (navigation_mode_group_t, group == mode); ALL_MODES: "shown for all", which
# PX4 uses for checks that block nothing (reportedModes) and for checks that block everything.
NAV_STATE = {"MANUAL": 0, "ALTCTL": 1, "POSCTL": 2, "AUTO.MISSION": 3, "AUTO.LOITER": 4,
             "AUTO.RTL": 5, "ACRO": 10, "OFFBOARD": 14, "STABILIZED": 15, "AUTO.TAKEOFF": 17,
             "AUTO.LAND": 18}
ALL_MODES = 0xFFFFFFFF


def mode_group(mode_name: str) -> int:
    return 1 << NAV_STATE.get(mode_name, 0)


@dataclass(frozen=True)
class Px4Event:
    """One decoded EVENT: its id, name (when known), levels, arguments and a sentence."""

    id: int
    sequence: int
    external_level: int
    internal_level: int
    arguments: bytes
    name: str = ""
    values: tuple = ()

    @property
    def component(self) -> int:
        return self.id >> 24

    @property
    def level_name(self) -> str:
        lv = self.external_level
        return LOG_NAMES[lv] if 0 <= lv < len(LOG_NAMES) else f"level {lv}"

    @property
    def is_protocol(self) -> bool:
        """Summary events (for a GCS's health display), not a sentence for a person."""
        return self.external_level >= LOG_PROTOCOL

    @property
    def check_modes(self) -> int | None:
        """An arming check event's mode groups (its first argument); None for other events."""
        info = EVENT_NAMES.get(self.id)
        if info is not None and not info.check:
            return None
        return int.from_bytes(self.arguments[:4].ljust(4, b"\x00"), "little")

    def blocks(self, group: int) -> bool:
        """Whether this check keeps the vehicle from arming in mode group ``group``: errors
        for the groups they name, and any level when it names only some groups."""
        modes = self.check_modes
        if modes is None or not modes & group:
            return False
        return self.external_level <= LOG_ERROR or modes != ALL_MODES

    def text(self) -> str:
        info = EVENT_NAMES.get(self.id)
        if info is None:
            raw = self.arguments.rstrip(b"\x00").hex()
            return (f"event {self.component}:{self.id & 0xFFFFFF:#08x} ({self.level_name})"
                    f"{' args ' + raw if raw else ''}")
        message = info.message
        for i, value in enumerate(self.values, start=1):
            message = message.replace("{" + str(i) + "}", _show(info, i, value))
        return message


def _show(info: EventInfo, index: int, value: object) -> str:
    role = info.roles[index - 1] if index <= len(info.roles) else ""
    if role == "action" and isinstance(value, int):
        return FAILSAFE_ACTIONS.get(value, str(value))
    if role == "cause" and isinstance(value, int):
        cause = FAILSAFE_CAUSES.get(value, str(value))
        return cause[:1].upper() + cause[1:]
    if role == "reason" and isinstance(value, int):
        return ARM_DISARM_REASONS.get(value, str(value))
    if role == "metres" and isinstance(value, float):
        return f"{value:.1f} m"
    return str(value)


def decode_event(event_id_: int, sequence: int, log_levels: int, arguments: bytes | list) -> Px4Event:
    """An EVENT's fields as a ``Px4Event``; arguments unpacked when the event is known."""
    raw = bytes(arguments)
    info = EVENT_NAMES.get(event_id_)
    values: tuple = ()
    if info is not None:
        fmt = (_CHECK_PREFIX + info.args.lstrip("<")) if info.check else info.args
        if fmt:
            try:
                values = struct.unpack_from(fmt, raw)
            except struct.error:
                values = ()
    return Px4Event(event_id_, sequence, log_levels & 0x0F, log_levels >> 4, raw,
                    info.name if info else "", values)


def decode_event_message(msg) -> Px4Event:
    """A pymavlink EVENT message decoded (``decode_event`` on its fields)."""
    return decode_event(msg.id, msg.sequence, msg.log_levels, msg.arguments)


def encode_arguments(name: str, *values: object) -> bytes:
    """The 40-byte argument block PX4 sends for event ``name`` (the simulator uses this)."""
    info = EVENT_BY_NAME[name]
    fmt = (_CHECK_PREFIX + info.args.lstrip("<")) if info.check else (info.args or "<")
    return struct.pack(fmt, *values).ljust(40, b"\x00")


def log_levels(external: int, internal: int | None = None) -> int:
    return ((external if internal is None else internal) << 4) | external
