"""Several drones cover one field together: the fleet planner (docs/fleet.md).

``FleetPlanner().plan(grid, coverage, drones, spec)`` splits the cells to cover among the
drones and plans each a walk (the project's planners, fixed effort), balanced on the walks'
times; the plan set carries its deconflicted schedule, the lower bound and its validity.
``replan_without`` gives a lost drone's cells to the others in one replan;
``fleet_compliance`` reads E over the fleet's union of paths.
"""

from skypilot.fleet.baseline import strip_baseline
from skypilot.fleet.bound import MakespanBound, makespan_bound
from skypilot.fleet.compliance import fleet_compliance, merged_trajectory
from skypilot.fleet.coordinator import FleetCoordinator
from skypilot.fleet.deconflict import Deconfliction, deconflict
from skypilot.fleet.drone import Drone, FleetError
from skypilot.fleet.loss import replan_without
from skypilot.fleet.mission import FleetMission, fly_fleet_mission, single_drone_time
from skypilot.fleet.planner import FleetPlan, FleetPlanner
from skypilot.fleet.schedule import Conflict, find_conflicts
from skypilot.fleet.task import FleetTask
from skypilot.fleet.walk import DroneWalk, WalkEffort

__all__ = ["Conflict", "Deconfliction", "Drone", "DroneWalk", "FleetCoordinator", "FleetError", "FleetPlan", "FleetPlanner", "FleetTask",
           "FleetMission", "MakespanBound", "WalkEffort", "deconflict", "find_conflicts", "fleet_compliance", "fly_fleet_mission", "makespan_bound",
           "merged_trajectory", "replan_without", "single_drone_time", "strip_baseline"]
