"""planner: the receding-horizon loop of the paper, P_t from (M_t, I_t, p_t).

Subscribes /skypilot/instruction (std_msgs/String), /skypilot/coverage_map and
/skypilot/pose. Publishes /skypilot/path_plan (skypilot_msgs/PathPlan), /skypilot/path
(nav_msgs/Path), /skypilot/waypoint (geometry_msgs/PointStamped, g_t in ENU metres) and
/skypilot/mission_spec (std_msgs/String, JSON: how the instruction was understood).
Serves /skypilot/plan (skypilot_msgs/PlanPath). A new instruction replans at once; with
``replan_on_cell_change`` every new cell in the coverage map replans too.

Plans are made by the core (``skypilot.plan_runner.PlanRunner`` over a ``PlanningSession``):
one lock, ``runner.lock``, guards the session and every callback takes it. Slow planners
(``llm``, ``mcts``; parameter ``background_planning``) plan on the runner's worker thread
without the lock, so maps, poses, instructions and /diagnostics keep flowing while a model
generates; a PathPlan is a pure function of the result (``conversions.path_plan_msg``), so
it starts where the plan was computed from, whatever the pose does meanwhile.

The ``plan`` service is a command (the request's instruction and its plan become the ones in
force and the plan is published) unless ``dry_run`` makes it a query; ``timeout_s`` abandons
a slow plan. Its ``error_code`` names why there is no plan (skypilot.session.PlanCode).

Topic and service names are relative: /skypilot/... is the default namespace; another drone
runs the same node under its own (skypilot_common.names).
"""

from __future__ import annotations

import dataclasses
import threading
import time
from concurrent.futures import CancelledError
from typing import Any

from geometry_msgs.msg import PointStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Path
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from skypilot_common import parameters as P
from skypilot_common import params
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.faults import FaultCounter
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_common.runner import run_node
from skypilot_common.sources import SourceWatch, source_specs
from skypilot_msgs.msg import CoverageMap, PathPlan
from skypilot_msgs.srv import PlanPath
from std_msgs.msg import Header, String

from skypilot.errors import RefusedInputError, SkypilotError, UnavailableError
from skypilot.instruction.echo import said_back
from skypilot.instruction.llm_parser import PARSER_MODES
from skypilot.instruction.reader_factory import READER_PARAMETERS, reader_from_parameters
from skypilot.plan_runner import PlanOrder, PlanRunner, PlanTicket
from skypilot.planners import PLANNER_NAMES, planner_parameters
from skypilot.planners.mission import MissionPlanner
from skypilot.session import PlanCode, PlanningSession, PlanResult, SessionError, code_of, parse_mission, spec_document
from skypilot.tracker import settled_cell
from skypilot.validation import WEIGHT_RANGES, check_cell
from skypilot_planner import conversions
from skypilot_planner.plan_worker import ReadWorker, wait_for

