"""``skypilot bench <study>``: the arguments of the bench studies (skypilot.bench.studies).

Each verb imports its study only when it runs (``skypilot --help`` stays light) and hands it
``args.provenance``: the command that reproduces the run, the UTC date, the commit and the
machine's load, which the study writes into every JSON it produces.
"""

from __future__ import annotations

import argparse
import datetime as dt
import importlib
import os
import platform
import shlex
import subprocess
from collections.abc import Callable, Iterable
from typing import Any

from skypilot import resources

# verb -> (module in skypilot.bench.studies, one-line help, function adding its arguments)
Study = tuple[str, str, Callable[[argparse.ArgumentParser], None]]


def _ints(text: str) -> tuple[int, ...]:
    """A comma list of integers (an argparse type: its error becomes the usual one-line message)."""
    try:
        values = tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        values = ()
    if not values:
        raise argparse.ArgumentTypeError(f"expected a comma list of integers, got {text[:40]!r}")
    return values


def _names(known: Iterable[str]) -> Callable[[str], tuple[str, ...]]:
    """An argparse type: a comma list of names out of ``known``."""
    known = tuple(known)

    def parse(text: str) -> tuple[str, ...]:
        names = tuple(v.strip() for v in text.split(",") if v.strip())
        bad = [n for n in names if n not in known]
        if not names or bad:
            raise argparse.ArgumentTypeError(f"expected a comma list of {', '.join(known)}, got {text[:40]!r}")
        return names

    return parse


def _dr_bound(p: argparse.ArgumentParser) -> None:
    p.add_argument("--family", default="scattered")
    p.add_argument("--density", default="dense")
    p.add_argument("--seeds", default="0", help="comma list; each needs RESULTS/revisit_front_{family}_{density}_seed{S}.json")
    p.add_argument("--time-limits", default="10", help="ILP time limit per solve, one refinement pass per value, e.g. 10,40")
    p.add_argument("--budget-s", type=float, default=3000.0, help="stop solving after this many seconds (the bound stays valid)")
    p.add_argument("--results", default="bench/results/table1-dr-budget", help="folder of the fronts and the ILP cache (read and written)")
    p.add_argument("--json", help="default: RESULTS/dr_bound_{family}_{density}_seed{seed}[_ilp_only].json")
    p.add_argument("--ilp-only", action="store_true", help="bound k <= 2 by the ILP too (a check independent of revisit_front's proofs)")


def _dr_budget_rh(p: argparse.ArgumentParser) -> None:
    from skypilot.grid import DENSITIES, FAMILIES  # noqa: PLC0415

    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--planner", default="grounded", choices=("grounded", "mission"))
    p.add_argument("--families", type=_names(FAMILIES), default=tuple(FAMILIES), help="comma list (default all)")
    p.add_argument("--densities", type=_names(DENSITIES), default=tuple(DENSITIES), help="comma list (default all)")
    p.add_argument("--search-nodes", type=int, default=40_000, help="kernel nodes per plan (default 40,000, the bench's effort)")


def _llm_backends(p: argparse.ArgumentParser) -> None:
    p.add_argument("--calls", type=int, default=10, help="calls per latency row")
    p.add_argument("--sizes", type=_ints, default=(10, 20), help="map sides for the prompt sizes (default 10,20)")
    p.add_argument("--out", default="bench/results/llm_backends.json")


