"""What every planner needs from (map, coverage, start, no-fly): checked inputs, the closure,
the cells still to cover, and the means to turn a cell order into a scored plan."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from skypilot.coverage import CoverageMetrics, CoverageState, metrics_from_visits
from skypilot.grid import Cell, GridError, GridMap, UnreachableCellsError, check_start
from skypilot.planners.closure import Closure, closure_for
from skypilot.planners.tour import with_dummy

LENGTH_TIE_BREAK = 1e-6  # among equal scores prefer the shorter flight


@dataclass
class Problem:
    grid: GridMap
    coverage: CoverageState
    start: Cell
    no_fly: frozenset[Cell]
    closure: Closure
    s: int  # closure id of the start
    targets: np.ndarray  # closure ids of flyable, reachable, unvisited cells (start excluded)
    cut_off: list[Cell]  # free cells the no-fly zone separates from the start (cannot be covered)

    @property
    def nodes(self) -> np.ndarray:
        """Tour nodes: start first, then targets (local id i -> closure id nodes[i])."""
        return np.concatenate(([self.s], self.targets)).astype(np.int64)

    def local_dist(self) -> np.ndarray:
        nodes = self.nodes
        return with_dummy(self.closure.dist[np.ix_(nodes, nodes)])

    def local_adjacency(self) -> tuple[list[np.ndarray], np.ndarray]:
        """4-neighbours among tour nodes (local ids) and their count per node."""
        nodes = self.nodes
        loc = {int(g): i for i, g in enumerate(nodes)}
        adj = [np.array([loc[j] for j in self.closure.neighbours[int(g)] if j in loc], dtype=np.int64) for g in nodes]
        return adj, np.array([len(a) for a in adj], dtype=np.int64)

    def _cell_yx(self) -> tuple[np.ndarray, np.ndarray]:
        arr = np.array(self.closure.cells, dtype=np.int64).reshape(-1, 2)
        return arr[:, 1], arr[:, 0]

    def cells_of_order(self, order_local: Sequence[int] | np.ndarray) -> list[Cell]:
        """Expand a local-id order (start first, dummy dropped) into the flown cells (start
        excluded). Cells already covered on the way are not flown to again (never longer, by
        the triangle inequality), and among equally short transits the one that makes the
        fewest cells newly revisited is taken (DR counts distinct revisited cells)."""
        nodes = self.nodes
        m = len(nodes)
        cl = self.closure
        ys, xs = self._cell_yx()
        count = (self.coverage.visits[ys, xs] > 0).astype(np.int64)
        count[self.s] = max(int(count[self.s]), 1)
        cur = self.s
        walk: list[int] = []
        for li in order_local:
            if li >= m:
                continue
            t = int(nodes[li])
            if count[t] > 0:
                continue
            if cl.dist[cur, t] == 1:
                leg = [t]
            else:
                leg = _fewest_new_revisits(cl, cur, t, count)
            for v in leg:
                count[v] += 1
            walk.extend(leg)
            cur = t
        return [cl.cells[i] for i in walk]


def check_reachable(grid: GridMap, start: Cell) -> None:
    """A planner called without a session needs every free cell reachable from ``start``: one
    walled in by obstacles is infeasible (UnreachableCellsError, a GridError, naming them). The planning session
    decides for the node and the CLI: it plans such cells as obstacles (session.reachable_grid)."""
    labels, parts = ndimage.label(~grid.obstacles, structure=_FOUR)
    if parts <= 1:
        return
    ys, xs = np.nonzero(~grid.obstacles & (labels != labels[start[1], start[0]]))
    shown = ", ".join(str((int(x), int(y))) for x, y in list(zip(xs, ys, strict=True))[:6])
    more = f" and {len(xs) - 6} more" if len(xs) > 6 else ""
    raise UnreachableCellsError(f"{len(xs)} free cell(s) unreachable from start {start}: {shown}{more} (walled in by obstacles)")


_FOUR = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]])  # 4-connected moves


def build_problem(
    grid: GridMap,
    coverage: CoverageState | None,
    start: Cell,
    no_fly: frozenset[Cell] | set[Cell] | Sequence[Cell] = frozenset(),
    allow_unreachable: bool = False,
    spec: object = None,
) -> Problem:
    """Check the inputs (clear GridError messages) and collect what is left to cover. A
    MissionSpec's avoid cells join ``no_fly`` (hard: never entered)."""
    start = check_start(grid, start)
    avoid = getattr(spec, "avoid_cells", None)
    extra = avoid() if callable(avoid) else ()
    no_fly = frozenset((int(c[0]), int(c[1])) for c in (*no_fly, *extra) if grid.in_bounds((int(c[0]), int(c[1]))))
    if start in no_fly:
        raise GridError(f"start {start} is inside the no-fly zone")
    if coverage is None:
        coverage = CoverageState.empty(grid)
    elif coverage.visits.shape != grid.obstacles.shape:
        raise GridError(f"coverage is {coverage.visits.shape[1]} x {coverage.visits.shape[0]} but the map is {grid.width} x {grid.height}")
    if not allow_unreachable:
        check_reachable(grid, start)
    closure = closure_for(grid, no_fly)
    s = closure.index[start]
    comp = closure.component(s)
    visited = coverage.visits > 0
    cells = closure.cells
    targets = np.array([i for i in comp if i != s and not visited[cells[i][1], cells[i][0]]], dtype=np.int64)
    in_comp = {int(i) for i in comp}
    cut_off = [c for i, c in enumerate(cells) if i not in in_comp and not visited[c[1], c[0]]]
    return Problem(grid, coverage, start, no_fly, closure, s, targets, cut_off)