SLOW_PLANNERS = frozenset({"llm", "mcts"})  # background_planning "auto" puts these on the worker
_MISSION = {f.name: f.default for f in dataclasses.fields(MissionPlanner)}  # the weights' defaults
_READER_HELP = {  # the instruction reader's parameters (defaults and checks: skypilot.instruction.reader_factory)
    "instruction_parser": "rules, llm, or rules_then_llm (the model only when the rules leave words unread or "
                          "fail); the model's reading passes the same checks and hard limits",
    "llm_backend": "the reader's backend: local (the built-in SmolLM2 reader, docs/instruction_reader.md), openai (GPT-4o, "
                   "vLLM, llama-server, Ollama) or transformers (a local directory)",
    "llm_model": "served model name (openai; empty = default) or model directory (transformers)",
    "llm_base_url": "the OpenAI-compatible server (vLLM's default; llama-server :8080/v1, Ollama :11434/v1)",
    "llm_api_key_env": "environment variable holding the key (local servers need none)",
    "llm_timeout_s": "per request; the instruction callback waits at most timeout x (retries + 1)",
    "llm_retries": "on 429 / 5xx / timeouts / junk bodies, with exponential back-off",
    "llm_max_tokens": "the reader's answer length (16 to 8192)",
    "llm_extra_body": "JSON object merged into each request, e.g. vLLM's chat_template_kwargs",
    "llm_device": "transformers: empty = cuda when present, else cpu",
    "llm_cache_dir": "empty = no cache; a directory = identical instructions are answered from disk",
}
_READER_CHOICES = {"instruction_parser": PARSER_MODES, "llm_backend": ("local", "openai", "transformers")}
# What a runtime set may change (the on-set callback checks them together, the next plan uses them).
_PLAN_SHAPING = ("planner", "c1", "c2", "c3", "dr_budget", "search_nodes", "horizon", "llm_samples")

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("planner", "mission", "planning backend: mission obeys the instruction (grounded's plan without "
                "one); llm needs model_dir", choices=PLANNER_NAMES, dynamic=True),
    P.ParamSpec("horizon", 0, "cells per plan; 0 = all remaining coverage", lo=0, hi=1_000_000, dynamic=True),
    P.ParamSpec("replan_on_cell_change", True, "the paper's receding horizon: replan whenever the vehicle enters "
                "a new cell (unless it is the plan's next cell)", dynamic=True),
    P.ParamSpec("replan_when_on_course", False, "true: re-send a plan at every cell, as the paper does", dynamic=True),
    P.ParamSpec("altitude_m", 0.8, "z of path and waypoint (the paper flies 0.8 m)", lo=0.0, hi=1000.0),
    P.ParamSpec("hysteresis_m", 0.2, "a pose counts in a new cell once it is this far inside it, as the "
                "coverage_mapper counts it: border jitter replans nothing", lo=0.0, hi=100.0),
    P.ParamSpec("edge_margin_m", 0.5, "waypoints (focus sweeps) stay this far inside the field: the bridge's "
                "plan_margin_m", lo=0.0, hi=1000.0),
    P.ParamSpec("frame_id", "map", "frame of everything published"),
    P.ParamSpec("no_fly_cells", [-1, -1], "hard no-fly cells; no instruction lifts them",
                constraints="flat x, y pairs, e.g. [3, 4, 3, 5]; [-1, -1] = none"),
    P.ParamSpec("c1", float(_MISSION["c1"]), "weight of CR in the score c1 CR - c2 DR + c3 E",
                lo=WEIGHT_RANGES["c1"][0], hi=WEIGHT_RANGES["c1"][1], lo_open=WEIGHT_RANGES["c1"][2], dynamic=True),
    P.ParamSpec("c2", float(_MISSION["c2"]), "weight of DR; > 0 stops before back-tracking that costs more DR than "
                "it gains CR", lo=WEIGHT_RANGES["c2"][0], hi=WEIGHT_RANGES["c2"][1], dynamic=True),
    P.ParamSpec("c3", float(_MISSION["c3"]), "weight of compliance E", lo=WEIGHT_RANGES["c3"][0],
                hi=WEIGHT_RANGES["c3"][1], dynamic=True),
    P.ParamSpec("dr_budget", -1.0, "grounded / mission: the highest CR whose mission DR stays within this fraction "
                "(0.015 = 1.5 %)", hi=1.0, dynamic=True, constraints="negative = off"),
    P.ParamSpec("search_nodes", 0, "grounded / mission: the fixed search effort of a plan in kernel nodes (the same "
                "inputs give the same plans, as the rosbag regression needs); 0 = the planner's default fixed "
                "effort (also fixed; only a time_budget_s, not a node parameter, makes plans depend on the load)",
                lo=0, hi=10**9, dynamic=True),
    P.ParamSpec("search_threads", 0, "grounded / mission on large fields (600+ free cells): a cold plan runs this many "
                "searches at once, one a thread, and keeps the shortest walk; 0 = 2 where the node may use 2 cores; "
                "1 where the cores are busy", lo=0, hi=64),
    P.ParamSpec("instruction", "", "instruction in force at start (operators publish on instruction)"),
    P.ParamSpec("model_dir", "", "planner llm: the model directory, loaded once at node start"),
    # 8, not LLMPlanner's 1: best of 8 walks is 1.07 x the proved minimum instead of 1.13 x, 0.74 s instead of 0.26 s
    P.ParamSpec("llm_samples", 8, "planner llm, egocentric models: best of N walks decoded in one batch (greedy + "
                "sampled, the shortest complete one kept); 1 = the single greedy answer", lo=1, hi=64, dynamic=True),
    P.ParamSpec("instruction_min_interval_s", 0.1, "a flood of instructions is coalesced: at most one parsed and "
                "planned per interval, the latest wins", lo=0.0, hi=60.0),
    P.ParamSpec("background_planning", "auto", "auto: slow planners (llm, mcts) plan on a worker thread, so inputs "
                "and /diagnostics keep flowing; on / off: always / never", choices=("auto", "on", "off")),
    # .get: a reader parameter new in the core still declares (test_parameters_docs asks for its help text)
    *(P.ParamSpec(name, default, _READER_HELP.get(name, "instruction reader (skypilot.instruction.reader_factory)"),
                  choices=_READER_CHOICES.get(name, ()))
      for name, default in READER_PARAMETERS.items()),
    *P.LIMIT_SPECS,
    # who may publish each input, instructions only operators (skypilot_common.sources, docs/deployment.md)
    *source_specs({"coverage_map": ["coverage_mapper"], "pose": ["radar_localizer"]}, operators=True),
)


