"""A split cut from one covering walk: the shortest walk one drone would fly over every cell to
cover, cut into N consecutive pieces, each piece one drone's part.

A single drone's covering walk is near the minimum (``grounded``), and its consecutive pieces
are compact and follow the obstacles, so pieces of it are good parts: drone d flies to its
piece and along it, about walk / N + the way there. The cut points balance that: a piece's work
(its cells to cover, plus the way from the drone's cell to the piece's nearest cell) at the
drone's speed, with pieces given to drones by the best assignment (every order up to
``MAX_PERMUTE`` drones, else by the walk's order of the drones' nearest cells). Cells of the
field not to cover go to the region of the nearest part (BFS), so regions tile the field.
"""

from __future__ import annotations

import itertools
from collections import deque

import numpy as np

from skypilot.fleet.partition import NO_OWNER
from skypilot.fleet.task import FleetTask
from skypilot.fleet.walk import WalkEffort, plan_walk
from skypilot.grid import Cell

MAX_PERMUTE = 6


def tour_owner(task: FleetTask, effort: WalkEffort) -> np.ndarray:
    """``owner`` from the covering walk of the first drone, cut into balanced pieces."""
    n = len(task.drones)
    walk = plan_walk(task, 0, task.need, effort)
    order = _first_visits(task, walk.cells)
    if n == 1 or not order:
        return _fill(task, dict.fromkeys(order, 0))
    perms = itertools.permutations(range(n)) if n <= MAX_PERMUTE else [tuple(range(n))]
    best: tuple[float, list[int], tuple[int, ...]] | None = None
    for perm in perms:
        cuts, cost = _cuts(task, order, perm)
        if best is None or cost < best[0]:
            best = (cost, cuts, perm)
    assert best is not None
    _, cuts, perm = best
    owned: dict[Cell, int] = {}
    lo = 0
    for b, hi in enumerate(cuts):
        for c in order[lo:hi]:
            owned[c] = perm[b]
        lo = hi
    return _fill(task, owned)


def _first_visits(task: FleetTask, cells: list[Cell]) -> list[Cell]:
    seen: set[Cell] = set()
    out = []
    for c in cells:
        if task.need[c[1], c[0]] and c not in seen:
            seen.add(c)
            out.append(c)
    return out


def _cuts(task: FleetTask, order: list[Cell], perm: tuple[int, ...]) -> tuple[list[int], float]:
    """Piece ends (indices into ``order``) giving piece b to drone perm[b], greedily balanced on
    (way to the piece's first cell + its cells) / speed, and the largest such time."""
    res = task.grid.resolution
    n = len(perm)
    rates = [task.drones[i].speed_m_s / res for i in perm]
    target = len(order) / sum(rates)  # seconds if the work were shared by speed, ignoring the way there
    cuts: list[int] = []
    lo = 0
    worst = 0.0
    for b in range(n):
        dist = task.distances(task.drones[perm[b]].start)
        x, y = order[lo] if lo < len(order) else order[-1]
        way = max(0, int(dist[y, x]))
        if b == n - 1:
            hi = len(order)
        else:
            hi = min(len(order), lo + max(0, round((target - way / rates[b]) * rates[b])))
        worst = max(worst, (way + hi - lo) / rates[b])
        cuts.append(hi)
        lo = hi
    return cuts, worst


def _fill(task: FleetTask, owned: dict[Cell, int]) -> np.ndarray:
    """Region of every flyable cell: its part's owner, others by BFS from the parts."""
    owner = np.full(task.fly.shape, NO_OWNER, dtype=np.int64)
    q: deque[Cell] = deque()
    for (x, y), i in owned.items():
        owner[y, x] = i
        q.append((x, y))
    H, W = task.fly.shape
    while q:
        x, y = q.popleft()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < W and 0 <= ny < H and task.fly[ny, nx] and owner[ny, nx] == NO_OWNER:
                owner[ny, nx] = owner[y, x]
                q.append((nx, ny))
    return owner
