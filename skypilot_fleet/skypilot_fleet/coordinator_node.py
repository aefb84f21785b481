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
"""

from __future__ import annotations

import json

import numpy as np
from rclpy.node import Node
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_common.runner import run_node
from skypilot_msgs.msg import CoverageMap, VehicleState
from skypilot_planner.conversions import coverage_map_msg, grid_from_coverage_map
from std_msgs.msg import String

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.fleet import Drone, FleetCoordinator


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
        self.cells: dict[str, tuple[int, int]] = {}
        self.view_pubs = {n: self.create_publisher(CoverageMap, f"/{n}/fleet_coverage_map", LATCHED) for n in names}
        self.plan_pub = self.create_publisher(String, "/fleet/plan_set", LATCHED)
        for n in names:
            self.create_subscription(CoverageMap, f"/{n}/coverage_map", lambda m, n=n: self.on_coverage(n, m), LATCHED)
            self.create_subscription(VehicleState, f"/{n}/vehicle_state", lambda m, n=n: self.on_state(n, m), RELIABLE)
        self.get_logger().info(f"fleet_coordinator ready for {', '.join(names)}")

    def on_coverage(self, name: str, msg: CoverageMap) -> None:
        try:
            grid, visits = grid_from_coverage_map(msg)
        except SkypilotError as exc:
            self.get_logger().error(f"{name}: coverage map refused: {exc}")
            return
        self.latest[name] = msg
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
        if self.coord is None or not msg.link_lost or name in self.coord.lost:
            return
        self.get_logger().warning(f"{name}: link lost, its cells go to the others")
        self.coord.lost.add(name)
        self._resplit(f"{name} lost")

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
    run_node(FleetCoordinatorNode, args)
