"""planner: the receding-horizon loop of the paper, P_t from (M_t, I_t, p_t).

Subscribes /skypilot/instruction (std_msgs/String), /skypilot/coverage_map and
/skypilot/pose. Publishes /skypilot/path_plan (skypilot_msgs/PathPlan), /skypilot/path
(nav_msgs/Path), /skypilot/waypoint (geometry_msgs/PointStamped, g_t in ENU metres) and
/skypilot/mission_spec (std_msgs/String, JSON: how the instruction was understood).
Serves /skypilot/plan (skypilot_msgs/PlanPath). A new instruction replans at once; with
``replan_on_cell_change`` every new cell in the coverage map replans too.

Plans are made by the core (``skypilot.plan_runner.PlanRunner`` over a ``PlanningSession``
built from the parameters by ``planner_params``, which declares them):
one lock, ``runner.lock``, guards the session and every callback takes it. Slow planners
(``llm``, ``mcts``; parameter ``background_planning``) plan on the runner's worker thread
without the lock, so maps, poses, instructions and /diagnostics keep flowing while a model
generates; a PathPlan is a pure function of the result (``conversions.path_plan_msg``), so
it starts where the plan was computed from, whatever the pose does meanwhile.

The ``plan`` service is a command (the request's instruction and its plan become the ones in
force and the plan is published) unless ``dry_run`` makes it a query; ``timeout_s`` abandons
a slow plan. Its ``error_code`` names why there is no plan (skypilot.session.PlanCode). The
service is ``plan_service``'s functions of this node.

Topic and service names are relative: /skypilot/... is the default namespace; another drone
runs the same node under its own (skypilot_common.names).
"""

from __future__ import annotations

import threading
import time
from typing import Any

from geometry_msgs.msg import PointStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Path
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.timer import Timer
from skypilot_common import parameters as P
from skypilot_common import params
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.faults import FaultCounter
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_common.runner import run_node
from skypilot_common.sources import SourceWatch
from skypilot_msgs.msg import CoverageMap, PathPlan
from skypilot_msgs.srv import PlanPath
from std_msgs.msg import Header, String

from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.instruction.echo import said_back
from skypilot.plan_runner import PlanRunner
from skypilot.session import PlanResult, SessionError, parse_mission, spec_document
from skypilot.tracker import settled_cell
from skypilot_planner import conversions, plan_service
from skypilot_planner.plan_worker import ReadWorker, reads_on_worker, superseded_note
from skypilot_planner.planner_params import (
    PARAMETERS,
    PLAN_SHAPING,
    ReaderHealth,
    new_session,
    planner_params,
    plans_in_background,
)


