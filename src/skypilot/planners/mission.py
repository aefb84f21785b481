"""The spec-aware planner: a covering walk that obeys a :class:`~skypilot.mission.MissionSpec`.

``MissionPlanner`` (factory name ``mission``) implements the Planner protocol; with
``spec=None`` it is exactly ``grounded``. ``avoid`` cells are removed from the flyable space,
so no move enters them. The walk is a sequence of stages (``spec.tasks_in_order``, then the
rest as cover), each an open tour searched with grounded's ILS on a weighted shortest-path
metric whose step costs price revisits, skip and rapid cells and leaving a focus region; focus
cells are swept densely on first entry; ``end`` / ``return_home`` add a final leg.

Output: ``Plan.cells`` is the 4-connected walk (start excluded; passes ``validate_plan``),
``extras["waypoints"]`` the flown points from the start in cell units (sub-cell centres in
focus cells), ``extras["waypoint_index"]`` and ``extras["walk"]`` map cells to points and keep
the whole walk; ``Plan.score`` is ``c1 CR - c2 DR + c3 E``. A replan after one step reuses the
rest of the walk. Search effort is a count (``skypilot.planners.effort``), so the same inputs
give the same plan at any load. The cost model and stage rules in full: docs/planners.md
("The mission planner").
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from skypilot.compliance import compliance, order_pairs, subcell_sweep
from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.mission import DirectiveKind, MissionSpec
from skypilot.planners import grid_tour
from skypilot.planners.base import Plan
from skypilot.planners.closure import Closure
from skypilot.planners.effort import DEFAULT_KICKS, anytime, report_cap
from skypilot.planners.grounded import GroundedPlanner, budget_stop, check_dr_budget, search_order
from skypilot.planners.problem import Problem, best_stop, build_problem, plan_metrics, prefix_metrics
from skypilot.planners.tour import with_dummy

Point = tuple[float, float]

# per-node kind codes (numpy-friendly)
_COVER, _FOCUS, _RAPID, _SKIP = 0, 1, 2, 3
_CODE = {DirectiveKind.COVER: _COVER, DirectiveKind.FOCUS: _FOCUS, DirectiveKind.RAPID: _RAPID,
         DirectiveKind.SKIP: _SKIP}


@dataclass(frozen=True)
class Stage:
    """One leg of the mission: sweep ``cells`` (those still unvisited when the stage begins)."""

    label: str
    kind: DirectiveKind
    cells: frozenset[Cell]
    after_others: bool = False  # rapid: some task must be done before it (E's order term)


def mission_stages(spec: MissionSpec, flyable: frozenset[Cell]) -> list[Stage]:
    """Stages in flying order: the spec's tasks (a rapid one sweeps nothing; it is a pass),
    then "the rest" when unnamed cells default to cover."""
    stages: list[Stage] = []
    named: set[Cell] = set()
    later = {b for _, b in order_pairs(spec)}
    for d, cells in spec.tasks_in_order(flyable):
        named |= cells
        stages.append(Stage(d.describe(), d.kind, cells, spec.directives.index(d) in later))
    if spec.default_kind is DirectiveKind.COVER:
        rest = frozenset(c for c in flyable if c not in named and spec.kind_at(c) is DirectiveKind.COVER)
        if rest:
            stages.append(Stage("cover the rest (default)", DirectiveKind.COVER, rest))
    return stages


def oriented_sweep(cell: Cell, k: int, before: Point | None, after: Point | None) -> list[Point]:
    """The k x k sub-cell centres of ``cell`` in the boustrophedon (rows or columns, either
    corner) that joins ``before`` and ``after`` with the shortest hops."""
    x, y = cell
    base = subcell_sweep((0, 0), k)  # around (0, 0), row-major from the south-west
    variants = []
    for swap in (False, True):
        for fx in (1, -1):
            for fy in (1, -1):
                pts = [((q if swap else p) * fx + x, (p if swap else q) * fy + y) for p, q in base]
                variants.append(pts)

    def cost(pts: list[Point]) -> float:
        c = 0.0
        if before is not None:
            c += math.dist(before, pts[0])
        if after is not None:
            c += math.dist(pts[-1], after)
        return c

    return min(variants, key=cost)


def sweep_waypoints(
    start: Cell, cells: list[Cell], spec: MissionSpec | None, done: set[Cell]
) -> tuple[list[Point], list[int]]:
    """The flown points of ``[start, *cells]``: cell centres, and a dense sub-cell sweep the
    first time the walk enters a focus cell not in ``done`` (already covered). Returns the
    points and, per cell of the sequence, the index of its first point."""
    seq = [start, *cells]
    pts: list[Point] = []
    index: list[int] = []
    swept = set(done)
    for i, c in enumerate(seq):
        index.append(len(pts))
        k = spec.focus_factor_at(c) if spec is not None else 1
        if k > 1 and c not in swept:
            before = pts[-1] if pts else None
            after = (float(seq[i + 1][0]), float(seq[i + 1][1])) if i + 1 < len(seq) else None
            pts.extend(oriented_sweep(c, k, before, after))
        else:
            pts.append((float(c[0]), float(c[1])))
        swept.add(c)
    return pts, index


@dataclass
class MissionPlanner:
    """Obeys the mission spec (avoid, order, focus sweeps, rapid transits, skip); the score is
    ``c1 CR - c2 DR + c3 E``. ``spec=None``: exactly ``grounded``."""

    name: str = "mission"
    c1: float = 1.0
    c2: float = 0.0
    c3: float = 1.0
    dr_budget: float | None = None  # mission DR limit (fraction): the best stop within it; None = off
    revisit_cost: int = 1
    skip_cost: int = 2
    future_cost: int = 1
    focus_leave_cost: int = 100
    rapid_cost: int = 0  # extra per rapid cell, visited or not (transit is what the region is for)
    out_of_turn_cost: int = 1  # extra per cell of a rapid region whose turn it is not
    restarts: int = 3
    kicks: int = 10_000  # anytime search: the time budget ends the search first
    time_budget_s: float | None = None  # set (search_nodes None): an anytime search of this many seconds a plan (plans depend on the load)
    # The fixed effort (the default): every stage's tour search runs ``restarts`` descents and
    # its share of ``default_kicks`` (``search_nodes`` set: ``effort_kicks``) kicks, the clock
    # only caps the whole plan at ``effort_cap_s``; spec=None passes it to grounded (its
    # kernel-node budget, None = grounded's default).
    search_nodes: int | None = None
    default_kicks: int = DEFAULT_KICKS  # ILS kicks of one plan, shared by its stages by their cells
    effort_kicks: int = 300  # search_nodes set: the same (the effort the committed bags were recorded with)
    effort_cap_s: float = 5.0  # fixed effort: wall-clock safety cap of one plan's search (reported when it cuts one)
    search_threads: int | None = None  # spec=None on a large field: grounded's cold searches at once; None = its default
    min_stage_budget_s: float = 0.001
    reuse_walk: bool = True  # receding horizon: keep the previous walk when the drone followed it
    seed: int = 0
    allow_unreachable: bool = False
    grounded_params: dict[str, Any] = field(default_factory=dict)  # spec=None: more GroundedPlanner fields
    _grounded: GroundedPlanner | None = field(default=None, init=False, repr=False)
    _memo: dict[str, Any] = field(default_factory=dict, init=False, repr=False)  # replans: last walk, home

    def __post_init__(self) -> None:
        self.dr_budget = check_dr_budget(self.dr_budget)
        if self.search_nodes is not None and (isinstance(self.search_nodes, bool) or not isinstance(self.search_nodes, int)
                                              or self.search_nodes < 1):
            raise RefusedInputError(f"search_nodes must be a positive integer, got {self.search_nodes!r}")
        for label in ("default_kicks", "effort_kicks"):
            v = getattr(self, label)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise RefusedInputError(f"{label} must be a non-negative integer, got {v!r}")
        if not (isinstance(self.effort_cap_s, (int, float)) and math.isfinite(self.effort_cap_s) and self.effort_cap_s > 0):
            raise RefusedInputError(f"effort_cap_s must be a positive number of seconds, got {self.effort_cap_s!r}")
        if self.search_threads is not None:
            self.search_threads = grid_tour.check_threads(self.search_threads, "search_threads")
        for label in ("revisit_cost", "skip_cost", "future_cost", "focus_leave_cost", "rapid_cost",
                      "out_of_turn_cost"):
            v = getattr(self, label)
            if not isinstance(v, int) or v < 0:
                raise RefusedInputError(f"{label} must be a non-negative integer, got {v!r}")

    # --- the protocol ---------------------------------------------------------------------------
    def plan(
        self,
        grid: GridMap,
        coverage: CoverageState | None,
        start: Cell,
        spec: Any = None,
        horizon: int | None = None,
        no_fly: frozenset[Cell] = frozenset(),
    ) -> Plan:
        if horizon is not None and horizon < 1:
            raise RefusedInputError(f"horizon must be at least 1 cell, got {horizon}")
        if spec is None:
            return self._plain(grid, coverage, start, horizon, no_fly)
        if not isinstance(spec, MissionSpec):
            raise TypeError(f"spec must be a MissionSpec or None, got {type(spec).__name__}")
        if (spec.width, spec.height) != (grid.width, grid.height):
            raise RefusedInputError(f"spec is for a {spec.width} x {spec.height} field but the map is {grid.width} x {grid.height}")
        t0 = time.perf_counter()
        prob = build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        self._remember_home(prob)
        walk, labels, reused = self._reused_walk(prob, spec)
        capped = False
        if walk is None:
            walk, labels = self._search(prob, spec, t0)
            capped = not anytime(self) and time.perf_counter() > t0 + self.effort_cap_s  # the cap, not the counts, may have ended it
        done = {c for c in grid.free_cells() if prob.coverage.visited(c)}
        if len(done) <= 1:
            done.discard(prob.start)  # the mission begins here: its start cell is not swept yet
        pts, index = sweep_waypoints(prob.start, walk, spec, done)
        # stop early only when duplicates are priced (c2 > 0) or capped (dr_budget) and it scores better
        k = self._best_stop(prob, spec, walk, pts, index, labels) if (self.c2 > 0 or self.dr_budget is not None) and walk else len(walk)
        walk, labels = walk[:k], labels[:k]
        pts = pts[: index[k + 1]] if k + 1 < len(index) else pts
        index = index[: k + 1]
        self._memo.update(walk=list(walk), labels=list(labels), grid=grid, spec=spec,
                          no_fly=prob.no_fly, visits=self._visits_after_first(prob, walk))
        m = plan_metrics(prob, walk)
        cells = walk if horizon is None else walk[:horizon]
        cut_pts = pts if horizon is None or horizon >= len(walk) else pts[: index[horizon + 1]]
        report = compliance(spec, pts, grid)
        score = self.c1 * m.coverage_rate - self.c2 * m.duplicate_rate + self.c3 * report.overall
        stages = list(dict.fromkeys(labels))
        why = (f"{len(walk)} moves over {len(stages)} stage(s) ({'; '.join(stages) or 'nothing to sweep'}), "
               f"CR {m.coverage_rate:.1%}, DR {m.duplicate_rate:.1%}, E {report.overall:.2f}")
        if reused:
            why = "kept the previous walk: " + why
        if prob.cut_off:
            why += f"; {len(prob.cut_off)} free cell(s) cut off by the no-fly zone"
        if report.violations:
            why += "; " + "; ".join(report.violations)
        plan = Plan(
            cells=list(cells),
            planner=self.name,
            latency_s=time.perf_counter() - t0,
            predicted_coverage_rate=m.coverage_rate,
            predicted_duplicate_rate=m.duplicate_rate,
            score=float(score),
            explanation=why,
            start=prob.start,
            extras={
                "walk_length": len(walk),
                "walk": list(walk),  # the whole planned walk, also when ``cells`` is cut to the horizon
                "waypoints": cut_pts,
                "waypoint_index": index if horizon is None else index[: horizon + 1],
                "stages": stages,
                "stage_of_cell": labels if horizon is None else labels[:horizon],
                "compliance": report.overall,
                "compliance_by_kind": report.by_kind(),
                "compliance_order": report.order,
                "c1": self.c1, "c2": self.c2, "c3": self.c3, "dr_budget": self.dr_budget,
                "effort": "anytime" if anytime(self) else "fixed", **({} if anytime(self) else {"search_capped": False}),
            },
        )
        return report_cap(plan, self.effort_cap_s) if capped else plan

    # --- spec=None: grounded, unchanged ---------------------------------------------------------
    def _plain(self, grid: GridMap, coverage: CoverageState | None, start: Cell, horizon: int | None, no_fly: frozenset[Cell]) -> Plan:
        if self._grounded is None:
            effort: dict[str, Any] = {"effort_cap_s": self.effort_cap_s}
            if self.search_nodes is not None:
                effort["search_nodes"] = self.search_nodes
            if self.search_threads is not None:
                effort["search_threads"] = self.search_threads
            self._grounded = GroundedPlanner(c1=self.c1, c2=self.c2, dr_budget=self.dr_budget, time_budget_s=self.time_budget_s, seed=self.seed,
                                             allow_unreachable=self.allow_unreachable, **{**effort, **self.grounded_params})
        plan = self._grounded.plan(grid, coverage, start, spec=None, horizon=horizon, no_fly=no_fly)
        pts = [(float(c[0]), float(c[1])) for c in [plan.start or start, *plan.cells]]
        plan.extras = {**plan.extras, "waypoints": pts, "waypoint_index": list(range(len(pts)))}
        plan.planner = self.name  # same walk and score as grounded; the name says who answered
        return plan

    # --- search ---------------------------------------------------------------------------------
    def _search(self, prob: Problem, spec: MissionSpec, t0: float) -> tuple[list[Cell], list[str]]:
        cl = prob.closure
        n = cl.size
        in_comp = np.zeros(n, dtype=bool)
        in_comp[cl.component(prob.s)] = True
        flyable = frozenset(cl.cells[i] for i in np.flatnonzero(in_comp))
        stages = mission_stages(spec, flyable)
        kind = np.array([_CODE.get(spec.kind_at(c), _COVER) for c in cl.cells], dtype=np.int64)
        visits = np.array([prob.coverage.visits[c[1], c[0]] for c in cl.cells], dtype=np.int64)
        visits[prob.s] = max(visits[prob.s], 1)
        visited = visits > 0  # a view kept in step with the counts below
        masks = []
        for st in stages:
            mask = np.zeros(n, dtype=bool)
            mask[[cl.index[c] for c in st.cells]] = True
            masks.append(mask & in_comp)
        sweep = [st.kind is not DirectiveKind.RAPID for st in stages]
        total = sum(int((mk & ~visited).sum()) for mk, sw in zip(masks, sweep) if sw)
        budget = self._budget(total)
        rows, cols = self._edges(cl)
        rng = np.random.default_rng(self.seed)
        touched = np.zeros(n, dtype=bool)  # what this plan has flown over, start included
        touched[prob.s] = True
        cur = prob.s
        walk: list[int] = []
        labels: list[str] = []
        for si, (st, mask) in enumerate(zip(stages, masks)):
            later_sweep = np.zeros(n, dtype=bool)
            for mk, sw in zip(masks[si + 1:], sweep[si + 1:]):
                if sw:
                    later_sweep |= mk
            # rapid regions not on turn now: E dates a rapid task by its LAST pass, so a pass
            # before its turn or after the tasks that follow it spoils the order
            other_rapid = np.zeros(n, dtype=bool)
            for sj, (mk, sw) in enumerate(zip(masks, sweep)):
                if not sw and sj != si:
                    other_rapid |= mk
            later_sweep &= ~visited
            goal = np.flatnonzero(later_sweep) if later_sweep.any() else self._final_goal(prob, spec, cl)
            if not sweep[si]:
                leg = self._rapid_pass(mask, cur, touched, kind, visits, other_rapid, goal, rows, cols) if st.after_others else []
            else:
                targets = np.flatnonzero(mask & ~visited)
                if targets.size == 0:
                    continue
                w = self._weights(kind, visits, mask, other_rapid, dense=st.kind is DirectiveKind.FOCUS)
                G = csr_matrix((w[cols].astype(np.float64), (rows, cols)), shape=(n, n))
                bias = self._bias(G, goal, n)
                kicks, deadline = self._stage_effort(budget, targets.size, total, t0)
                leg = self._stage_walk(G, cur, targets, bias, rng, deadline, kicks)
            if not leg:
                continue
            walk += leg
            labels += [st.label] * len(leg)
            np.add.at(visits, leg, 1)
            visited = visits > 0
            touched[leg] = True
            cur = walk[-1]
        # end region / return home: one last cheapest leg
        goal = self._final_goal(prob, spec, cl)
        if goal.size and cur not in set(goal.tolist()):
            all_rapid = np.zeros(n, dtype=bool)
            for mk, sw in zip(masks, sweep):
                if not sw:
                    all_rapid |= mk
            w = self._weights(kind, visits, np.zeros(n, dtype=bool), all_rapid, dense=False)
            G = csr_matrix((w[cols].astype(np.float64), (rows, cols)), shape=(n, n))
            dist, pred = dijkstra(G, directed=True, indices=[cur], return_predecessors=True)
            reach = goal[np.isfinite(dist[0, goal])]
            if reach.size:
                tgt = int(reach[np.argmin(dist[0, reach])])
                leg = _path(pred[0], cur, tgt)
                walk += leg
                labels += ["end leg"] * len(leg)
        return [cl.cells[i] for i in walk], labels

    def _rapid_pass(self, mask: np.ndarray, cur: int, touched: np.ndarray, kind: np.ndarray,
                    visits: np.ndarray, other_rapid: np.ndarray, goal: np.ndarray,
                    rows: np.ndarray, cols: np.ndarray) -> list[int]:
        """A rapid task's turn: one pass through the region on the way to the next work.

        Take the region cell r minimising cost(cur, r) + cost(r, next work) (the cheapest
        route to the next work that touches the region) and fly it until it leaves the region;
        the run inside is then a shortest path inside the region (one price per cell there).
        Only for a rapid task that comes after others (``Stage.after_others``); it is flown when
        it costs nothing extra (the region lies on the way) or when the region was flown over
        before its turn (or the flight began there): E's order term dates a rapid task by its
        last pass. Otherwise nothing: a transit not needed is not flown."""
        if mask[cur]:
            return []
        n = len(kind)
        w = self._weights(kind, visits, np.zeros(n, dtype=bool), other_rapid, dense=False)
        G = csr_matrix((w[cols].astype(np.float64), (rows, cols)), shape=(n, n))
        dist, pred = dijkstra(G, directed=True, indices=[cur], return_predecessors=True)
        if goal.size:
            onward, toward, _ = dijkstra(G.T.tocsr(), directed=True, indices=goal, min_only=True,
                                         return_predecessors=True)
        else:
            onward, toward = np.zeros(n), np.full(n, -9999)
        cand = np.flatnonzero(mask & np.isfinite(dist[0]))
        if cand.size == 0:
            return []
        via = dist[0, cand] + onward[cand]
        r = int(cand[np.argmin(via)])
        if not (touched & mask).any() and via.min() > onward[cur] + 1e-9:
            return []
        leg = _path(pred[0], cur, r)
        # on towards the next work until the first cell outside the region
        v = r
        while mask[v] and toward[v] >= 0:
            v = int(toward[v])
            leg.append(v)
        return leg

    def _stage_effort(self, budget: float, targets: int, total: int, t0: float) -> tuple[int, float]:
        """(kicks, deadline) of one stage's tour search: its share of the plan's kicks (counts end
        the search, so the same inputs give the same walk) under the whole plan's safety cap, or
        (anytime) its share of the plan's time budget."""
        share = targets / max(total, 1)
        if anytime(self):
            return self.kicks, time.perf_counter() + max(self.min_stage_budget_s, budget * share)
        kicks = self.effort_kicks if self.search_nodes is not None else self.default_kicks
        return max(1, round(kicks * share)), t0 + self.effort_cap_s

    def _stage_walk(self, G: csr_matrix, cur: int, targets: np.ndarray, bias: np.ndarray,
                    rng: np.random.Generator, deadline: float, kicks: int) -> list[int]:
        """Open tour from ``cur`` over ``targets`` on the weighted metric, expanded to nodes."""
        nodes = np.concatenate(([cur], targets)).astype(np.int64)
        dist, pred = dijkstra(G, directed=True, indices=nodes, return_predecessors=True)
        sub = dist[:, nodes]
        # targets all cost 1 to enter, so the matrix is symmetric among them; unreachable
        # pairs cannot occur (one component)
        D = with_dummy(np.rint(np.where(np.isfinite(sub), sub, 1 << 20)).astype(np.int32))
        m = len(nodes)
        end = np.rint(np.where(np.isfinite(bias[nodes]), bias[nodes], 0)).astype(np.int32)
        D[:m, m] = end
        D[m, :m] = end
        loc = {int(g): i for i, g in enumerate(nodes)}
        adj = []
        indptr, indices = G.indptr, G.indices
        for g in nodes:
            adj.append(np.array([loc[int(j)] for j in indices[indptr[g]:indptr[g + 1]] if int(j) in loc], dtype=np.int64))
        deg = np.array([len(a) for a in adj], dtype=np.int64)
        order = search_order(D, adj, deg, rng, self.restarts, kicks, deadline)
        out: list[int] = []
        prev = 0
        for i in order[1:]:
            i = int(i)
            if i >= m:
                continue
            out += _path(pred[prev], int(nodes[prev]), int(nodes[i]))
            prev = i
        return out

    def _weights(self, kind: np.ndarray, visits: np.ndarray, stage: np.ndarray, other_rapid: np.ndarray,
                 dense: bool) -> np.ndarray:
        """Integer cost of entering each node in this stage (see the module docstring)."""
        w = np.ones(len(kind), dtype=np.int64)
        fresh = visits == 0
        w[visits == 1] += self.revisit_cost  # a cell already revisited adds nothing more to DR
        w[fresh & (kind == _SKIP)] += self.skip_cost
        w[fresh & ~stage & ((kind == _COVER) | (kind == _FOCUS))] += self.future_cost
        # one price all over a rapid region, visited or not: a cheapest pass is then a shortest
        # one inside it (E_rapid = 1), never a detour round cells crossed before
        w[kind == _RAPID] = 1 + self.rapid_cost
        w[other_rapid] += self.out_of_turn_cost  # a rapid task crossed out of turn spoils the order
        w[fresh & stage] = 1
        if dense:
            w[~stage] += self.focus_leave_cost
        return w

    def _bias(self, G: csr_matrix, goal: np.ndarray, n: int) -> np.ndarray:
        """Cost from every node to the nearest ``goal`` node (0 when there is none)."""
        if goal.size == 0:
            return np.zeros(n)
        return dijkstra(G.T.tocsr(), directed=True, indices=goal, min_only=True)

    def _final_goal(self, prob: Problem, spec: MissionSpec, cl: Closure) -> np.ndarray:
        cells: set[Cell] = set()
        if spec.end is not None:
            cells = set(spec.end.cells)
        elif spec.return_home:
            home = self._memo.get("home")
            cells = set(spec.start.cells) if spec.start is not None else {home if home is not None else prob.start}
        return np.array(sorted(cl.index[c] for c in cells if c in cl.index), dtype=np.int64)

    def _edges(self, cl: Closure) -> tuple[np.ndarray, np.ndarray]:
        cached = self._memo.get("edges")
        if cached is not None and cached[0] is cl:
            return cached[1], cached[2]
        rows = np.array([i for i, nb in enumerate(cl.neighbours) for _ in nb], dtype=np.int64)
        cols = np.array([j for nb in cl.neighbours for j in nb], dtype=np.int64)
        self._memo["edges"] = (cl, rows, cols)
        return rows, cols

    def _budget(self, targets: int) -> float:
        if self.time_budget_s is not None:
            return self.time_budget_s
        return min(0.008 * max(1.0, targets / 100) ** 1.5, 0.25)

    # --- scoring and stopping -------------------------------------------------------------------
    def _best_stop(self, prob: Problem, spec: MissionSpec, walk: list[Cell], pts: list[Point],
                   index: list[int], labels: list[str]) -> int:
        """Cells to fly: the stopping point with the best c1 CR - c2 DR + c3 E among the whole
        walk, the stage boundaries and the best CR/DR-only stop (E costs a pass per point).
        With a DR budget: the best c1 CR - c2 DR + c3 E among those stops whose mission DR fits it (the
        budget's own best stop among them); if none fits, the budget's lowest-DR stop."""
        cr, dr, _ = prefix_metrics(prob, walk)
        budget = self.dr_budget
        c2 = self.c2

        def score(k: int) -> float:
            p = pts[: index[k + 1]] if k + 1 < len(index) else pts
            return self.c1 * cr[k] - c2 * dr[k] + self.c3 * compliance(spec, p, prob.grid).overall

        n = len(walk)
        first = budget_stop(cr, dr, budget, self.c1, self.c2)[0] if budget is not None else best_stop(cr, dr, self.c1, self.c2)[0]
        stops = {first, 0, n}
        stops |= {i for i in range(1, n) if labels[i] != labels[i - 1]}  # stage boundaries
        if budget is not None:
            fits = {k for k in stops if dr[k] <= budget + 1e-12}
            if not fits:
                return first
            stops = fits
        best_k, best = -1, -np.inf
        for k in ([n] if n in stops else []) + sorted(stops - {n}):  # ties: the whole walk, else the shorter
            s = score(k)
            if s > best + 1e-12:
                best_k, best = k, s
        return best_k

    # --- receding horizon -----------------------------------------------------------------------
    def _remember_home(self, prob: Problem) -> None:
        # a mission starts where the drone stands when (almost) nothing is covered yet
        if int((prob.coverage.visits > 0).sum()) <= 1 or self._memo.get("home_grid") is not prob.grid:
            self._memo["home"] = prob.start
            self._memo["home_grid"] = prob.grid

    def _visits_after_first(self, prob: Problem, walk: list[Cell]) -> np.ndarray | None:
        """The coverage the next replan will see if the drone flies ``walk[0]``."""
        if not walk:
            return None
        v = prob.coverage.visits.copy()
        sx, sy = prob.start
        if v[sy, sx] == 0:
            v[sy, sx] = 1
        x, y = walk[0]
        v[y, x] += 1
        return v

    def _reused_walk(self, prob: Problem, spec: MissionSpec) -> tuple[list[Cell] | None, list[str], bool]:
        memo = self._memo
        walk = memo.get("walk")
        if (
            not self.reuse_walk or not walk or walk[0] != prob.start
            or not (memo.get("grid") is prob.grid or memo.get("grid") == prob.grid)
            or memo.get("no_fly") != prob.no_fly or not (memo.get("spec") is spec or memo.get("spec") == spec)
        ):
            return None, [], False
        v = memo.get("visits")
        if v is None or v.shape != prob.coverage.visits.shape or not np.array_equal(v, prob.coverage.visits):
            return None, [], False
        return list(walk[1:]), list(memo["labels"][1:]), True


def waypoint_metres(grid: GridMap, points: list[Point]) -> list[tuple[float, float]]:
    """ENU metres of waypoints in cell units (integer = cell centre, as ``GridMap.cell_center``)."""
    r, (ox, oy) = grid.resolution, grid.origin
    return [(ox + (x + 0.5) * r, oy + (y + 0.5) * r) for x, y in points]


def _path(pred_row: np.ndarray, a: int, b: int) -> list[int]:
    """Nodes of the path a -> b from a Dijkstra predecessor row (a excluded, b included)."""
    out: list[int] = []
    while b != a:
        out.append(b)
        b = int(pred_row[b])
        if b < 0:
            raise RuntimeError("internal: no path between cells")
    out.reverse()
    return out


__all__ = ["MissionPlanner", "Stage", "mission_stages", "oriented_sweep", "sweep_waypoints", "waypoint_metres"]
