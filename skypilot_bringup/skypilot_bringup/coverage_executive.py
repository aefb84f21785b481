"""coverage_executive: the CoverageSearch action server, one coverage mission per goal.

A thin adapter: the mission's logic and its state machine are ``skypilot.executive`` (and its
``executive_goal``, ``executive_state``, ``executive_progress``); this node
gives it the graph. It serves ``coverage_search`` (skypilot_msgs/action/CoverageSearch;
/skypilot/coverage_search for the default drone) and, for each goal:

* sets the goal's planner options (``planner``, ``horizon``, ``dr_budget``) on the planner node
  through its standard ``<planner_node>/set_parameters_atomically`` service, all at once (a
  refusal names its reason, and nothing is changed);
* sends the instruction with the planner's ``plan`` service (skypilot_msgs/PlanPath): the
  planner adopts it, publishes the mission spec and a first plan as for an instruction on
  ``instruction``, and answers with its refusal reason or the spec the mission is judged by;
* calls the bridge's ``<bridge>/takeoff`` and ``<bridge>/start``, then publishes feedback (CR
  of the required cells, DR, cells covered / remaining, the latest ``path_plan`` id, the
  vehicle's mode) from ``coverage_map`` and ``vehicle_state`` until every reachable required
  cell is covered, or ``timeout_s``; lands (``<bridge>/land``) and waits for the disarm;
* on a cancel: ``<bridge>/hold``, then ``land``, ``rtl`` or keep holding, as the goal says.

One goal at a time: a goal while one is active is REJECTED (not preempted): a new mission
mid-air would re-plan and re-take-off under the first one's feet; the operator cancels first
and the cancel says what the vehicle does meanwhile. A cancel while landing is rejected too.
"""

from __future__ import annotations

import json
import math
import threading
import time
from collections import deque
from typing import Any

import skypilot_common.parameters as P
from builtin_interfaces.msg import Duration
from rcl_interfaces.srv import SetParametersAtomically
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.action.server import ServerGoalHandle
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from skypilot_common.diagnostics import OK, Health
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_common.runner import run_node
from skypilot_common.sources import SourceWatch, source_specs
from skypilot_msgs.action import CoverageSearch
from skypilot_msgs.msg import Cell as CellMsg
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from skypilot_msgs.srv import PlanPath, Takeoff
from skypilot_planner.conversions import grid_from_coverage_map
from std_msgs.msg import String
from std_srvs.srv import Trigger

from skypilot.errors import SkypilotError
from skypilot.executive import CallResult, ExecutiveConfig, MissionOutcome, MissionRun, PlanAnswer
from skypilot.executive_goal import ErrorCode, MissionGoal
from skypilot.executive_progress import CoverageSnapshot, Progress, VehicleSnapshot
from skypilot.executive_state import ExecState
from skypilot.silence import SilenceWatch

