"""mission_demo: a whole simulated coverage mission through the real graph.

Everything that would run on the Jetson runs here over real Fast DDS: coverage_mapper and
planner in this process; radar_localizer, mavlink_bridge and radar_sim (ray-cast scans from the
vehicle's pose, standing in for the radar) in a process of their own (``flight_process``). The
autopilot is ``skypilot.sim.vehicle``, which speaks PX4's side of MAVLink over UDP on loopback,
or (``--autopilot``) an external PX4.

The mission is one CoverageSearch goal to coverage_executive, the same action an operator
sends to the launched graph: the executive (``skypilot.executive.MissionRun``) takes off, flies
the planner's plans until the mission's cells are covered, and lands. The demo's operator says
the instruction (on ``instruction`` too, so the mission's bag replays it), sends the goal and
watches. It prints a summary (CR, DR, collisions, localization error, plans) and writes the
flown path as a PNG. Exit 0 when the field was covered with no collision and no geofence breach.

``--unmapped X,Y;X,Y``: the world has obstacles the prior map does not know. radar_sim scans
them and the vehicle collides with them (collisions are counted against this truth map); the
coverage mapper must detect them from the scans and the planner fly round them. CR then counts
the free cells reachable in the truth map, and the picture shows the detected cells.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import signal
import socket
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import rclpy
from rclpy.signals import SignalHandlerOptions
from skypilot_common.names import DEFAULT_NAMESPACE
from skypilot_msgs.action import CoverageSearch
from std_msgs.msg import String

from skypilot import run_dir
from skypilot.coverage import evaluate_trajectory, reachable_coverage_rate
from skypilot.domain import isolate
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.executive_goal import ErrorCode
from skypilot.grid import Cell, GridMap, load_map
from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.perception.evaluation import unmapped_outcomes
from skypilot.perception.world import parse_cells, with_obstacles
from skypilot.progress import progress as tqdm  # tqdm on a terminal, a line every few seconds in logs
from skypilot.sim.vehicle import PX4_SITL_HOME, SimConfig, SimVehicle
from skypilot_bringup.flight_process import FlightRecords
from skypilot_bringup.mission_graph import DemoGraph, MissionSettings
from skypilot_bringup.mission_operator import (
    NOT_FLOWN,
    START_CELL_SETTLE,
    GoalRun,
    GoalWatch,
    check_vehicle_in_start_cell,
    vehicle_enu,
    wait_for,
)
from skypilot_bringup.mission_report import (
    FlownField,
    MissionReport,
    fix_errors,
    judged_by_truth,
    print_summary,
    write_outputs,
)
from skypilot_bringup.os_priority import DEFAULT_PRIORITY, Priority

# The planner's search effort: fixed, not time-budgeted, so the mission's bag replays to the
# same plans (``skypilot regress``; the bag's stored planner parameters carry it). A c2 = 0
# mission plan runs its fixed tour search (about 8 ms on 10 x 10, as good as the 8 ms time
# budget: same CR and DR); the value is the kernel-node budget of a c2 > 0 or DR-budget plan
# (skypilot bench table1's, about 0.1-0.15 s). Planners without the parameter (llm) ignore it.
DEMO_SEARCH_NODES = 40_000

__all__ = ["DEMO_SEARCH_NODES", "MissionReport", "default_flight_priority", "main", "run_mission"]


@dataclass
class Flight:
    """What the demo saw of the flight so far (what the report needs, and the goal to cancel
    should the demo stop early)."""

    t0: float
    watch: GoalWatch = field(default_factory=GoalWatch)
    goal: GoalRun | None = None
    messages: list[str] = field(default_factory=list)
    worst_error: float = 0.0  # the localizer's estimate against the vehicle, while covering
    flight_s: float = 0.0
    ended: str = ""
    mode: str = "?"
    interrupted: bool = False


def run_mission(map_yaml: str, start: Cell, instruction: str, time_scale: float, speed: float,
                timeout_s: float, out_dir: Path | None, no_fly: frozenset[Cell] = frozenset(),
                quiet: bool = False, planner: str = "mission", model_dir: str = "",
                record: str = "mcap", unmapped: Sequence[Cell] = (),
                namespace: str = DEFAULT_NAMESPACE, search_nodes: int = DEMO_SEARCH_NODES,
                autopilot: str = "", link_mode: str = "offboard", view: str = "",
                vision: bool | str = False, flight_priority: str | None = None) -> MissionReport:
    """Fly the mission; ``autopilot`` (a MAVLink URL, e.g. udpin:0.0.0.0:14540) flies an
    external one (PX4 SITL or hardware, in real time: ``time_scale`` must be 1) whose home is
    the centre of the start cell, instead of starting the simulated vehicle. ``view`` "live":
    the live view (console page and Foxglove, skypilot_view) runs with the graph; "hold": and
    stays up after the mission until Ctrl-C. ``vision``: radar_sim casts from the vehicle's truth
    (sih_truth: PX4 SIH's on UDP 19410, or the simulated PX4's, which then has GNSS off), PX4
    flies on the radar localizer's pose (external vision), and the report counts collisions and
    no-fly entries by that truth. ``vision`` "auto": that wiring, and the bridge sends the poses
    only if PX4 fuses them (its EKF2_EV_CTRL); True / "on": always; False / "off": none.
    ``flight_priority``: what the flight process asks the OS for (``os_priority``: off, nice:N, rr:N;
    None: ``default_flight_priority(autopilot)``)."""
    mode = ("on" if vision else "off") if isinstance(vision, bool) else vision
    wired = mode != "off"
    s = MissionSettings(map_yaml, start, instruction, time_scale, speed, timeout_s, out_dir, no_fly, quiet,
                        planner, model_dir, record, unmapped, namespace, search_nodes, autopilot, link_mode, view,
                        wired, _free_udp_port() if wired and not autopilot else 0, mode if wired else "on",
                        Priority.parse(flight_priority or default_flight_priority(autopilot)))
    grid, world = _field(s)
    start_xy = grid.cell_center(start)
    if autopilot and time_scale != 1.0:
        raise RefusedInputError(f"--time-scale {time_scale:g}: an external autopilot flies in real time (use 1)")
    sim = None if autopilot else _start_sim(s, grid, world)
    # Ctrl-C is ours: rclpy's handler would shut the context down first, and then no cancel,
    # no landing and no goal result gets through (the demo hung with a dead graph)
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    demo = DemoGraph.build(s, grid, autopilot or _client_url(sim), start_xy)
    flight = Flight(t0=time.monotonic())
    records = FlightRecords()
    try:
        _fly(demo, flight, s, grid, sim, start_xy)
    except KeyboardInterrupt:
        flight.interrupted = True
        raise
    finally:
        records = demo.close(flight.goal, flight.interrupted)
        if sim is not None:
            sim.stop()
        if demo.recorder is not None:
            demo.recorder.close(grid, map_yaml, s.recorded())
    mission_no_fly = demo.planner.session.no_fly()  # configured and the instruction's, as the planner understood them
    report = _report(demo, records, flight, s, grid, world, sim, mission_no_fly)
    if out_dir is not None:
        write_outputs(out_dir, report, FlownField(
            grid, world, mission_no_fly, unmapped, demo.mapper.detection_log,
            track=[(x, y) for _stamp, x, y in records.cast_poses], spec=demo.planner.session.spec),
            map_yaml, start, instruction)
    return report


def _field(s: MissionSettings) -> tuple[GridMap, GridMap]:
    """The map the graph plans on and the truth world (with the unmapped obstacles); the start
    must be a free cell of both."""
    grid = load_map(s.map_yaml)
    if not grid.in_bounds(s.start) or not grid.is_free(s.start):
        raise RefusedInputError(f"start cell {s.start} is not a free cell of {s.map_yaml}")
    world = with_obstacles(grid, s.unmapped)  # the truth map; the graph plans on ``grid``
    if not world.is_free(s.start):
        raise RefusedInputError(f"start cell {s.start} is one of the unmapped obstacles")
    return grid, world


def _start_sim(s: MissionSettings, grid: GridMap, world: GridMap) -> SimVehicle:
    """The simulated vehicle in the start cell, set up as the product asks of PX4: the range
    finder as height reference, and its estimator settled (the demo is about the mission, not
    PX4's boot). The field's geodetic origin is PX4 SITL's home."""
    field_frame = FieldFrame(geo_origin=PX4_SITL_HOME, resolution=grid.resolution, origin=grid.origin)
    sx, sy = grid.cell_center(s.start)
    home_lat, home_lon = field_frame.enu_to_geo(sx, sy)
    params: dict[str, float] = {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}
    if s.vision:  # as PX4 SIH is set up for it: GNSS off, vision position, its age (ms)
        params |= {"EKF2_GPS_CTRL": 0, "EKF2_EV_CTRL": 1, "EKF2_EV_DELAY": 50}
    # The demo's GNSS is exact (with vision it is off), as it skips PX4's boot: the simulated
    # PX4's own (0.4-1.2 m off, as SIH measured) takes the true vehicle into obstacle cells as it
    # did on SIH (1 collision by its truth on the sample field): what --vision is for.
    return SimVehicle(SimConfig(
        url="udpin:127.0.0.1:0", home=GeoPoint(home_lat, home_lon, PX4_SITL_HOME.alt_m),
        max_speed_m_s=s.speed, time_scale=s.time_scale, truth_map=world, truth_home_enu=(sx, sy),
        params=params, estimator_startup_s=0.0, gps_error_m=0.0, gps_error_swing_m=0.0,
        truth_url=f"udpout:127.0.0.1:{s.truth_port}" if s.vision else "")).start()


def _free_udp_port() -> int:
    """A UDP port free now on loopback, for the simulated PX4's truth stream (SIH's is 19410)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def _client_url(sim: SimVehicle | None) -> str:
    assert sim is not None  # no autopilot URL: the simulated vehicle flies
    return sim.url_for_client


def _fly(demo: DemoGraph, flight: Flight, s: MissionSettings, grid: GridMap, sim: SimVehicle | None,
         start_xy: tuple[float, float]) -> None:
    """Wait for the link (and an external vehicle in the start cell), say the instruction, send
    the one CoverageSearch goal and watch it to its result."""
    operator = demo.operator
    wait_for(lambda: operator.state is not None and operator.state.connected, s.link_wait_s, "the autopilot link")
    if s.autopilot:
        # on vision PX4's estimate is not a measurement until it fuses the localizer's first pose
        check_vehicle_in_start_cell(operator, grid, s.start, settle=None if s.vision else START_CELL_SETTLE)
    if s.instruction:
        _say_instruction(demo, s.instruction)
    # a model's first plan (llm: loaded, then generated on the planner's worker thread) can
    # take far longer than grounded's 8 ms on a loaded machine
    wait_for(lambda: operator.plans > 0, 20.0 if demo.planner.worker is None else 60.0, "a first plan")
    # the mission itself: one CoverageSearch goal, flown by the executive (take-off, the
    # planner's plans, landing); altitude 0 = the bridge's configured one
    flight.goal = GoalRun.send(operator, CoverageSearch.Goal(
        instruction=s.instruction, altitude_m=0.0, on_cancel="land",
        timeout_s=max(1.0, flight.t0 + s.timeout_s - time.monotonic())), flight.watch, s.command_wait_s)
    _watch(demo, flight, s, sim, start_xy)
    result = flight.goal.result()
    code = ErrorCode(result.error_code)
    flight.messages.append(f"coverage_search: {code.name}" + (f" {result.error_msg}" if result.error_msg else "")
                           + f" (states {' > '.join(flight.watch.states)})")
    if code in NOT_FLOWN:
        raise RuntimeError(f"coverage_search {code.name}: {result.error_msg}")
    if code is not ErrorCode.NONE:
        flight.ended = result.error_msg
        flight.messages.append(f"flight ended: {flight.ended}")
    flight.flight_s = flight.watch.flight_s()
    state = operator.state
    if s.autopilot:  # a real vehicle: the executive landed it; say whether it is disarmed
        flight.messages.append("vehicle " + ("still ARMED after land" if state is not None
                                             and state.armed else "landed and disarmed"))
    flight.mode = state.flight_mode if state else "?"
    if demo.viewer is not None and s.view == "hold":
        demo.viewer.hold_until_interrupt()


def _say_instruction(demo: DemoGraph, instruction: str) -> None:
    """Said on the topic too, so the mission's bag carries it for ``skypilot regress``."""
    operator = demo.operator
    # 30 s, not 10: at a load of 20 on the 2 shared cores the mission spec took longer (s16 s2)
    wait_for(lambda: operator.coverage is not None, 30.0, "the coverage map")
    # the planner reads places on its map: an instruction before it has one is refused (s16 s2)
    wait_for(lambda: demo.planner.session.grid is not None, 30.0, "the planner's map")
    operator.instruction_pub.publish(String(data=instruction))
    wait_for(lambda: bool(operator.spec_json), 30.0, "the mission spec")
    # the executive sees it in force too, so the goal does not adopt it a second time (if
    # it does not within 10 s, the goal adopts it again: one more plan, nothing worse)
    with contextlib.suppress(TimeoutError):
        wait_for(lambda: demo.executive.instruction_in_force() == instruction.strip(), 10.0, "")


def _watch(demo: DemoGraph, flight: Flight, s: MissionSettings, sim: SimVehicle | None,
           start_xy: tuple[float, float]) -> None:
    """Until the goal's result: the progress bar, and the localizer's worst error against the
    vehicle while the mission covers (as before the executive flew it: not the landing)."""
    assert flight.goal is not None
    bar = tqdm(total=100, desc="coverage", unit="%", disable=s.quiet, leave=False)
    deadline = flight.t0 + s.timeout_s + 60.0 + s.command_wait_s  # the goal's own timeout, its landing, a margin
    fixes, watch = demo.probe.fixes, flight.watch
    while not flight.goal.done():
        if time.monotonic() > deadline:
            raise TimeoutError(f"no result from coverage_search {s.timeout_s:.0f} s after the goal's timeout")
        demo.flight.check()  # a dead localizer or bridge is the demo's error, not a silent stall
        bar.n = int(100 * watch.covered / max(1, watch.required))
        bar.refresh()
        where = vehicle_enu(sim, demo.operator, *start_xy) if watch.covering() else None
        if fixes and where is not None:
            _arrival, _stamp, x, y = fixes[-1]
            flight.worst_error = max(flight.worst_error, math.hypot(x - where[0], y - where[1]))
        time.sleep(0.05)
    bar.close()


def _report(demo: DemoGraph, records: FlightRecords, flight: Flight, s: MissionSettings, grid: GridMap,
            world: GridMap, sim: SimVehicle | None, mission_no_fly: frozenset[Cell]) -> MissionReport:
    mapper = demo.mapper
    trajectory = list(mapper.tracker.trajectory) if mapper.tracker else []
    metrics = evaluate_trajectory(grid, trajectory) if trajectory else None
    # the vehicle's true position in an obstacle cell of the truth map (an external autopilot:
    # the flown cells, from its own position estimate; PX4 SIH with --vision: SIH's truth)
    collisions = sim.collisions if sim is not None else sum(1 for c in trajectory if not world.is_free(c))
    no_fly_entries = sum(1 for c in trajectory if c in mission_no_fly)
    truth: dict = {}
    if s.vision and records.truth_track:  # no truth heard (no SIH): counted by the estimate, said so
        entries, truth = judged_by_truth(records.truth_track, records.fixes, records.estimates,
                                         world, mission_no_fly)
        collisions, no_fly_entries = entries.obstacle, entries.no_fly
    reach_cr = reachable_coverage_rate(world, trajectory, s.start, mission_no_fly) if trajectory else 0.0
    flight_s = flight.flight_s
    return MissionReport(
        covered=reach_cr >= 1.0 - 1e-9,
        coverage_rate=metrics.coverage_rate if metrics else 0.0,
        duplicate_rate=metrics.duplicate_rate if metrics else 0.0,
        trajectory=trajectory, collisions=collisions, plans=demo.operator.plans,
        elapsed_s=time.monotonic() - flight.t0, max_localization_error_m=flight.worst_error,
        vehicle_mode=flight.mode, messages=flight.messages,
        no_fly_entries=no_fly_entries,
        counted_by=("SIH's truth" if s.autopilot else "the simulated PX4's truth") if truth or sim is not None
        else "the estimate",
        outside_entries=truth["entries"]["outside"] if truth else 0, truth=truth,
        unmapped=sorted(set(s.unmapped)), obstacle_replans=demo.planner.obstacle_replans,
        reachable_coverage_rate=reach_cr,
        detections=[o.as_dict() for o in unmapped_outcomes(s.unmapped, mapper.detection_log, trajectory)],
        map_obstacle_entries=mapper.tracker.obstacle_entries if mapper.tracker else 0,
        fix_error_m=fix_errors(records.fix_log, records.cast_poses),
        flight_s=flight_s, s_per_cell=flight_s / max(1, len(trajectory) - 1) if flight_s else 0.0,
        autopilot=s.autopilot, ended=flight.ended, flew_on=_flew_on(records.vision))


def _flew_on(vision: dict) -> str:
    """Which position the autopilot flew on, from the bridge's vision stream ("" if unknown)."""
    if not vision:
        return ""
    reason = vision["reason"] or "vision off"
    if vision["wanted"]:
        return (f"the radar localizer's pose as external vision ({vision['sent']} poses sent, "
                f"{vision['refused']} refused; {reason})")
    return f"its own position estimate, no external vision ({reason})"


def default_flight_priority(autopilot: str) -> str:
    """What the flight process asks for unless told: nice:-10 beside a real autopilot; off beside the
    simulated PX4, which runs in the demo's own process: a flight process ranked above it starved the
    stand-in autopilot (its setpoint stream fell to 16.5-17 Hz and its 1 s offboard-loss failsafe ended 2 of
    4 demos at load 1.4; off: 19.7 Hz, complete)."""
    return DEFAULT_PRIORITY if autopilot else "off"


# what a fleet flight cannot take from this demo's options (a bad combination, refused in one line)
_SINGLE_DRONE_ONLY = {"autopilot": "", "unmapped": "", "link_mode": "offboard", "start": "0,0", "vision": None}
# what the fleet demo sets itself (said, then not used)
_FLEET_IGNORES = {"time_scale": None, "speed": 2.0, "planner": "mission", "model_dir": "", "timeout": None,
                  "record": "mcap", "search_nodes": DEMO_SEARCH_NODES, "view": False, "view_hold": False,
                  "namespace": DEFAULT_NAMESPACE, "flight_priority": None}


def _fleet(parser: argparse.ArgumentParser, args: argparse.Namespace) -> int:
    """``--drones N`` with N > 1: the fleet demo flies it (skypilot_fleet, an optional package)."""
    if args.drones < 1:
        parser.error(f"--drones must be 1 (this demo) or 2-4 (the fleet demo), got {args.drones}")
    refused = [f"--{k.replace('_', '-')}" for k, v in _SINGLE_DRONE_ONLY.items() if getattr(args, k) != v]
    if refused:
        parser.error(f"--drones {args.drones} flies simulated vehicles from the south row; "
                     f"{', '.join(refused)}: for one drone only")
    ignored = [f"--{k.replace('_', '-')}" for k, v in _FLEET_IGNORES.items() if getattr(args, k) != v]
    if ignored:
        print(f"mission_demo --drones {args.drones}: {', '.join(ignored)} not used by the fleet demo", flush=True)
    try:
        from skypilot_fleet import fleet_demo
    except ImportError:
        parser.error("--drones N > 1 needs the skypilot_fleet package (make setup builds it)")
    # free ports: the fleet's simulated vehicles never meet a PX4 SITL on 14540
    return fleet_demo.main(["--drones", str(args.drones), "--map", args.map, "--out", args.out,
                            "--instruction", args.instruction, "--port-base", "0"])


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=(__doc__ or "mission_demo").splitlines()[0])
    parser.add_argument("--map", required=True, help="map_server YAML of the field")
    parser.add_argument("--start", default="0,0", help="start cell X,Y")
    parser.add_argument("--instruction", default="", help="operator instruction")
    parser.add_argument("--time-scale", type=float, default=None,
                        help="sim physics speed-up (default 2; 1 with --autopilot)")
    parser.add_argument("--speed", type=float, default=2.0, help="vehicle speed limit, m/s")
    parser.add_argument("--timeout", type=float, default=None,
                        help="give up after N s (default 240; 900 with --autopilot)")
    parser.add_argument("--link-mode", choices=("offboard", "mission"), default="offboard",
                        help="how the bridge flies plans: OFFBOARD setpoints, or PX4 missions (AUTO.MISSION)")
    parser.add_argument("--autopilot", default="",
                        help="fly an external autopilot at this MAVLink URL (PX4 SITL or hardware, home at "
                             "the start cell's centre: udpin:0.0.0.0:14540) instead of the simulated vehicle")
    parser.add_argument("--vision", nargs="?", const="on", default=None, choices=("auto", "on", "off"),
                        help="the radar sees the vehicle's truth (sih_truth: PX4 SIH's on UDP 19410, or the simulated "
                             "PX4's, GNSS off), PX4 flies on the radar localizer's pose (MAVLink ODOMETRY), and "
                             "collisions and no-fly entries are counted by that truth. auto: the poses are sent only "
                             "if PX4 fuses them (EKF2_EV_CTRL); on (--vision alone): always; off: the radar casts "
                             "from the autopilot's estimate. Default: auto with --autopilot (PX4 SIH), else off; "
                             "off for an autopilot that is not SIH (hardware)")
    parser.add_argument("--out", default="out/demo", help="folder for mission.png and mission.json")
    parser.add_argument("--planner", default="mission", help="planner backend (e.g. mission, llm)")
    parser.add_argument("--model-dir", default="", help="planner llm: the model directory")
    parser.add_argument("--unmapped", default="", help="obstacle cells the prior map lacks, 'X,Y;X,Y'")
    parser.add_argument("--record", choices=("mcap", "sqlite3", "none"), default="mcap",
                        help="record the mission to OUT/bag (rosbag2; replay with `skypilot regress`)")
    parser.add_argument("--search-nodes", type=int, default=DEMO_SEARCH_NODES,
                        help=f"planner search effort per plan, fixed so the bag replays to the same plans "
                             f"(default {DEMO_SEARCH_NODES:,}; 0 = time budgets)")
    parser.add_argument("--view", action="store_true",
                        help="run the live view: the console page and Foxglove (URLs printed; docs/live_view.md)")
    parser.add_argument("--view-hold", action="store_true",
                        help="with --view: keep the graph and the console up after the mission until Ctrl-C")
    parser.add_argument("--flight-priority", default=None,
                        help=f"what the flight process (radar, localizer, bridge) asks the OS for, so that its "
                             f"poses reach PX4 within EKF2's 200 ms on a busy machine: nice:N (N added to its nice "
                             f"value; its own session's CPU group too), rr:N (SCHED_RR), off (default {DEFAULT_PRIORITY} with "
                             f"--autopilot, off with the simulated PX4, which runs in this process; "
                             f"needs CAP_SYS_NICE, else one WARN and it flies at the priority it has)")
    parser.add_argument("--namespace", default=DEFAULT_NAMESPACE,
                        help="the graph's ROS namespace (topics /NAMESPACE/...; default skypilot)")
    parser.add_argument("--drones", type=int, default=1,
                        help="fleet size: 1 (default) is this single-drone demo; 2-4 fly the fleet demo "
                             "(skypilot_fleet.fleet_demo: one FleetCoverageSearch goal, drones /uav1../uavN on "
                             "simulated vehicles, start cells on the map's south row; docs/fleet.md)")
    return parser


