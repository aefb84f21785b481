"""``skypilot regress BAG --out DIR``: replay a bag's inputs through the nodes, compare outputs.

    skypilot regress out/demo/bag --out out/regress                 # localizer, mapper, planner
    skypilot regress BAG --nodes localizer --rate 4 --out DIR
    skypilot regress BAG --set planner.planner=greedy --out DIR    # what if? (exit 1 if worse)
    skypilot regress BAG --namespace uav2 --out DIR                # a bag another drone recorded (/uav2/...)

Exit 0 when nothing regressed beyond the tolerances, 1 with the list of what did (topic,
figure, tolerance), 2 for a bag that cannot be replayed (missing, truncated, foreign, or
without the inputs the nodes need: the missing topics are named). Replaying needs rclpy and the
built workspace (``skypilot_bringup.regress_runner``); it is imported only when the command
runs, so the core stays free of ROS.
"""

from __future__ import annotations

import argparse
import importlib
import shutil
from pathlib import Path

from skypilot.bags import bag_topics
from skypilot.regress import Tolerances, compare_streams, load_streams
from skypilot.regress.report import ReportContext, write_report
from skypilot.regress.streams import GraphTopics

DEFAULT_NODES = "localizer,mapper,planner"


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("regress", help="replay a bag's inputs through the nodes; compare with its outputs")
    p.add_argument("bag", help="rosbag2 bag (a mission's recording, e.g. out/demo/bag)")
    p.add_argument("--nodes", default=DEFAULT_NODES, help=f"nodes to run, comma-separated (default {DEFAULT_NODES})")
    p.add_argument("--rate", type=float, default=1.0, help="wall-clock pace (sim time is the bag's either way)")
    p.add_argument("--out", required=True, help="folder for report.md, summary.json, PNGs and the replayed bag")
    p.add_argument("--set", action="append", default=[], metavar="NODE.PARAM=VALUE",
                   help="override a node parameter (repeatable), e.g. planner.planner=greedy")
    p.add_argument("--tolerance", action="append", default=[], metavar="NAME=VALUE",
                   help="override a tolerance (repeatable; names in skypilot.regress.Tolerances)")
    p.add_argument("--namespace", default="skypilot", metavar="NS",
                   help="the drone that recorded the bag (its topics /NS/...); the nodes run under it (default skypilot)")
    p.set_defaults(func=_regress)


def _runner():
    try:
        return importlib.import_module("skypilot_bringup.regress_runner")
    except ImportError as exc:
        raise ValueError(f"replaying needs rclpy and the built workspace (run through scripts/run.sh after "
                         f"`make setup`): {exc}") from None


def run_regression(bag: str, out: Path, nodes: list[str], rate: float, overrides: list[str],
                   tol: Tolerances, factories: dict | None = None,
                   namespace: str = "skypilot") -> tuple[bool, list[str]]:
    """Replay, compare, report. Returns (passed, regression lines). ``factories`` replace a
    node class (tests plant regressions with it); ``namespace``: the drone that recorded it."""
    names = GraphTopics(namespace)  # a bad name: the one-line error, before anything starts
    bag_topics(bag)  # a missing, truncated or foreign bag: the clear error, before anything starts
    runner = _runner()
    out.mkdir(parents=True, exist_ok=True)
    replayed_bag = out / "replayed"
    if replayed_bag.exists():
        shutil.rmtree(replayed_bag)
    result = runner.replay(bag, replayed_bag, nodes, rate, runner.parse_overrides(overrides, nodes),
                           factories=factories, namespace=names.namespace)
    topics = sorted(set(result.outputs))
    # plans are scored against the coverage in force, an input when the mapper is not replayed
    scoring = sorted({*topics, names.coverage})
    recorded = load_streams(bag, scoring, names.namespace)
    replayed = load_streams(replayed_bag, topics, names.namespace)
    comparison = compare_streams(recorded, replayed, tol, topics, pose_pairing="stamp")
    comparison.notes += [f"{t}: not in the bag (optional input), not replayed" for t in result.missing_optional]
    if result.lost_deliveries:  # lock-step gave up waiting for them: this replay may not repeat exactly
        comparison.notes.append(f"{result.lost_deliveries} message deliveries inside the replay never arrived "
                                "(waited 10 s each); lock-step went on without them")
    settings = {"nodes": ",".join(nodes), "rate": rate, "overrides": list(overrides), "tolerances": tol.as_dict()}
    if names.namespace != "skypilot":
        settings["namespace"] = names.namespace
    ctx = ReportContext(title=f"skypilot regress {bag}", recorded=str(bag), replayed=str(replayed_bag),
                        settings=settings, inputs=result.inputs)
    write_report(out, comparison, ctx, recorded, replayed)
    return comparison.passed, [f.line() for f in comparison.regressions]


def _regress(args: argparse.Namespace) -> int:
    nodes = [n.strip() for n in args.nodes.split(",") if n.strip()]
    tol = Tolerances.from_overrides(args.tolerance)
    out = Path(args.out)
    passed, regressions = run_regression(args.bag, out, nodes, args.rate, args.set, tol, namespace=args.namespace)
    if passed:
        print(f"regress {args.bag}: PASS, nothing regressed beyond tolerance (nodes {','.join(nodes)}); "
              f"report {out / 'report.md'}")
        return 0
    print(f"regress {args.bag}: FAIL, {len(regressions)} regressed (nodes {','.join(nodes)}):")
    for line in regressions:
        print(f"  REGRESSED {line}")
    print(f"report {out / 'report.md'}")
    return 1