class PlannerNode(Node):
    obstacle_replans = 0  # replans because a cell of the plan in force became an obstacle

    def __init__(self, **kwargs) -> None:
        super().__init__("planner", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        v = self._values = P.declare(self, PARAMETERS)  # ValueError naming a bad setting stops the node
        # a bad setting stops the node, as above; a model that cannot load leaves the rules, an ERROR
        self.reader_health = ReaderHealth(v["instruction_parser"], self.get_logger().error)
        self.session = new_session(v, self.reader_health.unavailable)
        no_fly, reader = self.session.hard_no_fly, self.session.instruction_reader
        self.horizon = v["horizon"] or None
        self.replan_on_cell_change = v["replan_on_cell_change"]
        self.replan_when_on_course = v["replan_when_on_course"]
        self.altitude_m = v["altitude_m"]
        self.edge_margin_m = v["edge_margin_m"]
        self.hysteresis_m = v["hysteresis_m"]
        self.instruction_interval_s = v["instruction_min_interval_s"]
        self.frame_id = v["frame_id"]
        self.health = Health(self)
        self.health.add_check(self.reader_health.check)
        self.last_plan_msg: PathPlan | None = None  # the last plan published (the service answers with it)
        self.faults = FaultCounter()  # exceptions outside the error family: logged with tracebacks, counted
        self.runner = PlanRunner(self.session, self._publish_result, self._plan_fault,
                                 background=plans_in_background(v["background_planning"], v["planner"]))
        self._lock = self.runner.lock  # THE lock: the session's; every callback and the service take it
        # A model reads off the callbacks (the rule parser, sub-millisecond, reads in them): inputs,
        # /diagnostics and plain plan requests keep flowing while it reads, and shutdown never waits.
        self._stopping = threading.Event()
        self.reading = None if reader is None else ReadWorker(self._read, on_stop=self._cancel_read)
        self.rejected = params.RejectCounter()
        self._pending_instruction: str | None = None
        self._last_instruction_s = -1e9
        self._instruction_timer: Timer | None = None
        inputs = " and ".join(self.resolve_topic_name(t) for t in ("coverage_map", "pose"))
        self.health.set(WARN, f"waiting for {inputs}",
                        planner=v["planner"], hard_no_fly=len(no_fly))
        self._last_cell: tuple[int, int] | None = None

        # Latched: a node that (re)starts mid-mission (the bridge, rviz) gets the plan in force.
        self.plan_pub = self.create_publisher(PathPlan, "path_plan", LATCHED)
        self.path_pub = self.create_publisher(Path, "path", LATCHED)
        self.waypoint_pub = self.create_publisher(PointStamped, "waypoint", LATCHED)
        self.spec_pub = self.create_publisher(String, "mission_spec", LATCHED)
        self.sources = SourceWatch(self, self.health, v)
        self.sources.subscribe("instruction", String, "instruction", self.on_instruction, RELIABLE, operators=True)
        self.sources.subscribe("coverage_map", CoverageMap, "coverage_map", self.on_coverage, LATCHED)
        self.sources.subscribe("pose", PoseWithCovarianceStamped, "pose", self.on_pose, RELIABLE)
        # Its own group: under a multi-threaded executor a slow plan request does not hold up inputs.
        self.create_service(PlanPath, "plan", self.on_plan_request,
                            callback_group=MutuallyExclusiveCallbackGroup())
        self.create_timer(1.0, self.health.publish)
        self._initial_instruction = str(v["instruction"])  # adopted once the map is known
        P.on_set(self, PARAMETERS, self._set_in_flight)  # after every declaration
        self.get_logger().info(f"planner '{v['planner']}' ready, {len(no_fly)} hard no-fly cells")

    @property
    def worker(self) -> PlanRunner | None:
        """The runner when it computes on its worker thread (background planning), else None."""
        return self.runner if self.runner.background else None

    def _set_in_flight(self, changes: dict[str, Any]) -> None:
        """A runtime ``ros2 param set`` of the dynamic parameters (each already checked by its
        spec): the new planner is built first, so a set it refuses (the reason rclpy returns)
        changes nothing; a plan still computed with the old planner is not adopted (the
        session's generation); if the set shapes plans the vehicle gets a new plan at once."""
        if not changes:
            return
        with self._lock:
            values = {**self._values, **changes}
            if values["planner"] == "llm" and not values["model_dir"]:
                raise RefusedInputError("planner llm needs model_dir, which is read-only (the model is loaded at start)")
            if any(k in changes for k in PLAN_SHAPING if k != "horizon"):  # a new planner, same session
                self.session.set_planner(values["planner"], planner_params(values))  # refused: SkypilotError
            if plans_in_background(values["background_planning"], values["planner"]):
                self.runner.start_background()  # a slow planner now: on the worker, as at start
            self._values = values
            self.horizon = values["horizon"] or None
            self.replan_on_cell_change = values["replan_on_cell_change"]
            self.replan_when_on_course = values["replan_when_on_course"]
            self.health.update(planner=values["planner"])
            self.get_logger().info("parameters set in flight: "
                                   + ", ".join(f"{k}={v!r}" for k, v in sorted(changes.items())))
            session = self.session
            replan = any(k in changes for k in PLAN_SHAPING) and session.grid is not None and session.pose is not None
        if replan:
            self.replan("parameters " + ", ".join(sorted(changes)) + " changed")

    def _fault(self, exc: BaseException, where: str = "plans") -> str:
        """An exception outside the error family: a programming error, logged with its
        traceback and counted on /diagnostics (never reported as a refused input)."""
        return self.faults.report(self, self.health, where, exc)

    def _plan_fault(self, exc: BaseException) -> None:
        self._fault(exc, "plans")  # the runner's callback: a plan computed on the worker raised a fault

    def destroy_node(self) -> None:
        self._stopping.set()
        if self.reading is not None:
            self.reading.stop()  # never joined: a read in progress must not hold the shutdown
        self.runner.stop(timeout_s=0.5)
        super().destroy_node()

    def _cancel_read(self) -> None:
        """Stop a local model's read between two tokens (a server's read is a daemon thread's)."""
        cancel = getattr(getattr(self.session.instruction_reader, "local", None), "cancel", None)
        if callable(cancel):
            cancel()

    # -- inputs -----------------------------------------------------------------------------
    def on_instruction(self, msg: String) -> None:
        with self._lock:
            self._on_instruction(msg)

    def _on_instruction(self, msg: String) -> None:
        self._pending_instruction = msg.data
        wait = self._last_instruction_s + self.instruction_interval_s - time.monotonic()
        if wait <= 0:
            self._take_instruction()
        elif self._instruction_timer is None:  # the latest text of the burst is taken then
            self._instruction_timer = self.create_timer(wait, self._take_instruction)

    def _take_instruction(self) -> None:
        with self._lock:
            self._take_pending_instruction()

    def _take_pending_instruction(self) -> None:
        if self._instruction_timer is not None:
            self.destroy_timer(self._instruction_timer)
            self._instruction_timer = None
        text, self._pending_instruction = self._pending_instruction, None
        if text is None:
            return
        self._last_instruction_s = time.monotonic()
        try:
            if self._on_worker(text):
                self._read_later(text, replan=True)
                return
            if self.adopt_instruction(text) is None:
                self.replan("new instruction")
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, node keeps running
            self._fault(exc, "instructions")

    # -- reading on the worker (a model reader) ---------------------------------------------
    def _on_worker(self, text: str) -> bool:
        """Under the lock: whether ``text`` is read on the ReadWorker (a model may read it)."""
        return reads_on_worker(self.reading, self.session.instruction_reader, self.session.grid, text)

    def _read(self, text: str) -> tuple[Any, Any]:
        """The read itself, on the ReadWorker: the map snapshot is taken under the lock, the
        model reads without it. Returns (spec, the grid it was read for)."""
        with self._lock:
            grid, hard, reader = self.session.grid, self.session.hard_no_fly, self.session.instruction_reader
        if grid is None:
            raise SessionError("no map yet: an instruction names places on the map")
        return parse_mission(text, grid, hard, reader), grid

    def _read_later(self, text: str, replan: bool) -> None:
        assert self.reading is not None  # _on_worker: only with a reader thread
        fut = self.reading.submit(text, coalesce=True)
        fut.add_done_callback(lambda f: self._adopt_read(text, f, replan))

    def _adopt_read(self, text: str, fut: Any, replan: bool) -> None:
        """A topic instruction's read is done (on the reader's thread): adopt it, replan."""
        if fut.cancelled() or self._stopping.is_set():
            return
        try:
            spec, grid = fut.result()
            with self._lock:
                refused = "superseded" if self.reading and self.reading.stale(fut) else self._adopt_spec(text, spec, grid)
            if refused is None and replan:
                self.replan("new instruction")
        except SkypilotError as exc:  # refused: the old instruction stays in force
            self._rejected("instructions", f"instruction refused: {exc}")
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, node keeps running
            self._fault(exc, "instructions")

    def _adopt_spec(self, text: str, spec: Any, grid: Any) -> str | None:
        """Adopt a spec read for ``grid`` (under the lock); a map that changed meanwhile must
        still hold it. Returns why it was refused, or None."""
        try:
            self.session.adopt_reading(text, spec, grid, spec_document(spec))
        except SkypilotError as exc:
            self._rejected("instructions", f"instruction refused: {exc}")
            return str(exc)
        self.spec_pub.publish(String(data=self.session.spec_json))
        self.get_logger().info(f"instruction adopted: {text[:120]!r}; understood: {said_back(spec)[:300]}")
        for note in spec.notes:
            if note.startswith("readings differ"):
                self.get_logger().warn(f"instruction {text[:80]!r}: {note[:600]}")
        return None

    def _rejected(self, what: str, why: str, level=WARN) -> None:
        """Count a refused message, report it on /diagnostics, log it at most every 2 s."""
        self.rejected.report(self, self.health, what, why, level)

    def adopt_instruction(self, text: str) -> str | None:
        """Adopt the instruction; returns why it was refused, or None."""
        try:
            self.session.set_instruction(text)
        except SkypilotError as exc:  # refused: the old instruction stays in force
            self._rejected("instructions", f"instruction refused: {exc}")
            return str(exc)
        self.spec_pub.publish(String(data=self.session.spec_json))
        self.get_logger().info(f"instruction adopted: {text[:120]!r}" + superseded_note(self.reading))
        return None

    def on_coverage(self, msg: CoverageMap) -> None:
        with self._lock:
            self._on_coverage(msg)

    def _on_coverage(self, msg: CoverageMap) -> None:
        # Every step inside: a latched poisoned map arrives again at every restart, so nothing
        # it carries may raise out of the callback (the node would crash-loop on it).
        try:
            grid, visits = conversions.grid_from_coverage_map(msg, self.session.limits)
            previous = (self.session.grid, self.session.coverage)
            self.session.set_map(grid)
            try:
                self.session.set_visits(visits)
            except SkypilotError:
                self.session.grid, self.session.coverage = previous  # all of the message or none of it
                raise
            if self._initial_instruction:
                text, self._initial_instruction = self._initial_instruction, ""
                if self._on_worker(text):
                    self._read_later(text, replan=False)
                else:
                    self.adopt_instruction(text)
            if msg.has_current_cell:
                self.update_cell((msg.current_cell.x, msg.current_cell.y))
            blocked = [c for c in self.session.active if not grid.is_free(c)]
            if blocked and self.session.pose is not None:
                # A cell of the plan in force became an obstacle (radar perception): replan at
                # once, not at the next cell (the vehicle may be flying towards it now).
                self.obstacle_replans += 1
                self.get_logger().warn(f"plan blocked: {blocked[0]} is now an obstacle; replanning")
                self.replan(f"obstacle at {blocked[0]} on the plan")
        except SkypilotError as exc:
            self._rejected("coverage_maps", f"coverage map rejected: {exc}", ERROR)
        except MemoryError as exc:  # a map too big to build: the message's fault, refused like a bad one
            self._rejected("coverage_maps", f"coverage map failed: {type(exc).__name__}: {exc}", ERROR)
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, node keeps running
            self._fault(exc, "coverage_maps")

    def on_pose(self, msg: PoseWithCovarianceStamped) -> None:
        with self._lock:
            self._on_pose(msg)

    def _on_pose(self, msg: PoseWithCovarianceStamped) -> None:
        if self.session.grid is None:
            return
        try:
            conversions.cell_of_pose(self.session.grid, msg.pose.pose)  # checks the pose: finite, on the field
            position = msg.pose.pose.position
            self.update_cell(settled_cell(self.session.grid, position.x, position.y, self._last_cell,
                                          self.hysteresis_m))
        except SkypilotError as exc:
            self.rejected.add("poses")
            self.health.update(**self.rejected.values())
            self.get_logger().warn(f"pose ignored: {exc}", throttle_duration_sec=5.0)
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, node keeps running
            self._fault(exc, "poses")

    def update_cell(self, cell: tuple[int, int]) -> None:
        self.session.set_pose(cell)
        if cell == self._last_cell:
            return
        self._last_cell = cell
        if not self.replan_on_cell_change:
            return
        if self.session.follow(cell) and not self.replan_when_on_course:
            self.publish_waypoint(self.session.active[0], self.header())  # on course: the plan stands
            return
        self.replan(f"reached {cell}")

    # -- outputs ----------------------------------------------------------------------------
    def replan(self, reason: str) -> PlanResult | None:
        """Plan now and publish; in background, queue the replan and return None."""
        return self.runner.replan(self.horizon, reason)

    def _publish_result(self, reason: str, result: PlanResult) -> None:
        """The runner's publish callback (under the lock), for every adopting plan."""
        if not result.success:
            self.health.set(WARN, result.message)
            self.get_logger().warn(f"no plan ({reason}): {result.message}", throttle_duration_sec=2.0)
            return
        self.publish_plan(result)
        self.get_logger().debug(f"plan {result.plan_id} ({reason}): {result.message}")

    def to_msg(self, result: PlanResult) -> PathPlan:
        return conversions.path_plan_msg(result, self.header(), self.altitude_m)

    def publish_plan(self, result: PlanResult) -> PathPlan:
        plan, grid = result.plan, result.grid
        if plan is None or grid is None:  # a programming error (a fault), never a refusal
            raise TypeError(f"plan {result.plan_id} has no plan or grid: only a successful result is published")
        msg = self.to_msg(result)
        self.last_plan_msg = msg
        self.plan_pub.publish(msg)
        self.path_pub.publish(conversions.path_msg(msg.waypoints, msg.header))
        if result.cells:
            self._publish_point(*grid.cell_center(result.cells[0]), msg.header)
        self.health.set(OK, "planning", **self.rejected.values(), plan_id=result.plan_id, cells=len(result.cells),
                        latency_ms=f"{plan.latency_s * 1e3:.2f}", predicted_cr=f"{plan.predicted_coverage_rate:.3f}",
                        search_capped=bool(plan.extras.get("search_capped", False)))  # the safety cap cut its search
        return msg

    def publish_waypoint(self, cell: tuple[int, int], header: Header) -> None:
        if self.session.grid is None:  # a programming error: a cell to fly to comes from a map
            raise TypeError(f"waypoint {cell} without a map")
        self._publish_point(*self.session.grid.cell_center(cell), header)

    def _publish_point(self, x: float, y: float, header: Header) -> None:
        waypoint = PointStamped(header=header)
        waypoint.point.x, waypoint.point.y, waypoint.point.z = float(x), float(y), self.altitude_m
        self.waypoint_pub.publish(waypoint)

    def header(self) -> Header:
        return Header(stamp=self.get_clock().now().to_msg(), frame_id=self.frame_id)

    def on_plan_request(self, request: PlanPath.Request, response: PlanPath.Response) -> PlanPath.Response:
        return plan_service.answer(self, request, response)  # the plan service: plan_service.py


def main(args=None) -> None:
    # Multi-threaded: a plan request (its own callback group) runs beside the input callbacks.
    run_node(PlannerNode, args, executor=MultiThreadedExecutor)


if __name__ == "__main__":
    main()
