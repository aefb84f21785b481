"""Upper bound on what a walk with few revisited cells can cover (exact, by integer programming).

The paper's DR counts DISTINCT cells visited more than once. A walk from the start with at most
``k`` such cells ("hubs") is a trail whose other cells are visited exactly once. Its flown
multigraph (edge e flown x_e times) satisfies, for every cell v:

    deg(v) = 2 y_v - t_v + 2 w_v,   w_v <= 3 z_v,   z_v <= y_v,   t_v <= y_v

with y_v = visited, t_v = v is an end of the trail (the start is one, and then exactly one
other cell is, unless the walk is closed: then the start is a hub and no cell is an end), z_v = v is a hub (sum z <= k), w_v = extra passes through a hub; an
edge is flown twice only next to a hub (x_e <= 1 + z_u + z_v, the spur hub -> v -> hub), and the
support is connected to the start (lazy cuts x(delta(C)) >= y_v for components C without the
start). Every walk with <= k revisited cells gives a feasible point with the same visited set
(flights of an edge beyond two can be dropped in pairs without changing parity, connectivity or
the visited set), so max sum y is an UPPER bound on the cells such a walk covers; on a time limit
the HiGHS dual bound is returned (still an upper bound). Used by the benchmark to show which CR
at DR below the paper's row is possible at all on our maps.

``strong_cuts`` (off by default; ``skypilot bench dr-bound`` uses it) tightens the relaxation, so its
dual bound is far closer at a time limit (e.g. 43 cells against 56 at 10 s on a seed-0
scattered dense map, k = 3): the cuts become x(delta(C)) >= 2 y_v - t(C), and every region cut
off from the start by one edge is cut up front. Valid: in the flown multigraph (flights beyond
two dropped in pairs) deg(u) = t_u mod 2, so x(delta(C)) = t(C) mod 2; a visited v in C makes
x(delta(C)) >= 1 (the support is connected to the start), so it is >= 2 when no trail end lies
in C, and 2 y_v - t(C) <= 1 otherwise.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import LinearConstraint, milp
from scipy.sparse import coo_matrix, csr_matrix, hstack, identity
from scipy.sparse.csgraph import connected_components

from skypilot.planners.closure import Closure


@dataclass(frozen=True)
class HubBound:
    hubs: int  # k: distinct revisited cells allowed
    bound: int  # upper bound on visited cells (start included)
    best: int  # visited cells of the best integer solution seen that is connected (a real walk), 0 if none
    optimal: bool  # bound == best (proved)
    rounds: int
    seconds: float


def max_cover_with_hubs(closure: Closure, start: int, hubs: int, time_limit_s: float = 30.0, strict_start: bool = True,
                        strong_cuts: bool = False) -> HubBound:
    """Most cells (start included) a walk from ``start`` visits with at most ``hubs`` distinct
    cells visited more than once; an upper bound if the time limit hits (see module doc).
    ``strict_start``: the trail starts AT the start (if the start has even degree the walk is
    closed, so no other cell is an end). False drops that (at most two ends anywhere; the start
    an end or a hub): a looser relaxation, still an upper bound, kept for cached results.
    ``strong_cuts``: the parity-strengthened cuts and the one-edge regions up front (module doc)."""
    t0 = time.perf_counter()
    comp = closure.component(start)
    local = {int(g): i for i, g in enumerate(comp)}
    if len(comp) == 1:
        return HubBound(hubs, 1, 1, True, 0, 0.0)
    model = _build_model(closure, comp, local, local[start], hubs, strict_start, strong_cuts)
    cuts = _seed_cuts(model, closure, comp, local)
    bound, best, rounds = _solve_with_cuts(model, cuts, time_limit_s, t0)
    return HubBound(hubs, bound, best, best == bound, rounds, time.perf_counter() - t0)


@dataclass(frozen=True)
class _Model:
    """The integer program over one component (module doc): its variables are laid out as
    x (E, 0..2) | y (n, 0/1) | z (n, 0/1) | t (n, 0/1) | w (n, 0..3)."""

    n: int  # cells of the component
    s: int  # the start (local id)
    ea: np.ndarray  # edges (E x 2 local ids, lower first)
    c: np.ndarray  # objective: minus the visited cells
    lb: np.ndarray
    ub: np.ndarray
    integrality: np.ndarray
    cons: list[LinearConstraint]  # every constraint but the connectivity cuts
    strong: bool = False  # parity-strengthened cuts, one-edge regions seeded (module doc)

    @property
    def E(self) -> int:  # noqa: N802 (the edge count, as in the LP's notation)
        return len(self.ea)

    @property
    def nv(self) -> int:
        return self.E + 4 * self.n


def _build_model(closure: Closure, comp: np.ndarray, local: dict[int, int], s: int, hubs: int, strict_start: bool, strong: bool = False) -> _Model:
    """Objective, bounds and the degree / hub / end constraints of the component's program."""
    n = len(comp)
    edges = [(i, local[j]) for i, g in enumerate(comp) for j in closure.neighbours[int(g)] if local.get(j, -1) > i]
    E = len(edges)
    ea = np.array(edges)
    _X, Y, Z, T, _W = 0, E, E + n, E + 2 * n, E + 3 * n
    nv = E + 4 * n
    c = np.zeros(nv)
    c[Y : Y + n] = -1.0
    lb = np.zeros(nv)
    ub = np.concatenate([np.full(E, 2.0 if hubs else 1.0), np.ones(n), np.ones(n) * (1 if hubs else 0), np.ones(n), np.full(n, 3.0 if hubs else 0.0)])
    lb[Y + s] = 1.0
    inc = coo_matrix((np.ones(2 * E), (np.concatenate([ea[:, 0], ea[:, 1]]), np.tile(np.arange(E), 2))), shape=(n, E)).tocsr()
    I = identity(n, format="csr")  # noqa: E741 (the identity matrix, as in the LP's notation)
    zero = csr_matrix((n, n))
    zE = csr_matrix((n, E))
    rows = [
        (hstack([inc, -2 * I, zero, I, -2 * I]), 0.0, 0.0),  # degree
        (hstack([zE, zero, -3 * I, zero, I]), -np.inf, 0.0),  # w <= 3 z
        (hstack([zE, -I, I, zero, zero]), -np.inf, 0.0),  # z <= y
        (hstack([zE, -I, zero, I, zero]), -np.inf, 0.0),  # t <= y
    ]
    if hubs:
        hub_inc = coo_matrix((np.ones(2 * E), (np.tile(np.arange(E), 2), np.concatenate([ea[:, 0], ea[:, 1]]))), shape=(E, n)).tocsr()
        rows.append((hstack([identity(E, format="csr"), csr_matrix((E, n)), -hub_inc, csr_matrix((E, 2 * n))]), -np.inf, 1.0))  # x_e <= 1 + z_u + z_v
    cons = [LinearConstraint(A.tocsr(), lo, hi) for A, lo, hi in rows]
    single = np.zeros((3, nv))
    if strict_start:
        single[0, T : T + n] = 1.0  # ends other than the start <= t_start (parity: one, or none if closed)
        single[0, T + s] = -1.0
    else:
        single[0, T : T + n] = 1.0  # at most two trail ends
    single[1, T + s] = 1.0
    single[1, Z + s] = 1.0  # the start is an end unless it is a hub
    single[2, Z : Z + n] = 1.0  # at most k hubs
    cons.append(LinearConstraint(single, [-np.inf, 1.0, 0.0], [0.0 if strict_start else 2.0, np.inf, float(hubs)]))
    return _Model(n, s, ea, c, lb, ub, np.ones(nv), cons, strong)


