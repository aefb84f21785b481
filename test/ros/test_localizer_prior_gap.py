"""radar_localizer's prior_after_gap_s (the demo on external vision): the autopilot's estimate,
which there echoes the fixes, does not seed a scan while fixes flow, and does across a gap in
them (SIH s17 s8: 2.2 s without a fix, the fix seeded from the last one locked on one cell off)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rclpy.duration
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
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
A = (1.0, 1.0)  # the start cell's centre


class Feed:
    """The map, the attitude, the autopilot's estimate (``estimate``) and scans of the truth (``truth``),
    all stamped now; ``fixes``: what the localizer published."""

    def __init__(self, graph, sample_map, gap_s: float, start: tuple[float, float] = A, speed: float = 1.0,
                 own_defaults: bool = False) -> None:
        self.grid = load_map(sample_map)
        # own_defaults: the node as its YAML starts it (no prior_topic), only the start and speed given
        tuned = [] if own_defaults else [Parameter("prior_topic", value="vehicle_pose"),
                                         Parameter("prior_after_gap_s", value=gap_s)]
        self.localizer = RadarLocalizerNode(context=graph.context, parameter_overrides=[
            Parameter("initial_x", value=start[0]), Parameter("initial_y", value=start[1]),
            *tuned, Parameter("max_speed_m_s", value=speed)])
        graph.add(self.localizer)
        self.node = graph.node(f"gap_feed_{int(gap_s * 10)}")
        self.node.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(
            occupancy_from_grid(self.grid, Header(frame_id="map")))
        self.att = self.node.create_publisher(QuaternionStamped, "/skypilot/attitude", SENSOR)
        self.est = self.node.create_publisher(PoseStamped, "/skypilot/vehicle_pose", SENSOR)
        self.scan = self.node.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
        self.fixes: list[PoseWithCovarianceStamped] = []
        self.node.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", self.fixes.append, RELIABLE)
        self.truth, self.estimate, self.scans_on, self.estimates_on = start, start, True, True
        self.rng = np.random.default_rng(7)

    def step(self) -> None:
        now = self.node.get_clock().now()
        att = QuaternionStamped()
        att.header.stamp, att.quaternion.w = now.to_msg(), 1.0
        self.att.publish(att)
        if self.estimates_on:
            est = PoseStamped()
            est.header.stamp, est.header.frame_id = now.to_msg(), "map"
            est.pose.position.x, est.pose.position.y, est.pose.orientation.w = *self.estimate, 1.0
            self.est.publish(est)
        if self.scans_on:
            scan = laser_scan_msg(simulate_scan(self.grid, *self.truth, 0.0, RadarModel(noise_std_m=0.02), self.rng))
            scan.header.stamp = now.to_msg()
            self.scan.publish(scan)

    def last(self) -> tuple[float, float]:
        p = self.fixes[-1].pose.pose.position
        return p.x, p.y

    def after(self, seen: int) -> list[tuple[float, float]]:
        return [(f.pose.pose.position.x, f.pose.pose.position.y) for f in self.fixes[seen:]]

    def wait(self, graph, seconds: float) -> None:
        deadline = self.node.get_clock().now() + rclpy.duration.Duration(seconds=seconds)
        graph.wait_for(lambda: self.node.get_clock().now() > deadline, timeout_s=seconds + 5.0, step=self.step)


def _stall(graph, feed: Feed, seconds: float, to: tuple[float, float]) -> None:
    """A stall of the flight process: no scan and no estimate while the vehicle flies to ``to``."""
    feed.scans_on = feed.estimates_on = False
    feed.truth = to
    feed.wait(graph, seconds)


def test_while_fixes_flow_an_estimate_off_by_metres_does_not_seed_them(graph, sample_map):
    feed = Feed(graph, sample_map, gap_s=0.5)
    feed.estimate = (A[0] + 4.0, A[1] + 3.0)  # the echo of a bad moment, 5 m off
    assert graph.wait_for(lambda: len(feed.fixes) >= 5, timeout_s=20.0, step=feed.step), "no fix"
    assert math.dist(feed.last(), A) < 0.1  # seeded from the last fix, not from 5 m off


def test_across_a_gap_the_estimate_seeds_the_first_scan(graph, sample_map):
    feed = Feed(graph, sample_map, gap_s=0.5)
    assert graph.wait_for(lambda: len(feed.fixes) >= 3, timeout_s=20.0, step=feed.step), "no fix"
    feed.scans_on = False  # no scan for 1 s while the vehicle moves 1 m east (the estimate follows)
    b = (A[0] + 1.0, A[1])
    feed.truth = feed.estimate = b
    deadline = feed.node.get_clock().now() + rclpy.duration.Duration(seconds=1.0)
    graph.wait_for(lambda: feed.node.get_clock().now() > deadline, timeout_s=5.0, step=feed.step)
    feed.scans_on, seen = True, len(feed.fixes)
    assert graph.wait_for(lambda: len(feed.fixes) > seen, timeout_s=20.0, step=feed.step), "no fix after the gap"
    assert math.dist(feed.last(), b) < 0.1


def test_across_a_gap_an_estimate_the_vehicle_cannot_have_reached_seeds_nothing(graph, sample_map):
    # SIH s17 s10: at the landing PX4's estimate went 20 m off; every true fix was refused as
    # "20.94 m from the autopilot's estimate", and the localizer never came back
    feed = Feed(graph, sample_map, gap_s=0.5)
    assert graph.wait_for(lambda: len(feed.fixes) >= 3, timeout_s=20.0, step=feed.step), "no fix"
    feed.scans_on = False
    feed.estimate = (A[0] + 15.0, A[1] + 12.0)  # 19 m off; the vehicle has not moved
    deadline = feed.node.get_clock().now() + rclpy.duration.Duration(seconds=1.0)
    graph.wait_for(lambda: feed.node.get_clock().now() > deadline, timeout_s=5.0, step=feed.step)
    feed.scans_on, seen = True, len(feed.fixes)
    assert graph.wait_for(lambda: len(feed.fixes) >= seen + 3, timeout_s=20.0, step=feed.step), "true fixes refused"
    assert math.dist(feed.last(), A) < 0.1


S8_LAST_FIX, S8_TRUTH = (12.58, 18.71), (7.32, 18.90)  # PX4 SIH s18 s8, the bag's last fix and the truth after 2.9 s


def test_after_a_stall_the_scans_that_come_before_the_estimate_wait_for_it(graph, sample_map):
    # s18 s8: a 2.9 s stall; the first scans came before the bridge's next estimate, were seeded
    # from the last fix held 5.3 m behind, and fixed 8 m off at sigma 0.25: PX4 followed it out
    feed = Feed(graph, sample_map, gap_s=0.5, start=S8_LAST_FIX, speed=2.0)
    assert graph.wait_for(lambda: len(feed.fixes) >= 3, timeout_s=20.0, step=feed.step), "no fix"
    _stall(graph, feed, 2.9, S8_TRUTH)
    feed.scans_on, seen = True, len(feed.fixes)  # the scans resume; the estimate not yet
    feed.wait(graph, 0.3)
    feed.estimates_on, feed.estimate = True, (S8_TRUTH[0] + 0.4, S8_TRUTH[1] - 0.3)  # PX4 dead-reckoned 0.5 m off
    assert graph.wait_for(lambda: len(feed.fixes) >= seen + 3, timeout_s=20.0, step=feed.step), "no fix after"
    assert all(math.dist(xy, S8_TRUTH) < 0.15 for xy in feed.after(seen)), feed.after(seen)


# s18 s7's lock: on the east edge the scan at (19.2, 14.04) fits as well one cell south, where the
# last fix is; with no estimate to tell them apart the fix says so and is not published.
# "own-defaults": the YAML's prior_topic "" and prior_after_gap_s 0 (V1, session 19): the first fix
# after a gap was fitted as if fixes flowed, so s18 s7's scan locked one cell south at sigma 0.017 m
# and was published, and the bridge's after-gap reset would make PX4 take it. Now a gap probes the
# scan's aliases whatever seeds it, and the last fix, uncertain at the top speed, cannot pick one.
@pytest.mark.parametrize("gap_s, own_defaults", [(0.5, False), (0.0, True)], ids=["no-estimate", "own-defaults"])
def test_after_a_stall_with_no_estimate_at_all_an_aliased_scan_publishes_nothing(graph, sample_map, gap_s,
                                                                                  own_defaults):
    last, truth = (19.2, 12.0), (19.2, 14.04)
    feed = Feed(graph, sample_map, gap_s=gap_s, start=last, speed=2.0, own_defaults=own_defaults)
    if own_defaults:
        assert feed.localizer.track is None and feed.localizer.prior_after_gap_s == 0.0
    assert graph.wait_for(lambda: len(feed.fixes) >= 3, timeout_s=20.0, step=feed.step), "no fix"
    _stall(graph, feed, 1.4, truth)
    feed.scans_on, seen = True, len(feed.fixes)
    untrusted = feed.localizer.untrusted
    feed.wait(graph, 1.5)
    assert all(math.dist(xy, truth) < 0.15 for xy in feed.after(seen)), feed.after(seen)
    assert feed.localizer.untrusted > untrusted  # the aliased fix was made, and held back
