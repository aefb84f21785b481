"""CoverageSearch over real DDS: coverage_executive drives the simulated mission of
test_mission_e2e (6 x 5 field, PX4-like vehicle on a UDP MAVLink link) through the action."""

from __future__ import annotations

import ctypes
import math
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np
import pytest
from skypilot.coverage import validate_plan
from skypilot.executive_goal import ErrorCode
from skypilot.grid import GridMap, save_map

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
from action_msgs.msg import GoalStatus  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402
from rclpy.executors import MultiThreadedExecutor  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from skypilot.mavlink.frames import FieldFrame, GeoPoint  # noqa: E402
from skypilot.sim.vehicle import PX4_SITL_HOME, SimConfig, SimVehicle  # noqa: E402
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode  # noqa: E402
from skypilot_bringup import coverage_client  # noqa: E402
from skypilot_bringup.coverage_executive import CoverageExecutiveNode  # noqa: E402
from skypilot_common.qos import LATCHED, RELIABLE  # noqa: E402
from skypilot_localization.radar_localizer_node import RadarLocalizerNode  # noqa: E402
from skypilot_localization.radar_sim_node import RadarSimNode  # noqa: E402
from skypilot_msgs.action import CoverageSearch  # noqa: E402
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState  # noqa: E402
from skypilot_planner.coverage_mapper_node import CoverageMapperNode  # noqa: E402
from skypilot_planner.planner_node import PlannerNode  # noqa: E402
from test_mavlink_support import BOOTED, RANGE_HEIGHT  # noqa: E402

pytestmark = pytest.mark.ros
SPEED, TIME_SCALE = 2.0, 2.0
MISSION_LIMIT_S = 300.0  # a whole mission's goal timeout: bounds a failing run only (30-40 s on a quiet box)


def wait(condition: Callable[[], bool], timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.02)
    return condition()


@dataclass
class Client:
    """The operator: an action client plus what it sees of the vehicle."""

    node: object
    action: ActionClient
    states: list = field(default_factory=list)
    plans: list = field(default_factory=list)
    settled: bool = False

    def send(self, feedback: list | None = None, **goal):
        if not self.settled:  # a goal sent the moment the server is discovered can go unanswered
            assert self.action.wait_for_server(timeout_sec=10.0), "no coverage_search action server"
            time.sleep(1.0)
            self.settled = True
        future = self.action.send_goal_async(
            CoverageSearch.Goal(**goal),
            feedback_callback=(lambda m: feedback.append(m.feedback)) if feedback is not None else None)
        assert wait(future.done, 10.0), "the goal was neither accepted nor rejected"
        return future.result()

    @staticmethod
    def result(handle, timeout_s: float):
        future = handle.get_result_async()
        assert wait(future.done, timeout_s), f"no result within {timeout_s} s"
        return future.result()


class Graph:
    """Nodes (own context) spun by a MultiThreadedExecutor on a background thread."""

    def __init__(self) -> None:
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.executor = MultiThreadedExecutor(num_threads=6, context=self.context)
        self.nodes: list = []
        self.actions: list = []
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._spin, daemon=True)

    def _spin(self) -> None:
        # our own loop, so close() can stop it before anything is destroyed (an executor shut
        # down under a spinning thread races its wait set against the destroyed handles)
        while not self.stop.is_set():
            self.executor.spin_once(timeout_sec=0.05)

    def add(self, node):
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def client(self) -> Client:
        node = self.add(rclpy.create_node("operator", namespace="skypilot", context=self.context))
        client = Client(node, ActionClient(node, CoverageSearch, "coverage_search"))
        self.actions.append(client.action)
        node.create_subscription(VehicleState, "vehicle_state", client.states.append, RELIABLE)
        node.create_subscription(PathPlan, "path_plan", client.plans.append, LATCHED)
        return client

    def start(self) -> Graph:
        self.thread.start()
        return self

    def close(self) -> None:
        self.stop.set()
        if self.thread.is_alive():
            self.thread.join(timeout=5.0)
        self.executor.shutdown(timeout_sec=5.0)
        for action in self.actions:  # rclpy's destroy_node leaves action clients alive
            action.destroy()
        for node in self.nodes:
            node.destroy_node()
        rclpy.try_shutdown(context=self.context)
        # the DDS participant now: a context left to the garbage collector kept the nodes of
        # earlier tests in the graph, and the CLI's goal could go to their dead server
        self.context.destroy()


