"""Walk construction for the covering walks: long revisit-free paths by rotation-extension
(with detours inserted), a segment walk over the closure, and the hub walk that joins
revisit-free paths by the fewest-revisit transits. Used by ``grounded`` (c2 > 0 walks) and as
the Python search behind ``long_walk``."""

from __future__ import annotations

import numpy as np


def _region_value(adj: list[list[int]], left: list[bool], u: int) -> tuple[int, int]:
    """Cells a revisit-free path entering ``u`` could still reach (u's unvisited region), minus
    the dead ends it must lose (a path can end in only one of them); and u's way-on count."""
    seen = {u}
    stack = [u]
    dead = 0
    while stack:
        c = stack.pop()
        ways = 0
        for j in adj[c]:
            if left[j] or j == u:
                ways += 1
                if j not in seen:
                    seen.add(j)
                    stack.append(j)
        if c != u and ways <= 1:
            dead += 1
    onward = sum(1 for j in adj[u] if left[j])
    return len(seen) - max(0, dead - 1), onward


def long_simple_path(adj: list[list[int]], left: list[bool], start: int, rng: np.random.Generator, max_rotations: int | None = None, detours: bool = True) -> list[int]:
    """A long revisit-free path from ``start`` over cells still ``left`` (marks them used).
    Each step enters the neighbour whose remaining region is worth most (never strand the
    bigger part of the field), ties to the one with fewest ways on (Warnsdorff: hug walls).
    When stuck, a Posa rotation (reverse the tail after a neighbour of the end) makes a new
    end that can go on; the start stays put."""
    path = [start]
    pos = {start: 0}
    left[start] = False
    rotations = 0
    limit = 2 * len(adj) if max_rotations is None else max_rotations
    while True:
        cur = path[-1]
        best, best_key = -1, None
        for u in adj[cur]:
            if not left[u]:
                continue
            value, onward = _region_value(adj, left, u)
            key = (-value, onward, rng.random())
            if best_key is None or key < best_key:
                best, best_key = u, key
        if best >= 0:
            left[best] = False
            pos[best] = len(path)
            path.append(best)
            continue
        if rotations >= limit:
            return insert_detours(adj, left, path, rng) if detours else path
        # rotate: end - w edge closes a loop; cut after w, the old w+1 becomes the end
        options = []
        for w in adj[cur]:
            i = pos.get(w)
            if i is None or i >= len(path) - 2:
                continue
            new_end = path[i + 1]
            ways = [u for u in adj[new_end] if left[u]]
            if ways:
                options.append((max(_region_value(adj, left, u)[0] for u in ways), rng.random(), i))
        if not options:
            return insert_detours(adj, left, path, rng) if detours else path
        _, _, i = max(options)
        path[i + 1 :] = path[i + 1 :][::-1]
        for k in range(i + 1, len(path)):
            pos[path[k]] = k
        rotations += 1


def insert_detours(adj: list[list[int]], left: list[bool], path: list[int], rng: np.random.Generator | None = None) -> list[int]:
    """Lengthen a revisit-free path in place of its edges: an edge (a, b) with two unvisited
    cells u ~ a, w ~ b, u ~ w beside it (a 2 x 2 square) becomes a -> u -> w -> b; then the end
    extends into unvisited neighbours (fewest ways on first). Repeats until nothing fits.
    Marks the cells it adds as used."""
    grown = True
    while grown:
        grown = False
        out = [path[0]]
        for b in path[1:]:
            a = out[-1]
            ins = None
            for u in adj[a]:
                if not left[u]:
                    continue
                for w in adj[u]:
                    if left[w] and w != u and b in adj[w]:
                        ins = (u, w)
                        break
                if ins:
                    break
            if ins is not None:
                u, w = ins
                left[u] = left[w] = False
                out += [u, w]
                grown = True
            out.append(b)
        path = out
        while True:  # extend the end
            ways = [u for u in adj[path[-1]] if left[u]]
            if not ways:
                break
            u = min(ways, key=lambda x: (sum(1 for y in adj[x] if left[y]), rng.random() if rng is not None else 0.0))
            left[u] = False
            path.append(u)
            grown = True
    return path


def segment_walk(adj: list[list[int]], D: np.ndarray, m: int, rng: np.random.Generator) -> list[int]:
    """Cover everything as long revisit-free paths joined by the shortest transits: the first
    path (from the drone) is as long as it gets, so the walk's early prefixes have almost no
    duplicates. Returns a local-id order (start first)."""
    left = [True] * m
    order = long_simple_path(adj, left, 0, rng)
    while True:
        rest = [i for i in range(m) if left[i]]
        if not rest:
            return order
        cur = order[-1]
        dist = D[cur, rest]
        near = [rest[i] for i in np.flatnonzero(dist == dist.min())]
        # among the nearest, start where the most can be covered without revisits
        nxt = max(near, key=lambda u: (_region_value(adj, left, u)[0], -len([j for j in adj[u] if left[j]])))
        order += long_simple_path(adj, left, nxt, rng)


def hub_walk(adj: list[list[int]], m: int, rng: np.random.Generator) -> list[int] | None:
    """Like ``segment_walk`` but DR-aware: DR counts distinct cells visited twice, so each
    transit to the next revisit-free path takes the route that makes the fewest NEW revisited
    cells (cells already revisited are free to cross again). Returns the explicit walk in local
    ids (start first, consecutive cells adjacent), or None if a cell is not reachable through
    the walk's own cells (then the closure's transits are used instead)."""
    import heapq

    left = [True] * m
    count = [0] * m
    walk = long_simple_path(adj, left, 0, rng)
    for c in walk:
        count[c] += 1
    while True:
        if not any(left):
            return walk
        cur = walk[-1]
        # Dijkstra on (new revisited cells, steps) over visited cells
        best: dict[int, tuple[int, int]] = {cur: (0, 0)}
        parent: dict[int, int] = {}
        heap = [(0, 0, cur)]
        found: list[tuple[int, int, int, int]] = []  # (cost, steps, target, via)
        limit: tuple[int, int] | None = None
        while heap:
            cost, steps, x = heapq.heappop(heap)
            if best.get(x, (1 << 30, 0)) < (cost, steps):
                continue
            if limit is not None and (cost, steps + 1) > limit:
                break
            for u in adj[x]:
                if left[u]:
                    key = (cost, steps + 1)
                    if limit is None or key < limit:
                        limit, found = key, []
                    if key == limit:
                        found.append((cost, steps + 1, u, x))
                elif u != cur:
                    nk = (cost + (1 if count[u] == 1 else 0), steps + 1)
                    if nk < best.get(u, (1 << 30, 0)):
                        best[u] = nk
                        parent[u] = x
                        heapq.heappush(heap, (nk[0], nk[1], u))
        if not found:
            return None
        _, _, target, via = max(found, key=lambda f: (_region_value(adj, left, f[2])[0], rng.random()))
        legs = []
        x = via
        while x != cur:
            legs.append(x)
            x = parent[x]
        legs.reverse()
        for x in legs:
            count[x] += 1
        walk += legs
        seg = long_simple_path(adj, left, target, rng)
        for c in seg:
            count[c] += 1
        walk += seg