def prefix_metrics(problem: Problem, cells: Sequence[Cell]) -> tuple[np.ndarray, np.ndarray, int]:
    """Mission CR and DR after each prefix of ``cells`` (index k = after k cells flown).
    Incremental, so scoring every possible stopping point costs one pass."""
    visits = problem.coverage.visits.copy()
    free = problem.grid.obstacles
    if not visits[problem.start[1], problem.start[0]]:
        visits[problem.start[1], problem.start[0]] = 1  # the drone is there: covered
    n_free = max(problem.grid.free_count, 1)
    v = visits[~free]
    visited = int((v > 0).sum())
    revisited = int((v > 1).sum())
    cr = np.empty(len(cells) + 1)
    dr = np.empty(len(cells) + 1)
    cr[0] = visited / n_free
    dr[0] = revisited / visited if visited else 0.0
    for k, (x, y) in enumerate(cells, start=1):
        before = visits[y, x]
        visits[y, x] = before + 1
        if before == 0:
            visited += 1
        elif before == 1:
            revisited += 1
        cr[k] = visited / n_free
        dr[k] = revisited / visited
    return cr, dr, n_free


def best_stop(cr: np.ndarray, dr: np.ndarray, c1: float, c2: float) -> tuple[int, float]:
    """Where to stop flying a walk: the prefix maximising c1 CR - c2 DR (ties: the shorter)."""
    score = c1 * cr - c2 * dr - LENGTH_TIE_BREAK * np.arange(len(cr))
    k = int(np.argmax(score))
    return k, float(c1 * cr[k] - c2 * dr[k])


def plan_metrics(problem: Problem, cells: Sequence[Cell]) -> CoverageMetrics:
    """Mission metrics if ``cells`` are flown from the start on top of the coverage so far."""
    visits = problem.coverage.visits.astype(np.int64)
    sx, sy = problem.start
    if visits[sy, sx] == 0:
        visits[sy, sx] = 1
    for x, y in cells:
        visits[y, x] += 1
    return metrics_from_visits(problem.grid, visits, len(cells))


def _fewest_new_revisits(cl: Closure, a: int, b: int, count: np.ndarray) -> list[int]:
    """A shortest path a -> b (a excluded, b included) through the fewest cells visited exactly
    once so far (they would become revisited; cells revisited already cost nothing more)."""
    d = int(cl.dist[a, b])
    if d == 2:  # the common transit: through one of (at most two) common neighbours
        row_b = cl.dist[b]
        mids = [v for v in cl.neighbours[a] if row_b[v] == 1]
        mids.sort(key=lambda v: count[v] == 1)  # an already revisited cell first
        return [mids[0], b]
    on = np.flatnonzero(cl.dist[a] + cl.dist[b] == d)  # cells on some shortest path
    layer_of = cl.dist[a, on]
    layers: list[list[int]] = [[] for _ in range(d + 1)]
    for v, k in zip(on.tolist(), layer_of.tolist()):
        layers[k].append(v)
    cost = {a: 0}
    back: dict[int, int] = {}
    for k in range(1, d + 1):
        for v in layers[k]:
            w = 1 if (count[v] == 1 and v != b) else 0
            best = None
            for u in cl.neighbours[v]:
                cu = cost.get(u)
                if cu is not None and cl.dist[a, u] == k - 1 and (best is None or cu < best[0]):
                    best = (cu, u)
            if best is not None:
                cost[v] = best[0] + w
                back[v] = best[1]
    path = [b]
    while path[-1] != a:
        path.append(back[path[-1]])
    path.pop()
    path.reverse()
    return path