def field_map(path) -> GridMap:
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True  # the bar of test_mission_e2e: structure for the radar to fix on
    obstacles[0, 4] = obstacles[4, 0] = True
    grid = GridMap(obstacles=obstacles, resolution=2.0)
    save_map(grid, path)
    return grid


@pytest.fixture
def mission_graph(tmp_path, request) -> Iterator[tuple[Graph, Client, SimVehicle, GridMap]]:
    """The graph mission_demo builds (mapper, planner, radar_sim, localizer, bridge, the sim
    vehicle), plus coverage_executive and an operator. An indirect parameter may add PX4
    parameters for the vehicle ("px4") and executive parameters ("executive")."""
    extra = getattr(request, "param", {})
    map_yaml = str(tmp_path / "field.yaml")
    grid = field_map(map_yaml)
    frame = FieldFrame(geo_origin=PX4_SITL_HOME, resolution=grid.resolution, origin=grid.origin)
    sx, sy = grid.cell_center((0, 0))
    lat, lon = frame.enu_to_geo(sx, sy)
    # set up as the bridge asks of PX4: estimator settled, the range finder as height reference
    sim = SimVehicle(SimConfig(url="udpin:127.0.0.1:0", home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m),
                               max_speed_m_s=SPEED, time_scale=TIME_SCALE, truth_map=grid,
                               truth_home_enu=(sx, sy), **BOOTED,
                               params={**RANGE_HEIGHT, **extra.get("px4", {})})).start()
    g = Graph()
    ctx = {"context": g.context}
    try:
        g.add(CoverageMapperNode(**ctx, parameter_overrides=[Parameter("map_yaml", value=map_yaml)]))
        g.add(PlannerNode(**ctx, parameter_overrides=[Parameter("replan_on_cell_change", value=True)]))
        g.add(RadarSimNode(**ctx, parameter_overrides=[Parameter("map_yaml", value=map_yaml),
                                                        Parameter("rate_hz", value=20.0)]))
        g.add(RadarLocalizerNode(**ctx, parameter_overrides=[
            Parameter("initial_x", value=sx), Parameter("initial_y", value=sy),
            Parameter("max_speed_m_s", value=SPEED * TIME_SCALE), Parameter("prior_topic", value="vehicle_pose")]))
        g.add(MavlinkBridgeNode(**ctx, parameter_overrides=[
            Parameter("url", value=sim.url_for_client), Parameter("link_mode", value="offboard"),
            Parameter("field_width", value=grid.width), Parameter("field_height", value=grid.height),
            Parameter("resolution", value=grid.resolution),
            Parameter("origin_lat", value=PX4_SITL_HOME.lat_deg), Parameter("origin_lon", value=PX4_SITL_HOME.lon_deg),
            Parameter("max_speed_m_s", value=SPEED * TIME_SCALE)]))
        g.add(CoverageExecutiveNode(**ctx, parameter_overrides=[Parameter("land_wait_s", value=20.0),
                                                                 Parameter("map_wait_s", value=40.0),
                                                                 Parameter("link_wait_s", value=30.0),
                                                                 *(Parameter(k, value=v) for k, v in
                                                                   extra.get("executive", {}).items())]))
        client = g.client()
        g.start()
        yield g, client, sim, grid
    finally:
        g.close()
        sim.stop()


# The stall (2 s, as measured on this machine: 1.9-2.6 s) is longer than state_timeout_s (1.2 s
# here) and leaves a natural stall of up to 1 s before the bridge's MAVLink link_timeout_s (3 s:
# the simulated PX4 stalls too, so nothing is queued for the link to read after it). PX4's offboard-loss failsafe
# (COM_OF_LOSS_T, 1 s by default) would end the flight on it, rightly: the setpoint stream does
# stop; allowed 5 s here, so that what is tested is the executive.
# One whole mission serves both: the goal's result, feedback and landing are asserted on a run
# that went through the stall (it was two 35 s flights of the same mission, one with the stall
# asserting only the result's codes and coverage: F1, session 21, the suite's time).
@pytest.mark.parametrize("mission_graph", [{"px4": {"COM_OF_LOSS_T": 5.0}, "executive": {"state_timeout_s": 1.2}}],
                         indirect=True)
