"""radar_sim casts one scan a pose: a pose stream slower than its rate gives no second scan of
the same pose (a repeated stamp reads in a bag as a second publisher of /skypilot/scan, and
``skypilot regress`` refuses such a bag)."""

from __future__ import annotations

import time

import pytest
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_common.qos import SENSOR
from skypilot_localization.radar_sim_node import RadarSimNode

pytestmark = pytest.mark.ros


def _pose(graph, x: float, y: float) -> PoseStamped:
    msg = PoseStamped()
    msg.header.frame_id = "map"
    msg.header.stamp = graph.nodes[0].get_clock().now().to_msg()
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, 0.8
    msg.pose.orientation.w = 1.0
    return msg


def test_a_pose_stream_slower_than_the_radar_rate_gives_one_scan_a_pose(graph, sample_map):
    graph.add(RadarSimNode(context=graph.context, parameter_overrides=[
        Parameter("map_yaml", value=str(sample_map)), Parameter("rate_hz", value=20.0)]))
    probe = graph.node("radar_probe")
    poses = probe.create_publisher(PoseStamped, "/skypilot/vehicle_pose", SENSOR)
    scans: list[LaserScan] = []
    probe.create_subscription(LaserScan, "/skypilot/scan", scans.append, SENSOR)
    for i, (x, y) in enumerate([(1.0, 1.0), (3.0, 1.0), (5.0, 1.0)]):
        msg = _pose(graph, x, y)
        assert graph.wait_for(lambda n=i: len(scans) > n, step=lambda m=msg: poses.publish(m))
        # five radar periods with no new pose: the timer runs, no scan of the same pose comes
        deadline = time.monotonic() + 0.25
        graph.wait_for(lambda d=deadline: time.monotonic() > d, timeout_s=1.0)
    stamps = [(s.header.stamp.sec, s.header.stamp.nanosec) for s in scans]
    assert len(stamps) == len(set(stamps)) == 3, stamps
