"""Pendant trees: the cells of a field that hang off the rest by one edge.

Peel cells with one flyable neighbour until none is left: what is peeled is a forest of dead-end
corridors and their branches, each tree attached to one cell of the core (the rest). A covering
walk must enter such a tree through its attachment cell and leave it the same way, so it flies
every needed edge of it twice: one excursion from the attachment cell (a depth-first tour) is the
cheapest way, 2 moves a cell, whatever the rest of the walk does. The cold large-field search
therefore covers only the core and the excursions are spliced in afterwards, at the first visit of
their attachment cell; a walk that ends in its last excursion drops the way back.

Why: on scattered 30 % fields 11-13 % of the cells hang in such trees and more than half of a
walk's transits lead out of dead ends; the search spent its kicks there for nothing. Measured at a
fixed effort (64 x 64 scattered 30 %, the bench's 3 fields x 4 seeds, 7,500 kicks for the whole
field against the same kicks per cell for the core): +1.06 % -> +0.77 % over LKH-3.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from skypilot.grid import MOVES, Cell


@dataclass(frozen=True)
class Peeling:
    """A field peeled down to its core (flat indices y * W + x)."""

    alive: np.ndarray  # bool: the core (cells never peeled)
    parent: np.ndarray  # int64: the cell a peeled cell hung from when it was peeled (-1: not peeled)
    order: list[int]  # peeled cells, each after every cell of its subtree


def peel(fly: np.ndarray, keep: int | None = None) -> Peeling:
    """Peel cells with one flyable neighbour left until none is (``keep``, a flat index, never;
    a field that is one tree keeps one cell). Also the bench's pendant lower bound."""
    H, W = fly.shape
    flat = fly.ravel()
    n = int(flat.sum())
    pad = np.pad(fly, 1)
    deg = (pad[2:, 1:-1].astype(np.int64) + pad[:-2, 1:-1] + pad[1:-1, 2:] + pad[1:-1, :-2]).ravel() * flat
    alive = flat.copy()
    parent = np.full(H * W, -1, dtype=np.int64)
    order: list[int] = []
    stack = [int(c) for c in np.flatnonzero(deg == 1) if c != keep]
    while stack and len(order) < n - 1:
        v = stack.pop()
        if not alive[v] or deg[v] != 1 or v == keep:
            continue
        alive[v] = False
        order.append(v)
        for u in _neighbours(v, W, H):
            if alive[u]:  # its one neighbour left
                parent[v] = u
                deg[u] -= 1
                if deg[u] == 1 and u != keep:
                    stack.append(u)
    return Peeling(alive, parent, order)


@dataclass(frozen=True)
class PendantTrees:
    """The core a search covers, and the excursions that cover the trees."""

    core_need: np.ndarray  # H x W bool: cells the core walk must visit (the start excluded)
    excursions: dict[int, list[int]] = field(default_factory=dict)  # attachment (flat y * W + x) -> its tour, back at it
    cells: int = 0  # tree cells the excursions fly to (needed, or on the way to a needed one)

    def splice(self, start: Cell, walk: np.ndarray, width: int, covered: np.ndarray) -> np.ndarray:
        """The core ``walk`` (flat cells, the start excluded) with every excursion flown at the
        first visit of its attachment cell; moves at the end that cover nothing new (``covered``:
        H x W, what was covered before the walk) are dropped."""
        pending = dict(self.excursions)
        out: list[int] = []
        s = start[1] * width + start[0]
        out += pending.pop(s, [])
        for c in walk.tolist():
            out.append(c)
            out += pending.pop(c, [])
        if pending:  # the search covers every attachment it was asked to; never fly less than asked
            raise RuntimeError(f"core walk missed {len(pending)} attachment cell(s)")
        return _drop_tail(np.asarray(out, dtype=np.int32), s, covered.ravel())


KEEP_DEEPEST = 3  # the way into the deepest trees stays in the core: a walk may end at the far end
# of one (the kernel's walk ends anywhere) and save its way back; spliced excursions always come
# back, and on 100 x 100 blocks 30 % a field with a long dead-end corridor cost 90 moves more without it


