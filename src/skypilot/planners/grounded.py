"""The default planner: a near-optimal covering walk, grounded in the map by construction.

The walk is the shortest open tour found from the drone's cell over the unvisited cells on the
BFS-distance closure (greedy Warnsdorff starts, 2-opt / Or-opt, iterated local search), its
cells joined by BFS paths, so it only ever steps onto free, non-no-fly cells. Replans
warm-start from the previous walk.

With ``c2 > 0`` (the paper's Q = c1 CR - c2 DR) it also weighs revisit-free and few-revisit
walks (the C long-walk kernels where built) and stops each candidate where Q is highest;
``dr_budget`` instead gives the highest mission CR whose mission DR stays within the budget,
over a whole receding-horizon mission. Search effort is a count (``default_kicks``,
``search_nodes``), so the same request gives the same plan at any load; a wall-clock cap
(``effort_cap_s``) only keeps a starved process responsive and is reported when it cuts.
Details and figures: docs/planners.md.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.planners import grid_tour, long_walk
from skypilot.planners.base import Plan
from skypilot.planners.effort import DEFAULT_KICKS, DEFAULT_LARGE_KICKS, DEFAULT_SEARCH_NODES, anytime, report_cap
from skypilot.planners.large_grid import plan_large
from skypilot.planners.native_tour import native_search_order
from skypilot.planners.problem import Problem, best_stop, build_problem, plan_metrics, prefix_metrics, reroute_transits
from skypilot.planners.tour import (
    candidate_lists,
    fast_local_search,
    greedy_order,
    kick,
    local_search,
    ruin_recreate,
    tour_length,
)
from skypilot.planners.walks import hub_walk, insert_detours, long_simple_path, segment_walk  # noqa: F401 - re-exported

RUIN_SHARE = 0.7  # share of ILS kicks that ruin-and-recreate an area (the rest: random 2-/3-opt)
DR_TIE = 1e-7  # budget mode: among equal CR prefer lower DR (below one cell of CR up to 10^6 cells)


def budget_stop(cr: np.ndarray, dr: np.ndarray, budget: float, c1: float = 1.0, c2: float = 0.0) -> tuple[int, float]:
    """Where to stop a walk under a DR budget: the prefix with the highest CR (``c2`` > 0: the
    highest c1 CR - c2 DR) whose DR is within ``budget`` (ties: lower DR, then shorter). If no
    prefix fits (the mission is over budget already) the prefix with the lowest DR, scored
    below every fitting one."""
    fits = dr <= budget + 1e-12
    if fits.any():
        val = np.where(fits, c1 * cr - c2 * dr - DR_TIE * dr, -np.inf)
        k = int(np.argmax(val))  # argmax: the first (shortest) of equal values
        return k, float(val[k])
    k = int(np.argmin(dr - DR_TIE * cr))
    return k, float(-1e9 - dr[k])


def check_dr_budget(budget: Any) -> float | None:
    """``dr_budget`` as a float fraction (None: off); ValueError for anything else."""
    if budget is None:
        return None
    if isinstance(budget, bool) or not isinstance(budget, (int, float)) or not math.isfinite(budget) or not 0.0 <= budget <= 1.0:
        raise RefusedInputError(f"dr_budget must be a fraction in [0, 1] (0.015 = 1.5 %), got {budget!r}")
    return float(budget)


def walk_need(visited: int, revisited: int, k: int, budget: float) -> int:
    """Fewest cells (its first, the drone's, included) a walk adding ``k`` revisited cells must
    cover so that the mission's DR, (revisited + k) / (visited + cells - 1), is within the
    budget; a huge number where no walk can (budget 0 and k > 0)."""
    if k == 0 and revisited == 0:
        return 0
    if budget <= 0:
        return 1 << 30
    return max(0, int(math.ceil((revisited + k) / budget - visited + 1 - 1e-9)))


def admissible_revisits(visited: int, revisited: int, reachable: int, budget: float) -> int:
    """Most NEW revisited cells a plan may add and still end within the DR budget, at best
    (every reachable cell visited): DR = (revisited + k) / reachable <= budget."""
    return max(0, int(math.floor(budget * max(reachable, visited) + 1e-9)) - revisited)


def search_order(
    D: np.ndarray,
    adj: list[np.ndarray],
    deg: np.ndarray,
    rng: np.random.Generator,
    restarts: int,
    kicks: int,
    deadline: float,
    k_cand: int = 5,
    warm: np.ndarray | None = None,
    tie_break: Callable[[np.ndarray], float] | None = None,
    fast: bool = False,
    polish_s: float = 0.0,
) -> np.ndarray:
    """Best open tour found (local ids, node 0 first, dummy last) on the dummy-extended D.

    Multi-start beats a long iterated search here: descend from up to ``restarts`` randomised
    greedy walks while the budget lasts, then spend what is left kicking the best (iterated
    local search). A warm start (the previous walk when replanning) is descended first."""
    m = D.shape[0] - 1
    if m <= 2:
        return np.arange(m + 1, dtype=np.int64)
    native = native_search_order(D, adj, deg, rng, restarts, deadline, warm=warm, kicks=kicks)
    if native is not None:  # the same search in C: far more descents and kicks per millisecond
        return native
    cand = candidate_lists(D, k_cand)
    final = deadline
    if fast:  # the fast descents stop early; the array descent polishes the winner until `final`
        deadline = deadline - polish_s
    descend = _Descent.of(D, cand, fast)
    # descend from the warm start (replans), then from one fresh greedy walk after another:
    # descending from every construction beats picking the shortest construction to descend
    starts: list[np.ndarray | None] = ([warm] if warm is not None else []) + [None] * restarts
    P, length = _best_descent(D, adj, deg, rng, starts, deadline, descend, tie_break)
    if length == m - 1:  # a Hamiltonian path: nothing shorter exists
        return P
    P = _kick_search(P, length, D, rng, kicks, deadline, descend)
    if fast:
        P = local_search(P, D, cand, deadline=final)
    return P


@dataclass(frozen=True)
class _Descent:
    """One local-search descent of a tour: pure-Python lists (``fast``, cheap per kick) or the
    numpy array descent."""

    D: np.ndarray
    cand: np.ndarray
    fast: bool
    Dl: list[list[int]] | None = None  # fast: D as lists
    cl: list[list[int]] | None = None  # fast: candidate lists without the node itself

    @staticmethod
    def of(D: np.ndarray, cand: np.ndarray, fast: bool) -> _Descent:
        if not fast:
            return _Descent(D, cand, False)
        return _Descent(D, cand, True, D.tolist(), [[c for c in row if c != i] for i, row in enumerate(cand.tolist())])

    def __call__(self, P: np.ndarray, deadline: float | None = None) -> np.ndarray:
        if self.fast:
            assert self.Dl is not None and self.cl is not None
            return fast_local_search(P, self.Dl, self.cl, deadline=deadline)
        return local_search(P, self.D, self.cand, deadline=deadline)


def _best_descent(
    D: np.ndarray,
    adj: list[np.ndarray],
    deg: np.ndarray,
    rng: np.random.Generator,
    starts: list[np.ndarray | None],
    deadline: float,
    descend: _Descent,
    tie_break: Callable[[np.ndarray], float] | None,
) -> tuple[np.ndarray, int]:
    """The shortest tour (and its length) descended from ``starts`` (None: a fresh greedy walk,
    the first one deterministic) before ``deadline``; stops at a Hamiltonian path."""
    m = D.shape[0] - 1
    best: np.ndarray | None = None
    best_len = 1 << 30
    best_dr: float | None = None  # computed only when a tie needs it
    built = 0
    for r, P in enumerate(starts):
        if r > 0 and time.perf_counter() > deadline:
            break
        if P is None:
            P = greedy_order(D, deg, rng if built else None, adj)
            built += 1
        P = descend(P, deadline=deadline)
        length = tour_length(P, D)
        if length < best_len:
            best, best_len, best_dr = P, length, None
        elif length == best_len and tie_break is not None and best is not None:
            # equally short walks: keep the one whose back-tracks reuse fewer distinct cells (DR)
            if best_dr is None:
                best_dr = tie_break(best)
            dr = tie_break(P)
            if dr < best_dr:
                best, best_dr = P, dr
        if best_len == m - 1:  # a Hamiltonian path: nothing shorter exists
            break
    assert best is not None
    return best, best_len


def _kick_search(P: np.ndarray, length: int, D: np.ndarray, rng: np.random.Generator, kicks: int, deadline: float,
                 descend: _Descent) -> np.ndarray:
    """Iterated local search from ``P``: up to ``kicks`` perturbations (area ruin-and-recreate or
    a random 2-/3-opt kick), each descended and kept when no longer, before ``deadline``."""
    m = D.shape[0] - 1
    near: np.ndarray | None = None  # sorted neighbourhoods for area ruins, built on first kick
    for _ in range(kicks):
        if time.perf_counter() > deadline:
            break
        if rng.random() < RUIN_SHARE:
            if near is None:
                near = np.argsort(D[:m, :m], axis=1, kind="stable")
            R = ruin_recreate(P, D, rng, near)
        else:
            R = kick(P, rng)
        Q = descend(R, deadline=deadline)
        q = tour_length(Q, D)
        if q <= length:  # sideways moves walk the plateaus of grid distances
            P, length = Q, q
    return P


@dataclass
class GroundedPlanner:
    """Near-optimal covering walks; ``c1``/``c2`` weigh CR against DR (c2 = 0: cover all), and
    ``dr_budget`` caps the mission's DR (the highest CR, or c1 CR - c2 DR, within it)."""

    name: str = "grounded"
    c1: float = 1.0
    c2: float = 0.0
    dr_budget: float | None = None  # mission DR limit as a fraction (0.015 = 1.5 %); None = off (c1/c2 decide)
    search_nodes: int | None = None  # kernel nodes of the fixed effort, the tour then runs effort_kicks kicks (the bags' effort); None = the default effort (DEFAULT_SEARCH_NODES, default_kicks)
    default_kicks: int = DEFAULT_KICKS  # default effort: ILS kicks of a cold covering-tour search on the closure
    effort_kicks: int = 300  # search_nodes set: ILS kicks of the covering-tour search, on large fields per 100 cells
    large_kicks: int = DEFAULT_LARGE_KICKS  # default effort on large fields: kicks per 100 cells the kernel searches, on each thread
    effort_cap_s: float = 5.0  # fixed effort: wall-clock safety cap of one plan's search (reported when it cuts one)
    restarts: int = 8  # greedy constructions descended (as many as the budget allows)
    kicks: int = 10_000  # anytime search (time_budget_s): ILS kicks; in practice the time budget ends the search
    warm_kicks: int = 2
    path_tries: int = 24  # c2 > 0: randomised revisit-free-first walks tried (within the budget)
    path_budget_s: float = 0.05  # c2 > 0: extra time for them
    hub_budget_s: float = 0.15  # c2 > 0, Python search: time for one-hub paths (see _hub_paths); 0 = off
    native_long_walks: bool = True  # c2 > 0: the C fewest-revisits search (long_walk) when built; else the Python one
    long_walk_budget_s: float | None = None  # its budget; None = auto (0.12 s on 10 x 10, more on big maps)
    long_walk_k_share: float = 0.4  # share of it for the k = 0, 1, 2 longest walks (the rest: the trade-off front)
    warm_long_walk_share: float = 0.25  # replans (warm-started) search this share of it
    native_path_tries: int = 4  # with the native search: Python revisit-free-first walks still tried
    dr_tie_break: bool = False  # among equally short walks prefer lower DR (costs search time)
    hub_transits: bool = True  # c2 > 0: transits that reuse already revisited cells
    fast_search: bool = True  # cold plans: pure-Python descents (about 2x cheaper each), so more restarts fit
    fast_restarts: int = 40  # fast_search: greedy starts descended (as many as the budget allows)
    polish_s: float = 0.001  # fast_search: array descent on the winner at the end
    k_cand: int = 5
    reroute_weight: float | None = 0.5  # DR-aware transit polish (see reroute_transits); None = off
    time_budget_s: float | None = None  # set (search_nodes None): an anytime search of this many seconds instead of counts (plans depend on the load)
    replan_budget_s: float = 0.002  # anytime search: warm-started replans (receding horizon) polish for this long
    seed: int = 0
    search_threads: int | None = None  # large fields' cold plans: searches at once (seeds seed, seed + 1, ...), the shortest kept; None = 2 (anytime: 2 on 2+ cores)
    allow_unreachable: bool = False
    _memo: dict[str, Any] = field(default_factory=dict, repr=False)
    _effort_extras: dict[str, Any] = field(default_factory=dict, repr=False)  # the last plan's search effort

    def __post_init__(self) -> None:
        self.dr_budget = check_dr_budget(self.dr_budget)
        if self.search_nodes is not None and (isinstance(self.search_nodes, bool) or not isinstance(self.search_nodes, int) or self.search_nodes < 1):
            raise RefusedInputError(f"search_nodes must be a positive integer, got {self.search_nodes!r}")
        for name in ("default_kicks", "effort_kicks", "large_kicks"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise RefusedInputError(f"{name} must be a non-negative integer, got {v!r}")
        if isinstance(self.effort_cap_s, bool) or not isinstance(self.effort_cap_s, (int, float)) or not math.isfinite(self.effort_cap_s) or self.effort_cap_s <= 0:
            raise RefusedInputError(f"effort_cap_s must be a positive number of seconds, got {self.effort_cap_s!r}")
        if self.search_threads is not None:
            self.search_threads = grid_tour.check_threads(self.search_threads, "search_threads")

    @property
    def anytime(self) -> bool:
        """An anytime search (the clock ends it): only with ``time_budget_s`` and no ``search_nodes``."""
        return anytime(self)

    @property
    def effort_nodes(self) -> int:
        """Kernel nodes of a fixed-effort plan's long-walk search."""
        return DEFAULT_SEARCH_NODES if self.search_nodes is None else self.search_nodes

    @property
    def trades(self) -> bool:
        """Whether the plan may stop short of complete coverage (c2 > 0 or a DR budget)."""
        return self.c2 > 0 or self.dr_budget is not None

    def _stop(self, prob: Problem, walk: list[Cell]) -> tuple[int, float]:
        """Where to stop ``walk`` and its value: c1 CR - c2 DR, or CR within the DR budget."""
        cr, dr, _ = prefix_metrics(prob, walk)
        if self.dr_budget is not None:
            return budget_stop(cr, dr, self.dr_budget, self.c1, self.c2)
        return best_stop(cr, dr, self.c1, self.c2)

    def plan(
        self,
        grid: GridMap,
        coverage: CoverageState | None,
        start: Cell,
        spec: Any = None,
        horizon: int | None = None,
        no_fly: frozenset[Cell] = frozenset(),
    ) -> Plan:
        t0 = time.perf_counter()
        large = plan_large(self, grid, coverage, start, spec, horizon, no_fly, t0)  # big fields: no closure (large_grid)
        if large is not None:
            return large
        prob = build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        if horizon is not None and horizon < 1:
            raise RefusedInputError(f"horizon must be at least 1 cell, got {horizon}")
        walks = self._candidate_walks(prob, t0)
        best_cells: list[Cell] = []
        best_score = -np.inf
        label = "nothing left to cover"
        for what, walk in walks:
            if not self.trades and self.c1 > 0:  # cover everything: no stopping point to choose
                fm = plan_metrics(prob, walk)
                k, score = len(walk), self.c1 * fm.coverage_rate
            else:
                k, score = self._stop(prob, walk)
            if score > best_score + 1e-12 or (abs(score - best_score) <= 1e-12 and k < len(best_cells)):
                best_cells, best_score, label = walk[:k], score, what
        self._memo = {"closure": prob.closure, "walk": list(best_cells), "start": prob.start, "dr_budget": self.dr_budget}
        full_len = len(best_cells)
        cells = best_cells if horizon is None else best_cells[:horizon]
        m = plan_metrics(prob, best_cells)  # the whole planned walk, not just the horizon
        left = len({prob.closure.cells[int(i)] for i in prob.targets} - set(best_cells))
        why = f"{label}: {full_len} moves, CR {m.coverage_rate:.1%}, DR {m.duplicate_rate:.1%}"
        if self.c2 > 0 and left > 0:
            why += f"; stops with {left} cell(s) unvisited because revisiting them costs more than it gains (c2={self.c2:g})"
        if self.dr_budget is not None:
            if m.duplicate_rate > self.dr_budget + 1e-12:
                why += f"; the mission's DR is over the budget already ({m.duplicate_rate:.2%} > {self.dr_budget:.2%}): fewest revisits"
            elif left > 0:
                why += f"; stops with {left} cell(s) unvisited: reaching them would take the mission's DR over the budget ({self.dr_budget:.2%})"
        if prob.cut_off:
            why += f"; {len(prob.cut_off)} free cell(s) cut off by the no-fly zone"
        plan = Plan(
            cells=list(cells),
            planner=self.name,
            latency_s=time.perf_counter() - t0,
            predicted_coverage_rate=m.coverage_rate,
            predicted_duplicate_rate=m.duplicate_rate,
            score=float(best_score),
            explanation=why,
            start=prob.start,
            extras={"walk_length": full_len, "c1": self.c1, "c2": self.c2, "dr_budget": self.dr_budget, **self._effort_extras},
        )
        return report_cap(plan, self.effort_cap_s) if plan.extras.get("search_capped") else plan

    # --- search -------------------------------------------------------------------------------
    def _polish(self, prob: Problem, walk: list[Cell]) -> list[Cell]:
        """Re-route the walk's transits through cells that are revisited anyway (fewer distinct
        revisited cells = lower DR; see ``reroute_transits``)."""
        if self.reroute_weight is None or len(walk) < 3:
            return walk
        cl = prob.closure
        ys, xs = prob._cell_yx()
        base = np.minimum(prob.coverage.visits[ys, xs], 2).astype(np.int64)
        base[prob.s] = max(int(base[prob.s]), 1)
        ids = reroute_transits(cl, prob.s, [cl.index[c] for c in walk], base, self.reroute_weight)
        return [cl.cells[i] for i in ids]

    def search_budget(self, nodes: int, warm: bool) -> float:
        """Seconds of an anytime search: the loop stops there (quality, not latency, gives way)."""
        if warm:
            return self.replan_budget_s
        if self.time_budget_s is not None:
            return self.time_budget_s
        return min(0.008 * max(1.0, nodes / 100) ** 1.5, 0.25)

    def _warm_order(self, prob: Problem) -> np.ndarray | None:
        """The previous walk, shifted by one flown cell, as a local order (if it still fits)."""
        memo = self._memo
        walk = memo.get("walk")
        if not walk or memo.get("closure") is not prob.closure or walk[0] != prob.start:
            return None
        nodes = prob.nodes
        loc = {prob.closure.cells[int(g)]: i for i, g in enumerate(nodes)}
        order = [0]
        seen = {0}
        for c in walk[1:]:
            i = loc.get(c)
            if i is not None and i not in seen:
                order.append(i)
                seen.add(i)
        order += [i for i in range(1, len(nodes)) if i not in seen]  # cells the old walk skipped
        return np.array(order + [len(nodes)], dtype=np.int64)

    def _hub_paths(self, prob: Problem, ladj: list[list[int]], m: int, rng: np.random.Generator, deadline: float,
                   tries: int | None = None) -> list[Cell] | None:
        """c2 > 0: the best walk that visits every cell once except ONE hub cell h, flown twice
        (DR counts distinct revisited cells, so one hub costs one cell however it is used): a
        long simple path from the start in the map with h duplicated (the copy has h's
        neighbours), tried for hub candidates (branching cells first) while the budget lasts
        (``tries``: that many hubs, the deadline then only a cap)."""
        if self.hub_budget_s <= 0 or m < 4:
            return None
        nodes = prob.nodes
        cells = prob.closure.cells
        branching = [h for h in range(m) if len(ladj[h]) >= 3]
        others = [h for h in range(m) if len(ladj[h]) == 2]
        rng.shuffle(branching)
        rng.shuffle(others)

        def hubs():  # branching cells first, then every other cell, then again (new draws)
            first = branching + others[: max(0, 8 - len(branching))]
            yield from first
            while True:
                yield from (branching + others)

        best: list[Cell] | None = None
        best_val = -np.inf
        for n, h in enumerate(hubs()):
            if time.perf_counter() > deadline or (tries is not None and n >= tries):
                break
            adj2 = [list(a) for a in ladj] + [list(ladj[h])]
            for j in ladj[h]:
                adj2[j].append(m)
            left = [True] * (m + 1)
            path = long_simple_path(adj2, left, 0, rng)
            walk = [cells[int(nodes[h if i == m else i])] for i in path[1:]]
            cr, dr, _ = prefix_metrics(prob, walk)
            k, val = best_stop(cr, dr, self.c1, self.c2)
            if val > best_val:
                best, best_val = walk[:k], val
        return best

    def _candidate_walks(self, prob: Problem, t0: float) -> list[tuple[str, list[Cell]]]:
        self._effort_extras = {}
        m = len(prob.targets) + 1
        if m == 1:
            return [("nothing left to cover", [])]
        warm = self._warm_order(prob)
        previous = self._previous_rest(prob) if self.dr_budget is not None else None
        budget = self.search_budget(m, warm is not None)
        fixed = not self.anytime  # reproducible: counts end the search, the clock only caps it
        rng = np.random.default_rng(self.seed)
        D = prob.local_dist()
        adj, deg = prob.local_adjacency()
        kicks, deadline = self._tour_effort(budget, warm is not None, t0)
        fast = self.fast_search and warm is None
        restarts = 0 if warm is not None else (self.fast_restarts if fast else self.restarts)
        def dup_rate(P: np.ndarray) -> float:
            cr, dr, _ = prefix_metrics(prob, prob.cells_of_order(P))
            return float(dr[-1])

        order = search_order(D, adj, deg, rng, restarts, kicks, deadline, k_cand=self.k_cand, warm=warm, tie_break=dup_rate if restarts and self.dr_tie_break else None,
                             fast=fast, polish_s=self.polish_s)
        tour_capped = fixed and time.perf_counter() > deadline  # the cap, not the counts, may have ended it
        walks = [("shortest covering walk found", self._polish(prob, prob.cells_of_order(order)))]
        if previous is not None:  # the budget held for it: keeps holding over the mission
            walks.append(("the rest of the previous plan", previous))
        if self.trades:
            ladj = [a.tolist() for a in adj]
            native_walks = self._native_long_walks(prob, ladj, walks[0][1], rng, warm is not None) if self.native_long_walks else None
            tries = self.path_tries if native_walks is None else min(self.path_tries, self.native_path_tries)
            best_walk: list[Cell] | None = None
            best_val = -np.inf
            for _ in range(tries):
                explicit = hub_walk(ladj, m, rng) if self.hub_transits else None
                if explicit is not None:
                    nodes = prob.nodes
                    walk = [prob.closure.cells[int(nodes[i])] for i in explicit[1:]]
                else:
                    walk = prob.cells_of_order(segment_walk(ladj, D, m, rng))
                k, val = self._stop(prob, walk)
                if val > best_val:
                    best_walk, best_val = walk, val
                if not fixed and time.perf_counter() > t0 + budget + self.path_budget_s:
                    break
            assert best_walk is not None
            walks.append(("revisit-free paths first", best_walk))
            if native_walks is not None:
                walks.extend(native_walks)
            else:
                hub_end = t0 + 2 * self.effort_cap_s if fixed else time.perf_counter() + self.hub_budget_s
                hub = self._hub_paths(prob, ladj, m, rng, hub_end, tries=2 * m if fixed else None)
                if hub is not None:
                    walks.append(("revisit-free path through one hub cell", hub))
        self._effort_extras = self._effort_report(fixed, warm is not None, kicks, tour_capped)
        return walks

    def _tour_effort(self, budget: float, warm: bool, t0: float) -> tuple[int, float]:
        """(kicks, deadline) of the covering-tour search: a count under the safety cap, or (an
        anytime search) the kicks the clock allows."""
        if not self.anytime:
            kicks = self.warm_kicks if warm else (self.effort_kicks if self.search_nodes is not None else self.default_kicks)
            return kicks, t0 + self.effort_cap_s
        # with c2 > 0 a second candidate (revisit-free path first) shares the budget; on a big
        # field building the closure can take most of the budget: the search still gets a quarter
        search_s = budget / 2 if self.trades else budget
        return (self.warm_kicks if warm else self.kicks), max(t0 + search_s, time.perf_counter() + 0.25 * search_s)

    def _effort_report(self, fixed: bool, warm: bool, kicks: int, tour_capped: bool) -> dict[str, Any]:
        """The plan's ``extras`` on its search effort (the long walks' entries, if any, kept)."""
        out: dict[str, Any] = {"effort": "fixed" if fixed else "anytime", "tour_kicks": kicks, **self._effort_extras}
        if fixed:
            out["effort_cap_s"] = self.effort_cap_s
            out["search_capped"] = bool(tour_capped or out.get("search_capped", False))
        return out

    def _previous_rest(self, prob: Problem) -> list[Cell] | None:
        """The previous plan's walk after its first cell, if the drone flew exactly that cell
        and the field is unchanged (then the mission ends as that plan promised)."""
        memo = self._memo
        walk = memo.get("walk")
        if not walk or memo.get("closure") is not prob.closure or walk[0] != prob.start or memo.get("dr_budget") != self.dr_budget:
            return None
        return list(walk[1:])

    def long_walk_budget(self, nodes: int) -> float:
        """Seconds for the native fewest-revisits search (c2 > 0)."""
        if self.long_walk_budget_s is not None:
            return self.long_walk_budget_s
        return min(0.12 * max(1.0, nodes / 100), 0.6)

    def _native_long_walks(self, prob: Problem, ladj: list[list[int]], covering: list[Cell], rng: np.random.Generator, warm: bool) -> list[tuple[str, list[Cell]]] | None:
        """c2 > 0 or a DR budget, native kernel (skypilot.planners.long_walk): the longest walks
        with k = 0, 1, 2 revisited cells (a budget: k up to the most it admits), then the
        covered-vs-revisited trade-off down from the covering walk's revisited cells (drop the
        hub that costs least, one at a time). Every walk found is a candidate (each stops where
        its objective is best). None without the kernel."""
        if not long_walk.available():
            return None
        m = len(ladj)
        nodes = prob.nodes
        cells = prob.closure.cells
        local = [cells[int(g)] for g in nodes]
        color = [(x + y) & 1 for x, y in local]
        share = self.warm_long_walk_share if warm else 1.0
        budget = self.long_walk_budget(m) * share
        kmax, k_share = 2, self.long_walk_k_share
        need: list[int] | None = None
        if self.dr_budget is not None:
            admitted = self._admissible(prob)
            kmax = min(2, admitted)
            if admitted <= 2:  # the front's walks above 2 revisits cannot fit: the k search gets it all
                k_share = 1.0
            need = self._need(prob, kmax)
        nodes_budget = None if self.anytime else max(1, int(self.effort_nodes * share))
        eff = long_walk.Effort.start(self.effort_cap_s if nodes_budget is not None else budget, nodes_budget)
        seed = int(rng.integers(1 << 31))
        k_eff = eff.part(k_share)
        ks = long_walk.long_walks(ladj, color, 0, kmax, 0.0, seed=seed, copies=2, effort=k_eff, need=need)
        if ks is None:
            return None
        eff.absorb(k_eff)
        front = long_walk.Front({})
        for r in ks:
            front.add(r.walk)
        loc = {c: i for i, c in enumerate(local)}
        seed_walk = [0] + [loc.get(c, -1) for c in covering]
        seeds = [seed_walk] if -1 not in seed_walk and len(seed_walk) > 1 else []
        long_walk.hub_front(ladj, color, 0, seeds, eff.end, front=front, seed=seed, effort=eff)
        self._effort_extras = {"search_nodes_used": eff.used, "search_capped": eff.capped, "revisits_searched": kmax}
        out = []
        for revisited, _v, w in front.walks():
            out.append((f"fewest-revisits walk ({revisited} revisited cell(s))", [local[i] for i in w[1:]]))
        return out

    def _mission_counts(self, prob: Problem) -> tuple[int, int]:
        """(visited, revisited) cells of the mission so far, the drone's cell counted visited."""
        v = prob.coverage.visits[~prob.grid.obstacles]
        sx, sy = prob.start
        return int((v > 0).sum()) + (0 if prob.coverage.visits[sy, sx] > 0 else 1), int((v > 1).sum())

    def _admissible(self, prob: Problem) -> int:
        """Revisited cells the DR budget admits for this plan (see ``admissible_revisits``)."""
        visited, revisited = self._mission_counts(prob)
        assert self.dr_budget is not None
        return admissible_revisits(visited, revisited, visited + len(prob.targets), self.dr_budget)

    def _need(self, prob: Problem, kmax: int) -> list[int]:
        """Per k = 0 .. kmax: the fewest cells (start included) a walk with k new revisited
        cells must cover for the mission to end within the DR budget (see ``walk_need``)."""
        visited, revisited = self._mission_counts(prob)
        assert self.dr_budget is not None
        return [walk_need(visited, revisited, k, self.dr_budget) for k in range(kmax + 1)]
