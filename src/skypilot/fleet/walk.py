"""One drone's walk over its part, planned by the project's own planners at a fixed effort.

The part is handed to the planner as coverage: every required cell that is not in the part
(the other drones' cells too) is marked visited, so ``grounded`` (no spec) or ``mission`` (a spec: its stages, focus sweeps,
rapid and skip prices hold on every walk) plans the shortest walk it finds over exactly the
part, from the drone's cell, on the shared no-fly set. The walk may cross other parts (that is
allowed; the schedule keeps drones apart). A fresh planner per call: no warm start carries
over between drones or between balancing steps, so the same inputs give the same walk.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState, validate_plan
from skypilot.fleet.drone import Drone
from skypilot.fleet.task import FleetTask
from skypilot.grid import Cell
from skypilot.planners.base import Plan
from skypilot.planners.grounded import GroundedPlanner
from skypilot.planners.mission import MissionPlanner

Point = tuple[float, float]


@dataclass(frozen=True)
class WalkEffort:
    """The fixed search effort of one walk (counts, never the clock)."""

    kicks: int = 300  # closure search (fields under 600 free cells): ILS kicks of the plan
    large_kicks: int = 100  # grid kernel (large fields): kicks per 100 cells searched
    seed: int = 0


@dataclass
class DroneWalk:
    """A drone's planned walk: ``cells`` from its start (start excluded, the validator's form),
    ``points`` the flown points from the start in cell units (sub-cell sweeps in focus cells),
    ``length`` their path length in cell sides and ``seconds`` at the drone's speed."""

    drone: Drone
    cells: list[Cell]
    points: list[Point]
    length: float
    seconds: float
    problems: list[str] = field(default_factory=list)
    extras: dict[str, Any] = field(default_factory=dict)

    @property
    def moves(self) -> int:
        return len(self.cells)

    @property
    def valid(self) -> bool:
        return not self.problems


def plan_walk(task: FleetTask, i: int, part: np.ndarray, effort: WalkEffort, keep_out: frozenset[Cell] = frozenset()) -> DroneWalk:
    """Drone ``i``'s walk over ``part`` (H x W bool, the cells it must cover); ``keep_out``: cells
    it must not fly through this time (a re-route around other drones), on top of the no-fly set."""
    drone = task.drones[i]
    visits = task.coverage.visits.copy()
    others = task.want & ~part  # other parts and the other drones' cells: not this walk's to cover
    others[drone.start[1], drone.start[0]] = False  # its own cell as it is (a focus cell there is swept first)
    visits[others] = np.maximum(visits[others], 1)
    cov = CoverageState(visits)
    if not part.any():
        return _walk(task, drone, [], None)
    plan = _planner(task, effort).plan(task.grid, cov, drone.start, spec=task.spec, no_fly=task.no_fly | keep_out)
    return _walk(task, drone, [(int(x), int(y)) for x, y in plan.cells], plan)


def _planner(task: FleetTask, effort: WalkEffort) -> GroundedPlanner | MissionPlanner:
    if task.spec is None:
        return GroundedPlanner(default_kicks=effort.kicks, large_kicks=effort.large_kicks, search_threads=1, seed=effort.seed)
    return MissionPlanner(default_kicks=effort.kicks, seed=effort.seed,
                          grounded_params={"large_kicks": effort.large_kicks, "search_threads": 1})


def _walk(task: FleetTask, drone: Drone, cells: list[Cell], plan: Plan | None) -> DroneWalk:
    pts: list[Point]
    raw = None if plan is None else plan.extras.get("waypoints")
    if raw:
        pts = [(float(p[0]), float(p[1])) for p in raw]
    else:
        pts = [(float(drone.start[0]), float(drone.start[1]))] + [(float(x), float(y)) for x, y in cells]
    length = path_length(pts)
    problems = validate_plan(task.grid, drone.start, cells, task.no_fly)
    return DroneWalk(drone, cells, pts, length, drone.seconds(length, task.grid.resolution), problems,
                     {} if plan is None else {"planner": plan.planner, "search_capped": bool(plan.extras.get("search_capped", False))})


def path_length(pts: list[Point]) -> float:
    """Length of a polyline in cell sides."""
    return float(sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:])))