def _cut_rows(model: _Model, group: np.ndarray) -> list[np.ndarray]:
    """Connectivity cuts of a group of cells without the start: x(delta(group)) >= y_v, each v
    (strong: x(delta(group)) >= 2 y_v - t(group))."""
    inside = np.zeros(model.n, dtype=bool)
    inside[group] = True
    base = np.zeros(model.nv)
    base[0 : model.E][inside[model.ea[:, 0]] != inside[model.ea[:, 1]]] = 1.0
    if model.strong:
        base[model.E + 2 * model.n + np.flatnonzero(inside)] = 1.0  # + t(group)
    out = []
    for v in group:
        r = base.copy()
        r[model.E + v] = -2.0 if model.strong else -1.0  # -y_v
        out.append(r)
    return out


def _seed_cuts(model: _Model, closure: Closure, comp: np.ndarray, local: dict[int, int]) -> list[np.ndarray]:
    """Cuts known up front: every 2 x 2 block of free cells without the start (the usual 4-cycles)."""
    cuts: list[np.ndarray] = []
    for g in comp:
        x, y = closure.cells[int(g)]
        quad = [closure.index.get(cc) for cc in ((x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1))]
        if all(q is not None and q in local for q in quad):
            grp = np.array([local[q] for q in quad])  # type: ignore[index]
            if model.s not in grp:
                cuts.extend(_cut_rows(model, grp))
    if model.strong:
        cuts.extend(row for grp in _one_edge_regions(model) for row in _cut_rows(model, grp))
    return cuts


