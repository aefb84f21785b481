"""radar_localizer relocks after its scans stopped fitting (``skypilot.localization.relock``), over real DDS.
s21 m7 on PX4 SIH: on the north row PX4's yaw jumped 13.8 deg off SIH's truth in one scan; with the
heading correction tracked +-3 deg a scan no scan fitted for 7 s, no pose went to PX4, and PX4 dead-
reckoned the vehicle 1.59 m out of the field. Now, with no fix for over GAP_S, the heading is searched
over the whole yaw_search_deg window and the position over a radius growing with the time lost."""

from __future__ import annotations

import math

import numpy as np
import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_common.maps import occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.scans import laser_scan_msg
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from std_msgs.msg import Header

from skypilot.grid import load_map
from skypilot.sim.radar import RadarModel, simulate_scan

pytestmark = pytest.mark.ros
X, Y, TRUE_YAW = 13.1, 19.0, math.radians(95.0)  # m7's north row, where the yaw jumped
JUMP = math.radians(13.8)
SPEED = 0.6  # m/s west after the jump: the last fix's position no longer seeds within 0.5 m


def test_a_13_8_deg_jump_of_the_autopilots_yaw_is_relocked_and_the_fixes_are_the_truths(graph, sample_map):
    grid = load_map(sample_map)
    node = graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=X), Parameter("initial_y", value=Y), Parameter("yaw_search_deg", value=16.0),
        Parameter("scan_queue_depth", value=1)]))  # the demo's with vision
    probe = graph.node("relock_probe")
    probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(occupancy_from_grid(grid, Header(frame_id="map")))
    att_pub = probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
    poses: list[tuple[float, float, bool, PoseWithCovarianceStamped]] = []  # the scan's truth x, y, after the jump
    truth_at: dict[tuple[int, int], tuple[float, float, bool]] = {}
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose",
                              lambda m: poses.append((*truth_at[(m.header.stamp.sec, m.header.stamp.nanosec)], m)),
                              RELIABLE)
    rng = np.random.default_rng(7)
    state = {"jumped_at": None}

    def step() -> None:
        now = probe.get_clock().now()
        t = now.nanoseconds * 1e-9
        since = 0.0 if state["jumped_at"] is None else t - state["jumped_at"]
        x = X - SPEED * since
        attitude = QuaternionStamped()
        attitude.header.stamp = now.to_msg()
        yaw = TRUE_YAW + (JUMP if state["jumped_at"] is not None else 0.0)
        attitude.quaternion.z, attitude.quaternion.w = math.sin(yaw / 2), math.cos(yaw / 2)
        att_pub.publish(attitude)
        scan = laser_scan_msg(simulate_scan(grid, x, Y, TRUE_YAW, RadarModel(noise_std_m=0.02), rng))
        scan.header.stamp = now.to_msg()
        truth_at[(scan.header.stamp.sec, scan.header.stamp.nanosec)] = (x, Y, state["jumped_at"] is not None)
        scan_pub.publish(scan)

    assert graph.wait_for(lambda: len(poses) >= 3, timeout_s=8.0, step=step), "no fix before the jump"
    state["jumped_at"] = probe.get_clock().now().nanoseconds * 1e-9
    rejected = node.rejections

    def after() -> list:
        return [p for p in poses if p[2]]
    assert graph.wait_for(lambda: len(after()) >= 3, timeout_s=20.0, step=step), \
        f"no fix after the jump ({node.rejections - rejected} scans rejected: {node.health.message})"
    assert node.rejections > rejected  # the scans at the tracked heading did not fit: lost, then relocked
    for tx, ty, _, pose in after():
        p = pose.pose.pose.position
        assert math.hypot(p.x - tx, p.y - ty) < 0.3  # the old node: 3.90 m, passing every gate
