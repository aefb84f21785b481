"""The default planner: a near-optimal covering walk, grounded in the map by construction.

Search: shortest open tour from the drone's cell over the unvisited cells on the BFS-distance
closure (= shortest covering walk), from several greedy Warnsdorff starts, improved by 2-opt /
Or-opt and iterated local search; consecutive cells are joined by BFS paths, so the walk only
ever steps onto free, non-no-fly cells. Replans warm-start from the previous walk.

Trade-off: the paper's score Q = c1 CR - c2 DR (mission-wide). With c2 = 0 the plan covers
everything by the shortest walk found. With c2 > 0 the planner also considers a long
revisit-free path (Posa rotation-extension) followed by the rest, and stops each candidate
walk where Q is highest, so a high c2 stops before costly back-tracking.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.grid import Cell, GridMap
from skypilot.planners.base import Plan
from skypilot.planners.problem import Problem, best_stop, build_problem, plan_metrics, prefix_metrics
from skypilot.planners.tour import candidate_lists, greedy_order, kick, local_search, tour_length, with_dummy


def search_order(
    D: np.ndarray,
    adj: list[np.ndarray],
    deg: np.ndarray,
    rng: np.random.Generator,
    restarts: int,
    kicks: int,
    deadline: float,
    k_cand: int = 8,
    warm: np.ndarray | None = None,
    constructions: int = 1,
) -> np.ndarray:
    """Best open tour found (local ids, node 0 first, dummy last) on the dummy-extended D."""
    m = D.shape[0] - 1
    if m <= 2:
        return np.arange(m + 1, dtype=np.int64)
    cand = candidate_lists(D, k_cand)
    best: np.ndarray | None = None
    best_len = 1 << 30
    starts = ([warm] if warm is not None else []) + [None] * restarts
    for r, init in enumerate(starts):
        if r > 0 and time.perf_counter() > deadline:
            break
        if init is None:
            # cheap randomised greedy walks first; improve only the shortest
            tries = [greedy_order(D, deg, rng if (r or t) else None, adj) for t in range(constructions)]
            init = min(tries, key=lambda q: tour_length(q, D))
        P = init
        P = local_search(P, D, cand, deadline=deadline)
        length = tour_length(P, D)
        for _ in range(kicks):
            if time.perf_counter() > deadline:
                break
            Q = local_search(kick(P, rng), D, cand, deadline=deadline)
            q = tour_length(Q, D)
            if q <= length:  # sideways moves walk the plateaus of grid distances
                P, length = Q, q
        if length < best_len:
            best, best_len = P, length
        if best_len == m - 1:  # a Hamiltonian path: nothing shorter exists
            break
    assert best is not None
    return best


def long_simple_path(adj: list[np.ndarray], m: int, rng: np.random.Generator, tries: int = 4, max_rotations: int = 200) -> list[int]:
    """A long revisit-free path from node 0 over the tour nodes (Warnsdorff extension plus Posa
    rotations at the free end); the longest of ``tries`` randomised runs."""
    best: list[int] = [0]
    for _ in range(tries):
        path = [0]
        on = np.zeros(m, dtype=bool)
        on[0] = True
        pos = np.full(m, -1, dtype=np.int64)
        pos[0] = 0
        rotations = 0
        while True:
            end = path[-1]
            nxt = [int(u) for u in adj[end] if not on[u]]
            if nxt:
                # Warnsdorff, but a cell with no way on ends the path: take it only if it is all
                onward = [int((~on[adj[u]]).sum()) for u in nxt]
                onward = [(o if o > 0 else 9) + rng.random() for o in onward]
                u = nxt[int(np.argmin(onward))]
                path.append(u)
                on[u] = True
                pos[u] = len(path) - 1
                continue
            if rotations >= max_rotations:
                break
            rotated = False
            for w in rng.permutation(adj[end]):
                i = int(pos[w])
                if i < 0 or i >= len(path) - 2:
                    continue
                new_end = path[i + 1]
                if (~on[adj[new_end]]).any():
                    path[i + 1 :] = path[i + 1 :][::-1]
                    pos[np.array(path[i + 1 :])] = np.arange(i + 1, len(path))
                    rotations += 1
                    rotated = True
                    break
            if not rotated:
                break
        if len(path) > len(best):
            best = path
        if len(best) == m:
            break
    return best


@dataclass
class GroundedPlanner:
    """Near-optimal covering walks; ``c1``/``c2`` weigh CR against DR (c2 = 0: cover all)."""

    name: str = "grounded"
    c1: float = 1.0
    c2: float = 0.0
    restarts: int = 3
    kicks: int = 10_000  # ILS kicks; in practice the time budget ends the search
    warm_kicks: int = 2
    constructions: int = 4
    time_budget_s: float | None = None  # search budget; None = auto (8 ms on 10 x 10, more on big maps)
    replan_budget_s: float = 0.003  # warm-started replans (receding horizon) polish for this long
    seed: int = 0
    allow_unreachable: bool = False
    _memo: dict[str, Any] = field(default_factory=dict, repr=False)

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
        prob = build_problem(grid, coverage, start, no_fly, self.allow_unreachable, spec)
        if horizon is not None and horizon < 1:
            raise ValueError(f"horizon must be at least 1 cell, got {horizon}")
        walks = self._candidate_walks(prob, t0)
        best_cells: list[Cell] = []
        best_score = -np.inf
        label = "nothing left to cover"
        for what, walk in walks:
            cr, dr, _ = prefix_metrics(prob, walk)
            k, score = best_stop(cr, dr, self.c1, self.c2)
            if score > best_score + 1e-12 or (abs(score - best_score) <= 1e-12 and k < len(best_cells)):
                best_cells, best_score, label = walk[:k], score, what
        self._memo = {"closure": prob.closure, "walk": list(best_cells), "start": prob.start}
        full_len = len(best_cells)
        cells = best_cells if horizon is None else best_cells[:horizon]
        m = plan_metrics(prob, best_cells)  # the whole planned walk, not just the horizon
        left = len({prob.closure.cells[int(i)] for i in prob.targets} - set(best_cells))
        why = f"{label}: {full_len} moves, CR {m.coverage_rate:.1%}, DR {m.duplicate_rate:.1%}"
        if self.c2 > 0 and left > 0:
            why += f"; stops with {left} cell(s) unvisited because revisiting them costs more than it gains (c2={self.c2:g})"
        if prob.cut_off:
            why += f"; {len(prob.cut_off)} free cell(s) cut off by the no-fly zone"
        return Plan(
            cells=list(cells),
            planner=self.name,
            latency_s=time.perf_counter() - t0,
            predicted_coverage_rate=m.coverage_rate,
            predicted_duplicate_rate=m.duplicate_rate,
            score=float(best_score),
            explanation=why,
            start=prob.start,
            extras={"walk_length": full_len, "c1": self.c1, "c2": self.c2},
        )

    # --- search -------------------------------------------------------------------------------
    def search_budget(self, nodes: int, warm: bool) -> float:
        """Seconds of search: the anytime loop stops there (quality, not latency, gives way)."""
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

    def _candidate_walks(self, prob: Problem, t0: float) -> list[tuple[str, list[Cell]]]:
        m = len(prob.targets) + 1
        if m == 1:
            return [("nothing left to cover", [])]
        warm = self._warm_order(prob)
        budget = self.search_budget(m, warm is not None)
        # with c2 > 0 a second candidate (revisit-free path first) shares the budget
        deadline = t0 + (budget / 2 if self.c2 > 0 else budget)
        rng = np.random.default_rng(self.seed)
        D = prob.local_dist()
        adj, deg = prob.local_adjacency()
        kicks = self.warm_kicks if warm is not None else self.kicks
        restarts = 0 if warm is not None else self.restarts
        order = search_order(D, adj, deg, rng, restarts, kicks, deadline, warm=warm, constructions=self.constructions)
        walks = [("shortest covering walk found", prob.cells_of_order(order))]
        if self.c2 > 0:
            path = long_simple_path(adj, m, rng)
            rest = [i for i in range(m) if i not in set(path)]
            if rest:
                # cover the rest from the end of the path: a sub-tour on [end] + rest
                sub = np.array([path[-1]] + rest, dtype=np.int64)
                Ds = with_dummy(D[np.ix_(sub, sub)])
                sub_adj_map = {int(g): i for i, g in enumerate(sub)}
                sadj = [np.array([sub_adj_map[int(j)] for j in adj[int(g)] if int(j) in sub_adj_map], dtype=np.int64) for g in sub]
                sdeg = np.array([len(a) for a in sadj], dtype=np.int64)
                sorder = search_order(Ds, sadj, sdeg, rng, 1, self.kicks, t0 + budget)
                tail = [int(sub[i]) for i in sorder if i < len(sub)][1:]
                full = path + tail
            else:
                full = path
            walks.append(("revisit-free path first", prob.cells_of_order(full)))
        return walks
