#!/usr/bin/env python3
"""Where PX4 SIH's true vehicle went, from a PX4 flight log (.ulg), against a field map.

SIH logs its own position (``vehicle_global_position_groundtruth``); the demo's collision count
comes from the localizer's pose and misses a vehicle inside an obstacle cell. This counts the
airborne truth samples (above ``--min-height``) in an obstacle cell, in a no-fly cell and
outside the field, and the deepest each went (metres from the cell's or field's edge);
``--offboard-only`` keeps the samples while PX4 was in OFFBOARD (``vehicle_status.nav_state`` 14),
which leaves out PX4's own take-off, hold and landing.

    scripts/run.sh python scripts/px4_truth.py LOG.ulg --map config/maps/sample_field.yaml \\
        --origin 47.3977420,8.5455940 --no-fly 6,1 [--json]

``--origin`` is the geodetic position of the field's grid origin (the bridge logs it: "field
origin LAT, LON"); ``--demo-log FILE`` reads it from such a log instead. ``--mission FILE`` (the
demo's ``mission.json``) gives the map and the no-fly cells of that run, so after a demo on SIH:

    make demo DEMO_AUTOPILOT=udpin:0.0.0.0:14540 2>&1 | tee demo.log
    scripts/run.sh python scripts/px4_truth.py "$(ls -t /tmp/skypilot-px4/0/log/*/*.ulg | head -1)" \
        --mission out/demo/mission.json --demo-log demo.log

Exit 0: no sample in an
obstacle, no-fly or outside; 1: some; 2: bad input (one line naming it). Needs pyulog
(``pip install -r requirements/px4.txt``).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from dataclasses import asdict, dataclass, field

EARTH_RADIUS_M = 6378137.0
TRUTH_GLOBAL = "vehicle_global_position_groundtruth"
TRUTH_LOCAL = "vehicle_local_position_groundtruth"
ESTIMATE_GLOBAL = "vehicle_global_position"  # PX4's own estimate
NAV_STATE_OFFBOARD = 14  # vehicle_status.nav_state


@dataclass
class Entries:
    samples: int = 0
    deepest_m: float = 0.0


@dataclass
class TruthReport:
    airborne_samples: int
    obstacle: Entries = field(default_factory=Entries)
    no_fly: Entries = field(default_factory=Entries)
    outside: Entries = field(default_factory=Entries)

    @property
    def entries(self) -> int:
        return self.obstacle.samples + self.no_fly.samples + self.outside.samples

    def line(self) -> str:
        parts = [f"{name} {e.samples} samples" + (f" (max {e.deepest_m:.2f} m in)" if e.samples else "")
                 for name, e in (("obstacle", self.obstacle), ("no-fly", self.no_fly),
                                 ("outside", self.outside))]
        return f"truth airborne {self.airborne_samples} samples: " + ", ".join(parts)


class TruthInputError(Exception):
    """A bad input: the message names it."""


def _add(e: Entries, depth: float) -> None:
    e.samples += 1
    e.deepest_m = max(e.deepest_m, depth)


def classify(points, grid, no_fly: set[tuple[int, int]]) -> TruthReport:
    """``points``: (east, north) metres from the grid origin, airborne samples only."""
    report = TruthReport(airborne_samples=0)
    res, w, h = grid.resolution, grid.width, grid.height
    for x, y in points:
        report.airborne_samples += 1
        cx, cy = math.floor(x / res), math.floor(y / res)
        if not (0 <= cx < w and 0 <= cy < h):
            _add(report.outside, max(-x, x - w * res, -y, y - h * res))
            continue
        depth = min(x - res * cx, res * (cx + 1) - x, y - res * cy, res * (cy + 1) - y)
        if (cx, cy) in no_fly:
            _add(report.no_fly, depth)
        elif not grid.is_free((cx, cy)):
            _add(report.obstacle, depth)
    return report


def truth_points(ulg_path: str, origin: tuple[float, float], min_height_m: float,
                 offboard_only: bool = False):
    """SIH's true (east, north) from ``origin``, while more than ``min_height_m`` above the
    start (the local truth's height) and, ``offboard_only``, while PX4 was in OFFBOARD."""
    try:
        from pyulog import ULog
    except ImportError as exc:
        raise TruthInputError("pyulog is not installed: pip install -r requirements/px4.txt") from exc
    import numpy as np
    try:
        ulog = ULog(ulg_path, [TRUTH_GLOBAL, TRUTH_LOCAL, "vehicle_status"])
    except Exception as exc:  # pyulog raises its own ULogException and struct/index errors
        raise TruthInputError(f"{ulg_path}: not a readable PX4 flight log ({exc.__class__.__name__})") from exc
    topics = {d.name: d.data for d in ulog.data_list if d.multi_id == 0}
    if TRUTH_GLOBAL not in topics or TRUTH_LOCAL not in topics:
        raise TruthInputError(f"{ulg_path}: no {TRUTH_GLOBAL} in the log (not a PX4 SIH flight?)")
    gp, lp = topics[TRUTH_GLOBAL], topics[TRUTH_LOCAL]
    height = np.interp(gp["timestamp"], lp["timestamp"], -lp["z"])
    lat0, lon0 = origin
    east = EARTH_RADIUS_M * math.cos(math.radians(lat0)) * np.radians(gp["lon"] - lon0)
    north = EARTH_RADIUS_M * np.radians(gp["lat"] - lat0)
    air = height > min_height_m
    if offboard_only:
        status = topics.get("vehicle_status")
        if status is None:
            raise TruthInputError(f"{ulg_path}: no vehicle_status in the log (for --offboard-only)")
        k = np.clip(np.searchsorted(status["timestamp"], gp["timestamp"], side="right") - 1, 0, None)
        air &= status["nav_state"][k] == NAV_STATE_OFFBOARD
    return list(zip(east[air].tolist(), north[air].tolist()))


def estimate_error(ulg_path: str, min_height_m: float) -> dict | None:
    """PX4's horizontal estimate (``vehicle_global_position``) against SIH's truth at the same
    instants, while airborne: {samples, p50_m, p95_m, max_m}; None without an estimate."""
    from pyulog import ULog
    import numpy as np
    ulog = ULog(ulg_path, [TRUTH_GLOBAL, TRUTH_LOCAL, ESTIMATE_GLOBAL])
    topics = {d.name: d.data for d in ulog.data_list if d.multi_id == 0}
    if ESTIMATE_GLOBAL not in topics:
        return None
    est, gp, lp = topics[ESTIMATE_GLOBAL], topics[TRUTH_GLOBAL], topics[TRUTH_LOCAL]
    t = est["timestamp"]
    air = np.interp(t, lp["timestamp"], -lp["z"]) > min_height_m
    if not air.any():
        return None
    lat, lon = np.interp(t, gp["timestamp"], gp["lat"]), np.interp(t, gp["timestamp"], gp["lon"])
    north = EARTH_RADIUS_M * np.radians(est["lat"] - lat)
    east = EARTH_RADIUS_M * np.cos(np.radians(lat)) * np.radians(est["lon"] - lon)
    err = np.hypot(north, east)[air]
    return {"samples": int(err.size), "p50_m": round(float(np.percentile(err, 50)), 3),
            "p95_m": round(float(np.percentile(err, 95)), 3), "max_m": round(float(err.max()), 3)}


def _pair(text: str, what: str, kind=float):
    try:
        a, b = (kind(v) for v in text.split(","))
    except ValueError:
        raise TruthInputError(f"{what}: expected two numbers A,B, got {text!r}") from None
    return a, b


def _origin(args) -> tuple[float, float]:
    if args.origin:
        return _pair(args.origin, "--origin")
    if not args.demo_log:
        raise TruthInputError("give --origin LAT,LON or --demo-log FILE (the bridge's 'field origin' line)")
    try:
        text = open(args.demo_log, errors="replace").read()
    except OSError as exc:
        raise TruthInputError(f"--demo-log {args.demo_log}: {exc.strerror}") from None
    found = re.findall(r"field origin (-?[\d.]+), (-?[\d.]+)", text)
    if not found:
        raise TruthInputError(f"--demo-log {args.demo_log}: no 'field origin LAT, LON' line")
    return float(found[-1][0]), float(found[-1][1])


def _mission(args) -> tuple[str, set[tuple[int, int]]]:
    """The map path and no-fly cells: ``--map``, or the demo's ``--mission`` file."""
    if not args.mission:
        if not args.map:
            raise TruthInputError("give --map FILE or --mission out/demo/mission.json")
        return args.map, set()
    try:
        with open(args.mission) as f:
            run = json.load(f)
        cells = {(int(c[0]), int(c[1])) for c in run.get("no_fly") or []}
        return args.map or str(run["map"]), cells
    except OSError as exc:
        raise TruthInputError(f"--mission {args.mission}: {exc.strerror}") from None
    except (ValueError, KeyError, TypeError, IndexError):
        raise TruthInputError(f"--mission {args.mission}: not a demo mission.json (needs map, no_fly)") from None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="SIH ground truth against a field map")
    ap.add_argument("ulg")
    ap.add_argument("--map", help="the field map (or --mission)")
    ap.add_argument("--mission", help="the demo's mission.json: its map and no-fly cells")
    ap.add_argument("--origin", help="LAT,LON of the field's grid origin")
    ap.add_argument("--demo-log", help="read the origin from the bridge's 'field origin' line")
    ap.add_argument("--no-fly", action="append", default=[], help="X,Y (repeatable)")
    ap.add_argument("--min-height", type=float, default=0.3)
    ap.add_argument("--offboard-only", action="store_true", help="only while PX4 was in OFFBOARD")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    try:
        from skypilot.grid import GridError, load_map
        map_path, no_fly = _mission(args)
        try:
            grid = load_map(map_path)
        except (GridError, OSError) as exc:
            raise TruthInputError(f"--map {map_path}: {exc}") from None
        no_fly |= {_pair(c, "--no-fly", int) for c in args.no_fly}
        points = truth_points(args.ulg, _origin(args), args.min_height, args.offboard_only)
        report = classify(points, grid, no_fly)
        error = estimate_error(args.ulg, args.min_height)
    except TruthInputError as exc:
        print(f"px4_truth: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps({**asdict(report), "entries": report.entries, "estimate_error": error}))
    else:
        print(f"{args.ulg}: {report.line()}")
        if error:
            print(f"PX4's estimate vs the truth (airborne, horizontal, {error['samples']} samples): "
                  f"p50 {error['p50_m']:.3f} m, p95 {error['p95_m']:.3f} m, max {error['max_m']:.3f} m")
    return 1 if report.entries else 0


if __name__ == "__main__":
    sys.exit(main())