def test_a_goal_runs_to_completion_through_a_stall_of_the_whole_process_with_feedback_and_lands(mission_graph):
    g, client, sim, grid = mission_graph
    feedback: list = []
    # altitude_m left at its default 0: the bridge's configured altitude (issue 23 item 15)
    # the goal's time limit only bounds a failing run: a 30 s mission that ran out of 90 s at a
    # load of 25-33 failed on coverage, which is what the test checks, not its speed
    handle = client.send(feedback, instruction="cover everything, never enter (5, 4)", timeout_s=MISSION_LIMIT_S)
    assert handle.accepted
    assert wait(lambda: any(f.state == "COVERING" and f.cells_covered >= 3 for f in feedback), 60.0), \
        "the vehicle never covered 3 cells"
    hold_the_gil(2.0)  # the graph, the simulated PX4 and this thread: all stopped
    answer = client.result(handle, MISSION_LIMIT_S + 30.0)
    r = answer.result
    assert answer.status == GoalStatus.STATUS_SUCCEEDED, (r.error_code, r.error_msg)
    assert r.error_code == CoverageSearch.Result.NONE and r.error_msg == ""
    assert r.coverage_rate == pytest.approx(1.0) and r.cells_required == r.cells_covered == 24  # 25 free - no-fly
    path = [(c.x, c.y) for c in r.flown_path]
    assert (5, 4) not in path and len(set(path)) == 24
    assert validate_plan(grid, path[0], path[1:], no_fly=[(5, 4)]) == []
    assert r.collisions_known and r.collision_free and sim.collisions == 0
    # feedback: covering, CR never goes down, the planner's plan ids, the vehicle's mode
    covering = [f for f in feedback if f.state == "COVERING"]
    assert len(covering) >= 10, [f.state for f in feedback]
    crs = [f.coverage_rate for f in covering]
    assert crs == sorted(crs) and crs[0] < 0.5
    assert all(f.cells_covered + f.cells_remaining == 24 for f in covering)
    # the instruction as the planner read it, said back in one line (issue 22)
    assert covering[-1].understood == "cover the whole field (30 cells); avoid cell (5, 4) (1 cell)"
    # flown in OFFBOARD; the last feedback may already show the hold the bridge enters when its
    # plan is complete, before the mapper's map with the last cell arrives (a clean clone saw it)
    assert covering[-1].plan_id >= 1 and any(f.vehicle_mode == "OFFBOARD" for f in covering)
    assert covering[-1].vehicle_mode in ("OFFBOARD", "AUTO.LOITER")
    assert [f.state for f in feedback][-1] == "DONE"
    # landed: the executive waits for the disarm before it answers
    assert r.vehicle_mode == "AUTO.LAND" and not sim.snapshot()["armed"] and sim.snapshot()["landed"]


def test_cancel_mid_flight_holds_the_vehicle_and_planner_options_reach_the_planner(mission_graph):
    g, client, sim, grid = mission_graph
    feedback: list = []
    handle = client.send(feedback, instruction="cover everything", altitude_m=0.8, on_cancel="hold",
                         timeout_s=90.0, planner="lawnmower", horizon=6)
    assert handle.accepted
    assert wait(lambda: any(f.state == "COVERING" and f.cells_covered >= 5 for f in feedback), 60.0), \
        "the vehicle never covered 5 cells"
    second = client.send(instruction="cover everything")  # one mission at a time: rejected, not preempting
    assert not second.accepted
    cancel = handle.cancel_goal_async()
    assert wait(cancel.done, 10.0) and len(cancel.result().goals_canceling) == 1
    answer = client.result(handle, 30.0)
    r = answer.result
    assert answer.status == GoalStatus.STATUS_CANCELED, (r.error_code, r.error_msg)
    assert r.error_code == CoverageSearch.Result.CANCELED and r.error_msg == "canceled: held"
    assert 0.0 < r.coverage_rate < 1.0 and r.cells_covered >= 5
    # the vehicle holds: the bridge says so, PX4 loiters, armed in the air, and it stays put
    assert wait(lambda: client.states[-1].holding and client.states[-1].flight_mode == "AUTO.LOITER", 15.0), \
        (client.states[-1].holding, client.states[-1].flight_mode)
    def braked() -> bool:  # no motion over 0.2 s (was a fixed 0.5 s for the braking)
        start = sim.snapshot()["pos_ned"]
        time.sleep(0.2)
        return math.dist(start[:2], sim.snapshot()["pos_ned"][:2]) < 0.02

    assert wait(braked, 15.0), "the vehicle never stopped after the cancel"
    before = sim.snapshot()
    time.sleep(1.0)
    after = sim.snapshot()
    assert before["armed"] and after["armed"] and not after["landed"]
    assert math.dist(before["pos_ned"][:2], after["pos_ned"][:2]) < 0.3
    assert "CANCELING" in [f.state for f in feedback]
    # the goal's planner options were set on the planner node: its plans came from them
    backends = [p.backend for p in client.plans]
    assert "lawnmower" in backends, backends
    since = client.plans[backends.index("lawnmower"):]  # every plan once the options were set
    assert len(since) >= 2 and all(p.backend == "lawnmower" and 1 <= len(p.cells) <= 6 for p in since), \
        [(p.plan_id, p.backend, len(p.cells)) for p in client.plans]
    # the executive is free again; an option the planner refuses is an INVALID_GOAL with its reason
    answer = client.result(client.send(instruction="cover everything", planner="nonsense"), 20.0)
    assert answer.result.error_code == CoverageSearch.Result.INVALID_GOAL
    assert "the planner refused {'planner': 'nonsense'}: planner must be" in answer.result.error_msg


