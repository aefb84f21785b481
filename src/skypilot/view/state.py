"""The latest of every input the live view shows, and its JSON snapshot.

The node turns each ROS message into the plain values below (no message types here) and
calls the matching ``set_*``; the page polls :meth:`ViewState.snapshot`, Foxglove gets
:mod:`skypilot.view.foxglove_json` built from the same state. Every input has an age, so a
client can tell live data from data that stopped coming.
"""

from __future__ import annotations

import json
import math
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from skypilot.errors import SkypilotError
from skypilot.view.picture import Cell, classify, palette

Point = tuple[float, float]
TRACK_POINTS = 4000  # the flown track kept (a point every 0.1 m or more: kilometres of flight)
TRACK_STEP_M = 0.1


@dataclass
class Field:
    """The coverage map's geometry and state."""

    width: int
    height: int
    resolution: float
    origin: Point
    obstacles: list[bool]
    visits: list[int]
    coverage_rate: float = 0.0
    duplicate_rate: float = 0.0
    current_cell: Cell | None = None

    def cell_of(self, x: float, y: float) -> Cell:
        return (math.floor((x - self.origin[0]) / self.resolution), math.floor((y - self.origin[1]) / self.resolution))

    def centre(self, cell: Cell) -> Point:
        return (self.origin[0] + (cell[0] + 0.5) * self.resolution, self.origin[1] + (cell[1] + 0.5) * self.resolution)


@dataclass
class Plan:
    plan_id: int
    start: Cell
    cells: list[Cell]
    waypoints: list[Point]  # ENU metres
    instruction: str = ""
    backend: str = ""
    predicted_coverage_rate: float = 0.0
    compliance: float = 1.0


def focus_sweeps(fld: Field, waypoints: Sequence[Point], tolerance: float = 1e-3) -> list[list[Point]]:
    """The runs of waypoints that are not cell centres: the sub-cell sweeps of focus regions,
    each with the centre-or-sweep point before it so the drawn run joins the path."""
    runs: list[list[Point]] = []
    current: list[Point] = []
    for p in waypoints:
        cx, cy = fld.centre(fld.cell_of(*p))
        off = math.hypot(p[0] - cx, p[1] - cy) > tolerance * fld.resolution
        if off:
            current.append((float(p[0]), float(p[1])))
        elif current:
            runs.append(current)
            current = []
    if current:
        runs.append(current)
    return [r for r in runs if len(r) > 1]


def spec_words(spec_json: str) -> tuple[str, dict[str, Any] | None]:
    """The mission spec said back in words: its ``summary`` (the planner's one line) when it has
    one, else the directives described by :meth:`skypilot.mission.MissionSpec.summary`."""
    try:
        data = json.loads(spec_json)
    except (json.JSONDecodeError, RecursionError):
        return "the planner's mission spec is not JSON", None
    if not isinstance(data, dict):
        return "the planner's mission spec is not an object", None
    summary = data.get("summary") or data.get("said") or data.get("said_back")
    if isinstance(summary, str) and summary:
        return summary, data
    from skypilot.mission import MissionSpec  # noqa: PLC0415 - light import at start

    try:
        return "; ".join(MissionSpec.from_dict(data, validate=False).summary().splitlines()), data
    except (SkypilotError, ValueError, TypeError, KeyError):
        return str(data.get("text", "")), data


