"""What ``mission_demo`` reports of a flown mission: the figures (``MissionReport``), the files
it writes (``mission.png``, ``mission.json``) and the summary it prints."""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from skypilot.coverage import validate_plan
from skypilot.grid import Cell, GridMap
from skypilot.render import focus_sweeps, plot_mission, render_plan
from skypilot.sim.truth_check import (
    Percentiles,
    TrackErrors,
    TruthEntries,
    TruthSample,
    TruthTrack,
    airborne_window,
    track_errors,
    truth_entries,
)


@dataclass
class MissionReport:
    covered: bool
    coverage_rate: float
    duplicate_rate: float
    trajectory: list[Cell]
    collisions: int
    plans: int
    elapsed_s: float
    max_localization_error_m: float
    vehicle_mode: str
    no_fly_entries: int = 0
    messages: list[str] = field(default_factory=list)
    # radar perception (--unmapped): the truth map's extra cells and how each was met
    unmapped: list[Cell] = field(default_factory=list)
    detections: list[dict] = field(default_factory=list)
    obstacle_replans: int = 0
    reachable_coverage_rate: float = 0.0
    map_obstacle_entries: int = 0  # the mapper's count, against its own (updated) map
    # each radar fix against the pose its scan was cast from: the localizer's own error (the
    # max_localization_error_m above is the estimate in force against the vehicle at sampling
    # time, so it also holds the autopilot pose stream's lag)
    fix_error_m: dict[str, float] = field(default_factory=dict)
    # from the accepted start to the last cell covered, and that per move (the flight's pace)
    flight_s: float = 0.0
    s_per_cell: float = 0.0
    autopilot: str = ""  # the external autopilot's URL; "" = the simulated vehicle
    ended: str = ""      # why the flight ended before the field was covered ("" = it did not)
    # what collisions and no-fly entries were counted by: "the estimate" (the flown cells) or
    # "SIH's truth" (--vision: SIH's own position, take-off to landing; ``truth`` its figures)
    counted_by: str = "the estimate"
    outside_entries: int = 0
    truth: dict[str, Any] = field(default_factory=dict)
    flew_on: str = ""  # which position the autopilot flew on (the bridge's vision stream), "" unknown


