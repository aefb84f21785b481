"""N drones' graphs in one process, each under its own namespace (/uav1, /uav2, ...) with its own
simulated vehicle on its own MAVLink port (udp 14540 + i by default), bridge, coverage mapper and
planner (its coverage map the coordinator's ``fleet_coverage_map``; its plans go to the
coordinator on ``planned_path``, which sends them on to the bridge in segments: the in-flight
deconfliction), plus the fleet_coordinator and a ground node that plays the operator. What is
flown is read from the simulated vehicles themselves: their true positions, every drone at
each instant (``FleetFlight.samples``), checked by ``skypilot.fleet.flown``. ``FleetGraph.fly`` flies a mission to completion and
says what happened; used by ``fleet_demo`` and the fleet flight tests.

The radar localizer and radar_sim are left out (two ray-casting nodes per drone on shared
cores): the ground node relays each bridge's ``vehicle_pose`` into that drone's ``pose``.
"""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass, field
from functools import partial
from typing import Any

from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from rclpy.action import ActionClient
from rclpy.node import Node
from rclpy.parameter import Parameter
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode
from skypilot_bringup.graph_executor import DrainingExecutor  # waits for running callbacks at shutdown
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR
from skypilot_msgs.action import FleetCoverageSearch
from skypilot_msgs.msg import CoverageMap, VehicleState
from skypilot_planner.conversions import cell_of_pose
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String

from skypilot.fleet.flown import FlownConflict, flown_conflicts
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
    samples: list[tuple[float, dict[str, Cell]]] = field(default_factory=list)
    points: list[tuple[float, dict[str, tuple[float, float]]]] = field(default_factory=list)  # cell units
    gate: dict = field(default_factory=dict)
    result: Any = None  # the FleetCoverageSearch result

    def flown_conflicts(self) -> list[FlownConflict]:
        """Two drones in one cell at one moment, in the vehicles' true tracks while flying."""
        return flown_conflicts(self.samples)