def reroute_transits(cl: Closure, start: int, walk: list[int], base: np.ndarray, weight: float = 0.5, passes: int = 2) -> list[int]:
    """DR-aware polish of an explicit walk (closure node ids, start excluded): the cells each
    walk visits FIRST (its anchors) stay in order; every transit between two consecutive
    anchors is re-routed by Dijkstra where a step costs 1 and stepping onto a cell that is
    visited exactly once elsewhere (by the rest of the walk, before or after) costs
    ``weight`` more (it would become revisited; DR counts DISTINCT revisited cells, so crossing
    a cell that is revisited anyway is free). ``weight`` < 2: never longer than before (detours
    on a grid cost 2 steps), only fewer distinct revisits among the shortest transits; above 2
    a 2-step detour may buy one fewer revisited cell. ``base``: visit counts before the walk
    (start included). Coverage is unchanged: every anchor stays."""
    if len(walk) < 3:
        return walk
    nodes, segs, count = _anchored_segments(start, walk, base)
    for _ in range(passes):
        changed = False
        for k, mid in enumerate(segs):
            if not mid:
                continue
            for v in mid:
                count[v] -= 1
            new = _reroute(cl, nodes[k], nodes[k + 1], count, weight)
            if new != mid:
                changed = True
            for v in new:
                count[v] += 1
            segs[k] = new
        if not changed:
            break
    out: list[int] = []
    for k, mid in enumerate(segs):
        out.extend(mid)
        out.append(nodes[k + 1])
    return out


def _anchored_segments(start: int, walk: list[int], base: np.ndarray) -> tuple[list[int], list[list[int]], list[int]]:
    """(anchors: the cells the walk visits first, in order, start first; the transit cells
    between consecutive anchors; visit counts of every cell, trailing revisits dropped)."""
    count = base.astype(np.int64).tolist()
    seq = [start] + list(walk)
    first = [False] * len(seq)
    seen = {i for i, c in enumerate(count) if c > 0}
    for i, v in enumerate(seq):
        if v not in seen:
            first[i] = True
            seen.add(v)
        count[v] += 1
    first[0] = True
    anchors = [i for i in range(len(seq)) if first[i]]
    # segments: (anchor cell a, intermediate cells, anchor cell b); trailing revisits dropped
    segs: list[list[int]] = []
    for p, q in zip(anchors, anchors[1:]):
        segs.append(seq[p + 1 : q])
    tail = seq[anchors[-1] + 1 :]
    for v in tail:
        count[v] -= 1
    return [seq[i] for i in anchors], segs, count


def _reroute(cl: Closure, a: int, b: int, count: list[int], weight: float) -> list[int]:
    """The cells strictly between a and b of the cheapest transit (see ``reroute_transits``);
    ``count``: visit counts without the transit's current cells."""
    import heapq

    nb = cl.neighbours
    dist = cl.dist
    d = int(dist[a, b])
    if d == 2 and weight < 2:
        row_b = dist[b]
        mids = [v for v in nb[a] if row_b[v] == 1]
        return [min(mids, key=lambda v: count[v] == 1)]
    cost = {a: 0.0}
    back: dict[int, int] = {}
    heap = [(0.0, a)]
    row_b = dist[b]
    limit = d + (2 if weight >= 2 else 0)
    steps = {a: 0}
    while heap:
        c, x = heapq.heappop(heap)
        if x == b:
            break
        if c > cost[x]:
            continue
        sx = steps[x] + 1
        for v in nb[x]:
            if sx + row_b[v] > limit:
                continue
            nc = c + 1.0 + (weight if (count[v] == 1 and v != b) else 0.0)
            if nc < cost.get(v, 1e18) - 1e-9:
                cost[v] = nc
                back[v] = x
                steps[v] = sx
                heapq.heappush(heap, (nc, v))
    path = [b]
    while path[-1] != a:
        path.append(back[path[-1]])
    return path[-2:0:-1]
