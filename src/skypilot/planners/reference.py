"""Exact minimum covering walk (the benchmark's lower bound), by integer programming.

Formulation (graphic TSP path on the grid graph, not on the dense closure, so a 10 x 10 field
is ~170 edge variables): every edge e of the free 4-grid is flown x_e in {0, 1, 2} times (a
minimum walk never needs an edge three times: dropping two copies keeps parity and
connectivity). The flown multigraph must admit an Euler trail from the start: every cell has
even degree except the start and the end cell z, and it must be connected. Connectivity is
added lazily: solve, find components of the support graph that do not hold the start, cut
them (sum of x over the cut + [end inside] >= 2), solve again. HiGHS (scipy.optimize.milp)
solves each round. The optimum walk length is proved when the support is connected; on a time
limit we report the HiGHS dual bound and the gap to the best walk known.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import LinearConstraint, milp
from scipy.sparse import coo_matrix, vstack
from scipy.sparse.csgraph import connected_components

from skypilot.planners.baselines import finish_plan
from skypilot.planners.closure import Closure
from skypilot.planners.grounded import GroundedPlanner
from skypilot.planners.problem import build_problem


@dataclass(frozen=True)
class ReferenceResult:
    walk: list[int]  # node ids, start first (empty when no proof-quality walk was found)
    length: int | None  # moves of ``walk``
    lower_bound: int  # proved lower bound on the minimum covering walk
    optimal: bool
    rounds: int
    seconds: float

    @property
    def gap(self) -> float:
        """(best length - lower bound) / best length; 0 when proved optimal."""
        if self.length is None or self.length == 0:
            return 0.0 if self.optimal else float("inf")
        return (self.length - self.lower_bound) / self.length


def _euler_trail(n: int, edges: list[tuple[int, int]], mult: np.ndarray, start: int) -> list[int]:
    """Hierholzer: an Euler trail of the multigraph from ``start`` (its degree parity fits)."""
    adj: list[list[int]] = [[] for _ in range(n)]
    eid = 0
    ends: list[tuple[int, int]] = []
    for (a, b), k in zip(edges, mult):
        for _ in range(int(k)):
            adj[a].append(eid)
            adj[b].append(eid)
            ends.append((a, b))
            eid += 1
    used = [False] * eid
    stack = [start]
    trail: list[int] = []
    while stack:
        v = stack[-1]
        while adj[v] and used[adj[v][-1]]:
            adj[v].pop()
        if adj[v]:
            e = adj[v].pop()
            used[e] = True
            a, b = ends[e]
            stack.append(b if a == v else a)
        else:
            trail.append(stack.pop())
    trail.reverse()
    return trail


@dataclass
class _Model:
    """The MILP of one covering-walk problem: variables x_e (E, 0..2), y_v (n, int >= 0) and
    z_v (n, binary: the walk ends at v), the fixed constraints and the cuts added so far."""

    n: int
    s: int  # local id of the start
    req: np.ndarray  # (n,) bool: must be visited
    edges: list[tuple[int, int]]
    ea: np.ndarray  # (E, 2) edge ends
    cons: list[LinearConstraint]
    cuts: list[np.ndarray]  # rows: sum of x over the cut + [end inside] >= 2
    c: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    integrality: np.ndarray

    @property
    def E(self) -> int:
        return len(self.edges)

    @property
    def nv(self) -> int:
        return self.E + 2 * self.n

    def cut_row(self, group: np.ndarray) -> np.ndarray:
        E, n = self.E, self.n
        inside = np.zeros(n, dtype=bool)
        inside[group] = True
        row = np.zeros(self.nv)
        row[:E][inside[self.ea[:, 0]] != inside[self.ea[:, 1]]] = 1.0
        row[E + n :][inside] = 1.0
        return row

    def open_groups(self, xe: np.ndarray, thresh: float) -> list[np.ndarray]:
        """Components of {e: x_e > thresh} that hold required cells but not the start."""
        n, ea = self.n, self.ea
        keep = xe > thresh
        g = coo_matrix((np.ones(int(keep.sum())), (ea[keep, 0], ea[keep, 1])), shape=(n, n))
        _, label = connected_components(g, directed=False)
        return [np.flatnonzero(label == lab) for lab in np.unique(label) if lab != label[self.s] and self.req[label == lab].any()]

    def constraints(self) -> list[LinearConstraint]:
        return self.cons + ([LinearConstraint(vstack([coo_matrix(np.array(self.cuts))]), 2.0, np.inf)] if self.cuts else [])


def _build_model(n: int, s: int, req: np.ndarray, edges: list[tuple[int, int]]) -> _Model:
    """Objective, bounds, parity, one-end and singleton-cut constraints (no connectivity cuts yet)."""
    E = len(edges)
    nv = E + 2 * n
    c = np.zeros(nv)
    c[:E] = 1.0
    lb = np.zeros(nv)
    ub = np.concatenate([np.full(E, 2.0), np.full(n, np.inf), np.ones(n)])
    integrality = np.ones(nv)
    ea = np.array(edges)
    # incidence: deg(v) = sum of x over incident edges
    inc = coo_matrix((np.ones(2 * E), (np.concatenate([ea[:, 0], ea[:, 1]]), np.tile(np.arange(E), 2))), shape=(n, E)).tocsr()
    # parity: deg - 2y - z = 0 (v != s); deg(s) - 2y + z = 1
    zsign = np.where(np.arange(n) == s, 1.0, -1.0)
    parity = coo_matrix(np.hstack([inc.toarray(), -2 * np.eye(n), np.diag(zsign)]))
    rhs = np.where(np.arange(n) == s, 1.0, 0.0)
    cons = [LinearConstraint(parity, rhs, rhs)]
    one_end = np.zeros(nv)
    one_end[E + n :] = 1.0
    cons.append(LinearConstraint(one_end[None, :], 1.0, 1.0))
    # singleton cuts deg(v) + z_v >= 2 for required v != s (LP strength; implied for integers)
    rows = [v for v in range(n) if req[v] and v != s]
    single = coo_matrix(np.hstack([inc.toarray()[rows], np.zeros((len(rows), n)), np.eye(n)[rows]]))
    cons.append(LinearConstraint(single, 2.0, np.inf))
    return _Model(n, s, req, edges, ea, cons, [], c, lb, ub, integrality)


def _seed_cuts(closure: Closure, comp: np.ndarray, m: _Model) -> None:
    """Cuts that kill the usual small subtours up front: a doubled edge (2 cells) and a 2 x 2 loop."""
    index_of = {int(g): i for i, g in enumerate(comp)}
    seeds: list[list[int]] = [[a, b] for a, b in m.edges]
    for gc in comp:
        x, y = closure.cells[int(gc)]
        quad = [closure.index.get(c) for c in ((x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1))]
        if all(q is not None and q in index_of for q in quad):
            seeds.append([index_of[q] for q in quad])  # type: ignore[index]
    for sg in seeds:
        if m.s in sg or not m.req[sg].any():
            continue
        m.cuts.append(m.cut_row(np.array(sg)))


@dataclass
class _Bound:
    """The search's progress: the best proved lower bound and the MILP rounds solved."""

    lower: int = 0
    rounds: int = 0