def _wait(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


def _append_json(out: list[dict], msg: String) -> None:
    out.append(json.loads(msg.data))


class FleetGraph:
    """Build with the map, the drones' start cells and a port base (0: any free port)."""

    def __init__(self, context, grid: GridMap, map_yaml: str, starts: list[Cell], speed_m_s: float = 20.0,
                 port_base: int = 14540, deconflict_in_flight: bool = True) -> None:
        self.grid = grid
        self.ground = Node(GROUND, context=context)
        self.plan_sets: list[dict] = []
        self.gate: list[dict] = []
        self.feedback: list[Any] = []  # FleetCoverageSearch feedback
        self.ground.create_subscription(String, "/fleet/plan_set", partial(_append_json, self.plan_sets), LATCHED)
        self.ground.create_subscription(String, "/fleet/gate", partial(_append_json, self.gate), LATCHED)
        self.drones = [self._drone(f"uav{i + 1}", c, context, map_yaml, speed_m_s, port_base + i if port_base else 0)
                       for i, c in enumerate(starts)]
        self.coordinator = FleetCoordinatorNode(context=context, parameter_overrides=[
            Parameter("drones", value=[d.name for d in self.drones]),
            Parameter("deconflict_in_flight", value=deconflict_in_flight)])
        self.samples: list[tuple[float, dict[str, Cell]]] = []
        self.points: list[tuple[float, dict[str, tuple[float, float]]]] = []
        self._sampling = threading.Event()
        self.nodes = [self.ground, self.coordinator, *(n for d in self.drones for n in d.nodes)]
        self.executor = DrainingExecutor(num_threads=6, context=context)
        for n in self.nodes:
            self.executor.add_node(n)
        self._spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self._spinner.start()

    def _drone(self, name: str, cell: Cell, context, map_yaml: str, speed: float, port: int) -> FlownDrone:
        east, north = self.grid.cell_center(cell)
        sim = SimVehicle(SimConfig(url=f"udpin:127.0.0.1:{port}", max_speed_m_s=speed, max_climb_m_s=speed,
                                   estimator_startup_s=0.0, telemetry_hz=50.0, physics_hz=100.0, params={"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2})).start()
        # placed at its start cell after boot: where it holds too (a vehicle armed in AUTO.LOITER
        # flies to its hold point; left at the boot origin it slid 1.1 m toward (0, 0) at arming,
        # into the next drone's start cell)
        sim.pos = [north, east, 0.0]
        sim.hold_pos = list(sim.pos)
        ns = {"namespace": name, "context": context}
        nodes: list[Node] = [
            MavlinkBridgeNode(**ns, parameter_overrides=[Parameter("url", value=sim.url_for_client),
                                                         Parameter("param_check", value="off"),
                                                         Parameter("path_plan_sources", value=["/fleet_coordinator"])]),
            CoverageMapperNode(**ns, parameter_overrides=[Parameter("map_yaml", value=map_yaml),
                                                          Parameter("vehicle_pose_topic", value="vehicle_pose"),
                                                          Parameter("scan_topic", value="")]),
            PlannerNode(**ns, cli_args=["--ros-args", "-r", "coverage_map:=fleet_coverage_map", "-r", "path_plan:=planned_path"],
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

    def covered(self) -> set[Cell]:
        return set().union(*(d.visited() for d in self.drones))

    def fly(self, instruction: str = "cover the whole field", cut: str | None = None, cut_after: int = 4,
            timeout_s: float = 240.0) -> FleetFlight:
        """Fly one FleetCoverageSearch goal to its end (take off, cover, land). ``cut``: that
        drone's vehicle is stopped (its link closed) once it has covered ``cut_after`` cells."""
        for d in self.drones:
            if not _wait(lambda d=d: d.states and d.states[-1].connected and d.visited() == {d.cell}, 30.0):
                raise TimeoutError(f"{d.name}: no link or no coverage map")
        client = ActionClient(self.ground, FleetCoverageSearch, "/fleet/coverage_search")
        if not client.wait_for_server(timeout_sec=30.0):
            raise TimeoutError("no /fleet/coverage_search action server")
        t0 = time.monotonic()
        sampler = threading.Thread(target=self._sample, args=(t0,), daemon=True)
        sampler.start()
        covered_at: list[float] = []  # when a feedback first said no required cell is left

        def on_feedback(f) -> None:
            self.feedback.append(f.feedback)
            if f.feedback.cells_remaining == 0 and not covered_at:
                covered_at.append(time.monotonic() - t0)
        goal = client.send_goal_async(FleetCoverageSearch.Goal(instruction=instruction, timeout_s=float(timeout_s)),
                                      feedback_callback=on_feedback)
        if not _wait(goal.done, 30.0) or not goal.result().accepted:
            raise RuntimeError("the fleet mission goal was not accepted")
        result = goal.result().get_result_async()
        target = next((d for d in self.drones if d.name == cut), None)
        while not result.done() and time.monotonic() - t0 < timeout_s + 60.0:
            if target is not None and target.sim.alive and len(target.visited()) >= cut_after:
                target.sim.stop()
            time.sleep(0.05)
        done_s = time.monotonic() - t0
        _wait(lambda: bool(covered_at), 2.0)  # the LANDING feedback may come after the result
        flight_s = covered_at[0] if covered_at else done_s
        self._sampling.set()
        sampler.join(timeout=2.0)
        if not result.done():
            raise TimeoutError(f"no fleet mission result after {timeout_s + 60.0:.0f} s")
        res = result.result().result
        if res.error_code != res.NONE:
            raise RuntimeError(f"fleet mission failed: error_code {res.error_code}: {res.error_msg}")
        _wait(lambda: all(d.states[-1].flight_mode == "AUTO.LAND" for d in self.drones if d.name != cut), 10.0)
        return FleetFlight(self.covered(), {d.name: list(d.track) for d in self.drones}, flight_s, list(self.plan_sets),
                           {d.name: d.states[-1].flight_mode for d in self.drones}, [cut] if cut else [],
                           list(self.samples), list(self.points), dict(self.gate[-1]) if self.gate else {}, res)

    def _sample(self, t0: float, period_s: float = 0.02) -> None:
        """Every airborne drone's true cell at one instant, every ``period_s`` (a stopped
        vehicle, cut off, is no longer sampled: its failsafe has it; nor is one on the ground)."""
        while not self._sampling.wait(period_s):
            cells, points = {}, {}
            r, (ox, oy) = self.grid.resolution, self.grid.origin
            for d in self.drones:
                north, east, down = d.sim.truth_ned()
                if d.sim.alive and -down > 0.3:
                    cells[d.name] = self.grid.cell_at(east, north, clamp=True)
                    points[d.name] = ((east - ox) / r - 0.5, (north - oy) / r - 0.5)
            t = time.monotonic() - t0
            self.samples.append((t, cells))
            self.points.append((t, points))

    def close(self) -> None:
        self._sampling.set()
        self.executor.shutdown(timeout_sec=2.0)
        self._spinner.join(timeout=2.0)
        for n in self.nodes:
            n.destroy_node()
        for d in self.drones:
            d.sim.stop()
