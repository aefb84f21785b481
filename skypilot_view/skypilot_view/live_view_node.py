"""live_view: the mission live, for the operator, over Foxglove WebSocket and a console page.

Subscribes coverage_map, map, path_plan, vehicle_pose, scan, mission_spec, vehicle_state,
/diagnostics and the coverage_search action's feedback and status; serves

* the Foxglove WebSocket protocol (``foxglove-sdk``) on ``foxglove_port``: the channels of
  :data:`skypilot.view.foxglove_json.CHANNELS` (JSON), and client publish on ``instruction``;
* the console page and its JSON API (:mod:`skypilot.view.console`) on ``port``.

Instructions from either go out on ``instruction`` (this node is one of the planner's
``operator_nodes``) after the checks of :class:`skypilot.view.guard.CommandGate`; start and
cancel go to the coverage_search action, hold / land / rtl / resume to the bridge's services.
Both servers bind to ``host`` (loopback by default; another address needs ``allow_remote``
and a token). Refusals are counted on /diagnostics. docs/live_view.md.
"""

from __future__ import annotations

import math
import os
import threading
from pathlib import Path
from typing import Any

import foxglove
from action_msgs.msg import GoalStatus, GoalStatusArray
from diagnostic_msgs.msg import DiagnosticArray
from foxglove import Schema
from foxglove.websocket import Capability, ServerListener, StatusLevel
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.action import ActionClient
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import qos_profile_action_status_default
from sensor_msgs.msg import LaserScan
from skypilot_common import parameters as P
from skypilot_common.diagnostics import OK, WARN, Health
from skypilot_common.names import node_kwargs, status_prefix
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.runner import run_node
from skypilot_msgs.action import CoverageSearch
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from std_msgs.msg import String
from std_srvs.srv import Trigger

from skypilot.view import foxglove_json
from skypilot.view.console import ConsoleServer
from skypilot.view.guard import CommandGate, Counters, RateLimiter, Refused, check_bind, client_message
from skypilot.view.state import Field, Plan, ViewState

STATIC_DIR = Path(__file__).resolve().parent / "static"
TOKEN_ENV = "SKYPILOT_VIEW_TOKEN"
BRIDGE_COMMANDS = {"hold": "hold", "land": "land", "rtl": "rtl", "resume": "start"}
STATUS_NAMES = {v: k.lower().removeprefix("status_") for k, v in vars(GoalStatus).items() if k.startswith("STATUS_")}

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("host", "127.0.0.1", "address both servers bind to; not loopback needs allow_remote and a token"),
    P.ParamSpec("allow_remote", False, "true: host may be a network address (commands then need the token)"),
    P.ParamSpec("token", "", "the token every command carries; empty = the SKYPILOT_VIEW_TOKEN environment "
                "variable; empty both = no token (loopback only)"),
    P.ParamSpec("port", 8766, "the console page (HTTP); 0 = any free port", lo=0, hi=65535),
    P.ParamSpec("foxglove_port", 8765, "the Foxglove WebSocket server; 0 = any free port", lo=0, hi=65535),
    P.ParamSpec("publish_hz", 5.0, "Foxglove channels sent per second (late joiners get everything within a period)",
                lo=0.1, hi=50.0),
    P.ParamSpec("instruction_rate_hz", 1.0, "commands a client may send per second, sustained", lo=0.01, hi=100.0),
    P.ParamSpec("instruction_burst", 4, "commands a client may send at once", lo=1, hi=100),
    P.ParamSpec("bridge", "mavlink_bridge", "the bridge node whose services hold / land / rtl / start are called"),
    P.ParamSpec("action", "coverage_search", "the CoverageSearch action served by coverage_executive"),
)


