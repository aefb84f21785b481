"""PX4 over MAVLink (pymavlink for the wire format; the protocol logic is ours).

Modules: ``transport`` (UDP/serial URLs), ``codec`` (framing, counters, signing), ``link``
(heartbeat, autopilot discovery, filtering, link loss/reconnect), ``commands`` (COMMAND_ACK
matching and retries), ``px4`` (modes and MAVLink numbers), ``mission`` (upload/download/
progress), ``offboard`` (setpoint stream), ``frames`` (cells/ENU/NED/lat-lon), ``safety``
(geofence and plan checks), ``params`` (PX4 parameter check), ``bridge`` (all of it together:
``bridge_types`` its config and status, ``bridge_plans`` plan acceptance, ``bridge_plan_start``
starting a plan, ``bridge_offboard_walk`` offboard flying,
``bridge_state`` its state machine (the states, the allowed transitions, one place that changes
state), ``bridge_settings`` what may change in flight: the speed limit, the map's geometry).
"""

from .bridge import BridgeConfig, Outcome, VehicleBridge, VehicleStatus
from .commands import CommandClient, CommandResult, CommandTimeouts
from .frames import FieldFrame, GeoPoint, LocalFrameLink, LocalProjection
from .link import LinkConfig, MavLink
from .mission import (
                      MissionClient,
                      MissionItem,
                      MissionProgress,
                      MissionResult,
                      MissionTimeouts,
                      missions_equal,
                      waypoint_mission,
)
from .offboard import OffboardConfig, OffboardStreamer
from .px4 import Px4Mode, mode_name, px4_mode
from .safety import BreachMonitor, PlanCheck, SafetyLimits, check_cells, check_points

__all__ = [
    "BridgeConfig", "Outcome", "VehicleBridge", "VehicleStatus", "CommandClient",
    "CommandResult", "CommandTimeouts", "FieldFrame", "GeoPoint", "LocalFrameLink",
    "LocalProjection", "LinkConfig", "MavLink", "MissionClient", "MissionItem",
    "MissionProgress", "MissionResult", "MissionTimeouts", "missions_equal", "waypoint_mission",
    "OffboardConfig", "OffboardStreamer", "Px4Mode", "mode_name", "px4_mode", "BreachMonitor",
    "PlanCheck", "SafetyLimits", "check_cells", "check_points",
]
