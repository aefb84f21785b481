"""The bridge's plain data: ``Outcome`` (ok + a sentence), ``BridgeConfig`` (every setting,
checked at load) and ``VehicleStatus`` (the snapshot the node publishes). Re-exported by
``skypilot.mavlink.bridge``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from skypilot.errors import RefusedInputError

from ..validation import ValidationError, check_number
from .arrival import ArrivalConfig
from .commands import CommandTimeouts
from .height import HEIGHT_POLICIES
from .link import LinkConfig
from .mission import MissionTimeouts
from .offboard import OffboardConfig
from .safety import SafetyLimits
from .start_fix import StartFixConfig
from .vision import VisionConfig
from .watchdog import WatchdogConfig

LINK_MODES = ("mission", "offboard")
VISION_LOST_ACTIONS = ("land", "off")  # BridgeConfig.vision_lost_action
MISSION_TAKEOFFS = ("offboard", "auto")  # BridgeConfig.mission_takeoff
# VehicleStatus.health levels (diagnostic_msgs/DiagnosticStatus and VehicleState.health)
HEALTH_OK, HEALTH_WARN, HEALTH_ERROR = 0, 1, 2


def check_start_cell(cell: tuple[int, int] | None, limits: SafetyLimits) -> None:
    """ValidationError unless ``cell`` (None: none configured) is a cell of the field ``limits``."""
    if cell is not None and not (0 <= cell[0] < limits.field_width and 0 <= cell[1] < limits.field_height):
        raise ValidationError(f"start_cell must be a cell X,Y of the field ({limits.field_width} x "
                              f"{limits.field_height} cells), got {cell[0]},{cell[1]}")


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
    settle_radius_m: float = 0.6   # or within this, hovering, with the setpoint on it (arrival.py)
    turn_radius_m: float = 0.8     # offboard: at a turn, the next run starts this close (legs.py)
    hold_s: float = 0.0
    mission: MissionTimeouts = field(default_factory=MissionTimeouts)
    commands: CommandTimeouts = field(default_factory=CommandTimeouts)
    offboard_rate_hz: float = 20.0
    offboard_warmup_s: float = 1.5
    verify_upload: bool = True     # read the mission back and compare before flying it
    param_check: str = "warn"      # "warn", "refuse" (arming) or "off"
    auto_start: bool = False       # fly a new plan at once when already airborne
    watchdog_s: float = 0.0        # > 0: heartbeats stop unless feed_watchdog() is called this often
    offboard_ramp_s: float = 0.5   # the setpoint's walk: standstill to full speed (and back)
    offboard_feedforward: bool = True  # velocity feed-forward with the position setpoint
    offboard_brake_m_s2: float = 2.0   # the walk slows down at most this hard (corners, stops)
    offboard_stop_decel_m_s2: float = 0.8  # toward a stop at most sqrt(2 a (d + margin)) (offboard.py)
    offboard_stop_clearance_m: float = 0.3  # margin: the room in the stop's cell less this
    # ... less this where the cell beyond the stop is none of the plan's (an obstacle, the no-fly
    # zone, outside, unknown): PX4's estimate error against SIH's truth, position e_p 0.5 m plus
    # the stop of a vehicle still moving at the velocity error e_v 0.5 m/s when PX4 believes it
    # stopped, e_v^2 / (2 a) = 0.16 m at a 0.8 m/s^2 (docs/px4.md section 10); 0: off. On the radar
    # localizer as PX4's vision (GPS off, docs/px4.md section 12) SIH measured e_p 0.25-0.28 m and
    # e_v 0.38 m/s (p95): 0.28 + 0.38^2 / 1.6 = 0.37 m would do there; the default stays GNSS's
    offboard_edge_clearance_m: float = 0.65
    # ... and there the bound may allow for the vehicle going on this long at the commanded speed
    # before it brakes as commanded (PX4 SIH s14 r4: t 0.68 s from the walk's braking onset, 2.2
    # m/s, 4.6 m). Off (0): with 0.7 s, r5-r7 flew 1.91-2.06 s a move and still overshot 1.3 m
    offboard_stop_reaction_s: float = 0.0
    # ... and the walk stops this short of such a stop, inside its cell (legs.inset_stop): PX4 SIH
    # overshot bounded stops by 0.9-1.3 m (SIH truth, s14 r1 / r4 / r6) whatever the bound. 0.5,
    # not 0.7: a stop 0.3 m inside a cell is within the planner's 0.2 m hysteresis plus the pose
    # error, and r8 (0.7) replanned 15 times, revisiting 14 % of its cells; 0: off
    offboard_edge_inset_m: float = 0.5
    land_settle_s: float = 8.0     # a land in flight first stops the vehicle in a cell and waits
                                   # up to this long for it to be still (stopping.py); 0: at once
    progress: WatchdogConfig = field(default_factory=WatchdogConfig)  # no progress: stalled
    # airborne on vision and no pose sent to PX4 for bridge_vision.LOST_AFTER_S: "land" now, while
    # PX4 still has a position (s21 m7: PX4 lost it 4.6 s on, its failsafe came down outside), "off"
    vision_lost_action: str = "land"
    height_policy: str = "refuse"  # a flight below safe_altitude_m without a range-finder height
    safe_altitude_m: float = 2.5   # reference: refused, raised to it (WARN) or "off"
    arm_timeout_s: float = 60.0    # arming waits this long for the autopilot to allow it
    mission_nudge_s: float = 3.0   # mission mode: an item PX4 hovers short of this long is
                                   # moved on by the bridge (mission_nudge.py); 0 = off
    mission_leg_margin_m: float = 0.1  # mission mode: this far outside its leg's cells the
                                       # vehicle is held and sent on (mission_guard.py); 0 = off
    mission_straight_legs: bool = True  # mission mode: one item per straight run's end, not per
                                        # point (PX4 plans its speed over the run; mission_legs.py)
    # mission mode: the take-off is flown in OFFBOARD to the flight altitude, then AUTO.MISSION
    # ("offboard"), or by PX4's AUTO.TAKEOFF (NAV_TAKEOFF, "auto"). On PX4 SIH with GPS off
    # AUTO.TAKEOFF's slow thrust ramp left the vehicle on the ground for seconds after PX4 said
    # airborne, the range finder (below its minimum there) left the height fusion, and the height
    # estimate ran away to the 3 m band while the vehicle sat (s18 m1, m3: 2 of 6); OFFBOARD's
    # take-off lifted every time (docs/px4_mission_mode.md, session 19)
    mission_takeoff: str = "offboard"
    # mission mode: the acceptance radius of an item where the path turns a right angle (at most
    # the corner's cell less 0.2 m and 0.4 of the shorter leg: mission_turns.py); PX4 plans the
    # speed through a turn from it (0.67 m/s at 0.3 m, 1.10 at 0.8); 0: acceptance_radius_m there too
    mission_turn_acceptance_m: float = 0.8
    # where the operator put the vehicle (None: unknown); before arming the position must be near
    # its centre, and on vision the localizer's pose and PX4's estimate near each other (start_fix.py)
    start_cell: tuple[int, int] | None = None
    start_fix: StartFixConfig = field(default_factory=StartFixConfig)
    vision: VisionConfig = field(default_factory=VisionConfig)  # the localizer's pose to PX4 (vision.py)

    def offboard_config(self) -> OffboardConfig:
        return OffboardConfig(self.offboard_rate_hz, self.offboard_warmup_s,
                              self.limits.max_speed_m_s, self.offboard_ramp_s,
                              self.offboard_feedforward, self.offboard_brake_m_s2,
                              self.offboard_stop_decel_m_s2)

    def arrival_config(self) -> ArrivalConfig:
        return ArrivalConfig(self.acceptance_radius_m, self.settle_radius_m)

    def validate(self) -> None:
        """Every setting checked at load (ValidationError, a refused input, naming it)."""
        self.link.validate()
        self.limits.validate()
        self.mission.validate()
        self.commands.validate()
        self.offboard_config().validate()
        self.progress.validate()
        if self.vision_lost_action not in VISION_LOST_ACTIONS:
            raise ValidationError(f"vision_lost_action must be one of {', '.join(VISION_LOST_ACTIONS)}, "
                                  f"got {self.vision_lost_action!r}")
        if self.height_policy not in HEIGHT_POLICIES:
            raise ValidationError(f"height_policy must be one of {', '.join(HEIGHT_POLICIES)}, "
                                  f"got {self.height_policy!r}")
        check_number("safe_altitude_m", self.safe_altitude_m, self.limits.min_altitude_m,
                     self.limits.max_altitude_m)
        check_number("arm_timeout_s", self.arm_timeout_s, 0.0, 3600.0)
        check_number("mission_nudge_s", self.mission_nudge_s, 0.0, 3600.0)
        check_number("mission_leg_margin_m", self.mission_leg_margin_m, 0.0, self.limits.resolution)
        check_number("offboard_stop_clearance_m", self.offboard_stop_clearance_m, 0.0,
                     self.limits.resolution / 2)
        check_number("offboard_edge_clearance_m", self.offboard_edge_clearance_m, 0.0,
                     self.limits.resolution / 2)
        check_number("land_settle_s", self.land_settle_s, 0.0, 120.0)
        check_number("offboard_stop_reaction_s", self.offboard_stop_reaction_s, 0.0, 5.0)
        check_number("offboard_edge_inset_m", self.offboard_edge_inset_m, 0.0, self.limits.resolution / 2)
        if self.link_mode not in LINK_MODES:
            raise RefusedInputError(f"link_mode must be one of {LINK_MODES}, got {self.link_mode!r}")
        self.start_fix.validate()
        if self.mission_turn_acceptance_m != 0.0:
            check_number("mission_turn_acceptance_m", self.mission_turn_acceptance_m, self.acceptance_radius_m,
                         self.limits.resolution / 2)
        # against the field configured now; a field adopted later (the node's map) is checked
        # again in ``set_field``: a start centre outside the field anchors every check on nothing
        check_start_cell(self.start_cell, self.limits)
        if self.mission_takeoff not in MISSION_TAKEOFFS:
            raise RefusedInputError(f"mission_takeoff must be one of {MISSION_TAKEOFFS}, "
                                    f"got {self.mission_takeoff!r}")
        self.vision.validate()
        if self.vision.mode != "off" and (math.isnan(self.origin_lat) or math.isnan(self.origin_lon)):
            raise ValidationError(f"vision {self.vision.mode} needs origin_lat and origin_lon: the global "
                                  "origin sent to PX4, where its local frame and the field's ENU frame meet")
        if self.param_check not in ("warn", "refuse", "off"):
            raise RefusedInputError("param_check must be warn, refuse or off")
        check_number("acceptance_radius_m", self.acceptance_radius_m, 0.0,
                     self.limits.resolution / 2, lo_open=True)  # at most half a cell
        check_number("settle_radius_m", self.settle_radius_m, self.acceptance_radius_m,
                     self.limits.resolution / 2)
        check_number("turn_radius_m", self.turn_radius_m, 0.0, self.limits.resolution / 2)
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
    state: str = "starting"   # BridgeState value (bridge_state.py)
    link_lost: bool = False   # the link was up and is down now
    geofence_breach: bool = False
    failsafe: bool = False    # PX4 left OFFBOARD on its own while the bridge flew
    fault: bool = False       # the status text reports a failed command, upload or hold
    field_problem: str = ""   # plans refused: the field disagrees with the map (an error)
    field_pending: str = ""   # plans refused: the field is not known yet (waiting for the map)
    stalled: str = ""         # the progress watchdog's reason (an error until the next start)
    height_source: str = ""   # the autopilot's height reference, as the bridge judged it
    flight_altitude_m: float = math.nan  # what plans fly at (altitude_m, or raised)
    vision: str = ""          # the vision stream to PX4, in words ("" when off)
    vision_level: int = 0     # its health: 0 ok, 1 warn (stale, origin unconfirmed), 2 error

    @property
    def health(self) -> tuple[int, str]:
        """(level, message) for /diagnostics, from the fields above, never from the text:
        HEALTH_ERROR without a link or a field or for a stalled flight, HEALTH_WARN for a
        breach, a PX4 failsafe, a failure, a PX4 parameter warning or a replan needed, else
        HEALTH_OK with the status."""
        if not self.connected:
            return HEALTH_ERROR, "no link to the autopilot"
        if self.stalled:
            return HEALTH_ERROR, f"flight stalled: {self.stalled}"
        if self.field_problem:
            return HEALTH_ERROR, f"plans refused: {self.field_problem}"
        if self.vision_level == HEALTH_ERROR:
            return HEALTH_ERROR, self.vision
        if self.param_warnings:
            return HEALTH_WARN, "; ".join(self.param_warnings)
        if self.vision_level == HEALTH_WARN:
            return HEALTH_WARN, self.vision
        if self.geofence_breach or self.failsafe or self.fault:
            return HEALTH_WARN, self.status_text
        if self.replan_needed:
            return HEALTH_WARN, f"replan needed: {self.replan_needed}"
        return HEALTH_OK, self.status_text
