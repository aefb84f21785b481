"""fleet_coordinator: one node over the namespaced per-drone graphs (/uav1, /uav2, ...).

Subscribes each drone's ``/<ns>/coverage_map`` (its visits, the obstacles its radar found, its
cell) and ``/<ns>/vehicle_state`` (``link_lost``); keeps the fleet in
``skypilot.fleet.FleetCoordinator``; publishes per drone ``/<ns>/fleet_coverage_map``
(CoverageMap, transient local): the merged coverage with every cell of the other drones' parts
marked visited. Each drone's planner takes that as its coverage map (remap ``coverage_map:=
fleet_coverage_map``, ``coverage_map_sources: [/fleet_coordinator]``), so it plans only its
part, unchanged, and a cell one drone covers leaves the others' plans at their next replan.
The fleet is split once every drone has reported its cell, again when an obstacle is found,
and when a drone's link is lost (its cells go to the others). ``/fleet/plan_set`` (std_msgs/
String JSON, transient local) reports every published plan set: parts, makespan, lower bound,
conflicts found / resolved / left, validity.

In-flight deconfliction (``deconflict_in_flight``, default true): each drone's planner
publishes its plan on ``/<ns>/planned_path`` (remap ``path_plan:=planned_path``) and the
coordinator sends it on to that drone's bridge on ``/<ns>/path_plan`` in segments
(``skypilot.fleet.gate.PlanGate``): a drone is sent a cell only when no other drone holds it
and no other is to pass it first, so it waits in its cell until the other has passed. The
drones' cells come from ``/<ns>/vehicle_pose``. ``/fleet/gate`` (String JSON) says per drone
the step reached, the step released and what it waits for. False: plans go on whole.
A drone whose planner has nothing left to plan (an empty plan: its part is flown) is landed
(``land_when_done``, default true: hovering, it would hold its cell against the others for
good); it holds its cell until it is on the ground, and takes no part in later splits.

Serves ``/fleet/coverage_search`` (skypilot_msgs/FleetCoverageSearch, ``fleet_action``): one
goal flies one fleet mission, with per-drone feedback.
"""

from __future__ import annotations

import json

import numpy as np
from geometry_msgs.msg import PoseStamped
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.runner import run_node
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from skypilot_planner.conversions import cell_of_pose, coverage_map_msg, grid_from_coverage_map
from std_msgs.msg import String
from std_srvs.srv import Trigger

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.fleet import Drone, FleetCoordinator
from skypilot.fleet.gate import PlanGate, Release, point_steps
from skypilot_fleet.fleet_action import FleetMissionServer


class FleetCoordinatorNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("fleet_coordinator", **kwargs)
        names = list(self.declare_parameter("drones", ["uav1", "uav2"]).value)
        if not names or len(set(names)) != len(names) or any(not n or "/" in n for n in names):
            raise RefusedInputError(f"drones must be distinct namespace names (uav1, uav2, ...), got {names!r}")
        self.names = names
        self.speed = float(self.declare_parameter("speed_m_s", 5.0).value)
        self.coord: FleetCoordinator | None = None
        self.latest: dict[str, CoverageMap] = {}
        self.states: dict[str, VehicleState] = {}
        self.cells: dict[str, tuple[int, int]] = {}
        self.view_pubs = {n: self.create_publisher(CoverageMap, f"/{n}/fleet_coverage_map", LATCHED) for n in names}
        self.plan_pub = self.create_publisher(String, "/fleet/plan_set", LATCHED)
        self.gate = PlanGate(names, speed_m_s=self.speed, enforce=bool(self.declare_parameter("deconflict_in_flight", True).value))
        self.plans: dict[str, PathPlan] = {}
        self.land_when_done = bool(self.declare_parameter("land_when_done", True).value)
        self.landing: set[str] = set()
        self.land_clients = {n: self.create_client(Trigger, f"/{n}/mavlink_bridge/land") for n in names}
        self.grid = None
        self.gate_pub = self.create_publisher(String, "/fleet/gate", LATCHED)
        self.segment_pubs = {n: self.create_publisher(PathPlan, f"/{n}/path_plan", LATCHED) for n in names}
        for n in names:
            self.create_subscription(CoverageMap, f"/{n}/coverage_map", lambda m, n=n: self.on_coverage(n, m), LATCHED)
            self.create_subscription(VehicleState, f"/{n}/vehicle_state", lambda m, n=n: self.on_state(n, m), RELIABLE)
            self.create_subscription(PathPlan, f"/{n}/planned_path", lambda m, n=n: self.on_plan(n, m), RELIABLE)
            self.create_subscription(PoseStamped, f"/{n}/vehicle_pose", lambda m, n=n: self.on_pose(n, m), SENSOR)
        self.mission = FleetMissionServer(self)
        self.get_logger().info(f"fleet_coordinator ready for {', '.join(names)}")

    def on_coverage(self, name: str, msg: CoverageMap) -> None:
        try:
            grid, visits = grid_from_coverage_map(msg)
        except SkypilotError as exc:
            self.get_logger().error(f"{name}: coverage map refused: {exc}")
            return
        self.latest[name] = msg
        self.grid = grid
        if msg.has_current_cell:
            self.cells[name] = (int(msg.current_cell.x), int(msg.current_cell.y))
        if self.coord is None:
            if all(n in self.cells for n in self.names):
                self.coord = FleetCoordinator(grid, [Drone(n, self.cells[n], self.speed) for n in self.names])
                for n in self.names:
                    self._report(n, self.latest[n])
                self._resplit("every drone reported its cell")
            return
        if self._report(name, msg):
            self._resplit(f"{name} found an obstacle")
        else:
            self._publish_views()

    def _report(self, name: str, msg: CoverageMap) -> bool:
        assert self.coord is not None
        grid, visits = grid_from_coverage_map(msg)
        if grid.obstacles.shape != self.coord.grid.obstacles.shape:
            self.get_logger().error(f"{name}: its map is {grid.width} x {grid.height}, the fleet's field is not")
            return False
        return self.coord.report(name, visits=visits, obstacles=grid.obstacles, cell=self.cells.get(name))

    def on_state(self, name: str, msg: VehicleState) -> None:
        self.states[name] = msg
        if name in self.landing and name not in self.gate.lost and (not msg.armed or msg.position_enu.z < 0.3):
            self.get_logger().info(f"{name}: on the ground, its cell is free")
            self.gate.lose(name)
            self._release()
        if self.coord is None or not msg.link_lost or name in self.coord.lost:
            return
        self.get_logger().warning(f"{name}: link lost, its cells go to the others")
        self.coord.lost.add(name)
        self.gate.lose(name)
        self._resplit(f"{name} lost")
        self._release()

    # --- in-flight deconfliction: plans on to the bridges in segments ---
    def on_plan(self, name: str, msg: PathPlan) -> None:
        if name in self.gate.lost:
            return
        self.plans[name] = msg
        self.gate.set_plan(name, (msg.start.x, msg.start.y), [(c.x, c.y) for c in msg.cells])
        if not msg.cells and self.land_when_done and self.gate.drones[name].sent and name not in self.landing:
            self._land(name)
        self._release()

    def _land(self, name: str) -> None:
        """Drone ``name`` has flown its part: land it (it leaves the fleet's later splits)."""
        self.get_logger().info(f"{name}: its part is flown, landing it")
        self.landing.add(name)
        if self.coord is not None:
            self.coord.lost.add(name)
        if self.land_clients[name].service_is_ready():
            self.land_clients[name].call_async(Trigger.Request())
        else:
            self.get_logger().error(f"{name}: no land service: it hovers where it is")

    def on_pose(self, name: str, msg: PoseStamped) -> None:
        if self.grid is None or name in self.gate.lost:
            return
        try:
            cell = cell_of_pose(self.grid, msg.pose)
        except ValueError:
            return  # off the field: the bridge's geofence answers that, not the gate
        if cell != self.gate.drones[name].cell:
            self.gate.moved(name, cell)
            self._release()

    def _release(self) -> None:
        for r in self.gate.releases():
            self.segment_pubs[r.name].publish(self._segment(r))
        self.gate_pub.publish(String(data=json.dumps({
            n: {"at": d.at, "released": d.released, "steps": len(d.steps), "cell": list(d.cell) if d.cell else None,
                "waiting_on": d.waiting_on, "waits": d.waits, "lost": n in self.gate.lost,
                "landing": n in self.landing}
            for n, d in self.gate.drones.items()})))

    def _segment(self, r: Release) -> PathPlan:
        """The drone's plan from step ``r.first`` to ``r.last``: its cells, and its waypoints
        (sub-cell sweeps kept) from the last point of the first step on."""
        plan = self.plans[r.name]
        out = PathPlan()
        for f in ("header", "plan_id", "instruction", "mission_spec_json", "backend", "compliance", "explanation"):
            setattr(out, f, getattr(plan, f))
        out.start.x, out.start.y = self.gate.drones[r.name].steps[r.first]
        out.cells = list(plan.cells[r.first:r.last])
        steps = self.gate.drones[r.name].steps
        cells_of = None if self.grid is None else [self.grid.cell_at(p.x, p.y, clamp=True) for p in plan.waypoints]
        ks = point_steps(steps, cells_of) if cells_of else None
        if ks is not None:
            keep = [i for i, k in enumerate(ks) if r.first < k <= r.last]
            lead = max((i for i, k in enumerate(ks) if k == r.first), default=None)
            out.waypoints = [plan.waypoints[i] for i in ([lead] if lead is not None else []) + keep]
        return out

    def _resplit(self, why: str) -> None:
        assert self.coord is not None
        plan = self.coord.resplit()
        summary = plan.summary() | {"why": why, "parts": {n: [list(c) for c in plan.part(i)] for i, n in enumerate(plan.names)},
                                    "lost": sorted(self.coord.lost)}
        self.plan_pub.publish(String(data=json.dumps(summary)))
        s = plan.summary()
        self.get_logger().info(f"plan set ({why}): makespan {s['makespan_moves']} moves, bound {s['bound_s']:.1f} s, "
                               f"conflicts {s['conflicts_found']} found, {s['conflicts_left']} left, valid {s['valid']}")
        self._publish_views()

    def _publish_views(self) -> None:
        assert self.coord is not None
        grid = self.coord.field()
        for n in self.names:
            view = self.coord.view(n)
            cell = self.coord.positions[n]
            msg = coverage_map_msg(grid, CoverageState(np.clip(view, 0, 65535).astype(np.int32)), [cell],
                                   self.latest[n].header if n in self.latest else None)
            self.view_pubs[n].publish(msg)


def main(args: list[str] | None = None) -> None:
    run_node(FleetCoordinatorNode, args, executor=MultiThreadedExecutor)  # the action's calls wait on other callbacks