# the coverage map as published (latched), with a reader queue: each cell entry's map counts
COVERAGE_QOS = QoSProfile(depth=20, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
# Goal and cancel requests: every one kept (the services' default keeps the last 10, so of 50
# goals sent at once 39 were dropped unanswered and their clients waited forever)
GOAL_QOS = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
_DEFAULTS = ExecutiveConfig()
# the executor's own tick: vehicle_state's silence is counted only while this node is served
# (skypilot.silence: a stall of the whole process is the watcher's, not the bridge's)
WATCH_TICK_S = 0.1
PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("bridge", "mavlink_bridge", "the bridge node whose takeoff / start / hold / land / rtl "
                "services the executive calls (relative: <namespace>/mavlink_bridge/...)"),
    P.ParamSpec("planner_node", "planner", "the planner node whose parameters a goal's planner options set"),
    P.ParamSpec("plan_service", "plan", "the planner's PlanPath service the instruction goes to"),
    P.ParamSpec("default_instruction", "cover the whole field", "the instruction of a goal that gives none"),
    P.ParamSpec("default_timeout_s", 300.0, "a goal's timeout_s when it gives 0: land and fail with TIMEOUT",
                lo=0.0, lo_open=True),
    P.ParamSpec("map_wait_s", _DEFAULTS.map_wait_s, "wait this long for a coverage_map with the "
                "vehicle's cell, else NO_MAP", lo=0.0, lo_open=True),
    P.ParamSpec("link_wait_s", _DEFAULTS.link_wait_s, "wait this long for a connected vehicle_state, "
                "else NO_LINK", lo=0.0, lo_open=True),
    P.ParamSpec("land_wait_s", _DEFAULTS.land_wait_s, "after land / RTL, wait this long for the disarm, "
                "else LAND_FAILED", lo=0.0, lo_open=True),
    P.ParamSpec("hold_wait_s", _DEFAULTS.hold_wait_s, "after hold, wait this long for VehicleState.holding",
                lo=0.0, lo_open=True),
    P.ParamSpec("plan_wait_s", _DEFAULTS.plan_wait_s, "after take-off, wait this long for the bridge to accept a "
                "plan (VehicleState.mission_total > 0; mission mode uploads it to PX4) before start, else "
                "START_FAILED", lo=0.0, lo_open=True),
    P.ParamSpec("state_timeout_s", 2.0, "no vehicle_state for this long is a silent bridge (it publishes only "
                "while active): NO_LINK before takeoff, LINK_LOST in flight; counted while this node is served "
                "(a stall of its own process adds at most 3 s)", lo=0.0, lo_open=True),
    P.ParamSpec("feedback_period_s", _DEFAULTS.feedback_period_s, "feedback at most this often",
                lo=0.0, lo_open=True),
    P.ParamSpec("service_timeout_s", 15.0, "a bridge / planner service call waits this long for its answer",
                lo=0.0, lo_open=True),
    P.ParamSpec("plan_timeout_s", 60.0, "the first plan may take this long (an llm planner loads and "
                "generates)", lo=0.0, lo_open=True),
    # who may publish each input (docs/deployment.md): a second publisher is an ERROR, its messages ignored
    *source_specs({"coverage_map": ["coverage_mapper"], "vehicle_state": ["mavlink_bridge"], "path_plan": ["planner"],
                   "mission_spec": ["planner"]}),
)


class CoverageExecutiveNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("coverage_executive", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        self.values = P.declare(self, PARAMETERS)
        v = self.values
        self.config = ExecutiveConfig(map_wait_s=v["map_wait_s"], link_wait_s=v["link_wait_s"],
                                      land_wait_s=v["land_wait_s"], hold_wait_s=v["hold_wait_s"],
                                      plan_wait_s=v["plan_wait_s"], feedback_period_s=v["feedback_period_s"]).validate()
        self._lock = threading.Lock()
        self._coverage_msg: CoverageMap | None = None
        self._coverage: tuple[CoverageMap, CoverageSnapshot | None] | None = None  # converted once per map
        self._entries: deque[tuple[int, tuple[int, int]]] = deque(maxlen=100_000)
        self._vehicle_msg: VehicleState | None = None
        self._vehicle_watch = SilenceWatch(v["state_timeout_s"])  # its arrivals, against this node's ticks
        self._plan_id = 0
        self._busy = False  # a goal is accepted and not finished (one at a time)
        self._run: MissionRun | None = None  # its mission, once its execute callback started
        inputs = MutuallyExclusiveCallbackGroup()
        self.health = Health(self)
        self.health.set(OK, "idle")
        self.sources = SourceWatch(self, self.health, v)
        self.sources.subscribe("coverage_map", CoverageMap, "coverage_map", self._on_coverage, COVERAGE_QOS,
                               callback_group=inputs)
        self.sources.subscribe("vehicle_state", VehicleState, "vehicle_state", self._on_vehicle, RELIABLE,
                               callback_group=inputs)
        self.sources.subscribe("path_plan", PathPlan, "path_plan", self._on_plan, LATCHED, callback_group=inputs)
        self._in_force: str | None = None  # the planner's instruction, from its mission spec
        self.sources.subscribe("mission_spec", String, "mission_spec", self._on_spec, LATCHED, callback_group=inputs)
        self.create_timer(1.0, self.health.publish, callback_group=inputs)
        # in the inputs' group: a tick is delivered by the same executor, in turn with vehicle_state
        self.create_timer(WATCH_TICK_S, lambda: self._vehicle_watch.tick(time.monotonic()), callback_group=inputs)
        # service answers arrive while the goal's thread waits on them: their own group
        calls = ReentrantCallbackGroup()
        bridge = v["bridge"]
        self._bridge_clients: dict[str, Any] = {
            name: self.create_client(Trigger, f"{bridge}/{name}", callback_group=calls)
            for name in ("start", "hold", "land", "rtl")}
        self._bridge_clients["takeoff"] = self.create_client(Takeoff, f"{bridge}/takeoff", callback_group=calls)
        self._plan_client = self.create_client(PlanPath, v["plan_service"], callback_group=calls)
        # atomically: the planner's on-set callback sees the goal's options together (one replan)
        self._param_client = self.create_client(SetParametersAtomically,
                                                f"{v['planner_node']}/set_parameters_atomically", callback_group=calls)
        self._server = ActionServer(self, CoverageSearch, "coverage_search", execute_callback=self._execute,
                                    goal_callback=self._on_goal, cancel_callback=self._on_cancel,
                                    callback_group=ReentrantCallbackGroup(), goal_service_qos_profile=GOAL_QOS,
                                    cancel_service_qos_profile=GOAL_QOS, result_service_qos_profile=GOAL_QOS)
        self.get_logger().info(f"serving {self.resolve_topic_name('coverage_search')} (bridge "
                               f"{self.resolve_topic_name(bridge)}, planner {self.resolve_topic_name(v['planner_node'])})")

    def destroy_node(self) -> None:
        # rclpy's destroy_node leaves action servers alive (they hold the node handle), so the
        # node and its coverage_search server stayed in the ROS graph, never answering: a
        # client then saw a dead server first and its goal could miss the live one
        self._server.destroy()
        super().destroy_node()

    # --- inputs ------------------------------------------------------------------------------
    def _on_coverage(self, msg: CoverageMap) -> None:
        self._coverage_msg = msg
        if msg.has_current_cell:
            with self._lock:
                self._entries.append((int(msg.trajectory_length), (int(msg.current_cell.x), int(msg.current_cell.y))))

    def _on_vehicle(self, msg: VehicleState) -> None:
        self._vehicle_msg = msg
        self._vehicle_watch.heard(time.monotonic())

    def _on_plan(self, msg: PathPlan) -> None:
        self._plan_id = int(msg.plan_id)

    def _on_spec(self, msg: String) -> None:
        try:
            text = json.loads(msg.data).get("text") if msg.data else None
        except (ValueError, AttributeError):
            text = None
        self._in_force = str(text) if isinstance(text, str) else None

    def instruction_in_force(self) -> str | None:
        return self._in_force

    # --- the action --------------------------------------------------------------------------
    def _on_goal(self, goal: CoverageSearch.Goal) -> GoalResponse:
        with self._lock:
            if self._busy:
                state = self._run.machine.state.value if self._run is not None else "starting"
                self.get_logger().warning(f"goal {goal.instruction!r} rejected: a mission is active "
                                          f"({state}); cancel it first")
                return GoalResponse.REJECT
            self._busy = True  # taken now: a second goal arriving before execute starts is refused too
        return GoalResponse.ACCEPT

    def _on_cancel(self, _handle: ServerGoalHandle) -> CancelResponse:
        run = self._run
        state = run.machine.state if run is not None else ExecState.IDLE
        if state in (ExecState.LANDING, ExecState.CANCELING, ExecState.DONE, ExecState.FAILED):
            self.get_logger().info(f"cancel rejected: the mission is {state.value}")
            return CancelResponse.REJECT
        return CancelResponse.ACCEPT

    def _execute(self, handle: ServerGoalHandle) -> CoverageSearch.Result:
        g = handle.request
        try:
            goal = MissionGoal.checked(g.instruction, g.planner, int(g.horizon), float(g.dr_budget),
                                       float(g.altitude_m), g.on_cancel, float(g.timeout_s),
                                       default_instruction=self.values["default_instruction"],
                                       default_timeout_s=self.values["default_timeout_s"])
        except SkypilotError as exc:
            with self._lock:
                self._busy = False
            handle.abort()
            return CoverageSearch.Result(error_code=int(ErrorCode.INVALID_GOAL), error_msg=str(exc))
        self.health.set(OK, f"mission active: {goal.instruction[:80]!r}")
        run = MissionRun(goal, _GoalLink(self, handle), self.config, on_transition=self.get_logger().info)
        with self._lock:
            self._run = run
        try:
            outcome = run.run()
        finally:
            with self._lock:
                self._run, self._busy = None, False
        self.get_logger().info(f"goal {goal.instruction!r}: {ErrorCode(outcome.error_code).name} "
                               f"{outcome.error_msg}".rstrip() + (f" ({outcome.path_gaps} cell entries "
                               "missed by the flown path)" if outcome.path_gaps else ""))
        self.health.set(OK, f"idle; last mission {ErrorCode(outcome.error_code).name}")
        if outcome.error_code is ErrorCode.NONE:
            handle.succeed()
        elif outcome.error_code is ErrorCode.CANCELED and handle.is_cancel_requested:
            handle.canceled()
        else:
            handle.abort()
        return result_message(outcome)

    # --- what MissionLink needs (called on the goal's thread) -------------------------------
    def coverage(self) -> CoverageSnapshot | None:
        msg = self._coverage_msg
        if msg is None:
            return None
        cached = self._coverage
        if cached is not None and cached[0] is msg:
            return cached[1]
        try:
            grid, visits = grid_from_coverage_map(msg)
            snap: CoverageSnapshot | None = CoverageSnapshot(
                grid=grid, visits=visits,
                current_cell=(int(msg.current_cell.x), int(msg.current_cell.y)) if msg.has_current_cell else None,
                duplicate_rate=float(msg.duplicate_rate), trajectory_length=int(msg.trajectory_length))
        except SkypilotError as exc:  # a malformed coverage map (skypilot_planner.conversions)
            self.get_logger().warning(f"coverage_map ignored: {exc}", throttle_duration_sec=5.0)
            snap = None
        self._coverage = (msg, snap)
        return snap

    def cell_entries(self) -> list[tuple[int, tuple[int, int]]]:
        with self._lock:
            out = list(self._entries)
            self._entries.clear()
        return out

    def vehicle(self) -> VehicleSnapshot | None:
        msg = self._vehicle_msg
        if msg is None:
            return None
        # getattr: VehicleState gains fields in parallel work; only these are needed
        lifecycle = str(getattr(msg, "lifecycle_state", "") or "active")  # older bridges: always active
        return VehicleSnapshot(connected=bool(getattr(msg, "connected", False)) and lifecycle == "active",
                               armed=bool(getattr(msg, "armed", False)), mode=str(getattr(msg, "flight_mode", "")),
                               holding=bool(getattr(msg, "holding", False)),
                               fresh=not self._vehicle_watch.silent(time.monotonic()),
                               plan_items=int(msg.mission_total), bridge_state=str(msg.bridge_state),
                               reason=str(msg.health_message or msg.status_text))

    def latest_plan_id(self) -> int:
        return self._plan_id

    def call(self, client: Any, request: Any, timeout_s: float) -> tuple[Any | None, str]:
        """(response, "") or (None, why): the service is missing or did not answer in time."""
        if not client.wait_for_service(timeout_sec=min(timeout_s, 5.0)):
            return None, f"service {client.srv_name} not available"
        done = threading.Event()
        future = client.call_async(request)
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(timeout_s):
            client.remove_pending_request(future)
            return None, f"no answer from {client.srv_name} within {timeout_s:g} s"
        return future.result(), ""

    def set_planner(self, values: dict[str, str | int | float]) -> CallResult:
        request = SetParametersAtomically.Request(
            parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()])
        response, why = self.call(self._param_client, request, self.values["service_timeout_s"])
        if response is None:
            return CallResult(False, why)
        return CallResult(bool(response.result.successful), str(response.result.reason or "refused"))

    def request_plan(self, instruction: str, adopt: bool = True) -> PlanAnswer:
        request = PlanPath.Request(instruction=instruction, horizon=0, dry_run=not adopt)
        response, why = self.call(self._plan_client, request, self.values["plan_timeout_s"])
        if response is None:
            return PlanAnswer(False, why)
        return PlanAnswer(bool(response.success), str(response.message), str(response.plan.mission_spec_json),
                          int(response.plan.plan_id))

    def vehicle_command(self, name: str, altitude_m: float = 0.0) -> CallResult:
        request = Takeoff.Request(altitude_m=float(altitude_m)) if name == "takeoff" else Trigger.Request()
        response, why = self.call(self._bridge_clients[name], request, self.values["service_timeout_s"])
        if response is None:
            return CallResult(False, why)
        return CallResult(bool(response.success), str(response.message))


