"""radar_localizer's yaw search over real DDS: the scan is of the true heading, the autopilot's yaw is
14 deg off (PX4 SIH with GNSS off, around arming). Taken as it is, the fix is far off the truth
and still passes the gates; with yaw_search_deg the fix and its published yaw are the truth's."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rclpy.duration
from geometry_msgs.msg import PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_common.geometry import yaw_of
from skypilot_common.maps import occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.scans import laser_scan_msg
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from std_msgs.msg import Header

from skypilot.grid import load_map
from skypilot.sim.radar import RadarModel, simulate_scan

pytestmark = pytest.mark.ros
X, Y, TRUE_YAW = 1.0, 1.0, math.pi / 2  # SIH's home, facing north: where v3 went wrong
PX4_YAW = TRUE_YAW - math.radians(14.0)


def _fixes(graph, sample_map, yaw_search_deg: float, max_sigma_m: float = 0.3):
    grid = load_map(sample_map)
    graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=X), Parameter("initial_y", value=Y),
        Parameter("yaw_search_deg", value=yaw_search_deg), Parameter("max_sigma_m", value=max_sigma_m)]))
    probe = graph.node(f"yaw_probe_{int(yaw_search_deg)}")
    occupancy = occupancy_from_grid(grid, Header(frame_id="map"))
    probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(occupancy)
    attitude = QuaternionStamped()
    attitude.quaternion.z, attitude.quaternion.w = math.sin(PX4_YAW / 2), math.cos(PX4_YAW / 2)
    att_pub = probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    poses: list[PoseWithCovarianceStamped] = []
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)
    rng = np.random.default_rng(3)
    scans = [laser_scan_msg(simulate_scan(grid, X, Y, TRUE_YAW, RadarModel(noise_std_m=0.02), rng)) for _ in range(5)]

    def step() -> None:
        att_pub.publish(attitude)
        scan_pub.publish(scans[len(poses) % len(scans)])
    graph.wait_for(lambda: len(poses) >= 3, timeout_s=8.0, step=step)
    return poses


def test_with_the_autopilots_yaw_14_deg_off_the_fix_is_off_the_truth_and_its_covariance_says_so(graph, sample_map):
    poses = _fixes(graph, sample_map, 0.0, max_sigma_m=0.0)  # every fix published
    assert poses, "no fix at all"  # the rmse / inlier / jump gates pass it: that is the danger
    p = poses[-1].pose
    off = math.hypot(p.pose.position.x - X, p.pose.position.y - Y)
    assert off > 0.3
    sigma = math.sqrt(float(np.max(np.linalg.eigvalsh(np.asarray(p.covariance).reshape(6, 6)[:2, :2]))))
    assert sigma > 0.3 and off < 3.0 * sigma  # was 0.02-0.05 m: a 0.65-0.93 m error fused as a good fix


def test_with_the_autopilots_yaw_14_deg_off_no_fix_is_published_at_the_default_max_sigma(graph, sample_map):
    assert _fixes(graph, sample_map, 0.0) == []


def test_the_yaw_search_finds_the_true_heading_and_the_fix_is_the_truth(graph, sample_map):
    poses = _fixes(graph, sample_map, 16.0)
    assert len(poses) >= 3
    for pose in poses:
        p = pose.pose.pose.position
        assert math.hypot(p.x - X, p.y - Y) < 0.05
        assert abs(math.degrees(yaw_of(pose.pose.pose.orientation) - TRUE_YAW)) < 1.5


def _fix_of_a_scan_after_the_attitude(graph, sample_map, yaw_search_deg: float, gap_s: float) -> list:
    """Every attitude stamped ``gap_s`` before the scan (a bridge whose stream stalled)."""
    grid = load_map(sample_map)
    graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=X), Parameter("initial_y", value=Y), Parameter("yaw_search_deg", value=yaw_search_deg)]))
    probe = graph.node(f"stale_probe_{int(yaw_search_deg)}")
    probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(occupancy_from_grid(grid, Header(frame_id="map")))
    att_pub = probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    poses: list[PoseWithCovarianceStamped] = []
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)
    rng = np.random.default_rng(5)

    def step() -> None:
        now = probe.get_clock().now()
        attitude = QuaternionStamped()
        attitude.header.stamp = (now - rclpy.duration.Duration(seconds=gap_s)).to_msg()
        attitude.quaternion.z, attitude.quaternion.w = math.sin(PX4_YAW / 2), math.cos(PX4_YAW / 2)
        att_pub.publish(attitude)
        scan = laser_scan_msg(simulate_scan(grid, X, Y, TRUE_YAW, RadarModel(noise_std_m=0.02), rng))
        scan.header.stamp = now.to_msg()
        scan_pub.publish(scan)
    graph.wait_for(lambda: len(poses) >= 3, timeout_s=8.0, step=step)
    return poses


def test_with_a_yaw_search_an_attitude_0_6_s_older_than_the_scan_still_seeds_a_true_fix(graph, sample_map):
    poses = _fix_of_a_scan_after_the_attitude(graph, sample_map, 16.0, gap_s=0.6)
    assert len(poses) >= 3, "scans rejected: no attitude within max_attitude_skew_s"
    p = poses[-1].pose.pose
    assert math.hypot(p.position.x - X, p.position.y - Y) < 0.1
    assert abs(yaw_of(p.orientation) - TRUE_YAW) < math.radians(3.0)


def test_without_a_search_such_a_scan_is_still_rejected(graph, sample_map):
    assert _fix_of_a_scan_after_the_attitude(graph, sample_map, 0.0, gap_s=0.6) == []
