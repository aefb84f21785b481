"""A node notices a second source (skypilot_common.sources over real Fast DDS): a stray publisher
of a single-source input, a second graph on the domain, an /initialpose from a non-operator or
off the map. Each is an ERROR on /diagnostics naming the nodes, its messages are not taken, the
bridge refuses to take off or start, and nothing crashes."""

from __future__ import annotations

import math
import time

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.executors import MultiThreadedExecutor, SingleThreadedExecutor
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
from skypilot_common.maps import occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.scans import laser_scan_msg
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from skypilot_msgs.srv import Takeoff
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import Header
from std_srvs.srv import Trigger
from spinning import Spinner
from test_mavlink_support import BOOTED, start_sim

from skypilot.grid import load_map
from skypilot.sim.radar import RadarModel, simulate_scan

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip("rclpy")


def _pose(x: float, y: float) -> PoseWithCovarianceStamped:
    msg = PoseWithCovarianceStamped()
    msg.header.frame_id = "map"
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.pose.pose.orientation.w = 1.0
    return msg


def _statuses(diagnostics: list[DiagnosticArray], name: str) -> list:
    return [s for a in list(diagnostics) for s in a.status if s.name == name]


def _value(status, key: str) -> str:
    return next((kv.value for kv in status.values if kv.key == key), "")


# --- /initialpose: on the map (23.16) and from operators only --------------------------------
@pytest.fixture
def localizing(graph, sample_map):
    """A localizer fixing scans at (9.4, 10.7); returns what a test needs to poke it."""
    grid = load_map(sample_map)
    x, y, yaw = 9.4, 10.7, 0.6
    node = graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=x), Parameter("initial_y", value=y)]))
    probe = graph.node("localizer_probe")
    map_pub = probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED)
    map_pub.publish(occupancy_from_grid(grid, Header(frame_id="map")))
    att_pub = probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    attitude = QuaternionStamped()
    attitude.quaternion.z, attitude.quaternion.w = math.sin(yaw / 2), math.cos(yaw / 2)
    scan = laser_scan_msg(simulate_scan(grid, x, y, yaw, RadarModel(beams=90)))
    assert graph.wait_for(lambda: node.sdf is not None and node.yaw is not None,
                          step=lambda: att_pub.publish(attitude))

    def step() -> None:
        att_pub.publish(attitude)
        scan_pub.publish(scan)

    assert graph.wait_for(lambda: node.fixes >= 3, step=step)
    return node, step, (x, y)


def test_an_initial_pose_far_off_the_map_is_refused_counted_and_localization_goes_on(graph, localizing):
    node, step, (x, y) = localizing
    operator = graph.add(rclpy.create_node("demo_operator", namespace="skypilot", context=graph.context))
    pub = operator.create_publisher(PoseWithCovarianceStamped, "/initialpose", RELIABLE)
    assert graph.wait_for(lambda: node.rejected.counts.get("initial_poses", 0) >= 1,
                          step=lambda: (pub.publish(_pose(1e9, 1e9)), step()))
    assert node.health.values["rejected_initial_poses"] == "1"  # on /diagnostics with the next status
    assert node.prior is not None and math.hypot(node.prior[0] - x, node.prior[1] - y) < 0.1, node.prior
    fixes = node.fixes
    assert graph.wait_for(lambda: node.fixes >= fixes + 3, step=step), "localization stopped"
    assert math.hypot(node.prior[0] - x, node.prior[1] - y) < 0.1
    # within the margin (0.5 m outside a 20 x 20 m field) an operator's pose is taken
    count = node.rejected.counts["initial_poses"]
    assert graph.wait_for(lambda: node.prior is not None and node.prior[0] < 0,
                          step=lambda: pub.publish(_pose(-0.5, 5.0)), timeout_s=15.0), node.prior
    assert node.rejected.counts["initial_poses"] == count


