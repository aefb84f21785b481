"""Radar perception figures: the cost of integrating one scan, the mapper node under a 200 Hz
scan burst, and the real Intel-lab occupancy (odd scans vs even scans at 10 cm).

    scripts/run.sh python bench/perception_speed.py [--json bench/results/perception.json]

Timings are wall clock on this machine (shared: say how loaded it was); the quality figures are
deterministic.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import threading
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def _stats(seconds: list[float]) -> dict[str, float]:
    ms = np.asarray(seconds) * 1e3
    return {"n": int(ms.size), "p50_ms": float(np.median(ms)), "p95_ms": float(np.percentile(ms, 95)),
            "p99_ms": float(np.percentile(ms, 99)), "max_ms": float(ms.max()), "mean_ms": float(ms.mean())}


def integrate_cost(scans: int = 500) -> dict:
    """One 360-beam, 20 m scan into the sample field's 0.25 m occupancy (with promotion)."""
    from skypilot.grid import load_map
    from skypilot.perception import ObstacleMapper
    from skypilot.sim.radar import RadarModel, simulate_scan

    prior = load_map(REPO / "config" / "maps" / "sample_field.yaml")
    mapper = ObstacleMapper(prior)
    rng = np.random.default_rng(0)
    model = RadarModel(beams=360, range_max=20.0, noise_std_m=0.02, dropout=0.02)
    cells = prior.free_cells()
    posed = []
    for _ in range(scans):
        x, y = np.add(prior.cell_center(cells[rng.integers(len(cells))]), rng.uniform(-0.9, 0.9, 2))
        yaw = rng.uniform(-math.pi, math.pi)
        posed.append((simulate_scan(prior, x, y, yaw, model, rng), x, y, yaw))
    times, cpu = [], []
    for scan, x, y, yaw in posed:
        t0, c0 = time.perf_counter(), time.process_time()
        mapper.integrate(scan, x, y, yaw)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)  # CPU time: what the call costs, less the waits of a shared machine
    c = _stats(cpu)
    return {"beams": 360, "pixel_m": 0.25, "pixels": mapper.occupancy.width * mapper.occupancy.height,
            **_stats(times), "cpu_p50_ms": c["p50_ms"], "cpu_p95_ms": c["p95_ms"], "cpu_max_ms": c["max_ms"]}


def intel_lab(real: Path) -> dict | None:
    """Odd scans vs even scans, cell by cell at 10 cm: the lidar's settings (bilinear hit
    splatting, p_miss 0.45) and, for contrast, the whole hit binned into one pixel (p_miss 0.4)."""
    from skypilot.localization.carmen import read_flaser
    from skypilot.perception import LogOddsGrid, OccupancyConfig

    log = real / "carmen" / "intel-corrected.log.gz"
    if not log.is_file():
        return None
    scans = list(read_flaser(log))
    out = {"scans": len(scans), "pixel_m": 0.1}
    for name, cfg in (("splat", OccupancyConfig(resolution_m=0.1, p_miss=0.45, hit_splat=True)),
                      ("binned", OccupancyConfig(resolution_m=0.1))):
        maps, times = [], []
        for part in (scans[1::2], scans[0::2]):
            grid = LogOddsGrid.covering(-30.0, -40.0, 30.0, 20.0, cfg)
            for s in part:
                t0 = time.perf_counter()
                grid.integrate(s.scan, s.x, s.y, s.theta)
                times.append(time.perf_counter() - t0)
            maps.append(grid.occupied())
        pred, ref = maps
        tp = int((pred & ref).sum())
        out[name] = {"p_miss": cfg.p_miss, "hit_splat": cfg.hit_splat, "occupied_odd": int(pred.sum()),
                     "occupied_even": int(ref.sum()), "precision": tp / int(pred.sum()),
                     "recall": tp / int(ref.sum()), "integrate_180_beams": _stats(times)}
    return out


def burst(rate_hz: float = 200.0, seconds: float = 2.0) -> dict:
    """The coverage mapper node over real DDS, fed scans and their fixes at ``rate_hz``."""
    import rclpy
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import LaserScan
    from skypilot.grid import load_map
    from skypilot.sim.radar import RadarModel, simulate_scan
    from skypilot_common.qos import RELIABLE, SENSOR
    from skypilot_common.scans import laser_scan_msg
    from skypilot_planner.coverage_mapper_node import CoverageMapperNode

    sample = REPO / "config" / "maps" / "sample_field.yaml"
    prior = load_map(sample)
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
        mapper = CoverageMapperNode(context=context, parameter_overrides=[Parameter("map_yaml", value=str(sample))])
        probe = rclpy.create_node("burst_probe", context=context)
        scan_pub = probe.create_publisher(LaserScan, "/skypilot/scan", SENSOR)
        pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(mapper)
        spinner = threading.Thread(target=executor.spin, daemon=True)
        spinner.start()
        time.sleep(1.0)  # discovery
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
        integrated = mapper.perception.scans
        stats = _stats(list(mapper.scan_seconds))
        executor.shutdown(timeout_sec=2.0)
        spinner.join(timeout=5.0)
        mapper.destroy_node()
        probe.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)
    return {"rate_hz": rate_hz, "sent": n, "sent_in_s": sent_s, "integrated": integrated,
            "period_ms": 1e3 / rate_hz, "scan_callback": stats,
            "within_period": stats["p99_ms"] < 1e3 / rate_hz}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default="", help="also write the figures here")
    ap.add_argument("--real-data", default=str(REPO.parent / "shared" / "data" / "real"))
    args = ap.parse_args(argv)
    out = {"integrate_360_beams": integrate_cost()}
    i = out["integrate_360_beams"]
    print(f"integrate one 360-beam scan (0.25 m pixels, {i['pixels']} of them, promotion included): "
          f"wall p50 {i['p50_ms']:.3f} ms, p95 {i['p95_ms']:.3f} ms, max {i['max_ms']:.3f} ms; CPU p50 "
          f"{i['cpu_p50_ms']:.3f} ms, p95 {i['cpu_p95_ms']:.3f} ms over {i['n']} scans")
    real = intel_lab(Path(args.real_data))
    if real is not None:
        out["intel_lab"] = real
        for name in ("splat", "binned"):
            r = real[name]
            print(f"Intel lab, odd scans vs even scans at 10 cm, {name} (p_miss {r['p_miss']}): precision "
                  f"{r['precision']:.3f}, recall {r['recall']:.3f} ({r['occupied_odd']} / {r['occupied_even']} occupied "
                  f"pixels); 180-beam scan into a 600 x 600 grid p50 {r['integrate_180_beams']['p50_ms']:.3f} ms")
    b = burst()
    out["burst_200hz"] = b
    print(f"coverage_mapper under a {b['rate_hz']:.0f} Hz burst: {b['integrated']} of {b['sent']} scans mapped, "
          f"scan callback p50 {b['scan_callback']['p50_ms']:.2f} ms, p99 {b['scan_callback']['p99_ms']:.2f} ms, "
          f"max {b['scan_callback']['max_ms']:.2f} ms against a {b['period_ms']:.1f} ms period: "
          + ("within it" if b["within_period"] else "NOT within it"))
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
