"""Radar perception over real DDS: the coverage mapper maps scans into new obstacles, reports
them, refuses bad scans; the planner replans at once when its plan is blocked."""

from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot.grid import load_map
from skypilot.perception.world import with_obstacles
from skypilot.sim.radar import RadarModel, simulate_scan
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.scans import laser_scan_msg
from skypilot_msgs.msg import CoverageMap, PathPlan
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode

pytestmark = pytest.mark.ros

UNMAPPED = (5, 5)


@pytest.fixture
def mapper_graph(graph, sample_map):
    mapper = graph.add(CoverageMapperNode(context=graph.context, parameter_overrides=[
        Parameter("map_yaml", value=str(sample_map)), Parameter("occupancy_publish_period_s", value=0.2)]))
    probe = graph.node("perception_probe")
    maps: list[CoverageMap] = []
    diagnostics: list[DiagnosticArray] = []
    occupancy: list[OccupancyGrid] = []
    probe.create_subscription(CoverageMap, "/skypilot/coverage_map", maps.append, LATCHED)
    probe.create_subscription(DiagnosticArray, "/diagnostics", diagnostics.append, 10)
    probe.create_subscription(OccupancyGrid, "/skypilot/occupancy", occupancy.append, LATCHED)
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    prior = load_map(sample_map)
    assert graph.wait_for(lambda: bool(maps))
    return mapper, prior, pose_pub, scan_pub, maps, diagnostics, occupancy


def _posed(grid, x: float, y: float, stamp_s: float, yaw: float = 0.3):
    """A scan of ``grid`` from (x, y) and the fix the localizer would publish for it (same stamp)."""
    rng = np.random.default_rng(int(stamp_s * 1000))
    scan = laser_scan_msg(simulate_scan(grid, x, y, yaw, RadarModel(noise_std_m=0.02), rng))
    scan.header.stamp.sec, scan.header.stamp.nanosec = int(stamp_s), int((stamp_s % 1) * 1e9)
    pose = PoseWithCovarianceStamped()
    pose.header.stamp = scan.header.stamp
    pose.header.frame_id = "map"
    pose.pose.pose.position.x, pose.pose.pose.position.y = x, y
    pose.pose.pose.orientation.z, pose.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return scan, pose


def test_an_unmapped_obstacle_is_detected_published_and_reported(graph, mapper_graph):
    mapper, prior, pose_pub, scan_pub, maps, diagnostics, occupancy = mapper_graph
    truth = with_obstacles(prior, [UNMAPPED])
    i = iter(range(10_000))

    def step() -> None:  # the vehicle hovers in (1, 5), 8 m west of the unmapped cell
        k = next(i)
        scan, pose = _posed(truth, 3.0 + 0.01 * (k % 7), 11.0, 100.0 + 0.05 * k)
        scan_pub.publish(scan)  # the scan first, its fix after it, as from the localizer
        pose_pub.publish(pose)

    assert graph.wait_for(lambda: UNMAPPED in mapper.perception.detected, step=step)
    assert graph.wait_for(lambda: maps[-1].obstacles[UNMAPPED[1] * 10 + UNMAPPED[0]])
    assert mapper.perception.detected == {UNMAPPED}  # nothing else
    assert sum(maps[-1].obstacles) == int(prior.obstacles.sum()) + 1
    log = mapper.detection_log[0]
    assert log["cell"] == list(UNMAPPED) and 6.0 < log["distance_m"] < 10.0

    def reported() -> bool:
        for array in diagnostics:
            for status in array.status:
                values = {kv.key: kv.value for kv in status.values}
                if status.name == "skypilot: coverage_mapper" and values.get("detected_cells") == "(5,5)":
                    return int(values["scans_integrated"]) > 0
        return False

    assert graph.wait_for(reported)

    def shown() -> bool:  # the fine grid goes out on its own timer, and free space firms up scan by scan
        if not occupancy:
            return False
        fine = occupancy[-1]
        if (fine.info.width, fine.info.height) != (80, 80):
            return True  # wrong size: asserted below
        data = np.asarray(fine.data).reshape(80, 80)
        return bool(data[44:46, 40].max() > 65 and ((data[:, :8] >= 0) & (data[:, :8] < 35)).any())

    assert graph.wait_for(shown, step=step)  # still hovering and scanning
    fine = occupancy[-1]
    assert (fine.info.width, fine.info.height, fine.info.resolution) == (80, 80, pytest.approx(0.25))
    data = np.asarray(fine.data).reshape(80, 80)
    assert data[44:46, 40].max() > 65  # the west face of (5, 5), x = 10 m: pixel column 40
    assert (data == -1).any() and ((data[:, :8] >= 0) & (data[:, :8] < 35)).any()  # unknown, and seen free


