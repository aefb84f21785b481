"""mission_demo: a whole simulated coverage mission through the real graph.

Everything that would run on the Jetson runs here, in one process over real Fast DDS:
coverage_mapper, planner, radar_localizer and mavlink_bridge, plus radar_sim (ray-cast scans
from the vehicle's pose) standing in for the radar. The autopilot is ``skypilot.sim.vehicle``,
which speaks PX4's side of MAVLink over UDP on loopback (PX4 SITL cannot be built here).

The mission is one CoverageSearch goal to coverage_executive, the same action an operator
sends to the launched graph: the executive (``skypilot.executive.MissionRun``) takes off, flies
the planner's plans until the mission's cells are covered, and lands. The demo's operator says
the instruction (on ``instruction`` too, so the mission's bag replays it), sends the goal and
watches. It prints a summary (CR, DR, collisions, localization error, plans) and writes the
flown path as a PNG. Exit 0 when the field was covered with no collision and no geofence breach.

``--unmapped X,Y;X,Y``: the world has obstacles the prior map does not know. radar_sim scans
them and the vehicle collides with them (collisions are counted against this truth map); the
coverage mapper must detect them from the scans and the planner fly round them. CR then counts
the free cells reachable in the truth map, and the picture shows the detected cells.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path

import rclpy
from rclpy.action import ActionClient
from rclpy.node import Node
from rclpy.parameter import Parameter
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
from skypilot_common.names import DEFAULT_NAMESPACE, node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from skypilot_localization.radar_sim_node import RadarSimNode
from skypilot_msgs.action import CoverageSearch
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_view.demo_view import DemoView
from std_msgs.msg import String

from skypilot import run_dir
from skypilot.coverage import evaluate_trajectory, reachable_coverage_rate, validate_plan
from skypilot.domain import isolate
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.executive_goal import ErrorCode
from skypilot.executive_state import ExecState
from skypilot.grid import Cell, load_map
from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.perception.evaluation import unmapped_outcomes
from skypilot.perception.world import parse_cells, with_obstacles
from skypilot.progress import progress as tqdm  # tqdm on a terminal, a line every few seconds in logs
from skypilot.render import focus_sweeps, plot_mission, render_plan
from skypilot.sim.sim_config import DEFAULT_PARAMS
from skypilot.sim.vehicle import PX4_SITL_HOME, SimConfig, SimVehicle
from skypilot_bringup.coverage_executive import CoverageExecutiveNode
from skypilot_bringup.graph_executor import DrainingExecutor
from skypilot_bringup.mission_recorder import MissionRecorder

# The planner's search effort: fixed, not time-budgeted, so the mission's bag replays to the
# same plans (``skypilot regress``; the bag's stored planner parameters carry it). A c2 = 0
# mission plan runs its fixed tour search (about 8 ms on 10 x 10, as good as the 8 ms time
# budget: same CR and DR); the value is the kernel-node budget of a c2 > 0 or DR-budget plan
# (skypilot bench table1's, about 0.1-0.15 s). Planners without the parameter (llm) ignore it.
DEMO_SEARCH_NODES = 40_000


@dataclass
class MissionReport:
    covered: bool
    coverage_rate: float
    duplicate_rate: float
    trajectory: list[Cell]
    collisions: int
    plans: int
    elapsed_s: float
    max_localization_error_m: float
    vehicle_mode: str
    no_fly_entries: int = 0
    messages: list[str] = field(default_factory=list)
    # radar perception (--unmapped): the truth map's extra cells and how each was met
    unmapped: list[Cell] = field(default_factory=list)
    detections: list[dict] = field(default_factory=list)
    obstacle_replans: int = 0
    reachable_coverage_rate: float = 0.0
    map_obstacle_entries: int = 0  # the mapper's count, against its own (updated) map
    # each radar fix against the pose its scan was cast from: the localizer's own error (the
    # max_localization_error_m above is the estimate in force against the vehicle at sampling
    # time, so it also holds the autopilot pose stream's lag)
    fix_error_m: dict[str, float] = field(default_factory=dict)
    # from the accepted start to the last cell covered, and that per move (the flight's pace)
    flight_s: float = 0.0
    s_per_cell: float = 0.0
    autopilot: str = ""  # the external autopilot's URL; "" = the simulated vehicle
    ended: str = ""      # why the flight ended before the field was covered ("" = it did not)


class Operator(Node):
    """Plays the ground station: says the instruction, sends the CoverageSearch goal, and
    records what the graph says."""

    def __init__(self, **kwargs) -> None:
        super().__init__("demo_operator", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        self.coverage: CoverageMap | None = None
        self.state: VehicleState | None = None
        self.plans = 0
        self.spec_json = ""
        self.create_subscription(CoverageMap, "coverage_map", self._on_coverage, LATCHED)
        self.create_subscription(VehicleState, "vehicle_state", self._on_state, RELIABLE)
        self.create_subscription(PathPlan, "path_plan", self._on_plan, LATCHED)
        self.create_subscription(String, "mission_spec", self._on_spec, LATCHED)
        self.instruction_pub = self.create_publisher(String, "instruction", RELIABLE)
        self.action = ActionClient(self, CoverageSearch, "coverage_search")  # destroyed by run_mission

    def _on_coverage(self, msg: CoverageMap) -> None:
        self.coverage = msg

    def _on_state(self, msg: VehicleState) -> None:
        self.state = msg

    def _on_plan(self, _msg: PathPlan) -> None:
        self.plans += 1

    def _on_spec(self, msg: String) -> None:
        self.spec_json = msg.data


# A goal that ends so flew nothing worth a report: the demo says why in one line (exit 1)
NOT_FLOWN = frozenset({ErrorCode.INVALID_GOAL, ErrorCode.NO_MAP, ErrorCode.NO_LINK, ErrorCode.NO_PLAN,
                       ErrorCode.TAKEOFF_FAILED, ErrorCode.START_FAILED})


@dataclass
class GoalWatch:
    """What the demo sees of its CoverageSearch goal's feedback: the executive's states in
    order, the cells covered of those required, and when covering began and was complete."""

    states: list[str] = field(default_factory=list)
    covered: int = 0
    required: int = 0
    covering_since: float | None = None
    covered_at: float | None = None

    def on_feedback(self, msg) -> None:
        fb = msg.feedback
        if not self.states or self.states[-1] != fb.state:
            self.states.append(fb.state)
        self.covered, self.required = int(fb.cells_covered), int(fb.cells_covered + fb.cells_remaining)
        now = time.monotonic()
        if fb.state == ExecState.COVERING.value and self.covering_since is None:
            self.covering_since = now
        if self.covering_since is not None and self.covered_at is None and self.required and not fb.cells_remaining:
            self.covered_at = now

    def covering(self) -> bool:
        """Covering the field now (the required cells not all covered yet)."""
        return bool(self.states) and self.states[-1] == ExecState.COVERING.value and self.covered_at is None

    def flight_s(self) -> float:
        """From the accepted start to the last required cell covered (0: it never was)."""
        if self.covering_since is None or self.covered_at is None:
            return 0.0
        return self.covered_at - self.covering_since


@dataclass
class GoalRun:
    """One CoverageSearch goal sent by the operator, accepted, and its result on the way."""

    handle: object
    answer: object

    @classmethod
    def send(cls, operator: Operator, goal: CoverageSearch.Goal, watch: GoalWatch, timeout_s: float) -> GoalRun:
        if not operator.action.wait_for_server(timeout_sec=timeout_s):
            raise TimeoutError(f"no coverage_search action server within {timeout_s:.0f} s")
        sent = operator.action.send_goal_async(goal, feedback_callback=watch.on_feedback)
        _wait(sent.done, timeout_s, "coverage_search to take the goal")
        handle = sent.result()
        if not handle.accepted:
            raise RuntimeError("coverage_search rejected the goal (a mission is already active)")
        return cls(handle, handle.get_result_async())

    def done(self) -> bool:
        return self.answer.done()

    def result(self) -> CoverageSearch.Result:
        return self.answer.result().result

    def cancel_unless_done(self, timeout_s: float) -> None:
        """Cancel a goal still running (the executive holds, then lands) and wait for its end."""
        if self.answer.done():
            return
        self.handle.cancel_goal_async()
        deadline = time.monotonic() + timeout_s
        while not self.answer.done() and time.monotonic() < deadline and rclpy.ok():
            time.sleep(0.05)


def _wait(condition, timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out after {timeout_s:.0f} s waiting for {what}")
        time.sleep(0.02)


def _fix_errors(fixes, cast) -> dict[str, float]:
    """Median, p95 and max distance of each radar fix from the pose its scan was cast from."""
    where = {stamp: (x, y) for stamp, x, y in cast}
    errors = sorted(math.hypot(x - where[s][0], y - where[s][1]) for s, x, y in fixes if s in where)
    if not errors:
        return {}
    return {"fixes": len(errors), "median": errors[len(errors) // 2],
            "p95": errors[min(len(errors) - 1, int(0.95 * len(errors)))], "max": errors[-1]}


def _vehicle_enu(sim: SimVehicle | None, operator: Operator, sx: float,
                 sy: float) -> tuple[float, float] | None:
    """Where the vehicle is while armed, field ENU: the simulator's truth, or (an external
    autopilot) its own estimate as the bridge reports it."""
    if sim is not None:
        snap = sim.snapshot()
        n, e, _ = snap["pos_ned"]
        return (sx + e, sy + n) if snap["armed"] else None
    st = operator.state
    if st is None or not st.armed or not math.isfinite(st.position_enu.x):
        return None
    return st.position_enu.x, st.position_enu.y


def _check_vehicle_in_start_cell(operator: Operator, grid, start: Cell) -> None:
    """An external vehicle cannot be placed: it must stand in the start cell (PX4's home there).
    PX4's local position wanders until its estimator settles (tens of metres in the first
    30 s after boot): the vehicle has 90 s to show up in the start cell."""
    def cell_now() -> Cell | None:
        p = operator.state.position_enu if operator.state is not None else None
        if p is None or not math.isfinite(p.x):
            return None
        return (math.floor((p.x - grid.origin[0]) / grid.resolution),
                math.floor((p.y - grid.origin[1]) / grid.resolution))

    deadline = time.monotonic() + 90.0
    while cell_now() != tuple(start) and time.monotonic() < deadline:
        time.sleep(0.1)
    cell = cell_now()
    if cell is None:
        raise TimeoutError("no position from the autopilot within 90 s")
    if cell != tuple(start):
        p = operator.state.position_enu
        raise RefusedInputError(f"the autopilot's vehicle is at ({p.x:.2f}, {p.y:.2f}) m, in cell {cell}, not in the "
                                f"start cell {tuple(start)}: put PX4's home at the start cell's centre "
                                f"(scripts/px4_sitl.sh does for cell (0, 0)) or pass --start {cell[0]},{cell[1]}")


def run_mission(map_yaml: str, start: Cell, instruction: str, time_scale: float, speed: float,
                timeout_s: float, out_dir: Path | None, no_fly: frozenset[Cell] = frozenset(),
                quiet: bool = False, planner: str = "mission", model_dir: str = "",
                record: str = "mcap", unmapped: Sequence[Cell] = (),
                namespace: str = DEFAULT_NAMESPACE, search_nodes: int = DEMO_SEARCH_NODES,
                autopilot: str = "", link_mode: str = "offboard", view: str = "") -> MissionReport:
    """Fly the mission; ``autopilot`` (a MAVLink URL, e.g. udpin:0.0.0.0:14540) flies an
    external one (PX4 SITL or hardware, in real time: ``time_scale`` must be 1) whose home is
    the centre of the start cell, instead of starting the simulated vehicle. ``view`` "live":
    the live view (console page and Foxglove, skypilot_view) runs with the graph; "hold": and
    stays up after the mission until Ctrl-C."""
    grid = load_map(map_yaml)
    if not grid.in_bounds(start) or not grid.is_free(start):
        raise RefusedInputError(f"start cell {start} is not a free cell of {map_yaml}")
    world = with_obstacles(grid, unmapped)  # the truth map; the graph plans on ``grid``
    if not world.is_free(start):
        raise RefusedInputError(f"start cell {start} is one of the unmapped obstacles")
    # The field's geodetic origin is PX4 SITL's home; the vehicle stands in the start cell.
    field_frame = FieldFrame(geo_origin=PX4_SITL_HOME, resolution=grid.resolution, origin=grid.origin)
    sx, sy = grid.cell_center(start)
    home_lat, home_lon = field_frame.enu_to_geo(sx, sy)
    if autopilot and time_scale != 1.0:
        raise RefusedInputError(f"--time-scale {time_scale:g}: an external autopilot flies in real time (use 1)")
    # the simulated vehicle is set up as the product asks of PX4: the range finder as height
    # reference, and its estimator settled (the demo is about the mission, not PX4's boot)
    range_reference = {k: v for k, v in {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}.items() if k in DEFAULT_PARAMS}
    settled = {"estimator_startup_s": 0.0} if "estimator_startup_s" in {f.name for f in fields(SimConfig)} else {}
    sim = None if autopilot else SimVehicle(SimConfig(
        url="udpin:127.0.0.1:0", home=GeoPoint(home_lat, home_lon, PX4_SITL_HOME.alt_m),
        max_speed_m_s=speed, time_scale=time_scale, truth_map=world, truth_home_enu=(sx, sy),
        params=range_reference, **settled)).start()
    url = autopilot or sim.url_for_client
    rclpy.init()
    flat_no_fly = [v for c in sorted(no_fly) for v in c] or [-1, -1]
    nodes = [
        CoverageMapperNode(namespace=namespace, parameter_overrides=[Parameter("map_yaml", value=map_yaml)]),
        PlannerNode(namespace=namespace, parameter_overrides=[Parameter("replan_on_cell_change", value=True),
                                         Parameter("no_fly_cells", value=flat_no_fly),
                                         Parameter("planner", value=planner),
                                         Parameter("search_nodes", value=search_nodes),
                                         Parameter("model_dir", value=model_dir)]),
        RadarSimNode(namespace=namespace, parameter_overrides=[Parameter("map_yaml", value=map_yaml), Parameter("rate_hz", value=20.0),
                                          Parameter("unmapped_cells", value=[v for c in unmapped for v in c] or [-1, -1])]),
        RadarLocalizerNode(namespace=namespace, parameter_overrides=[Parameter("initial_x", value=sx), Parameter("initial_y", value=sy),
                                                Parameter("max_speed_m_s", value=speed * time_scale),
                                                Parameter("prior_topic", value="vehicle_pose")]),
        MavlinkBridgeNode(namespace=namespace, parameter_overrides=[
            Parameter("url", value=url), Parameter("link_mode", value=link_mode),
            Parameter("field_width", value=grid.width), Parameter("field_height", value=grid.height),
            Parameter("resolution", value=grid.resolution),
            Parameter("grid_origin_x", value=grid.origin[0]), Parameter("grid_origin_y", value=grid.origin[1]),
            Parameter("origin_lat", value=PX4_SITL_HOME.lat_deg), Parameter("origin_lon", value=PX4_SITL_HOME.lon_deg),
            # The bridge runs in wall time, the vehicle at time_scale: the same 'speed' in sim time.
            Parameter("max_speed_m_s", value=speed * time_scale)]),
    ]
    operator = Operator(namespace=namespace)
    viewer = DemoView(namespace) if view else None
    # Every mission records itself (record: mcap | sqlite3 | "" for none): out_dir/bag
    recorder = MissionRecorder(out_dir / "bag", nodes, record) if record and out_dir is not None else None
    recorded_mission = {"start": list(start), "instruction": instruction, "time_scale": time_scale,
                        "autopilot": autopilot, "link_mode": link_mode,
                        "speed_m_s": speed, "planner": planner, "model_dir": model_dir, "search_nodes": search_nodes,
                        "no_fly": [list(c) for c in sorted(no_fly)]}
    # PX4 answers with a home position only once its estimator has settled (30 s after boot)
    link_wait_s, command_wait_s = (180.0, 120.0) if autopilot else (20.0, 60.0)
    executive = CoverageExecutiveNode(namespace=namespace, parameter_overrides=[
        Parameter("link_wait_s", value=link_wait_s), Parameter("service_timeout_s", value=command_wait_s),
        Parameter("default_timeout_s", value=timeout_s),
        Parameter("default_instruction", value="")])  # a goal without one keeps the planner's
    executor = DrainingExecutor(num_threads=6)
    graph = [*nodes, executive, operator, *([recorder.node] if recorder else []), *([viewer.node] if viewer else [])]
    for node in graph:
        executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    localizer: RadarLocalizerNode = nodes[3]
    messages: list[str] = []
    worst_error = 0.0
    planner: PlannerNode = nodes[1]
    t0 = time.monotonic()
    flight_s, ended = 0.0, ""
    watch = GoalWatch()
    goal: GoalRun | None = None
    interrupted = False
    try:
        _wait(lambda: operator.state is not None and operator.state.connected, link_wait_s, "the autopilot link")
        if autopilot:
            _check_vehicle_in_start_cell(operator, grid, start)
        if instruction:  # said on the topic too, so the mission's bag carries it for `skypilot regress`
            _wait(lambda: operator.coverage is not None, 10.0, "the coverage map")
            operator.instruction_pub.publish(String(data=instruction))
            _wait(lambda: bool(operator.spec_json), 10.0, "the mission spec")
            # the executive sees it in force too, so the goal does not adopt it a second time (if
            # it does not within 10 s, the goal adopts it again: one more plan, nothing worse)
            with contextlib.suppress(TimeoutError):
                _wait(lambda: executive.instruction_in_force() == instruction.strip(), 10.0, "")
        # a model's first plan (llm: loaded, then generated on the planner's worker thread) can
        # take far longer than grounded's 8 ms on a loaded machine
        _wait(lambda: operator.plans > 0, 20.0 if planner.worker is None else 60.0, "a first plan")
        # the mission itself: one CoverageSearch goal, flown by the executive (take-off, the
        # planner's plans, landing); altitude 0 = the bridge's configured one
        goal = GoalRun.send(operator, CoverageSearch.Goal(
            instruction=instruction, altitude_m=0.0, on_cancel="land",
            timeout_s=max(1.0, t0 + timeout_s - time.monotonic())), watch, command_wait_s)
        bar = tqdm(total=100, desc="coverage", unit="%", disable=quiet, leave=False)
        deadline = t0 + timeout_s + 60.0 + command_wait_s  # the goal's own timeout, its landing, a margin
        while not goal.done():
            if time.monotonic() > deadline:
                raise TimeoutError(f"no result from coverage_search {timeout_s:.0f} s after the goal's timeout")
            bar.n = int(100 * watch.covered / max(1, watch.required))
            bar.refresh()
            # sampled while the mission covers, as before the executive flew it (not the landing)
            where = _vehicle_enu(sim, operator, sx, sy) if watch.covering() else None
            if localizer.prior is not None and where is not None:
                worst_error = max(worst_error, math.hypot(localizer.prior[0] - where[0], localizer.prior[1] - where[1]))
            time.sleep(0.05)
        bar.close()
        result = goal.result()
        code = ErrorCode(result.error_code)
        messages.append(f"coverage_search: {code.name}" + (f" {result.error_msg}" if result.error_msg else "")
                        + f" (states {' > '.join(watch.states)})")
        if code in NOT_FLOWN:
            raise RuntimeError(f"coverage_search {code.name}: {result.error_msg}")
        if code is not ErrorCode.NONE:
            ended = result.error_msg
            messages.append(f"flight ended: {ended}")
        flight_s = watch.flight_s()
        if autopilot:  # a real vehicle: the executive landed it; say whether it is disarmed
            messages.append("vehicle " + ("still ARMED after land" if operator.state is not None
                                          and operator.state.armed else "landed and disarmed"))
        mode = operator.state.flight_mode if operator.state else "?"
        if viewer is not None and view == "hold":
            viewer.hold_until_interrupt()
    except KeyboardInterrupt:
        interrupted = True
        raise
    finally:
        if goal is not None and not interrupted:
            # an error mid-flight: cancel (the executive holds, then lands). After Ctrl-C rclpy
            # shuts the context down (no cancel gets through): the bridge lands as it goes down
            goal.cancel_unless_done(timeout_s=30.0)
        # callbacks in flight (a scan being matched) finish before their nodes' handles go
        executor.shutdown(timeout_sec=5.0)
        spinner.join(timeout=5.0)
        operator.action.destroy()
        for node in graph:
            if viewer is None or node is not viewer.node:  # the view closes its own
                node.destroy_node()
        if viewer is not None:
            viewer.close()
        rclpy.try_shutdown()
        if sim is not None:
            sim.stop()
        if recorder is not None:
            recorder.close(grid, map_yaml, recorded_mission)
    mission_no_fly = planner.session.no_fly()  # configured and the instruction's, as the planner understood them
    trajectory = list(nodes[0].tracker.trajectory) if nodes[0].tracker else []
    metrics = evaluate_trajectory(grid, trajectory) if trajectory else None
    # the vehicle's true position in an obstacle cell of the truth map (an external autopilot:
    # the flown cells, from its own position estimate)
    collisions = sim.collisions if sim is not None else sum(1 for c in trajectory if not world.is_free(c))
    reach_cr = reachable_coverage_rate(world, trajectory, start, mission_no_fly) if trajectory else 0.0
    report = MissionReport(
        covered=reach_cr >= 1.0 - 1e-9,
        coverage_rate=metrics.coverage_rate if metrics else 0.0,
        duplicate_rate=metrics.duplicate_rate if metrics else 0.0,
        trajectory=trajectory, collisions=collisions, plans=operator.plans,
        elapsed_s=time.monotonic() - t0, max_localization_error_m=worst_error,
        vehicle_mode=mode, messages=messages,
        no_fly_entries=sum(1 for c in trajectory if c in mission_no_fly),
        unmapped=sorted(set(unmapped)), obstacle_replans=planner.obstacle_replans, reachable_coverage_rate=reach_cr,
        detections=[o.as_dict() for o in unmapped_outcomes(unmapped, nodes[0].detection_log, trajectory)],
        map_obstacle_entries=nodes[0].tracker.obstacle_entries if nodes[0].tracker else 0,
        fix_error_m=_fix_errors(localizer.fix_log, nodes[2].cast_poses),
        flight_s=flight_s, s_per_cell=flight_s / max(1, len(trajectory) - 1) if flight_s else 0.0,
        autopilot=autopilot, ended=ended)
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        title = f"CR {report.coverage_rate:.1%}  DR {report.duplicate_rate:.1%}  {len(trajectory) - 1} moves"
        if unmapped or nodes[0].detection_log:
            title = (f"CR of reachable cells {reach_cr:.1%}  DR {report.duplicate_rate:.1%}  "
                     f"{len(trajectory) - 1} moves  {collisions} collisions")
        # the true flown track: the vehicle poses radar_sim cast its scans from
        plot_mission(grid, trajectory, out_dir / "mission.png", no_fly=mission_no_fly, title=title,
                     track=[(x, y) for _stamp, x, y in nodes[2].cast_poses],
                     sweeps=focus_sweeps(grid, trajectory, planner.session.spec), unmapped=unmapped,
                     detected={tuple(e["cell"]) for e in nodes[0].detection_log})
        (out_dir / "mission.json").write_text(json.dumps({
            "map": map_yaml, "start": list(start), "instruction": instruction,
            "coverage_rate": report.coverage_rate, "duplicate_rate": report.duplicate_rate,
            "no_fly": [list(c) for c in sorted(mission_no_fly)],
            "entered_no_fly": sorted({c for c in trajectory if c in mission_no_fly}),
            "collisions": collisions, "plans": report.plans, "elapsed_s": report.elapsed_s,
            "autopilot": autopilot, "flight_s": report.flight_s, "s_per_cell": report.s_per_cell,
            "max_localization_error_m": worst_error, "fix_error_m": report.fix_error_m, "trajectory": [list(c) for c in trajectory],
            "valid": validate_plan(world, trajectory[0], trajectory[1:]) == [] if trajectory else False,
            "unmapped": [list(c) for c in report.unmapped], "detections": report.detections,
            "detection_log": nodes[0].detection_log, "obstacle_replans": report.obstacle_replans,
            "reachable_coverage_rate": reach_cr, "map_obstacle_entries": report.map_obstacle_entries,
        }, indent=2))
    return report


# what a fleet flight cannot take from this demo's options (a bad combination, refused in one line)
_SINGLE_DRONE_ONLY = {"autopilot": "", "unmapped": "", "link_mode": "offboard", "start": "0,0"}
# what the fleet demo sets itself (said, then not used)
_FLEET_IGNORES = {"time_scale": None, "speed": 2.0, "planner": "mission", "model_dir": "", "timeout": None,
                  "record": "mcap", "search_nodes": DEMO_SEARCH_NODES, "view": False, "view_hold": False,
                  "namespace": DEFAULT_NAMESPACE}


def _fleet(parser: argparse.ArgumentParser, args: argparse.Namespace) -> int:
    """``--drones N`` with N > 1: the fleet demo flies it (skypilot_fleet, an optional package)."""
    if args.drones < 1:
        parser.error(f"--drones must be 1 (this demo) or 2-4 (the fleet demo), got {args.drones}")
    refused = [f"--{k.replace('_', '-')}" for k, v in _SINGLE_DRONE_ONLY.items() if getattr(args, k) != v]
    if refused:
        parser.error(f"--drones {args.drones} flies simulated vehicles from the south row; "
                     f"{', '.join(refused)}: for one drone only")
    ignored = [f"--{k.replace('_', '-')}" for k, v in _FLEET_IGNORES.items() if getattr(args, k) != v]
    if ignored:
        print(f"mission_demo --drones {args.drones}: {', '.join(ignored)} not used by the fleet demo", flush=True)
    try:
        from skypilot_fleet import fleet_demo
    except ImportError:
        parser.error("--drones N > 1 needs the skypilot_fleet package (make setup builds it)")
    # free ports: the fleet's simulated vehicles never meet a PX4 SITL on 14540
    return fleet_demo.main(["--drones", str(args.drones), "--map", args.map, "--out", args.out,
                            "--instruction", args.instruction, "--port-base", "0"])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", required=True, help="map_server YAML of the field")
    parser.add_argument("--start", default="0,0", help="start cell X,Y")
    parser.add_argument("--instruction", default="", help="operator instruction")
    parser.add_argument("--time-scale", type=float, default=None,
                        help="sim physics speed-up (default 2; 1 with --autopilot)")
    parser.add_argument("--speed", type=float, default=2.0, help="vehicle speed limit, m/s")
    parser.add_argument("--timeout", type=float, default=None,
                        help="give up after N s (default 240; 900 with --autopilot)")
    parser.add_argument("--link-mode", choices=("offboard", "mission"), default="offboard",
                        help="how the bridge flies plans: OFFBOARD setpoints, or PX4 missions (AUTO.MISSION)")
    parser.add_argument("--autopilot", default="",
                        help="fly an external autopilot at this MAVLink URL (PX4 SITL or hardware, home at "
                             "the start cell's centre: udpin:0.0.0.0:14540) instead of the simulated vehicle")
    parser.add_argument("--out", default="out/demo", help="folder for mission.png and mission.json")
    parser.add_argument("--planner", default="mission", help="planner backend (e.g. mission, llm)")
    parser.add_argument("--model-dir", default="", help="planner llm: the model directory")
    parser.add_argument("--unmapped", default="", help="obstacle cells the prior map lacks, 'X,Y;X,Y'")
    parser.add_argument("--record", choices=("mcap", "sqlite3", "none"), default="mcap",
                        help="record the mission to OUT/bag (rosbag2; replay with `skypilot regress`)")
    parser.add_argument("--search-nodes", type=int, default=DEMO_SEARCH_NODES,
                        help=f"planner search effort per plan, fixed so the bag replays to the same plans "
                             f"(default {DEMO_SEARCH_NODES:,}; 0 = time budgets)")
    parser.add_argument("--view", action="store_true",
                        help="run the live view: the console page and Foxglove (URLs printed; docs/live_view.md)")
    parser.add_argument("--view-hold", action="store_true",
                        help="with --view: keep the graph and the console up after the mission until Ctrl-C")
    parser.add_argument("--namespace", default=DEFAULT_NAMESPACE,
                        help="the graph's ROS namespace (topics /NAMESPACE/...; default skypilot)")
    parser.add_argument("--drones", type=int, default=1,
                        help="fleet size: 1 (default) is this single-drone demo; 2-4 fly the fleet demo "
                             "(skypilot_fleet.fleet_demo: one FleetCoverageSearch goal, drones /uav1../uavN on "
                             "simulated vehicles, start cells on the map's south row; docs/fleet.md)")
    args = parser.parse_args(rclpy.utilities.remove_ros_args(argv if argv is not None else sys.argv)[1:])
    if args.drones != 1:
        return _fleet(parser, args)
    try:
        start = tuple(int(v) for v in args.start.split(","))
        assert len(start) == 2
    except (ValueError, AssertionError):
        parser.error(f"--start must be X,Y integers, got {args.start!r}")
    try:
        unmapped = parse_cells(args.unmapped)
    except SkypilotError as exc:
        parser.error(f"--unmapped: {exc}")
    if args.search_nodes < 0:
        parser.error(f"--search-nodes must be 0 (time budgets) or a positive number of nodes, got {args.search_nodes}")
    if args.autopilot and args.time_scale not in (None, 1.0):
        parser.error(f"--time-scale {args.time_scale:g} with --autopilot: a real autopilot flies in real time")
    time_scale = args.time_scale if args.time_scale is not None else (1.0 if args.autopilot else 2.0)
    timeout_s = args.timeout if args.timeout is not None else (900.0 if args.autopilot else 240.0)
    try:  # a domain of its own: two demos on one host never meet (skypilot.domain)
        print(isolate().describe("mission_demo"), flush=True)
        out = run_dir.claim(Path(args.out))  # a second demo running now writes beside this one
    except SkypilotError as exc:
        parser.error(str(exc))
    if out != Path(args.out):
        print(f"{args.out} is in use by another running demo: writing to {out}", flush=True)
        args.out = str(out)
    grid = load_map(args.map)
    vehicle = (f"the autopilot at {args.autopilot}, {args.speed} m/s" if args.autopilot
               else f"the simulated vehicle at {args.speed} m/s x{time_scale} sim time")
    print(f"mission on {args.map} (planner {args.planner}): {grid.width} x {grid.height} cells of {grid.resolution} m, "
          f"start {start}, {vehicle}")
    try:
        report = run_mission(args.map, start, args.instruction, time_scale, args.speed,
                             timeout_s, Path(args.out), planner=args.planner, model_dir=args.model_dir,
                             record="" if args.record == "none" else args.record, unmapped=unmapped,
                             namespace=args.namespace, search_nodes=args.search_nodes,
                             autopilot=args.autopilot, link_mode=args.link_mode,
                             view="hold" if args.view_hold else ("live" if args.view else ""))
    except (SkypilotError, TimeoutError, RuntimeError) as exc:  # one line, not a traceback
        print(f"mission_demo: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # the graph is down (run_mission's finally: the bridge lands it)
        print("mission_demo: interrupted (Ctrl-C); an armed vehicle was told to land", file=sys.stderr)
        return 130
    for line in report.messages:
        print(" ", line)
    if report.trajectory:
        print(render_plan(grid, report.trajectory[0], report.trajectory[1:]))
    print(f"flown {len(report.trajectory) - 1} moves in {report.elapsed_s:.1f} s wall: "
          f"CR {report.coverage_rate:.2%}, DR {report.duplicate_rate:.2%}, collisions {report.collisions}, "
          f"no-fly entries {report.no_fly_entries}, "
          f"{report.plans} plans, worst localization error {report.max_localization_error_m:.2f} m"
          + (f" (radar fixes vs their scans' poses: median {report.fix_error_m['median']:.3f} m, "
             f"max {report.fix_error_m['max']:.2f} m)" if report.fix_error_m else "") + ", "
          f"vehicle {report.vehicle_mode}")
    if report.s_per_cell:
        print(f"  pace: {report.s_per_cell:.2f} s a move ({report.flight_s:.1f} s from the start to the last cell"
              f"{', sim time x' + format(time_scale, 'g') if not args.autopilot else ''})")
    for d in report.detections:
        when = (f"detected {d['distance_m']:.1f} m away, " + ("before" if d["detected_before_adjacent"] else "AFTER")
                + " the vehicle was next to it") if d["detected"] else "NOT DETECTED"
        print(f"  unmapped obstacle {tuple(d['cell'])}: {when}")
    if unmapped:
        print(f"  {report.obstacle_replans} replans for obstacles on the plan; CR of reachable free cells "
              f"{report.reachable_coverage_rate:.2%}")
    print(f"wrote {args.out}/mission.png and {args.out}/mission.json"
          + (f"; the mission's bag: {args.out}/bag (skypilot regress {args.out}/bag --out out/regress)"
             if args.record != "none" else ""))
    ok = report.covered and report.collisions == 0 and report.no_fly_entries == 0
    print("MISSION COMPLETE" if ok else "MISSION INCOMPLETE" + (f": {report.ended}" if report.ended else ""))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
