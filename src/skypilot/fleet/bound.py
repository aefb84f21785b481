"""A lower bound on the fleet's makespan, so a plan can say how far it is from the best possible.

Three bounds, each valid for any split and any walks; the bound is their maximum:

* **colours**: the grid is a chessboard; a move always changes colour, so a walk of L moves
  from a cell of colour s lands on at most ceil(L / 2) cells of the other colour and
  floor(L / 2) of its own. The fleet needs enough moves for the cells to cover of each colour
  (this is at least ceil(cells to cover / N) with equal speeds, and more where obstacles leave
  the colours unequal).
* **dead ends**: cells in pendant trees (``skypilot.planners.pendant``: corridors and branches
  that hang off the rest by one edge) are entered and left through the same edge, so every
  edge on the way to a cell to cover there is flown twice, except on the way to where a walk
  ends (at most N walks end: the N deepest such cells are credited). Moves landing on new
  cells of the core and moves on tree edges are different moves, so they add up.
* **distance**: the cell to cover farthest (in time) from its nearest drone.

A single drone's minimum walk / N is not a bound for drones that start in different cells
(the N walks need not join into one walk), so it is not used.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from skypilot.fleet.task import FleetTask
from skypilot.planners.pendant import peel


@dataclass(frozen=True)
class MakespanBound:
    """The bound in seconds and which term gave it; ``moves`` = seconds in moves of the slowest drone's cells."""

    seconds: float
    colours_s: float
    dead_ends_s: float
    distance_s: float
    min_moves_total: int  # the dead-end bound's moves for the whole fleet

    @property
    def which(self) -> str:
        terms = {"colours": self.colours_s, "dead ends": self.dead_ends_s, "distance": self.distance_s}
        return max(terms, key=lambda k: terms[k])


def makespan_bound(task: FleetTask) -> MakespanBound:
    res = task.grid.resolution
    rates = [d.speed_m_s / res for d in task.drones]  # moves a second
    colours = _colour_bound(task, rates)
    total = _dead_end_moves(task)
    dead = _min_time(lambda t: sum(math.floor(t * r + 1e-9) for r in rates) >= total, total / max(sum(rates), 1e-12))
    far = 0.0
    if task.need.any():
        best = np.full(task.need.shape, np.inf)
        for d, r in zip(task.drones, rates):
            dist = task.distances(d.start).astype(float)
            best = np.minimum(best, np.where(dist >= 0, dist / r, np.inf))
        far = float(best[task.need].max())
    return MakespanBound(max(colours, dead, far), colours, dead, far, total)


def _colour_bound(task: FleetTask, rates: list[float]) -> float:
    ys, xs = np.nonzero(task.need)
    col = (xs + ys) % 2
    want = [int((col == 0).sum()), int((col == 1).sum())]
    starts = [(d.start[0] + d.start[1]) % 2 for d in task.drones]

    def enough(t: float) -> bool:
        got = [0, 0]
        for s, r in zip(starts, rates):
            L = math.floor(t * r + 1e-9)
            got[1 - s] += (L + 1) // 2
            got[s] += L // 2
        return got[0] >= want[0] and got[1] >= want[1]

    return _min_time(enough, sum(want) / max(sum(rates), 1e-12))


def _min_time(ok: Callable[[float], bool], hint: float) -> float:
    """The least t >= 0 with ok(t) (ok monotone in t), from below to 1e-9 relative: the value
    returned never exceeds the true least t, so it stays a lower bound."""
    if ok(0.0):
        return 0.0
    lo, hi = 0.0, max(1.0, 2.0 * hint)
    while not ok(hi):
        lo, hi = hi, 2.0 * hi
    for _ in range(200):
        if hi - lo <= 1e-9 * hi:
            break
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return lo


def _dead_end_moves(task: FleetTask) -> int:
    """Fewest moves of the whole fleet: new core cells + twice the tree edges to cells to cover,
    less the N deepest such cells (where walks may end). Trees with a drone inside count as core."""
    fly, need = task.fly, task.need
    H, W = fly.shape
    pl = peel(fly)
    flat_need = need.ravel()
    parent = pl.parent
    root = np.arange(H * W)
    depth = np.zeros(H * W, dtype=np.int64)
    for v in reversed(pl.order):  # parents before children
        p = int(parent[v])
        root[v] = root[p]
        depth[v] = depth[p] + 1
    starts = {d.start[1] * W + d.start[0] for d in task.drones}
    start_roots = {int(root[s]) for s in starts if not pl.alive[s]}  # a drone inside a tree (below its attachment cell)
    steiner = np.zeros(H * W, dtype=bool)  # tree cells on the way to a cell to cover
    for v in pl.order:  # children before parents
        if flat_need[v] or steiner[v]:
            steiner[v] = True
            p = int(parent[v])
            if not pl.alive[p]:
                steiner[p] = True
    in_tree = steiner & np.isin(root, list(start_roots), invert=True)
    core_need = int((flat_need & ~in_tree).sum())
    tree_edges = int(in_tree.sum())
    has_child = np.zeros(H * W, dtype=bool)
    for u in np.flatnonzero(in_tree):
        has_child[int(parent[u])] = True
    leaf_depths = np.sort(depth[in_tree & ~has_child])[::-1]
    credit = int(leaf_depths[: len(task.drones)].sum())
    return core_need + 2 * tree_edges - credit