def _lp_rounds(m: _Model, bound: _Bound, t0: float, time_limit_s: float, upper_bound: int | None) -> bool:
    """Phase 1: LP relaxation + component cuts at a few thresholds (cheap, strengthens phase 2).
    True when the bound already proves ``upper_bound`` optimal."""
    E, n, nv = m.E, m.n, m.nv
    for _ in range(60):
        if time.perf_counter() - t0 > time_limit_s * 0.3:
            break
        res = milp(m.c, constraints=m.constraints(), integrality=np.zeros(nv), bounds=(m.lb, m.ub), options={"disp": False})
        if res.status != 0 or res.x is None:
            break
        bound.lower = max(bound.lower, int(np.ceil(res.fun - 1e-6)))
        if upper_bound is not None and bound.lower >= upper_bound:
            return True
        xe, zz = res.x[:E], res.x[E + n :]
        added = 0
        seen: set[bytes] = set()
        for thresh in (1e-6, 0.3, 0.7, 0.99):
            for grp in m.open_groups(xe, thresh):
                key = grp.tobytes()
                if key in seen:
                    continue
                seen.add(key)
                row = m.cut_row(grp)
                if row[:E] @ xe + zz[grp].sum() < 2.0 - 1e-6:
                    m.cuts.append(row)
                    added += 1
        bound.rounds += 1
        if not added:
            break
    return False


def _integer_rounds(m: _Model, bound: _Bound, t0: float, time_limit_s: float, upper_bound: int | None) -> np.ndarray | bool:
    """Phase 2: integer rounds with lazy component cuts. The edge multiplicities of a connected
    optimum, True when the bound proves ``upper_bound`` optimal, False when time or the
    solver ran out first."""
    E = m.E
    while True:
        bound.rounds += 1
        left = time_limit_s - (time.perf_counter() - t0)
        if left <= 0.05:
            return False
        res = milp(m.c, constraints=m.constraints(), integrality=m.integrality, bounds=(m.lb, m.ub),
                   options={"time_limit": left, "disp": False})
        dual = getattr(res, "mip_dual_bound", None)
        if res.status == 0 and res.x is not None:
            bound.lower = max(bound.lower, int(np.ceil(res.fun - 1e-6)))
        elif dual is not None and np.isfinite(dual):
            bound.lower = max(bound.lower, int(np.ceil(dual - 1e-6)))
        if upper_bound is not None and bound.lower >= upper_bound:
            return True
        if res.status != 0 or res.x is None:
            if upper_bound is not None and res.status == 2:  # infeasible under the cap: the cap is optimal
                bound.lower = upper_bound
                return True
            return False
        x = np.rint(res.x[:E]).astype(int)
        bad = m.open_groups(x.astype(float), 0.5)
        if not bad:
            return x
        m.cuts.extend(m.cut_row(g) for g in bad)