def pendant_trees(fly: np.ndarray, need: np.ndarray, start: Cell, keep_deepest: int = KEEP_DEEPEST) -> PendantTrees:
    """Peel ``fly`` (H x W bool, the start's connected flyable cells) down to its core; the start
    is never peeled. ``need``: cells still to cover. Trees without a needed cell get no excursion;
    the ``keep_deepest`` deepest trees stay in the core (the walk may end in one)."""
    H, W = fly.shape
    s = start[1] * W + start[0]
    peeled = peel(fly, keep=s)
    alive = peeled.alive
    needf = need.ravel()
    depth: dict[int, int] = {}  # the deepest needed cell below a tree cell, in moves
    kids: dict[int, list[int]] = {}  # a cell's branches with a needed cell
    for v in peeled.order:  # leaves first
        if needf[v] or v in kids:
            u = int(peeled.parent[v])
            depth[u] = max(depth.get(u, 0), depth.get(v, 0) + 1)
            kids.setdefault(u, []).append(v)
    _keep_deepest(kids, depth, alive, keep_deepest)
    core_need = (alive & needf).copy()
    excursions: dict[int, list[int]] = {}
    for u in kids:
        if alive[u]:  # a core cell with needed trees: the core walk must come by
            excursions[u] = _tour(u, kids, depth)
            core_need[u] = True
    core_need[s] = False
    return PendantTrees(core_need.reshape(H, W), excursions, sum(len(t) for t in excursions.values()) // 2)


def _keep_deepest(kids: dict[int, list[int]], depth: dict[int, int], alive: np.ndarray, k: int) -> None:
    """Put the way to the far end of the ``k`` deepest needed trees back into the core (the walk
    may end there); their side branches stay excursions, from the cells of that way."""
    roots = sorted(((depth.get(v, 0) + 1, v, u) for u, vs in kids.items() if alive[u] for v in vs), reverse=True)[:k]
    for _, v, u in roots:  # disjoint subtrees of core cells
        kids[u].remove(v)
        if not kids[u]:
            del kids[u]
        c = v
        while True:
            alive[c] = True
            below = kids.get(c, [])
            if not below:
                break
            nxt = max(below, key=lambda x: depth.get(x, 0))
            below.remove(nxt)
            if not below:
                del kids[c]
            c = nxt


def _neighbours(c: int, W: int, H: int) -> list[int]:
    x, y = c % W, c // W
    return [(y + dy) * W + x + dx for dx, dy in MOVES if 0 <= x + dx < W and 0 <= y + dy < H]


def _tour(root: int, kids: dict[int, list[int]], depth: dict[int, int]) -> list[int]:
    """Depth-first tour of ``root``'s needed subtrees, back at ``root``; the deepest branch last
    (a walk that ends here drops its longest way back)."""
    def branches(v: int) -> list[int]:
        return sorted(kids.get(v, []), key=lambda k: depth.get(k, 0))

    out: list[int] = []
    stack = [(root, iter(branches(root)))]
    while stack:
        node, it = stack[-1]
        nxt = next(it, None)
        if nxt is None:
            stack.pop()
            if stack:
                out.append(stack[-1][0])  # back up to the parent
        else:
            out.append(nxt)
            stack.append((nxt, iter(branches(nxt))))
    return out


def _drop_tail(walk: np.ndarray, start: int, covered: np.ndarray) -> np.ndarray:
    """``walk`` without its trailing moves onto cells covered before (by ``covered``, the start or
    the walk itself)."""
    if len(walk) == 0:
        return walk
    seen = covered.copy()
    seen[start] = True
    first_new = np.zeros(len(walk), dtype=bool)
    for i, c in enumerate(walk.tolist()):
        if not seen[c]:
            seen[c] = True
            first_new[i] = True
    last = int(np.flatnonzero(first_new)[-1]) + 1 if first_new.any() else 0
    return walk[:last]