def _cells_param(flat: list[int]) -> frozenset[tuple[int, int]]:
    if len(flat) % 2:
        raise RefusedInputError(f"no_fly_cells needs x, y pairs; got {len(flat)} numbers")
    return frozenset(check_cell("no_fly_cells", (flat[i], flat[i + 1])) for i in range(0, len(flat), 2))


def _planner_params(values: dict[str, Any]) -> dict[str, Any]:
    """The planner's parameters from the node's. The node declares every planner's parameters
    whatever the backend (with descriptors, so none is misspelt); each goes to the planners that
    take it (``planner_parameters``: lawnmower takes none), and ``make_planner`` refuses any
    other, never drops it."""
    every: dict[str, Any] = {"c1": values["c1"], "c2": values["c2"], "c3": values["c3"]}
    if values["dr_budget"] >= 0:  # off by default; the planner refuses a budget outside [0, 1]
        every["dr_budget"] = float(values["dr_budget"])
    if values["search_nodes"]:
        every["search_nodes"] = int(values["search_nodes"])
    if values["search_threads"]:
        every["search_threads"] = int(values["search_threads"])
    if values["model_dir"]:
        every["model"] = str(values["model_dir"])  # planner llm: loaded once, here at start
        every["samples"] = int(values["llm_samples"])
    takes = planner_parameters(values["planner"])
    return {k: v for k, v in every.items() if k in takes}