@dataclass
class ViewState:
    """Thread-safe: ROS callbacks write, HTTP threads and the Foxglove timer read."""

    clock: Callable[[], float] = time.monotonic
    field_: Field | None = None
    prior_obstacles: list[bool] | None = None
    plan: Plan | None = None
    pose: tuple[float, float, float] | None = None  # x, y, yaw (ENU)
    track: deque[Point] = field(default_factory=lambda: deque(maxlen=TRACK_POINTS))
    scan: dict[str, Any] | None = None
    spec_json: str = ""
    vehicle: dict[str, Any] = field(default_factory=dict)
    diagnostics: dict[str, dict[str, Any]] = field(default_factory=dict)
    action: dict[str, Any] = field(default_factory=dict)
    no_fly: frozenset[Cell] = frozenset()
    last_result: dict[str, Any] = field(default_factory=dict)  # the last command's answer
    _stamps: dict[str, float] = field(default_factory=dict)
    _lock: threading.RLock = field(default_factory=threading.RLock)

    def _seen(self, what: str) -> None:
        self._stamps[what] = self.clock()

    def set_field(self, fld: Field) -> None:
        with self._lock:
            self.field_ = fld
            self._seen("coverage")

    def set_prior(self, obstacles: list[bool]) -> None:
        with self._lock:
            self.prior_obstacles = obstacles
            self._seen("map")

    def set_plan(self, plan: Plan) -> None:
        with self._lock:
            self.plan = plan
            self._seen("plan")

    def set_pose(self, x: float, y: float, yaw: float) -> None:
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        with self._lock:
            self.pose = (x, y, yaw if math.isfinite(yaw) else 0.0)
            if not self.track or math.dist(self.track[-1], (x, y)) >= TRACK_STEP_M:
                self.track.append((x, y))
            self._seen("pose")

    def set_scan(self, scan: dict[str, Any]) -> None:
        with self._lock:
            self.scan = scan
            self._seen("scan")

    def set_spec(self, spec_json: str) -> None:
        with self._lock:
            self.spec_json = spec_json
            _words, data = spec_words(spec_json)
            avoid: set[Cell] = set()
            for d in (data or {}).get("directives", []) if isinstance(data, dict) else []:
                if isinstance(d, dict) and d.get("kind") == "avoid":
                    avoid.update((int(c[0]), int(c[1])) for c in d.get("cells", [])
                                 if isinstance(c, list) and len(c) == 2)
            self.no_fly = frozenset(avoid)
            self._seen("spec")

    def set_vehicle(self, vehicle: dict[str, Any]) -> None:
        with self._lock:
            self.vehicle = vehicle
            self._seen("vehicle")

    def set_diagnostic(self, name: str, level: int, message: str, values: dict[str, str]) -> None:
        with self._lock:
            self.diagnostics[name] = {"level": level, "message": message, "values": values}
            self._seen("diagnostics")

    def set_action(self, action: dict[str, Any]) -> None:
        with self._lock:
            self.action = {**self.action, **action}
            self._seen("action")

    def ages(self) -> dict[str, float]:
        now = self.clock()
        with self._lock:
            return {k: round(now - t, 3) for k, t in self._stamps.items()}

    def classes(self) -> list[int] | None:
        with self._lock:
            f = self.field_
            if f is None:
                return None
            return classify(f.width, f.height, f.obstacles, f.visits, self.prior_obstacles, self.no_fly)

    def metrics(self) -> dict[str, Any]:
        with self._lock:
            f = self.field_
            if f is None:
                return {}
            classes = self.classes() or []
            covered = sum(1 for c in classes if c == 1)
            left = sum(1 for c in classes if c == 0)
            return {"coverage_rate": f.coverage_rate, "duplicate_rate": f.duplicate_rate,
                    "cells_covered": covered, "cells_left": left,
                    "plan_id": self.plan.plan_id if self.plan else 0}

    def snapshot(self) -> dict[str, Any]:
        """Everything the page draws, as JSON-ready values."""
        with self._lock:
            f, plan = self.field_, self.plan
            words, _ = spec_words(self.spec_json) if self.spec_json else ("", None)
            snap: dict[str, Any] = {
                "palette": palette(), "ages": self.ages(), "metrics": self.metrics(),
                "field": None if f is None else {
                    "width": f.width, "height": f.height, "resolution": f.resolution, "origin": list(f.origin),
                    "classes": self.classes(), "current_cell": list(f.current_cell) if f.current_cell else None},
                "plan": None if plan is None or f is None else {
                    "plan_id": plan.plan_id, "start": list(plan.start), "cells": [list(c) for c in plan.cells],
                    "waypoints": [list(p) for p in plan.waypoints], "sweeps": [[list(p) for p in run] for run in
                                                                              focus_sweeps(f, plan.waypoints)],
                    "instruction": plan.instruction, "backend": plan.backend,
                    "predicted_coverage_rate": plan.predicted_coverage_rate, "compliance": plan.compliance},
                "pose": None if self.pose is None else {"x": self.pose[0], "y": self.pose[1], "yaw": self.pose[2],
                                                        "cell": list(f.cell_of(self.pose[0], self.pose[1])) if f else None},
                "track": [[round(x, 3), round(y, 3)] for x, y in self.track],
                "spec": {"words": words, "json": self.spec_json},
                "vehicle": dict(self.vehicle), "action": dict(self.action),
                "diagnostics": dict(self.diagnostics), "last_result": dict(self.last_result),
            }
            return snap
