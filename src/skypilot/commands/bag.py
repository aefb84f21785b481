"""``skypilot bag info BAG``, ``bag compare A B``, ``bag slice``, ``bag recover BAG`` and
``bag flight``: rosbag2 bags without ``ros2 bag``.

``bag info`` also says what is wrong with a bag: a damaged storage file (read as far as it
goes, and how much was lost), and the bag findings of ``skypilot.bags.health`` (out-of-order
log times, gaps, clock jumps, foreign publishers).

Replaying over DDS needs rclpy: ``install/skypilot_bringup/lib/skypilot_bringup/bag_play``
(``ros2 run skypilot_bringup bag_play`` on a full install).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from skypilot.bags import bag_damage, bag_topics, read_bag, read_bag_config, recover_bag, slice_bag
from skypilot.bags.health import check_bag
from skypilot.errors import RefusedInputError


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("bag", help="rosbag2 bags: inspect, synthesize golden flight bags")
    sub = p.add_subparsers(dest="bag_command", metavar="ACTION")
    sub.required = True
    info = sub.add_parser("info", help="topics, types, counts and duration of a bag")
    info.add_argument("bag")
    info.add_argument("--namespace", default="skypilot", metavar="NS",
                      help="the drone that recorded it (its single-source topics /NS/...; default skypilot)")
    info.set_defaults(func=_info)
    rec = sub.add_parser("recover", help="rebuild a bag whose recorder was killed: a new valid bag beside it")
    rec.add_argument("bag")
    rec.add_argument("--out", default="", help="the new bag (default BAG.recovered beside it)")
    rec.add_argument("--in-place", action="store_true",
                     help="only write BAG's missing (or in-progress) metadata.yaml from its storage, as ros2 bag reindex")
    rec.set_defaults(func=_recover)
    compare = sub.add_parser("compare", help="compare two recorded bags' outputs (no nodes run); exit 1 if B regressed")
    compare.add_argument("a", help="the reference bag")
    compare.add_argument("b", help="the bag judged against it")
    compare.add_argument("--topics", nargs="*", default=None, help="only these topics (default: all of A's)")
    compare.add_argument("--pairing", choices=("time", "stamp"), default="time",
                         help="pair poses by time since the first pose (two flights) or by stamp (a replay)")
    compare.add_argument("--tolerance", action="append", default=[], metavar="NAME=VALUE")
    compare.add_argument("--out", default="", help="also write report.md, summary.json and PNGs here")
    compare.add_argument("--namespace", default="skypilot", metavar="NS",
                         help="the drone that recorded both bags (its topics /NS/...; default skypilot)")
    compare.set_defaults(func=_compare)
    cut = sub.add_parser("slice", help="copy the first seconds of a bag (configuration kept): a quick regression test")
    cut.add_argument("src")
    cut.add_argument("dst", help="bag folder to create")
    cut.add_argument("--end", type=float, default=None, help="seconds after the first message (default: all)")
    cut.add_argument("--drop", nargs="*", default=[], metavar="TOPIC", help="leave these topics out")
    cut.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap")
    cut.set_defaults(func=_slice)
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
    from skypilot.regress.streams import GraphTopics  # noqa: PLC0415

    names = GraphTopics(args.namespace)
    topics = bag_topics(args.bag)
    stamps = [m.timestamp_ns for m in read_bag(args.bag)]
    duration = (max(stamps) - min(stamps)) * 1e-9 if stamps else 0.0
    print(f"bag {args.bag}: {len(stamps)} messages over {duration:.2f} s")
    width = max((len(t) for t in topics), default=5)
    for topic, (msgtype, count) in sorted(topics.items()):
        print(f"  {topic:<{width}}  {count:>7}  {msgtype}")
    for finding in check_bag(args.bag, names.namespace):
        print(f"{'warning' if finding.kind == 'damaged' else 'bag finding'}: {finding.line()}")
    config = read_bag_config(args.bag)
    if config is None:
        print("no stored configuration (not recorded by a Skypilot mission)")
        return 0
    mission, field = config.get("mission", {}), config.get("map", {})
    if field:
        print(f"configuration: map {field.get('yaml', '?')} ({field.get('width')} x {field.get('height')} cells of "
              f"{field.get('resolution')} m)")
    else:
        print("configuration: no map stored (the recorder stores it on close: an interrupted recording?)")
    for row in field.get("rows", []):
        print(f"  {row}")
    for key, value in sorted(mission.items()):
        print(f"  mission.{key} = {json.dumps(value)}")
    for node, params in sorted(config.get("nodes", {}).items()):
        print(f"  node {node}: " + ", ".join(f"{k}={json.dumps(v)}" for k, v in sorted(params.items())))
    return 0


def _recover(args: argparse.Namespace) -> int:
    done = recover_bag(args.bag, args.out or None, in_place=args.in_place)
    for line in done.lost:
        print(f"lost: {line}")
    if not done.lost:
        print("lost: nothing (every storage file was whole)")
    where = f"metadata.yaml of {done.out} rebuilt" if args.in_place else f"wrote {done.out}"
    print(f"recover {args.bag}: {where}: {done.summary()}")
    return 0


def _slice(args: argparse.Namespace) -> int:
    if args.end is not None and not args.end > 0:
        raise RefusedInputError(f"--end must be a positive number of seconds, got {args.end}")
    n = slice_bag(args.src, args.dst, args.end, args.drop, args.storage)
    print(f"wrote {args.dst}: {n} messages of {args.src}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from skypilot.regress import Tolerances, compare_streams, load_streams  # noqa: PLC0415
    from skypilot.regress.report import ReportContext, write_report  # noqa: PLC0415
    from skypilot.regress.streams import GraphTopics  # noqa: PLC0415

    names = GraphTopics(args.namespace)  # a bad name: the one-line error, before any bag is read
    tol = Tolerances.from_overrides(args.tolerance)
    topics_a, topics_b = bag_topics(args.a), bag_topics(args.b)
    topics = sorted(args.topics if args.topics is not None else topics_a)
    scoring = sorted({*topics, names.coverage})  # plans are scored against the coverage in force
    a, b = load_streams(args.a, scoring, names.namespace), load_streams(args.b, scoring, names.namespace)
    comparison = compare_streams(a, b, tol, topics, pose_pairing=args.pairing)
    comparison.bag_findings = [f"damaged: {note}" for bag in (args.a, args.b) for note in bag_damage(bag)]
    for line in comparison.bag_findings:
        print(f"  warning: {line}")
    if args.topics is None:
        comparison.notes += [f"{t}: in {args.b} only, not compared" for t in sorted(set(topics_b) - set(topics))]
    if args.out:
        ctx = ReportContext(title=f"skypilot bag compare {args.a} {args.b}", recorded=args.a, replayed=args.b,
                            settings={"pairing": args.pairing, "tolerances": tol.as_dict(),
                                      **({"namespace": names.namespace} if names.namespace != "skypilot" else {})})
        write_report(Path(args.out), comparison, ctx, a, b)
    for f in comparison.findings:
        print(f"  {'ok       ' if f.ok else 'REGRESSED'} {f.line()}")
    for note in comparison.notes:
        print(f"  note: {note}")
    verdict = "PASS" if comparison.passed else f"FAIL, {len(comparison.regressions)} regressed"
    print(f"compare {args.a} -> {args.b}: {verdict}")
    return 0 if comparison.passed else 1


def _flight(args: argparse.Namespace) -> int:
    from skypilot.grid import (
        check_start,  # noqa: PLC0415
        load_map,  # noqa: PLC0415 - only this action needs the planners
    )
    from skypilot.planners import make_planner  # noqa: PLC0415
    from skypilot.sim.flight_log import write_flight_bag  # noqa: PLC0415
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
        raise RefusedInputError(f"--start must be X,Y integers, got {args.start[:40]!r}") from None
    start = check_start(grid, (x, y))
    cells = make_planner("grounded").plan(grid, None, start).cells
    if args.cells > 0:
        cells = cells[: args.cells]
    samples = write_flight_bag(Path(args.out), grid, [start, *cells], speed, rate, storage=args.storage)
    print(f"wrote {args.out}: {len(samples)} scans over {len(cells)} cells ({samples[-1].t_s:.1f} s)")
    return 0
