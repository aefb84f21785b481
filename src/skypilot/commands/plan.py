"""``skypilot plan --map FILE --start X,Y [--instruction TEXT] [--planner NAME] [--json]``.

Plans through a ``PlanningSession``, as the planner node does (the same default planner,
``mission``, the same instruction reading, walled-in cells planned as obstacles, the same
validation), and prints the plan (``cells`` as ``[[x, y], ...]``, start excluded, and ENU
``waypoints`` from the start), its metrics and E. Exit 0 with a plan; the error family's codes
otherwise (2 refused input: bad map, start on an obstacle, a flag the planner does not take;
3 infeasible).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from skypilot.coverage import CoverageState, evaluate_trajectory
from skypilot.errors import InfeasibleError, RefusedInputError, SkypilotError, UnavailableError
from skypilot.grid import Cell, GridMap, load_map
from skypilot.planners import DEFAULT_PLANNER, PLANNER_NAMES, planner_parameters
from skypilot.session import PlanCode, PlanningSession, PlanResult
from skypilot.validation import SizeLimits, check_int, check_weights


def _cell(text: str, what: str, grid: GridMap | None = None) -> Cell:
    try:
        x, y = (int(v) for v in text.strip().strip("()[]").split(","))
    except ValueError:
        raise RefusedInputError(f"{what}: expected X,Y (cells, x east, y north from the south edge), got {text[:40]!r}") from None
    if grid is not None and not grid.in_bounds((x, y)):
        raise RefusedInputError(f"{what}: cell ({x}, {y}) is outside the {grid.width} x {grid.height} map")
    return (x, y)


def _cells(text: str, what: str, grid: GridMap | None = None) -> list[Cell]:
    return [_cell(p, what, grid) for p in text.replace(" ", "").split(";") if p]


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("plan", help="plan a coverage path on a map")
    p.add_argument("--map", required=True, help="map_server YAML (+PGM) or JSON map")
    p.add_argument("--start", required=True, help="start cell X,Y")
    p.add_argument("--planner", default=DEFAULT_PLANNER, choices=PLANNER_NAMES)
    p.add_argument("--instruction", default=None, help="operator instruction (no-fly parts are enforced)")
    p.add_argument("--no-fly", default="", metavar="CELLS", help="hard no-fly cells 'x,y;x,y'")
    p.add_argument("--visited", default="", metavar="CELLS", help="cells already covered 'x,y;x,y'")
    p.add_argument("--horizon", type=int, default=None, help="return only the first N cells")
    p.add_argument("--c1", type=float, default=None, help="mission, grounded, mcts: weight of CR in Q = c1 CR - c2 DR")
    p.add_argument("--c2", type=float, default=None, help="mission, grounded, mcts: weight of DR (0 = cover everything)")
    p.add_argument("--dr-budget", default=None, metavar="FRACTION",
                   help="grounded, mission: cap the mission's DR (0.015, or 1.5%%); the plan covers the most it can within it")
    p.add_argument("--model", default=None, metavar="DIR", help="llm: the model directory (e.g. models/skypilot-tiny)")
    p.add_argument("--samples", type=int, default=None, metavar="N",
                   help="llm (egocentric models): best of N walks in one batch (the node's llm_samples; default 1)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--tree-dump", default=None, metavar="DIR", help="mcts: write the search tree (tree.json, tree.txt) here")
    p.set_defaults(func=_plan)


def dr_budget_arg(text: str, flag: str = "--dr-budget") -> float:
    """A DR budget from the command line: a fraction (0.015) or a percentage (1.5%)."""
    raw = text.strip()
    pct = raw.endswith("%")
    try:
        value = float(raw[:-1] if pct else raw)
    except ValueError:
        raise RefusedInputError(f"{flag}: expected a fraction like 0.015 or a percentage like 1.5%, got {text[:40]!r}") from None
    value = value / 100 if pct else value
    if not 0.0 <= value <= 1.0:  # NaN fails this too
        raise RefusedInputError(f"{flag}: a DR budget is between 0 and 1 (0 % and 100 %), got {text[:40]!r}")
    return value


def _params(args: argparse.Namespace) -> dict[str, Any]:
    """The planner parameters the flags set; the planner refuses one it does not take
    (``skypilot.planners.make_planner``, the one place parameters become a planner)."""
    params: dict[str, Any] = {k: v for k, v in (("c1", args.c1), ("c2", args.c2)) if v is not None}
    if args.dr_budget is not None:
        params["dr_budget"] = dr_budget_arg(args.dr_budget)
    if args.tree_dump:
        params["tree_dump"] = args.tree_dump
    if args.model is not None:
        params["model"] = args.model
    if args.samples is not None:
        params["samples"] = check_int("--samples", args.samples, 1, 64)
    if args.planner == "llm" and not args.model:
        raise RefusedInputError("--planner llm needs --model DIR (a model directory, e.g. from `make model`)")
    _check_applies(args.planner, params)
    return check_weights(params, prefix="--")  # the flag named: "--c1 must be a finite number ..."


def _check_applies(planner: str, params: dict[str, Any]) -> None:
    """Refuse, naming the flag and the planners that take it, a flag ``planner`` does not take
    (make_planner would refuse it too, but by its parameter name, not the flag the user typed)."""
    for key in params:
        if key not in planner_parameters(planner):
            takers = [n for n in PLANNER_NAMES if key in planner_parameters(n)]
            names = " and ".join([", ".join(takers[:-1]), takers[-1]] if len(takers) > 1 else takers)
            raise RefusedInputError(f"--{key.replace('_', '-')} applies to the {names} planner{'s' if len(takers) > 1 else ''} only: "
                                    f"planner {planner} takes no parameter {key}")


def _session(args: argparse.Namespace) -> PlanningSession:
    """A session with the map, coverage, pose and instruction of the flags, ready to plan."""
    limits = SizeLimits.load()
    params = _params(args)
    grid = load_map(args.map, limits)
    if args.horizon is not None:
        check_int("--horizon", args.horizon, 0, None)
    start = _cell(args.start, "--start")
    no_fly = frozenset(_cells(args.no_fly, "--no-fly", grid))
    session = PlanningSession(args.planner, planner_params=params, hard_no_fly=no_fly, limits=limits)
    session.set_map(grid)
    coverage = CoverageState.empty(grid)
    for c in _cells(args.visited, "--visited"):
        if not grid.is_free(c):
            raise RefusedInputError(f"--visited: cell {c} is not a free cell of the map")
        coverage.visit(c)
    session.set_visits(coverage.visits)
    session.set_pose(start)
    if args.instruction:
        session.set_instruction(args.instruction)
    return session


_FAILURES: dict[PlanCode, type[SkypilotError]] = {PlanCode.INVALID_REQUEST: RefusedInputError,
                                                  PlanCode.UNAVAILABLE: UnavailableError}


def _plan(args: argparse.Namespace) -> int:
    session = _session(args)
    result = session.plan(args.horizon or None)
    if not result.success:  # the session's reason, as the error of its kind (exit code by kind)
        raise _FAILURES.get(result.code, InfeasibleError)(result.message)
    if args.json:
        print(json.dumps(_doc(session, result, bool(args.visited))))
    else:
        _print(session, result, bool(args.visited))
    return 0


def _metrics(session: PlanningSession, result: PlanResult, visited: bool) -> Any:
    grid, start = result.grid, result.start
    assert grid is not None and start is not None, "a successful result has its grid and start"
    return evaluate_trajectory(grid, [start, *result.cells], session.coverage if visited else None)


def _doc(session: PlanningSession, result: PlanResult, visited: bool) -> dict[str, Any]:
    grid = session.grid
    assert grid is not None and result.plan is not None, "a successful result has a plan"
    doc = result.plan.as_dict()
    doc["metrics"] = _metrics(session, result, visited).as_dict()
    doc["valid"], doc["problems"] = True, []  # the session validated it (else no result)
    doc["waypoints"] = [list(p) for p in result.waypoints]
    doc["compliance"] = result.compliance
    doc["unreachable_cells"] = result.unreachable
    if session.spec is not None:
        doc["mission_spec"] = json.loads(result.spec_json)
    doc["map"] = {"width": grid.width, "height": grid.height, "resolution": grid.resolution, "free_cells": grid.free_count}
    return doc


def _print(session: PlanningSession, result: PlanResult, visited: bool) -> None:
    plan, grid, start = result.plan, result.grid, result.start
    assert plan is not None and grid is not None and start is not None, "a successful result has a plan"
    metrics = _metrics(session, result, visited)
    print(f"{plan.planner}: {len(plan.cells)} cells from {start} in {1e3 * plan.latency_s:.1f} ms")
    print(plan.explanation)
    if session.spec is not None:
        print(f"understood: {json.loads(result.spec_json)['said']}")
    print(f"CR {metrics.coverage_rate:.1%}  DR {metrics.duplicate_rate:.1%}  moves/free cell "
          f"{metrics.length_per_free_cell:.3f}  valid: yes" + (f"  E {result.compliance:.3f}" if session.spec else ""))
    if result.unreachable:
        print(f"{result.unreachable} free cell(s) walled off from the start: not planned")
    marks = dict.fromkeys(plan.cells, "o")
    marks[start] = "S"
    print(grid.to_text(marks))
    print("cells: " + " ".join(f"{x},{y}" for x, y in plan.cells))