def test_an_initial_pose_from_a_node_that_is_not_an_operator_is_refused_and_reported(graph, localizing):
    node, step, (x, y) = localizing
    diagnostics: list[DiagnosticArray] = []
    graph.node("diag_probe").create_subscription(DiagnosticArray, "/diagnostics", diagnostics.append, 50)
    stray = graph.node("stray_operator")
    pub = stray.create_publisher(PoseWithCovarianceStamped, "/initialpose", RELIABLE)
    # an on-map pose 3 m away: taken, the localizer would jump there
    assert graph.wait_for(lambda: any("/stray_operator" in _value(s, "source_conflict")
                                      and _value(s, "foreign_dropped_initialpose")
                                      for s in _statuses(diagnostics, "skypilot: radar_localizer")),
                          step=lambda: (pub.publish(_pose(x + 3.0, y)), step()), timeout_s=10.0)
    status = [s for s in _statuses(diagnostics, "skypilot: radar_localizer")
              if _value(s, "foreign_dropped_initialpose")][-1]
    assert status.level == DiagnosticStatus.ERROR
    assert "not an operator" in status.message and "/initialpose" in status.message
    assert int(_value(status, "foreign_dropped_initialpose")) >= 1
    assert math.hypot(node.prior[0] - x, node.prior[1] - y) < 0.1, node.prior  # never taken
    fixes = node.fixes
    assert graph.wait_for(lambda: node.fixes >= fixes + 3, step=step)


# --- a stray /skypilot/pose beside the localizer ----------------------------------------------
def test_a_stray_pose_publisher_is_reported_with_both_names_and_its_poses_ignored(graph, sample_map):
    grid = load_map(sample_map)
    mapper = graph.add(CoverageMapperNode(context=graph.context, parameter_overrides=[
        Parameter("map_yaml", value=str(sample_map)), Parameter("scan_topic", value="")]))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("replan_on_cell_change", value=False)]))
    diagnostics: list[DiagnosticArray] = []
    graph.node("diag_probe").create_subscription(DiagnosticArray, "/diagnostics", diagnostics.append, 50)
    # the expected source: a node named radar_localizer in the drone's namespace, at cell (0, 0)
    localizer = graph.add(rclpy.create_node("radar_localizer", namespace="skypilot", context=graph.context))
    real = localizer.create_publisher(PoseWithCovarianceStamped, "pose", RELIABLE)
    here = grid.cell_center((0, 0))
    assert graph.wait_for(lambda: mapper.tracker is not None and mapper.tracker.trajectory == [(0, 0)],
                          step=lambda: real.publish(_pose(*here)))
    for _ in range(60):  # its stream runs well ahead of a newcomer's numbering
        real.publish(_pose(*here))
        graph.executor.spin_once(timeout_sec=0.001)
    stray = graph.node("stray")
    fake = stray.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    far = grid.cell_center((8, 8))
    started = time.monotonic()

    def both() -> None:
        real.publish(_pose(*here))
        fake.publish(_pose(*far))

    def reported(name: str) -> bool:
        return any("/skypilot/radar_localizer" in _value(s, "source_conflict") and "/stray" in _value(s, "source_conflict")
                   for s in _statuses(diagnostics, name))

    assert graph.wait_for(lambda: reported("skypilot: coverage_mapper") and reported("skypilot: planner"),
                          step=both, timeout_s=10.0)
    took = time.monotonic() - started  # printed, and in the failure text: no timed assert
    print(f"stray pose publisher reported by the mapper and the planner {took:.2f} s after it was created")
    for _ in range(100):
        both()
        graph.executor.spin_once(timeout_sec=0.005)
    graph.wait_for(lambda: False, timeout_s=0.5)
    assert mapper.tracker.trajectory == [(0, 0)], (mapper.tracker.trajectory, took)
    assert planner.session.pose == (0, 0)
    status = [s for s in _statuses(diagnostics, "skypilot: coverage_mapper") if _value(s, "source_conflict")][-1]
    assert status.level == DiagnosticStatus.ERROR and "/skypilot/pose has 2 publishers" in status.message
    assert mapper.sources.guard.states["pose"].dropped >= 1 and planner.sources.guard.states["pose"].dropped >= 1