class PlannerNode(Node):
    obstacle_replans = 0  # replans because a cell of the plan in force became an obstacle

    def __init__(self, **kwargs) -> None:
        super().__init__("planner", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        v = self._values = P.declare(self, PARAMETERS)  # ValueError naming a bad setting stops the node
        limits = P.limits_from(v)
        reader = self._instruction_reader({k: v[k] for k in READER_PARAMETERS})
        no_fly = {c for c in _cells_param(list(v["no_fly_cells"])) if c != (-1, -1)}
        self.session = PlanningSession(v["planner"], planner_params=_planner_params(v), hard_no_fly=frozenset(no_fly),
                                       limits=limits, instruction_reader=reader, edge_margin_m=v["edge_margin_m"])
        self.horizon = v["horizon"] or None
        self.replan_on_cell_change = v["replan_on_cell_change"]
        self.replan_when_on_course = v["replan_when_on_course"]
        self.altitude_m = v["altitude_m"]
        self.edge_margin_m = v["edge_margin_m"]
        self.hysteresis_m = v["hysteresis_m"]
        self.instruction_interval_s = v["instruction_min_interval_s"]
        self.frame_id = v["frame_id"]
        self.health = Health(self)
        self.last_plan_msg: PathPlan | None = None  # the last plan published (the service answers with it)
        self.faults = FaultCounter()  # exceptions outside the error family: logged with tracebacks, counted
        self.runner = PlanRunner(self.session, self._publish_result, self._fault,
                                 background=_background(v["background_planning"], v["planner"]))
        self._lock = self.runner.lock  # THE lock: the session's; every callback and the service take it
        # A model reads off the callbacks (the rule parser, sub-millisecond, reads in them): inputs,
        # /diagnostics and plain plan requests keep flowing while it reads, and shutdown never waits.
        self._stopping = threading.Event()
        self.reading = None if reader is None else ReadWorker(self._read, on_stop=self._cancel_read)
        self.rejected = params.RejectCounter()
        self._pending_instruction: str | None = None
        self._last_instruction_s = -1e9
        self._instruction_timer = None
        inputs = " and ".join(self.resolve_topic_name(t) for t in ("coverage_map", "pose"))
        self.health.set(WARN, f"waiting for {inputs}",
                        planner=v["planner"], hard_no_fly=len(no_fly))
        self._last_cell = None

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
            if any(k in changes for k in _PLAN_SHAPING if k != "horizon"):  # a new planner, same session
                self.session.set_planner(values["planner"], _planner_params(values))  # refused: SkypilotError
            if _background(values["background_planning"], values["planner"]):
                self.runner.start_background()  # a slow planner now: on the worker, as at start
            self._values = values
            self.horizon = values["horizon"] or None
            self.replan_on_cell_change = values["replan_on_cell_change"]
            self.replan_when_on_course = values["replan_when_on_course"]
            self.health.update(planner=values["planner"])
            self.get_logger().info("parameters set in flight: "
                                   + ", ".join(f"{k}={v!r}" for k, v in sorted(changes.items())))
            session = self.session
            replan = any(k in changes for k in _PLAN_SHAPING) and session.grid is not None and session.pose is not None
        if replan:
            self.replan("parameters " + ", ".join(sorted(changes)) + " changed")

    def _fault(self, exc: BaseException, where: str = "plans") -> str:
        """An exception outside the error family: a programming error, logged with its
        traceback and counted on /diagnostics (never reported as a refused input)."""
        return self.faults.report(self, self.health, where, exc)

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

    def _instruction_reader(self, values: dict):
        """The LLM instruction reader, or None (the rule parser). A bad mode or parameter stops
        the node at start (RefusedInputError); a backend that cannot be built (a missing model
        directory) leaves the node on the rule parser, said loudly."""
        try:
            reader = reader_from_parameters(values)
        except UnavailableError as exc:  # LLMError, ReaderModelError: the server or the local model is missing
            self.get_logger().error(f"instruction_parser {values['instruction_parser']} unavailable ({exc}); "
                                    "reading instructions with the rule parser")
            return None
        return None if reader.mode == "rules" else reader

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
        if self.reading is not None:
            self._read_later(text, replan=True)
            return
        try:
            if self.adopt_instruction(text) is None:
                self.replan("new instruction")
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, node keeps running
            self._fault(exc, "instructions")

    # -- reading on the worker (a model reader) ---------------------------------------------
    def _read(self, text: str) -> tuple[Any, Any]:
        """The read itself, on the ReadWorker: the map snapshot is taken under the lock, the
        model reads without it. Returns (spec, the grid it was read for)."""
        with self._lock:
            grid, hard, reader = self.session.grid, self.session.hard_no_fly, self.session.instruction_reader
        if grid is None:
            raise SessionError("no map yet: an instruction names places on the map")
        return parse_mission(text, grid, hard, reader), grid

    def _read_later(self, text: str, replan: bool) -> None:
        fut = self.reading.submit(text, coalesce=True)
        fut.add_done_callback(lambda f: self._adopt_read(text, f, replan))

    def _adopt_read(self, text: str, fut: Any, replan: bool) -> None:
        """A topic instruction's read is done (on the reader's thread): adopt it, replan."""
        if fut.cancelled() or self._stopping.is_set():
            return
        try:
            spec, grid = fut.result()
            with self._lock:
                refused = self._adopt_spec(text, spec, grid)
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
        self.get_logger().info(f"instruction adopted: {text[:120]!r}")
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
                if self.reading is not None:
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
        msg = self.to_msg(result)
        self.last_plan_msg = msg
        self.plan_pub.publish(msg)
        self.path_pub.publish(conversions.path_msg(msg.waypoints, msg.header))
        if result.cells:
            x, y = result.grid.cell_center(result.cells[0])  # type: ignore[union-attr]  # a plan has its grid
            self._publish_point(x, y, msg.header)
        plan = result.plan
        self.health.set(OK, "planning", **self.rejected.values(), plan_id=result.plan_id, cells=len(result.cells),
                        latency_ms=f"{plan.latency_s * 1e3:.2f}", predicted_cr=f"{plan.predicted_coverage_rate:.3f}",
                        search_capped=bool(plan.extras.get("search_capped", False)))  # the safety cap cut its search
        return msg

    def publish_waypoint(self, cell: tuple[int, int], header: Header) -> None:
        self._publish_point(*self.session.grid.cell_center(cell), header)

    def _publish_point(self, x: float, y: float, header: Header) -> None:
        waypoint = PointStamped(header=header)
        waypoint.point.x, waypoint.point.y, waypoint.point.z = float(x), float(y), self.altitude_m
        self.waypoint_pub.publish(waypoint)

    def header(self) -> Header:
        return Header(stamp=self.get_clock().now().to_msg(), frame_id=self.frame_id)

    def on_plan_request(self, request: PlanPath.Request, response: PlanPath.Response) -> PlanPath.Response:
        try:
            return self._answer(request, response)
        except SkypilotError as exc:  # refused (a horizon, the instruction): the request's fault
            return _respond(response, False, code_of(exc), exc.one_line())
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, answered UNKNOWN
            return _respond(response, False, PlanCode.UNKNOWN, self._fault(exc, "plan_requests"))

    def _answer(self, request: PlanPath.Request, response: PlanPath.Response) -> PlanPath.Response:
        """Read the request's instruction (adopted, or for this query alone), then plan through
        the runner, waiting at most ``timeout_s``."""
        reading = None
        if request.instruction:
            refused, reading = self._request_instruction(request.instruction, adopt=not request.dry_run)
            if refused is not None:
                code = (PlanCode.UNAVAILABLE if refused == _SHUTTING_DOWN else
                        PlanCode.NO_MAP if self.session.grid is None else PlanCode.INVALID_REQUEST)
                return _respond(response, False, code, f"instruction refused: {refused}")
        order = PlanOrder(int(request.horizon) or self.horizon, "plan request", adopt=not request.dry_run,
                          reading=reading)
        ticket = self.runner.submit(order)
        result = self._wait(ticket, float(request.timeout_s))
        if result is None and self._stopping.is_set():
            return _respond(response, False, PlanCode.UNAVAILABLE, _SHUTTING_DOWN)
        if result is None:
            return _respond(response, False, PlanCode.TIMEOUT,
                            f"no plan within timeout_s {request.timeout_s:g} s: abandoned (nothing adopted or published)")
        _respond(response, result.success, result.code, result.message)
        if result.success:
            response.plan = self.to_msg(result)  # this request's plan (a later replan may be out already)
        return response

    def _wait(self, ticket: PlanTicket, timeout_s: float) -> PlanResult | None:
        """The ticket's result; None once ``timeout_s`` (> 0) passed or the node stops (the
        plan is then abandoned: neither adopted nor published)."""
        deadline = time.monotonic() + timeout_s if timeout_s > 0 else None
        while not ticket.done:
            if self._stopping.is_set() or (deadline is not None and time.monotonic() >= deadline):
                return self.runner.abandon(ticket)  # its result if it finished meanwhile
            ticket.wait_done(0.05 if deadline is None else max(0.0, min(0.05, deadline - time.monotonic())))
        return ticket.wait(0)

    def _request_instruction(self, text: str, adopt: bool) -> tuple[str | None, Any]:
        """A plan request's instruction, read (on the ReadWorker with a model reader) and
        adopted, or for a query returned as (text, spec, JSON). Returns (why refused, reading)."""
        if self.reading is not None:
            try:
                spec, grid = wait_for(self.reading.submit(text), self._stopping.is_set)
            except CancelledError:
                return _SHUTTING_DOWN, None
            except SkypilotError as exc:
                self._rejected("instructions", f"instruction refused: {exc}")
                return str(exc), None
        else:
            with self._lock:
                grid = self.session.grid
                if adopt:
                    return self.adopt_instruction(text), None
                if grid is None:
                    return "no map yet: an instruction names places on the map", None
                try:
                    spec = parse_mission(text, grid, self.session.hard_no_fly)
                except SkypilotError as exc:
                    return str(exc), None
        if not adopt:
            return None, (text, spec, spec_document(spec))
        with self._lock:
            return self._adopt_spec(text, spec, grid), None


_SHUTTING_DOWN = "the planner is shutting down"


def _respond(response: PlanPath.Response, success: bool, code: PlanCode, message: str) -> PlanPath.Response:
    response.success, response.error_code, response.message = success, int(code), message
    return response


def _background(mode: str, planner: str) -> bool:
    """Whether plans are computed on the worker thread (background_planning, the planner)."""
    if mode not in ("auto", "on", "off"):
        raise RefusedInputError(f"background_planning must be auto, on or off, not {mode!r}")
    return mode == "on" or (mode == "auto" and planner in SLOW_PLANNERS)


def main(args=None) -> None:
    # Multi-threaded: a plan request (its own callback group) runs beside the input callbacks.
    run_node(PlannerNode, args, executor=MultiThreadedExecutor)


if __name__ == "__main__":
    main()