def test_bad_scans_change_nothing_and_are_counted(graph, mapper_graph):
    mapper, prior, pose_pub, scan_pub, _maps, _diag, _occ = mapper_graph
    scan, pose = _posed(prior, 3.0, 11.0, 200.0)
    pose_pub.publish(pose)
    assert graph.wait_for(lambda: len(mapper.pairing.poses) > 0, step=lambda: None)
    bad = []
    for edit in ("nan", "negative", "angles", "pose"):
        msg, p = _posed(prior, 3.0, 11.0, 200.0)
        if edit == "nan":
            msg.ranges = [float("nan")] * len(msg.ranges)
        elif edit == "negative":
            msg.ranges = [-1.0] + list(msg.ranges[1:])
        elif edit == "angles":
            msg.angle_max = msg.angle_max + 1.0
        else:
            msg, p = _posed(prior, 3.0, 11.0, 300.0)
            p.pose.pose.position.x = 1e4  # an absurd fix
        bad.append((msg, p))
    before = mapper.perception.occupancy.values.copy()
    for msg, p in bad:
        scan_pub.publish(msg)
        if p.header.stamp.sec == 300:
            pose_pub.publish(p)
    assert graph.wait_for(lambda: sum(mapper.perception.rejected.values()) >= 3)
    graph.wait_for(lambda: False, timeout_s=0.5)
    assert np.array_equal(mapper.perception.occupancy.values, before)
    assert mapper.perception.scans == 0
    rejected = dict(mapper.perception.rejected)
    assert rejected.get("empty") == 1 and rejected.get("negative") == 1 and rejected.get("angles") == 1, rejected
    assert mapper.rejected.counts.get("poses") == 1  # the absurd fix is off the map: refused before mapping


def test_a_burst_of_scans_at_200_hz_is_mapped_scan_by_scan(graph, mapper_graph):
    mapper, prior, pose_pub, scan_pub, _maps, _diag, _occ = mapper_graph
    posed = [_posed(prior, 3.0, 11.0, 400.0 + 0.005 * k) for k in range(200)]

    def burst() -> None:  # one second of a 200 Hz radar and its fixes, while the graph spins
        for scan, pose in posed:
            scan_pub.publish(scan)
            pose_pub.publish(pose)
            time.sleep(0.005)

    arrived_before = len(mapper.scan_seconds)  # one entry per scan callback
    sender = threading.Thread(target=burst)
    sender.start()
    # wait for the mapper to go quiet (the sender done, no scan arriving or mapped for 0.5 s)
    # rather than a fixed time: on a loaded machine the fixes and scans are taken late
    last: list = [None, time.monotonic()]

    def quiet() -> bool:
        now_state = (len(mapper.scan_seconds), mapper.perception.scans, len(mapper.pairing.waiting))
        if now_state != last[0]:
            last[:] = [now_state, time.monotonic()]
        return not sender.is_alive() and time.monotonic() - last[1] >= 0.5

    assert graph.wait_for(quiet, timeout_s=30.0), last
    sender.join()
    arrived = len(mapper.scan_seconds) - arrived_before
    # best-effort sensor QoS drops scans on a busy machine (how many is load, not behaviour):
    # a low floor on arrivals; every scan that arrived is mapped, each with its own pose
    assert arrived >= 50, arrived
    assert mapper.perception.scans == arrived, (mapper.perception.scans, arrived, dict(mapper.perception.rejected))
    assert len(mapper.pairing.waiting) == 0  # none left waiting for its fix
    assert mapper.perception.rejected.get("unposed", 0) == 0
    assert mapper.perception.detected == set()


