"""``skypilot regress BAG --out DIR``: replay a bag's inputs through the nodes, compare outputs.

    skypilot regress out/demo/bag --out out/regress                 # localizer, mapper, planner
    skypilot regress BAG --nodes localizer --rate 4 --out DIR
    skypilot regress BAG --set planner.planner=greedy --out DIR    # what if? (exit 1 if worse)
    skypilot regress BAG --namespace uav2 --out DIR                # a bag another drone recorded (/uav2/...)

Exit 0 when nothing regressed beyond the tolerances, 1 with the list of what did (topic,
figure, tolerance), 2 for a bag that cannot be replayed (missing, foreign, without the inputs
the nodes need: the missing topics are named; or whose log times or sources make a replay
meaningless: the bag findings, ``skypilot.bags.health``, are printed before anything is
replayed). A truncated MCAP is replayed up to its last complete chunk, said in the report.

Nothing the user gave is deleted or edited: ``--out`` may not contain (or be) the input bag nor
lie inside it, and ``OUT/replayed`` is replaced only when ``OUT/.skypilot-regress`` (written
here) says this command wrote it. Replaying needs rclpy and the
built workspace (``skypilot_bringup.regress_runner``); it is imported only when the command
runs, so the core stays free of ROS.
"""

from __future__ import annotations

import argparse
import importlib
import shutil
from pathlib import Path

from skypilot.bags import bag_topics
from skypilot.bags.health import BagFinding, check_bag
from skypilot.errors import RefusedInputError
from skypilot.regress import Tolerances, compare_streams, load_streams
from skypilot.regress.report import ReportContext, write_refusal, write_report
from skypilot.regress.streams import GraphTopics

DEFAULT_NODES = "localizer,mapper,planner"
MARKER = ".skypilot-regress"  # in OUT: the outputs this command wrote there (it may replace only those)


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
    p.add_argument("--ignore-bag-findings", action="store_true",
                   help="replay a bag with out-of-order log times or a foreign publisher anyway (findings in the report)")
    p.set_defaults(func=_regress)


def _runner():
    try:
        return importlib.import_module("skypilot_bringup.regress_runner")
    except ImportError as exc:
        raise RefusedInputError(f"replaying needs rclpy and the built workspace (run through scripts/run.sh after "
                                f"`make setup`): {exc}") from None


def _prepare_out(bag: Path, out: Path) -> Path:
    """``OUT/replayed``, cleared if this command wrote it before. An ``--out`` that is or holds
    the input bag, or lies inside it, is refused before anything is written or deleted."""
    src, dst = bag.resolve(), out.resolve()
    if src == dst or src.is_relative_to(dst):
        raise RefusedInputError(f"--out {out} contains the input bag {bag}: its replayed/ would replace the input; "
                                "choose another folder (nothing was deleted)")
    if dst.is_relative_to(src):
        raise RefusedInputError(f"--out {out} lies inside the input bag {bag}; choose a folder outside it")
    replayed = out / "replayed"
    marker = out / MARKER
    if replayed.exists():
        if not marker.is_file() or "replayed" not in marker.read_text().split():
            raise RefusedInputError(f"{replayed} exists and was not written by skypilot regress (no {marker}); "
                                    "not deleted: choose another --out")
        shutil.rmtree(replayed)
    out.mkdir(parents=True, exist_ok=True)
    marker.write_text("replayed\n")  # before the replay creates it: a crash mid-way leaves it ours
    return replayed


def _bag_findings(bag: str, namespace: str, ignore: bool, ctx: ReportContext, out: Path) -> list[BagFinding]:
    """The bag's own findings, printed before the replay; those that make a replay meaningless
    (out-of-order log times, a foreign publisher) refuse it unless ``ignore``."""
    found = check_bag(bag, namespace)
    for f in found:
        print(f"  bag finding: {f.line()}")
    blocking = [f for f in found if f.blocks_replay]
    if blocking and not ignore:
        kinds = "; ".join(sorted({f"{f.kind}{' on ' + f.topic if f.topic else ''}" for f in blocking}))
        reason = (f"{bag}: the bag itself is inconsistent ({kinds}): a replay would not judge the nodes; nothing "
                  "replayed (--ignore-bag-findings replays it anyway)")
        write_refusal(out, ctx, [f.line() for f in found], reason)
        raise RefusedInputError(reason)
    return found


def run_regression(bag: str, out: Path, nodes: list[str], rate: float, overrides: list[str],
                   tol: Tolerances, factories: dict | None = None,
                   namespace: str = "skypilot", ignore_bag_findings: bool = False) -> tuple[bool, list[str]]:
    """Replay, compare, report. Returns (passed, regression lines). ``factories`` replace a
    node class (tests plant regressions with it); ``namespace``: the drone that recorded it."""
    names = GraphTopics(namespace)  # a bad name: the one-line error, before anything starts
    bag_topics(bag)  # a missing or foreign bag: the clear error, before anything starts
    out = Path(out)
    replayed_bag = _prepare_out(Path(bag), out)
    settings = {"nodes": ",".join(nodes), "rate": rate, "overrides": list(overrides), "tolerances": tol.as_dict()}
    if names.namespace != "skypilot":
        settings["namespace"] = names.namespace
    ctx = ReportContext(title=f"skypilot regress {bag}", recorded=str(bag), replayed=str(replayed_bag),
                        settings=settings)
    found = _bag_findings(bag, names.namespace, ignore_bag_findings, ctx, out)
    runner = _runner()
    result = runner.replay(bag, replayed_bag, nodes, rate, runner.parse_overrides(overrides, nodes),
                           factories=factories, namespace=names.namespace)
    topics = sorted(set(result.outputs))
    # plans are scored against the coverage in force, an input when the mapper is not replayed;
    # poses are paired with the recorded scans by stamp
    scoring = sorted({*topics, names.coverage, names.scan})
    recorded = load_streams(bag, scoring, names.namespace)
    replayed = load_streams(replayed_bag, topics, names.namespace)
    comparison = compare_streams(recorded, replayed, tol, topics, pose_pairing="stamp")
    comparison.bag_findings = [f.line() for f in found]
    comparison.notes += [f"{t}: not in the bag (optional input), not replayed" for t in result.missing_optional]
    if result.lost_deliveries:  # lock-step gave up waiting for them: this replay may not repeat exactly
        comparison.notes.append(f"{result.lost_deliveries} message deliveries inside the replay never arrived "
                                "(waited 10 s each); lock-step went on without them")
    ctx.inputs = result.inputs
    write_report(out, comparison, ctx, recorded, replayed)
    return comparison.passed, [f.line() for f in comparison.regressions]


def _regress(args: argparse.Namespace) -> int:
    nodes = [n.strip() for n in args.nodes.split(",") if n.strip()]
    tol = Tolerances.from_overrides(args.tolerance)
    out = Path(args.out)
    passed, regressions = run_regression(args.bag, out, nodes, args.rate, args.set, tol, namespace=args.namespace,
                                         ignore_bag_findings=args.ignore_bag_findings)
    if passed:
        print(f"regress {args.bag}: PASS, nothing regressed beyond tolerance (nodes {','.join(nodes)}); "
              f"report {out / 'report.md'}")
        return 0
    print(f"regress {args.bag}: FAIL, {len(regressions)} regressed (nodes {','.join(nodes)}):")
    for line in regressions:
        print(f"  REGRESSED {line}")
    print(f"report {out / 'report.md'}")
    return 1

