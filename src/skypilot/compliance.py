"""Instruction compliance E(s, I) in [0, 1], computed from the spec and a flown trajectory.

The paper has an LLM guess E(s, I); here it is a formula, so it can be tested and optimised
in the reward ``Q = c1 CR - c2 DR + c3 E``.

Inputs: a :class:`~skypilot.mission.MissionSpec` I and a trajectory s = (p_0 .. p_{n-1}) of
points in cell units: integer ``(x, y)`` are cell centres, floats are sub-cell samples. A point
lies in cell ``cell(p) = (floor(x + 1/2), floor(y + 1/2))``; at focus factor k it lies in
sub-cell ``sub_k(p) = (floor(k (x + 1/2)), floor(k (y + 1/2)))``. V = {cell(p_i)} is the set
of visited cells and F the free cells (all cells when no obstacle mask is given). For each
directive d, D = (cells d governs, see ``MissionSpec.effective_cells``) intersected with F:

* cover:  E_d = |V n D| / |D|
* focus:  E_d = |{sub_k(p_i)} n S_k(D)| / (k^2 |D|), S_k(D) the k x k sub-cells of D, so a
  cell-centre sweep scores 1/k^2 and a full sub-cell sweep scores 1
* rapid:  E_d = sum_j L*_j / sum_j L_j over the passes j through D (maximal runs of
  consecutive samples in D, repeated cells collapsed), L_j the cells of the pass and L*_j the
  fewest cells of a 4-connected path inside D between its entry and exit cells; 1 if the
  trajectory never enters D (transit there is allowed, not required)
* skip:   E_d = 1 - |V n D| / |D| (effort spent where it was not asked for)
* avoid:  E_d = 1 if V n cells(d) is empty, else 0 (hard: any entry is a violation)
* order:  over the pairs (a, b) of tasks where a must come first, E_order = fraction with
  t(a) < t(b). a comes first when step(a) < step(b) (explicit order), or when a is an
  unordered focus and b an unordered cover / rapid ("search carefully" means cover it first).
  t(d) is the index at which d was done: the first visit of its last visited cell (rapid: the
  last sample inside it); never visited = infinity. Pairs with a task that had nothing to do
  (no free cell, or a transit region never entered) are left out
* start / end / return home: 1 if p_0 lies in the start region / p_{n-1} in the end region
  / p_{n-1} in the cell of p_0 (or in the start region when one is given), else 0

With D empty (everything swallowed by obstacles) E_d = 1: nothing was asked that could be done.

    E(s, I) = 0                                   if an avoid directive is violated or s leaves the field
    E(s, I) = mean(E_d for non-avoid d, E_order, E_start, E_end, E_home)   over the terms present
    E(s, I) = 1                                   when there are no terms (nothing was asked)
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from skypilot.errors import RefusedInputError
from skypilot.mission import Directive, DirectiveKind, MissionSpec, obstacle_mask
from skypilot.regions import Cell

Point = tuple[float, float]


@dataclass(frozen=True)
class DirectiveScore:
    index: int  # position in spec.directives
    kind: DirectiveKind
    region: str
    score: float
    detail: str


@dataclass(frozen=True)
class ComplianceReport:
    overall: float
    directives: tuple[DirectiveScore, ...]
    order: float | None
    start: float | None
    end: float | None
    home: float | None
    violations: tuple[str, ...]  # feedback text, e.g. "path enters no-fly zone at (3, 4)"

    def by_kind(self) -> dict[str, float]:
        """Mean score per directive kind (for the bench's instruction-following table)."""
        acc: dict[str, list[float]] = {}
        for d in self.directives:
            acc.setdefault(d.kind.value, []).append(d.score)
        return {k: sum(v) / len(v) for k, v in acc.items()}


def cell_of(p: Point) -> Cell:
    return (math.floor(p[0] + 0.5), math.floor(p[1] + 0.5))


def subcell_of(p: Point, k: int) -> Cell:
    return (math.floor(k * (p[0] + 0.5)), math.floor(k * (p[1] + 0.5)))


def _points(trajectory: Iterable[Any]) -> list[Point]:
    pts: list[Point] = []
    for i, p in enumerate(trajectory):
        try:
            x, y = float(p[0]), float(p[1])
            if len(p) != 2:
                raise TypeError
        except (TypeError, ValueError, IndexError):
            raise RefusedInputError(f"trajectory point {i} is not an (x, y) pair: {p!r}") from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise RefusedInputError(f"trajectory point {i} is not finite: {p!r}")
        pts.append((x, y))
    return pts


def _shortest_inside(region: frozenset[Cell], a: Cell, b: Cell) -> int:
    """Cells on the shortest 4-connected path from a to b inside ``region`` (Manhattan + 1
    when b cannot be reached inside it, e.g. a trajectory that jumps)."""
    if a == b:
        return 1
    seen = {a: 1}
    q = deque([a])
    while q:
        c = q.popleft()
        for n in ((c[0] + 1, c[1]), (c[0] - 1, c[1]), (c[0], c[1] + 1), (c[0], c[1] - 1)):
            if n in region and n not in seen:
                seen[n] = seen[c] + 1
                if n == b:
                    return seen[n]
                q.append(n)
    return abs(a[0] - b[0]) + abs(a[1] - b[1]) + 1


@dataclass(frozen=True)
class _Flight:
    """The trajectory as compliance reads it: its points, their cells, and when each cell was first visited."""

    pts: list[Point]
    cells: list[Cell]
    visited: frozenset[Cell]
    first_visit: dict[Cell, int]

    @classmethod
    def of(cls, trajectory: Iterable[Any]) -> _Flight:
        pts = _points(trajectory)
        cells = [cell_of(p) for p in pts]
        first_visit: dict[Cell, int] = {}
        for i, c in enumerate(cells):
            first_visit.setdefault(c, i)
        return cls(pts, cells, frozenset(cells), first_visit)


def compliance(
    spec: MissionSpec,
    trajectory: Sequence[Any],
    obstacles: Any = None,
) -> ComplianceReport:
    """E(s, I) for ``spec`` and ``trajectory``; see the module docstring for the formula.

    ``obstacles``: optional bool mask indexed ``[y][x]`` (True = obstacle), e.g.
    ``GridMap.obstacles`` or the GridMap; only free cells count towards cover / focus / skip /
    rapid."""
    fl = _Flight.of(trajectory)
    cells = fl.cells
    w, h = spec.width, spec.height
    mask = obstacle_mask(obstacles, w, h)

    def free(c: Cell) -> bool:
        return mask is None or not bool(mask[c[1]][c[0]])

    violations: list[str] = []
    outside = [c for c in cells if not (0 <= c[0] < w and 0 <= c[1] < h)]
    if outside:
        violations.append(f"path leaves the field at ({outside[0][0]}, {outside[0][1]})")

    kinds = spec.effective_kinds()
    scores: list[DirectiveScore] = []
    done_at: dict[int, float | None] = {}
    for idx, d in enumerate(spec.directives):
        region = d.region.name
        if d.kind is DirectiveKind.AVOID:
            hit = [c for c in cells if c in d.cells]
            if hit:
                violations.append(f"path enters no-fly zone at ({hit[0][0]}, {hit[0][1]})")
            scores.append(DirectiveScore(idx, d.kind, region, 0.0 if hit else 1.0,
                                         f"entered {len(set(hit))} cell(s)" if hit else "never entered"))
            continue
        D = frozenset(c for c in d.cells if kinds[c] is d.kind and free(c))
        if not D:
            scores.append(DirectiveScore(idx, d.kind, region, 1.0, "no free cell to act on"))
            done_at[idx] = None
            continue
        s, detail = _task_score(d, D, fl)
        scores.append(DirectiveScore(idx, d.kind, region, s, detail))
        if d.kind is DirectiveKind.RAPID:
            inside = [i for i, c in enumerate(cells) if c in D]
            done_at[idx] = max(inside) if inside else None  # transit not needed: no order to keep
        elif d.kind in (DirectiveKind.COVER, DirectiveKind.FOCUS):
            done_at[idx] = max((fl.first_visit[c] for c in fl.visited & D), default=math.inf)

    order_score = _order_score(spec, done_at)
    start_score, end_score, home_score = _endpoint_scores(spec, cells)
    terms = [s.score for s in scores if s.kind is not DirectiveKind.AVOID]
    terms += [t for t in (order_score, start_score, end_score, home_score) if t is not None]
    if violations:
        overall = 0.0
    else:
        overall = sum(terms) / len(terms) if terms else 1.0
    return ComplianceReport(overall, tuple(scores), order_score, start_score, end_score, home_score,
                            tuple(violations))


def _task_score(d: Directive, D: frozenset[Cell], fl: _Flight) -> tuple[float, str]:
    """E_d and its detail for a cover / focus / skip / rapid directive over its free cells D (not empty)."""
    seen = fl.visited & D
    if d.kind is DirectiveKind.COVER:
        return len(seen) / len(D), f"covered {len(seen)}/{len(D)} cells"
    if d.kind is DirectiveKind.FOCUS:
        k = d.focus_factor
        subs = {subcell_of(p, k) for p in fl.pts}
        n_hit = sum(1 for (sx, sy) in subs if (sx // k, sy // k) in D)
        return n_hit / (k * k * len(D)), f"swept {n_hit}/{k * k * len(D)} sub-cells at factor {k}"
    if d.kind is DirectiveKind.SKIP:
        return 1.0 - len(seen) / len(D), f"visited {len(seen)}/{len(D)} cells it need not cover"
    return _rapid_score(fl.cells, D)


def rapid_passes(cells: list[Cell], D: frozenset[Cell]) -> tuple[int, int]:
    """(fewest cells, cells flown) over the passes of one walk through ``D``."""
    ideal = actual = 0
    run: list[Cell] = []
    for c in [*cells, None]:  # None: the sentinel that ends the last run
        if c is not None and c in D:
            if not run or run[-1] != c:
                run.append(c)
            continue
        if run:
            ideal += _shortest_inside(D, run[0], run[-1])
            actual += len(run)
            run = []
    return ideal, actual


def _rapid_score(cells: list[Cell], D: frozenset[Cell]) -> tuple[float, str]:
    """Rapid: the shortest passes through D over the passes flown (1 when never entered)."""
    ideal, actual = rapid_passes(cells, D)
    s = 1.0 if actual == 0 else min(1.0, ideal / actual)
    return s, "not entered" if actual == 0 else f"{actual} cells flown where {ideal} would do"


def _order_score(spec: MissionSpec, done_at: dict[int, float | None]) -> float | None:
    """E_order: the share of the order pairs done in order (None when no pair applies)."""
    # pairs with a task that had nothing to do (empty, or a transit never flown) hold vacuously
    pairs = [(a, b) for a, b in order_pairs(spec) if done_at.get(a) is not None and done_at.get(b) is not None]
    if not pairs:
        return None
    # pairs holds only indices whose done_at is not None (filtered just above)
    good = sum(1 for a, b in pairs if done_at[a] < done_at[b])  # type: ignore[operator, misc]
    return good / len(pairs)


def _endpoint_scores(spec: MissionSpec, cells: list[Cell]) -> tuple[float | None, float | None, float | None]:
    """(E_start, E_end, E_home), None for those the instruction does not ask for."""
    start_score = end_score = home_score = None
    if spec.start is not None:
        start_score = 1.0 if cells and cells[0] in spec.start.cells else 0.0
    if spec.end is not None:
        end_score = 1.0 if cells and cells[-1] in spec.end.cells else 0.0
    if spec.return_home:
        home = spec.start.cells if spec.start is not None else ({cells[0]} if cells else set())
        home_score = 1.0 if cells and cells[-1] in home else 0.0
    return start_score, end_score, home_score


def order_pairs(spec: MissionSpec) -> list[tuple[int, int]]:
    """Index pairs (a, b) of ``spec.directives`` where task a must be done before task b."""
    tasks = [(i, d) for i, d in enumerate(spec.directives) if d.is_task]
    pairs = [(a, b) for a, da in tasks for b, db in tasks
             if da.order is not None and db.order is not None and da.order < db.order]
    pairs += [(a, b) for a, da in tasks for b, db in tasks
              if da.order is None and db.order is None and da.kind is DirectiveKind.FOCUS
              and db.kind is not DirectiveKind.FOCUS]
    return pairs


def compliance_score(spec: MissionSpec, trajectory: Sequence[Any], obstacles: Any = None) -> float:
    """Just E(s, I), for the reward ``c1 CR - c2 DR + c3 E``."""
    return compliance(spec, trajectory, obstacles).overall


def subcell_sweep(cell: Cell, k: int) -> list[Point]:
    """The k x k sub-cell centres of ``cell`` in a boustrophedon order (what a focus sweep
    of one cell looks like; handy for planners and tests)."""
    x, y = cell
    out: list[Point] = []
    for j in range(k):
        row = [(x - 0.5 + (i + 0.5) / k, y - 0.5 + (j + 0.5) / k) for i in range(k)]
        out.extend(row if j % 2 == 0 else row[::-1])
    return out


__all__ = ["ComplianceReport", "DirectiveScore", "cell_of", "compliance", "compliance_score",
           "order_pairs", "subcell_of", "subcell_sweep"]
