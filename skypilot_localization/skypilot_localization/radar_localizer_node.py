"""radar_localizer: the paper's radar SDF localization as a node.

Subscribes /skypilot/scan (sensor_msgs/LaserScan, sensor QoS), /skypilot/attitude
(geometry_msgs/QuaternionStamped: the autopilot's attitude; only yaw is used, the field is
planar), /skypilot/map (OccupancyGrid, transient local) and /initialpose
(PoseWithCovarianceStamped, as rviz and AMCL use it). Publishes /skypilot/pose
(PoseWithCovarianceStamped, x/y covariance from the solver) and /diagnostics.
A scan that gives no trustworthy fix (too few returns, poor fit, no attitude near its stamp, a
jump beyond ``max_jump_m``) publishes nothing: the last good pose stands and the rejection is
counted and logged. With ``prior_topic`` each scan is seeded with the autopilot's estimate at
the scan's own stamp (kept for ``prior_history_s``): a scan that waited in the queue was cast
where the vehicle was, not where it is now.

Beams that hit obstacles the prior map does not know are outliers against its SDF: they are
left out of the fit and counted (``unmapped_returns`` on /diagnostics). With
``map_update_topic`` (default /skypilot/coverage_map) the localizer also adopts the obstacles
radar perception has added to the coverage map (same size, resolution and origin as the map in
force) and rebuilds its SDF, so those beams fit again.

Topic and service names are relative: /skypilot/... is the default namespace; another drone
runs the same node under its own (skypilot_common.names).
"""

from __future__ import annotations

import math
import threading
from collections import deque

import numpy as np
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.node import Node
from rclpy.time import Time
from sensor_msgs.msg import LaserScan
from skypilot.localization import LocalizationError, MatcherConfig, Scan, ScanError, SignedDistanceField, localize
from skypilot.localization.motion import MotionPrior, PriorTrack
from skypilot.grid import GridMap
from skypilot.validation import check_origin
from skypilot_msgs.msg import CoverageMap
from skypilot_common import params
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.geometry import yaw_of
from skypilot_common.maps import grid_from_occupancy
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR

from skypilot_common.runner import run_node
from skypilot_common.names import node_kwargs
UNKNOWN_VARIANCE = 1e6  # z, roll, pitch, yaw are not estimated here


class RadarLocalizerNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("radar_localizer", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        self.declare_parameter("frame_id", "map")
        self.declare_parameter("initial_x", float("nan"))  # metres ENU; NaN = wait for /initialpose
        self.declare_parameter("initial_y", float("nan"))
        self.declare_parameter("occupied_thresh", 65)
        self.declare_parameter("search_radius_m", 0.5)  # correlative pre-search around the prior
        self.declare_parameter("max_rmse_m", 0.25)
        self.declare_parameter("min_beams", 8)
        self.declare_parameter("min_inlier_ratio", 0.8)  # share of returns that must land on the map
        # Seed each fix from the autopilot's own estimate (PoseStamped, e.g. /skypilot/vehicle_pose
        # from the bridge) at the scan's stamp, as AMCL seeds from odometry; "" = from the last radar fix.
        self.declare_parameter("prior_topic", "")
        self.declare_parameter("prior_history_s", 2.0)  # estimates kept for scans that waited this long
        self.declare_parameter("altitude_m", 0.8)
        self.declare_parameter("max_attitude_skew_s", 0.15)  # scan and attitude stamps must agree
        self.declare_parameter("max_jump_m", 1.5)  # from the autopilot's estimate; radar only: plus max_speed x time since the last fix
        self.declare_parameter("max_speed_m_s", 5.0)  # the vehicle's top speed: predicts and gates
        self.declare_parameter("unmapped_m", 0.5)  # residual above this: a return from something not on the map
        self.declare_parameter("max_unmapped_ratio", 0.6)  # more such returns: no fix
        self.declare_parameter("map_update_topic", "coverage_map")  # "" = the prior map only
        self.limits = params.declare_limits(self)  # max_cells_per_side, max_cells, max_memory_mb
        p = lambda n: self.get_parameter(n).value  # noqa: E731
        num = lambda n, lo, hi, **kw: params.number(self, n, lo, hi, **kw)  # noqa: E731
        self.frame_id = p("frame_id")
        self.config = MatcherConfig(min_beams=params.integer(self, "min_beams", 1, 100_000),
                                    max_rmse_m=num("max_rmse_m", 0.0, 100.0, lo_open=True),
                                    search_radius_m=num("search_radius_m", 0.0, 10.0),
                                    min_inlier_ratio=num("min_inlier_ratio", 0.0, 1.0),
                                    unmapped_m=num("unmapped_m", 0.0, 100.0, lo_open=True),
                                    max_unmapped_ratio=num("max_unmapped_ratio", 0.0, 1.0))
        self.occupied_thresh = params.integer(self, "occupied_thresh", 1, 100)
        self.altitude_m = num("altitude_m", -1000.0, 1000.0)
        self.max_skew_ns = int(num("max_attitude_skew_s", 0.0, 60.0) * 1e9)
        self.motion = MotionPrior(max_speed_m_s=num("max_speed_m_s", 0.0, 100.0, lo_open=True),
                                  max_jump_m=num("max_jump_m", 0.0, 1e4, lo_open=True))
        self.track = PriorTrack(horizon_s=num("prior_history_s", 0.0, 60.0, lo_open=True)) if p("prior_topic") else None
        self.attitudes: deque[tuple[int, float]] = deque(maxlen=50)  # (stamp ns, yaw)
        prior = (float(p("initial_x")), float(p("initial_y")))
        if not all(map(math.isnan, prior)):  # NaN (both) = wait for /initialpose; else a real position
            prior = check_origin("initial_x, initial_y", prior)
        self.prior: tuple[float, float] | None = prior if all(map(math.isfinite, prior)) else None
        self.rejected = params.RejectCounter()
        self.yaw: float | None = None
        self.sdf: SignedDistanceField | None = None
        self.map_grid: GridMap | None = None  # the grid the SDF was built from
        self.prior_grid: GridMap | None = None  # the map as received on /skypilot/map
        self.fixes = self.rejections = 0
        self.unmapped_returns = 0
        self.fix_log: deque[tuple[int, float, float]] = deque(maxlen=20_000)  # (scan stamp ns, x, y) of each fix
        self.health = Health(self)
        waiting = ", ".join(self.resolve_topic_name(t) for t in ("map", "attitude"))
        self.health.set(WARN, f"waiting for {waiting} and a prior pose")

        self.pose_pub = self.create_publisher(PoseWithCovarianceStamped, "pose", RELIABLE)
        # Maps too: a radar-perception update that waits behind the scans leaves the SDF without
        # the obstacle the scans see (the unmapped-obstacle mission stalled in its corner so).
        self.map_inputs = MutuallyExclusiveCallbackGroup()
        self.create_subscription(OccupancyGrid, "map", self.on_map, LATCHED, callback_group=self.map_inputs)
        # Attitude and the autopilot's pose have a group of their own: under a multi-threaded
        # executor a localizer behind on its scans would otherwise never get to them (seen: the
        # newest prior 90 s old), and each scan needs the ones stamped with its own instant.
        self.stamped_inputs = MutuallyExclusiveCallbackGroup()
        self._stamped_lock = threading.Lock()
        self.create_subscription(QuaternionStamped, "attitude", self.on_attitude, SENSOR,
                                 callback_group=self.stamped_inputs)
        self.create_subscription(PoseWithCovarianceStamped, "/initialpose", self.on_initial_pose, RELIABLE)
        self.create_subscription(LaserScan, "scan", self.on_scan, SENSOR)
        if p("prior_topic"):
            self.create_subscription(PoseStamped, p("prior_topic"), self.on_prior, SENSOR,
                                     callback_group=self.stamped_inputs)
        if p("map_update_topic"):
            self.create_subscription(CoverageMap, p("map_update_topic"), self.on_map_update, LATCHED,
                                     callback_group=self.map_inputs)
        self.create_timer(1.0, self.health.publish, callback_group=self.map_inputs)

    def on_map(self, msg: OccupancyGrid) -> None:
        info = msg.info
        try:
            grid = grid_from_occupancy(msg, self.occupied_thresh, self.limits)
            self.sdf = SignedDistanceField.from_grid(grid, limits=self.limits)
            self.map_grid = self.prior_grid = grid
        except Exception as exc:  # noqa: BLE001 - ValueError, MemoryError, ...: the map in force stays
            self.rejected.add("maps")
            self.health.set(ERROR, f"map rejected: {exc}", **self.rejected.values())
            self.get_logger().error(f"map rejected: {exc}", throttle_duration_sec=2.0)
            return
        self.get_logger().info(f"SDF built for a {info.width} x {info.height} map")

    def on_map_update(self, msg: CoverageMap) -> None:
        """Obstacles radar perception added (or lifted): rebuild the SDF when they change."""
        base = self.prior_grid
        if base is None or self.map_grid is None:
            return
        try:
            if (msg.width, msg.height) != (base.width, base.height) or abs(msg.resolution - base.resolution) > 1e-9 \
                    or (msg.origin.position.x, msg.origin.position.y) != base.origin or len(msg.obstacles) != msg.width * msg.height:
                return  # another map's coverage: not ours to merge
            obstacles = np.asarray(msg.obstacles, dtype=bool).reshape(msg.height, msg.width)
            if np.array_equal(obstacles, self.map_grid.obstacles):
                return
            grid = GridMap(obstacles=obstacles, resolution=base.resolution, origin=base.origin)
            self.sdf = SignedDistanceField.from_grid(grid, limits=self.limits)
            self.map_grid = grid
        except Exception as exc:  # noqa: BLE001 - the SDF in force stays
            self._reject_input("map_updates", f"map update rejected: {type(exc).__name__}: {exc}")
            return
        self.get_logger().info(f"SDF rebuilt with {int(obstacles.sum() - base.obstacles.sum())} "
                               "obstacle cell(s) from radar perception")

    def on_attitude(self, msg: QuaternionStamped) -> None:
        yaw = yaw_of(msg.quaternion)
        if math.isfinite(yaw):
            with self._stamped_lock:
                self.yaw = yaw
                self.attitudes.append((Time.from_msg(msg.header.stamp).nanoseconds, yaw))

    def yaw_at(self, stamp_ns: int) -> float | None:
        """The attitude nearest the scan's stamp: a scan taken mid-turn with the heading of
        another instant would fit the map in the wrong place. Unstamped data: the latest."""
        with self._stamped_lock:
            if stamp_ns == 0 or not self.attitudes or self.attitudes[-1][0] == 0:
                return self.yaw
            t, yaw = min(self.attitudes, key=lambda a: abs(a[0] - stamp_ns))
        return yaw if abs(t - stamp_ns) <= self.max_skew_ns else None

    def on_initial_pose(self, msg: PoseWithCovarianceStamped) -> None:
        xy = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        if not all(map(math.isfinite, xy)):
            self._reject_input("initial_poses", f"initial pose is not finite: {xy}")
            return
        self.prior = xy
        self.motion.reset(*self.prior)
        self.get_logger().info(f"prior set to ({self.prior[0]:.2f}, {self.prior[1]:.2f}) m")

    def on_prior(self, msg: PoseStamped) -> None:
        t = Time.from_msg(msg.header.stamp).nanoseconds * 1e-9 or self.get_clock().now().nanoseconds * 1e-9
        xy = (msg.pose.position.x, msg.pose.position.y)
        if not all(map(math.isfinite, xy)):
            self._reject_input("priors", f"prior pose is not finite: {xy}")
            return
        self.prior = xy
        if self.track is not None:
            with self._stamped_lock:
                self.track.add(t, *xy)

    def _seed(self, t: float) -> tuple[tuple[float, float], bool]:
        """Where the scan of instant ``t`` should find the vehicle, and whether that is the
        autopilot's estimate of the same instant (else: predicted from the last radar fix)."""
        with self._stamped_lock:
            at = self.track.at(t) if self.track is not None else None
        if at is not None:
            return at, True
        if not self.motion.known:
            self.motion.reset(*self.prior)
        return self.motion.predict(t), False

    def on_scan(self, msg: LaserScan) -> None:
        if self.sdf is None or self.yaw is None or self.prior is None:
            return
        stamp_ns = Time.from_msg(msg.header.stamp).nanoseconds
        t = stamp_ns * 1e-9 if stamp_ns else self.get_clock().now().nanoseconds * 1e-9
        yaw = self.yaw_at(stamp_ns)
        if yaw is None:
            self._reject("no attitude within max_attitude_skew_s of the scan")
            return
        try:
            scan = Scan(ranges=np.asarray(msg.ranges, dtype=float), angle_min=msg.angle_min,
                        angle_increment=msg.angle_increment, range_min=msg.range_min, range_max=msg.range_max)
            seed, from_autopilot = self._seed(t)
            fix = localize(self.sdf, scan, yaw, seed, self.config)
        except (ScanError, LocalizationError) as exc:
            self._reject(str(exc))
            return
        except Exception as exc:  # noqa: BLE001 - a malformed scan never stops the node
            self._reject(f"{type(exc).__name__}: {exc}")
            return
        if from_autopilot:
            off = math.hypot(fix.x - seed[0], fix.y - seed[1])
            if off > self.motion.max_jump_m:
                self._reject(f"fix ({fix.x:.2f}, {fix.y:.2f}) is {off:.2f} m from the autopilot's estimate at the "
                             f"scan's stamp (max_jump_m {self.motion.max_jump_m:.2f})")
                return
        elif not self.motion.accepts(t, fix.x, fix.y):
            self._reject(f"fix ({fix.x:.2f}, {fix.y:.2f}) is more than {self.motion.allowed_jump(t):.2f} m "
                         "from the last one (max_jump_m + max_speed_m_s x elapsed)")
            return
        self.fixes += 1
        self.unmapped_returns += fix.unmapped
        self.fix_log.append((stamp_ns, fix.x, fix.y))
        self.motion.update(t, fix.x, fix.y)
        self.prior = fix.position
        out = PoseWithCovarianceStamped()
        out.header.stamp = msg.header.stamp
        out.header.frame_id = self.frame_id
        out.pose.pose.position.x, out.pose.pose.position.y = fix.x, fix.y
        out.pose.pose.position.z = self.altitude_m
        out.pose.pose.orientation.z = math.sin(yaw / 2)
        out.pose.pose.orientation.w = math.cos(yaw / 2)
        cov = np.diag([0.0, 0.0] + [UNKNOWN_VARIANCE] * 4)
        cov[:2, :2] = fix.covariance
        out.pose.covariance = cov.ravel().tolist()
        self.pose_pub.publish(out)
        self.health.set(OK, "localizing", fixes=self.fixes, rejections=self.rejections,
                        rmse_m=f"{fix.rmse_m:.3f}", beams=fix.beams, unmapped_returns=self.unmapped_returns)

    def _reject_input(self, what: str, why: str) -> None:
        self.rejected.add(what)
        self.health.set(WARN, why, **self.rejected.values())
        self.get_logger().warn(why, throttle_duration_sec=2.0)

    def _reject(self, why: str) -> None:
        self.rejections += 1
        self.health.set(WARN, f"scan rejected: {why}", fixes=self.fixes, rejections=self.rejections)
        self.get_logger().warn(f"scan rejected: {why}", throttle_duration_sec=2.0)


def main(args=None) -> None:
    run_node(RadarLocalizerNode, args)


if __name__ == "__main__":
    main()