def test_the_planner_replans_at_once_when_its_plan_is_blocked(graph, sample_map):
    planner = graph.add(PlannerNode(context=graph.context))
    probe = graph.node("blocked_probe")
    plans: list[PathPlan] = []
    probe.create_subscription(PathPlan, "/skypilot/path_plan", plans.append, LATCHED)
    cov_pub = probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED)
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    from skypilot.coverage import CoverageState
    from skypilot_planner.conversions import coverage_map_msg
    from std_msgs.msg import Header

    prior = load_map(sample_map)
    cov_pub.publish(coverage_map_msg(prior, CoverageState.empty(prior), [], Header(frame_id="map")))
    assert graph.wait_for(lambda: planner.session.grid is not None)
    assert graph.wait_for(lambda: bool(plans), step=lambda: pose_pub.publish(cell_pose_msg(prior, (0, 0))))
    first = [(c.x, c.y) for c in plans[-1].cells]
    blocked = first[5]  # a cell the plan in force will fly through
    count = len(plans)
    cov_pub.publish(coverage_map_msg(with_obstacles(prior, [blocked]), CoverageState.empty(prior), [],
                                     Header(frame_id="map")))
    assert graph.wait_for(lambda: len(plans) > count)  # no cell change needed: at once
    replanned = [(c.x, c.y) for c in plans[-1].cells]
    assert blocked not in replanned and planner.obstacle_replans == 1
    assert set(prior.free_cells()) - {blocked, (0, 0)} <= set(replanned)  # still the whole field


def test_scans_without_a_pose_wait_then_are_counted(graph, mapper_graph):
    mapper, prior, _pose_pub, scan_pub, _maps, _diag, _occ = mapper_graph
    for k in range(40):  # no fix ever comes for these (a localizer that refuses them all)
        scan, _pose = _posed(prior, 3.0, 11.0, 500.0 + 0.05 * k)
        scan_pub.publish(scan)
        graph.wait_for(lambda: False, timeout_s=0.02)
    assert graph.wait_for(lambda: mapper.perception.rejected.get("unposed", 0) >= 10)  # 20 wait, the rest counted
    assert mapper.perception.scans == 0 and len(mapper.pairing.waiting) == 20


def test_a_scan_between_two_fixes_is_interpolated_on_a_leg_not_across_a_turn(graph, mapper_graph):
    # A multirotor turns on the spot at a corner: the heading between a fix before the turn and
    # one after it is not their mean. A scan mapped at the mean heading put its beams in free
    # space and mapped false obstacles (the flaky 6 x 5 missions, with a localizer behind).
    mapper, prior, pose_pub, _scan_pub, _maps, _diag, _occ = mapper_graph
    _scan, before = _posed(prior, 3.0, 11.0, 400.0, yaw=0.0)
    _scan, after = _posed(prior, 3.2, 11.0, 400.1, yaw=0.05)
    for pose in (before, after):
        pose_pub.publish(pose)
    assert graph.wait_for(lambda: len(mapper.pairing.poses) >= 2)
    x, y, yaw = mapper.pairing.pose_at(int(400.05e9))
    assert (x, y, yaw) == pytest.approx((3.1, 11.0, 0.025), abs=1e-6)
    _scan, turned = _posed(prior, 3.2, 11.0, 400.2, yaw=math.pi / 2)
    pose_pub.publish(turned)
    assert graph.wait_for(lambda: len(mapper.pairing.poses) >= 3)
    assert mapper.pairing.pose_at(int(400.15e9)) is None  # across the turn: waits, then counted unposed