def fix_errors(fixes: Iterable[tuple[Any, float, float]], cast: Iterable[tuple[Any, float, float]]) -> dict[str, float]:
    """Median, p95 and max distance of each radar fix from the pose its scan was cast from."""
    where = {stamp: (x, y) for stamp, x, y in cast}
    errors = sorted(math.hypot(x - where[s][0], y - where[s][1]) for s, x, y in fixes if s in where)
    if not errors:
        return {}
    return {"fixes": len(errors), "median": errors[len(errors) // 2],
            "p95": errors[min(len(errors) - 1, int(0.95 * len(errors)))], "max": errors[-1]}


def _errors(e: TrackErrors) -> dict[str, Any]:
    def d(p: Percentiles | None) -> dict[str, float] | None:
        return None if p is None else {"n": p.n, "p50": p.p50, "p95": p.p95, "max": p.max}
    return {"at_stamp_m": d(e.at_stamp), "at_arrival_m": d(e.at_arrival), "latency_s": d(e.latency_s)}


def judged_by_truth(track: Sequence[TruthSample], fixes: Sequence[tuple[int, int, float, float]],
                    estimates: Sequence[tuple[int, int, float, float]], world: GridMap,
                    no_fly: frozenset[Cell]) -> tuple[TruthEntries, dict[str, Any]]:
    """SIH's truth from take-off to landing: its entries into obstacle / no-fly cells and out of
    the field, the radar localizer's fixes (PX4's vision input) and PX4's estimate against it."""
    entries = truth_entries(track, world, no_fly)
    truth, window = TruthTrack(track), airborne_window(track)
    return entries, {"entries": {"airborne_samples": entries.airborne_samples, "obstacle": entries.obstacle,
                                 "no_fly": entries.no_fly, "outside": entries.outside,
                                 "cells": [list(c) for c in entries.cells]},
                     "localizer": _errors(track_errors(truth, fixes, window)),
                     "px4_estimate": _errors(track_errors(truth, estimates, window))}


def truth_lines(truth: dict[str, Any], whose: str) -> list[str]:
    """The summary's lines for ``MissionReport.truth`` (``whose``: "SIH's truth" ...)."""
    def fmt(d: dict[str, float] | None, unit: str, scale: float = 1.0) -> str:
        return "none" if not d else f"p50 {d['p50'] * scale:.3f}, p95 {d['p95'] * scale:.3f}, max {d['max'] * scale:.3f} {unit}"
    loc, est = truth["localizer"], truth["px4_estimate"]
    return [f"radar localizer (PX4's vision input) vs {whose}: at its scan's instant {fmt(loc['at_stamp_m'], 'm')}; "
            f"when it arrived {fmt(loc['at_arrival_m'], 'm')}; latency {fmt(loc['latency_s'], 'ms', 1000.0)}",
            f"PX4's estimate vs {whose} (take-off to landing): {fmt(est['at_arrival_m'], 'm')}"]


@dataclass(frozen=True)
class FlownField:
    """What the report's files draw beside the figures: the field, the truth world, the
    mission's no-fly cells as the planner understood them, and the perception's record."""

    grid: GridMap
    world: GridMap
    no_fly: frozenset[Cell]
    unmapped: Sequence[Cell]
    detection_log: list[dict]
    track: list[tuple[float, float]]  # the true flown track (the poses radar_sim cast from)
    spec: Any                          # the mission spec in force (focus sweeps are drawn)


def write_outputs(out_dir: Path, report: MissionReport, flown: FlownField, map_yaml: str, start: Cell,
                  instruction: str) -> None:
    """``mission.png`` (the flown path) and ``mission.json`` (the figures) in ``out_dir``."""
    grid, trajectory = flown.grid, report.trajectory
    out_dir.mkdir(parents=True, exist_ok=True)
    title = f"CR {report.coverage_rate:.1%}  DR {report.duplicate_rate:.1%}  {len(trajectory) - 1} moves"
    if flown.unmapped or flown.detection_log:
        title = (f"CR of reachable cells {report.reachable_coverage_rate:.1%}  DR {report.duplicate_rate:.1%}  "
                 f"{len(trajectory) - 1} moves  {report.collisions} collisions")
    plot_mission(grid, trajectory, out_dir / "mission.png", no_fly=flown.no_fly, title=title,
                 track=flown.track, sweeps=focus_sweeps(grid, trajectory, flown.spec), unmapped=flown.unmapped,
                 detected={tuple(e["cell"]) for e in flown.detection_log})
    (out_dir / "mission.json").write_text(json.dumps({
        "map": map_yaml, "start": list(start), "instruction": instruction,
        "coverage_rate": report.coverage_rate, "duplicate_rate": report.duplicate_rate,
        "no_fly": [list(c) for c in sorted(flown.no_fly)],
        "entered_no_fly": sorted({c for c in trajectory if c in flown.no_fly}),
        "collisions": report.collisions, "plans": report.plans, "elapsed_s": report.elapsed_s,
        "autopilot": report.autopilot, "flight_s": report.flight_s, "s_per_cell": report.s_per_cell,
        "max_localization_error_m": report.max_localization_error_m, "fix_error_m": report.fix_error_m,
        "trajectory": [list(c) for c in trajectory],
        "valid": validate_plan(flown.world, trajectory[0], trajectory[1:]) == [] if trajectory else False,
        "unmapped": [list(c) for c in report.unmapped], "detections": report.detections,
        "detection_log": flown.detection_log, "obstacle_replans": report.obstacle_replans,
        "reachable_coverage_rate": report.reachable_coverage_rate,
        "map_obstacle_entries": report.map_obstacle_entries,
        "counted_by": report.counted_by, "outside_entries": report.outside_entries, "truth": report.truth,
        "flew_on": report.flew_on,
    }, indent=2))


def print_summary(report: MissionReport, grid: GridMap, out: str, recorded: bool, time_scale: float,
                  unmapped: bool) -> bool:
    """Print what was flown; True when the mission is complete (covered, no collision, no
    no-fly entry)."""
    for line in report.messages:
        print(" ", line)
    if report.trajectory:
        print(render_plan(grid, report.trajectory[0], report.trajectory[1:]))
    print(f"flown {len(report.trajectory) - 1} moves in {report.elapsed_s:.1f} s wall: "
          f"CR {report.coverage_rate:.2%}, DR {report.duplicate_rate:.2%}, collisions {report.collisions}, "
          f"no-fly entries {report.no_fly_entries}"
          + (f", outside the field {report.outside_entries}" if report.truth else "")
          + f" (by {report.counted_by}), "
          f"{report.plans} plans, worst localization error {report.max_localization_error_m:.2f} m"
          + (f" (radar fixes vs their scans' poses: median {report.fix_error_m['median']:.3f} m, "
             f"max {report.fix_error_m['max']:.2f} m)" if report.fix_error_m else "") + ", "
          f"vehicle {report.vehicle_mode}")
    if report.s_per_cell:
        print(f"  pace: {report.s_per_cell:.2f} s a move ({report.flight_s:.1f} s from the start to the last cell"
              f"{', sim time x' + format(time_scale, 'g') if not report.autopilot else ''})")
    if report.flew_on:
        print(f"  the autopilot flew on {report.flew_on}")
    for line in truth_lines(report.truth, report.counted_by) if report.truth else []:
        print(" ", line)
    for d in report.detections:
        when = (f"detected {d['distance_m']:.1f} m away, " + ("before" if d["detected_before_adjacent"] else "AFTER")
                + " the vehicle was next to it") if d["detected"] else "NOT DETECTED"
        print(f"  unmapped obstacle {tuple(d['cell'])}: {when}")
    if unmapped:
        print(f"  {report.obstacle_replans} replans for obstacles on the plan; CR of reachable free cells "
              f"{report.reachable_coverage_rate:.2%}")
    print(f"wrote {out}/mission.png and {out}/mission.json"
          + (f"; the mission's bag: {out}/bag (skypilot regress {out}/bag --out out/regress)" if recorded else ""))
    ok = report.covered and report.collisions == 0 and report.no_fly_entries == 0 and report.outside_entries == 0
    print("MISSION COMPLETE" if ok else "MISSION INCOMPLETE" + (f": {report.ended}" if report.ended else ""))
    return ok
