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

import dataclasses
import math
import threading
from collections import deque

import numpy as np
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, QuaternionStamped
from nav_msgs.msg import OccupancyGrid
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.time import Time
from sensor_msgs.msg import LaserScan
from skypilot_common import parameters as P
from skypilot_common import params
from skypilot_common.diagnostics import ERROR, OK, WARN, Health
from skypilot_common.faults import FaultCounter
from skypilot_common.geometry import yaw_of
from skypilot_common.maps import grid_from_occupancy
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.runner import run_node
from skypilot_common.sources import SourceWatch, source_specs
from skypilot_msgs.msg import CoverageMap

from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.grid import GridMap
from skypilot.localization import LocalizationError, MatcherConfig, Scan, ScanError, SignedDistanceField, localize
from skypilot.localization.aliases import resolve
from skypilot.localization.motion import MotionPrior, PriorTrack
from skypilot.localization.relock import relock_radius, relock_search
from skypilot.localization.seeding import GAP_S, Seed, SeedPolicy
from skypilot.localization.stamped_history import StampedHistory
from skypilot.validation import check_origin

UNKNOWN_VARIANCE = 1e6  # z, roll, pitch, yaw are not estimated here
SEARCH_SEED_SKEW_NS = 1_000_000_000  # with yaw_search_deg: how old an attitude may still seed the search
_MATCH = MatcherConfig()
_MOTION = MotionPrior()

PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("frame_id", "map", "frame of the published pose"),
    P.ParamSpec("initial_x", float("nan"), "metres ENU of the first prior; NaN = wait for /initialpose",
                constraints="finite, or NaN with initial_y NaN"),
    P.ParamSpec("initial_y", float("nan"), "metres ENU of the first prior; NaN = wait for /initialpose",
                constraints="finite, or NaN with initial_x NaN"),
    P.ParamSpec("occupied_thresh", 65, "OccupancyGrid values at least this (or -1) are obstacles", lo=1, hi=100),
    # 0.5, not the matcher's 0 (off): in flight a plain fit that fails gets a correlative search (as before)
    P.ParamSpec("search_radius_m", 0.5, "correlative search around the prior when the plain fit fails",
                lo=0.0, hi=10.0),
    P.ParamSpec("max_rmse_m", _MATCH.max_rmse_m, "a fix that fits the map worse than this is rejected",
                lo=0.0, hi=100.0, lo_open=True),
    P.ParamSpec("min_beams", _MATCH.min_beams, "fewer valid returns: no fix", lo=1, hi=100_000),
    # 0.8, not the matcher's 0.5: the node has always flown with this stricter gate (kept, not re-tuned)
    P.ParamSpec("min_inlier_ratio", 0.8, "share of the returns that must land on the map", lo=0.0, hi=1.0),
    # Seed each fix from the autopilot's own estimate (PoseStamped, e.g. vehicle_pose from the
    # bridge) at the scan's stamp, as AMCL seeds from odometry; "" = from the last radar fix.
    P.ParamSpec("prior_topic", "", "empty = seed from the last fix; vehicle_pose = the autopilot's estimate at the "
                "scan's stamp, interpolated"),
    # On external vision the autopilot's estimate is the fixes' own echo, but across a gap in
    # them it is its IMU's: SIH s17 s8, 2.2 s without a fix while the vehicle flew 2 m, PX4's
    # estimate stayed within 0.34 m of the truth, the fix seeded from the last one locked on the
    # map one cell off (sigma 0.05) and PX4 followed it
    P.ParamSpec("prior_after_gap_s", 0.0, "with prior_topic: 0 = the autopilot's estimate seeds every scan; > 0 = "
                "only a scan this long after the last fix (else the last fix does)", lo=0.0, hi=60.0),
    P.ParamSpec("prior_history_s", PriorTrack().horizon_s, "autopilot estimates kept, so a scan that waited in the "
                "queue is seeded where it was cast", lo=0.0, hi=60.0, lo_open=True),
    P.ParamSpec("altitude_m", 0.8, "z of the published pose (the field is planar)", lo=-1000.0, hi=1000.0),
    P.ParamSpec("max_attitude_skew_s", 0.15, "the attitude stamped nearest the scan is used; none this close "
                "rejects the scan", lo=0.0, hi=60.0),
    P.ParamSpec("max_jump_m", _MOTION.max_jump_m, "a fix farther than this from the autopilot's estimate is rejected "
                "(radar only: plus max_speed_m_s x the time since the last fix)", lo=0.0, hi=1e4, lo_open=True),
    P.ParamSpec("max_speed_m_s", _MOTION.max_speed_m_s, "the vehicle's top speed: predicts the prior and gates "
                "fixes", lo=0.0, hi=100.0, lo_open=True),
    P.ParamSpec("unmapped_m", _MATCH.unmapped_m, "a return this far inside the map's free space hit something "
                "unmapped and is left out of the fit", lo=0.0, hi=100.0, lo_open=True),
    P.ParamSpec("max_unmapped_ratio", _MATCH.max_unmapped_ratio, "more unmapped returns than this share of the "
                "scan: no fix", lo=0.0, hi=1.0),
    P.ParamSpec("map_update_topic", "coverage_map", "obstacles radar perception adds to this CoverageMap join the "
                "distance field; empty = the prior map only"),
    # 0: the autopilot's yaw is taken as it is. On PX4 SIH with GNSS off its heading was 13-16 deg
    # off around arming (docs/px4_mission_mode.md): fitted with it, fixes were 0.65-0.93 m off and
    # passed every gate. > 0: the heading that fits the map best within this of the autopilot's.
    P.ParamSpec("yaw_search_deg", 0.0, "fit headings within this of the autopilot's yaw and keep the best "
                "(published as the pose's yaw; a scan with no attitude within max_attitude_skew_s then takes the "
                "nearest within 1 s); 0 = the autopilot's yaw as it is", lo=0.0, hi=45.0),
    # 5 (the sensor profile's): every scan is fitted in turn. 1: only the newest waiting scan is,
    # so a localizer behind (a loaded machine) never fits a backlog: PX4 fuses its pose as of now
    P.ParamSpec("scan_queue_depth", 5, "scans kept waiting for the localizer; 1 = only the newest", lo=1, hi=100),
    # The published covariance is the fit's own (skypilot.localization.scan_matcher.fit_covariance:
    # heading and misfit included); a fix looser than this is not published: the bridge fuses every
    # pose it gets into PX4 (it drops above its vision_max_sigma_m, 0.3 m), a corner fix 0.7 m off said 0.05
    P.ParamSpec("max_sigma_m", 0.3, "a fix whose covariance's largest sigma exceeds this is not published "
                "(untrusted_fixes on /diagnostics); 0 = publish every fix", lo=0.0, hi=1e4),
    P.ParamSpec("initial_pose_margin_m", 1.0, "an /initialpose farther than this outside the map is refused "
                "(counted on /diagnostics; localization goes on from the pose in force)", lo=0.0, hi=1e4),
    *P.LIMIT_SPECS,
    # who may publish each input (docs/deployment.md): a second publisher is an ERROR, its messages ignored
    *source_specs({"scan": ["*radar*"], "attitude": ["mavlink_bridge"], "vehicle_pose": ["mavlink_bridge"],
                   "coverage_map": ["coverage_mapper"]}, operators=True),
)


class RadarLocalizerNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("radar_localizer", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        v = P.declare(self, PARAMETERS)  # ValueError naming a bad setting stops the node
        self.limits = P.limits_from(v)
        self.frame_id = v["frame_id"]
        self.config = MatcherConfig(min_beams=v["min_beams"], max_rmse_m=v["max_rmse_m"],
                                    search_radius_m=v["search_radius_m"], min_inlier_ratio=v["min_inlier_ratio"],
                                    unmapped_m=v["unmapped_m"], max_unmapped_ratio=v["max_unmapped_ratio"])
        self.occupied_thresh = v["occupied_thresh"]
        self.altitude_m = v["altitude_m"]
        self.max_skew_ns = int(v["max_attitude_skew_s"] * 1e9)
        self.yaw_search = math.radians(v["yaw_search_deg"])
        # with a search the attitude only seeds it: an older one (the bridge's stream stalled for
        # 0.35-0.9 s on SIH, s17 s5, and every scan was rejected until PX4 went blind) still does
        self.seed_skew_ns = max(self.max_skew_ns, SEARCH_SEED_SKEW_NS) if self.yaw_search > 0 else self.max_skew_ns
        self.yaw_offset = 0.0  # the heading correction tracked (yaw_search_deg)
        self.motion = MotionPrior(max_speed_m_s=v["max_speed_m_s"], max_jump_m=v["max_jump_m"])
        self.track = PriorTrack(horizon_s=v["prior_history_s"]) if v["prior_topic"] else None
        self.prior_after_gap_s = v["prior_after_gap_s"]
        self.seeds = SeedPolicy(self.motion, self.prior_after_gap_s, with_track=self.track is not None)
        self.attitudes: StampedHistory[float] = StampedHistory(max_len=50)  # yaw by stamp (ns)
        self._attitude_unstamped = False  # the latest attitude came unstamped: use it as it is
        prior = (float(v["initial_x"]), float(v["initial_y"]))
        if not all(map(math.isnan, prior)):  # NaN (both) = wait for /initialpose; else a real position
            prior = check_origin("initial_x, initial_y", prior)
        self.prior: tuple[float, float] | None = prior if all(map(math.isfinite, prior)) else None
        self.rejected = params.RejectCounter()
        self.faults = FaultCounter()
        self.yaw: float | None = None
        self.sdf: SignedDistanceField | None = None
        self.map_grid: GridMap | None = None  # the grid the SDF was built from
        self.prior_grid: GridMap | None = None  # the map as received on /skypilot/map
        self.fixes = self.rejections = self.untrusted = 0
        self.max_sigma_m = v["max_sigma_m"]
        self.unmapped_returns = 0
        self.fix_log: deque[tuple[int, float, float]] = deque(maxlen=20_000)  # (scan stamp ns, x, y) of each fix
        self.health = Health(self)
        waiting = ", ".join(self.resolve_topic_name(t) for t in ("map", "attitude"))
        self.health.set(WARN, f"waiting for {waiting} and a prior pose")
        self.initial_pose_margin_m = v["initial_pose_margin_m"]
        self.sources = SourceWatch(self, self.health, v)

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
        self.sources.subscribe("attitude", QuaternionStamped, "attitude", self.on_attitude, SENSOR,
                               callback_group=self.stamped_inputs)
        self.sources.subscribe("initialpose", PoseWithCovarianceStamped, "/initialpose", self.on_initial_pose,
                               RELIABLE, operators=True)
        scan_qos = SENSOR if v["scan_queue_depth"] == SENSOR.depth else QoSProfile(
            depth=v["scan_queue_depth"], history=SENSOR.history, reliability=SENSOR.reliability,
            durability=SENSOR.durability)
        self.sources.subscribe("scan", LaserScan, "scan", self.on_scan, scan_qos)
        if v["prior_topic"]:
            self.sources.subscribe("vehicle_pose", PoseStamped, v["prior_topic"], self.on_prior, SENSOR,
                                   callback_group=self.stamped_inputs)
        if v["map_update_topic"]:
            self.sources.subscribe("coverage_map", CoverageMap, v["map_update_topic"], self.on_map_update, LATCHED,
                                   callback_group=self.map_inputs)
        self.create_timer(1.0, self.health.publish, callback_group=self.map_inputs)

    def on_map(self, msg: OccupancyGrid) -> None:
        info = msg.info
        try:
            grid = grid_from_occupancy(msg, self.occupied_thresh, self.limits)
            self.sdf = SignedDistanceField.from_grid(grid, limits=self.limits)
            self.map_grid = self.prior_grid = grid
        except (SkypilotError, MemoryError) as exc:  # refused (a huge map: memory): the map in force stays
            self.rejected.add("maps")
            self.health.set(ERROR, f"map rejected: {exc}", **self.rejected.values())
            self.get_logger().error(f"map rejected: {exc}", throttle_duration_sec=2.0)
            return
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted; the map in force stays
            self.faults.report(self, self.health, "maps", exc)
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
        except (SkypilotError, MemoryError) as exc:  # the SDF in force stays
            self._reject_input("map_updates", f"map update rejected: {type(exc).__name__}: {exc}")
            return
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted; the SDF in force stays
            self.faults.report(self, self.health, "map_updates", exc)
            return
        self.get_logger().info(f"SDF rebuilt with {int(obstacles.sum() - base.obstacles.sum())} "
                               "obstacle cell(s) from radar perception")

    def on_attitude(self, msg: QuaternionStamped) -> None:
        yaw = yaw_of(msg.quaternion)
        if math.isfinite(yaw):
            stamp = Time.from_msg(msg.header.stamp).nanoseconds
            with self._stamped_lock:
                self.yaw, self._attitude_unstamped = yaw, stamp == 0
                self.attitudes.add(stamp, yaw)

    def yaw_at(self, stamp_ns: int) -> float | None:
        """The attitude nearest the scan's stamp: a scan taken mid-turn with the heading of
        another instant would fit the map in the wrong place. Unstamped data: the latest."""
        with self._stamped_lock:
            if stamp_ns == 0 or not self.attitudes or self._attitude_unstamped:
                return self.yaw
            near = self.attitudes.nearest(stamp_ns, self.seed_skew_ns)
        return near.value if near is not None else None

    def on_initial_pose(self, msg: PoseWithCovarianceStamped) -> None:
        xy = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        if not all(map(math.isfinite, xy)):
            self._reject_input("initial_poses", f"initial pose is not finite: {xy}")
            return
        off = self._off_map(xy)
        if off:
            self._reject_input("initial_poses", f"initial pose refused: {off}; the pose in force stands")
            return
        self.prior = xy
        self.motion.reset(*self.prior)
        self.get_logger().info(f"prior set to ({self.prior[0]:.2f}, {self.prior[1]:.2f}) m")

    def _off_map(self, xy: tuple[float, float]) -> str:
        """Why ``xy`` cannot be where the vehicle is ("" if it can): off the map by more than
        ``initial_pose_margin_m``, or no map yet to tell (a pose far off the field would leave
        the localizer seeding every scan there: no fix until another initial pose came)."""
        grid = self.prior_grid
        if grid is None:
            return f"({xy[0]:g}, {xy[1]:g}) m cannot be checked: no map yet"
        (x0, y0), m = grid.origin, self.initial_pose_margin_m
        x1, y1 = x0 + grid.width * grid.resolution, y0 + grid.height * grid.resolution
        if x0 - m <= xy[0] <= x1 + m and y0 - m <= xy[1] <= y1 + m:
            return ""
        return (f"({xy[0]:g}, {xy[1]:g}) m is off the map [{x0:g}, {x1:g}] x [{y0:g}, {y1:g}] m "
                f"by more than initial_pose_margin_m {m:g}")

    def on_prior(self, msg: PoseStamped) -> None:
        t = Time.from_msg(msg.header.stamp).nanoseconds * 1e-9 or self.get_clock().now().nanoseconds * 1e-9
        xy = (msg.pose.position.x, msg.pose.position.y)
        if not all(map(math.isfinite, xy)):
            self._reject_input("priors", f"prior pose is not finite: {xy}")
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        if self.track is not None and now > 0 and t > now + self.track.horizon_s:  # now 0: sim time before /clock
            # One estimate stamped in the future would push every true one out of the kept
            # history (the horizon counts back from the newest): refuse it, count it.
            self._reject_input("priors", f"prior pose stamped {t - now:.1f} s in the future")
            return
        if self.prior_after_gap_s <= 0:  # else it only seeds a scan after a gap, from the track
            self.prior = xy
        if self.track is not None:
            with self._stamped_lock:
                self.track.add(t, *xy)

    def _seed(self, t: float, prior: tuple[float, float]) -> Seed:
        """Where the scan of instant ``t`` should find the vehicle (``SeedPolicy``: the autopilot's
        estimate of the instant, or the last fix's prediction; after a gap, the estimate once it came)."""
        with self._stamped_lock:
            at = self.track.at(t) if self.track is not None else None
        return self.seeds.seed(t, prior, at)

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
            seed = self._seed(t, self.prior)
            # after a gap the scan may fit as well a cell away (a straight wall): probe, let the seed's reference decide
            config = dataclasses.replace(self.config, alias_step_m=self.map_grid.resolution) \
                if seed.after_gap and self.map_grid is not None else self.config
            since = self.motion.since(t) if self.motion.known else 0.0  # no fix this long: relock (relock.py, s21 m7)
            fix, yaw = self._localize(scan, yaw, seed.xy, config, since if self.fixes and since > GAP_S else 0.0)
            best = resolve(fix.position, fix.covariance, fix.aliases, seed.reference, seed.sigma_m)
        except (ScanError, LocalizationError, RefusedInputError) as exc:
            self._reject(str(exc))
            return
        except Exception as exc:  # noqa: BLE001 - a fault: logged with its traceback, counted; the node goes on
            self.faults.report(self, self.health, "scans", exc)
            return
        x, y = best.position
        if seed.from_autopilot:
            off = math.hypot(x - seed.xy[0], y - seed.xy[1])
            if off > self.motion.max_jump_m:
                self._reject(f"fix ({x:.2f}, {y:.2f}) is {off:.2f} m from the autopilot's estimate at the "
                             f"scan's stamp (max_jump_m {self.motion.max_jump_m:.2f})")
                return
        elif not self.motion.accepts(t, x, y):
            self._reject(f"fix ({x:.2f}, {y:.2f}) is more than {self.motion.allowed_jump(t):.2f} m "
                         "from the last one (max_jump_m + max_speed_m_s x elapsed)")
            return
        sigma = math.sqrt(max(0.0, float(np.max(np.linalg.eigvalsh(best.covariance)))))
        if self.max_sigma_m > 0 and not sigma <= self.max_sigma_m:
            self._untrusted(x, y, sigma, len(fix.aliases))
            return
        if best.alias:
            self.get_logger().info(f"after a gap the scan fits at ({fix.x:.2f}, {fix.y:.2f}) and ({x:.2f}, {y:.2f}) m; "
                                   f"the autopilot's estimate picks the latter (weight {best.weight:.2f})")
        self.fixes += 1
        self.seeds.fixed()
        self.unmapped_returns += fix.unmapped
        self.fix_log.append((stamp_ns, x, y))
        self.motion.update(t, x, y)
        self.prior = best.position
        out = PoseWithCovarianceStamped()
        out.header.stamp = msg.header.stamp
        out.header.frame_id = self.frame_id
        out.pose.pose.position.x, out.pose.pose.position.y = x, y
        out.pose.pose.position.z = self.altitude_m
        out.pose.pose.orientation.z = math.sin(yaw / 2)
        out.pose.pose.orientation.w = math.cos(yaw / 2)
        cov = np.diag([0.0, 0.0] + [UNKNOWN_VARIANCE] * 4)
        cov[:2, :2] = best.covariance
        out.pose.covariance = cov.ravel().tolist()
        self.pose_pub.publish(out)
        if self.fixes > 1 and since > GAP_S:  # a relock's fix (relock.py): in the flight's log
            self.get_logger().info(f"relocked after {since:.2f} s without a fix at ({x:.2f}, {y:.2f}) m, heading "
                                   f"correction {math.degrees(self.yaw_offset):.1f} deg")
        self.health.set(OK, "localizing", fixes=self.fixes, rejections=self.rejections, untrusted_fixes=self.untrusted,
                        rmse_m=f"{fix.rmse_m:.3f}", sigma_m=f"{sigma:.3f}", beams=fix.beams,
                        unmapped_returns=self.unmapped_returns)

    def _localize(self, scan: Scan, yaw: float, seed: tuple[float, float], config: MatcherConfig, lost_s: float = 0.0):
        """The fix and the heading it was fitted with: the autopilot's yaw, or (``yaw_search_deg``)
        the autopilot's yaw plus a tracked correction. The first fix scores the whole window every
        2 deg; each later one scores headings within 3 deg of the last correction (beams to the map's faces at the seed, every 0.5 deg; then within
        1 deg at the fix, every 0.25 deg) and fits at the best; the correction follows the
        autopilot's heading error (it drifts, 13-16 deg within seconds on PX4 SIH at arming) but
        never jumps to a heading that only a symmetry of the field makes fit. ``lost_s`` > 0 (no fix for
        that long): relock, heading over the whole window and position over a radius growing with it."""
        assert self.sdf is not None
        if lost_s > 0:
            whole = [math.radians(d) for d in np.arange(-math.degrees(self.yaw_search), math.degrees(self.yaw_search)
                                                        + 1e-9, 2.0)] if self.yaw_search > 0 else [0.0]
            self.yaw_offset, seed = relock_search(self.sdf, scan, yaw, seed, whole,
                                                  relock_radius(config.search_radius_m, lost_s), config.inlier_m)
        if self.yaw_search <= 0:
            return localize(self.sdf, scan, yaw, seed, config), yaw

        def window(centre: float, half_deg: float, step_deg: float) -> list[float]:
            n = int(round(half_deg / step_deg))
            offsets = (centre + math.radians(k * step_deg) for k in range(-n, n + 1))
            return [o for o in offsets if abs(o) <= self.yaw_search + 1e-9] or [centre]
        # the first fix searches the whole window; later ones track the correction
        first = self.fixes == 0
        coarse = self._best_offset(scan, yaw, seed, window(0.0, math.degrees(self.yaw_search), 2.0) if first
                                   else window(self.yaw_offset, 1.0 if lost_s else 3.0, 0.5))
        fix = localize(self.sdf, scan, yaw + coarse, seed, config)
        fine = self._best_offset(scan, yaw, fix.position, window(coarse, 1.0, 0.25))
        if fine != coarse:
            fix = localize(self.sdf, scan, yaw + fine, fix.position, config)
        self.yaw_offset = fine
        return fix, yaw + fine

    def _best_offset(self, scan: Scan, yaw: float, at: tuple[float, float], offsets: list[float]) -> float:
        """The heading offset whose scan endpoints, placed at ``at``, lie nearest the map's faces
        (each beam counted at most the inlier band, so a beam into open space does not decide)."""
        sdf = self.sdf
        assert sdf is not None
        band = self.config.inlier_m

        def cost(off: float) -> float:
            pts = scan.endpoints(yaw + off)
            return float(np.sum(np.minimum(np.abs(sdf(pts + np.asarray(at))), band))) if len(pts) else 0.0
        return min(offsets, key=cost)

    def _reject_input(self, what: str, why: str) -> None:
        self.rejected.add(what)
        self.health.set(WARN, why, **self.rejected.values())
        self.get_logger().warn(why, throttle_duration_sec=2.0)

    def _untrusted(self, x: float, y: float, sigma: float, aliases: int = 0) -> None:
        """A fix the scan cannot support (it sees one side: a corner, an edge; or it fits as well a
        cell away and nothing tells which): not published, so the last good pose stands and the
        autopilot does not fuse it; counted apart from refusals."""
        self.untrusted += 1
        why = f"fix ({x:.2f}, {y:.2f}) not published: sigma {sigma:.2f} m > max_sigma_m {self.max_sigma_m:g}"
        why += f" (the scan fits as well at {aliases} other place(s) a cell away)" if aliases else ""
        self.health.set(WARN, why, fixes=self.fixes, rejections=self.rejections, untrusted_fixes=self.untrusted)
        self.get_logger().warn(why, throttle_duration_sec=2.0)

    def _reject(self, why: str) -> None:
        self.rejections += 1
        self.health.set(WARN, f"scan rejected: {why}", fixes=self.fixes, rejections=self.rejections,
                        untrusted_fixes=self.untrusted)
        self.get_logger().warn(f"scan rejected: {why}", throttle_duration_sec=2.0)


def main(args=None) -> None:
    run_node(RadarLocalizerNode, args)


if __name__ == "__main__":
    main()
