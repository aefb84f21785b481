"""The graph ``mission_demo`` flies: every node that would run on the Jetson, the executive, the
demo's operator, and (when asked) the recorder and the live view, spun by one executor; the
sensing (radar_sim, radar_localizer, with vision sih_truth) in a process of its own
(``flight_process``: a localizer that waits for the interpreter sends PX4 late poses).

``MissionSettings`` is what the demo was asked to fly; ``DemoGraph.build`` starts the graph for
it on a vehicle at ``url``, ``DemoGraph.close`` takes it down (a goal still running is cancelled
first, so the executive holds then lands the vehicle; the flight process stops after it) and
hands back the flight process's records.
"""

from __future__ import annotations

import sys
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_view.demo_view import DemoView

from skypilot.grid import Cell, GridMap
from skypilot.sim.vehicle import PX4_SITL_HOME
from skypilot_bringup.coverage_executive import CoverageExecutiveNode
from skypilot_bringup.flight_process import FlightProcess, FlightRecords, FlightSpec, Overrides
from skypilot_bringup.graph_executor import DrainingExecutor
from skypilot_bringup.mission_operator import GoalRun, Operator
from skypilot_bringup.mission_recorder import MissionRecorder
from skypilot_bringup.os_priority import DEFAULT_PRIORITY, Priority
from skypilot_bringup.vision_probe import VisionProbe


@dataclass(frozen=True)
class MissionSettings:
    """What the demo was asked to fly (``run_mission``'s arguments)."""

    map_yaml: str
    start: Cell
    instruction: str
    time_scale: float
    speed: float
    timeout_s: float
    out_dir: Path | None
    no_fly: frozenset[Cell]
    quiet: bool
    planner: str
    model_dir: str
    record: str
    unmapped: Sequence[Cell]
    namespace: str
    search_nodes: int
    autopilot: str
    link_mode: str
    view: str
    # PX4 SIH flies on the radar localizer (external vision): radar_sim casts from SIH's truth
    # (sih_truth), the bridge sends the localizer's pose to PX4 (its ``vision`` parameter)
    vision: bool = False
    truth_port: int = 0  # where sih_truth listens: 0 = SIH's (19410); the simulated PX4's truth port
    # the bridge's vision parameter with that wiring: "on", or "auto" (sent only when PX4's
    # EKF2_EV_CTRL fuses horizontal position: an external autopilot's default, see mission_demo)
    vision_mode: str = "on"
    # what the flight process asks the OS for (os_priority): its poses reach PX4 in time on a busy machine
    flight_priority: Priority = Priority.parse(DEFAULT_PRIORITY)

    @property
    def link_wait_s(self) -> float:
        # PX4 answers with a home position only once its estimator has settled (30 s after boot)
        return 180.0 if self.autopilot else 20.0

    @property
    def command_wait_s(self) -> float:
        return 120.0 if self.autopilot else 60.0

    def recorded(self) -> dict[str, Any]:
        """The mission as its bag stores it (``skypilot regress`` reads it back)."""
        return {"start": list(self.start), "instruction": self.instruction, "time_scale": self.time_scale,
                "autopilot": self.autopilot, "link_mode": self.link_mode,
                "speed_m_s": self.speed, "planner": self.planner, "model_dir": self.model_dir,
                "search_nodes": self.search_nodes, "no_fly": [list(c) for c in sorted(self.no_fly)],
                "vision": self.vision, "vision_mode": self.vision_mode if self.vision else "off"}


@dataclass
class DemoGraph:
    mapper: CoverageMapperNode
    planner: PlannerNode
    flight: FlightProcess  # radar_sim, radar_localizer, mavlink_bridge (and sih_truth) in their own process
    executive: CoverageExecutiveNode
    operator: Operator
    viewer: DemoView | None
    recorder: MissionRecorder | None
    executor: DrainingExecutor
    spinner: threading.Thread
    probe: VisionProbe  # every localizer pose as it arrives here (the report's worst error)

    @property
    def nodes(self) -> list[Node]:
        """The onboard nodes of this process (what the recorder records, with the flight process's)."""
        return [self.mapper, self.planner]

    @classmethod
    def build(cls, s: MissionSettings, grid: GridMap, url: str, start_xy: tuple[float, float]) -> DemoGraph:
        """Start the flight process, create the nodes (after ``rclpy.init()``) and spin them on a
        thread of their own."""
        flight = FlightProcess.start(_flight_spec(s, grid, url, start_xy))
        granted = flight.graph.priority
        if granted is not None and granted.asked.policy != "off" and not (s.quiet and granted.granted):
            print(granted.line, file=sys.stdout if granted.granted else sys.stderr, flush=True)
        try:
            onboard = _onboard_nodes(s)
        except BaseException:
            flight.stop()
            raise
        nodes: list[Node] = list(onboard)
        probe = VisionProbe(namespace=s.namespace)
        operator = Operator(namespace=s.namespace)
        viewer = DemoView(s.namespace) if s.view else None
        # Every mission records itself (record: mcap | sqlite3 | "" for none): out_dir/bag
        recorder = MissionRecorder(s.out_dir / "bag", nodes, s.record,
                                   elsewhere=(flight.graph.topics, flight.graph.parameters)) \
            if s.record and s.out_dir is not None else None
        executive = CoverageExecutiveNode(namespace=s.namespace, parameter_overrides=[
            Parameter("link_wait_s", value=s.link_wait_s), Parameter("service_timeout_s", value=s.command_wait_s),
            Parameter("default_timeout_s", value=s.timeout_s),
            Parameter("default_instruction", value="")])  # a goal without one keeps the planner's
        executor = DrainingExecutor(num_threads=6)
        graph = [*nodes, executive, operator, probe, *([recorder.node] if recorder else []),
                 *([viewer.node] if viewer else [])]
        for node in graph:
            executor.add_node(node)
        spinner = threading.Thread(target=executor.spin, daemon=True)
        spinner.start()
        return cls(*onboard, flight, executive, operator, viewer, recorder, executor, spinner, probe)

    def close(self, goal: GoalRun | None, interrupted: bool) -> FlightRecords:
        """Take the graph down: a goal still running is cancelled first (the executive lands
        the vehicle; after Ctrl-C too: the demo keeps the context up, rclpy's own SIGINT handler
        is off); the flight process last (PX4 on vision flies on its poses to the end)."""
        if goal is not None:
            goal.cancel_unless_done(timeout_s=60.0 if interrupted else 30.0)
        # callbacks in flight (a scan being matched) finish before their nodes' handles go
        self.executor.shutdown(timeout_sec=5.0)
        self.spinner.join(timeout=5.0)
        self.operator.action.destroy()
        graph = [*self.nodes, self.executive, self.operator, self.probe, *([self.recorder.node] if self.recorder else []),
                 *([self.viewer.node] if self.viewer else [])]
        for node in graph:
            if self.viewer is None or node is not self.viewer.node:  # the view closes its own
                node.destroy_node()
        if self.viewer is not None:
            self.viewer.close()
        rclpy.try_shutdown()
        return self.flight.stop()