def _one_edge_regions(model: _Model) -> list[np.ndarray]:
    """The distinct groups of cells that dropping one edge cuts off from the start."""
    n, ea, s = model.n, model.ea, model.s
    seen: set[tuple[int, ...]] = set()
    out = []
    for a in range(model.E):
        keep = np.ones(model.E, dtype=bool)
        keep[a] = False
        g = coo_matrix((np.ones(model.E - 1), (ea[keep, 0], ea[keep, 1])), shape=(n, n))
        _, label = connected_components(g, directed=False)
        for lab in np.unique(label):
            grp = np.flatnonzero(label == lab)
            if lab != label[s] and tuple(grp) not in seen:
                seen.add(tuple(grp))
                out.append(grp)
    return out


def _stray_groups(model: _Model, xe: np.ndarray) -> list[np.ndarray]:
    """Components (of two or more cells) of the flown edges ``xe`` that miss the start."""
    n, ea, s = model.n, model.ea, model.s
    keep = xe > 0.5
    g = coo_matrix((np.ones(int(keep.sum())), (ea[keep, 0], ea[keep, 1])), shape=(n, n))
    _, label = connected_components(g, directed=False)
    return [np.flatnonzero(label == lab) for lab in np.unique(label) if lab != label[s] and (label == lab).sum() > 1]


def _solve_with_cuts(model: _Model, cuts: list[np.ndarray], time_limit_s: float, t0: float) -> tuple[int, int, int]:
    """(bound, best, rounds): solve, cut off stray components, solve again until the solution is
    connected (best = bound) or the time since ``t0`` runs out (bound: the dual bound so far)."""
    E = model.E
    rounds = 0
    bound = model.n
    best = 0
    while True:
        rounds += 1
        left = time_limit_s - (time.perf_counter() - t0)
        if left <= 0.05:
            break
        allc = model.cons + ([LinearConstraint(coo_matrix(np.array(cuts)).tocsr(), 0.0, np.inf)] if cuts else [])
        res = milp(model.c, constraints=allc, integrality=model.integrality, bounds=(model.lb, model.ub), options={"time_limit": left, "disp": False})
        db = getattr(res, "mip_dual_bound", None)
        if res.status == 0 and res.x is not None:
            bound = min(bound, int(np.floor(-res.fun + 1e-6)))
        elif db is not None and np.isfinite(db):
            bound = min(bound, int(np.floor(-db + 1e-6)))
            break
        else:
            break
        bad = _stray_groups(model, np.rint(res.x[0:E]))
        if not bad:
            best = int(round(-res.fun))
            break
        for g in bad:
            cuts.extend(_cut_rows(model, g))
    return bound, best, rounds
