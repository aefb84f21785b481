"""Seeded simulated missions on a field whose world has obstacles the prior map lacks.

Each mission is the whole graph of ``mission_demo`` (coverage_mapper with radar perception,
planner, radar_localizer, mavlink_bridge, radar_sim on the truth map, the PX4-like vehicle that
collides with the truth map) over real DDS, in its own process and ROS domain
(``skypilot_bringup.bench_nodes.unmapped_mission``). Mission i gets 1 + i % 3 unmapped cells,
seeded, none within one cell of the start. Writes results.json and table.md (detection
distance, replans, collisions, CR of the reachable free cells) to --out.

    skypilot bench unmapped-missions --missions 20 --out bench/results/unmapped
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from skypilot.bench.studies import ros_studies
from skypilot.grid import GridMap, load_map
from skypilot.perception.world import parse_cells, seed_unmapped


def mission_cells(grid: GridMap, index: int, seed: int) -> list[tuple[int, int]]:
    """Mission ``index``'s unmapped cells: 1 + index % 3 of them, seeded, clear of the start."""
    rng = np.random.default_rng([seed, index])
    return seed_unmapped(grid, 1 + index % 3, rng, start=(0, 0), keep_clear=1)


def run_one(map_yaml: str, cells: str, time_scale: float, timeout_s: float, out: Path) -> None:
    """One mission in this process; its report as JSON to ``out``."""
    report = ros_studies().unmapped_mission(map_yaml, parse_cells(cells), time_scale, timeout_s)
    out.write_text(json.dumps(report, indent=2))


def table(rows: list[dict]) -> str:
    lines = ["| mission | unmapped cells | detected | detection distance (m) | before adjacent | obstacle replans | plans | collisions | CR reachable | DR | moves | wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        det = r["detections"]
        dist = ", ".join(f"{d['distance_m']:.1f}" if d["detected"] else "-" for d in det)
        lines.append(
            f"| {r['mission']} | {' '.join(f'({x},{y})' for x, y in r['unmapped'])} | "
            f"{sum(d['detected'] for d in det)}/{len(det)} | {dist} | "
            f"{sum(d['detected_before_adjacent'] for d in det)}/{len(det)} | {r['obstacle_replans']} | {r['plans']} | "
            f"{r['collisions']} | {r['reachable_coverage_rate']:.2%} | {r['duplicate_rate']:.2%} | {r['moves']} | "
            f"{r['elapsed_s']:.0f} |")
    return "\n".join(lines)


def summary(rows: list[dict]) -> dict:
    det = [d for r in rows for d in r["detections"]]
    dist = [d["distance_m"] for d in det if d["detected"]]
    return {
        "missions": len(rows), "unmapped_cells": len(det),
        "detected": sum(d["detected"] for d in det),
        "detected_before_adjacent": sum(d["detected_before_adjacent"] for d in det),
        "collisions": sum(r["collisions"] for r in rows),
        "min_reachable_coverage_rate": min(r["reachable_coverage_rate"] for r in rows),
        "mean_reachable_coverage_rate": float(np.mean([r["reachable_coverage_rate"] for r in rows])),
        "detection_distance_m": {"min": min(dist), "median": float(np.median(dist)), "max": max(dist)} if dist else None,
        "obstacle_replans_per_mission": float(np.mean([r["obstacle_replans"] for r in rows])),
        "plans_per_mission": float(np.mean([r["plans"] for r in rows])),
        "mean_duplicate_rate": float(np.mean([r["duplicate_rate"] for r in rows])),
    }


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench unmapped-missions``: each mission in a child process, then results.json and table.md."""
    from skypilot.errors import RefusedInputError

    if args.one is not None:
        run_one(args.map, args.one, args.time_scale, args.timeout, Path(args.json))
        return 0
    if args.missions < 1:
        raise RefusedInputError("--missions must be at least 1")
    grid = load_map(args.map)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for i in range(args.missions):
        row = _mission(args, grid, i, out)
        if row is None:
            return 1
        rows.append(row)
    result = {**args.provenance, "map": str(args.map), "seed": args.seed, "time_scale": args.time_scale,
              "summary": summary(rows), "missions": rows}
    (out / "results.json").write_text(json.dumps(result, indent=2))
    s = result["summary"]
    (out / "table.md").write_text(
        f"# Missions with unmapped obstacles ({s['missions']} missions, seed {args.seed}, {result['map']}, "
        f"x{args.time_scale} sim time)\n\n"
        f"Detected {s['detected']}/{s['unmapped_cells']} unmapped cells, {s['detected_before_adjacent']} of them "
        f"before the vehicle entered a cell next to them (diagonals included); {s['collisions']} collisions with "
        f"the truth map; CR of the reachable free cells min {s['min_reachable_coverage_rate']:.2%}, mean "
        f"{s['mean_reachable_coverage_rate']:.2%}; {s['obstacle_replans_per_mission']:.2f} replans per mission "
        f"for an obstacle on the plan in force.\n\nReproduce: `{args.provenance['command']}`\n\n" + table(rows) + "\n")
    print(json.dumps(s, indent=2))
    return 0


def _mission(args: argparse.Namespace, grid: GridMap, i: int, out: Path) -> dict | None:
    """Mission ``i`` in a child process with its own ROS domain; its row, or None (reported) if it failed."""
    cells = mission_cells(grid, i, args.seed)
    spec = ";".join(f"{x},{y}" for x, y in cells)
    result = out / f"mission_{i:02d}.json"
    env = dict(os.environ, ROS_DOMAIN_ID=str(101 + (os.getpid() + i) % 100), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    started = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "skypilot.cli", "bench", "unmapped-missions", "--one", spec, "--json", str(result),
                           "--map", str(args.map), "--time-scale", str(args.time_scale), "--timeout", str(args.timeout)],
                          env=env, capture_output=True, text=True, timeout=args.timeout + 120)
    if proc.returncode != 0 or not result.is_file():
        print(f"mission {i} ({spec}) failed:\n{proc.stderr[-2000:]}", file=sys.stderr)
        return None
    row = {"mission": i, **json.loads(result.read_text())}
    result.unlink()
    det = row["detections"]
    print(f"mission {i:2d}: unmapped {spec:<16} detected {sum(d['detected'] for d in det)}/{len(det)} "
          f"(before adjacent {sum(d['detected_before_adjacent'] for d in det)}), collisions {row['collisions']}, "
          f"CR reachable {row['reachable_coverage_rate']:.2%}, {row['obstacle_replans']} obstacle replans, "
          f"{time.monotonic() - started:.0f} s", flush=True)
    return row
