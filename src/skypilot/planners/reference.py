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

from skypilot.planners.closure import Closure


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
    comp = closure.component(start)
    local = {int(g): i for i, g in enumerate(comp)}
    n = len(comp)
    req = np.zeros(n, dtype=bool)
    if required is None:
        req[:] = True
    else:
        for g in required:
            if int(g) in local:
                req[local[int(g)]] = True
    s = local[start]
    req[s] = True
    if n == 1 or req.sum() == 1:
        return ReferenceResult([start], 0, 0, True, 0, time.perf_counter() - t0)
    edges = [(i, local[j]) for i, g in enumerate(comp) for j in closure.neighbours[int(g)] if local.get(j, -1) > i]
    E = len(edges)
    # variables: x_e (E, 0..2), y_v (n, int >= 0), z_v (n, binary)
    nv = E + 2 * n
    c = np.zeros(nv)
    c[:E] = 1.0
    lb = np.zeros(nv)
    ub = np.concatenate([np.full(E, 2.0), np.full(n, np.inf), np.ones(n)])
    integrality = np.ones(nv)
    ea = np.array(edges)
    # incidence: deg(v) = sum of x over incident edges
    inc = coo_matrix((np.ones(2 * E), (np.concatenate([ea[:, 0], ea[:, 1]]), np.tile(np.arange(E), 2))), shape=(n, E)).tocsr()
    ident = coo_matrix((np.ones(n), (np.arange(n), np.arange(n))), shape=(n, n))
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
    del ident
    cuts: list[np.ndarray] = []
    # seed cuts that kill the usual small subtours: a doubled edge (2 cells) and a 2 x 2 loop
    index_of = {int(g): i for i, g in enumerate(comp)}
    seeds: list[list[int]] = [[a, b] for a, b in edges]
    for gc in comp:
        x, y = closure.cells[int(gc)]
        quad = [closure.index.get(c) for c in ((x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1))]
        if all(q is not None and q in index_of for q in quad):
            seeds.append([index_of[q] for q in quad])  # type: ignore[index]
    for sg in seeds:
        if s in sg or not req[sg].any():
            continue
        inside = np.zeros(n, dtype=bool)
        inside[sg] = True
        row = np.zeros(nv)
        row[:E][inside[ea[:, 0]] != inside[ea[:, 1]]] = 1.0
        row[E + n :][inside] = 1.0
        cuts.append(row)
    def cut_row(group: np.ndarray) -> np.ndarray:
        inside = np.zeros(n, dtype=bool)
        inside[group] = True
        row = np.zeros(nv)
        row[:E][inside[ea[:, 0]] != inside[ea[:, 1]]] = 1.0
        row[E + n :][inside] = 1.0
        return row

    def open_groups(xe: np.ndarray, thresh: float) -> list[np.ndarray]:
        """Components of {e: x_e > thresh} that hold required cells but not the start."""
        keep = xe > thresh
        g = coo_matrix((np.ones(int(keep.sum())), (ea[keep, 0], ea[keep, 1])), shape=(n, n))
        _, label = connected_components(g, directed=False)
        return [np.flatnonzero(label == lab) for lab in np.unique(label) if lab != label[s] and req[label == lab].any()]

    def constraints() -> list[LinearConstraint]:
        return cons + ([LinearConstraint(vstack([coo_matrix(np.array(cuts))]), 2.0, np.inf)] if cuts else [])

    best_lb = 0
    rounds = 0
    if upper_bound is not None:
        cap = np.zeros(nv)
        cap[:E] = 1.0
        cons.append(LinearConstraint(cap[None, :], 0.0, float(upper_bound)))  # prune: no worse than known
    # phase 1: LP relaxation + component cuts at a few thresholds (cheap, strengthens phase 2)
    for _ in range(60):
        if time.perf_counter() - t0 > time_limit_s * 0.3:
            break
        res = milp(c, constraints=constraints(), integrality=np.zeros(nv), bounds=(lb, ub), options={"disp": False})
        if res.status != 0 or res.x is None:
            break
        best_lb = max(best_lb, int(np.ceil(res.fun - 1e-6)))
        if upper_bound is not None and best_lb >= upper_bound:
            return ReferenceResult(list(upper_walk or []), upper_bound, best_lb, True, rounds, time.perf_counter() - t0)
        xe, zz = res.x[:E], res.x[E + n :]
        added = 0
        seen: set[bytes] = set()
        for thresh in (1e-6, 0.3, 0.7, 0.99):
            for grp in open_groups(xe, thresh):
                key = grp.tobytes()
                if key in seen:
                    continue
                seen.add(key)
                row = cut_row(grp)
                if row[:E] @ xe + zz[grp].sum() < 2.0 - 1e-6:
                    cuts.append(row)
                    added += 1
        rounds += 1
        if not added:
            break
    # phase 2: integer rounds with lazy component cuts
    while True:
        rounds += 1
        left = time_limit_s - (time.perf_counter() - t0)
        if left <= 0.05:
            break
        res = milp(c, constraints=constraints(), integrality=integrality, bounds=(lb, ub), options={"time_limit": left, "disp": False})
        bound = getattr(res, "mip_dual_bound", None)
        if res.status == 0 and res.x is not None:
            best_lb = max(best_lb, int(np.ceil(res.fun - 1e-6)))
        elif bound is not None and np.isfinite(bound):
            best_lb = max(best_lb, int(np.ceil(bound - 1e-6)))
        if upper_bound is not None and best_lb >= upper_bound:
            return ReferenceResult(list(upper_walk or []), upper_bound, best_lb, True, rounds, time.perf_counter() - t0)
        if res.status != 0 or res.x is None:
            if upper_bound is not None and res.status == 2:  # infeasible under the cap: the cap is optimal
                return ReferenceResult(list(upper_walk or []), upper_bound, upper_bound, True, rounds, time.perf_counter() - t0)
            break
        x = np.rint(res.x[:E]).astype(int)
        bad = open_groups(x.astype(float), 0.5)
        if not bad:
            walk = _euler_trail(n, edges, x, s)
            return ReferenceResult([int(comp[v]) for v in walk], int(x.sum()), int(x.sum()), True, rounds, time.perf_counter() - t0)
        cuts.extend(cut_row(g) for g in bad)
    length = upper_bound
    ok = length is not None and length <= best_lb
    return ReferenceResult(list(upper_walk or []) if ok else [], length, best_lb, ok, rounds, time.perf_counter() - t0)


@dataclass
class ReferencePlanner:
    """The exact minimum covering walk (MILP); falls back to the grounded walk and reports the
    gap when ``time_limit_s`` runs out. Slow by design: it is the benchmark's yardstick."""

    name: str = "reference"
    time_limit_s: float = 60.0
    allow_unreachable: bool = False

    def plan(self, grid, coverage=None, start=(0, 0), spec=None, horizon=None, no_fly=frozenset()):
        from skypilot.planners.baselines import finish_plan
        from skypilot.planners.grounded import GroundedPlanner
        from skypilot.planners.problem import build_problem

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
