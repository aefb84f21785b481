"""Two drones in one process: /uav1 and /uav2, each a whole graph (simulated vehicle on its own
UDP port, mavlink_bridge, coverage_mapper, planner) over real Fast DDS, never mixing.

The radar localizer and radar_sim are left out (two more ray-casting nodes per drone on shared
cores): a per-namespace relay turns each bridge's vehicle_pose into that drone's pose, the one
input the localizer would provide.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter
from skypilot.errors import RefusedInputError
from skypilot.grid import load_map
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from skypilot_planner.conversions import cell_of_pose
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from std_msgs.msg import String

from spinning import Spinner
from test_mavlink_support import ready_sim

pytestmark = pytest.mark.ros

rclpy = pytest.importorskip("rclpy")

# Each drone's vehicle stands in its own cell (NED metres; cells are 2 m): uav1 at cell (0, 0),
# uav2 at cell (7, 8) (x = east, y = north): free cells of the sample field.
STANDS = {"uav1": ((1.0, 1.0), (0, 0)), "uav2": ((17.0, 15.0), (7, 8))}
NO_FLY = "cover the whole field, never enter the no-fly zone at (5, 1)"
PLAIN = "cover the whole field"


class RecordingBridge(MavlinkBridgeNode):
    """The bridge, noting every plan that reaches its path_plan subscription."""

    def __init__(self, **kwargs) -> None:
        self.received: list[tuple[int, str, tuple[int, int]]] = []
        super().__init__(**kwargs)

    def on_plan(self, msg: PathPlan) -> None:
        first = (msg.cells[0].x, msg.cells[0].y) if msg.cells else (-1, -1)
        self.received.append((msg.plan_id, msg.instruction, first))
        super().on_plan(msg)


class Drone:
    """One drone's graph under /NAME, plus what a probe outside every namespace sees of it."""

    def __init__(self, name: str, context, map_yaml: str, probe) -> None:
        self.name = name
        self.sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
        (north, east), self.cell = STANDS[name]
        self.sim.pos = [north, east, 0.0]
        ns = {"namespace": name, "context": context}
        self.bridge = RecordingBridge(**ns, parameter_overrides=[
            Parameter("url", value=self.sim.url_for_client), Parameter("param_check", value="off")])
        self.mapper = CoverageMapperNode(**ns, parameter_overrides=[
            Parameter("map_yaml", value=map_yaml), Parameter("vehicle_pose_topic", value="vehicle_pose"),
            Parameter("scan_topic", value="")])
        self.planner = PlannerNode(**ns, parameter_overrides=[Parameter("replan_on_cell_change", value=False),
                                                              Parameter("operator_nodes", value=["/fleet_probe"])])
        self.nodes = [self.bridge, self.mapper, self.planner]
        self.plans: list[PathPlan] = []
        self.maps: list[CoverageMap] = []
        self.states: list[VehicleState] = []
        self.specs: list[str] = []
        self.poses: list[PoseStamped] = []
        probe.create_subscription(PathPlan, f"/{name}/path_plan", self.plans.append, LATCHED)
        probe.create_subscription(CoverageMap, f"/{name}/coverage_map", self.maps.append, LATCHED)
        probe.create_subscription(VehicleState, f"/{name}/vehicle_state", self.states.append, RELIABLE)
        probe.create_subscription(String, f"/{name}/mission_spec", lambda m: self.specs.append(m.data), LATCHED)
        self.instruction_pub = probe.create_publisher(String, f"/{name}/instruction", RELIABLE)
        # the localizer's stand-in: this drone's autopilot pose as this drone's fix
        pose_pub = probe.create_publisher(PoseWithCovarianceStamped, f"/{name}/pose", RELIABLE)

        def relay(msg: PoseStamped) -> None:
            self.poses.append(msg)
            out = PoseWithCovarianceStamped()
            out.header, out.pose.pose = msg.header, msg.pose
            pose_pub.publish(out)
        probe.create_subscription(PoseStamped, f"/{name}/vehicle_pose", relay, SENSOR)

    def visited(self) -> set[tuple[int, int]]:
        """Cells the drone's own latest coverage map counts as visited."""
        if not self.maps:
            return set()
        m = self.maps[-1]
        return {(i % m.width, i // m.width) for i, v in enumerate(m.visit_counts) if v}


def _wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.02)
    return condition()


def _next_to(a: tuple[int, int], b: tuple[int, int]) -> bool:
    return abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1


@pytest.fixture
def two_drones(sample_map):
    context = rclpy.Context()
    rclpy.init(context=context)
    probe = rclpy.create_node("fleet_probe", context=context)
    drones = {name: Drone(name, context, str(sample_map), probe) for name in STANDS}
    diagnostics: list[DiagnosticArray] = []
    probe.create_subscription(DiagnosticArray, "/diagnostics", diagnostics.append, 10)
    executor = MultiThreadedExecutor(num_threads=4, context=context)
    for node in [probe, *(n for d in drones.values() for n in d.nodes)]:
        executor.add_node(node)
    spinner = Spinner(executor).start()
    try:
        yield drones, diagnostics
        spinner.assert_alive()  # nothing the test did ended the graph's executor
    finally:
        spinner.stop()
        executor.shutdown(timeout_sec=2.0)
        for node in [probe, *(n for d in drones.values() for n in d.nodes)]:
            node.destroy_node()
        rclpy.shutdown(context=context)
        context.destroy()
        for d in drones.values():
            d.sim.stop()


def test_two_namespaced_graphs_never_mix_plans_maps_or_vehicles(two_drones, sample_map):
    drones, diagnostics = two_drones
    uav1, uav2 = drones["uav1"], drones["uav2"]
    grid = load_map(sample_map)
    # each graph finds its own vehicle: the map counts its own stand cell, and only that
    for d in (uav1, uav2):
        assert _wait(lambda d=d: d.states and d.states[-1].connected and d.visited() == {d.cell}, 15.0), \
            (d.name, d.visited(), d.states[-1:] and d.states[-1].status_text)
        assert _wait(lambda d=d: d.planner.session.pose == d.cell, 10.0), d.name  # the planner takes the pose after the map
    # the two links are two vehicles on two ports
    assert uav1.sim.url_for_client != uav2.sim.url_for_client
    # only uav1 is told about a no-fly zone; uav2 is told to cover everything
    uav2.instruction_pub.publish(String(data=PLAIN))
    uav1.instruction_pub.publish(String(data=NO_FLY))
    for d, text in ((uav1, NO_FLY), (uav2, PLAIN)):
        assert _wait(lambda d=d, text=text: any(p.instruction == text for p in d.plans), 15.0), \
            (d.name, [p.instruction for p in d.plans])
        assert _wait(lambda d=d, text=text: any(r[1] == text for r in d.bridge.received), 15.0), d.bridge.received
    time.sleep(1.0)  # room for a stray message to arrive where it must not
    assert (5, 1) in uav1.planner.session.no_fly() and (5, 1) not in uav2.planner.session.no_fly()
    assert all("(5, 1)" not in spec for spec in uav2.specs) and any("5, 1" in s for s in uav1.specs), uav1.specs
    # every plan a bridge received came from its own planner: it starts next to its own
    # vehicle's cell (uav1 at (0, 0), uav2 at (7, 8)) and carries its own instruction
    for d in (uav1, uav2):
        assert d.bridge.received and all(_next_to(r[2], d.cell) for r in d.bridge.received), (d.name, d.bridge.received)
    assert {r[1] for r in uav1.bridge.received} == {NO_FLY}, uav1.bridge.received
    assert {r[1] for r in uav2.bridge.received} == {PLAIN}, uav2.bridge.received
    # each of its plans delivered once, no more (the bridge's copy may still be in transit)
    assert _wait(lambda: len(uav2.bridge.received) == len(uav2.plans), 10.0), (uav2.bridge.received, len(uav2.plans))
    # the no-fly plan never enters (5, 1); uav2's full-field plans do cover it
    no_fly_plan = next(p for p in uav1.plans if p.instruction == NO_FLY)
    assert (5, 1) not in {(c.x, c.y) for c in no_fly_plan.cells}
    assert (5, 1) in {(c.x, c.y) for c in uav2.plans[-1].cells}
    # vehicle states stay apart: each namespace's vehicle_pose is its own vehicle, every time
    for d in (uav1, uav2):
        assert d.poses and {cell_of_pose(grid, m.pose) for m in d.poses} == {d.cell}, d.name
    # one global /diagnostics; the status names tell the drones apart
    names = {s.name for a in list(diagnostics) for s in a.status}
    assert _wait(lambda: {"uav1: planner", "uav2: planner", "uav1: mavlink_bridge", "uav2: mavlink_bridge"}
                 <= {s.name for a in list(diagnostics) for s in a.status}, 15.0), names


def test_ros_args_namespace_remap_moves_the_node():
    context = rclpy.Context()
    rclpy.init(context=context, args=["--ros-args", "-r", "__ns:=/uav3"])
    try:
        planner = PlannerNode(context=context)
        default = PlannerNode(context=context, use_global_arguments=False)
        try:
            assert planner.get_namespace() == "/uav3"
            assert "/uav3/path_plan" in [p.topic_name for p in planner.publishers]
            # no remap: today's names, under the default namespace
            assert default.get_namespace() == "/skypilot"
            assert "/skypilot/path_plan" in [p.topic_name for p in default.publishers]
            # the services as the graph lists them: the remapped node's and the default one's
            assert _wait(lambda: {"/uav3/plan", "/skypilot/plan", "/uav3/planner/set_parameters"}
                         <= {n for n, _ in planner.get_service_names_and_types()}, 15.0), \
                planner.get_service_names_and_types()
        finally:
            planner.destroy_node()
            default.destroy_node()
    finally:
        rclpy.shutdown(context=context)
        context.destroy()


def test_a_bag_of_another_drone_replays_under_its_namespace(tmp_path):
    # the committed demo bag's first 4 s, re-homed as if /uav2 had flown it (topics and the
    # recorded topic parameters moved from /skypilot/ to /uav2/)
    from skypilot.bags import BagWriter, read_bag, read_bag_config, slice_bag
    from skypilot_bringup.regress_runner import replay

    demo = Path(__file__).resolve().parents[1] / "bags" / "demo_mission"
    if not demo.is_dir():
        pytest.skip(f"{demo} not present")
    short = tmp_path / "short"
    slice_bag(demo, short, end_s=4.0)
    config = json.loads(json.dumps(read_bag_config(short)).replace('"/skypilot/', '"/uav2/'))
    uav2_bag = tmp_path / "uav2"
    with BagWriter(uav2_bag, "mcap", config) as writer:
        for m in read_bag(short):
            writer.write(m.topic.replace("/skypilot/", "/uav2/", 1), m.msgtype, m.timestamp_ns, m.raw)
    result = replay(uav2_bag, tmp_path / "replayed", ["mapper", "planner"], rate=4.0, namespace="uav2")
    # every output under /uav2 but the one global /diagnostics
    assert result.outputs and all(t.startswith("/uav2/") for t in result.outputs if t != "/diagnostics"), result.outputs
    assert "/uav2/coverage_map" in result.outputs and result.inputs.get("/uav2/pose", 0) > 0, result.inputs
    # the default drone's nodes find none of their inputs in it, and say which
    with pytest.raises(RefusedInputError, match="missing topics /skypilot/map"):
        replay(uav2_bag, tmp_path / "replayed_default", ["mapper", "planner"], rate=4.0)


def test_bag_tools_give_every_drone_the_graph_qos():
    # a recorder must subscribe latched to /uav2/map, or it misses the map published before it
    from skypilot_bringup.bag_tools import TOPIC_QOS, topic_qos
    from skypilot_common.qos import LATCHED, RELIABLE, SENSOR

    assert topic_qos("/uav2/map") is LATCHED and topic_qos("/skypilot/map") is LATCHED
    assert topic_qos("/uav2/scan") is SENSOR and topic_qos("/fleet/uav3/path_plan") is LATCHED
    assert topic_qos("/diagnostics") is RELIABLE and topic_qos("/uav2/unknown", None) is None
    assert TOPIC_QOS["/skypilot/vehicle_pose"] is SENSOR  # the default drone's table, as before
