"""``skypilot bag info BAG`` and ``skypilot bag flight``: rosbag2 bags without ``ros2 bag``.

Replaying over DDS needs rclpy: ``install/skypilot_bringup/lib/skypilot_bringup/bag_play``
(``ros2 run skypilot_bringup bag_play`` on a full install).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from skypilot.bags import bag_topics, read_bag


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("bag", help="rosbag2 bags: inspect, synthesize golden flight bags")
    sub = p.add_subparsers(dest="bag_command", metavar="ACTION")
    sub.required = True
    info = sub.add_parser("info", help="topics, types, counts and duration of a bag")
    info.add_argument("bag")
    info.set_defaults(func=_info)
    flight = sub.add_parser("flight", help="write a golden flight bag: scans, attitude, truth")
    flight.add_argument("--map", required=True, help="map_server YAML of the field")
    flight.add_argument("--start", default="0,0", help="start cell X,Y")
    flight.add_argument("--cells", type=int, default=0, help="fly only the first N cells of the plan")
    flight.add_argument("--speed", type=float, default=2.0, help="m/s")
    flight.add_argument("--rate", type=float, default=10.0, help="radar rate, Hz")
    flight.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    flight.add_argument("--out", required=True, help="bag folder to create")
    flight.set_defaults(func=_flight)


def _info(args: argparse.Namespace) -> int:
    topics = bag_topics(args.bag)
    stamps = [m.timestamp_ns for m in read_bag(args.bag)]
    duration = (max(stamps) - min(stamps)) * 1e-9 if stamps else 0.0
    print(f"bag {args.bag}: {len(stamps)} messages over {duration:.2f} s")
    width = max((len(t) for t in topics), default=5)
    for topic, (msgtype, count) in sorted(topics.items()):
        print(f"  {topic:<{width}}  {count:>7}  {msgtype}")
    return 0


def _flight(args: argparse.Namespace) -> int:
    from skypilot.grid import load_map  # noqa: PLC0415 - only this action needs the planners
    from skypilot.planners import make_planner  # noqa: PLC0415
    from skypilot.sim.flight_log import write_flight_bag  # noqa: PLC0415

    from skypilot.grid import check_start  # noqa: PLC0415
    from skypilot.validation import SizeLimits, check_int, check_number, check_plannable  # noqa: PLC0415

    speed = check_number("--speed", args.speed, 0.0, 20.0, lo_open=True)
    rate = check_number("--rate", args.rate, 0.0, 1000.0, lo_open=True)
    check_int("--cells", args.cells, 0, None)
    limits = SizeLimits.load()
    grid = load_map(args.map, limits)
    check_plannable(grid.free_count, limits)
    try:
        x, y = (int(v) for v in args.start.split(","))
    except ValueError:
        raise ValueError(f"--start must be X,Y integers, got {args.start[:40]!r}") from None
    start = check_start(grid, (x, y))
    cells = make_planner("grounded").plan(grid, None, start).cells
    if args.cells > 0:
        cells = cells[: args.cells]
    samples = write_flight_bag(Path(args.out), grid, [start, *cells], speed, rate, storage=args.storage)
    print(f"wrote {args.out}: {len(samples)} scans over {len(cells)} cells ({samples[-1].t_s:.1f} s)")
    return 0