def _local_problem(closure: Closure, start: int, required: Sequence[int] | None) -> tuple[np.ndarray, np.ndarray, int]:
    """(start's component as closure ids, required mask over it, the start's local id)."""
    comp = closure.component(start)
    local = {int(g): i for i, g in enumerate(comp)}
    req = np.zeros(len(comp), dtype=bool)
    if required is None:
        req[:] = True
    else:
        for g in required:
            if int(g) in local:
                req[local[int(g)]] = True
    s = local[start]
    req[s] = True
    return comp, req, s


def min_covering_walk(
    closure: Closure,
    start: int,
    required: Sequence[int] | None = None,
    time_limit_s: float = 60.0,
    upper_bound: int | None = None,
    upper_walk: Sequence[int] | None = None,
) -> ReferenceResult:
    """Minimum number of moves of a walk from ``start`` visiting every ``required`` node (all
    nodes reachable from start by default). ``upper_bound``: a known walk length (e.g. the
    grounded plan's, node ids ``upper_walk`` start first) prunes the search, is returned when the
    bound proves it optimal, and gives the gap if the time limit hits."""
    t0 = time.perf_counter()
    comp, req, s = _local_problem(closure, start, required)
    n = len(comp)
    if n == 1 or req.sum() == 1:
        return ReferenceResult([start], 0, 0, True, 0, time.perf_counter() - t0)
    local = {int(g): i for i, g in enumerate(comp)}
    edges = [(i, local[j]) for i, g in enumerate(comp) for j in closure.neighbours[int(g)] if local.get(j, -1) > i]
    m = _build_model(n, s, req, edges)
    _seed_cuts(closure, comp, m)
    bound = _Bound()
    if upper_bound is not None:
        cap = np.zeros(m.nv)
        cap[: m.E] = 1.0
        m.cons.append(LinearConstraint(cap[None, :], 0.0, float(upper_bound)))  # prune: no worse than known
    proved = _lp_rounds(m, bound, t0, time_limit_s, upper_bound)
    found = proved or _integer_rounds(m, bound, t0, time_limit_s, upper_bound)
    if found is True:  # the known walk is optimal
        assert upper_bound is not None
        return ReferenceResult(list(upper_walk or []), upper_bound, bound.lower, True, bound.rounds, time.perf_counter() - t0)
    if isinstance(found, np.ndarray):
        walk = _euler_trail(n, edges, found, s)
        return ReferenceResult([int(comp[v]) for v in walk], int(found.sum()), int(found.sum()), True, bound.rounds,
                               time.perf_counter() - t0)
    length = upper_bound
    ok = length is not None and length <= bound.lower
    return ReferenceResult(list(upper_walk or []) if ok else [], length, bound.lower, ok, bound.rounds, time.perf_counter() - t0)


@dataclass
class ReferencePlanner:
    """The exact minimum covering walk (MILP); falls back to the grounded walk and reports the
    gap when ``time_limit_s`` runs out. Slow by design: it is the benchmark's yardstick."""

    name: str = "reference"
    time_limit_s: float = 60.0
    allow_unreachable: bool = False

    def plan(self, grid, coverage=None, start=(0, 0), spec=None, horizon=None, no_fly=frozenset()):
        t0 = time.perf_counter()
        prob = build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        if len(prob.targets) == 0:
            return finish_plan(self.name, prob, [], t0, horizon, "nothing left to cover", {"optimal": True, "lower_bound": 0, "gap": 0.0})
        upper = GroundedPlanner(allow_unreachable=self.allow_unreachable).plan(grid, coverage, start, no_fly=no_fly)
        up_walk = [prob.s] + [prob.closure.index[c] for c in upper.cells]
        res = min_covering_walk(prob.closure, prob.s, [int(i) for i in prob.targets], self.time_limit_s, upper_bound=len(upper.cells), upper_walk=up_walk)
        if res.optimal and res.walk:
            walk = [prob.closure.cells[i] for i in res.walk[1:]]
            label = f"proved minimum covering walk ({res.rounds} cut rounds, {res.seconds:.2f} s)"
        else:
            walk = upper.cells
            label = f"best walk known, {res.gap:.1%} above the proved lower bound {res.lower_bound}"
        extras = {"optimal": res.optimal, "lower_bound": res.lower_bound, "gap": res.gap, "rounds": res.rounds, "solve_s": res.seconds}
        return finish_plan(self.name, prob, walk, t0, horizon, label, extras)
