"""mission_demo's sensing in a process of its own (skypilot_bringup.flight_process): radar_sim and
radar_localizer run in a child with its own rclpy context and interpreter, meet this process's
graph over DDS only, hand back their records at stop, say what the bag must record, ignore
Ctrl-C (PX4 on vision needs their poses while the demo lands), and a death or a bad setting is
one clear error."""

from __future__ import annotations

import math
import os
import signal

import pytest
import rclpy
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from os_caps import can_raise_priority
from sensor_msgs.msg import LaserScan
from skypilot_bringup.flight_process import FlightProcess, FlightProcessError, FlightSpec
from skypilot_bringup.os_priority import AUTOGROUP_ENABLED, Priority
from skypilot_common.maps import occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from std_msgs.msg import Header

from skypilot.grid import load_map

pytestmark = pytest.mark.ros
X, Y = 1.0, 1.0  # the centre of cell (0, 0)


def _spec(sample_map, priority: Priority = Priority("off"), **localizer) -> FlightSpec:
    return FlightSpec("skypilot", radar_sim=(("map_yaml", str(sample_map)), ("rate_hz", 20.0)),
                      localizer=(("initial_x", X), ("initial_y", Y), ("prior_topic", "vehicle_pose"),
                                 *localizer.items()), priority=priority)


def _feed(graph, sample_map):
    """This process's side: the map, the autopilot's attitude and pose (as the bridge sends them)."""
    node = graph.add(rclpy.create_node("mavlink_bridge", namespace="skypilot", context=graph.context))
    node.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(
        occupancy_from_grid(load_map(str(sample_map)), Header(frame_id="map")))
    att_pub = node.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
    pose_pub = node.create_publisher(PoseStamped, "/skypilot/vehicle_pose", SENSOR)
    scans: list[LaserScan] = []
    poses: list[PoseWithCovarianceStamped] = []
    node.create_subscription(LaserScan, "/skypilot/scan", scans.append, SENSOR)
    node.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)

    def step() -> None:
        stamp = node.get_clock().now().to_msg()
        att = QuaternionStamped()
        att.header.stamp, att.quaternion.w = stamp, 1.0
        att_pub.publish(att)
        pose = PoseStamped()
        pose.header.stamp, pose.header.frame_id = stamp, "map"
        pose.pose.position.x, pose.pose.position.y, pose.pose.orientation.w = X, Y, 1.0
        pose_pub.publish(pose)
    return scans, poses, step


def test_the_sensors_run_in_another_process_and_hand_back_their_records(graph, sample_map):
    sensors = FlightProcess.start(_spec(sample_map))
    try:
        assert sensors.process.pid != os.getpid() and sensors.process.is_alive()
        assert sensors.graph.topics["/skypilot/scan"] == "sensor_msgs/msg/LaserScan"
        assert sensors.graph.topics["/skypilot/pose"] == "geometry_msgs/msg/PoseWithCovarianceStamped"
        assert sensors.graph.parameters["radar_localizer"]["initial_x"] == X
        assert sensors.graph.parameters["radar_sim"]["map_yaml"] == str(sample_map)
        scans, poses, step = _feed(graph, sample_map)
        assert graph.wait_for(lambda: len(poses) >= 5, timeout_s=30.0, step=step), (len(scans), len(poses))
        p = poses[-1].pose.pose.position
        assert math.hypot(p.x - X, p.y - Y) < 0.1  # fixed on the map from the child's own scans
        os.kill(sensors.process.pid, signal.SIGINT)  # Ctrl-C reaches the whole process group
        before = len(poses)
        assert graph.wait_for(lambda: len(poses) >= before + 5, timeout_s=30.0, step=step), "SIGINT stopped it"
        sensors.check()
    finally:
        records = sensors.stop()
    assert not sensors.process.is_alive() and sensors.process.exitcode == 0
    assert len(records.fix_log) >= 10 and len(records.cast_poses) >= len(records.fix_log)
    cast = {stamp for stamp, _x, _y in records.cast_poses}
    assert all(stamp in cast for stamp, _x, _y in records.fix_log)  # each fix is of a scan it cast
    assert records.truth_track == []  # no sih_truth without vision


def test_a_dead_flight_process_is_one_clear_error(sample_map):
    sensors = FlightProcess.start(_spec(sample_map))
    os.kill(sensors.process.pid, signal.SIGKILL)
    sensors.process.join(10.0)
    with pytest.raises(FlightProcessError, match=r"the flight process \(radar_sim, radar_localizer\) died "
                                                 r"\(exit code -9\): no scans, no radar fixes"):
        sensors.check()
    assert sensors.stop().fix_log == []  # nothing to hand over, and no hang


def test_a_bad_setting_refuses_the_start_in_one_line_naming_it(sample_map):
    with pytest.raises(FlightProcessError, match=r"refused to start: .*max_rmse_m") as err:
        FlightProcess.start(_spec(sample_map, max_rmse_m=-1.0))
    assert "\n" not in str(err.value)


@pytest.mark.skipif(not can_raise_priority(), reason="raising a priority needs CAP_SYS_NICE (a container's root may lack it)")
def test_every_thread_of_the_flight_process_runs_at_the_priority_it_asked_for(sample_map):
    start = os.getpriority(os.PRIO_PROCESS, 0)
    sensors = FlightProcess.start(_spec(sample_map, Priority("nice", -10)))
    try:
        pid = sensors.process.pid
        tasks = os.listdir(f"/proc/{pid}/task")
        nices = {int(open(f"/proc/{pid}/task/{t}/stat").read().rsplit(")", 1)[1].split()[16]) for t in tasks}
        assert len(tasks) >= 5 and nices == {max(-20, start - 10)}, nices  # DDS's and the executors' threads too
        assert sensors.graph.priority is not None and sensors.graph.priority.granted, sensors.graph.priority
        if AUTOGROUP_ENABLED.exists() and AUTOGROUP_ENABLED.read_text().strip() == "1":
            assert os.getsid(pid) == pid  # a session and so a CPU group of its own (nice counts only inside one)
    finally:
        sensors.stop()
