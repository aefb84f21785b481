"""A fleet mission flown in simulated time, with drones lost on the way (the core's end-to-end check).

``fly_fleet_mission(grid, drones, spec, losses)`` plans the fleet, flies every drone along its
walk and holds at its speed, and at each loss (drone name -> the second its link is cut) stops
that drone where it is, merges what every drone has flown so far into the coverage, and replans
the others from where they are (``replan_without``: one replan per loss). The result says what
was flown: every drone's trajectory, the mission's time, CR over the reachable cells, steps onto
obstacles or no-fly cells, and the conflicts each published plan set was checked for.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from skypilot.compliance import cell_of
from skypilot.coverage import CoverageState, validate_plan
from skypilot.fleet.drone import Drone, FleetError
from skypilot.fleet.loss import replan_without
from skypilot.fleet.planner import FleetPlan, FleetPlanner
from skypilot.fleet.schedule import point_times
from skypilot.grid import Cell, GridMap
from skypilot.mission import MissionSpec


@dataclass
class FleetMission:
    """What the fleet flew: cells per drone (start first), plan sets published, the time."""

    grid: GridMap
    flown: dict[str, list[Cell]]
    plans: list[FleetPlan]
    mission_s: float
    lost: list[str] = field(default_factory=list)
    no_fly: frozenset[Cell] = frozenset()

    @property
    def reachable_cr(self) -> float:
        """CR over the free cells reachable from the drones' starts (outside the no-fly set)."""
        starts = [path[0] for path in self.flown.values()]
        reach: set[Cell] = set()
        for s in starts:
            reach |= self.grid.reachable_from(s, self.no_fly)
        flown = {c for path in self.flown.values() for c in path}
        return len(reach & flown) / len(reach) if reach else 0.0

    @property
    def collisions(self) -> int:
        """Steps of any drone onto an obstacle, a no-fly cell or off the map, or not one 4-move."""
        return sum(len(validate_plan(self.grid, p[0], p[1:], self.no_fly)) for p in self.flown.values())

    @property
    def conflicts_left(self) -> int:
        return sum(len(p.schedule.left) for p in self.plans)

    @property
    def conflicts_found(self) -> int:
        return sum(len(p.schedule.found) for p in self.plans)


def fly_fleet_mission(grid: GridMap, drones: list[Drone], spec: MissionSpec | None = None,
                      losses: dict[str, float] | None = None, planner: FleetPlanner | None = None) -> FleetMission:
    planner = planner or FleetPlanner()
    losses = dict(losses or {})
    unknown = sorted(set(losses) - {d.name for d in drones})
    if unknown:
        raise FleetError(f"lost drone {unknown[0]!r} is not in the fleet")
    plan = planner.plan(grid, None, drones, spec)
    flown: dict[str, list[Cell]] = {d.name: [d.start] for d in drones}
    plans, lost, t0 = [plan], [], 0.0
    for name, t_cut in sorted(losses.items(), key=lambda kv: (kv[1], kv[0])):
        if name not in plan.names:
            continue
        at = max(0.0, t_cut - t0)
        positions = _advance(plan, flown, at)
        lost.append(name)
        coverage = CoverageState.from_trajectory(grid, [c for p in flown.values() for c in p])
        plan = replan_without(plan, {n: positions[n] for n in plan.names if n != name}, coverage, {name}, planner)
        plans.append(plan)
        t0 += at
    _advance(plan, flown, float("inf"))
    return FleetMission(grid, flown, plans, t0 + plan.makespan_s, lost, plan.task.no_fly)


def _advance(plan: FleetPlan, flown: dict[str, list[Cell]], until: float) -> dict[str, Cell]:
    """Append to ``flown`` every cell each drone of ``plan`` reaches by ``until`` (s into the
    plan); return where each drone is then (the last cell it reached)."""
    res = plan.task.grid.resolution
    where: dict[str, Cell] = {}
    for i, w in enumerate(plan.walks):
        times = point_times(w, plan.schedule.holds[i], res)
        path = flown[w.drone.name]
        reached = sum(1 for t in times if t <= until + 1e-9)
        cells = [w.drone.start, *w.cells]
        # points may be sub-cell sweeps (focus): the cell reached is that of the last point reached
        k = _cells_reached(w.points[:reached], cells)
        for c in cells[1:k]:
            if c != path[-1]:
                path.append(c)
        where[w.drone.name] = path[-1]
    return where


def _cells_reached(points: list[tuple[float, float]], cells: list[Cell]) -> int:
    """How many cells of ``cells`` (start included) the drone has entered after flying ``points``."""
    k = 1
    for p in points[1:]:
        c = cell_of(p)
        if k < len(cells) and c == cells[k]:
            k += 1
    return k


def single_drone_time(grid: GridMap, drone: Drone, spec: MissionSpec | None = None, planner: FleetPlanner | None = None) -> float:
    """The same mission flown by one drone alone (s): what the fleet's time is compared with."""
    return (planner or FleetPlanner()).plan(grid, None, [drone], spec).makespan_s
