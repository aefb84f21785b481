"""Losing a drone: its link lost, its battery low, or told to land. Its cells go to the others in one replan.

``replan_without(plan, positions, coverage, lost)`` takes the fleet as it stands (each drone's
cell now, the merged coverage so far) and the names of the drones that are gone, and returns a
new plan set for the others over every cell still to cover, the lost drone's remaining cells
included: the same planner (first splits, balancing, deconfliction), from where the surviving
drones are. A lost drone's own cell counts as visited (it was flown).
"""

from __future__ import annotations

from skypilot.coverage import CoverageState
from skypilot.fleet.drone import Drone, FleetError
from skypilot.fleet.planner import FleetPlan, FleetPlanner
from skypilot.grid import Cell


def replan_without(plan: FleetPlan, positions: dict[str, Cell], coverage: CoverageState, lost: set[str],
                   planner: FleetPlanner | None = None) -> FleetPlan:
    """The plan set for the drones of ``plan`` not in ``lost``, from ``positions`` (name -> cell)."""
    task = plan.task
    names = [d.name for d in task.drones]
    unknown = sorted(lost - set(names))
    if unknown:
        raise FleetError(f"lost drone {unknown[0]!r} is not in the fleet ({', '.join(names)})")
    left = [d for d in task.drones if d.name not in lost]
    if not left:
        raise FleetError("every drone of the fleet is lost: nothing can fly the remaining cells")
    missing = [d.name for d in left if d.name not in positions]
    if missing:
        raise FleetError(f"drone {missing[0]}: its current cell is not known")
    survivors = [Drone(d.name, positions[d.name], d.speed_m_s, d.endurance_s, d.layer) for d in left]
    planner = planner or FleetPlanner()
    return planner.plan(task.grid, coverage, survivors, task.spec, task.no_fly)
