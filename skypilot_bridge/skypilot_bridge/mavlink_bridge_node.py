"""mavlink_bridge: PX4 over MAVLink for the Skypilot graph (a thin adapter over
``skypilot.mavlink.VehicleBridge``; all protocol and safety logic lives in the core).

Subscribes (one of them, parameter ``plan_input``)
  /skypilot/path_plan   skypilot_msgs/PathPlan          whole plan (waypoints if filled, else cells),
                                                        checked against the geofence
  /skypilot/waypoint    geometry_msgs/PointStamped      one goal, ENU metres in the field frame
Publishes
  /skypilot/vehicle_state  skypilot_msgs/VehicleState   at state_rate_hz (10 Hz)
  /skypilot/vehicle_pose   geometry_msgs/PoseStamped    ENU/FLU at pose_rate_hz (20 Hz), sensor QoS
  /skypilot/attitude       geometry_msgs/QuaternionStamped  ENU/FLU body attitude, sensor QoS
  /diagnostics             diagnostic_msgs/DiagnosticArray  link health and counters, 1 Hz
Serves (std_srvs/Trigger unless noted), private to the node (/skypilot/mavlink_bridge/...):
  ~/arm, ~/start, ~/hold, ~/land, ~/rtl, ~/clear_mission, ~/takeoff (skypilot_msgs/Takeoff)
Calls
  /skypilot/plan           skypilot_msgs/PlanPath       (parameter ``replan_service``) when an
                                                        offboard plan is refused because it does
                                                        not start at or next to the vehicle's cell

Names are relative (skypilot_common.names): the topics above are under the node's namespace,
/skypilot by default, /uav2/... with ``namespace="uav2"`` or ``--ros-args -r __ns:=/uav2``.

A refused plan (geofence, a jump, or not starting at the vehicle's cell) is logged as a warning
and shown in VehicleState.status_text; one refused at the vehicle's cell also turns /diagnostics
WARN ("replan needed: ...", key ``replan_needed``) while the vehicle holds at that cell's centre,
and the node asks the planner for a new plan (at most every ``replan_retry_s``) until one is
accepted. The planner plans from its own pose, so the answer fits once the localizer has caught
up with the vehicle. It usually replans by itself then (the vehicle's cell is off the refused
plan); the request covers a refused plan that runs through the vehicle's cell later on, which
the planner would take for "on course" and let stand.
"""

from __future__ import annotations

import logging
import math
import threading
import time

from geometry_msgs.msg import PointStamped, PoseStamped, QuaternionStamped
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from skypilot.mavlink import (BridgeConfig, LinkConfig, MissionTimeouts, SafetyLimits,
                              VehicleBridge, VehicleStatus)
from skypilot.mavlink.commands import CommandTimeouts
from skypilot.validation import ValidationError, check_int, check_number
from skypilot_msgs.msg import PathPlan, VehicleState
from skypilot_msgs.srv import PlanPath, Takeoff
from std_srvs.srv import Trigger

from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.qos import RELIABLE, SENSOR

from skypilot_common.runner import run_node
from skypilot_common.names import node_kwargs
# name, default: every parameter the node reads (config/mavlink_bridge.yaml sets them)
PARAMETERS: dict[str, object] = {
    "url": "udpin:0.0.0.0:14540",
    "sysid": 1,
    "compid": 191,
    "target_system": 0,
    "lock_telemetry_messages": 3,
    "lock_window_s": 2.0,
    "heartbeat_hz": 1.0,
    "link_timeout_s": 3.0,
    "reconnect_interval_s": 1.0,
    "signing_key_file": "",
    "link_mode": "mission",
    "plan_input": "path_plan",
    "field_width": 10,
    "field_height": 10,
    "resolution": 2.0,
    "grid_origin_x": 0.0,
    "grid_origin_y": 0.0,
    "origin_lat": math.nan,
    "origin_lon": math.nan,
    "altitude_m": 0.8,
    "acceptance_radius_m": 0.3,
    "hold_s": 0.0,
    "plan_margin_m": 0.5,
    "breach_margin_m": 1.0,
    "min_altitude_m": 0.5,
    "max_altitude_m": 3.0,
    "max_speed_m_s": 1.0,
    "max_plan_cells": 500,
    "max_plan_points": 2000,
    "land_after_breach_s": 5.0,
    "mission_initial_timeout_s": 1.5,
    "mission_item_timeout_s": 0.25,
    "mission_retries": 5,
    "command_timeout_s": 1.5,
    "command_retries": 3,
    "offboard_rate_hz": 20.0,
    "offboard_warmup_s": 1.5,
    "verify_upload": True,
    "param_check": "warn",
    "auto_start": False,
    "watchdog_s": 3.0,
    "replan_service": "plan",
    "replan_retry_s": 1.0,
    "state_rate_hz": 10.0,
    "pose_rate_hz": 20.0,
    "frame_id": "map",
}