# --- two graphs without namespaces on one domain ----------------------------------------------
class _Graph:
    """One drone's graph in a context of its own: vehicle, bridge, mapper, planner, and a
    stand-in radar_localizer relaying the autopilot's pose."""

    def __init__(self, sample_map) -> None:
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        # estimator settled (BOOTED): the bridges' configure is not what this tests, and with the
        # simulated PX4's 30 s start-up a loaded box (load 25) passed configure_timeout_s first
        self.sim = start_sim(max_speed_m_s=100.0, max_climb_m_s=50.0, **BOOTED)
        ctx = {"context": self.context}
        self.bridge = MavlinkBridgeNode(**ctx, parameter_overrides=[
            Parameter("url", value=self.sim.url_for_client), Parameter("param_check", value="off")])
        self.mapper = CoverageMapperNode(**ctx, parameter_overrides=[
            Parameter("map_yaml", value=str(sample_map)), Parameter("scan_topic", value="")])
        self.planner = PlannerNode(**ctx, parameter_overrides=[Parameter("replan_on_cell_change", value=False)])
        self.relay = rclpy.create_node("radar_localizer", namespace="skypilot", context=self.context)
        pose_pub = self.relay.create_publisher(PoseWithCovarianceStamped, "pose", RELIABLE)

        def relay(msg: PoseStamped) -> None:
            out = PoseWithCovarianceStamped()
            out.header, out.pose.pose = msg.header, msg.pose
            pose_pub.publish(out)
        self.relay.create_subscription(PoseStamped, "vehicle_pose", relay, SENSOR)
        self.diagnostics: list[DiagnosticArray] = []
        self.relay.create_subscription(DiagnosticArray, "/diagnostics", self.diagnostics.append, 100)
        self.nodes = [self.bridge, self.mapper, self.planner, self.relay]
        self.executor = MultiThreadedExecutor(num_threads=3, context=self.context)
        for n in self.nodes:
            self.executor.add_node(n)
        self.spinner = Spinner(self.executor).start()  # a callback that raised ends it: the test names it

    def close(self) -> None:
        self.spinner.stop()
        self.executor.shutdown(timeout_sec=2.0)
        for n in self.nodes:
            n.destroy_node()
        rclpy.shutdown(context=self.context)
        self.context.destroy()
        self.sim.stop()


def _wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


def test_two_graphs_on_one_domain_each_report_the_other_and_neither_bridge_starts(sample_map):
    graphs = [_Graph(sample_map)]
    try:
        graphs.append(_Graph(sample_map))
        a, b = graphs
        # every node of each graph that has an input the other graph also publishes says so,
        # naming both publishers: the same node name, two DDS participants
        watched = {"skypilot: mavlink_bridge": "/skypilot/path_plan", "skypilot: coverage_mapper": "/skypilot/pose",
                   "skypilot: planner": "/skypilot/coverage_map"}
        for name, topic in watched.items():
            for g in graphs:
                assert _wait(lambda g=g, name=name, topic=topic: any(
                    topic in _value(s, "source_conflict") and _value(s, "source_conflict").count("(") >= 2
                    for s in _statuses(g.diagnostics, name)), 15.0), (name, [
                        (s.message, _value(s, "source_conflict")) for s in _statuses(g.diagnostics, name)][-3:])
        # DDS may announce the other participant before its node name ("an unnamed node"); the
        # statement that follows discovery names both nodes
        def named(s) -> bool:
            text = _value(s, "source_conflict")
            return "/skypilot/coverage_map" in text and text.count("/skypilot/coverage_mapper") >= 2 \
                and "participant" in text
        assert _wait(lambda: any(named(s) for s in _statuses(a.diagnostics, "skypilot: planner")), 15.0), [
            _value(s, "source_conflict") for s in _statuses(a.diagnostics, "skypilot: planner")][-3:]
        # neither bridge takes off nor starts, by its service or in its own callbacks
        for g in graphs:
            assert _wait(lambda g=g: g.bridge.bridge is not None and g.bridge.lifecycle == "active", 15.0)
            out = g.bridge.on_takeoff(Takeoff.Request(altitude_m=0.8), Takeoff.Response())
            assert not out.success and "source conflict" in out.message, out.message
            start = g.bridge._trigger("start")(Trigger.Request(), Trigger.Response())
            assert not start.success and "source conflict" in start.message, start.message
        # the operator's client spins in an executor of its own on this thread: adding it to the
        # graph's executor and destroying it there races that executor's threads
        client_node = rclpy.create_node("demo_operator", namespace="skypilot", context=a.context)
        operator = SingleThreadedExecutor(context=a.context)
        try:
            client = client_node.create_client(Takeoff, "mavlink_bridge/takeoff")
            assert client.wait_for_service(timeout_sec=10.0)
            future = client.call_async(Takeoff.Request(altitude_m=0.8))
            operator.add_node(client_node)
            operator.spin_until_future_complete(future, timeout_sec=15.0)
            assert future.done()
            assert not future.result().success and "source conflict" in future.result().message
        finally:
            operator.shutdown()
            client_node.destroy_node()
        time.sleep(0.5)  # room for a takeoff that must not happen
        assert not a.sim.snapshot()["armed"] and not b.sim.snapshot()["armed"]
        # nothing crashed: every spinner still runs, every node still reports
        for g in graphs:
            g.spinner.assert_alive()
    finally:
        for g in graphs:
            g.close()


