"""The bench studies that run nodes over real DDS, for ``skypilot bench`` (skypilot.bench.studies).

The core never imports rclpy, so the parts of a study that need the graph live here and the study
imports this module by name when it runs: the plan service under an instruction flood
(:func:`measure`), the coverage mapper under a scan burst (:func:`burst`) and one simulated
mission with unmapped obstacles (:func:`unmapped_mission`).
"""

from __future__ import annotations

import math
import statistics
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from skypilot import resources

SAMPLE_FIELD = resources.path("config/maps/sample_field.yaml")
FLOOD = ("cover the whole field", "search quadrant II carefully", "zzzz qqqq", "cover the top half",
         "never enter the no-fly zone at (3, 5)")


def measure(calls: int = 40, flood_hz: float = 200.0, map_yaml: Path | None = None) -> dict:
    """Latencies (s) of ``calls`` plan requests quiet and under the flood, plus the ratio.

    The planner and the coverage mapper spin in one executor thread, as in one node process; a
    client in a second rclpy context calls /skypilot/plan ``calls`` times quiet, then again while
    a thread publishes alternating valid instructions (and some gibberish) on
    /skypilot/instruction at ``flood_hz``."""
    from skypilot.grid import load_map

    map_yaml = map_yaml or SAMPLE_FIELD
    grid = load_map(map_yaml)
    rig = _FloodRig.start(map_yaml)
    sent = [0]
    try:
        rig.place_vehicle(grid.cell_center(grid.free_cells()[0]), grid.free_cells()[0])
        for _ in range(3):
            rig.call()  # warm: closures cached, DDS discovery done
        quiet = [rig.call() for _ in range(calls)]
        flood_thread = threading.Thread(target=rig.flood, args=(flood_hz, sent), daemon=True)
        flood_thread.start()
        time.sleep(0.5)  # the flood is in full swing before we measure
        flooded = [rig.call() for _ in range(calls)]
        refused = getattr(rig.planner, "rejected", None) and rig.planner.rejected.counts.get("instructions", 0)
        rig.stop.set()
        flood_thread.join(timeout=5)
    finally:
        rig.close()
    q, f = statistics.median(quiet), statistics.median(flooded)
    return {"calls": calls, "flood_hz": flood_hz, "instructions_sent": sent[0], "instructions_refused": refused,
            "quiet_median_s": q, "flood_median_s": f, "quiet_p90_s": _p90(quiet), "flood_p90_s": _p90(flooded),
            "ratio_median": f / q, "quiet_s": quiet, "flood_s": flooded}


@dataclass
class _FloodRig:
    """The planner and the mapper spun in a server context (until ``stop``); a probe (pose
    publisher, plan client) and a flooder (instructions, never spun) in a client context."""

    contexts: tuple[Any, Any]
    server: Any
    client_ex: Any
    mapper: Any
    planner: Any
    probe: Any
    flooder: Any
    stop: threading.Event
    spin: threading.Thread

    @classmethod
    def start(cls, map_yaml: Path) -> _FloodRig:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.parameter import Parameter
        from skypilot_planner.coverage_mapper_node import CoverageMapperNode
        from skypilot_planner.planner_node import PlannerNode

        server_ctx, client_ctx = rclpy.Context(), rclpy.Context()
        rclpy.init(context=server_ctx)
        rclpy.init(context=client_ctx)
        server = SingleThreadedExecutor(context=server_ctx)
        client_ex = SingleThreadedExecutor(context=client_ctx)
        mapper = CoverageMapperNode(context=server_ctx, parameter_overrides=[Parameter("map_yaml", value=str(map_yaml))])
        # the flood comes from an operator node: otherwise the source guard refuses it unread
        planner = PlannerNode(context=server_ctx, parameter_overrides=[Parameter("replan_on_cell_change", value=False),
                                                                       Parameter("operator_nodes", value=["/flood_publisher"])])
        for n in (mapper, planner):
            server.add_node(n)
        stop = threading.Event()

        def spin() -> None:
            while not stop.is_set():
                server.spin_once(timeout_sec=0.05)

        spinner = threading.Thread(target=spin, daemon=True)
        spinner.start()
        probe = rclpy.create_node("flood_probe", context=client_ctx)
        client_ex.add_node(probe)
        flooder = rclpy.create_node("flood_publisher", context=client_ctx)  # publishes only: never spun
        return cls((server_ctx, client_ctx), server, client_ex, mapper, planner, probe, flooder, stop, spinner)

    def __post_init__(self) -> None:
        from geometry_msgs.msg import PoseWithCovarianceStamped
        from skypilot_common.qos import RELIABLE
        from skypilot_msgs.srv import PlanPath
        from std_msgs.msg import String

        self._pose_type, self._request, self._string = PoseWithCovarianceStamped, PlanPath.Request, String
        self.pose_pub = self.probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
        self.instr_pub = self.flooder.create_publisher(String, "/skypilot/instruction", RELIABLE)
        self.client = self.probe.create_client(PlanPath, "/skypilot/plan")

    def place_vehicle(self, xy: tuple[float, float], cell: tuple[int, int]) -> None:
        """Publish the pose until the planner stands in ``cell`` and its plan service is up."""
        pose = self._pose_type()
        pose.header.frame_id = "map"
        pose.pose.pose.position.x, pose.pose.pose.position.y = xy
        deadline = time.monotonic() + 20
        while self.planner.session.pose != cell and time.monotonic() < deadline:
            self.pose_pub.publish(pose)
            self.client_ex.spin_once(timeout_sec=0.05)
        if self.planner.session.pose != cell or not self.client.wait_for_service(timeout_sec=10):
            raise RuntimeError("planner never got the map and pose")

    def call(self) -> float:
        """One plan request's latency (s)."""
        t0 = time.perf_counter()
        future = self.client.call_async(self._request(horizon=0))
        self.client_ex.spin_until_future_complete(future, timeout_sec=30)
        if not future.done() or not future.result().success:
            raise RuntimeError(f"plan request failed: {future.result() and future.result().message}")
        return time.perf_counter() - t0

    def flood(self, flood_hz: float, sent: list[int]) -> None:
        """Publish FLOOD's instructions in turn at ``flood_hz`` until ``stop``; ``sent[0]`` counts."""
        period, k, t_next = 1.0 / flood_hz, 0, time.perf_counter()
        while not self.stop.is_set():
            self.instr_pub.publish(self._string(data=FLOOD[k % len(FLOOD)]))
            k += 1
            sent[0] = k
            t_next += period
            time.sleep(max(0.0, t_next - time.perf_counter()))

    def close(self) -> None:
        import rclpy

        self.stop.set()
        self.spin.join(timeout=5)
        for n in (self.mapper, self.planner):
            self.server.remove_node(n)
            n.destroy_node()
        self.probe.destroy_node()
        self.flooder.destroy_node()
        self.server.shutdown()
        self.client_ex.shutdown()
        for context in self.contexts:
            rclpy.shutdown(context=context)


