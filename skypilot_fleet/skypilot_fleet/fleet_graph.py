"""N drones' graphs in one process, each under its own namespace (/uav1, /uav2, ...) with its own
simulated vehicle on its own MAVLink port (udp 14540 + i by default), bridge, coverage mapper and
planner (its coverage map the coordinator's ``fleet_coverage_map``), plus the fleet_coordinator
and a ground node that plays the operator. ``FleetGraph.fly`` flies a mission to completion and
says what happened; used by ``fleet_demo`` and the fleet flight tests.

The radar localizer and radar_sim are left out (two ray-casting nodes per drone on shared
cores): the ground node relays each bridge's ``vehicle_pose`` into that drone's ``pose``.
"""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass, field

from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_msgs.msg import CoverageMap, VehicleState
from skypilot_msgs.srv import Takeoff
from skypilot_planner.conversions import cell_of_pose
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String
from std_srvs.srv import Trigger

from skypilot.grid import Cell, GridMap
from skypilot.sim.vehicle import SimConfig, SimVehicle
from skypilot_fleet.coordinator_node import FleetCoordinatorNode

GROUND = "fleet_ground"


@dataclass
class FlownDrone:
    name: str
    cell: Cell
    sim: SimVehicle
    nodes: list[Node]
    maps: list[CoverageMap] = field(default_factory=list)
    states: list[VehicleState] = field(default_factory=list)
    track: list[Cell] = field(default_factory=list)

    def visited(self) -> set[Cell]:
        if not self.maps:
            return set()
        m = self.maps[-1]
        return {(i % m.width, i // m.width) for i, v in enumerate(m.visit_counts) if v}


@dataclass
class FleetFlight:
    """What a fleet mission did: cells covered, each drone's track, flight seconds, plan sets, modes."""

    covered: set[Cell]
    tracks: dict[str, list[Cell]]
    flight_s: float
    plan_sets: list[dict]
    modes: dict[str, str]
    lost: list[str]


def _wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


class FleetGraph:
    """Build with the map, the drones' start cells and a port base (0: any free port)."""

    def __init__(self, context, grid: GridMap, map_yaml: str, starts: list[Cell], speed_m_s: float = 20.0,
                 port_base: int = 14540) -> None:
        self.grid = grid
        self.ground = Node(GROUND, context=context)
        self.plan_sets: list[dict] = []
        self.ground.create_subscription(String, "/fleet/plan_set", lambda m: self.plan_sets.append(json.loads(m.data)), LATCHED)
        self.drones = [self._drone(f"uav{i + 1}", c, context, map_yaml, speed_m_s, port_base + i if port_base else 0)
                       for i, c in enumerate(starts)]
        self.coordinator = FleetCoordinatorNode(context=context, parameter_overrides=[
            Parameter("drones", value=[d.name for d in self.drones])])
        self.nodes = [self.ground, self.coordinator, *(n for d in self.drones for n in d.nodes)]
        self.executor = MultiThreadedExecutor(num_threads=6, context=context)
        for n in self.nodes:
            self.executor.add_node(n)
        self._spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self._spinner.start()

    def _drone(self, name: str, cell: Cell, context, map_yaml: str, speed: float, port: int) -> FlownDrone:
        east, north = self.grid.cell_center(cell)
        sim = SimVehicle(SimConfig(url=f"udpin:127.0.0.1:{port}", max_speed_m_s=speed, max_climb_m_s=speed,
                                   estimator_startup_s=0.0, telemetry_hz=50.0, physics_hz=100.0, params={"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2})).start()
        sim.pos = [north, east, 0.0]
        ns = {"namespace": name, "context": context}
        nodes: list[Node] = [
            MavlinkBridgeNode(**ns, parameter_overrides=[Parameter("url", value=sim.url_for_client),
                                                         Parameter("param_check", value="off")]),
            CoverageMapperNode(**ns, parameter_overrides=[Parameter("map_yaml", value=map_yaml),
                                                          Parameter("vehicle_pose_topic", value="vehicle_pose"),
                                                          Parameter("scan_topic", value="")]),
            PlannerNode(**ns, cli_args=["--ros-args", "-r", "coverage_map:=fleet_coverage_map"],
                        parameter_overrides=[Parameter("coverage_map_sources", value=["/fleet_coordinator"]),
                                             Parameter("pose_sources", value=[f"/{GROUND}"]),
                                             Parameter("operator_nodes", value=[f"/{GROUND}"])]),
        ]
        d = FlownDrone(name, cell, sim, nodes)
        g = self.ground
        g.create_subscription(CoverageMap, f"/{name}/coverage_map", d.maps.append, LATCHED)
        g.create_subscription(VehicleState, f"/{name}/vehicle_state", d.states.append, RELIABLE)
        pose_pub = g.create_publisher(PoseWithCovarianceStamped, f"/{name}/pose", RELIABLE)

        def relay(msg: PoseStamped) -> None:
            c = cell_of_pose(self.grid, msg.pose)
            if not d.track or d.track[-1] != c:
                d.track.append(c)
            out = PoseWithCovarianceStamped()
            out.header, out.pose.pose = msg.header, msg.pose
            pose_pub.publish(out)
        g.create_subscription(PoseStamped, f"/{name}/vehicle_pose", relay, SENSOR)
        return d

    def _call(self, srv_type, name: str, request, timeout_s: float = 30.0):
        client = self.ground.create_client(srv_type, name)
        if not client.wait_for_service(timeout_sec=timeout_s):
            raise TimeoutError(f"service {name} not available")
        future = client.call_async(request)
        if not _wait(future.done, timeout_s):
            raise TimeoutError(f"no answer from {name}")
        return future.result()

    def covered(self) -> set[Cell]:
        return set().union(*(d.visited() for d in self.drones))

    def fly(self, instruction: str = "cover the whole field", cut: str | None = None, cut_after: int = 4,
            timeout_s: float = 240.0) -> FleetFlight:
        """Take off, start, fly until every free cell is covered, land. ``cut``: that drone's
        link is closed once it has covered ``cut_after`` cells (the others take its cells)."""
        for d in self.drones:
            if not _wait(lambda d=d: d.states and d.states[-1].connected and d.visited() == {d.cell}, 30.0):
                raise TimeoutError(f"{d.name}: no link or no coverage map")
        pubs = {d.name: self.ground.create_publisher(String, f"/{d.name}/instruction", RELIABLE) for d in self.drones}
        _wait(lambda: all(p.get_subscription_count() > 0 for p in pubs.values()), 10.0)
        for p in pubs.values():
            p.publish(String(data=instruction))
        t0 = time.monotonic()
        for d in self.drones:
            res = self._call(Takeoff, f"/{d.name}/mavlink_bridge/takeoff", Takeoff.Request(altitude_m=0.0))
            if not res.success:
                raise RuntimeError(f"{d.name}: takeoff refused: {res.message}")
        for d in self.drones:  # start once the bridge holds its drone's first plan (its planner's answer to the fleet map)
            deadline = time.monotonic() + 30.0
            while True:
                res = self._call(Trigger, f"/{d.name}/mavlink_bridge/start", Trigger.Request())
                if res.success:
                    break
                if time.monotonic() > deadline or "no accepted plan" not in res.message:
                    raise RuntimeError(f"{d.name}: start refused: {res.message}")
                time.sleep(0.2)
        if cut is not None:
            target = next(d for d in self.drones if d.name == cut)
            _wait(lambda: len(target.visited()) >= cut_after, timeout_s)
            target.sim.stop()
        free = set(self.grid.free_cells())
        if not _wait(lambda: self.covered() >= free, timeout_s):
            raise TimeoutError(f"{len(free - self.covered())} cells not covered after {timeout_s:.0f} s")
        flight_s = time.monotonic() - t0
        for d in self.drones:
            if d.name != cut:
                self._call(Trigger, f"/{d.name}/mavlink_bridge/land", Trigger.Request())
        _wait(lambda: all(d.states[-1].flight_mode == "AUTO.LAND" for d in self.drones if d.name != cut), 10.0)
        return FleetFlight(self.covered(), {d.name: list(d.track) for d in self.drones}, flight_s, list(self.plan_sets),
                           {d.name: d.states[-1].flight_mode for d in self.drones}, [cut] if cut else [])

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self._spinner.join(timeout=2.0)
        for n in self.nodes:
            n.destroy_node()
        for d in self.drones:
            d.sim.stop()
