"""``skypilot plan --map FILE --start X,Y [--instruction TEXT] [--planner NAME] [--json]``.

Prints the plan (``cells`` as ``[[x, y], ...]``, start excluded) and its metrics. Exit 0 with a
plan, 2 for user errors (bad map, start on an obstacle, unknown planner ...).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap, load_map
from skypilot.planners import DEFAULT_PLANNER, PLANNER_NAMES, large_grid, make_planner
from skypilot.session import parse_mission
from skypilot.validation import SizeLimits, check_int, check_plannable, check_weights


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
    p.add_argument("--c1", type=float, default=None, help="grounded: weight of CR in Q = c1 CR - c2 DR")
    p.add_argument("--c2", type=float, default=None, help="grounded: weight of DR (0 = cover everything)")
    p.add_argument("--dr-budget", default=None, metavar="FRACTION",
                   help="grounded, mission: cap the mission's DR (0.015, or 1.5%%); the plan covers the most it can within it")
    p.add_argument("--model", default=None, metavar="DIR", help="llm: the model directory (e.g. models/skypilot-tiny)")
    p.add_argument("--samples", type=int, default=None, metavar="N",
                   help="llm (egocentric models): best of N walks in one batch (the node's llm_samples; default 1)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--tree-dump", default=None, metavar="DIR", help="mcts: write the search tree (tree.json, tree.txt) here")
    p.set_defaults(func=_plan)


def _spec(text: str | None, grid: GridMap, no_fly: frozenset[Cell]) -> Any:
    """The instruction as the planner node would adopt it: parsed, the configured no-fly on
    top, checked against the map (an end region on an obstacle is refused)."""
    if not text:
        return None
    return parse_mission(text, grid, no_fly)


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


def _plan(args: argparse.Namespace) -> int:
    limits = SizeLimits.load()
    params: dict[str, Any] = {}
    if args.dr_budget is not None:
        if args.planner not in ("grounded", "mission"):
            raise RefusedInputError("--dr-budget applies to the grounded and mission planners only")
        params["dr_budget"] = dr_budget_arg(args.dr_budget)
    if args.planner == "grounded":
        if args.c1 is not None:
            params["c1"] = args.c1
        if args.c2 is not None:
            params["c2"] = args.c2
    elif args.planner == "mcts" and (args.c1 is not None or args.c2 is not None):
        params.update({k: v for k, v in (("c1", args.c1), ("c2", args.c2)) if v is not None})
    elif args.c1 is not None or args.c2 is not None:
        raise RefusedInputError("--c1/--c2 apply to the grounded and mcts planners only")
    params = check_weights(params, prefix="--")  # finite, in range: NaN made an empty plan "valid"
    if args.tree_dump:
        if args.planner != "mcts":
            raise RefusedInputError("--tree-dump applies to the mcts planner only")
        params["tree_dump"] = args.tree_dump
    if args.planner == "llm":
        if not args.model:
            raise RefusedInputError("--planner llm needs --model DIR (a model directory, e.g. from `make model`)")
        params["model"] = args.model
        if args.samples is not None:
            params["samples"] = check_int("--samples", args.samples, 1, 64)
    elif args.model is not None:
        raise RefusedInputError("--model applies to the llm planner only")
    elif args.samples is not None:
        raise RefusedInputError("--samples applies to the llm planner only")
    grid = load_map(args.map, limits)
    if args.horizon is not None:
        check_int("--horizon", args.horizon, 0, None)
    start = _cell(args.start, "--start")
    no_fly = set(_cells(args.no_fly, "--no-fly", grid))
    spec = _spec(args.instruction, grid, frozenset(no_fly))
    planner = make_planner(args.planner, **params)
    # Large fields: the grid kernel's memory is linear; everything else orders cells on the n^2 closure.
    check_plannable(grid.free_count, limits, grid_kernel=args.planner in ("grounded", "mission")
                    and large_grid.applies(planner, grid, spec) and large_grid.grid_tour.available())
    if spec is not None:
        no_fly |= set(spec.avoid_cells())
    coverage = CoverageState.empty(grid)
    for c in _cells(args.visited, "--visited"):
        if not grid.is_free(c):
            raise RefusedInputError(f"--visited: cell {c} is not a free cell of the map")
        coverage.visit(c)
    plan = planner.plan(grid, coverage, start, spec=spec, horizon=args.horizon, no_fly=frozenset(no_fly))
    problems = validate_plan(grid, start, plan.cells, no_fly)
    metrics = evaluate_trajectory(grid, [start, *plan.cells], coverage if args.visited else None)
    if args.json:
        doc = plan.as_dict()
        doc["metrics"] = metrics.as_dict()
        doc["valid"] = not problems
        doc["problems"] = problems
        doc["map"] = {"width": grid.width, "height": grid.height, "resolution": grid.resolution, "free_cells": grid.free_count}
        print(json.dumps(doc))
    else:
        print(f"{plan.planner}: {len(plan.cells)} cells from {start} in {1e3 * plan.latency_s:.1f} ms")
        print(plan.explanation)
        print(f"CR {metrics.coverage_rate:.1%}  DR {metrics.duplicate_rate:.1%}  moves/free cell {metrics.length_per_free_cell:.3f}  valid: {'yes' if not problems else '; '.join(problems)}")
        marks = dict.fromkeys(plan.cells, "o")
        marks[start] = "S"
        print(grid.to_text(marks))
        print("cells: " + " ".join(f"{x},{y}" for x, y in plan.cells))
    return 0 if not problems else 1
