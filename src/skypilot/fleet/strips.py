"""Strip splits: the field cut into N bands of equal work, each band one drone's region.

Bands are whole columns (vertical) or whole rows (horizontal), cut where the running count of
cells to cover reaches k / N of it (weighted by the drones' speeds), so every border is a
straight line: a straight border leaves each part's two chessboard colours about equal, which
a covering walk needs (a walk alternates colours, so every surplus cell of one colour costs a
move). ``assign`` gives band b to drone ``order[b]``: the baseline takes the drones by their
start's coordinate; the fleet planner tries every assignment (N <= ``MAX_PERMUTE``) by the
time to reach the band plus its work.
"""

from __future__ import annotations

import itertools

import numpy as np

from skypilot.fleet.partition import NO_OWNER
from skypilot.fleet.task import FleetTask

MAX_PERMUTE = 6  # 720 assignments at most; beyond that the coordinate order


def band_edges(task: FleetTask, axis: int, shares: list[float]) -> list[int]:
    """Column (axis 1) or row (axis 0) indices where bands end, one per band (the last = size)."""
    per_line = task.need.sum(axis=axis)  # axis 0 sums rows -> per column
    cum = np.cumsum(per_line)
    total = float(cum[-1]) if cum.size else 0.0
    edges: list[int] = []
    acc = 0.0
    for s in shares[:-1]:
        acc += s
        edges.append(int(np.searchsorted(cum, acc * total, side="left")) + 1)
    edges.append(int(per_line.size))
    return edges


def strip_owner(task: FleetTask, vertical: bool, order: list[int]) -> np.ndarray:
    """``owner`` with band b (west to east, or south to north) given to drone ``order[b]``."""
    speeds = [task.drones[i].speed_m_s for i in order]
    shares = [s / sum(speeds) for s in speeds]
    edges = band_edges(task, 0 if vertical else 1, shares)
    owner = np.full(task.fly.shape, NO_OWNER, dtype=np.int64)
    lo = 0
    for b, hi in enumerate(edges):
        if vertical:
            owner[:, lo:hi][task.fly[:, lo:hi]] = order[b]
        else:
            owner[lo:hi, :][task.fly[lo:hi, :]] = order[b]
        lo = hi
    return owner


def coordinate_order(task: FleetTask, vertical: bool) -> list[int]:
    """Drones sorted by their start's x (vertical bands) or y: the simple baseline's assignment."""
    k = 0 if vertical else 1
    return sorted(range(len(task.drones)), key=lambda i: (task.drones[i].start[k], i))


def best_order(task: FleetTask, vertical: bool) -> list[int]:
    """The assignment of bands to drones that minimises the largest (time to reach the band's
    nearest cell to cover + the band's cells to cover at the drone's speed)."""
    n = len(task.drones)
    if n > MAX_PERMUTE:
        return coordinate_order(task, vertical)
    base = strip_owner(task, vertical, list(range(n)))
    res = task.grid.resolution
    cost = np.zeros((n, n))  # drone i on band of drone b (bands named by the identity order)
    for b in range(n):
        band = task.need & (base == b)
        cells = int(band.sum())
        for i, d in enumerate(task.drones):
            dist = task.distances(d.start)
            reach = dist[band & (dist >= 0)]
            far = float(reach.min()) if reach.size else 0.0
            cost[i, b] = (far + cells) * res / d.speed_m_s
    best = min(itertools.permutations(range(n)), key=lambda p: (max(cost[p[b], b] for b in range(n)), p))
    return list(best)