def test_no_map_no_link_and_a_bad_goal_fail_with_their_codes(capsys):
    g = Graph()
    try:
        g.add(CoverageExecutiveNode(context=g.context, parameter_overrides=[
            Parameter("map_wait_s", value=1.0), Parameter("link_wait_s", value=1.0)]))
        client = g.client()
        g.start()
        # no coverage map at all
        answer = client.result(client.send(instruction="cover everything"), 10.0)
        assert answer.status == GoalStatus.STATUS_ABORTED
        assert answer.result.error_code == CoverageSearch.Result.NO_MAP
        assert "no coverage_map with the vehicle's cell within 1 s" in answer.result.error_msg
        # the graphs of this file's earlier tests are gone, not merely shut down (a dead server
        # of theirs once took the CLI's goal)
        names = client.node.get_node_names_and_namespaces()
        assert names.count(("coverage_executive", "/skypilot")) == 1, names
        # the same through the command-line client, in a process of its own as an operator runs
        # it: one line, exit 1. A fresh process discovers the server: allow a loaded machine
        # more than the default 10 s
        cli = subprocess.run([sys.executable, "-m", "skypilot_bringup.coverage_client", "cover everything",
                              "--server-wait", "30"], capture_output=True, text=True, timeout=90)
        assert cli.returncode == 1, (cli.stdout, cli.stderr)
        assert "NO_MAP: no coverage_map with the vehicle's cell" in cli.stdout, (cli.stdout, cli.stderr)
        # a bad argument exits 2 before anything reaches the graph
        assert coverage_client.main(["coverage_search", "x", "--horizon", "-5"]) == 2
        assert capsys.readouterr().err == ("coverage_search: error: horizon must be -1 (keep), 0 (whole coverage) "
                                           "or a cell count, got -5\n")
        # a map with the vehicle's cell, but no bridge
        pub = client.node.create_publisher(CoverageMap, "coverage_map", LATCHED)
        pub.publish(CoverageMap(width=2, height=1, resolution=2.0, obstacles=[False, False], visit_counts=[1, 0],
                                has_current_cell=True))
        answer = client.result(client.send(instruction="cover everything"), 10.0)
        assert answer.result.error_code == CoverageSearch.Result.NO_LINK
        assert answer.result.error_msg == "no vehicle_state from mavlink_bridge within 1 s"
        # a goal field out of range: refused before anything is asked of the graph
        answer = client.result(client.send(instruction="x", on_cancel="explode"), 10.0)
        assert answer.status == GoalStatus.STATUS_ABORTED
        assert answer.result.error_code == CoverageSearch.Result.INVALID_GOAL
        assert "on_cancel must be 'land', 'rtl' or 'hold'" in answer.result.error_msg
    finally:
        g.close()


def test_the_core_error_codes_are_the_actions_constants():
    constants = {n: getattr(CoverageSearch.Result, n) for n in dir(CoverageSearch.Result)
                 if n.isupper() and isinstance(getattr(CoverageSearch.Result, n), int)}
    assert constants == {c.name: c.value for c in ErrorCode}


