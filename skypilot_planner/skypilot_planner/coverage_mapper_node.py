"""coverage_mapper: turns the pose stream into the coverage map M_t.

Subscribes /skypilot/pose (PoseWithCovarianceStamped; or, with ``vehicle_pose_topic``, the
autopilot's PoseStamped) and /skypilot/map (OccupancyGrid, transient local). With the ``map_yaml`` parameter it loads a map_server map itself and
publishes it on /skypilot/map (nav2's map_server is the alternative on a full ROS install).
Publishes /skypilot/coverage_map (skypilot_msgs/CoverageMap, transient local) and
/skypilot/coverage_grid (OccupancyGrid: obstacles 100, covered 0, not yet covered -1).
Serves /skypilot/reset_coverage (std_srvs/Trigger).

Radar perception (``scan_topic``, default /skypilot/scan): each LaserScan is paired with the
pose of the same instant (the localizer stamps its fix with the scan's stamp) and folded into a
log-odds occupancy grid finer than the coverage cells (``skypilot.perception``); a coverage
cell enough of which is confidently occupied becomes an obstacle of the published CoverageMap
and coverage grid at once, and the detection is logged and reported on /diagnostics. The fine
grid is published on /skypilot/occupancy (OccupancyGrid, 0-100, -1 unknown) every
``occupancy_publish_period_s``. Bad scans change nothing and are counted (``rejected_scans_*``).

Topic and service names are relative: /skypilot/... is the default namespace; another drone
runs the same node under its own (skypilot_common.names).
"""

from __future__ import annotations

import time
from collections import deque
from typing import Any, TypedDict

import numpy as np
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.node import Node
from rclpy.time import Time
from sensor_msgs.msg import LaserScan
from skypilot_common import parameters as P
from skypilot_common import params
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.faults import FaultCounter
from skypilot_common.geometry import yaw_of
from skypilot_common.maps import grid_from_occupancy, occupancy_from_grid, origin_pose
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.runner import run_node
from skypilot_common.sources import SourceWatch, source_specs
from skypilot_msgs.msg import CoverageMap
from std_msgs.msg import Header
from std_srvs.srv import Trigger

from skypilot.errors import SkypilotError
from skypilot.grid import GridMap, load_map
from skypilot.localization.scan import Scan
from skypilot.perception import ObstacleMapper, OccupancyConfig, PromotionConfig, ScanRejected, scan_from_fields
from skypilot.perception.scan_pairing import Pairing, Pose2D, ScanPosePairing
from skypilot.tracker import CoverageTracker
from skypilot_planner import conversions

MAX_INTERPOLATED_TURN_RAD = 0.1  # a scan between two fixes this far apart in heading is not interpolated


_OCC = OccupancyConfig()
_PROMO = PromotionConfig()


class _Range(TypedDict):
    lo: float
    hi: float
    lo_open: bool
    hi_open: bool