class _FoxgloveListener(ServerListener):
    """The server's callbacks (foxglove-sdk threads): only ``instruction`` may be published on."""

    def __init__(self, view: LiveViewNode) -> None:
        self.view = view
        self.allowed: set[tuple[int, int]] = set()
        self._lock = threading.Lock()

    def on_client_advertise(self, client: Any, channel: Any) -> None:
        if channel.topic.rsplit("/", 1)[-1] == foxglove_json.INSTRUCTION_TOPIC and channel.encoding == "json":
            with self._lock:
                self.allowed.add((client.id, channel.id))
        else:
            self.view.refuse("refused_channel", f"client channel {channel.topic[:60]!r} ({channel.encoding}): "
                             "only instruction (json) is taken")

    def on_client_unadvertise(self, client: Any, client_channel_id: int) -> None:
        with self._lock:
            self.allowed.discard((client.id, client_channel_id))

    def on_message_data(self, client: Any, client_channel_id: int, data: bytes) -> None:
        with self._lock:
            known = (client.id, client_channel_id) in self.allowed
        if not known:
            self.view.refuse("refused_channel", f"message on unadvertised or refused channel {client_channel_id}")
            return
        gate = self.view.gate
        try:
            text, token = client_message(gate, data)
            self.view.publish_instruction(gate.instruction(f"ws:{client.id}", token, text))
        except Refused as exc:
            self.view.refuse(None, f"Foxglove client {client.id}: {exc}")


class LiveViewNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("live_view", **node_kwargs(kwargs))
        v = P.declare(self, PARAMETERS)
        token = str(v["token"]) or os.environ.get(TOKEN_ENV, "")
        check_bind(str(v["host"]), bool(v["allow_remote"]), token)  # ValueError: run_node says it in one line
        self.state = ViewState()
        self.gate = CommandGate(token=token, limiter=RateLimiter(float(v["instruction_rate_hz"]),
                                                                 int(v["instruction_burst"])), counters=Counters())
        self.health = Health(self)
        self._last_refusal = ""
        self._refusals_reported = 0
        self._goal = None
        self._goal_lock = threading.Lock()
        self.instruction_pub = self.create_publisher(String, "instruction", RELIABLE)
        self._subscribe()
        self.action_client = ActionClient(self, CoverageSearch, str(v["action"]))
        self.bridge = str(v["bridge"])
        self._fox_context = foxglove.Context()
        self._listener = _FoxgloveListener(self)
        self.fox = self._start_foxglove(str(v["host"]), int(v["foxglove_port"]))
        ns = self.get_namespace().rstrip("/")
        self.channels = [(spec, foxglove.Channel(f"{ns}/{spec.topic}", context=self._fox_context, schema=Schema(
            name=spec.schema_name, encoding="jsonschema", data=b'{"type": "object"}'), message_encoding="json"))
            for spec in foxglove_json.CHANNELS]
        self.console = self._start_console(str(v["host"]), int(v["port"]))
        self.create_timer(1.0 / float(v["publish_hz"]), self._publish_foxglove)
        self.create_timer(1.0, self._publish_health)
        self.health.set(OK, "serving", console=self.console_url, foxglove=self.foxglove_url)
        self.get_logger().info(f"console {self.console_url}  Foxglove {self.foxglove_url}")

    # -- servers ----------------------------------------------------------------------------
    def _start_foxglove(self, host: str, port: int) -> Any:
        def start(p: int) -> Any:
            return foxglove.start_server(name="skypilot", host=host, port=p, capabilities=[Capability.ClientPublish],
                                         supported_encodings=["json"], server_listener=self._listener,
                                         context=self._fox_context)
        try:
            return start(port)
        except Exception as exc:  # noqa: BLE001 - foxglove-sdk raises its own error types for a busy port
            if port == 0:
                raise
            self.get_logger().warn(f"Foxglove port {port} unavailable ({exc}); using a free port")
            return start(0)

    def _start_console(self, host: str, port: int) -> ConsoleServer:
        def make(p: int) -> ConsoleServer:
            return ConsoleServer(host, p, STATIC_DIR, self.state, self.gate, self.publish_instruction,
                                 self.run_command, extra_status=lambda: {"foxglove": self.foxglove_url})
        try:
            server = make(port)
        except OSError as exc:
            if port == 0:
                raise
            self.get_logger().warn(f"console port {port} unavailable ({exc}); using a free port")
            server = make(0)
        return server.start()

    @property
    def host(self) -> str:
        return str(self.get_parameter("host").value)

    @property
    def console_url(self) -> str:
        return f"http://{self.host}:{self.console.port}/"

    @property
    def foxglove_url(self) -> str:
        return f"ws://{self.host}:{self.fox.port}"

    def destroy_node(self) -> None:
        self.console.stop()
        self.fox.stop()
        self.action_client.destroy()
        super().destroy_node()

    # -- inputs -----------------------------------------------------------------------------
    def _subscribe(self) -> None:
        self.create_subscription(CoverageMap, "coverage_map", self._on_coverage, LATCHED)
        self.create_subscription(OccupancyGrid, "map", self._on_map, LATCHED)
        self.create_subscription(PathPlan, "path_plan", self._on_plan, LATCHED)
        self.create_subscription(PoseStamped, "vehicle_pose", self._on_pose, SENSOR)
        self.create_subscription(LaserScan, "scan", self._on_scan, SENSOR)
        self.create_subscription(String, "mission_spec", self._on_spec, LATCHED)
        self.create_subscription(VehicleState, "vehicle_state", self._on_vehicle, RELIABLE)
        self.create_subscription(DiagnosticArray, "/diagnostics", self._on_diagnostics, 50)
        self.create_subscription(CoverageSearch.Impl.FeedbackMessage, "coverage_search/_action/feedback",
                                 self._on_feedback, 10)
        self.create_subscription(GoalStatusArray, "coverage_search/_action/status", self._on_status,
                                 qos_profile_action_status_default)

    def _on_coverage(self, msg: CoverageMap) -> None:
        n = msg.width * msg.height
        if len(msg.obstacles) != n or len(msg.visit_counts) != n:
            self.refuse("refused_input", f"coverage map of {msg.width} x {msg.height} with {len(msg.obstacles)} cells")
            return
        o = msg.origin.position
        self.state.set_field(Field(
            width=msg.width, height=msg.height, resolution=float(msg.resolution), origin=(float(o.x), float(o.y)),
            obstacles=[bool(b) for b in msg.obstacles], visits=[int(c) for c in msg.visit_counts],
            coverage_rate=float(msg.coverage_rate), duplicate_rate=float(msg.duplicate_rate),
            current_cell=(msg.current_cell.x, msg.current_cell.y) if msg.has_current_cell else None))

    def _on_map(self, msg: OccupancyGrid) -> None:
        self.state.set_prior([v >= 50 or v < 0 for v in msg.data])

    def _on_spec(self, msg: String) -> None:
        self.state.set_spec(msg.data)

    def _on_plan(self, msg: PathPlan) -> None:
        self.state.set_plan(Plan(
            plan_id=int(msg.plan_id), start=(msg.start.x, msg.start.y), cells=[(c.x, c.y) for c in msg.cells],
            waypoints=[(float(p.x), float(p.y)) for p in msg.waypoints], instruction=msg.instruction,
            backend=msg.backend, predicted_coverage_rate=float(msg.predicted_coverage_rate),
            compliance=float(msg.compliance)))

    def _on_pose(self, msg: PoseStamped) -> None:
        p, q = msg.pose.position, msg.pose.orientation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        self.state.set_pose(float(p.x), float(p.y), yaw)

    def _on_scan(self, msg: LaserScan) -> None:
        pose = self.state.pose
        if pose is None:
            return
        self.state.set_scan({"x": pose[0], "y": pose[1], "yaw": pose[2], "angle_min": float(msg.angle_min),
                             "angle_max": float(msg.angle_max), "ranges": [float(r) for r in msg.ranges]})

    def _on_vehicle(self, msg: VehicleState) -> None:
        self.state.set_vehicle({
            "connected": msg.connected, "armed": msg.armed, "flight_mode": msg.flight_mode,
            "bridge_state": msg.bridge_state, "holding": msg.holding, "health": int(msg.health),
            "health_message": msg.health_message, "status_text": msg.status_text,
            "battery": float(msg.battery_remaining) if math.isfinite(msg.battery_remaining) else None})

    def _on_diagnostics(self, msg: DiagnosticArray) -> None:
        prefix = status_prefix(self.get_namespace()) + ": "
        for s in msg.status:
            if s.name.startswith(prefix):
                level = s.level[0] if isinstance(s.level, (bytes, bytearray)) else int(s.level)
                self.state.set_diagnostic(s.name.removeprefix(prefix), level, s.message,
                                          {kv.key: kv.value for kv in s.values})

    def _on_feedback(self, msg: Any) -> None:
        f = msg.feedback
        self.state.set_action({"state": f.state, "coverage_rate": float(f.coverage_rate),
                               "cells_remaining": int(f.cells_remaining), "plan_id": int(f.plan_id),
                               "vehicle_mode": f.vehicle_mode, "elapsed_s": f.elapsed.sec + f.elapsed.nanosec * 1e-9})

    def _on_status(self, msg: GoalStatusArray) -> None:
        if msg.status_list:
            last = msg.status_list[-1]
            self.state.set_action({"goal_status": STATUS_NAMES.get(last.status, str(last.status))})

    # -- commands ---------------------------------------------------------------------------
    def publish_instruction(self, text: str) -> dict[str, Any]:
        """An instruction that passed the gate: out on the planner's topic."""
        self.instruction_pub.publish(String(data=text))
        self.get_logger().info(f"instruction from the view: {text[:120]!r}")
        return {"published": text}

    def run_command(self, name: str) -> dict[str, Any]:
        """start / cancel through the action, the others through the bridge's services (an HTTP thread)."""
        if name == "start":
            result = self._start_mission()
        elif name == "cancel":
            result = self._cancel_mission()
        else:
            result = self._call_bridge(BRIDGE_COMMANDS[name])
        self.state.last_result = {"command": name, **result}
        return result

    def _wait(self, future: Any, timeout_s: float) -> Any:
        done = threading.Event()
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(timeout_s):
            return None
        return future.result()

    def _call_bridge(self, service: str) -> dict[str, Any]:
        client = self.create_client(Trigger, f"{self.bridge}/{service}")
        try:
            if not client.wait_for_service(timeout_sec=2.0):
                return {"ok": False, "error": f"the bridge's {service} service is not available"}
            res = self._wait(client.call_async(Trigger.Request()), 15.0)
            if res is None:
                return {"ok": False, "error": f"no answer from the bridge's {service} within 15 s"}
            return {"ok": bool(res.success), "message": res.message}
        finally:
            self.destroy_client(client)

    def _start_mission(self) -> dict[str, Any]:
        if not self.action_client.wait_for_server(timeout_sec=2.0):
            return {"ok": False, "error": "no coverage_search action server (coverage_executive is not running)"}
        plan = self.state.plan
        goal = CoverageSearch.Goal(instruction=plan.instruction if plan else "")
        handle = self._wait(self.action_client.send_goal_async(goal), 10.0)
        if handle is None or not handle.accepted:
            return {"ok": False, "error": "the mission goal was refused"}
        with self._goal_lock:
            self._goal = handle
        self.state.set_action({"goal_status": "accepted"})
        return {"ok": True, "message": "mission goal accepted"}

    def _cancel_mission(self) -> dict[str, Any]:
        with self._goal_lock:
            handle = self._goal
        if handle is None:
            return {"ok": False, "error": "no mission goal sent from this view to cancel"}
        res = self._wait(handle.cancel_goal_async(), 10.0)
        return {"ok": res is not None and len(res.goals_canceling) > 0, "message": "cancel requested"}

    # -- outputs ----------------------------------------------------------------------------
    def refuse(self, counter: str | None, message: str) -> None:
        """A refused request: counted (the gate counted its own), said to Foxglove clients and the log."""
        if counter:
            self.gate.counters.add(counter)
        self._last_refusal = message
        self.get_logger().warn(f"refused: {message}", throttle_duration_sec=2.0)
        try:
            self.fox.publish_status(message[:200], StatusLevel.Warning)
        except Exception:  # noqa: BLE001 - a server that stopped has no one to tell
            pass

    def _publish_foxglove(self) -> None:
        for spec, channel in self.channels:
            msg = spec.build(self.state)
            if msg is not None:
                channel.log(msg)

    def _publish_health(self) -> None:
        counts = self.gate.counters.values()
        refused = sum(n for k, n in counts.items() if k.startswith("refused"))
        level, message = OK, "serving"
        if refused > self._refusals_reported:
            level, message = WARN, f"refused {refused - self._refusals_reported} requests: {self._last_refusal}"
        self._refusals_reported = refused
        self.health.set(level, message, refused=refused, **counts)
        self.health.publish()


def main(args: list[str] | None = None) -> None:
    run_node(LiveViewNode, args, executor=MultiThreadedExecutor)  # commands wait on services: not on one thread


if __name__ == "__main__":
    main()