def _p90(xs: list[float]) -> float:
    return sorted(xs)[int(0.9 * (len(xs) - 1))]


def burst(rate_hz: float = 200.0, seconds: float = 2.0) -> dict[str, Any]:
    """The coverage mapper node over real DDS, fed scans and their fixes at ``rate_hz``."""
    import numpy as np
    import rclpy
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import LaserScan
    from skypilot_common.qos import RELIABLE, SENSOR
    from skypilot_common.scans import laser_scan_msg
    from skypilot_planner.coverage_mapper_node import CoverageMapperNode

    from skypilot.bench.studies.perception_speed import stats
    from skypilot.grid import load_map
    from skypilot.sim.radar import RadarModel, simulate_scan

    prior = load_map(SAMPLE_FIELD)
    n = int(rate_hz * seconds)
    rng = np.random.default_rng(1)
    msgs = []
    for k in range(n):
        x, y, yaw = 3.0 + 0.002 * k, 11.0, 0.3
        scan = laser_scan_msg(simulate_scan(prior, x, y, yaw, RadarModel(beams=72, noise_std_m=0.02), rng))
        t = 1000.0 + k / rate_hz
        scan.header.stamp.sec, scan.header.stamp.nanosec = int(t), int(round((t % 1) * 1e9))
        pose = PoseWithCovarianceStamped()
        pose.header.stamp = scan.header.stamp
        pose.pose.pose.position.x, pose.pose.pose.position.y = x, y
        pose.pose.pose.orientation.z, pose.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        msgs.append((scan, pose))
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        mapper = CoverageMapperNode(context=context, parameter_overrides=[Parameter("map_yaml", value=str(SAMPLE_FIELD))])
        probe = rclpy.create_node("burst_probe", context=context)
        scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
        pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(mapper)
        spinner = threading.Thread(target=executor.spin, daemon=True)
        spinner.start()
        time.sleep(1.0)  # discovery: a benchmark, not a test; the figure is the callback time below
        mapper.scan_seconds.clear()
        period = 1.0 / rate_hz
        t0 = time.perf_counter()
        for k, (scan, pose) in enumerate(msgs):
            scan_pub.publish(scan)
            pose_pub.publish(pose)
            delay = t0 + (k + 1) * period - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
        sent_s = time.perf_counter() - t0
        time.sleep(1.0)
        integrated = mapper.perception.scans if mapper.perception is not None else 0  # no map: none
        st = stats(list(mapper.scan_seconds))
        executor.shutdown(timeout_sec=2.0)
        spinner.join(timeout=5.0)
        mapper.destroy_node()
        probe.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)
    return {"rate_hz": rate_hz, "sent": n, "sent_in_s": sent_s, "integrated": integrated,
            "period_ms": 1e3 / rate_hz, "scan_callback": st, "within_period": st["p99_ms"] < 1e3 / rate_hz}


def unmapped_mission(map_yaml: str, cells: list[tuple[int, int]], time_scale: float, timeout_s: float) -> dict[str, Any]:
    """One simulated mission (``mission_demo``'s graph, this process) on a world with ``cells``
    unmapped: what ``skypilot bench unmapped-missions`` tabulates."""
    from skypilot_bringup.mission_demo import run_mission

    report = run_mission(map_yaml, (0, 0), "", time_scale=time_scale, speed=2.0, timeout_s=timeout_s,
                         out_dir=None, quiet=True, unmapped=cells)
    return {
        "unmapped": [list(c) for c in report.unmapped], "detections": report.detections,
        "collisions": report.collisions, "map_obstacle_entries": report.map_obstacle_entries,
        "covered": report.covered, "reachable_coverage_rate": report.reachable_coverage_rate,
        "coverage_rate": report.coverage_rate, "duplicate_rate": report.duplicate_rate,
        "moves": max(0, len(report.trajectory) - 1), "plans": report.plans,
        "obstacle_replans": report.obstacle_replans, "elapsed_s": report.elapsed_s,
        "max_localization_error_m": report.max_localization_error_m, "vehicle_mode": report.vehicle_mode,
    }