@dataclass(frozen=True)
class _Options:
    """The command line, checked: what run_mission is given beyond the raw arguments."""

    start: Cell
    unmapped: list[Cell]
    time_scale: float
    timeout_s: float
    vision: str  # auto | on | off


def _checked(parser: argparse.ArgumentParser, args: argparse.Namespace) -> _Options:
    """Refuse a bad option in one line (argparse's exit 2); the defaults that depend on
    ``--autopilot``."""
    try:
        start = tuple(int(v) for v in args.start.split(","))
        assert len(start) == 2
    except (ValueError, AssertionError):
        parser.error(f"--start must be X,Y integers, got {args.start!r}")
    try:
        unmapped = parse_cells(args.unmapped)
    except SkypilotError as exc:
        parser.error(f"--unmapped: {exc}")
    if args.search_nodes < 0:
        parser.error(f"--search-nodes must be 0 (time budgets) or a positive number of nodes, got {args.search_nodes}")
    if args.autopilot and args.time_scale not in (None, 1.0):
        parser.error(f"--time-scale {args.time_scale:g} with --autopilot: a real autopilot flies in real time")
    time_scale = args.time_scale if args.time_scale is not None else (1.0 if args.autopilot else 2.0)
    timeout_s = args.timeout if args.timeout is not None else (900.0 if args.autopilot else 240.0)
    vision = args.vision or ("auto" if args.autopilot else "off")
    try:
        Priority.parse(args.flight_priority or DEFAULT_PRIORITY)
    except SkypilotError as exc:
        parser.error(f"--flight-priority: {exc}")
    return _Options((start[0], start[1]), list(unmapped), time_scale, timeout_s, vision)


