"""Seeded simulated missions on a field whose world has obstacles the prior map lacks.

Each mission is the whole graph of ``mission_demo`` (coverage_mapper with radar perception,
planner, radar_localizer, mavlink_bridge, radar_sim on the truth map, the PX4-like vehicle that
collides with the truth map) over real DDS, in its own process and ROS domain. Mission i gets
1 + i % 3 unmapped cells, seeded, none within one cell of the start. Writes results.json and
table.md (detection distance, replans, collisions, CR of the reachable free cells) to --out.

    scripts/run.sh python bench/unmapped_missions.py --missions 20 --out bench/results/unmapped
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

REPO = Path(__file__).resolve().parents[1]


def mission_cells(grid, index: int, seed: int) -> list[tuple[int, int]]:
    from skypilot.perception.world import seed_unmapped

    rng = np.random.default_rng([seed, index])
    return seed_unmapped(grid, 1 + index % 3, rng, start=(0, 0), keep_clear=1)


def run_one(map_yaml: str, cells: str, time_scale: float, timeout_s: float, out: Path) -> None:
    """One mission in this process; its report as JSON to ``out``."""
    from skypilot.perception.world import parse_cells
    from skypilot_bringup.mission_demo import run_mission

    report = run_mission(map_yaml, (0, 0), "", time_scale=time_scale, speed=2.0, timeout_s=timeout_s,
                         out_dir=None, quiet=True, unmapped=parse_cells(cells))
    out.write_text(json.dumps({
        "unmapped": [list(c) for c in report.unmapped], "detections": report.detections,
        "collisions": report.collisions, "map_obstacle_entries": report.map_obstacle_entries,
        "covered": report.covered, "reachable_coverage_rate": report.reachable_coverage_rate,
        "coverage_rate": report.coverage_rate, "duplicate_rate": report.duplicate_rate,
        "moves": max(0, len(report.trajectory) - 1), "plans": report.plans,
        "obstacle_replans": report.obstacle_replans, "elapsed_s": report.elapsed_s,
        "max_localization_error_m": report.max_localization_error_m, "vehicle_mode": report.vehicle_mode,
    }, indent=2))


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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--missions", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--map", default=str(REPO / "config" / "maps" / "sample_field.yaml"))
    ap.add_argument("--time-scale", type=float, default=2.0)
    ap.add_argument("--timeout", type=float, default=240.0, help="per mission, wall seconds")
    ap.add_argument("--out", default="out/unmapped")
    ap.add_argument("--one", default=None, help=argparse.SUPPRESS)  # internal: "CELLS" of one mission
    ap.add_argument("--json", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.one is not None:
        run_one(args.map, args.one, args.time_scale, args.timeout, Path(args.json))
        return 0
    if args.missions < 1:
        ap.error("--missions must be at least 1")
    from skypilot.grid import load_map

    grid = load_map(args.map)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for i in range(args.missions):
        cells = mission_cells(grid, i, args.seed)
        spec = ";".join(f"{x},{y}" for x, y in cells)
        result = out / f"mission_{i:02d}.json"
        env = dict(os.environ, ROS_DOMAIN_ID=str(101 + (os.getpid() + i) % 100),
                   ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
        started = time.monotonic()
        proc = subprocess.run([sys.executable, __file__, "--one", spec, "--json", str(result), "--map", args.map,
                               "--time-scale", str(args.time_scale), "--timeout", str(args.timeout)],
                              env=env, capture_output=True, text=True, timeout=args.timeout + 120)
        if proc.returncode != 0 or not result.is_file():
            print(f"mission {i} ({spec}) failed:\n{proc.stderr[-2000:]}", file=sys.stderr)
            return 1
        row = {"mission": i, **json.loads(result.read_text())}
        result.unlink()
        rows.append(row)
        det = row["detections"]
        print(f"mission {i:2d}: unmapped {spec:<16} detected {sum(d['detected'] for d in det)}/{len(det)} "
              f"(before adjacent {sum(d['detected_before_adjacent'] for d in det)}), collisions {row['collisions']}, "
              f"CR reachable {row['reachable_coverage_rate']:.2%}, {row['obstacle_replans']} obstacle replans, "
              f"{time.monotonic() - started:.0f} s", flush=True)
    result = {"map": os.path.relpath(args.map, REPO), "seed": args.seed, "time_scale": args.time_scale,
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
        f"for an obstacle on the plan in force.\n\n" + table(rows) + "\n")
    print(json.dumps(s, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
