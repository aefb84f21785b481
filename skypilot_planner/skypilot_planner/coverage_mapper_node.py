"""coverage_mapper: turns the pose stream into the coverage map M_t.

Subscribes /skypilot/pose (PoseWithCovarianceStamped; or, with ``vehicle_pose_topic``, the
autopilot's PoseStamped) and /skypilot/map (OccupancyGrid, transient local). With the ``map_yaml`` parameter it loads a map_server map itself and
publishes it on /skypilot/map (nav2's map_server is the alternative on a full ROS install).
Publishes /skypilot/coverage_map (skypilot_msgs/CoverageMap, transient local) and
/skypilot/coverage_grid (OccupancyGrid: obstacles 100, covered 0, not yet covered -1).
Serves /skypilot/reset_coverage (std_srvs/Trigger).
"""

from __future__ import annotations

from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.node import Node
from skypilot.grid import GridMap, load_map
from skypilot.tracker import CoverageTracker
from skypilot_msgs.msg import CoverageMap
from std_msgs.msg import Header
from std_srvs.srv import Trigger

from skypilot_planner import conversions
from skypilot_common import params
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.maps import grid_from_occupancy, occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR

from skypilot_common.runner import run_node

class CoverageMapperNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("coverage_mapper", **kwargs)
        self.declare_parameter("map_yaml", "")
        self.declare_parameter("frame_id", "map")
        self.declare_parameter("publish_period_s", 1.0)
        # Where positions come from: the radar localizer (default), or the autopilot's own
        # estimate (RTK GNSS outdoors, as in the paper's field flights; an open field gives the
        # radar nothing to fix on): vehicle_pose_topic: /skypilot/vehicle_pose (PoseStamped).
        self.declare_parameter("vehicle_pose_topic", "")
        self.declare_parameter("hysteresis_m", 0.2)  # a new cell counts once the pose is this far inside it
        self.limits = params.declare_limits(self)  # max_cells_per_side, max_cells, max_memory_mb
        self.frame_id = self.get_parameter("frame_id").value
        self.hysteresis_m = params.number(self, "hysteresis_m", 0.0, 100.0)
        publish_period_s = params.number(self, "publish_period_s", 0.0, 3600.0, lo_open=True)
        self.tracker: CoverageTracker | None = None
        self.health = Health(self)
        self.rejected = params.RejectCounter()

        self.map_pub = self.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED)
        self.coverage_pub = self.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED)
        self.grid_pub = self.create_publisher(OccupancyGrid, "/skypilot/coverage_grid", LATCHED)
        vehicle_pose_topic = self.get_parameter("vehicle_pose_topic").value
        if vehicle_pose_topic:
            self.create_subscription(PoseStamped, vehicle_pose_topic, self.on_pose, SENSOR)
        else:
            self.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", self.on_pose, RELIABLE)
        self.create_service(Trigger, "/skypilot/reset_coverage", self.on_reset)
        self.create_timer(publish_period_s, self.on_timer)

        map_yaml = self.get_parameter("map_yaml").value
        if map_yaml:
            grid = load_map(map_yaml, self.limits)  # a bad file fails the start loudly: nothing to map without it
            self.get_logger().info(
                f"loaded {map_yaml}: {grid.width} x {grid.height} cells of {grid.resolution} m, "
                f"{grid.free_count} free"
            )
            self.set_grid(grid)
            self.map_pub.publish(occupancy_from_grid(grid, self.header()))
        else:
            self.create_subscription(OccupancyGrid, "/skypilot/map", self.on_map, LATCHED)
            self.health.set(WARN, "waiting for /skypilot/map")

    def header(self) -> Header:
        return Header(stamp=self.get_clock().now().to_msg(), frame_id=self.frame_id)

    def set_grid(self, grid: GridMap) -> None:
        same = self.tracker is not None and self.tracker.grid.obstacles.shape == grid.obstacles.shape
        trajectory = list(self.tracker.trajectory) if same else []
        self.tracker = CoverageTracker(grid)
        for cell in trajectory:  # a re-published map keeps the flight so far
            self.tracker.update(cell)
        self.health.set(OK, "mapping", free_cells=grid.free_count)
        self.publish_coverage()

    def _rejected(self, what: str, why: str, level=ERROR) -> None:
        """Count a refused message, report it on /diagnostics, log it at most every 2 s."""
        self.rejected.report(self, self.health, what, why, level)

    def on_map(self, msg: OccupancyGrid) -> None:
        try:
            self.set_grid(grid_from_occupancy(msg, limits=self.limits))
        except ValueError as exc:  # the map in force (if any) stays
            self._rejected("maps", f"map rejected: {exc}")
        except Exception as exc:  # noqa: BLE001 - MemoryError and the unforeseen: counted, not fatal
            self._rejected("maps", f"map failed: {type(exc).__name__}: {exc}")

    def on_pose(self, msg: PoseWithCovarianceStamped | PoseStamped) -> None:
        if self.tracker is None:
            return
        pose = msg.pose.pose if isinstance(msg, PoseWithCovarianceStamped) else msg.pose
        try:
            cell = conversions.cell_of_pose(self.tracker.grid, pose)
        except ValueError as exc:
            self.rejected.add("poses")
            self.get_logger().warn(f"pose ignored: {exc}", throttle_duration_sec=5.0)
            return
        if self.tracker.update_position(pose.position.x, pose.position.y, self.hysteresis_m):
            if not self.tracker.grid.is_free(cell):
                self.get_logger().error(f"vehicle reported inside obstacle cell {cell}")
            self.publish_coverage()

    def on_reset(self, _request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        if self.tracker is None:
            response.success, response.message = False, "no map yet"
            return response
        self.tracker.reset()
        self.publish_coverage()
        response.success, response.message = True, "coverage cleared"
        self.get_logger().info("coverage cleared by service call")
        return response

    def publish_coverage(self) -> None:
        if self.tracker is None:
            return
        header = self.header()
        t = self.tracker
        self.coverage_pub.publish(conversions.coverage_map_msg(t.grid, t.coverage, t.trajectory, header))
        self.grid_pub.publish(occupancy_from_grid(t.grid, header, t.coverage.visits))
        metrics = t.metrics()
        if metrics is not None:
            level = WARN if t.obstacle_entries else OK
            self.health.set(level, "mapping", **self.rejected.values(), cr=f"{metrics.coverage_rate:.3f}",
                            dr=f"{metrics.duplicate_rate:.3f}", cells=len(t.trajectory),
                            obstacle_entries=t.obstacle_entries)

    def on_timer(self) -> None:
        self.health.publish()


def main(args=None) -> None:
    run_node(CoverageMapperNode, args)


if __name__ == "__main__":
    main()