def _claim(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """A DDS domain of its own (two demos on one host never meet: skypilot.domain) and an
    output folder no other running demo writes to (``args.out`` moves beside it if taken)."""
    try:
        print(isolate().describe("mission_demo"), flush=True)
        out = run_dir.claim(Path(args.out))  # a second demo running now writes beside this one
    except SkypilotError as exc:
        parser.error(str(exc))
    if out != Path(args.out):
        print(f"{args.out} is in use by another running demo: writing to {out}", flush=True)
        args.out = str(out)


def _interrupt(_signum: int, _frame: object) -> None:
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    # Ctrl-C and a launcher's SIGTERM land the vehicle and stop, even where the shell started us
    # with SIGINT ignored (a background job of a script)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, _interrupt)
    parser = _parser()
    args = parser.parse_args(rclpy.utilities.remove_ros_args(argv if argv is not None else sys.argv)[1:])
    if args.drones != 1:
        return _fleet(parser, args)
    opts = _checked(parser, args)
    _claim(parser, args)
    grid = load_map(args.map)
    vehicle = (f"the autopilot at {args.autopilot}, {args.speed} m/s" if args.autopilot
               else f"the simulated vehicle at {args.speed} m/s x{opts.time_scale} sim time")
    print(f"mission on {args.map} (planner {args.planner}): {grid.width} x {grid.height} cells of {grid.resolution} m, "
          f"start {opts.start}, {vehicle}")
    try:
        report = run_mission(args.map, opts.start, args.instruction, opts.time_scale, args.speed,
                             opts.timeout_s, Path(args.out), planner=args.planner, model_dir=args.model_dir,
                             record="" if args.record == "none" else args.record, unmapped=opts.unmapped,
                             namespace=args.namespace, search_nodes=args.search_nodes,
                             autopilot=args.autopilot, link_mode=args.link_mode,
                             view="hold" if args.view_hold else ("live" if args.view else ""), vision=opts.vision,
                             flight_priority=args.flight_priority)
    except (SkypilotError, TimeoutError, RuntimeError) as exc:  # one line, not a traceback
        print(f"mission_demo: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # the graph is down (run_mission's finally: the bridge lands it)
        print("mission_demo: interrupted (Ctrl-C); an armed vehicle was told to land", file=sys.stderr)
        return 130
    ok = print_summary(report, grid, args.out, args.record != "none", opts.time_scale, bool(opts.unmapped))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
