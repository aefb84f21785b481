"""The mavlink_bridge node's parameters: one declaration each (``PARAMETERS``, specs of
``skypilot_common.parameters``), defaults from the core dataclasses where they exist, and
``config_from_params``, which builds (and validates) the core ``BridgeConfig`` from them.

Only ``max_speed_m_s`` may change in flight (the node's on-set callback); every other one is
read-only. The field geometry comes from the map topic: ``field_width`` / ``field_height`` 0
(the default) means "the map's", a positive pair (with ``resolution`` and ``grid_origin_*``)
is an explicit override that the node checks against the map.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from skypilot_common.parameters import ParamSpec

from skypilot.mavlink import BridgeConfig, LinkConfig, MissionTimeouts, SafetyLimits
from skypilot.mavlink.bridge_types import LINK_MODES, MISSION_TAKEOFFS, VISION_LOST_ACTIONS
from skypilot.mavlink.commands import CommandTimeouts
from skypilot.mavlink.height import HEIGHT_POLICIES
from skypilot.mavlink.safety import MAX_SPEED_LIMIT_M_S
from skypilot.mavlink.start_fix import StartFixConfig
from skypilot.mavlink.vision import VISION_MODES, VisionConfig
from skypilot.mavlink.watchdog import STALL_ACTIONS, WatchdogConfig
from skypilot.validation import DEFAULT_LIMITS, ValidationError, check_int, check_number

_L, _S, _B = LinkConfig(), SafetyLimits(), BridgeConfig()
_M, _C, _W = MissionTimeouts(), CommandTimeouts(), WatchdogConfig()
_V = VisionConfig()
PLAN_INPUTS = ("path_plan", "waypoint")
DEACTIVATE_ACTIONS = ("land", "hold")

PARAMETERS: tuple[ParamSpec, ...] = (
    # the lifecycle
    ParamSpec("autostart", True, "configure and activate at start (as Nav2's lifecycle_manager "
              "autostart); false: wait for lifecycle_msgs/ChangeState"),
    ParamSpec("configure_timeout_s", 10.0, "configure waits this long for the autopilot "
              "(HEARTBEAT locked, HOME_POSITION, PX4 parameter check), else fails (autostart retries)",
              lo=0.0, hi=600.0, lo_open=True),
    # the link
    ParamSpec("url", _L.url, "MAVLink URL of the autopilot: udpin:HOST:PORT, udpout:HOST:PORT, "
              "serial:DEVICE:BAUD (a Jetson: serial:/dev/ttyTHS1:921600)"),
    ParamSpec("sysid", _L.sysid, "our MAVLink system id (a companion shares the vehicle's)", lo=1, hi=255),
    ParamSpec("compid", _L.compid, "our component id (191: MAV_COMP_ID_ONBOARD_COMPUTER)", lo=1, hi=255),
    ParamSpec("target_system", _L.target_system, "the autopilot's sysid; 0: the first that passes "
              "the lock-on rule", lo=0, hi=255),
    ParamSpec("lock_telemetry_messages", _L.lock_telemetry_messages, "telemetry frames needed with "
              "a HEARTBEAT to lock on to an autopilot (a lone spoofed HEARTBEAT never wins)", lo=0, hi=1000),
    ParamSpec("lock_window_s", _L.lock_window_s, "... all within this window", lo=0.1, hi=60.0),
    ParamSpec("heartbeat_hz", _L.heartbeat_hz, "our HEARTBEAT rate", lo=0.1, hi=50.0),
    ParamSpec("link_timeout_s", _L.link_timeout_s, "no message for this long = link lost "
              "(plan paused)", lo=0.1, hi=600.0),
    ParamSpec("reconnect_interval_s", _L.reconnect_interval_s, "reopen the link this often while "
              "lost", lo=0.05, hi=600.0),
    ParamSpec("signing_key_file", _L.signing_key_file, "MAVLink 2 signing key file (64 hex digits "
              "or a passphrase); empty: unsigned"),
    ParamSpec("gcs_heartbeat", _L.gcs_heartbeat, "also heartbeat as a ground station so that PX4 "
              "sends its texts (events come anyway); PX4 then takes the companion for its GCS: "
              "with NAV_DLL_ACT > 0 a lost real GCS triggers nothing"),
    # how plans are flown
    ParamSpec("link_mode", _B.link_mode, "mission: upload, AUTO.MISSION; offboard: setpoints cell "
              "by cell", choices=LINK_MODES),
    ParamSpec("plan_input", "path_plan", "path_plan (whole plans) or waypoint (one goal at a "
              "time); never both", choices=PLAN_INPUTS),
    # the field: the map's unless overridden
    ParamSpec("field_width", 0, "cells east; 0: from the map topic. A positive field_width / "
              "field_height (with resolution, grid_origin_*) overrides it and is checked against "
              "the map: a mismatch refuses plans", lo=0, hi=DEFAULT_LIMITS.max_cells_per_side),
    ParamSpec("field_height", 0, "cells north; 0: from the map topic", lo=0,
              hi=DEFAULT_LIMITS.max_cells_per_side),
    ParamSpec("resolution", _S.resolution, "metres per cell (with a field_width override)",
              lo=0.0, hi=1000.0, lo_open=True),
    ParamSpec("grid_origin_x", _S.origin[0], "ENU metres of cell (0, 0)'s south-west corner "
              "(with a field_width override)", lo=-1e6, hi=1e6),
    ParamSpec("grid_origin_y", _S.origin[1], "... north", lo=-1e6, hi=1e6),
    ParamSpec("origin_lat", _B.origin_lat, "geodetic ENU origin of the field, degrees; NaN: "
              "PX4's HOME_POSITION", constraints="NaN (both) or [-90, 90]"),
    ParamSpec("origin_lon", _B.origin_lon, "... longitude; NaN: HOME_POSITION",
              constraints="NaN (both) or [-180, 180]"),
    ParamSpec("altitude_m", _B.altitude_m, "flight altitude above home",
              constraints="within [min_altitude_m, max_altitude_m]"),
    ParamSpec("acceptance_radius_m", _B.acceptance_radius_m, "a cell is reached within this "
              "(PX4's NAV_ACC_RAD default of 10 m is useless here)",
              constraints="(0, resolution / 2]"),
    ParamSpec("settle_radius_m", _B.settle_radius_m, "offboard: or within this while the vehicle "
              "hovers with the setpoint on the target (PX4 can hold 0.4-0.9 m short)",
              constraints="[acceptance_radius_m, resolution / 2]"),
    ParamSpec("turn_radius_m", _B.turn_radius_m, "offboard: at a turn the next straight run "
              "starts once the vehicle is this close to the corner (never beyond the corner's "
              "cell; 0: it must arrive)", constraints="[0, resolution / 2]"),
    ParamSpec("mission_nudge_s", _B.mission_nudge_s, "mission mode: an item PX4 stays short of "
              "inside its cell without progress this long is moved on by the bridge "
              "(MISSION_SET_CURRENT of the next, a WARN); 0: off", lo=0.0, hi=3600.0),
    ParamSpec("mission_leg_margin_m", _B.mission_leg_margin_m, "mission mode: the vehicle this "
              "far outside the cells of its leg (previous, current, next item) is held at once "
              "and sent on to the item (PX4's own trajectory left them on SITL); 0: off",
              constraints="[0, resolution]"),
    ParamSpec("mission_straight_legs", _B.mission_straight_legs, "mission mode: one item at the "
              "end of each straight run of the plan (PX4 plans its speed over the run; the points "
              "on the way count as passed); false: an item on every point"),
    ParamSpec("mission_takeoff", _B.mission_takeoff, "mission mode: offboard (the take-off flown "
              "in OFFBOARD to the flight altitude, then AUTO.MISSION) or auto (PX4's AUTO.TAKEOFF, "
              "whose height estimate ran away on SIH with GPS off)", choices=MISSION_TAKEOFFS),
    ParamSpec("mission_turn_acceptance_m", _B.mission_turn_acceptance_m, "mission mode: the acceptance "
              "radius at a right-angle turn (within the corner's cell less 0.2 m and 0.4 of the shorter leg; "
              "PX4 plans its speed through the turn from it); 0: acceptance_radius_m",
              constraints="0 or [acceptance_radius_m, resolution / 2]"),
    ParamSpec("start_cell", "", "the cell X,Y the vehicle stands in at the start ('' = unknown): before "
              "arming its position must lie within start_fix_max_offset_m of the cell's centre"),
    ParamSpec("start_fix_max_offset_m", _B.start_fix.max_offset_m, "before arming: the position within this "
              "of the start cell's centre and, on vision, the localizer's pose this close to PX4's estimate",
              lo=0.05, hi=100.0),
    ParamSpec("start_fix_hold_s", _B.start_fix.hold_s, "... without a break this long, waited for up to "
              "arm_timeout_s, else the arm is refused (a wrong first lock took off, s18 m6); 0: off",
              lo=0.0, hi=60.0),
    ParamSpec("hold_s", _B.hold_s, "hold at each mission item", lo=0.0, hi=3600.0),
    # safety, enforced whatever the planner sends
    ParamSpec("plan_margin_m", _S.plan_margin_m, "planned points lie at least this far inside "
              "the field", lo=0.0, hi=100.0),
    ParamSpec("breach_margin_m", _S.breach_margin_m, "flying this far outside the field is a "
              "breach: hold at once", lo=0.0, hi=1000.0),
    ParamSpec("land_after_breach_s", _S.land_after_breach_s, "... and land if it lasts this "
              "long", lo=0.0, hi=600.0),
    ParamSpec("min_altitude_m", _S.min_altitude_m, "lowest altitude flown", lo=0.0, hi=120.0,
              lo_open=True),
    ParamSpec("max_altitude_m", _S.max_altitude_m, "highest altitude flown (above: a breach)",
              lo=0.0, hi=120.0, lo_open=True),
    ParamSpec("max_speed_m_s", _S.max_speed_m_s, "speed limit: the offboard setpoint's walk at "
              "once, a mission's DO_CHANGE_SPEED from its next upload", lo=0.0,
              hi=MAX_SPEED_LIMIT_M_S, lo_open=True, dynamic=True),
    ParamSpec("max_plan_cells", _S.max_plan_cells, "longest cell plan accepted", lo=1,
              hi=DEFAULT_LIMITS.max_cells),
    ParamSpec("max_plan_points", _S.max_plan_points, "longest PathPlan.waypoints accepted "
              "(sub-cell sweeps are denser than cells)", lo=1, hi=100_000),
    # protocol timing
    ParamSpec("mission_initial_timeout_s", _M.initial_s, "mission protocol: first request and "
              "final ACK", lo=0.0, hi=60.0, lo_open=True),
    ParamSpec("mission_item_timeout_s", _M.item_s, "mission protocol: each next request",
              lo=0.0, hi=60.0, lo_open=True),
    ParamSpec("mission_retries", _M.retries, "mission protocol retries", lo=0, hi=100),
    ParamSpec("command_timeout_s", _C.timeout_s, "COMMAND_ACK wait", lo=0.0, hi=60.0, lo_open=True),
    ParamSpec("command_retries", _C.retries, "command retries (confirmation + 1)", lo=0, hi=100),
    ParamSpec("offboard_rate_hz", _B.offboard_rate_hz, "setpoint stream rate", lo=5.0, hi=200.0),
    ParamSpec("offboard_warmup_s", _B.offboard_warmup_s, "stream this long before asking for "
              "OFFBOARD", lo=1.0, hi=30.0),
    ParamSpec("verify_upload", _B.verify_upload, "read the mission back and compare before "
              "flying it"),
    ParamSpec("param_check", _B.param_check, "PX4 failsafe parameters (COM_OF_LOSS_T, "
              "COM_OBL_RC_ACT, NAV_DLL_ACT, GF_ACTION): warn, refuse (arming) or off",
              choices=("warn", "refuse", "off")),
    ParamSpec("auto_start", _B.auto_start, "fly a new plan at once when armed (else wait for "
              "~/start)"),
    ParamSpec("offboard_ramp_s", _B.offboard_ramp_s, "the setpoint's walk speeds up from a stop "
              "to max_speed_m_s (and slows to a stop at a turn or the end) over this long",
              lo=0.0, hi=10.0),
    ParamSpec("offboard_brake_m_s2", _B.offboard_brake_m_s2, "the setpoint's walk slows down at "
              "most this hard (turns, the end); 0: as fast as it speeds up", lo=0.0, hi=100.0),
    ParamSpec("offboard_stop_decel_m_s2", _B.offboard_stop_decel_m_s2, "toward a stop (a turn, "
              "the end) the walk's speed is at most sqrt(2 a (d + margin)), a this: the deceleration "
              "PX4 really achieves (SIH truth 0.8); 0: off", lo=0.0, hi=100.0),
    ParamSpec("offboard_stop_clearance_m", _B.offboard_stop_clearance_m, "the margin beyond a "
              "stop is the room left in its cell less this (PX4's estimate error)", lo=0.0, hi=1.0),
    ParamSpec("offboard_edge_clearance_m", _B.offboard_edge_clearance_m, "the clearance instead "
              "where an overshoot would leave the plan's cells (obstacle, no-fly, outside): PX4's "
              "estimate error by SIH truth, 0.5 m + (0.5 m/s)^2 / (2 a); 0: off", lo=0.0, hi=1.0),
    ParamSpec("offboard_stop_reaction_s", _B.offboard_stop_reaction_s, "where the edge clearance "
              "applies the stop bound also allows this long at the commanded speed before PX4's "
              "vehicle brakes (SIH truth 0.68 s; off by default: it cost time and did not shorten "
              "the overshoot); 0: off", lo=0.0, hi=5.0),
    ParamSpec("offboard_edge_inset_m", _B.offboard_edge_inset_m, "where the edge clearance "
              "applies the walk stops this short of the stop (at most 0.4 of the run), inside its "
              "cell; 0: off", lo=0.0, hi=1.0),
    ParamSpec("land_settle_s", _B.land_settle_s, "a land in flight first stops the vehicle inside "
              "a plan cell and waits up to this long for it to be still; 0: lands at once",
              lo=0.0, hi=120.0),
    ParamSpec("offboard_feedforward", _B.offboard_feedforward, "send the walk's velocity with "
              "the position setpoint (type_mask 2496): PX4 flies the walk instead of chasing it"),
    # the vehicle's progress and height
    ParamSpec("progress_timeout_s", _W.timeout_s, "no progress toward the active setpoint or "
              "mission item for this long while flying: ERROR, hold, then stall_action; 0: off",
              lo=0.0, hi=3600.0),
    ParamSpec("progress_min_m", _W.min_progress_m, "progress means getting this much closer",
              lo=0.0, hi=100.0, lo_open=True),
    ParamSpec("progress_landed_s", _W.landed_s, "the vehicle on the ground (landed state) or "
              "below half min_altitude_m this long while flying: ERROR, then land", lo=0.0, hi=600.0),
    ParamSpec("stall_action", _W.action, "after the hold of a stalled flight: hold, replan "
              "(from where it is), rtl or land", choices=STALL_ACTIONS),
    ParamSpec("vision_lost_action", _B.vision_lost_action, "airborne on vision and no pose sent to "
              "PX4 for 2 s: land now, while PX4 still has a position (ERROR), or off",
              choices=VISION_LOST_ACTIONS),
    ParamSpec("height_policy", _B.height_policy, "a flight below safe_altitude_m without a "
              "range-finder height reference (EKF2_HGT_REF 2): refuse, raise (to it, WARN) or off",
              choices=HEIGHT_POLICIES),
    ParamSpec("safe_altitude_m", _B.safe_altitude_m, "the lowest altitude flown without a "
              "range-finder height reference", constraints="within [min_altitude_m, max_altitude_m]"),
    ParamSpec("arm_timeout_s", _B.arm_timeout_s, "arming waits this long for the autopilot to "
              "allow it (SYS_STATUS pre-arm check; a TEMPORARILY_REJECTED arm retried)",
              lo=0.0, hi=3600.0),
    ParamSpec("on_deactivate", "land", "deactivate / shutdown with the vehicle in the air and the "
              "link up: land it, or hold (the operator must then land it)",
              choices=DEACTIVATE_ACTIONS),
    # node's own default: the core's 0 (off) suits the CLI, a node should stop heartbeating
    # when its executor wedges
    ParamSpec("watchdog_s", 3.0, "our HEARTBEAT stops if the node's executor has not run this "
              "long; 0: off", lo=0.0, hi=600.0),
    ParamSpec("replan_service", "plan", "PlanPath service asked for a plan from the vehicle's "
              "cell after a refusal there; empty: never ask"),
    ParamSpec("replan_retry_s", 1.0, "at most one replan request this often while the refusal "
              "stands", lo=0.05, hi=600.0),
    # the localizer's pose to PX4 as external vision (docs/px4_vision.md)
    ParamSpec("vision", _V.mode, "send the localizer's pose to PX4 as ODOMETRY: off, on, or auto "
              "(when PX4's EKF2_EV_CTRL fuses horizontal position); needs origin_lat / origin_lon "
              "(sent once as PX4's global origin)", choices=VISION_MODES),
    ParamSpec("vision_topic", "pose", "the pose sent (PoseWithCovarianceStamped, field ENU: the "
              "radar localizer's)"),
    ParamSpec("vision_max_age_s", _V.max_age_s, "a pose older than this is stale: not sent "
              "(WARN on /diagnostics)", lo=0.01, hi=10.0),
    ParamSpec("vision_origin_alt_m", _V.origin_alt_m, "altitude AMSL of the global origin sent",
              lo=-500.0, hi=9000.0),
    ParamSpec("vision_carry_forward", _V.carry_forward, "move each pose by PX4's own displacement "
              "since its stamp and send it as of now (PX4 stamps vision on arrival; the pose's "
              "latency then needs no EKF2_EV_DELAY)"),
    ParamSpec("vision_velocity", _V.velocity, "send the localizer's velocity in ODOMETRY too "
              "(EKF2_EV_CTRL bit 2 fuses it; PX4 then does not drift on its own velocity in a gap)"),
    ParamSpec("vision_yaw", _V.yaw, "send the pose's heading too (EKF2_EV_CTRL bit 3 fuses it): for a "
              "localizer that fits its own heading (radar_localizer yaw_search_deg > 0)"),
    ParamSpec("vision_yaw_sigma_deg", _V.yaw_sigma_deg, "the heading's standard deviation where the "
              "pose gives none", lo=0.01, hi=90.0),
    ParamSpec("vision_max_sigma_m", _V.max_sigma_m, "a pose whose horizontal standard deviation (its "
              "covariance's larger axis) exceeds this is not sent to PX4, counted (WARN on "
              "/diagnostics); honest radar fixes carry 0.01-0.03 m", lo=0.01, hi=100.0),
    # outputs
    ParamSpec("state_rate_hz", 10.0, "VehicleState rate", lo=0.1, hi=100.0),
    ParamSpec("pose_rate_hz", 20.0, "vehicle_pose and attitude rate", lo=0.1, hi=200.0),
    ParamSpec("frame_id", "map", "frame of everything published (ENU metres, the field's)"),
)
SPECS = {s.name: s for s in PARAMETERS}


def field_override(p: Callable[[str], Any]) -> tuple[int, int, float, tuple[float, float]] | None:
    """The explicit field parameters, or None (take the map's). Half an override is an error."""
    w, h = int(p("field_width")), int(p("field_height"))
    if w == 0 and h == 0:
        return None
    if w <= 0 or h <= 0:
        raise ValidationError(f"field_width and field_height must both be set (> 0) or both 0 "
                              f"(the map's), got {w} x {h}")
    return w, h, float(p("resolution")), (float(p("grid_origin_x")), float(p("grid_origin_y")))


def start_cell(text: str) -> tuple[int, int] | None:
    """The ``start_cell`` parameter: '' (unknown) or 'X,Y', two cell indices."""
    if not text.strip():
        return None
    try:
        x, y = (int(v) for v in text.split(","))
    except ValueError:
        raise ValidationError(f"start_cell must be 'X,Y' (two cell indices) or '', got {text!r}") from None
    return x, y


class _Typed:
    """The parameters read as their types: every number is checked as itself first (``int()``
    would truncate 1.7 and choke on NaN without saying which parameter); a ValidationError
    names the parameter. The core checks the ranges."""

    def __init__(self, p: Callable[[str], Any]) -> None:
        self.p = p

    def f(self, name: str) -> float:
        value = self.p(name)
        if name in ("origin_lat", "origin_lon") and isinstance(value, float) and math.isnan(value):
            return value  # NaN here means "use HOME_POSITION"
        return check_number(name, value)

    def i(self, name: str) -> int:
        return check_int(name, self.p(name))

    def b(self, name: str) -> bool:
        value = self.p(name)
        if not isinstance(value, bool):
            raise ValidationError(f"{name} must be true or false, got {value!r}")
        return value


def _link_config(t: _Typed) -> LinkConfig:
    """The MAVLink link's parameters."""
    f, i, b, p = t.f, t.i, t.b, t.p
    return LinkConfig(url=str(p("url")), sysid=i("sysid"), compid=i("compid"),
                      target_system=i("target_system"), heartbeat_hz=f("heartbeat_hz"),
                      lock_telemetry_messages=i("lock_telemetry_messages"),
                      lock_window_s=f("lock_window_s"),
                      link_timeout_s=f("link_timeout_s"),
                      reconnect_interval_s=f("reconnect_interval_s"),
                      signing_key_file=str(p("signing_key_file")),
                      gcs_heartbeat=b("gcs_heartbeat"))


def _limits(t: _Typed) -> SafetyLimits:
    """The geofence and flight limits. Without a field override they hold the core's default
    field until the map comes."""
    f, i = t.f, t.i
    w, h, res, origin = field_override(t.p) or (_S.field_width, _S.field_height, _S.resolution, _S.origin)
    return SafetyLimits(field_width=w, field_height=h, resolution=check_number("resolution", res),
                        origin=(check_number("grid_origin_x", origin[0]),
                                check_number("grid_origin_y", origin[1])),
                        plan_margin_m=f("plan_margin_m"),
                        breach_margin_m=f("breach_margin_m"),
                        min_altitude_m=f("min_altitude_m"),
                        max_altitude_m=f("max_altitude_m"),
                        max_speed_m_s=f("max_speed_m_s"),
                        max_plan_cells=i("max_plan_cells"),
                        max_plan_points=i("max_plan_points"),
                        land_after_breach_s=f("land_after_breach_s"))


def _check_node_params(p: Callable[[str], Any], cfg: BridgeConfig) -> None:
    """The node's own settings (not the core's): rates, deactivation, plan input, topics."""
    for name in ("state_rate_hz", "pose_rate_hz", "replan_retry_s", "configure_timeout_s"):
        SPECS[name].check(p(name))
    if str(p("on_deactivate")) not in DEACTIVATE_ACTIONS:
        raise ValidationError(f"on_deactivate must be 'land' or 'hold', got {p('on_deactivate')!r}")
    if str(p("plan_input")) not in PLAN_INPUTS:
        raise ValidationError(f"plan_input must be 'path_plan' or 'waypoint', got {p('plan_input')!r}")
    if cfg.vision.mode != "off" and not str(p("vision_topic")):
        raise ValidationError("vision_topic must not be empty with vision on or auto")
    if not str(p("frame_id")):
        raise ValidationError("frame_id must not be empty")


def config_from_params(p: Callable[[str], Any]) -> BridgeConfig:
    """``p(name)`` -> value; builds (and validates) the core configuration, then checks the
    node's own settings (``_Typed``: how each value is checked)."""
    t = _Typed(p)
    f, i, b = t.f, t.i, t.b
    link, limits = _link_config(t), _limits(t)
    cfg = BridgeConfig(
        link=link, link_mode=str(p("link_mode")), limits=limits,
        origin_lat=f("origin_lat"), origin_lon=f("origin_lon"),
        altitude_m=f("altitude_m"), acceptance_radius_m=f("acceptance_radius_m"),
        settle_radius_m=f("settle_radius_m"), offboard_brake_m_s2=f("offboard_brake_m_s2"),
        offboard_stop_decel_m_s2=f("offboard_stop_decel_m_s2"),
        offboard_stop_clearance_m=f("offboard_stop_clearance_m"),
        offboard_edge_clearance_m=f("offboard_edge_clearance_m"), land_settle_s=f("land_settle_s"),
        offboard_stop_reaction_s=f("offboard_stop_reaction_s"),
        offboard_edge_inset_m=f("offboard_edge_inset_m"),
        turn_radius_m=f("turn_radius_m"), mission_nudge_s=f("mission_nudge_s"),
        mission_leg_margin_m=f("mission_leg_margin_m"), mission_straight_legs=b("mission_straight_legs"),
        mission_takeoff=str(p("mission_takeoff")), hold_s=f("hold_s"),
        mission_turn_acceptance_m=f("mission_turn_acceptance_m"),
        start_cell=start_cell(str(p("start_cell"))),
        start_fix=StartFixConfig(f("start_fix_max_offset_m"), f("start_fix_hold_s")),
        mission=MissionTimeouts(f("mission_initial_timeout_s"),
                                f("mission_item_timeout_s"), i("mission_retries")),
        commands=CommandTimeouts(f("command_timeout_s"), i("command_retries")),
        offboard_rate_hz=f("offboard_rate_hz"), offboard_warmup_s=f("offboard_warmup_s"),
        verify_upload=b("verify_upload"), param_check=str(p("param_check")),
        auto_start=b("auto_start"), watchdog_s=f("watchdog_s"),
        offboard_ramp_s=f("offboard_ramp_s"), offboard_feedforward=b("offboard_feedforward"),
        progress=WatchdogConfig(f("progress_timeout_s"), f("progress_min_m"),
                                f("progress_landed_s"), str(p("stall_action"))),
        vision_lost_action=str(p("vision_lost_action")), height_policy=str(p("height_policy")), safe_altitude_m=f("safe_altitude_m"),
        arm_timeout_s=f("arm_timeout_s"),
        vision=VisionConfig(str(p("vision")), f("vision_max_age_s"), f("vision_origin_alt_m"),
                            b("vision_carry_forward"), b("vision_yaw"), f("vision_yaw_sigma_deg"),
                            f("vision_max_sigma_m"), velocity=b("vision_velocity")))
    cfg.validate()
    _check_node_params(p, cfg)
    return cfg
