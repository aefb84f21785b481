"""radar_sim: stands in for the radar where there is none (simulation, this machine).

Ray-casts the N-beam scan of the paper from the vehicle's reported pose on the field map and
publishes it as sensor_msgs/LaserScan on /skypilot/scan, so that radar_localizer runs on the
same input it gets in flight. Subscribes /skypilot/vehicle_pose (geometry_msgs/PoseStamped,
ENU, from mavlink_bridge) and /skypilot/map (or loads ``map_yaml``).
"""

from __future__ import annotations

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.node import Node
from sensor_msgs.msg import LaserScan
from skypilot.grid import GridMap, load_map
from skypilot.sim.radar import RadarModel, simulate_scan
from skypilot_common.geometry import yaw_of
from skypilot_common.maps import grid_from_occupancy
from skypilot_common.scans import laser_scan_msg
from skypilot_common.qos import LATCHED, SENSOR

from skypilot_common.runner import run_node

class RadarSimNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("radar_sim", **kwargs)
        self.declare_parameter("map_yaml", "")
        self.declare_parameter("rate_hz", 10.0)
        self.declare_parameter("beams", 72)
        self.declare_parameter("range_max", 20.0)
        self.declare_parameter("noise_std_m", 0.02)
        self.declare_parameter("dropout", 0.02)  # share of beams returned as NaN
        self.declare_parameter("seed", 0)
        p = lambda n: self.get_parameter(n).value  # noqa: E731
        self.model = RadarModel(beams=int(p("beams")), range_max=float(p("range_max")),
                                noise_std_m=float(p("noise_std_m")), dropout=float(p("dropout")))
        self.rng = np.random.default_rng(int(p("seed")))
        self.grid: GridMap | None = load_map(p("map_yaml")) if p("map_yaml") else None
        self.pose: PoseStamped | None = None
        self.scan_pub = self.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
        self.create_subscription(PoseStamped, "/skypilot/vehicle_pose", self.on_pose, SENSOR)
        if self.grid is None:
            self.create_subscription(OccupancyGrid, "/skypilot/map", self.on_map, LATCHED)
        self.create_timer(1.0 / float(p("rate_hz")), self.on_timer)

    def on_map(self, msg: OccupancyGrid) -> None:
        try:
            self.grid = grid_from_occupancy(msg)
        except ValueError as exc:
            self.get_logger().error(f"map rejected: {exc}")

    def on_pose(self, msg: PoseStamped) -> None:
        self.pose = msg

    def on_timer(self) -> None:
        if self.grid is None or self.pose is None:
            return
        pos = self.pose.pose.position
        scan = simulate_scan(self.grid, pos.x, pos.y, yaw_of(self.pose.pose.orientation), self.model, self.rng)
        # The scan is of the pose it was cast from: carry that pose's stamp, so the localizer
        # pairs it with the attitude of the same instant.
        msg = laser_scan_msg(scan, stamp=self.pose.header.stamp)
        self.scan_pub.publish(msg)


def main(args=None) -> None:
    run_node(RadarSimNode, args)


if __name__ == "__main__":
    main()