def _operating_points(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seed", type=int, default=1000)
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--size", type=int, nargs=2, default=(10, 10), metavar=("W", "H"))
    p.add_argument("--cells", nargs="+", default=[f"{f}/{d}" for f in ("blocks", "scattered") for d in ("sparse", "medium", "dense")],
                   help="family/density pairs, e.g. blocks/dense")
    p.add_argument("--c2", type=float, nargs="+", default=[1.0, 1.5, 2.0, 3.0])
    p.add_argument("--param", action="append", default=[], help="extra planner field NAME=JSON, e.g. long_walk_budget_s=0.2 (repeatable)")
    p.add_argument("--json", help="write every record here")


def _perception_speed(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scans", type=int, default=500, help="scans integrated for the cost figure (default 500)")
    p.add_argument("--real-data", default="../shared/data/real", help="folder holding carmen/intel-corrected.log.gz (skipped if absent)")
    p.add_argument("--no-burst", action="store_true", help="leave out the 200 Hz burst through the mapper node (needs rclpy)")
    p.add_argument("--json", default="", help="also write the figures here")


def _plan_flood_latency(p: argparse.ArgumentParser) -> None:
    p.add_argument("--calls", type=int, default=40)
    p.add_argument("--flood-hz", type=float, default=200.0)
    p.add_argument("--json", default=None, help="write the figures here")


def _revisit_front(p: argparse.ArgumentParser) -> None:
    p.add_argument("--family", default="scattered")
    p.add_argument("--density", default="dense")
    p.add_argument("--seeds", default="0", help="comma list, e.g. 0,11,12,13,14")
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--kmax", type=int, default=2, choices=(1, 2), help="largest revisit count proved (2: every pair of hubs, slow)")
    p.add_argument("--no-planner", action="store_true", help="skip the planner's per-mission plans")
    p.add_argument("--json", help="write the per-map results here ({seed} is replaced by the seed)")
    p.add_argument("--front", type=int, default=0, metavar="NODES", help="also the walks with more revisits (the trade-off front from a "
                   "covering walk, NODES kernel nodes a map) and the mean-DR optimum with them")
    p.add_argument("--reuse", help="an earlier run's --json ({seed} is replaced): reuse its exact figures, rerun the searches")


def _unmapped_missions(p: argparse.ArgumentParser) -> None:
    p.add_argument("--missions", type=int, default=20)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--map", default=str(resources.path("config/maps/sample_field.yaml")))
    p.add_argument("--time-scale", type=float, default=2.0)
    p.add_argument("--timeout", type=float, default=240.0, help="per mission, wall seconds")
    p.add_argument("--out", default="out/unmapped")
    p.add_argument("--one", default=None, help=argparse.SUPPRESS)  # internal: "CELLS" of one mission, in a child process
    p.add_argument("--json", default=None, help=argparse.SUPPRESS)


def _walk_quality(p: argparse.ArgumentParser) -> None:
    p.add_argument("--results", default="bench/results/table1-seed0/results.json", help="a table1 results.json with reference walks")
    p.add_argument("--budget-ms", type=float, default=None, help="search time budget (default: the planner's fixed effort)")
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--python", action="store_true", help="pure-Python search (SKYPILOT_NATIVE=0)")


STUDIES: dict[str, Study] = {
    "dr-bound": ("dr_bound", "upper bound on mean CR at mean DR <= the paper's DR, for any planner (Table I maps)", _dr_bound),
    "dr-budget-rh": ("dr_budget_rh", "the DR budget over whole receding-horizon missions", _dr_budget_rh),
    "llm-backends": ("llm_backends", "prompt tokens of A1-A4 and the cost of one LLM call, direct and over HTTP", _llm_backends),
    "operating-points": ("operating_points", "grounded CR / DR per c2 value (tuning the Table I operating points)", _operating_points),
    "perception-speed": ("perception_speed", "scan integration cost, Intel-lab occupancy, the mapper under a 200 Hz burst", _perception_speed),
    "plan-flood-latency": ("plan_flood_latency", "plan-service latency, quiet and under a 200 Hz instruction flood", _plan_flood_latency),
    "revisit-front": ("revisit_front", "exact most cells covered with k <= 2 revisited cells, per Table I map", _revisit_front),
    "unmapped-missions": ("unmapped_missions", "seeded simulated missions with obstacles the map lacks", _unmapped_missions),
    "walk-quality": ("walk_quality", "grounded's covering walks against the proved minimum of a table1 run", _walk_quality),
}


def register(sub: argparse._SubParsersAction) -> None:
    """One sub-command of ``skypilot bench`` per study."""
    for verb, (module, help_text, add_arguments) in STUDIES.items():
        p = sub.add_parser(verb, help=help_text, description=help_text)
        add_arguments(p)
        p.set_defaults(func=_runner(verb, module, p))


def _runner(verb: str, module: str, parser: argparse.ArgumentParser) -> Callable[[argparse.Namespace], int]:
    def run(args: argparse.Namespace) -> int:
        args.provenance = provenance(f"skypilot bench {verb}", parser, args)
        study = importlib.import_module(f"skypilot.bench.studies.{module}")
        return int(study.run_cli(args))

    return run


def command_line(prefix: str, parser: argparse.ArgumentParser, args: argparse.Namespace) -> str:
    """``prefix`` and every option of ``args`` that differs from its default: the command that
    gives the same run (internal options, whose help is suppressed, are left out)."""
    words = shlex.split(prefix)
    for action in parser._actions:  # argparse keeps no public list of a parser's actions
        if not action.option_strings or action.help == argparse.SUPPRESS or action.dest == "help":
            continue
        value = getattr(args, action.dest, action.default)
        if value == action.default or value is None:
            continue
        flag = action.option_strings[-1]
        if action.nargs == 0:  # store_true / store_false
            words.append(flag)
        elif isinstance(value, (list, tuple)):
            joined = [str(v) for v in value]
            words += [flag, ",".join(joined)] if action.nargs is None else [flag, *joined]
        else:
            words += [flag, str(value)]
    return shlex.join(words)


def provenance(prefix: str, parser: argparse.ArgumentParser, args: argparse.Namespace) -> dict[str, Any]:
    """What a result file says about the run that wrote it."""
    return {"command": command_line(prefix, parser, args),
            "date_utc": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "commit": _commit(),
            "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "load_avg": list(os.getloadavg())}}


def _commit() -> str | None:
    """HEAD of the checkout the command runs in (``+dirty`` with uncommitted changes), or None."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=10)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    if head.returncode != 0:
        return None
    return head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
