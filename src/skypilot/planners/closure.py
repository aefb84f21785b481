"""Shortest-path metric closure of the free space: BFS distances between all flyable cells and
the paths behind them. Every planner orders cells on this closure and expands consecutive
cells into 4-moves through free cells, which is why no plan can ever hit an obstacle."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from skypilot.grid import MOVES, Cell, GridError, GridMap

_CACHE: OrderedDict[tuple[GridMap, frozenset[Cell]], Closure] = OrderedDict()
_CACHE_SIZE = 8  # one mission map and a few no-fly variants stay warm for replanning


@dataclass(frozen=True, eq=False)
class Closure:
    """All-pairs 4-move distances over the flyable cells (free, not no-fly) of a grid."""

    cells: list[Cell]  # node id -> cell, index order
    index: dict[Cell, int]  # cell -> node id
    dist: np.ndarray  # int32 (n, n); -1 where unreachable
    neighbours: list[list[int]]  # 4-neighbour node ids, order N, E, S, W

    @property
    def size(self) -> int:
        return len(self.cells)

    def component(self, start: int) -> np.ndarray:
        """Node ids reachable from ``start``."""
        return np.flatnonzero(self.dist[start] >= 0)

    def path(self, a: int, b: int) -> list[int]:
        """Node ids of a shortest path a -> b, excluding a, including b (walked back from b
        along decreasing distance to a; the first such neighbour in N, E, S, W order)."""
        row = self.dist[a]
        if row[b] < 0:
            raise GridError(f"no path between {self.cells[a]} and {self.cells[b]}")
        out = [b]
        while b != a:
            want = row[b] - 1
            b = next(j for j in self.neighbours[b] if row[j] == want)
            out.append(b)
        out.pop()
        out.reverse()
        return out

    def expand(self, order: Sequence[int]) -> list[int]:
        """Node walk visiting ``order`` in turn (order[0] is where the walk starts; not repeated)."""
        walk: list[int] = []
        for a, b in zip(order, order[1:]):
            if self.dist[a, b] == 1:
                walk.append(int(b))
            else:
                walk.extend(self.path(int(a), int(b)))
        return walk


def closure_for(grid: GridMap, no_fly: frozenset[Cell] = frozenset()) -> Closure:
    """The (cached) closure of ``grid`` with ``no_fly`` cells removed from the flyable space."""
    key = (grid, frozenset(no_fly))
    hit = _CACHE.get(key)
    if hit is not None:
        _CACHE.move_to_end(key)
        return hit
    fly = grid.flyable(no_fly)
    if not fly.any():
        raise GridError("map has no free cells to fly" + (" outside the no-fly zone" if no_fly else ""))
    ys, xs = np.nonzero(fly)  # index order: row by row from the south edge
    cells = [(int(x), int(y)) for x, y in zip(xs, ys)]
    index = {c: i for i, c in enumerate(cells)}
    n = len(cells)
    ids = np.full(fly.shape, -1, dtype=np.int64)
    ids[ys, xs] = np.arange(n)
    # neighbour id per move N, E, S, W (-1: blocked or off the map), built with array shifts
    nb = np.full((n, 4), -1, dtype=np.int64)
    H, Wd = fly.shape
    for col, (dx, dy) in enumerate(MOVES):
        tx, ty = xs + dx, ys + dy
        inside = (tx >= 0) & (tx < Wd) & (ty >= 0) & (ty < H)
        nb[inside, col] = ids[ty[inside], tx[inside]]
    nbrs = [[j for j in row if j >= 0] for row in nb.tolist()]
    has = nb >= 0
    cols = nb[has]  # row-major: neighbours of node 0, then node 1, ...
    indptr = np.concatenate(([0], np.cumsum(has.sum(axis=1))))
    adj = csr_matrix((np.ones(len(cols)), cols, indptr), shape=(n, n))
    dist_f = shortest_path(adj, method="D", unweighted=True, directed=False)
    dist = np.where(np.isfinite(dist_f), dist_f, -1).astype(np.int32)
    closure = Closure(cells, index, dist, nbrs)
    _CACHE[key] = closure
    if len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return closure


def clear_cache() -> None:
    """Forget cached closures (benchmarks time cold plans)."""
    _CACHE.clear()
