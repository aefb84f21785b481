"""fleet_coordinator: one node over the namespaced per-drone graphs (/uav1, /uav2, ...).

Subscribes each drone's ``/<ns>/coverage_map`` (its visits, the obstacles its radar found, its
cell) and ``/<ns>/vehicle_state`` (``link_lost``); keeps the fleet in
``skypilot.fleet.FleetCoordinator``; publishes per drone ``/<ns>/fleet_coverage_map``
(CoverageMap, transient local): the merged coverage with every cell of the other drones' parts
marked visited. Each drone's planner takes that as its coverage map (remap ``coverage_map:=
fleet_coverage_map``, ``coverage_map_sources: [/fleet_coordinator]``), so it plans only its
part, unchanged, and a cell one drone covers leaves the others' plans at their next replan.
The fleet is split once every drone has reported its cell, again when an obstacle is found,
and when a drone's link is lost or its bridge ends its flight by itself (a stall, its own
landing or return, a breach, PX4 leaving OFFBOARD: its cells go to the others, and it holds the
cell it is in until it is on the ground). ``/fleet/plan_set`` (std_msgs/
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
import re
from collections.abc import Callable
from functools import partial
from typing import Any, TypeVar

import numpy as np
import skypilot_common.parameters as P
from geometry_msgs.msg import PoseStamped
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from skypilot_common.diagnostics import OK, WARN, Health
from skypilot_common.faults import FaultCounter
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_common.runner import run_node
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from skypilot_planner.conversions import cell_of_pose, coverage_map_msg, grid_from_coverage_map
from std_msgs.msg import String
from std_srvs.srv import Trigger

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.executive_progress import BRIDGE_ENDED_STATES, BRIDGE_FLYING_STATES
from skypilot.fleet import Drone, FleetCoordinator, FleetError
from skypilot.fleet.gate import PlanGate, Release, check_walk, point_steps
from skypilot.grid import GridError, GridMap
from skypilot_fleet.fleet_action import FleetMissionServer

# each drone costs 4 subscriptions, 3 publishers and 7 service clients here, and the gate's
# schedule grows with the square of the fleet: a fleet is a handful of drones, not a swarm
MAX_DRONES = 16
# a ROS namespace token: the drone's topics are /<name>/...
# A drone's bridge ended its flight by itself (CoverageSearch's FLIGHT_ENDED): a stall, its own
# landing or return, a breach, PX4 leaving OFFBOARD. A hold is not: the operator's or the
# fleet's own cancel.
BRIDGE_SELF_ENDS = BRIDGE_ENDED_STATES - {"holding"}
DRONE_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")
PARAMETERS: tuple[P.ParamSpec, ...] = (
    P.ParamSpec("drones", ["uav1", "uav2"], f"the fleet: 1-{MAX_DRONES} distinct namespace names (/<name>/...)"),
    P.ParamSpec("speed_m_s", 5.0, "every drone's cruise speed, for the split and the gate's schedule",
                lo=0.0, hi=100.0, lo_open=True),
    P.ParamSpec("deconflict_in_flight", True, "send each planner's plan to its bridge in segments (the gate); "
                "false: whole"),
    P.ParamSpec("land_when_done", True, "land a drone whose planner has nothing left to plan"),
)
M = TypeVar("M")


def check_drones(names: list[str]) -> list[str]:
    """The ``drones`` parameter, or RefusedInputError naming what is wrong with it, one line."""
    if not 1 <= len(names) <= MAX_DRONES:
        raise RefusedInputError(f"drones must name 1-{MAX_DRONES} drones, got {len(names)}")
    bad = [n for n in names if not DRONE_NAME.fullmatch(n)]
    if bad:
        raise RefusedInputError(f"drones must be namespace names (a letter, then letters, digits or _: uav1), "
                                f"got {bad[0]!r}")
    if len(set(names)) != len(names):
        raise RefusedInputError(f"drones must be distinct namespace names (uav1, uav2, ...), got {names!r}")
    return names


class FleetCoordinatorNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("fleet_coordinator", **kwargs)
        v = P.declare(self, PARAMETERS)
        names = self.names = check_drones(list(v["drones"]))
        self.speed = float(v["speed_m_s"])
        self.health = Health(self)
        self.health.set(OK, "waiting for every drone's coverage map")
        self.faults = FaultCounter()
        self.coord: FleetCoordinator | None = None
        self.latest: dict[str, CoverageMap] = {}
        self.states: dict[str, VehicleState] = {}
        self.cells: dict[str, tuple[int, int]] = {}
        self.view_pubs = {n: self.create_publisher(CoverageMap, f"/{n}/fleet_coverage_map", LATCHED) for n in names}
        self.plan_pub = self.create_publisher(String, "/fleet/plan_set", LATCHED)
        self.gate = PlanGate(names, speed_m_s=self.speed, enforce=bool(v["deconflict_in_flight"]))
        self.plans: dict[str, PathPlan] = {}
        self.land_when_done = bool(v["land_when_done"])
        self.landing: set[str] = set()
        self.flown: set[str] = set()  # drones whose bridge has reported flying (a state before that is no end)
        self.ended: dict[str, str] = {}  # drones whose bridge ended the flight by itself, and why
        self.land_clients = {n: self.create_client(Trigger, f"/{n}/mavlink_bridge/land") for n in names}
        self.grid: GridMap | None = None
        self.gate_pub = self.create_publisher(String, "/fleet/gate", LATCHED)
        self.segment_pubs = {n: self.create_publisher(PathPlan, f"/{n}/path_plan", LATCHED) for n in names}
        for n in names:
            self._subscribe(CoverageMap, f"/{n}/coverage_map", self.on_coverage, n, LATCHED)
            self._subscribe(VehicleState, f"/{n}/vehicle_state", self.on_state, n, RELIABLE)
            self._subscribe(PathPlan, f"/{n}/planned_path", self.on_plan, n, RELIABLE)
            self._subscribe(PoseStamped, f"/{n}/vehicle_pose", self.on_pose, n, SENSOR)
        self.create_timer(1.0, self.health.publish)
        self.mission = FleetMissionServer(self)
        self.get_logger().info(f"fleet_coordinator ready for {', '.join(names)}")

    def _subscribe(self, kind: type[M], topic: str, callback: Callable[[str, M], None], name: str, qos: Any) -> None:
        self.create_subscription(kind, topic, partial(self._guarded, callback, name), qos)

    def _guarded(self, callback: Callable[[str, M], None], name: str, msg: M) -> None:
        """One drone's message handled: a refused one is a one-line warning, any other error is
        logged with its traceback and counted on /diagnostics; the coordinator goes on."""
        try:
            callback(name, msg)
        except SkypilotError as exc:
            self.get_logger().warning(f"{name}: {type(msg).__name__} refused: {exc}", throttle_duration_sec=2.0)
            self.health.set(WARN, f"{name}: {type(msg).__name__} refused: {exc}")
        except Exception as exc:  # noqa: BLE001 - counted and logged with its traceback, never fatal
            self.faults.report(self, self.health, f"{type(msg).__name__}_callback", exc)

    def on_coverage(self, name: str, msg: CoverageMap) -> None:
        """A drone's coverage map; one of another size than the fleet's field, or whose current
        cell is off the field, is refused (the drone's last good map stands)."""
        grid, _ = grid_from_coverage_map(msg)
        field = self._field_size(name)
        if field is not None and (grid.width, grid.height) != field:
            raise RefusedInputError(f"its map is {grid.width} x {grid.height}, the fleet's field {field[0]} x {field[1]}")
        cell = (int(msg.current_cell.x), int(msg.current_cell.y))
        if msg.has_current_cell and not grid.in_bounds(cell):
            raise RefusedInputError(f"its current cell {cell} is off the {grid.width} x {grid.height} field")
        self.latest[name] = msg
        self.grid = grid
        if msg.has_current_cell:
            self.cells[name] = cell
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

    def _field_size(self, name: str) -> tuple[int, int] | None:
        """The fleet's field (width, height): the split's, or before it the other drones' maps'."""
        if self.coord is not None:
            return self.coord.grid.width, self.coord.grid.height
        return next(((int(m.width), int(m.height)) for n, m in self.latest.items() if n != name), None)

    def _report(self, name: str, msg: CoverageMap) -> bool:
        assert self.coord is not None
        grid, visits = grid_from_coverage_map(msg)
        return self.coord.report(name, visits=visits, obstacles=grid.obstacles, cell=self.cells.get(name))

    def on_state(self, name: str, msg: VehicleState) -> None:
        self.states[name] = msg
        coming_down = name in self.landing or name in self.ended
        if coming_down and name not in self.gate.lost and (not msg.armed or msg.position_enu.z < 0.3):
            self.get_logger().info(f"{name}: on the ground, its cell is free")
            self.gate.lose(name)
            self._release()
        if msg.bridge_state in BRIDGE_FLYING_STATES:
            self.flown.add(name)
        if self.coord is None or name in self.coord.lost:
            return
        if msg.link_lost:
            self._hand_over(name, "link lost")
        elif name in self.flown and name not in self.landing and msg.bridge_state in BRIDGE_SELF_ENDS:
            why = f"its bridge is {msg.bridge_state}: {msg.health_message or msg.status_text or 'no reason given'}"
            self.ended[name] = why
            self._hand_over(name, why)

    def _hand_over(self, name: str, why: str) -> None:
        """Drone ``name`` flies no more: its cells go to the others. A lost link holds no cell (where
        it is is not known); a flight its bridge ended holds the cell it is in until it is down."""
        assert self.coord is not None
        self.get_logger().warning(f"{name}: {why}; its cells go to the others")
        self.coord.lost.add(name)
        if name in self.ended:
            self.gate.halt(name)
        else:
            self.gate.lose(name)
        self._resplit(f"{name}: {why}")
        self._release()

    # --- in-flight deconfliction: plans on to the bridges in segments ---
    def on_plan(self, name: str, msg: PathPlan) -> None:
        if name in self.gate.lost or name in self.ended:  # it flies no more: nothing is sent to it
            return
        start, cells = (int(msg.start.x), int(msg.start.y)), [(int(c.x), int(c.y)) for c in msg.cells]
        if self.grid is None:  # its planner plans from the fleet's map: a plan before one is not the fleet's
            raise RefusedInputError("a plan before any coverage map: the field is not known yet")
        check_walk(name, start, cells, self.grid.obstacles.shape)
        self.gate.set_plan(name, start, cells)
        self.plans[name] = msg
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
            cell = cell_of_pose(self.grid, msg.pose)  # a pose that is not finite: refused (one line)
        except GridError:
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
        try:
            plan = self.coord.resplit()
        except FleetError as exc:  # e.g. every drone lost or landed: the last plan set stands
            self.get_logger().warning(f"no new plan set ({why}): {exc}")
            return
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
