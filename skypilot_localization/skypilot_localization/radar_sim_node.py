"""radar_sim: stands in for the radar where there is none (simulation, this machine).

Ray-casts the N-beam scan of the paper from the vehicle's reported pose on the field map and
publishes it as sensor_msgs/LaserScan on /skypilot/scan, so that radar_localizer runs on the
same input it gets in flight. Subscribes /skypilot/vehicle_pose (geometry_msgs/PoseStamped,
ENU, from mavlink_bridge; ``pose_topic`` names another, e.g. sim_truth_pose: PX4 SIH's truth) and
/skypilot/map (or loads ``map_yaml``).

The world it scans may differ from the prior map the graph plans on: ``truth_map_yaml`` (a
map file of the world as it is) replaces the map, and ``unmapped_cells`` (flat x, y pairs) adds
obstacles the prior map does not know.

Topic and service names are relative: /skypilot/... is the default namespace; another drone
runs the same node under its own (skypilot_common.names).
"""

from __future__ import annotations

import math
import traceback
from collections import deque

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.time import Time
from sensor_msgs.msg import LaserScan
from skypilot_common import parameters as P
from skypilot_common.geometry import yaw_of
from skypilot_common.maps import grid_from_occupancy
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, SENSOR
from skypilot_common.runner import run_node
from skypilot_common.scans import laser_scan_msg

from skypilot.errors import SkypilotError
from skypilot.grid import GridMap, load_map
from skypilot.perception.world import flat_cells, with_obstacles
from skypilot.sim.radar import RadarModel, simulate_scan

_RADAR = RadarModel()

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("map_yaml", "", "map_server YAML of the field; empty = subscribe to map"),
    P.ParamSpec("rate_hz", 10.0, "scans per second", lo=0.0, hi=1000.0, lo_open=True),
    P.ParamSpec("beams", _RADAR.beams, "beams of one scan (the paper's N)", lo=1, hi=100_000),
    P.ParamSpec("range_max", _RADAR.range_max, "longest return, metres", lo=0.0, hi=1000.0, lo_open=True),
    # 0.02 m and 2 %, not the model's 0 and 0: simulated flights exercise the localizer on imperfect scans
    P.ParamSpec("noise_std_m", 0.02, "range noise (standard deviation)", lo=0.0, hi=10.0),
    P.ParamSpec("dropout", 0.02, "share of beams returned as NaN", lo=0.0, hi=1.0),
    P.ParamSpec("seed", 0, "noise seed: the same flight gives the same scans", lo=0, hi=2**63 - 1),
    P.ParamSpec("truth_map_yaml", "", "the world as it is; empty = the prior map"),
    P.ParamSpec("unmapped_cells", [-1, -1], "obstacles the prior map does not know, added to the world",
                constraints="flat x, y pairs; [-1, -1] = none"),
    # where the scan is cast from: the autopilot's estimate (the bridge's vehicle_pose), or the
    # world's truth where a simulator gives one (sim_truth_pose from sih_truth: PX4 SIH)
    P.ParamSpec("pose_topic", "vehicle_pose", "PoseStamped the scans are cast from: vehicle_pose (the autopilot's "
                "estimate) or sim_truth_pose (SIH's truth, from sih_truth)"),
    *P.LIMIT_SPECS,
)


class RadarSimNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("radar_sim", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        v = P.declare(self, PARAMETERS)  # ValueError naming a bad setting stops the node
        self.limits = P.limits_from(v)
        self.model = RadarModel(beams=v["beams"], range_max=v["range_max"], noise_std_m=v["noise_std_m"],
                                dropout=v["dropout"])
        self.rng = np.random.default_rng(v["seed"])
        rate_hz = v["rate_hz"]
        self.unmapped = flat_cells(v["unmapped_cells"])
        world = v["truth_map_yaml"] or v["map_yaml"]
        self.grid: GridMap | None = self._world(load_map(world, self.limits)) if world else None
        self.pose: PoseStamped | None = None
        self.cast_poses: deque[tuple[int, float, float]] = deque(maxlen=20_000)  # (stamp ns, x, y) of each scan
        self.scan_pub = self.create_publisher(LaserScan, "scan", SENSOR)
        # only the newest pose waits: a radar_sim behind on a loaded machine would cast from a backlog
        # (5 poses of SIH's 25 Hz truth: 0.2 s old) and stamp its scans with that past
        newest = QoSProfile(depth=1, history=SENSOR.history, reliability=SENSOR.reliability, durability=SENSOR.durability)
        self.create_subscription(PoseStamped, v["pose_topic"], self.on_pose, newest)
        if self.grid is None:
            self.create_subscription(OccupancyGrid, "map", self.on_map, LATCHED)
        # a scan is cast as a pose arrives, at most rate_hz (its stamp then is as fresh as the pose:
        # on a loaded machine a timer's phase and wake-up added 0-100 ms before the fix even began);
        # the timer casts a pose that came too soon after the last cast; never a pose twice
        self.period_s = 1.0 / rate_hz
        self.last_cast_s = -float("inf")
        self.create_timer(self.period_s, self.on_timer)

    def on_map(self, msg: OccupancyGrid) -> None:
        try:
            self.grid = self._world(grid_from_occupancy(msg, limits=self.limits))
        except (SkypilotError, MemoryError) as exc:  # refused: the map in force stays
            self.get_logger().error(f"map rejected: {exc}", throttle_duration_sec=2.0)
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback; the map in force stays
            self.get_logger().error(f"map failed: {type(exc).__name__}: {exc}\n{traceback.format_exc()}")

    def _world(self, grid: GridMap) -> GridMap:
        return with_obstacles(grid, self.unmapped) if self.unmapped else grid

    def on_pose(self, msg: PoseStamped) -> None:
        pos, q = msg.pose.position, msg.pose.orientation
        if not all(math.isfinite(v) for v in (pos.x, pos.y, q.x, q.y, q.z, q.w)):
            self.get_logger().warn(f"vehicle pose ignored: not finite ({pos.x}, {pos.y})", throttle_duration_sec=2.0)
            return
        self.pose = msg
        self._cast_if_due()

    def on_timer(self) -> None:
        self._cast_if_due()

    def _cast_if_due(self) -> None:
        now = self.get_clock().now().nanoseconds * 1e-9
        if now - self.last_cast_s < 0.9 * self.period_s or self.grid is None or self.pose is None:
            return
        # one scan a pose: a second scan of the same pose would carry the same stamp, which a bag
        # reads as a second publisher of /skypilot/scan (and the localizer would fix it twice)
        if self.cast_poses and self.cast_poses[-1][0] == Time.from_msg(self.pose.header.stamp).nanoseconds:
            return
        self.last_cast_s = now
        self.cast()

    def cast(self) -> None:
        if self.grid is None or self.pose is None:
            return
        pos = self.pose.pose.position
        try:
            scan = simulate_scan(self.grid, pos.x, pos.y, yaw_of(self.pose.pose.orientation), self.model, self.rng)
        except SkypilotError as exc:  # refused (a pose off the truth map ...): no scan this period
            self.get_logger().error(f"no scan: {exc}", throttle_duration_sec=2.0)
        except Exception as exc:  # noqa: BLE001 - a fault, with its traceback; a simulated sensor never stops the graph
            self.get_logger().error(f"no scan: {type(exc).__name__}: {exc}\n{traceback.format_exc()}",
                                    throttle_duration_sec=2.0)
            return
        # The scan is of the pose it was cast from: carry that pose's stamp, so the localizer
        # pairs it with the attitude of the same instant.
        msg = laser_scan_msg(scan, stamp=self.pose.header.stamp)
        self.cast_poses.append((Time.from_msg(msg.header.stamp).nanoseconds, float(pos.x), float(pos.y)))
        self.scan_pub.publish(msg)


def main(args=None) -> None:
    run_node(RadarSimNode, args)


if __name__ == "__main__":
    main()
