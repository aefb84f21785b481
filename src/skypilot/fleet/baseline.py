"""The simple baseline the bench compares with: N equal strips, drones taken by their start's
coordinate, each strip's walk by the same planner and effort, no balancing on walk lengths
(vertical or horizontal strips: the field's longer side is cut)."""

from __future__ import annotations

import time

from skypilot.fleet.balance import plan_split
from skypilot.fleet.bound import makespan_bound
from skypilot.fleet.deconflict import deconflict
from skypilot.fleet.planner import FleetPlan, FleetPlanner
from skypilot.fleet.strips import coordinate_order, strip_owner
from skypilot.fleet.task import FleetTask


def strip_baseline(task: FleetTask, planner: FleetPlanner | None = None) -> FleetPlan:
    planner = planner or FleetPlanner()
    t0, c0 = time.perf_counter(), time.process_time()
    vertical = task.grid.width >= task.grid.height
    owner = strip_owner(task, vertical, coordinate_order(task, vertical))
    split = plan_split(task, owner, planner.final_effort)
    res = task.grid.resolution
    step = min(res / d.speed_m_s for d in task.drones)
    sched = deconflict(split.walks, res, planner.dwell_steps * step, planner.margin * step)
    bound = makespan_bound(task)
    return FleetPlan(task, owner, split.walks, sched, bound, time.perf_counter() - t0, time.process_time() - c0)
