"""Three simulated drones fly the sample field together over real rclpy / Fast DDS: each its
own vehicle on its own UDP port, bridge, coverage mapper and planner under /uav1../uav3, the
fleet_coordinator giving each planner its part. Every free cell is covered, every drone lands;
with uav2's link closed mid-mission the other two cover its cells."""

from __future__ import annotations

import json
import threading
import time

import pytest
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_msgs.msg import CoverageMap, VehicleState
from skypilot_msgs.srv import Takeoff
from skypilot_planner.conversions import cell_of_pose
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String
from std_srvs.srv import Trigger
from test_mavlink_support import ready_sim

from skypilot.coverage import validate_plan
from skypilot.grid import load_map

pytestmark = [pytest.mark.ros, pytest.mark.slow]
rclpy = pytest.importorskip("rclpy")
coordinator_node = pytest.importorskip("skypilot_fleet.coordinator_node", reason="skypilot_fleet not built: make setup")

STANDS = {"uav1": ((1.0, 1.0), (0, 0)), "uav2": ((1.0, 3.0), (1, 0)), "uav3": ((1.0, 5.0), (2, 0))}  # NED (north, east) m, cell


class FleetDrone:
    def __init__(self, name: str, context, map_yaml: str, probe) -> None:
        self.name = name
        self.sim = ready_sim(max_speed_m_s=20.0, max_climb_m_s=20.0)
        (north, east), self.cell = STANDS[name]
        self.sim.pos = [north, east, 0.0]
        ns = {"namespace": name, "context": context}
        self.bridge = MavlinkBridgeNode(**ns, parameter_overrides=[
            Parameter("url", value=self.sim.url_for_client), Parameter("param_check", value="off")])
        self.mapper = CoverageMapperNode(**ns, parameter_overrides=[
            Parameter("map_yaml", value=map_yaml), Parameter("vehicle_pose_topic", value="vehicle_pose"),
            Parameter("scan_topic", value="")])
        self.planner = PlannerNode(**ns, cli_args=["--ros-args", "-r", "coverage_map:=fleet_coverage_map"],
                                   parameter_overrides=[Parameter("coverage_map_sources", value=["/fleet_coordinator"]),
                                                        Parameter("pose_sources", value=["/fleet_probe"]),
                                                        Parameter("operator_nodes", value=["/fleet_probe"])])
        self.nodes = [self.bridge, self.mapper, self.planner]
        self.maps: list[CoverageMap] = []
        self.states: list[VehicleState] = []
        self.track: list[tuple[int, int]] = []
        probe.create_subscription(CoverageMap, f"/{name}/coverage_map", self.maps.append, LATCHED)
        probe.create_subscription(VehicleState, f"/{name}/vehicle_state", self.states.append, RELIABLE)
        self.instruction_pub = probe.create_publisher(String, f"/{name}/instruction", RELIABLE)
        pose_pub = probe.create_publisher(PoseWithCovarianceStamped, f"/{name}/pose", RELIABLE)
        grid = load_map(map_yaml)

        def relay(msg: PoseStamped) -> None:  # the localizer's stand-in
            c = cell_of_pose(grid, msg.pose)
            if not self.track or self.track[-1] != c:
                self.track.append(c)
            out = PoseWithCovarianceStamped()
            out.header, out.pose.pose = msg.header, msg.pose
            pose_pub.publish(out)
        probe.create_subscription(PoseStamped, f"/{name}/vehicle_pose", relay, SENSOR)

    def visited(self) -> set[tuple[int, int]]:
        if not self.maps:
            return set()
        m = self.maps[-1]
        return {(i % m.width, i // m.width) for i, v in enumerate(m.visit_counts) if v}


def _wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


def _call(node, srv_type, name: str, request, timeout_s: float = 30.0):
    client = node.create_client(srv_type, name)
    assert client.wait_for_service(timeout_sec=timeout_s), name
    future = client.call_async(request)
    assert _wait(future.done, timeout_s), name
    return future.result()


@pytest.fixture
def fleet(sample_map):
    context = rclpy.Context()
    rclpy.init(context=context)
    probe = rclpy.create_node("fleet_probe", context=context)
    drones = {n: FleetDrone(n, context, str(sample_map), probe) for n in STANDS}
    coord = coordinator_node.FleetCoordinatorNode(context=context, parameter_overrides=[
        Parameter("drones", value=list(STANDS))])
    plan_sets: list[dict] = []
    probe.create_subscription(String, "/fleet/plan_set", lambda m: plan_sets.append(json.loads(m.data)), LATCHED)
    nodes = [probe, coord, *(n for d in drones.values() for n in d.nodes)]
    executor = MultiThreadedExecutor(num_threads=6, context=context)
    for node in nodes:
        executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        yield drones, probe, plan_sets
    finally:
        executor.shutdown(timeout_sec=2.0)
        spinner.join(timeout=2.0)
        for node in nodes:
            node.destroy_node()
        rclpy.shutdown(context=context)
        context.destroy()
        for d in drones.values():
            d.sim.stop()


def _fly(drones, probe, grid, cut: str | None = None) -> set:
    for d in drones.values():
        assert _wait(lambda d=d: d.states and d.states[-1].connected and d.visited() == {d.cell}, 20.0), d.name
    for d in drones.values():
        d.instruction_pub.publish(String(data="cover the whole field"))
    for d in drones.values():
        for name, srv, req in (("mavlink_bridge/takeoff", Takeoff, Takeoff.Request(altitude_m=0.0)),
                               ("mavlink_bridge/start", Trigger, Trigger.Request())):
            res = _call(probe, srv, f"/{d.name}/{name}", req)
            assert res.success, (d.name, name, res.message)
    free = set(grid.free_cells())
    if cut is not None:
        assert _wait(lambda: len(drones[cut].visited()) >= 4, 60.0)
        drones[cut].sim.stop()  # its link closed: the bridge reports link_lost
    def covered() -> set:
        return set().union(*(d.visited() for d in drones.values()))
    assert _wait(lambda: covered() >= free, 180.0), sorted(free - covered())
    for d in drones.values():
        if d.name != cut:
            assert _call(probe, Trigger, f"/{d.name}/mavlink_bridge/land", Trigger.Request()).success, d.name
    return covered()


def test_three_drones_cover_the_sample_field_and_land(fleet, sample_map):
    drones, probe, plan_sets = fleet
    grid = load_map(sample_map)
    covered = _fly(drones, probe, grid)
    assert covered >= set(grid.free_cells())
    assert plan_sets and all(p["valid"] and p["conflicts_left"] == 0 for p in plan_sets)
    for d in drones.values():
        assert validate_plan(grid, d.track[0], d.track[1:]) == [], d.name  # no collision, no jump
        assert _wait(lambda d=d: d.states[-1].flight_mode == "AUTO.LAND", 10.0), (d.name, d.states[-1].flight_mode)
    sizes = sorted(len(d.visited()) for d in drones.values())
    assert sizes[0] > 10  # every drone did a share


def test_a_drone_cut_off_the_others_cover_its_cells(fleet, sample_map):
    drones, probe, plan_sets = fleet
    grid = load_map(sample_map)
    covered = _fly(drones, probe, grid, cut="uav2")
    assert covered >= set(grid.free_cells())
    assert _wait(lambda: any(p["lost"] == ["uav2"] for p in plan_sets), 10.0)