class _GoalLink:
    """MissionLink for one goal: the node's inputs and calls, this goal's feedback and cancel."""

    def __init__(self, node: CoverageExecutiveNode, handle: ServerGoalHandle) -> None:
        self.node, self.handle = node, handle
        self.coverage, self.vehicle, self.cell_entries = node.coverage, node.vehicle, node.cell_entries
        self.latest_plan_id, self.set_planner = node.latest_plan_id, node.set_planner
        self.instruction_in_force = node.instruction_in_force
        self.vehicle_command = node.vehicle_command
        self.understood = ""  # the planner's one-line reading of the goal's instruction (mission_spec's "said")

    def request_plan(self, instruction: str, adopt: bool = True) -> PlanAnswer:
        answer = self.node.request_plan(instruction, adopt)
        try:
            said = json.loads(answer.spec_json).get("said", "") if answer.spec_json else ""
        except (ValueError, AttributeError):
            said = ""
        self.understood = str(said)[:500] if said else self.understood
        return answer

    def publish_feedback(self, state: ExecState, progress: Progress | None, plan_id: int,
                         vehicle: VehicleSnapshot | None, elapsed_s: float) -> None:
        fb = CoverageSearch.Feedback(state=state.value, plan_id=int(plan_id), elapsed=duration(elapsed_s))
        if progress is not None:
            fb.coverage_rate, fb.duplicate_rate = float(progress.coverage_rate), float(progress.duplicate_rate)
            fb.cells_covered, fb.cells_remaining = progress.cells_covered, max(0, progress.cells_remaining)
        if vehicle is not None:
            fb.vehicle_mode, fb.holding = vehicle.mode, vehicle.holding
        fb.understood = self.understood
        self.handle.publish_feedback(fb)

    def cancel_requested(self) -> bool:
        return bool(self.handle.is_cancel_requested)


def duration(seconds: float) -> Duration:
    seconds = max(0.0, seconds) if math.isfinite(seconds) else 0.0
    whole = int(seconds)
    return Duration(sec=whole, nanosec=int((seconds - whole) * 1e9))


def result_message(outcome: MissionOutcome) -> CoverageSearch.Result:
    result = CoverageSearch.Result(error_code=int(outcome.error_code), error_msg=outcome.error_msg,
                                   flown_path=[CellMsg(x=int(x), y=int(y)) for x, y in outcome.flown_path],
                                   collision_free=outcome.collision_free, collisions_known=outcome.collisions_known,
                                   vehicle_mode=outcome.vehicle_mode, elapsed=duration(outcome.elapsed_s))
    if outcome.progress is not None:
        p = outcome.progress
        result.coverage_rate, result.duplicate_rate = float(p.coverage_rate), float(p.duplicate_rate)
        result.cells_covered, result.cells_required = p.cells_covered, p.cells_required
    return result


def main(args: list[str] | None = None) -> None:
    # Multi-threaded: a goal's execute callback waits on service answers and map updates,
    # which other threads deliver.
    run_node(CoverageExecutiveNode, args, executor=MultiThreadedExecutor)


if __name__ == "__main__":
    main()