_PROBABILITY: _Range = {"lo": 0.0, "hi": 1.0, "lo_open": True, "hi_open": True}
_ORDER = "p_min < free_thresh < 0.5 < occupied_thresh < p_max and p_miss < 0.5 < p_hit"

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("map_yaml", "", "map_server YAML to load and publish on map; empty = subscribe to map"),
    P.ParamSpec("frame_id", "map", "frame of everything published"),
    P.ParamSpec("publish_period_s", 1.0, "period of /diagnostics", lo=0.0, hi=3600.0, lo_open=True),
    # Where positions come from: the radar localizer (default), or the autopilot's own estimate
    # (RTK GNSS outdoors, as in the paper's field flights: an open field gives the radar nothing).
    P.ParamSpec("vehicle_pose_topic", "", "empty: radar fixes on pose; vehicle_pose: the autopilot's own (RTK "
                "GNSS) pose, for open fields where the radar sees too little"),
    P.ParamSpec("hysteresis_m", 0.2, "a new cell counts once the pose is this far inside it (no revisits from "
                "border jitter)", lo=0.0, hi=100.0),
    *P.LIMIT_SPECS,
    # radar perception (docs/perception.md): scans + poses -> log-odds occupancy -> new coverage obstacles
    P.ParamSpec("scan_topic", "scan", "LaserScan to map obstacles from; empty = obstacles only from the map"),
    P.ParamSpec("occupancy_resolution_m", _OCC.resolution_m, "pixel of the log-odds grid; must divide the "
                "coverage cell (2 m: 8 x 8 pixels)", lo=1e-3, hi=100.0),
    P.ParamSpec("p_hit", _OCC.p_hit, "inverse sensor model: P(occupied) where a beam ended", **_PROBABILITY,
                constraints=_ORDER),
    P.ParamSpec("p_miss", _OCC.p_miss, "P(occupied) where a beam crossed", **_PROBABILITY, constraints=_ORDER),
    P.ParamSpec("p_min", _OCC.p_min, "clamping of the log-odds, so a changed world can overturn old evidence",
                **_PROBABILITY, constraints=_ORDER),
    P.ParamSpec("p_max", _OCC.p_max, "upper clamp of the log-odds", **_PROBABILITY, constraints=_ORDER),
    P.ParamSpec("occupied_thresh", _OCC.occupied_thresh, "P above: confidently occupied", **_PROBABILITY,
                constraints=_ORDER),
    P.ParamSpec("free_thresh", _OCC.free_thresh, "P below: confidently free", **_PROBABILITY, constraints=_ORDER),
    P.ParamSpec("no_return_clears", _OCC.no_return_clears, "+inf / max-range beams clear free space out to "
                "range_max (REP-117 no return)"),
    P.ParamSpec("hit_splat", _OCC.hit_splat, "share a hit bilinearly among the 4 pixels round it (fine lidar grids)"),
    P.ParamSpec("min_occupied_pixels", _PROMO.min_occupied_pixels, "confidently occupied pixels that make a "
                "coverage cell an obstacle", lo=1, hi=1_000_000),
    P.ParamSpec("allow_clearing_prior", _PROMO.allow_clearing_prior, "lift a prior-map obstacle seen free "
                "(clear_free_fraction of it confidently free, nothing occupied)"),
    P.ParamSpec("clear_free_fraction", _PROMO.clear_free_fraction, "share of a prior obstacle's pixels seen free "
                "that lifts it (allow_clearing_prior)", lo=0.0, hi=1.0, lo_open=True),
    P.ParamSpec("max_pose_outside_m", _PROMO.max_pose_outside_m, "a scan pose farther than this outside the map "
                "is refused", lo=0.0, hi=1e6),
    P.ParamSpec("max_scan_pose_skew_s", 0.005, "pair a scan with a fix stamped this close, else interpolate "
                f"between the two either side (not across a turn of more than {MAX_INTERPOLATED_TURN_RAD} rad)",
                lo=0.0, hi=60.0),
    P.ParamSpec("occupancy_publish_period_s", 1.0, "period of occupancy (the fine grid)", lo=0.0, hi=3600.0,
                lo_open=True),
    # who may publish each input (docs/deployment.md): a second publisher is an ERROR, its messages ignored
    *source_specs({"pose": ["radar_localizer"], "vehicle_pose": ["mavlink_bridge"], "scan": ["*radar*"]}),
)


class CoverageMapperNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("coverage_mapper", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        v = P.declare(self, PARAMETERS)  # ValueError naming a bad setting stops the node
        self.limits = P.limits_from(v)
        self._set_up_perception(v)
        self.frame_id = v["frame_id"]
        self.hysteresis_m = v["hysteresis_m"]
        publish_period_s = v["publish_period_s"]
        self.tracker: CoverageTracker | None = None
        self.health = Health(self)
        self.rejected = params.RejectCounter()
        self.faults = FaultCounter()
        self.sources = SourceWatch(self, self.health, v)
        map_yaml = v["map_yaml"]
        # a bad file fails the start loudly (nothing to map without it), before any publisher is
        # on the graph: a node that refused to start leaves no stray source of coverage_map behind
        grid = load_map(map_yaml, self.limits) if map_yaml else None

        self.map_pub = self.create_publisher(OccupancyGrid, "map", LATCHED)
        self.coverage_pub = self.create_publisher(CoverageMap, "coverage_map", LATCHED)
        self.grid_pub = self.create_publisher(OccupancyGrid, "coverage_grid", LATCHED)
        vehicle_pose_topic = v["vehicle_pose_topic"]
        if vehicle_pose_topic:
            self.sources.subscribe("vehicle_pose", PoseStamped, vehicle_pose_topic, self.on_pose, SENSOR)
        else:
            self.sources.subscribe("pose", PoseWithCovarianceStamped, "pose", self.on_pose, RELIABLE)
        self.create_service(Trigger, "reset_coverage", self.on_reset)
        self.create_timer(publish_period_s, self.on_timer)
        self.occupancy_pub = self.create_publisher(OccupancyGrid, "occupancy", LATCHED)
        if self.scan_topic:
            self.sources.subscribe("scan", LaserScan, self.scan_topic, self.on_scan, SENSOR)
            self.create_timer(self.occupancy_period_s, self.publish_occupancy)

        if grid is not None:
            self.get_logger().info(
                f"loaded {map_yaml}: {grid.width} x {grid.height} cells of {grid.resolution} m, "
                f"{grid.free_count} free"
            )
            self.set_grid(grid)
            self.map_pub.publish(occupancy_from_grid(grid, self.header()))
        else:
            self.create_subscription(OccupancyGrid, "map", self.on_map, LATCHED)
            self.health.set(WARN, f"waiting for {self.resolve_topic_name('map')}")

    def _set_up_perception(self, v: dict[str, Any]) -> None:
        """Radar perception from its parameters (the core configs check them together)."""
        self.occupancy_config = OccupancyConfig(
            resolution_m=v["occupancy_resolution_m"], p_hit=v["p_hit"], p_miss=v["p_miss"], p_min=v["p_min"],
            p_max=v["p_max"], occupied_thresh=v["occupied_thresh"], free_thresh=v["free_thresh"],
            no_return_clears=v["no_return_clears"], hit_splat=v["hit_splat"]).validate()
        self.promotion = PromotionConfig(
            min_occupied_pixels=v["min_occupied_pixels"], allow_clearing_prior=v["allow_clearing_prior"],
            clear_free_fraction=v["clear_free_fraction"], max_pose_outside_m=v["max_pose_outside_m"]).validate()
        self.scan_topic = str(v["scan_topic"])
        self.occupancy_period_s = v["occupancy_publish_period_s"]
        self.perception: ObstacleMapper | None = None
        self.pairing: ScanPosePairing[Scan] = ScanPosePairing(int(v["max_scan_pose_skew_s"] * 1e9), MAX_INTERPOLATED_TURN_RAD)
        self.scan_seconds: deque[float] = deque(maxlen=2000)  # wall time of each scan callback
        self.detection_log: list[dict] = []  # every cell the radar added, with where the flight stood

    def header(self) -> Header:
        return Header(stamp=self.get_clock().now().to_msg(), frame_id=self.frame_id)

    def set_grid(self, grid: GridMap) -> None:
        old = self.tracker
        trajectory = list(old.trajectory) if old is not None and old.grid.obstacles.shape == grid.obstacles.shape else []
        if self.perception is None or self.perception.prior != grid:  # a new prior: evidence starts afresh
            self.perception = ObstacleMapper(grid, self.occupancy_config, self.promotion, self.limits)
        self.tracker = CoverageTracker(self.perception.grid)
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
        except (SkypilotError, MemoryError) as exc:  # refused (a huge map: memory): the map in force stays
            self._rejected("maps", f"map rejected: {exc}")
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted, the node goes on
            self.faults.report(self, self.health, "maps", exc)

    def on_pose(self, msg: PoseWithCovarianceStamped | PoseStamped) -> None:
        if self.tracker is None:
            return
        pose = msg.pose.pose if isinstance(msg, PoseWithCovarianceStamped) else msg.pose
        try:
            cell = conversions.cell_of_pose(self.tracker.grid, pose)
        except SkypilotError as exc:  # off the map, or not finite
            self.rejected.add("poses")
            self.get_logger().warn(f"pose ignored: {exc}", throttle_duration_sec=5.0)
            return
        self._pose_arrived(Time.from_msg(msg.header.stamp).nanoseconds, pose)
        if self.tracker.update_position(pose.position.x, pose.position.y, self.hysteresis_m):
            if not self.tracker.grid.is_free(cell):
                self.get_logger().error(f"vehicle reported inside obstacle cell {cell}")
            self.publish_coverage()

    # -- radar perception ------------------------------------------------------------------------
    def on_scan(self, msg: LaserScan) -> None:
        started = time.perf_counter()
        try:
            self._scan(msg)
        except Exception as exc:  # noqa: BLE001 - a fault (refusals are counted inside): a scan never stops the mapper
            self.faults.report(self, self.health, "scans", exc)
        self.scan_seconds.append(time.perf_counter() - started)

    def _scan(self, msg: LaserScan) -> None:
        if self.perception is None:
            return
        try:
            scan = scan_from_fields(msg.ranges, msg.angle_min, msg.angle_max, msg.angle_increment,
                                    msg.range_min, msg.range_max)
        except ScanRejected as exc:
            self.perception.reject(exc.reason)
            self._rejected(f"scans_{exc.reason}", str(exc), WARN)
            return
        # paired with the pose of its instant (the localizer stamps its fix with the scan's
        # stamp, so the fix usually comes after the scan: the scan waits for it)
        self._paired(self.perception, self.pairing.add_scan(Time.from_msg(msg.header.stamp).nanoseconds, scan))

    def _pose_arrived(self, stamp: int, pose) -> None:
        if self.perception is None:
            return
        xy_yaw = Pose2D(float(pose.position.x), float(pose.position.y), yaw_of(pose.orientation))
        self._paired(self.perception, self.pairing.add_pose(stamp, xy_yaw))

    def _paired(self, perception: ObstacleMapper, pairing: Pairing[Scan]) -> None:
        """Map the scans that found their pose; count those that never will."""
        for _ in range(pairing.unposed):
            perception.reject("unposed")
            self.rejected.add("scans_unposed")
        for p in pairing.paired:
            self._integrate(perception, p.scan, p.stamp, p.pose)

    def _integrate(self, perception: ObstacleMapper, scan: Scan, stamp: int, pose: Pose2D) -> None:
        x, y, yaw = pose
        try:
            update = perception.integrate(scan, x, y, yaw, stamp * 1e-9)
        except ScanRejected as exc:
            self._rejected(f"scans_{exc.reason}", str(exc), WARN)
            return
        if not update.changed:
            return
        events = {e.cell: e for e in perception.detections[-(len(update.new) + len(update.released)):]}
        for cell in update.new:
            event = events[cell]
            # where the flight stood when the map changed: "detected before the vehicle was next to it"
            self.detection_log.append({"cell": list(cell), "distance_m": round(event.distance_m, 3),
                                       "pose": [round(v, 3) for v in event.pose], "stamp": event.stamp,
                                       "trajectory_len": len(self.tracker.trajectory) if self.tracker else 0})
            self.get_logger().warn(f"obstacle detected at cell {cell}, not on the prior map "
                                   f"({event.distance_m:.1f} m from the vehicle)")
        for cell in update.released:
            self.get_logger().info(f"cell {cell} no longer an obstacle (free evidence)")
        if self.tracker is not None:
            self.tracker.grid = perception.grid  # the flight so far stands; obstacles change
        self.publish_coverage()
        self.health.publish()  # detections are news: report them now, not at the next period

    def perception_values(self) -> dict[str, object]:
        if self.perception is None:
            return {}
        m = self.perception
        detected = sorted(m.detected)
        values: dict[str, object] = {"scans_integrated": m.scans, "bad_scans": sum(m.rejected.values()),
                                     "detections": len(detected),
                                     "detected_cells": " ".join(f"({x},{y})" for x, y in detected) or "none"}
        if self.scan_seconds:
            ms = np.asarray(self.scan_seconds) * 1e3
            values["scan_ms_p50"], values["scan_ms_max"] = f"{np.median(ms):.2f}", f"{ms.max():.2f}"
        return values

    def publish_occupancy(self) -> None:
        if self.perception is None:
            return
        occ = self.perception.occupancy
        msg = OccupancyGrid()
        msg.header = self.header()
        msg.info.resolution = float(occ.resolution)
        msg.info.width, msg.info.height = occ.width, occ.height
        msg.info.origin = origin_pose(self.perception.prior)
        msg.data = occ.to_percent().ravel().tolist()
        self.occupancy_pub.publish(msg)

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
                            obstacle_entries=t.obstacle_entries, **self.perception_values())
        else:
            self.health.update(**self.perception_values())

    def on_timer(self) -> None:
        self.health.update(**self.perception_values())
        self.health.publish()


def main(args=None) -> None:
    run_node(CoverageMapperNode, args)


if __name__ == "__main__":
    main()