def test_the_bridge_refuses_takeoff_while_another_node_of_its_drone_reports_a_conflict(graph, sample_map):
    """The bridge's own inputs are clean; the localizer's scan has a stray second source: the
    bridge reads that from /diagnostics and refuses, and takes off again once it is gone."""
    # estimator settled (BOOTED): with the simulated PX4's 30 s start-up the bridge's configure
    # (10 s) passed only on the second of an unaided position heard before PX4's first
    # ESTIMATOR_STATUS, which the bridge no longer takes at its word (estimate.py)
    sim = start_sim(max_speed_m_s=100.0, max_climb_m_s=50.0, **BOOTED)
    try:
        bridge = graph.add(MavlinkBridgeNode(context=graph.context, parameter_overrides=[
            Parameter("url", value=sim.url_for_client), Parameter("param_check", value="off")]))
        localizer = graph.add(RadarLocalizerNode(context=graph.context))
        radar = graph.add(rclpy.create_node("radar_sim", namespace="skypilot", context=graph.context))
        stray = graph.add(rclpy.create_node("stray_radar", context=graph.context))
        scan = LaserScan()
        real = radar.create_publisher(LaserScan, "scan", SENSOR)
        fake = stray.create_publisher(LaserScan, "/skypilot/scan", SENSOR)

        def takeoff() -> str:
            out = bridge.on_takeoff(Takeoff.Request(altitude_m=0.8), Takeoff.Response())
            return "" if out.success else out.message

        assert graph.wait_for(lambda: bridge.lifecycle == "active", timeout_s=15.0)
        assert graph.wait_for(lambda: "skypilot: radar_localizer" in takeoff() and "/stray_radar" in takeoff(),
                              step=lambda: (real.publish(scan), fake.publish(scan)), timeout_s=15.0), takeoff()
        assert bridge.sources.conflicts() == {}  # its own inputs are clean: the refusal is the peer's
        assert "/skypilot/radar_sim" in takeoff() and localizer.sources.conflicts()
        stray.destroy_publisher(fake)
        assert graph.wait_for(lambda: "source conflict" not in takeoff(), step=lambda: real.publish(scan),
                              timeout_s=15.0), takeoff()
    finally:
        sim.stop()


def test_strict_refuses_a_sole_stranger(graph, sample_map):
    grid = load_map(sample_map)
    mapper = graph.add(CoverageMapperNode(context=graph.context, parameter_overrides=[
        Parameter("map_yaml", value=str(sample_map)), Parameter("scan_topic", value=""),
        Parameter("source_policy", value="strict")]))
    fake = graph.node("stray").create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    far = grid.cell_center((8, 8))
    assert graph.wait_for(lambda: "pose" in mapper.sources.conflicts() and mapper.sources.guard.states["pose"].dropped >= 5,
                          step=lambda: fake.publish(_pose(*far)))
    assert "/stray" in mapper.sources.conflicts()["pose"] and mapper.tracker.trajectory == []
