"""fleet_demo: N simulated drones fly one field together, coordinated, and the bag records the whole fleet.

    fleet_demo --drones 3 [--map config/maps/sample_field.yaml] [--instruction TEXT] [--out out/fleet-demo]
               [--cut uav2] [--compare] [--port-base 14540] [--no-deconflict-in-flight]

Each drone is a whole graph under /uavI (simulated vehicle on udp 14540 + I - 1, bridge,
coverage mapper, planner), the fleet_coordinator splits the field among them
(``skypilot_fleet.fleet_graph``). ``--cut NAME`` closes that drone's link after it has covered
4 cells (the others cover the rest). ``--compare`` flies the same mission with one drone first,
for the time ratio; ``--port-base 0`` takes any free ports (14540 is taken where PX4 SITL runs).
The mission is one FleetCoverageSearch goal; the coordinator sends each drone its plan in
segments (``--no-deconflict-in-flight``: whole, for comparison). Prints CR, collisions, the
conflicts planned and those flown (from the vehicles' true tracks), each drone's mode; writes
``bag/`` (mcap, the whole fleet). ``main(argv)`` is the entry point ``mission_demo --drones N``
calls; it returns the exit status (0: every free cell covered).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import rclpy
from skypilot_bringup.mission_recorder import MissionRecorder

from skypilot import run_dir
from skypilot.compliance import compliance
from skypilot.coverage import validate_plan
from skypilot.domain import isolate
from skypilot.errors import SkypilotError
from skypilot.fleet.flown import flown_trajectory
from skypilot.grid import GridMap, load_map
from skypilot.instruction import parse_instruction
from skypilot_fleet.fleet_graph import FleetFlight, FleetGraph

MAX_DRONES = 4


def starts_for(grid: GridMap, n: int) -> list[tuple[int, int]]:
    """The first n free cells of the south row, west to east (a launch line)."""
    free = sorted(grid.free_cells(), key=lambda c: (c[1], c[0]))
    return free[:n]


def fly(grid: GridMap, map_yaml: str, n: int, cut: str | None, out: Path | None, port_base: int,
        deconflict_in_flight: bool = True, instruction: str = "") -> FleetFlight:
    context = rclpy.Context()
    rclpy.init(context=context)
    graph = FleetGraph(context, grid, map_yaml, starts_for(grid, n), port_base=port_base,
                       deconflict_in_flight=deconflict_in_flight)
    recorder = None
    bag = out / "bag" if out is not None else None
    try:
        if bag is not None:
            recorder = MissionRecorder(bag, graph.nodes, "mcap", context=context)
            graph.executor.add_node(recorder.node)
        flight = graph.fly(instruction or "cover the whole field", cut=cut)
        if recorder is not None:
            count = recorder.close(grid, map_yaml, {"drones": n, "cut": cut, "starts": [list(c) for c in starts_for(grid, n)]})
            print(f"bag {bag}: {count} messages of {len(recorder.topics)} topics, the whole fleet")
        return flight
    finally:
        graph.close()
        if recorder is not None:
            recorder.node.destroy_node()
        rclpy.shutdown(context=context)
        context.destroy()


def report(grid: GridMap, flight: FleetFlight, n: int, instruction: str = "") -> None:
    free = set(grid.free_cells())
    collisions = sum(len(validate_plan(grid, t[0], t[1:])) for t in flight.tracks.values() if t)
    sets = flight.plan_sets
    flown = flight.flown_conflicts()
    res = flight.result
    print(f"{n} drone(s): CR {res.coverage_rate:.2%} of {res.cells_required} required cells ({len(flight.covered & free)} "
          f"of {len(free)} free) in {flight.flight_s:.1f} s, "
          f"collisions {collisions}, plan sets {len(sets)} (conflicts found {sum(p['conflicts_found'] for p in sets)}, "
          f"left {sum(p['conflicts_left'] for p in sets)}), conflicts flown {len(flown)} "
          f"(the vehicles' true tracks, {len(flight.samples)} samples), lost {flight.lost or 'none'}")
    for c in flown:
        print(f"  CONFLICT {c.describe()}")
    if instruction:
        spec = parse_instruction(instruction, grid.width, grid.height)
        e = compliance(spec, flown_trajectory(flight.points), grid.obstacles)
        terms = ", ".join(f"{s.kind.value} {s.region} {s.score:.2f} ({s.detail})" for s in e.directives)
        print(f"  E over the fleet's union of flown paths {e.overall:.2f}: {terms}"
              f"{'; VIOLATION ' + '; '.join(e.violations) if e.violations else ''}")
    for name, track in flight.tracks.items():
        waits = flight.gate.get(name, {}).get("waits", 0)
        print(f"  {name}: {len(set(track))} cells, stopped short by the gate {waits} time(s), mode {flight.modes[name]}")

def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--drones", type=int, default=3, help=f"fleet size 1-{MAX_DRONES} (default 3)")
    p.add_argument("--map", default="config/maps/sample_field.yaml")
    p.add_argument("--instruction", default="", help="operator instruction, sent to every drone (default: cover the whole field)")
    p.add_argument("--out", default="out/fleet-demo")
    p.add_argument("--cut", default=None, help="close this drone's link mid-mission, e.g. uav2")
    p.add_argument("--compare", action="store_true", help="fly one drone first, for the time ratio")
    p.add_argument("--no-deconflict-in-flight", action="store_true",
                   help="send each planner's plan to its bridge whole (the holds dropped), for comparison")
    p.add_argument("--port-base", type=int, default=14540, help="drone i's vehicle on udp PORT_BASE + i - 1 (0: any free port)")
    args = p.parse_args(argv)
    if not (args.port_base == 0 or 1024 <= args.port_base <= 65535 - MAX_DRONES):
        p.error(f"--port-base must be 0 or a port 1024-{65535 - MAX_DRONES}, got {args.port_base}")
    if not 1 <= args.drones <= MAX_DRONES:
        p.error(f"--drones must be 1-{MAX_DRONES}, got {args.drones}")
    if args.cut is not None and args.cut not in {f"uav{i + 1}" for i in range(args.drones)}:
        p.error(f"--cut names no drone of the fleet (uav1..uav{args.drones}), got {args.cut!r}")
    try:
        grid = load_map(args.map)
    except (SkypilotError, OSError) as exc:  # a missing or unreadable file is an OSError
        p.error(f"--map: {exc}")
    try:  # refused here in one line, not after the fleet has flown (its report reads it again)
        if args.instruction:
            parse_instruction(args.instruction, grid.width, grid.height)
    except SkypilotError as exc:
        p.error(f"--instruction: {exc}")
    if len(starts_for(grid, args.drones)) < args.drones:
        p.error(f"--drones {args.drones}: {args.map} has {grid.free_count} free cell(s), one start each is needed")
    try:
        print(isolate().describe("fleet_demo"), flush=True)
        out = run_dir.claim(Path(args.out))
    except SkypilotError as exc:
        p.error(str(exc))
    try:
        single = fly(grid, args.map, 1, None, None, args.port_base, instruction=args.instruction) if args.compare else None
        flight = fly(grid, args.map, args.drones, args.cut, out, args.port_base, not args.no_deconflict_in_flight,
                     args.instruction)
    except (TimeoutError, RuntimeError, SkypilotError) as exc:
        print(f"fleet_demo: {exc}", file=sys.stderr)
        return 1
    if single is not None:
        report(grid, single, 1)
    report(grid, flight, args.drones, args.instruction)
    if single is not None:
        print(f"time ratio, {args.drones} drones / 1 drone: {flight.flight_s / single.flight_s:.3f}")
    return 0 if flight.result.cells_covered == flight.result.cells_required else 1