def test_the_docs_parameter_table_is_the_nodes(repo):
    from skypilot_common.parameters import render_docs

    text = (repo / "docs" / "mission_executive.md").read_text()
    assert "<!-- parameters: skypilot_bringup.coverage_executive:PARAMETERS -->" in text
    assert render_docs(text) == text, "stale: python -m skypilot_common.parameters docs/mission_executive.md"


def test_under_another_namespace_every_name_follows():
    g = Graph()
    try:
        node = g.add(CoverageExecutiveNode(context=g.context, namespace="uav2"))
        want_served = {"/uav2/coverage_search/_action/send_goal", "/uav2/coverage_search/_action/cancel_goal"}
        want_called = {"/uav2/mavlink_bridge/takeoff", "/uav2/mavlink_bridge/hold", "/uav2/plan",
                       "/uav2/planner/set_parameters_atomically"}

        def names(get):
            return {n for n, _ in get("coverage_executive", "/uav2")}

        assert wait(lambda: want_served <= names(node.get_service_names_and_types_by_node)
                    and want_called <= names(node.get_client_names_and_types_by_node), 15.0), \
            (names(node.get_service_names_and_types_by_node), names(node.get_client_names_and_types_by_node))
    finally:
        g.close()


def hold_the_gil(seconds: float) -> None:
    """Stall every Python thread of this process, as a loaded machine does (issue 21's notes:
    0.5-2 s at a time): ``usleep`` called through ``PyDLL`` keeps the GIL while it sleeps."""
    ctypes.PyDLL(None).usleep(int(seconds * 1e6))


def test_a_stall_of_the_whole_process_is_not_a_silent_bridge_but_a_bridge_that_stops_is():
    # the bridge's stand-in publishes vehicle_state at 10 Hz on the executive's executor, as in
    # mission_demo's one-process graph; a poller reads the executive's snapshot every 0.05 s,
    # as MissionRun's wait does
    g = Graph()
    try:
        node = g.add(CoverageExecutiveNode(context=g.context))  # state_timeout_s 2.0
        bridge = g.add(rclpy.create_node("mavlink_bridge", namespace="skypilot", context=g.context))
        pub = bridge.create_publisher(VehicleState, "vehicle_state", RELIABLE)
        sent: list[float] = []
        silent, sending = threading.Event(), threading.Lock()

        def publish() -> None:
            with sending:
                if silent.is_set():
                    return
                pub.publish(VehicleState(connected=True, flight_mode="OFFBOARD", armed=True, bridge_state="flying"))
                sent.append(time.monotonic())

        bridge.create_timer(0.1, publish)
        g.start()
        assert wait(lambda: (v := node.vehicle()) is not None and v.fresh, 10.0), "no vehicle_state arrived"
        polls: list[tuple[float, bool]] = []
        stop = threading.Event()

        def poll() -> None:
            while not stop.is_set():
                v = node.vehicle()
                polls.append((time.monotonic(), bool(v and v.fresh)))
                time.sleep(0.05)

        poller = threading.Thread(target=poll, daemon=True)
        poller.start()
        time.sleep(0.3)
        stalled = time.monotonic()
        hold_the_gil(3.0)  # longer than state_timeout_s: nothing is published or delivered meanwhile
        resumed = time.monotonic()
        assert wait(lambda: sum(t > resumed for t in sent) >= 5 and polls[-1][0] > resumed + 0.5, 10.0)
        assert resumed - stalled >= 3.0
        stale = [round(t - resumed, 3) for t, fresh in polls if not fresh]
        assert stale == [], f"judged stale after the process's own stall, at +{stale} s after it"
        # a bridge that really stops publishing is still judged silent: not before state_timeout_s,
        # and within it plus the bounded grace (skypilot.silence.GRACE_S) and this machine's slack
        # (a flag, not timer.cancel(): a timer cancelled from this thread while the executor's
        # thread takes it ends that thread's spin, "failed to call timer: timer is canceled")
        with sending:
            silent.set()
        last = sent[-1]
        assert wait(lambda: any(not fresh for t, fresh in polls if t > last), 2.0 + 3.0 + 10.0), \
            "a silent bridge was never judged stale"
        first_stale = next(t for t, fresh in polls if t > last and not fresh)
        assert first_stale - last >= 2.0, first_stale - last
        stop.set()
        poller.join(timeout=5.0)
    finally:
        g.close()
