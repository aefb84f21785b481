"""Radar perception figures: the cost of integrating one scan, the mapper node under a 200 Hz
scan burst, and the real Intel-lab occupancy (odd scans vs even scans at 10 cm).

    skypilot bench perception-speed [--scans 500] [--no-burst] [--json bench/results/perception.json]

Timings are wall clock and CPU time on this machine (the JSON records its load); the quality
figures are deterministic. The burst runs the mapper node (``skypilot_bringup.bench_nodes``).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from skypilot import resources
from skypilot.bench.studies import ros_studies


def stats(seconds: list[float]) -> dict[str, float]:
    """n, p50 / p95 / p99 / max / mean in ms of durations in seconds."""
    ms = np.asarray(seconds) * 1e3
    return {"n": int(ms.size), "p50_ms": float(np.median(ms)), "p95_ms": float(np.percentile(ms, 95)),
            "p99_ms": float(np.percentile(ms, 99)), "max_ms": float(ms.max()), "mean_ms": float(ms.mean())}


def integrate_cost(scans: int = 500) -> dict:
    """One 360-beam, 20 m scan into the sample field's 0.25 m occupancy (with promotion)."""
    from skypilot.grid import load_map
    from skypilot.perception import ObstacleMapper
    from skypilot.sim.radar import RadarModel, simulate_scan

    prior = load_map(resources.path("config/maps/sample_field.yaml"))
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
    c = stats(cpu)
    return {"beams": 360, "pixel_m": 0.25, "pixels": mapper.occupancy.width * mapper.occupancy.height,
            **stats(times), "cpu_p50_ms": c["p50_ms"], "cpu_p95_ms": c["p95_ms"], "cpu_max_ms": c["max_ms"]}


def intel_lab(real: Path) -> dict | None:
    """Odd scans vs even scans, cell by cell at 10 cm: the lidar's settings (bilinear hit
    splatting, p_miss 0.45) and, for contrast, the whole hit binned into one pixel (p_miss 0.4)."""
    from skypilot.localization.carmen import read_flaser
    from skypilot.perception import LogOddsGrid, OccupancyConfig

    log = real / "carmen" / "intel-corrected.log.gz"
    if not log.is_file():
        return None
    scans = list(read_flaser(log))
    out: dict[str, Any] = {"scans": len(scans), "pixel_m": 0.1}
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
                     "recall": tp / int(ref.sum()), "integrate_180_beams": stats(times)}
    return out


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench perception-speed``: the three figures, printed and (``--json``) written."""
    out = {**args.provenance, "integrate_360_beams": integrate_cost(args.scans)}
    i = out["integrate_360_beams"]
    print(f"integrate one 360-beam scan (0.25 m pixels, {i['pixels']} of them, promotion included): "
          f"wall p50 {i['p50_ms']:.3f} ms, p95 {i['p95_ms']:.3f} ms, max {i['max_ms']:.3f} ms; CPU p50 "
          f"{i['cpu_p50_ms']:.3f} ms, p95 {i['cpu_p95_ms']:.3f} ms over {i['n']} scans")
    real = intel_lab(Path(args.real_data))
    if real is None:
        print(f"Intel lab: {args.real_data}/carmen/intel-corrected.log.gz not found, skipped")
    else:
        out["intel_lab"] = real
        for name in ("splat", "binned"):
            r = real[name]
            print(f"Intel lab, odd scans vs even scans at 10 cm, {name} (p_miss {r['p_miss']}): precision "
                  f"{r['precision']:.3f}, recall {r['recall']:.3f} ({r['occupied_odd']} / {r['occupied_even']} occupied "
                  f"pixels); 180-beam scan into a 600 x 600 grid p50 {r['integrate_180_beams']['p50_ms']:.3f} ms")
    if not args.no_burst:
        b = ros_studies().burst()
        out["burst_200hz"] = b
        print(f"coverage_mapper under a {b['rate_hz']:.0f} Hz burst: {b['integrated']} of {b['sent']} scans mapped, "
              f"scan callback p50 {b['scan_callback']['p50_ms']:.2f} ms, p99 {b['scan_callback']['p99_ms']:.2f} ms, "
              f"max {b['scan_callback']['max_ms']:.2f} ms against a {b['period_ms']:.1f} ms period: "
              + ("within it" if b["within_period"] else "NOT within it"))
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    return 0
