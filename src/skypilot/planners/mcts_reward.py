"""The physics-grounded reward of one MCTS node (paper Sec. III-B, Eq. 2), shared by the search,
the proposer backend and the collector so all three score a trajectory the same way:

    Q(s) = c1 CR(s) - c2 DR(s) + c3 E(s, I)   if s breaks no hard constraint, else 0

CR and DR are mission-wide (cells covered before this plan count, ``evaluate_trajectory`` with
the coverage so far). E is ``skypilot.compliance`` over the flown points: focus cells are swept
densely the first time the walk enters them (as the ``mission`` planner and the executor fly a
cell plan, so a move plan can reach E_focus = 1). Mid-mission (cells already visited), the
visited cells are put before the start as a prefix (row-major, swept), so tasks done earlier
count as done; that prefix is the same for every node of one search, so it shifts E equally.
Without an instruction E = 1 (nothing is asked beyond coverage).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from skypilot.compliance import compliance
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.grid import Cell, GridMap
from skypilot.mission import MissionSpec
from skypilot.planners.mission import sweep_waypoints


@dataclass(frozen=True)
class RewardWeights:
    c1: float = 1.0  # coverage rate
    c2: float = 2.0  # duplicate rate
    c3: float = 1.0  # instruction compliance E

    def combine(self, cr: float, dr: float, e: float) -> float:
        return self.c1 * cr - self.c2 * dr + self.c3 * e


@dataclass(frozen=True)
class PlanScore:
    valid: bool
    problems: tuple[str, ...]  # the validator's messages (the paper's feedback f)
    cr: float
    dr: float
    e: float
    length: int  # moves
    revisited: int  # distinct cells visited more than once (mission-wide)
    reward: float  # Q(s): 0 when not valid


def hard_no_fly(spec: MissionSpec | None, no_fly: frozenset[Cell] = frozenset()) -> frozenset[Cell]:
    """Cells no plan may enter: configured no-fly plus the instruction's avoid regions."""
    return frozenset(no_fly) | (spec.avoid_cells() if spec is not None else frozenset())


def plan_compliance(grid: GridMap, coverage: CoverageState | None, start: Cell, cells: Sequence[Cell],
                    spec: MissionSpec | None) -> float:
    """E(s, I) of flying ``cells`` from ``start`` (see the module docstring for the prefix)."""
    if spec is None:
        return 1.0

    start = (int(start[0]), int(start[1]))
    done: list[Cell] = []
    if coverage is not None:
        ys, xs = (coverage.visits > 0).nonzero()
        done = [(int(x), int(y)) for y, x in sorted(zip(ys.tolist(), xs.tolist())) if (int(x), int(y)) != start]
    seq = [*done, start, *((int(c[0]), int(c[1])) for c in cells)]
    pts, _ = sweep_waypoints(seq[0], seq[1:], spec, set())
    return float(compliance(spec, pts, grid).overall)


def score_plan(grid: GridMap, coverage: CoverageState | None, start: Cell, cells: Sequence[Cell],
               spec: MissionSpec | None, weights: RewardWeights, no_fly: frozenset[Cell] = frozenset(),
               e: float | None = None) -> PlanScore:
    """Validate and score one candidate trajectory. ``e`` overrides the computed E (the MCTS
    may take it from the A4 answer)."""
    start = (int(start[0]), int(start[1]))
    if coverage is not None and not coverage.visited(start):
        coverage = coverage.copy()
        coverage.visit(start)  # the drone stands there: covered
    problems = tuple(validate_plan(grid, start, cells, hard_no_fly(spec, no_fly)))
    m = evaluate_trajectory(grid, [start, *cells], coverage)
    if problems:
        return PlanScore(False, problems, m.coverage_rate, m.duplicate_rate, 0.0, m.path_length, m.revisited_count, 0.0)
    if e is None:
        e = plan_compliance(grid, coverage, start, cells, spec)
    reward = weights.combine(m.coverage_rate, m.duplicate_rate, e)
    return PlanScore(True, (), m.coverage_rate, m.duplicate_rate, float(e), m.path_length, m.revisited_count, reward)


__all__ = ["PlanScore", "RewardWeights", "hard_no_fly", "plan_compliance", "score_plan"]
