"""fleet_demo: N simulated drones fly one field together, coordinated, and the bag records the whole fleet.

    fleet_demo --drones 3 [--map config/maps/sample_field.yaml] [--out out/fleet-demo] [--cut uav2] [--compare]

Each drone is a whole graph under /uavI (simulated vehicle on udp 14540 + I - 1, bridge,
coverage mapper, planner), the fleet_coordinator splits the field among them
(``skypilot_fleet.fleet_graph``). ``--cut NAME`` closes that drone's link after it has covered
4 cells (the others cover the rest). ``--compare`` flies the same mission with one drone first,
for the time ratio; ``--port-base 0`` takes any free ports (14540 is taken where PX4 SITL runs). Prints CR, collisions, conflicts, each drone's mode; writes ``bag/`` (mcap).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import rclpy
from skypilot_bringup.mission_recorder import MissionRecorder

from skypilot import run_dir
from skypilot.coverage import validate_plan
from skypilot.domain import isolate
from skypilot.errors import SkypilotError
from skypilot.grid import GridMap, load_map
from skypilot_fleet.fleet_graph import FleetFlight, FleetGraph

MAX_DRONES = 4


def starts_for(grid: GridMap, n: int) -> list[tuple[int, int]]:
    """The first n free cells of the south row, west to east (a launch line)."""
    free = sorted(grid.free_cells(), key=lambda c: (c[1], c[0]))
    return free[:n]


def fly(grid: GridMap, map_yaml: str, n: int, cut: str | None, out: Path | None, port_base: int) -> FleetFlight:
    context = rclpy.Context()
    rclpy.init(context=context)
    graph = FleetGraph(context, grid, map_yaml, starts_for(grid, n), port_base=port_base)
    recorder = None
    try:
        if out is not None:
            recorder = MissionRecorder(out / "bag", graph.nodes, "mcap", context=context)
            graph.executor.add_node(recorder.node)
        flight = graph.fly(cut=cut)
        if recorder is not None:
            count = recorder.close(grid, map_yaml, {"drones": n, "cut": cut, "starts": [list(c) for c in starts_for(grid, n)]})
            print(f"bag {out / 'bag'}: {count} messages of {len(recorder.topics)} topics, the whole fleet")
        return flight
    finally:
        graph.close()
        if recorder is not None:
            recorder.node.destroy_node()
        rclpy.shutdown(context=context)
        context.destroy()


def report(grid: GridMap, flight: FleetFlight, n: int) -> None:
    free = set(grid.free_cells())
    collisions = sum(len(validate_plan(grid, t[0], t[1:])) for t in flight.tracks.values() if t)
    sets = flight.plan_sets
    print(f"{n} drone(s): CR {len(flight.covered & free) / len(free):.2%} of {len(free)} free cells in {flight.flight_s:.1f} s, "
          f"collisions {collisions}, plan sets {len(sets)} (conflicts found {sum(p['conflicts_found'] for p in sets)}, "
          f"left {sum(p['conflicts_left'] for p in sets)}), lost {flight.lost or 'none'}")
    for name, track in flight.tracks.items():
        print(f"  {name}: {len(set(track))} cells, mode {flight.modes[name]}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--drones", type=int, default=3, help=f"fleet size 1-{MAX_DRONES} (default 3)")
    p.add_argument("--map", default="config/maps/sample_field.yaml")
    p.add_argument("--out", default="out/fleet-demo")
    p.add_argument("--cut", default=None, help="close this drone's link mid-mission, e.g. uav2")
    p.add_argument("--compare", action="store_true", help="fly one drone first, for the time ratio")
    p.add_argument("--port-base", type=int, default=14540, help="drone i's vehicle on udp PORT_BASE + i - 1 (0: any free port)")
    args = p.parse_args(argv)
    if not (args.port_base == 0 or 1024 <= args.port_base <= 65535 - MAX_DRONES):
        p.error(f"--port-base must be 0 or a port 1024-{65535 - MAX_DRONES}, got {args.port_base}")
    if not 1 <= args.drones <= MAX_DRONES:
        p.error(f"--drones must be 1-{MAX_DRONES}, got {args.drones}")
    if args.cut is not None and args.cut not in {f"uav{i + 1}" for i in range(args.drones)}:
        p.error(f"--cut names no drone of the fleet (uav1..uav{args.drones}), got {args.cut!r}")
    try:
        print(isolate().describe("fleet_demo"), flush=True)
        out = run_dir.claim(Path(args.out))
        grid = load_map(args.map)
    except SkypilotError as exc:
        p.error(str(exc))
    try:
        single = fly(grid, args.map, 1, None, None, args.port_base) if args.compare else None
        flight = fly(grid, args.map, args.drones, args.cut, out, args.port_base)
    except (TimeoutError, RuntimeError, SkypilotError) as exc:
        print(f"fleet_demo: {exc}", file=sys.stderr)
        return 1
    if single is not None:
        report(grid, single, 1)
    report(grid, flight, args.drones)
    if single is not None:
        print(f"time ratio, {args.drones} drones / 1 drone: {flight.flight_s / single.flight_s:.3f}")
    return 0 if flight.covered >= set(grid.free_cells()) else 1
