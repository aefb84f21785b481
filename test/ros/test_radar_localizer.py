"""radar_localizer over real DDS: simulated scans in, PoseWithCovarianceStamped out."""

from __future__ import annotations

import math

import numpy as np
import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot.grid import load_map
from skypilot.sim.radar import RadarModel, simulate_scan
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.scans import laser_scan_msg
from skypilot_localization.radar_localizer_node import RadarLocalizerNode

pytestmark = pytest.mark.ros


@pytest.fixture
def localizer_graph(graph, sample_map):
    grid = load_map(sample_map)
    x, y, yaw = 9.4, 10.7, 0.6
    node = graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=x + 0.4), Parameter("initial_y", value=y - 0.4)]))
    probe = graph.node("localizer_probe")
    occupancy = OccupancyGrid()
    occupancy.header.frame_id = "map"
    occupancy.info.width, occupancy.info.height, occupancy.info.resolution = grid.width, grid.height, grid.resolution
    occupancy.info.origin.orientation.w = 1.0
    occupancy.data = np.where(grid.obstacles, 100, 0).astype(np.int8).ravel().tolist()
    probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(occupancy)
    attitude = QuaternionStamped()
    attitude.quaternion.z, attitude.quaternion.w = math.sin(yaw / 2), math.cos(yaw / 2)
    att_pub = probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    poses: list[PoseWithCovarianceStamped] = []
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)
    assert graph.wait_for(lambda: node.sdf is not None and node.yaw is not None,
                          step=lambda: att_pub.publish(attitude))
    return grid, (x, y, yaw), node, scan_pub, poses


def test_scan_gives_a_pose_within_centimetres(graph, localizer_graph):
    grid, (x, y, yaw), _node, scan_pub, poses = localizer_graph
    msg = laser_scan_msg(simulate_scan(grid, x, y, yaw, RadarModel(beams=90)))
    assert graph.wait_for(lambda: bool(poses), step=lambda: scan_pub.publish(msg))
    pose = poses[-1].pose
    assert math.hypot(pose.pose.position.x - x, pose.pose.position.y - y) < 0.05
    cov = np.array(pose.covariance).reshape(6, 6)
    assert 0 < cov[0, 0] < 0.01 and 0 < cov[1, 1] < 0.01
    assert poses[-1].header.frame_id == "map"


def test_an_all_nan_scan_publishes_nothing_and_is_counted(graph, localizer_graph):
    grid, (x, y, yaw), node, scan_pub, poses = localizer_graph
    msg = laser_scan_msg(simulate_scan(grid, x, y, yaw, RadarModel(beams=90)))
    msg.ranges = [float("nan")] * len(msg.ranges)
    assert graph.wait_for(lambda: node.rejections >= 3, step=lambda: scan_pub.publish(msg))
    assert poses == []
    assert "valid returns" in node.health.message