class _RosLogHandler(logging.Handler):
    """The core logs with ``logging``; show it in the node's ROS log."""

    def __init__(self, node: Node) -> None:
        super().__init__()
        self._logger = node.get_logger()

    def emit(self, record: logging.LogRecord) -> None:
        text = f"[{record.name.rsplit('.', 1)[-1]}] {record.getMessage()}"
        if record.levelno >= logging.ERROR:
            self._logger.error(text)
        elif record.levelno >= logging.WARNING:
            self._logger.warning(text)
        else:
            self._logger.info(text)


def config_from_params(p) -> BridgeConfig:
    """``p(name)`` -> value; builds (and validates) the core configuration. Every number is
    checked as itself first (``int()`` would truncate 1.7 and choke on NaN without saying
    which parameter), then the core checks its range: a ValidationError names the parameter."""
    def f(name: str) -> float:
        value = p(name)
        if name in ("origin_lat", "origin_lon") and isinstance(value, float) and math.isnan(value):
            return value  # NaN here means "use HOME_POSITION"
        return check_number(name, value)

    def i(name: str) -> int:
        return check_int(name, p(name))

    def b(name: str) -> bool:
        value = p(name)
        if not isinstance(value, bool):
            raise ValidationError(f"{name} must be true or false, got {value!r}")
        return value

    link = LinkConfig(url=str(p("url")), sysid=i("sysid"), compid=i("compid"),
                      target_system=i("target_system"), heartbeat_hz=f("heartbeat_hz"),
                      lock_telemetry_messages=i("lock_telemetry_messages"),
                      lock_window_s=f("lock_window_s"),
                      link_timeout_s=f("link_timeout_s"),
                      reconnect_interval_s=f("reconnect_interval_s"),
                      signing_key_file=str(p("signing_key_file")))
    limits = SafetyLimits(field_width=i("field_width"), field_height=i("field_height"),
                          resolution=f("resolution"),
                          origin=(f("grid_origin_x"), f("grid_origin_y")),
                          plan_margin_m=f("plan_margin_m"),
                          breach_margin_m=f("breach_margin_m"),
                          min_altitude_m=f("min_altitude_m"),
                          max_altitude_m=f("max_altitude_m"),
                          max_speed_m_s=f("max_speed_m_s"),
                          max_plan_cells=i("max_plan_cells"),
                          max_plan_points=i("max_plan_points"),
                          land_after_breach_s=f("land_after_breach_s"))
    cfg = BridgeConfig(
        link=link, link_mode=str(p("link_mode")), limits=limits,
        origin_lat=f("origin_lat"), origin_lon=f("origin_lon"),
        altitude_m=f("altitude_m"), acceptance_radius_m=f("acceptance_radius_m"),
        hold_s=f("hold_s"),
        mission=MissionTimeouts(f("mission_initial_timeout_s"),
                                f("mission_item_timeout_s"), i("mission_retries")),
        commands=CommandTimeouts(f("command_timeout_s"), i("command_retries")),
        offboard_rate_hz=f("offboard_rate_hz"), offboard_warmup_s=f("offboard_warmup_s"),
        verify_upload=b("verify_upload"), param_check=str(p("param_check")),
        auto_start=b("auto_start"), watchdog_s=f("watchdog_s"))
    cfg.validate()
    # the node's own settings
    check_number("state_rate_hz", p("state_rate_hz"), 0.1, 100.0)
    check_number("pose_rate_hz", p("pose_rate_hz"), 0.1, 200.0)
    check_number("replan_retry_s", p("replan_retry_s"), 0.05, 600.0)
    if str(p("plan_input")) not in ("path_plan", "waypoint"):
        raise ValidationError(f"plan_input must be 'path_plan' or 'waypoint', got {p('plan_input')!r}")
    if not str(p("frame_id")):
        raise ValidationError("frame_id must not be empty")
    return cfg


class MavlinkBridgeNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("mavlink_bridge", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        for name, default in PARAMETERS.items():
            self.declare_parameter(name, default)
        p = lambda name: self.get_parameter(name).value  # noqa: E731
        self.frame_id = str(p("frame_id"))
        self._log_handler = _RosLogHandler(self)
        core_log = logging.getLogger("skypilot")
        core_log.addHandler(self._log_handler)
        core_log.setLevel(logging.INFO)
        self.bridge = VehicleBridge(config_from_params(p))
        self.health = Health(self, hardware_id=str(p("url")))

        services = ReentrantCallbackGroup()      # commands block on ACKs: never on the timers
        inputs = MutuallyExclusiveCallbackGroup()  # plans are applied one at a time, in order
        self.state_pub = self.create_publisher(VehicleState, "vehicle_state", RELIABLE)
        self.pose_pub = self.create_publisher(PoseStamped, "vehicle_pose", SENSOR)
        self.att_pub = self.create_publisher(QuaternionStamped, "attitude", SENSOR)
        # one input, never both: the planner publishes the plan and its next waypoint g_t, and a
        # waypoint would replace the whole plan. Volatile QoS: a stale latched goal never flies.
        plan_input = str(p("plan_input"))
        if plan_input == "path_plan":
            self.create_subscription(PathPlan, "path_plan", self.on_plan, RELIABLE,
                                     callback_group=inputs)
        elif plan_input == "waypoint":
            self.create_subscription(PointStamped, "waypoint", self.on_waypoint, RELIABLE,
                                     callback_group=inputs)
        else:
            raise ValueError(f"plan_input must be 'path_plan' or 'waypoint', got {plan_input!r}")
        for name, fn in (("arm", self.bridge.arm), ("start", self.bridge.start),
                         ("hold", self.bridge.hold), ("land", self.bridge.land),
                         ("rtl", self.bridge.rtl), ("clear_mission", self.bridge.clear_mission)):
            self.create_service(Trigger, f"~/{name}", self._trigger(name, fn), callback_group=services)
        self.create_service(Takeoff, "~/takeoff", self.on_takeoff, callback_group=services)
        # a plan refused at the vehicle's cell: ask the planner for one from where it is
        replan_service = str(p("replan_service"))
        self._replan_client = (self.create_client(PlanPath, replan_service, callback_group=services)
                               if replan_service else None)
        self._replan_retry_s = float(p("replan_retry_s"))
        self._replan_asked = -math.inf
        self._replan_lock = threading.Lock()
        self._replan_future = None
        self.replan_requests = 0
        self.create_timer(1.0 / float(p("state_rate_hz")), self.publish_state)
        self.create_timer(1.0 / float(p("pose_rate_hz")), self.publish_pose)
        self.create_timer(1.0, self.publish_health)
        self.bridge.open()
        self.get_logger().info(f"mavlink_bridge on {p('url')}, link_mode {p('link_mode')}, "
                               f"input {self.resolve_topic_name(plan_input)}, field "
                               f"{p('field_width')}x{p('field_height')} cells of {p('resolution')} m")

    # --- inputs ---
    def on_plan(self, msg: PathPlan) -> None:
        # PathPlan.waypoints (ENU points: cell centres plus sub-cell sweeps) when the message
        # has them and they are filled; else the cells
        points = list(getattr(msg, "waypoints", []) or [])
        if points:
            out = self.bridge.submit_points([(p.x, p.y) for p in points])
            what = f"{len(points)} waypoints"
        else:
            out = self.bridge.submit_plan([(c.x, c.y) for c in msg.cells])
            what = f"{len(msg.cells)} cells"
        self._report(out.ok, f"plan {msg.plan_id} ({what}): {out.message}")
        self.request_replan()

    def on_waypoint(self, msg: PointStamped) -> None:
        if msg.header.frame_id and msg.header.frame_id != self.frame_id:
            self.get_logger().warning(f"waypoint in frame '{msg.header.frame_id}' ignored: "
                                      f"expected '{self.frame_id}' (ENU metres)")
            return
        out = self.bridge.submit_waypoint(msg.point.x, msg.point.y)
        self._report(out.ok, f"waypoint ({msg.point.x:.2f}, {msg.point.y:.2f}): {out.message}")
        self.request_replan()

    def request_replan(self) -> bool:
        """While the bridge holds for a plan from the vehicle's cell, call the planner's
        ``/skypilot/plan`` (its answer arrives on /skypilot/path_plan like any plan); at most
        one call in flight and one per ``replan_retry_s``. True when a call was made."""
        if self._replan_client is None or not self.bridge.status().replan_needed:
            return False
        with self._replan_lock:  # callbacks of several groups ask: one check-and-call at a time
            now = time.monotonic()
            if (self._replan_future is not None and not self._replan_future.done()) \
                    or now - self._replan_asked < self._replan_retry_s:
                return False
            if not self._replan_client.service_is_ready():
                self.get_logger().warning(f"replan needed but {self._replan_client.srv_name} is not "
                                          "available", throttle_duration_sec=10.0)
                return False
            self._replan_asked = now
            self.replan_requests += 1
            self._replan_future = self._replan_client.call_async(PlanPath.Request())
        self.get_logger().info(f"asked {self._replan_client.srv_name} for a plan from the "
                               f"vehicle's cell ({self.bridge.status().replan_needed})")
        return True

    def _trigger(self, name, fn):
        def cb(_request, response):
            out = fn()
            response.success, response.message = out.ok, out.message
            self._report(out.ok, f"{name}: {out.message}")
            self.request_replan()
            return response
        return cb

    def on_takeoff(self, request, response):
        out = self.bridge.takeoff(float(request.altitude_m))
        response.success, response.message = out.ok, out.message
        self._report(out.ok, f"takeoff: {out.message}")
        return response

    def _report(self, ok: bool, text: str) -> None:
        # rclpy fixes a severity per call site: one site per severity
        if ok:
            self.get_logger().info(text)
        else:
            self.get_logger().warning(text)

    # --- outputs ---
    def publish_state(self) -> None:
        self.bridge.feed_watchdog()  # the executor is alive: keep heartbeating
        st = self.bridge.status()
        self.state_pub.publish(state_message(st, self.get_clock().now().to_msg(), self.frame_id))

    def publish_pose(self) -> None:
        st = self.bridge.status()
        if not st.home_known or math.isnan(st.position_enu[0]):
            return
        stamp = self.get_clock().now().to_msg()
        pose = PoseStamped()
        pose.header.stamp, pose.header.frame_id = stamp, self.frame_id
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = st.position_enu
        w, x, y, z = st.attitude_enu
        q = pose.pose.orientation
        q.w, q.x, q.y, q.z = w, x, y, z
        self.pose_pub.publish(pose)
        att = QuaternionStamped()
        att.header.stamp, att.header.frame_id = stamp, self.frame_id
        att.quaternion.w, att.quaternion.x, att.quaternion.y, att.quaternion.z = w, x, y, z
        self.att_pub.publish(att)

    def publish_health(self) -> None:
        st = self.bridge.status()
        if not st.connected:
            level, text = ERROR, "no link to the autopilot"
            heard = self.bridge.link.heard()
            if heard:  # a spoofer's lone HEARTBEAT shows here, never as "connected"
                text += f"; heard, not taken: {'; '.join(heard[:3])}"
        elif (st.param_warnings or "breach" in st.status_text or "failed" in st.status_text
              or "left OFFBOARD" in st.status_text):
            level, text = WARN, st.status_text if not st.param_warnings else "; ".join(st.param_warnings)
        elif st.replan_needed:
            level, text = WARN, f"replan needed: {st.replan_needed}"
        else:
            level, text = OK, st.status_text
        link = self.bridge.link
        where = link.autopilot_address
        autopilot = (f"{link.target_system}/{link.target_component}"
                     + (f" at {where[0]}:{where[1]}" if where else "")) if link.locked else "none"
        self.health.set(level, text, autopilot=autopilot, lock_reason=link.lock_reason,
                        flight_mode=st.flight_mode, armed=st.armed,
                        link_mode=st.link_mode, cells_reached=st.cells_reached,
                        replan_needed=st.replan_needed, replan_requests=self.replan_requests,
                        last_statustext=st.last_statustext, **st.stats)
        self.request_replan()  # retry while the refusal stands
        self.health.publish()

    def destroy_node(self) -> None:
        self.bridge.close()
        logging.getLogger("skypilot").removeHandler(self._log_handler)
        super().destroy_node()


def state_message(st: VehicleStatus, stamp, frame_id: str) -> VehicleState:
    m = VehicleState()
    m.header.stamp, m.header.frame_id = stamp, frame_id
    m.connected, m.armed = st.connected, st.armed
    m.flight_mode, m.link_mode = st.flight_mode, st.link_mode
    m.position_enu.x, m.position_enu.y, m.position_enu.z = (float(v) for v in st.position_enu)
    m.heading_enu = float(st.heading_enu)
    m.battery_remaining = -1.0 if math.isnan(st.battery_remaining) else float(st.battery_remaining)
    m.battery_voltage = float(st.battery_voltage)
    m.mission_current, m.mission_total = int(st.mission_current), int(st.mission_total)
    m.cells_reached = int(st.cells_reached)
    m.holding = bool(st.holding)
    m.status_text = st.status_text
    return m


def main(args=None) -> None:
    # Service callbacks block on COMMAND_ACKs: a multi-threaded executor keeps timers running.
    run_node(MavlinkBridgeNode, args, executor=lambda: MultiThreadedExecutor(num_threads=4))


if __name__ == "__main__":
    main()
