"""radar_localizer when scans wait: each is seeded with the autopilot's estimate of its own
instant, and a localizer behind on its scans still takes attitude, priors and map updates.

Both were the flaky 6 x 5 mission tests (CI, 2026-12-16): a loaded machine delayed the scans,
the seed was the newest estimate a metre ahead, the fit snapped one 2 m cell along, the mapper
mapped false obstacles from the wrong pose and the trajectory jumped a cell diagonally.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from builtin_interfaces.msg import Time as TimeMsg
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot.grid import GridMap
from skypilot.perception.world import with_obstacles
from skypilot.sim.radar import RadarModel, simulate_scan
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.scans import laser_scan_msg
from skypilot_localization import radar_localizer_node
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from skypilot_msgs.msg import CoverageMap
from spinning import Spinner

pytestmark = pytest.mark.ros


def _field() -> GridMap:
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True  # the e2e mission's field
    obstacles[0, 4] = obstacles[4, 0] = True
    return GridMap(obstacles=obstacles, resolution=2.0)


def _stamp(t: float) -> TimeMsg:
    return TimeMsg(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))


def _occupancy(grid: GridMap) -> OccupancyGrid:
    msg = OccupancyGrid()
    msg.header.frame_id = "map"
    msg.info.width, msg.info.height, msg.info.resolution = grid.width, grid.height, grid.resolution
    msg.info.origin.orientation.w = 1.0
    msg.data = np.where(grid.obstacles, 100, 0).astype(np.int8).ravel().tolist()
    return msg


def _prior(x: float, y: float, t: float) -> PoseStamped:
    msg = PoseStamped()
    msg.header.stamp, msg.header.frame_id = _stamp(t), "map"
    msg.pose.position.x, msg.pose.position.y = x, y
    msg.pose.orientation.w = 1.0
    return msg


def _attitude(t: float) -> QuaternionStamped:
    msg = QuaternionStamped()
    msg.header.stamp = _stamp(t)
    msg.quaternion.w = 1.0  # yaw 0: east
    return msg


@pytest.fixture
def localizer(graph):
    grid = _field()
    node = graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=5.0), Parameter("initial_y", value=1.0),
        Parameter("prior_topic", value="vehicle_pose"), Parameter("max_speed_m_s", value=4.0)]))
    probe = graph.node("timing_probe")
    pubs = {
        "map": probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED),
        "attitude": probe.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR),
        "prior": probe.create_publisher(PoseStamped, "/skypilot/vehicle_pose", SENSOR),
        "scan": probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR),
        "coverage": probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED),
    }
    poses: list[PoseWithCovarianceStamped] = []
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)
    pubs["map"].publish(_occupancy(grid))
    assert graph.wait_for(lambda: node.sdf is not None and node.yaw is not None,
                          step=lambda: pubs["attitude"].publish(_attitude(100.0)))
    return grid, node, pubs, poses


def test_a_scan_that_waited_is_fixed_where_it_was_cast(graph, localizer):
    grid, node, pubs, poses = localizer
    x, y = 5.0, 1.0  # centre of cell (2, 0), flying east at 4 m/s
    # the autopilot's estimates of the next 0.3 s arrive before the scan of t = 100.0 is matched
    for k in range(7):
        t = 100.0 + 0.05 * k
        pubs["attitude"].publish(_attitude(t))
        pubs["prior"].publish(_prior(x + 0.2 * k, y, t))
        graph.wait_for(lambda: False, timeout_s=0.03)  # keep them all (a sensor queue holds 5)
    # all delivered before the scan: the newest (1.2 m ahead) is in the track (re-sent if the
    # best-effort one was lost: a repeated stamp replaces its estimate)
    last = _prior(x + 0.2 * 6, y, 100.3)
    assert graph.wait_for(lambda: node.track.newest is not None and node.track.newest >= 100.3 - 1e-6,
                          timeout_s=10.0, step=lambda: pubs["prior"].publish(last)), node.track.newest
    scan = simulate_scan(grid, x, y, 0.0, RadarModel(beams=72), np.random.default_rng(0))
    msg = laser_scan_msg(scan, stamp=_stamp(100.0))
    assert graph.wait_for(lambda: bool(poses), step=lambda: pubs["scan"].publish(msg))
    fix = poses[0].pose.pose.position
    assert math.hypot(fix.x - x, fix.y - y) < 0.05, (fix.x, fix.y)  # seeded 1.2 m ahead it was 2 m off
    assert poses[0].header.stamp == msg.header.stamp


def test_a_fix_far_from_the_estimate_of_its_instant_is_refused(graph, localizer):
    grid, node, pubs, poses = localizer
    attitude, prior = _attitude(200.0), _prior(5.0, 1.0, 200.0)  # the autopilot says cell (2, 0) ...

    def send() -> None:
        pubs["attitude"].publish(attitude)
        pubs["prior"].publish(prior)

    # both taken before the scan (else it were refused for want of an attitude, not for the fix)
    assert graph.wait_for(lambda: node.track.newest == 200.0 and node.attitudes.newest is not None
                          and node.attitudes.newest.stamp == 200 * 10**9,
                          timeout_s=10.0, step=send), (node.track.newest, node.attitudes.newest)
    scan = simulate_scan(grid, 11.0, 5.0, 0.0, RadarModel(beams=72), np.random.default_rng(1))  # ... the scan is of (5, 2)
    msg = laser_scan_msg(scan, stamp=_stamp(200.0))
    assert graph.wait_for(lambda: node.rejections >= 2, step=lambda: pubs["scan"].publish(msg))
    assert poses == []


def test_a_localizer_behind_on_its_scans_still_takes_priors_and_map_updates(graph, localizer, monkeypatch):
    grid, node, pubs, poses = localizer
    slow = radar_localizer_node.localize

    def localize_slowly(*args, **kwargs):  # a loaded machine: every scan takes 80 ms
        time.sleep(0.08)
        return slow(*args, **kwargs)

    monkeypatch.setattr(radar_localizer_node, "localize", localize_slowly)
    # The nodes spin as mission_demo spins them: one multi-threaded executor.
    graph.executor.remove_node(node)
    executor = MultiThreadedExecutor(num_threads=4, context=graph.context)
    executor.add_node(node)
    spinner = Spinner(executor).start()
    scan = laser_scan_msg(simulate_scan(grid, 5.0, 1.0, 0.0, RadarModel(beams=72), np.random.default_rng(2)))
    blocked = with_obstacles(grid, [(5, 0)])
    coverage = CoverageMap(width=grid.width, height=grid.height, resolution=grid.resolution,
                           obstacles=blocked.obstacles.ravel().tolist(), visit_counts=[0] * (grid.width * grid.height))
    coverage.origin.orientation.w = 1.0
    try:
        t0 = 300.0
        for k in range(40):  # 2 s: scans at 50 Hz (four times what it can match), estimates at 20 Hz
            t = t0 + 0.05 * k
            pubs["attitude"].publish(_attitude(t))
            pubs["prior"].publish(_prior(5.0, 1.0, t))
            if k == 10:
                pubs["coverage"].publish(coverage)  # radar perception found an obstacle at (5, 0)
            for j in range(2):
                scan.header.stamp = _stamp(t + 0.025 * j)
                pubs["scan"].publish(scan)
            graph.wait_for(lambda: False, timeout_s=0.05)  # spins the probe only

        # The scans go on at 50 Hz (the localizer stays behind on them) while we wait for the
        # priors and the map update to be taken: no fixed time, yet a node that took them only
        # once its scan backlog drained never gets there.
        def behind() -> None:
            scan.header.stamp = _stamp(t0 + 0.05 * 39 + 0.025)
            pubs["scan"].publish(scan)

        def taken() -> bool:
            newest = node.track.newest
            return bool(newest is not None and newest >= t0 + 0.05 * 39 - 0.3
                        and node.map_grid is not None and node.map_grid.obstacles[0, 5])

        graph.wait_for(taken, timeout_s=10.0, step=behind)
        newest = node.track.newest
        merged = bool(node.map_grid is not None and node.map_grid.obstacles[0, 5])
        spinner.assert_alive()
    finally:
        spinner.stop()
        executor.shutdown(timeout_sec=2.0)
        graph.executor.add_node(node)
    assert newest is not None and newest >= t0 + 0.05 * 39 - 0.3, newest  # priors kept up
    assert merged  # the perception update reached the SDF while the scans queued
    assert node.fixes > 0


def test_a_prior_stamped_in_the_future_is_refused_and_the_track_goes_on(graph, localizer):
    grid, node, pubs, poses = localizer
    now = node.get_clock().now().nanoseconds * 1e-9
    assert graph.wait_for(lambda: node.rejected.counts.get("priors", 0) >= 1,
                          step=lambda: pubs["prior"].publish(_prior(5.0, 1.0, now + 1e6)))
    assert "in the future" in node.health.message
    assert node.track.newest is None or node.track.newest < now + 10  # the kept history was not pushed out
    t = now + 0.1
    assert graph.wait_for(lambda: node.track.at(t) is not None, step=lambda: pubs["prior"].publish(_prior(5.0, 1.0, t)))
