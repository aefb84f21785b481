"""mavlink_bridge: PX4 over MAVLink for the Skypilot graph, a managed (lifecycle) node (a thin
adapter over ``skypilot.mavlink.VehicleBridge``; all protocol and safety logic lives in the core).

Lifecycle (``rclpy.lifecycle``; ``lifecycle_msgs/srv/ChangeState`` on ~/change_state)
  configure   open the link and check it: HEARTBEAT locked on, HOME_POSITION known, the PX4
              parameter check done, within ``configure_timeout_s`` (else it fails, link closed)
  activate    publish VehicleState / pose / attitude, accept plans and every command
  deactivate  land the vehicle if it is in the air (``on_deactivate`` hold: hold it); plans and
              commands other than hold / land / rtl are refused
  cleanup     close the link;  shutdown (from any state, and Ctrl-C): the same as deactivate
              if active, then close the link
``autostart`` (default true, as Nav2's lifecycle_manager) configures and activates at start, on
a thread of its own (retrying configure until the autopilot answers), so a plain launch works
as before. /diagnostics is published in every state and says which one.

Subscribes (one of them, parameter ``plan_input``)
  path_plan      skypilot_msgs/PathPlan           whole plan (waypoints if filled, else cells),
                                                  checked against the geofence
  waypoint       geometry_msgs/PointStamped       one goal, ENU metres in the field frame
  map            nav_msgs/OccupancyGrid (latched)  the field's geometry (see bridge_params)
Publishes (while active)
  vehicle_state  skypilot_msgs/VehicleState       at state_rate_hz, with structured health
  vehicle_pose   geometry_msgs/PoseStamped        ENU/FLU at pose_rate_hz, sensor QoS
  attitude       geometry_msgs/QuaternionStamped  ENU/FLU body attitude, sensor QoS
  /diagnostics   diagnostic_msgs/DiagnosticArray  link health and counters, 1 Hz (every state)
Serves (std_srvs/Trigger unless noted), private to the node (/skypilot/mavlink_bridge/...):
  ~/arm, ~/start, ~/hold, ~/land, ~/rtl, ~/clear_mission, ~/takeoff (skypilot_msgs/Takeoff)
Calls
  plan           skypilot_msgs/PlanPath           (parameter ``replan_service``) when an
                                                  offboard plan is refused because it does
                                                  not start at or next to the vehicle's cell

Names are relative (skypilot_common.names): the topics above are under the node's namespace,
/skypilot by default, /uav2/... with ``namespace="uav2"`` or ``--ros-args -r __ns:=/uav2``.

Health comes from the bridge's state machine (``VehicleStatus.health``), never from status
text: a refused plan at the vehicle's cell turns /diagnostics WARN ("replan needed: ...", key
``replan_needed``) while the vehicle holds at that cell's centre, and the node asks the planner
for a new plan (at most every ``replan_retry_s``) until one is accepted. Field parameters that
disagree with the map are an ERROR and refuse plans.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import replace

from geometry_msgs.msg import PointStamped, PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn
from rclpy.task import Future
from skypilot_common import parameters as P
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.faults import FaultCounter
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.runner import run_node
from skypilot_common.sources import ConflictWatch, SourceWatch, source_specs
from skypilot_msgs.msg import PathPlan, VehicleState
from skypilot_msgs.srv import PlanPath, Takeoff
from std_srvs.srv import Trigger

from skypilot.errors import SkypilotError
from skypilot.mavlink import Outcome, VehicleBridge, VehicleStatus
from skypilot.mavlink.bridge_types import HEALTH_ERROR, HEALTH_OK
from skypilot.mavlink.vision import VisionPose
from skypilot_bridge.bridge_params import PARAMETERS, config_from_params, field_override
from skypilot_bridge.callback_guard import CallbackGuard, RosLogHandler

__all__ = ["PARAMETERS", "MavlinkBridgeNode", "config_from_params", "state_message"]
Geometry = tuple[int, int, float, tuple[float, float]]  # width, height, resolution, origin
SUCCESS, FAILURE = TransitionCallbackReturn.SUCCESS, TransitionCallbackReturn.FAILURE
SAFETY_COMMANDS = ("hold", "land", "rtl")  # served whenever the link is open, active or not
LEVELS = {0: OK, 1: WARN, 2: ERROR}
# who may publish the plan input (skypilot_common.sources): a second planner is a conflict
SOURCE_PARAMETERS = source_specs({"path_plan": ["planner"], "waypoint": ["planner"]})
START_COMMANDS = ("takeoff", "start")  # refused while a source conflict stands


class MavlinkBridgeNode(LifecycleNode):
    def __init__(self, **kwargs) -> None:
        super().__init__("mavlink_bridge", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        values = P.declare(self, PARAMETERS)  # ValueError naming a bad start value
        self.config = config_from_params(values.__getitem__)  # ... or a bad combination
        self.frame_id = str(values["frame_id"])
        self.field = field_override(values.__getitem__)  # None: the map's
        self._map_geometry: Geometry | None = None   # the first map's
        self._last_map: Geometry | None = None       # the latest map's
        self._closed_message = "unconfigured: link closed"
        self._configure_timeout_s = float(values["configure_timeout_s"])
        self._on_deactivate = str(values["on_deactivate"])
        self.bridge: VehicleBridge | None = None
        self.lifecycle = "unconfigured"
        self._active = False
        self._closing = threading.Event()
        self._log_handler = RosLogHandler(self)
        core_log = logging.getLogger("skypilot")
        core_log.addHandler(self._log_handler)
        core_log.setLevel(logging.INFO)
        self.health = Health(self, hardware_id=str(values["url"]))
        self.faults = FaultCounter()  # exceptions outside the error family: logged with tracebacks, counted
        self.guard = CallbackGuard(self, self.health, self.faults)  # every callback's body runs under it

        services = ReentrantCallbackGroup()      # commands block on ACKs: never on the timers
        inputs = MutuallyExclusiveCallbackGroup()  # plans are applied one at a time, in order
        self.state_pub = self.create_lifecycle_publisher(VehicleState, "vehicle_state", RELIABLE)
        self.pose_pub = self.create_lifecycle_publisher(PoseStamped, "vehicle_pose", SENSOR)
        self.att_pub = self.create_lifecycle_publisher(QuaternionStamped, "attitude", SENSOR)
        # one input, never both: the planner publishes the plan and its next waypoint g_t, and a
        # waypoint would replace the whole plan. Volatile QoS: a stale latched goal never flies.
        self.plan_input = str(values["plan_input"])
        self.sources = SourceWatch(self, self.health, P.declare(self, SOURCE_PARAMETERS))
        self.peer_conflicts = ConflictWatch(self)  # what the drone's other nodes report
        if self.plan_input == "path_plan":
            self.sources.subscribe("path_plan", PathPlan, "path_plan", self.on_plan, RELIABLE, callback_group=inputs)
        else:
            self.sources.subscribe("waypoint", PointStamped, "waypoint", self.on_waypoint, RELIABLE,
                                   callback_group=inputs)
        self.create_subscription(OccupancyGrid, "map", self._map_received, LATCHED, callback_group=inputs)
        if self.config.vision.mode != "off":  # the localizer's pose to PX4, never behind a plan
            self.create_subscription(PoseWithCovarianceStamped, str(values["vision_topic"]), self.on_vision_pose,
                                     SENSOR, callback_group=MutuallyExclusiveCallbackGroup())
        for name in ("arm", "start", "hold", "land", "rtl", "clear_mission"):
            self.create_service(Trigger, f"~/{name}", self._trigger(name), callback_group=services)
        self.create_service(Takeoff, "~/takeoff", self.on_takeoff, callback_group=services)
        # a plan refused at the vehicle's cell: ask the planner for one from where it is
        replan_service = str(values["replan_service"])
        self._replan_client = (self.create_client(PlanPath, replan_service, callback_group=services)
                               if replan_service else None)
        self._replan_retry_s = float(values["replan_retry_s"])
        self._replan_asked = -math.inf
        self._replan_lock = threading.Lock()
        self._replan_future: Future | None = None
        self.replan_requests = 0
        self.create_timer(1.0 / float(values["state_rate_hz"]), lambda: self.guard.run("state", self.publish_state))
        self.create_timer(1.0 / float(values["pose_rate_hz"]), lambda: self.guard.run("pose", self.publish_pose))
        self.create_timer(1.0, lambda: self.guard.run("health", self.publish_health))
        P.on_set(self, PARAMETERS, self._apply_parameters)
        self._autostart: threading.Thread | None = None
        if values["autostart"]:
            self._start_autostart()

    # --- lifecycle ---
    def _start_autostart(self) -> None:
        """Configure (retrying until the autopilot answers) and activate, off the constructor's
        thread; returns once the link is open (its local address is known)."""
        opened = threading.Event()

        def run() -> None:
            try:
                while not self._stopping():
                    if self.trigger_configure() == SUCCESS:
                        break
                    opened.set()  # a failed configure closed the link: do not keep start waiting
                    self._closing.wait(1.0)
                opened.set()
                if not self._stopping() and self.lifecycle == "inactive":
                    self.trigger_activate()
            except _rclpy.RCLError:
                # Ctrl-C shuts the context down before destroy_node() sets _closing: the
                # transition in progress can no longer be published. Nothing to report then.
                opened.set()
                if not self._stopping():
                    raise

        self._link_opened = opened
        self._autostart = threading.Thread(target=run, name="bridge-autostart", daemon=True)
        self._autostart.start()
        opened.wait(timeout=5.0)

    def _stopping(self) -> bool:
        """The node is being destroyed, or its context was shut down (Ctrl-C)."""
        return self._closing.is_set() or not self.context.ok()

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Open the link; succeed once the autopilot is locked on with HOME_POSITION known and
        the PX4 parameter check done, else close it again and fail."""
        try:
            bridge = VehicleBridge(self.config)
            self._check_field(bridge)
            self.bridge = bridge.open()
            opened = getattr(self, "_link_opened", None)
            if opened is not None:
                opened.set()
            if not self._wait_configured(bridge):
                if self._stopping():  # Ctrl-C or destroy: no failure to report (rosout is gone)
                    self._close_bridge()
                    return FAILURE
                why = self._not_ready(bridge)
                self._closed_message = f"configure failed: {why} within {self._configure_timeout_s:g} s"
                self.get_logger().error(self._closed_message)
                self._close_bridge()
                return FAILURE
        except SkypilotError as exc:  # a link that cannot open, a refused setting: one line
            self._closed_message = f"configure failed: {exc.one_line()}"
            self.get_logger().error(self._closed_message)
            self._close_bridge()
            return FAILURE
        except Exception as exc:  # noqa: BLE001 - a fault (rclpy would say only "error"): traceback, counted
            self._closed_message = f"configure failed: {self.faults.report(self, self.health, 'configure', exc)}"
            self._close_bridge()
            return FAILURE
        self.lifecycle = "inactive"
        self.get_logger().info(f"configured: link {self.config.link.url} locked on "
                               f"({self.bridge.link.lock_reason}), link_mode {self.config.link_mode}, "
                               f"input {self.resolve_topic_name(self.plan_input)}, {self._field_words()}")
        return SUCCESS

    def _wait_configured(self, bridge: VehicleBridge) -> bool:
        deadline = time.monotonic() + self._configure_timeout_s
        while time.monotonic() < deadline and not self._stopping():
            bridge.feed_watchdog()  # a ChangeState call blocks this node's timers meanwhile
            if self._not_ready(bridge) == "":
                return True
            time.sleep(0.02)
        return self._not_ready(bridge) == ""

    def _not_ready(self, bridge: VehicleBridge) -> str:
        st = bridge.status()
        if not bridge.link.locked or not st.connected:
            return "no autopilot HEARTBEAT with telemetry"
        if bridge.flies_on_vision and bridge.params_checked:
            return ""  # PX4's position comes from the vision the node streams once configured
        if st.home_known and math.isnan(st.position_enu[0]) and not bridge.estimate.valid():
            return "no horizontal position from the autopilot yet (its estimator is starting)"
        if not st.home_known or math.isnan(st.position_enu[0]):
            return "no HOME_POSITION / local position from the autopilot"
        if not bridge.params_checked:
            return "PX4 parameter check not done"
        return bridge.vision_pending()

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Activate the lifecycle publishers, then accept plans; a fault fails the transition
        (the node stays inactive, counted on /diagnostics)."""
        if not self.guard.run("activate", lambda: self._activate(state)):
            return FAILURE
        self._active = True
        self.lifecycle = "active"
        self.get_logger().info("active: publishing, plans accepted")
        return SUCCESS

    def _activate(self, state: LifecycleState) -> None:
        ret = LifecycleNode.on_activate(self, state)  # the lifecycle publishers, before anything uses them
        if ret != SUCCESS:
            raise RuntimeError(f"rclpy refused to activate the publishers: {ret}")

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Stop the plan and land the vehicle (or hold it: ``on_deactivate``); plans are
        refused from here on. A fault while leaving is counted and the transition goes on: the
        link stays open for hold / land / rtl."""
        self._active = False
        self.lifecycle = "inactive"
        self.guard.run("deactivate", lambda: self._leave("deactivated"))
        return super().on_deactivate(state)

    def _leave(self, why: str) -> None:
        """The bridge stops flying for good (deactivate, shutdown, Ctrl-C): land or hold the
        vehicle while the link is up, and say what the operator must do."""
        if self.bridge is not None:
            out = self.bridge.leave(self._on_deactivate)
            self.guard.report(out.ok, f"{why}: {out.message}")

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.guard.run("cleanup", self._close_bridge)  # the bridge is dropped even if closing faults
        self.lifecycle = "unconfigured"
        self._closed_message = "unconfigured: link closed"
        self.get_logger().info("cleaned up: link closed")
        return SUCCESS

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        if self._active:
            self.guard.run("shutdown", lambda: self._leave("shut down"))
        self._active = False
        self.guard.run("shutdown", self._close_bridge)
        self.lifecycle = "finalized"
        return SUCCESS

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._active = False
        self.guard.run("error", self._close_bridge)
        self.lifecycle = "unconfigured"
        return SUCCESS

    def _close_bridge(self) -> None:
        bridge, self.bridge = self.bridge, None
        if bridge is not None:
            bridge.close()

    # --- parameters and the field ---
    def _apply_parameters(self, changes: dict) -> None:
        """The runtime-changeable ones (max_speed_m_s): checked by the core, then applied. A
        SkypilotError refuses the set (its message is the reason); a fault is counted with its
        traceback, and refuses the set too."""
        try:
            self._set_parameters(changes)
        except SkypilotError:
            raise
        except Exception as exc:  # noqa: BLE001 - a fault: counted, then rclpy refuses the set
            self.guard.fault("parameters", exc)
            raise

    def _set_parameters(self, changes: dict) -> None:
        if "max_speed_m_s" in changes:
            speed = float(changes["max_speed_m_s"])
            if self.bridge is not None:
                self.bridge.set_max_speed(speed)  # ValidationError (a RefusedInputError): refused
            self.config.limits = replace(self.config.limits, max_speed_m_s=speed)  # next configure

    def _map_received(self, msg: OccupancyGrid) -> None:
        self.guard.run("map", lambda: self.on_map(msg))

    def on_map(self, msg: OccupancyGrid) -> None:
        info = msg.info
        # float32 on the wire: 0.1 m arrives as 0.10000000149
        geometry = (int(info.width), int(info.height), round(float(info.resolution), 6),
                    (float(info.origin.position.x), float(info.origin.position.y)))
        self._last_map = geometry
        if self._map_geometry is None:
            self._map_geometry = geometry
        if self.bridge is not None:
            self._check_field(self.bridge)

    def _check_field(self, bridge: VehicleBridge) -> None:
        """The field the bridge flies in: the override (checked against the latest map) or
        the first map (a later map of another geometry is a mismatch). A mismatch, or no
        field at all, refuses plans (``field_problem``: ERROR on /diagnostics)."""
        want = self.field or self._map_geometry
        latest, topic = self._last_map, self.resolve_topic_name("map")
        problem = ""
        bridge.field_pending = "" if want is not None else f"no field geometry yet: waiting for {topic}"
        if want is None:
            pass
        elif latest is not None and not _same_geometry(latest, want):
            problem = (f"{'the field parameters say' if self.field else 'the first map was'} "
                       f"{self._words(want)}, but {topic} is {self._words(latest)}")
        elif not _same_geometry(bridge.field_geometry(), want):
            try:
                bridge.set_field(*want)
            except SkypilotError as exc:
                problem = f"field {self._words(want)} refused: {exc}"
        if problem and problem != bridge.field_problem:
            self.get_logger().error(f"plans refused: {problem}")
        bridge.field_problem = problem

    @staticmethod
    def _words(g) -> str:
        return f"{g[0]}x{g[1]} cells of {g[2]:g} m at ({g[3][0]:g}, {g[3][1]:g})"

    def _field_words(self) -> str:
        if self.field is not None:
            return f"field {self._words(self.field)} (parameters, checked against the map)"
        if self._map_geometry is not None:
            return f"field {self._words(self._map_geometry)} (the map's)"
        return "field from the map (none yet)"

    # --- inputs ---
    def _refusal(self, what: str, command: str = "") -> Outcome | None:
        """Why ``what`` is refused in this lifecycle state, or None."""
        if self.bridge is None:
            return Outcome(False, f"{what} refused: mavlink_bridge is {self.lifecycle} (no link)")
        if not self._active and command not in SAFETY_COMMANDS:
            return Outcome(False, f"{what} refused: mavlink_bridge is {self.lifecycle}, not active")
        if what in START_COMMANDS:
            conflicts = [*self.sources.conflicts().values(), *self.peer_conflicts.conflicts()]
            if conflicts:
                return Outcome(False, f"{what} refused: source conflict: {'; '.join(conflicts)}")
        return None

    def on_plan(self, msg: PathPlan) -> None:
        # PathPlan.waypoints (ENU points: cell centres plus sub-cell sweeps) when the message
        # has them and they are filled; else the cells
        points = list(getattr(msg, "waypoints", []) or [])
        what = f"{len(points)} waypoints" if points else f"{len(msg.cells)} cells"
        self.guard.act("plans", f"plan {msg.plan_id} ({what})", lambda: self._submit_plan(msg, points))
        self.guard.run("replan", self.request_replan)

    def _submit_plan(self, msg: PathPlan, points: list) -> Outcome:
        out = self._refusal(f"plan {msg.plan_id}")
        if out is None:
            assert self.bridge is not None
            out = (self.bridge.submit_points([(p.x, p.y) for p in points]) if points
                   else self.bridge.submit_plan([(c.x, c.y) for c in msg.cells]))
        return out

    def on_vision_pose(self, msg: PoseWithCovarianceStamped) -> None:
        """The localizer's pose to PX4 (``VehicleBridge.send_vision``); a refusal shows on
        /diagnostics through the bridge's status."""
        bridge = self.bridge
        if bridge is not None:
            now_s = self.get_clock().now().nanoseconds * 1e-9
            self.guard.run("vision", lambda: bridge.send_vision(vision_pose(msg), now_s))

    def on_waypoint(self, msg: PointStamped) -> None:
        if msg.header.frame_id and msg.header.frame_id != self.frame_id:
            self.get_logger().warning(f"waypoint in frame '{msg.header.frame_id}' ignored: "
                                      f"expected '{self.frame_id}' (ENU metres)")
            return
        self.guard.act("waypoints", f"waypoint ({msg.point.x:.2f}, {msg.point.y:.2f})",
                       lambda: self._submit_waypoint(msg))
        self.guard.run("replan", self.request_replan)

    def _submit_waypoint(self, msg: PointStamped) -> Outcome:
        out = self._refusal("waypoint")
        if out is None:
            assert self.bridge is not None
            out = self.bridge.submit_waypoint(msg.point.x, msg.point.y)
        return out

    def request_replan(self) -> bool:
        """While the bridge holds for a plan from the vehicle's cell, call the planner's
        ``plan`` service (its answer arrives on path_plan like any plan); at most one call in
        flight and one per ``replan_retry_s``. True when a call was made."""
        bridge = self.bridge
        if self._replan_client is None or bridge is None or not self._active \
                or not bridge.status().replan_needed:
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
                               f"vehicle's cell ({bridge.status().replan_needed})")
        return True

    def _trigger(self, name: str) -> Callable[[Trigger.Request, Trigger.Response], Trigger.Response]:
        def cb(_request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
            out = self.guard.act(name, name, lambda: self._command(name))
            response.success, response.message = out.ok, out.message
            self.guard.run("replan", self.request_replan)
            return response
        return cb

    def _command(self, name: str) -> Outcome:
        out = self._refusal(name, name)
        if out is None:
            assert self.bridge is not None
            out = getattr(self.bridge, name)()
        return out

    def on_takeoff(self, request: Takeoff.Request, response: Takeoff.Response) -> Takeoff.Response:
        out = self.guard.act("takeoff", "takeoff", lambda: self._takeoff(float(request.altitude_m)))
        response.success, response.message = out.ok, out.message
        return response

    def _takeoff(self, altitude_m: float) -> Outcome:
        out = self._refusal("takeoff")
        if out is None:
            assert self.bridge is not None
            out = self.bridge.takeoff(altitude_m)
        return out

    # --- outputs ---
    def publish_state(self) -> None:
        bridge = self.bridge
        if bridge is None:
            return
        bridge.feed_watchdog()  # the executor is alive: keep heartbeating (in every state)
        if self._active:
            self.state_pub.publish(state_message(bridge.status(), self.get_clock().now().to_msg(),
                                                 self.frame_id, self.lifecycle))

    def publish_pose(self) -> None:
        bridge = self.bridge
        if bridge is None or not self._active:
            return
        st = bridge.status()
        stamp = self.get_clock().now().to_msg()
        w, x, y, z = st.attitude_enu
        # the attitude flows before PX4 has a position: with vision the localizer needs it to
        # make the poses PX4's position will come from (its yaw is PX4's magnetometer's)
        if st.home_known and not math.isnan(st.position_enu[0]):
            pose = PoseStamped()
            pose.header.stamp, pose.header.frame_id = stamp, self.frame_id
            pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = st.position_enu
            q = pose.pose.orientation
            q.w, q.x, q.y, q.z = w, x, y, z
            self.pose_pub.publish(pose)
        elif not bridge.flies_on_vision or not bridge.attitude_heard:
            return
        att = QuaternionStamped()
        att.header.stamp, att.header.frame_id = stamp, self.frame_id
        att.quaternion.w, att.quaternion.x, att.quaternion.y, att.quaternion.z = w, x, y, z
        self.att_pub.publish(att)

    def publish_health(self) -> None:
        bridge = self.bridge
        if bridge is None:
            self.health.set(ERROR, self._closed_message, lifecycle_state=self.lifecycle)
            self.health.publish()
            return
        st = bridge.status()
        level, text = st.health
        if level == HEALTH_ERROR and not st.connected:
            heard = bridge.link.heard()
            if heard:  # a spoofer's lone HEARTBEAT shows here, never as "connected"
                text += f"; heard, not taken: {'; '.join(heard[:3])}"
        if not self._active and level == HEALTH_OK:
            level, text = 1, f"{self.lifecycle}: plans refused; {text}"
        link = bridge.link
        where = link.autopilot_address
        autopilot = (f"{link.target_system}/{link.target_component}"
                     + (f" at {where[0]}:{where[1]}" if where else "")) if link.locked else "none"
        self.health.set(LEVELS[level], text, autopilot=autopilot, lock_reason=link.lock_reason,
                        flight_mode=st.flight_mode, armed=st.armed,
                        link_mode=st.link_mode, cells_reached=st.cells_reached,
                        replan_needed=st.replan_needed, replan_requests=self.replan_requests,
                        last_statustext=st.last_statustext, bridge_state=st.state,
                        lifecycle_state=self.lifecycle, field=self._field_words(), vision=st.vision,
                        **st.stats)
        self.request_replan()  # retry while the refusal stands
        self.health.publish()

    def destroy_node(self) -> None:
        self._closing.set()
        if self._autostart is not None:
            self._autostart.join(timeout=self._configure_timeout_s + 2.0)
        if self._active:  # Ctrl-C or a destroyed node, mid-mission: as a shutdown
            self.guard.run("shutdown", lambda: self._leave("shutting down"))
        self._active = False
        self.guard.run("shutdown", self._close_bridge)
        logging.getLogger("skypilot").removeHandler(self._log_handler)
        super().destroy_node()
        # rclpy's LifecycleNode never destroys its state machine, which holds the node and its
        # lifecycle services: the node stayed in the graph with a half-dead change_state that
        # made the next bridge's change_state unavailable (wait_for_service false for 20 s)
        self._state_machine.destroy_when_not_in_use()


def _same_geometry(a: Geometry, b: Geometry) -> bool:
    return a[:2] == b[:2] and all(math.isclose(u, v, rel_tol=1e-6, abs_tol=1e-6)
                                  for u, v in ((a[2], b[2]), (a[3][0], b[3][0]), (a[3][1], b[3][1])))


def vision_pose(msg: PoseWithCovarianceStamped) -> VisionPose:
    """PoseWithCovarianceStamped (field ENU, 6x6 row-major covariance) -> the core's pose."""
    p, o, c = msg.pose.pose.position, msg.pose.pose.orientation, msg.pose.covariance
    stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
    yaw = math.atan2(2 * (o.w * o.z + o.x * o.y), 1 - 2 * (o.y * o.y + o.z * o.z))
    return VisionPose(p.x, p.y, p.z, float(c[0]), float(c[7]), float(c[1]), stamp, yaw, float(c[35]))


def state_message(st: VehicleStatus, stamp, frame_id: str, lifecycle: str = "active") -> VehicleState:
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
    if hasattr(m, "bridge_state"):  # a workspace built before the structured fields lacks them
        level, text = st.health
        m.health, m.health_message = level, "" if level == HEALTH_OK else text
        m.bridge_state, m.lifecycle_state = st.state, lifecycle
        m.link_lost, m.geofence_breach, m.failsafe = st.link_lost, st.geofence_breach, st.failsafe
        m.replan_needed, m.field_ok = st.replan_needed, not (st.field_problem or st.field_pending)
    return m


def main(args=None) -> None:
    # Service callbacks block on COMMAND_ACKs: a multi-threaded executor keeps timers running.
    run_node(MavlinkBridgeNode, args, executor=lambda: MultiThreadedExecutor(num_threads=4))


if __name__ == "__main__":
    main()
