"""Planners behind one protocol, and the receding-horizon loop that flies them.

``make_planner(name, **params)`` builds one of ``PLANNER_NAMES``:

* ``mission`` (default): obeys a MissionSpec (order, focus sweeps, rapid transits, skip, avoid)
  on top of grounded's search; with no spec it returns exactly grounded's plan
* ``grounded``: near-optimal covering walk, CR/DR trade-off via c1, c2
* ``lawnmower``: boustrophedon rows with BFS transitions
* ``greedy``: nearest unvisited cell, again and again
* ``reference``: exact minimum covering walk by integer programming (slow; the lower bound)
* ``mcts``: stage 1's Monte Carlo tree search over LLM actions (proposer backend by default)
* ``llm``: a causal LM from a model directory (``model=DIR``), map-constrained decoding,
  validator, repair; never an invalid plan (skypilot.planners.llm)

Every planner expands its cell order through BFS paths on free, non-no-fly cells, so every
returned plan passes ``skypilot.coverage.validate_plan``. ``make_planner`` is the one place
parameters become a planner: a parameter the planner does not take is refused, never dropped.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap, check_start
from skypilot.planners.base import Plan, Planner
from skypilot.planners.baselines import GreedyPlanner, LawnmowerPlanner
from skypilot.planners.grounded import GroundedPlanner
from skypilot.planners.mission import MissionPlanner
from skypilot.planners.reference import ReferencePlanner

PLANNER_NAMES: tuple[str, ...] = ("grounded", "lawnmower", "greedy", "reference", "mission", "mcts", "llm")
DEFAULT_PLANNER = "mission"  # the one that obeys instructions (grounded's plan without one)

_FACTORIES: dict[str, Callable[..., Planner]] = {
    "grounded": GroundedPlanner,
    "lawnmower": LawnmowerPlanner,
    "greedy": GreedyPlanner,
    "reference": ReferencePlanner,
    "mission": MissionPlanner,
    "mcts": lambda **kw: _mcts_planner(**kw),  # stage 1's search; imported on use (pulls the LLM prompts)
    "llm": lambda **kw: _llm_planner(**kw),  # stage 2's model; imported on use (torch only when planning)
}


def _mcts_class() -> type:
    from skypilot.planners.mcts import MCTSPlanner  # noqa: PLC0415 - pulls the LLM prompts

    return MCTSPlanner


def _llm_class() -> type:
    from skypilot.planners.llm import LLMPlanner  # noqa: PLC0415 - torch only when planning

    return LLMPlanner


def _mcts_planner(**params: Any) -> Planner:
    return _mcts_class()(**params)


def _llm_planner(**params: Any) -> Planner:
    return _llm_class()(**params)


_CLASSES: dict[str, Callable[[], type]] = {"mcts": _mcts_class, "llm": _llm_class}


def _key(name: str) -> str:
    key = name.strip().lower()
    if key not in _FACTORIES:
        raise RefusedInputError(f"unknown planner {name!r}; choose one of {', '.join(PLANNER_NAMES)}")
    return key


def planner_parameters(name: str) -> frozenset[str]:
    """The parameters planner ``name`` takes (its constructor's keywords)."""
    key = _key(name)
    cls = _CLASSES[key]() if key in _CLASSES else _FACTORIES[key]
    return frozenset(p for p in inspect.signature(cls).parameters if p != "name")


def make_planner(name: str = DEFAULT_PLANNER, **params: Any) -> Planner:
    """A planner by name; ``params`` are its dataclass fields (e.g. c1=1, c2=4 for grounded). A
    parameter the planner does not take is refused (RefusedInputError naming it), never dropped."""
    key = _key(name)
    unknown = sorted(set(params) - planner_parameters(key))
    if unknown:
        takes = ", ".join(sorted(planner_parameters(key) & _COMMON)) or "none"
        raise RefusedInputError(f"planner {key} takes no parameter {', '.join(unknown)} (of the settable ones it takes: {takes})")
    try:
        return _FACTORIES[key](**params)
    except TypeError as exc:
        raise RefusedInputError(f"bad parameter for planner {key!r}: {exc}") from None


# What the node and the CLI may set (the planners' other fields are tuning, set in code).
_COMMON = frozenset({"c1", "c2", "c3", "dr_budget", "search_nodes", "search_threads", "time_budget_s",
                     "model", "samples", "tree_dump"})


def run_receding_horizon(
    planner: Planner,
    grid: GridMap,
    start: Cell,
    coverage: CoverageState | None = None,
    spec: Any = None,
    horizon: int | None = 1,
    max_steps: int | None = None,
    no_fly: frozenset[Cell] = frozenset(),
    on_plan: Callable[[Plan], None] | None = None,
) -> list[Cell]:
    """The paper's loop: plan P_t, fly its first cell g_t, mark it covered, replan. Stops when
    a plan is empty (covered, or the score says stop) or after ``max_steps`` moves. Returns the
    flown trajectory INCLUDING the start (what ``evaluate_trajectory`` takes)."""
    pos = check_start(grid, start)
    coverage = CoverageState.empty(grid) if coverage is None else coverage.copy()
    if not coverage.visited(pos):
        coverage.visit(pos)
    limit = max_steps if max_steps is not None else 4 * grid.width * grid.height
    trajectory = [pos]
    for _ in range(limit):
        plan = planner.plan(grid, coverage, pos, spec=spec, horizon=horizon, no_fly=no_fly)
        if on_plan is not None:
            on_plan(plan)
        if not plan.cells:
            break
        pos = plan.cells[0]
        coverage.visit(pos)
        trajectory.append(pos)
    return trajectory


__all__ = [
    "DEFAULT_PLANNER",
    "PLANNER_NAMES",
    "GreedyPlanner",
    "GroundedPlanner",
    "LawnmowerPlanner",
    "MissionPlanner",
    "Plan",
    "Planner",
    "ReferencePlanner",
    "make_planner",
    "planner_parameters",
    "run_receding_horizon",
]