Onboard = tuple[CoverageMapperNode, PlannerNode]


def _flight_spec(s: MissionSettings, grid: GridMap, url: str, start_xy: tuple[float, float]) -> FlightSpec:
    """radar_sim, radar_localizer, mavlink_bridge and (vision) sih_truth, as launched."""
    sx, sy = start_xy
    radar: Overrides = (
        # with vision 10 Hz (PX4 starts EV fusion on gaps < 200 ms): at 20 Hz the one-process
        # graph on a loaded 2-core machine queued the scans, the pose 238 ms late p50 (SIH v7)
        ("map_yaml", s.map_yaml), ("rate_hz", 10.0 if s.vision else 20.0),
        ("pose_topic", "sim_truth_pose" if s.vision else "vehicle_pose"),
        ("unmapped_cells", [v for c in s.unmapped for v in c] or [-1, -1]))
    localizer: Overrides = (
        ("initial_x", sx), ("initial_y", sy), ("max_speed_m_s", s.speed * s.time_scale),
        # with vision PX4's estimate IS the localizer's pose: a measurement seeded from it would
        # follow its own error (and, before PX4 fuses the first pose, PX4 has no position at all);
        # only across a gap in the fixes is it the IMU's, and a better seed than the last fix
        ("prior_topic", "vehicle_pose"), ("prior_after_gap_s", 0.5 if s.vision else 0.0),
        # the scan is of the true heading; PX4's can be 13-16 deg off with GNSS off (SIH)
        ("yaw_search_deg", 16.0 if s.vision else 0.0),
        # PX4 takes each pose as of its arrival: a fix of a queued scan is a fix of the past
        ("scan_queue_depth", 1 if s.vision else 5),
        # a fix looser than 0.3 m is not published (the bridge's vision_max_sigma_m too). With vision
        # 0.15 was flown in session 16: along the field's edges and corners it held back fixes of
        # sigma 0.17-0.32 and PX4, with no pose for over a second, went to its failsafe (m8, m9, q4,
        # q7, q9, q10); a pose it weights by an honest 0.2-0.3 m keeps it flying
        ("max_sigma_m", 0.3))
    # SIH's ground is SIH_LOC_H0 (the node's default); the simulated PX4's, its home's altitude
    ground: Overrides = () if s.autopilot else (("ground_alt_m", PX4_SITL_HOME.alt_m),)
    truth: Overrides = (("origin_lat", PX4_SITL_HOME.lat_deg), ("origin_lon", PX4_SITL_HOME.lon_deg),
                        ("port", s.truth_port), *ground)
    bridge: Overrides = (
        ("url", url), ("link_mode", s.link_mode), *((("vision", s.vision_mode),) if s.vision else ()),
        ("field_width", grid.width), ("field_height", grid.height), ("resolution", grid.resolution),
        ("grid_origin_x", grid.origin[0]), ("grid_origin_y", grid.origin[1]),
        ("origin_lat", PX4_SITL_HOME.lat_deg), ("origin_lon", PX4_SITL_HOME.lon_deg),
        # where the vehicle stands: before arming its position must be near that cell's centre
        # (a wrong first lock of the localizer took off on PX4 SIH, s18 m6)
        ("start_cell", f"{s.start[0]},{s.start[1]}"),
        # The bridge runs in wall time, the vehicle at time_scale: the same 'speed' in sim time.
        ("max_speed_m_s", s.speed * s.time_scale))
    return FlightSpec(s.namespace, radar, localizer, truth if s.vision else None, bridge, s.flight_priority)


def _onboard_nodes(s: MissionSettings) -> Onboard:
    """coverage_mapper and planner, as launched."""
    flat_no_fly = [v for c in sorted(s.no_fly) for v in c] or [-1, -1]
    ns = s.namespace
    return (
        CoverageMapperNode(namespace=ns, parameter_overrides=[Parameter("map_yaml", value=s.map_yaml)]),
        PlannerNode(namespace=ns, parameter_overrides=[Parameter("replan_on_cell_change", value=True),
                                                       Parameter("no_fly_cells", value=flat_no_fly),
                                                       Parameter("planner", value=s.planner),
                                                       Parameter("search_nodes", value=s.search_nodes),
                                                       Parameter("model_dir", value=s.model_dir)]),
    )
