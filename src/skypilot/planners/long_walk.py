"""Longest walks with few revisited cells, for the grounded planner's c2 > 0 trade-off.

The paper's DR counts DISTINCT cells visited more than once, so a walk that visits every cell
once except k "hub" cells costs k revisited cells however often the hubs are crossed. Such a
walk is a simple path from the start in the graph where each hub h gets a copy (with h's
neighbours, enterable only after h): the C kernel (src/skypilot/native/paths.c, branch and
bound over biconnected blocks and colour classes, restarts with doubling node limits) finds
the longest such path; this module picks the hubs.

``long_walks`` returns, per k = 0 .. kmax, the longest walk found with at most k revisited
cells, within a time budget. Hubs for k = 1: every cell, the most promising first (a quick
probe of each, then deeper searches that only look for paths longer than the best so far, so
hopeless hubs are cut off by the bound at once); for k = 2: pairs from the best single hubs.
Under a DR budget (``need``) ``budget_walks`` searches instead: only walks long enough to fit,
hubs by their neighbours off the best revisit-free walk, hinted, no probe round.
Without the native library (or with SKYPILOT_NATIVE=0) ``long_walks`` returns None and the
planner uses its Python search (rotation-extension paths, ``walks.long_simple_path``).
"""

from __future__ import annotations

import ctypes
import time
from collections.abc import Collection, Sequence
from dataclasses import dataclass

import numpy as np

from skypilot import native
from skypilot.errors import RefusedInputError

_c_int_p = ctypes.POINTER(ctypes.c_int)
_c_ll_p = ctypes.POINTER(ctypes.c_longlong)
_LONGEST_ARGS = [ctypes.c_int, _c_int_p, _c_int_p, _c_int_p, _c_int_p, _c_int_p, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                 ctypes.c_longlong, ctypes.c_longlong, ctypes.c_double, ctypes.c_ulonglong, _c_int_p, ctypes.c_int, _c_int_p, _c_int_p, _c_int_p, _c_ll_p]
_ROOT_BOUND_ARGS = [ctypes.c_int, _c_int_p, _c_int_p, _c_int_p, _c_int_p, ctypes.c_int, ctypes.c_int]


def _longest():  # -> the C function, or None without the library
    return native.function("sp_paths_longest", ctypes.c_int, _LONGEST_ARGS)


def _root_bound():
    return native.function("sp_paths_root_bound", ctypes.c_int, _ROOT_BOUND_ARGS)


def available() -> bool:
    return _longest() is not None and _root_bound() is not None


def _ptr(a: np.ndarray) -> ctypes._Pointer:
    return a.ctypes.data_as(_c_int_p)


@dataclass
class Graph:
    """A simple graph in CSR form with the kernel's per-node data (local ids)."""

    off: np.ndarray
    nbr: np.ndarray
    color: np.ndarray
    weight: np.ndarray
    prereq: np.ndarray
    origin: np.ndarray  # node -> the cell (base node) it stands for (a hub copy -> its hub)

    @property
    def n(self) -> int:
        return len(self.color)


def build_graph(adj: Sequence[Sequence[int]], color: Sequence[int], hubs: Sequence[int] = (), copies: int | Sequence[int] = 1) -> Graph:
    """The graph of ``adj`` where each hub gets ``copies`` copies (one count for all, or one
    per hub): copy i of h has h's neighbours (and the other hubs' copies beside h), weight 0
    and may be entered only after copy i - 1 (h itself for the first), so h is visited up to
    copies + 1 times."""
    m = len(adj)
    nb = [list(a) for a in adj]
    col = list(color)
    weight = [1] * m
    prereq = [-1] * m
    origin = list(range(m))
    per = [copies] * len(hubs) if isinstance(copies, int) else list(copies)
    for h, ncopy in zip(hubs, per):
        prev = h
        around = list(nb[h])  # h's neighbours, copies of earlier hubs included
        for _ in range(ncopy):
            c = len(nb)
            nb.append(list(around))
            for j in around:
                nb[j].append(c)
            col.append(col[h])
            weight.append(0)
            prereq.append(prev)
            origin.append(h)
            prev = c
    off = np.zeros(len(nb) + 1, dtype=np.intc)
    off[1:] = np.cumsum([len(a) for a in nb])
    flat = np.fromiter((j for a in nb for j in a), dtype=np.intc, count=int(off[-1]))
    return Graph(off, flat, np.asarray(col, dtype=np.intc), np.asarray(weight, dtype=np.intc), np.asarray(prereq, dtype=np.intc), np.asarray(origin, dtype=np.int64))


@dataclass
class PathResult:
    weight: int  # distinct cells on the path (start included); ``lower`` when nothing better found
    path: list[int]  # base node ids (hub copies mapped to their hub), start first; [] if none better
    proved: bool  # no path of larger weight exists (than ``path``, or than ``lower``)
    nodes: int  # search nodes spent


@dataclass
class Effort:
    """What a search may still spend: wall-clock seconds (``nodes`` None: the planner's time
    budget decides) or a fixed number of kernel search nodes (reproducible results: the clock
    is then only a safety cap, and ``capped`` says whether it ever cut the search)."""

    end: float  # perf_counter deadline (node mode: the safety cap)
    nodes: int | None = None  # node budget (None: time decides)
    used: int = 0
    capped: bool = False

    @classmethod
    def start(cls, seconds: float, nodes: int | None = None) -> Effort:
        if nodes is not None and nodes < 1:
            raise RefusedInputError(f"search effort must be at least 1 node, got {nodes}")
        return cls(time.perf_counter() + max(seconds, 0.0), nodes)

    def left_s(self) -> float:
        return max(0.0, self.end - time.perf_counter())

    def over(self) -> bool:
        if self.nodes is not None and self.used >= self.nodes:
            return True
        if time.perf_counter() > self.end:
            self.capped = self.capped or self.nodes is not None
            return True
        return False

    def limit(self, n: int) -> int:
        """A call's node limit: ``n``, or less where the node budget has less left."""
        return n if self.nodes is None else max(1, min(n, self.nodes - self.used))

    def charge(self, r: PathResult) -> PathResult:
        self.used += r.nodes
        if self.nodes is not None and time.perf_counter() > self.end:
            self.capped = True  # the clock, not the node budget, may have ended that call
        return r

    def part(self, share: float) -> Effort:
        """A phase's share of what is left (time mode: of the seconds left; node mode: of
        the nodes left, under the same cap). Give its spending back with ``absorb``."""
        if self.nodes is None:
            return Effort(time.perf_counter() + share * self.left_s())
        return Effort(self.end, max(1, int(share * max(0, self.nodes - self.used))))

    def absorb(self, child: Effort) -> None:
        self.used += child.used
        self.capped = self.capped or child.capped


def longest_path(g: Graph, start: int, lower: int = 0, first_limit: int = 256, max_nodes: int = 1 << 40, time_s: float = 0.05, seed: int = 0,
                 bipartite: bool = True, hint: Sequence[int] | None = None) -> PathResult:
    """Longest simple path (by weight) from ``start`` in ``g``, only if heavier than ``lower``.
    ``hint``: a walk (base ids) whose steps the search tries first."""
    longest = _longest()
    if longest is None:
        raise RuntimeError("native path kernel not available")
    out = np.zeros(g.n, dtype=np.intc)
    out_len = ctypes.c_int(0)
    proved = ctypes.c_int(0)
    nodes = ctypes.c_longlong(0)
    h = np.asarray(hint if hint is not None else [], dtype=np.intc)
    w = longest(g.n, _ptr(g.off), _ptr(g.nbr), _ptr(g.color), _ptr(g.weight), _ptr(g.prereq), int(bipartite), int(start), int(lower),
                             int(first_limit), int(max_nodes), float(max(time_s, 0.0)), int(seed) & ((1 << 64) - 1), _ptr(h) if len(h) else None, len(h), _ptr(out),
                             ctypes.byref(out_len), ctypes.byref(proved), ctypes.byref(nodes))
    if w < 0:
        raise RefusedInputError("bad graph for the native path kernel (degree over 32 or bad start)")
    path = g.origin[out[: out_len.value]].tolist()
    return PathResult(int(w), path, bool(proved.value), int(nodes.value))


def root_bound(g: Graph, start: int, bipartite: bool = True) -> int:
    """Upper bound on the weight of any simple path from ``start`` (start included)."""
    bound = _root_bound()
    if bound is None:
        raise RuntimeError("native path kernel not available")
    return int(bound(g.n, _ptr(g.off), _ptr(g.nbr), _ptr(g.color), _ptr(g.weight), int(bipartite), int(start)))


@dataclass
class LongWalk:
    hubs: int  # k: revisited cells allowed (the walk may use fewer)
    walk: list[int]  # local ids, start first, consecutive ids adjacent
    covered: int  # distinct cells (start included)
    proved: bool  # no walk with <= k revisited cells covers more (for k >= 1: among the hubs tried)


def long_walks(adj: Sequence[Sequence[int]], color: Sequence[int], start: int, kmax: int, budget_s: float, seed: int = 0,
               copies: int = 1, pair_hubs: int = 6, effort: Effort | None = None, need: Sequence[int] | None = None) -> list[LongWalk] | None:
    """Per k = 0 .. kmax, the longest walk found from ``start`` that revisits at most k
    distinct cells (each hub up to ``copies`` + 1 times), within ``budget_s`` seconds in all
    (or within ``effort``: a node budget makes the result reproducible); None without the
    native kernel. The budget is split: k = 0 first (a third), then k = 1 over all hubs, then
    k = 2 over pairs of the ``pair_hubs`` best single hubs.

    ``need`` (a DR budget; per k, the fewest cells a walk with k revisited cells must cover
    to fit it): the search of ``budget_walks`` instead, which looks only for walks that fit."""
    if not available():
        return None
    eff = effort if effort is not None else Effort.start(budget_s)
    if need is not None and kmax >= 1:
        return _carry(budget_walks(adj, color, start, min(kmax, 2), need, eff, seed, copies, pair_hubs), kmax)
    m = len(adj)
    g0 = build_graph(adj, color)
    total = m
    phases = 1 + min(kmax, 2)
    e0 = eff.part(1 / phases)
    r0 = e0.charge(longest_path(g0, start, max_nodes=e0.limit(1 << 40), time_s=e0.left_s(), seed=seed))
    eff.absorb(e0)
    out = [LongWalk(0, r0.path, r0.weight, r0.proved)]
    if kmax < 1 or m < 3:
        while len(out) <= kmax:
            out.append(LongWalk(len(out), out[-1].walk, out[-1].covered, out[-1].proved))
        return out
    # k = 1: probe each hub briefly (its best path seeds the ranking), then search the most
    # promising hubs for anything longer than the best so far
    e1 = eff.part(1 / 2 if kmax >= 2 else 1.0)
    best = out[0]
    best_w = best.covered
    graphs: dict[int, Graph] = {}
    probe: list[tuple[int, int, int]] = []  # (-weight found, -root bound, hub)
    rng = np.random.default_rng(seed)
    order = rng.permutation(m).tolist()
    for h in order:
        if e1.over() or best_w >= total:
            break
        g = build_graph(adj, color, [h], copies)
        graphs[h] = g
        rb = root_bound(g, start)
        if rb <= best_w:
            continue
        r = e1.charge(longest_path(g, start, lower=best_w, first_limit=64, max_nodes=e1.limit(256), time_s=e1.left_s(), seed=seed + h))
        if r.path:
            best_w = r.weight
            best = LongWalk(1, r.path, r.weight, False)
        probe.append((-r.weight if r.path else 0, -rb, h))
    probe.sort()
    proved_all = len(graphs) == m
    best_w, found, pending = _deepen_hubs(graphs, [h for _, _, h in probe], start, best_w, best, total, e1, seed)
    best = found or best
    eff.absorb(e1)
    k1 = LongWalk(1, best.walk, best.covered, proved_all and not pending)
    out.append(k1)
    # k = 2: pairs of the best single hubs
    if kmax >= 2:
        e2 = eff.part(1.0)
        ranked = list(dict.fromkeys([h for _, _, h in probe] + order))  # probed hubs first, then every cell
        out.append(_pair_search(adj, color, start, copies, k1, ranked, [h for _, _, h in probe[:pair_hubs]], k1.covered, e2, seed))
        eff.absorb(e2)
    return _carry(out, kmax)


def _deepen_hubs(graphs: dict[int, Graph], pending: list[int], start: int, best_w: int, best: LongWalk | None,
                 cap: int, eff: Effort, seed: int, hint_base: LongWalk | None = None) -> tuple[int, LongWalk | None, list[int]]:
    """Rounds over the hubs still open, 1,024 nodes each and 4 x more every round, until the
    effort is spent or a walk covers ``cap``: the best weight and one-hub walk found, and the
    hubs left unproved. ``hint_base``: hint each search with the best walk so far (else none)."""
    limit = 1024
    while pending and not eff.over() and best_w < cap:
        nxt = []
        for i, h in enumerate(pending):
            if eff.over():
                nxt.extend(pending[i:])
                break
            hint = None if hint_base is None else (best or hint_base).walk
            r = eff.charge(longest_path(graphs[h], start, lower=best_w, first_limit=limit // 4, max_nodes=eff.limit(limit),
                                        time_s=eff.left_s(), seed=seed + 7 * h + limit, hint=hint))
            if r.path:
                best_w = r.weight
                best = LongWalk(1, r.path, r.weight, False)
            if not r.proved:
                nxt.append(h)
        pending = nxt
        limit *= 4
    return best_w, best, pending


def _carry(out: list[LongWalk], kmax: int) -> list[LongWalk]:
    """``out`` padded to k = 0 .. kmax: a larger k may reuse the walk of the one below."""
    while len(out) <= kmax:
        out.append(LongWalk(len(out), out[-1].walk, out[-1].covered, False))
    return out


def _pair_search(adj: Sequence[Sequence[int]], color: Sequence[int], start: int, copies: int, k1: LongWalk, ranked: Sequence[int],
                 top: Sequence[int], lower: int, eff: Effort, seed: int) -> LongWalk:
    """The longest walk found with two hubs, covering more than ``lower`` (else ``k1``): the
    best k = 1 walk's hub with every cell (in ``ranked`` order), then pairs of the ``top``
    hubs, by deepening node limits."""
    best2 = k1
    best_w = max(lower, k1.covered)
    pairs = [(a, b) for i, a in enumerate(top) for b in top[i + 1 :]]
    # first: the best k = 1 walk's hub with every other cell (the exact k = 2 optimum pairs
    # it far more often than two of the best single hubs: scattered dense seed 0, short of
    # the optimum on 12 maps of 50 instead of 20)
    h1 = sorted(revisited(k1.walk))
    if h1:
        ext = [(min(h1[0], x), max(h1[0], x)) for x in ranked if x != h1[0]]
        pairs = ext + [p for p in pairs if p not in set(ext)]
    limit = 512
    while pairs and not eff.over() and best_w < len(adj):
        nxt2 = []
        for a, b in pairs:
            if eff.over():
                break
            g = build_graph(adj, color, [a, b], copies)
            if root_bound(g, start) <= best_w:
                continue  # no walk through these two hubs can cover more
            r = eff.charge(longest_path(g, start, lower=best_w, first_limit=limit // 4, max_nodes=eff.limit(limit), time_s=eff.left_s(),
                                        seed=seed + 31 * a + b + limit))
            if r.path:
                best_w = r.weight
                best2 = LongWalk(2, r.path, r.weight, False)
            if not r.proved:
                nxt2.append((a, b))
        pairs = nxt2
        limit *= 4
    return LongWalk(2, best2.walk, best2.covered, False)


def _hub_search(adj: Sequence[Sequence[int]], color: Sequence[int], start: int, copies: int, base: LongWalk, lower: int, eff: Effort,
                seed: int) -> tuple[LongWalk | None, list[int], bool]:
    """The longest walk with one hub found covering more than ``lower`` and ``base`` (None if
    none), the hubs in search order, and whether the search closed (no such walk missed).

    The hub of the best k = 1 walk lies on the best revisit-free walk next to cells that walk
    misses (scattered medium seed 0: on 12 of 12 maps where the search fell short), so hubs
    are searched by their neighbours off ``base``, then by root bound, each search hinted by
    the best walk so far; the hubs left open get 4 x the nodes next round. No probe round:
    probing 80 hubs at 256 nodes spent the whole k = 1 share of a 40,000-node plan."""
    m = len(adj)
    best_w = max(lower, base.covered)
    on = set(base.walk)
    order = np.random.default_rng(seed).permutation(m).tolist()  # reproducible random ties
    graphs: dict[int, Graph] = {}
    keyed = []
    for rank, h in enumerate(order):
        g = build_graph(adj, color, [h], copies)
        rb = root_bound(g, start)
        if rb <= best_w:
            continue  # no walk through this hub covers more
        graphs[h] = g
        keyed.append((-sum(1 for j in adj[h] if j not in on), -rb, rank, h))
    keyed.sort()
    ranked = [h for *_, h in keyed]
    best_w, found, pending = _deepen_hubs(graphs, list(ranked), start, best_w, None, m, eff, seed, hint_base=base)
    return found, ranked + [h for h in order if h not in graphs], not pending and best_w >= lower


def budget_walks(adj: Sequence[Sequence[int]], color: Sequence[int], start: int, kmax: int, need: Sequence[int], eff: Effort, seed: int = 0,
                 copies: int = 1, pair_hubs: int = 6) -> list[LongWalk]:
    """Per k = 0 .. kmax (1 or 2), the longest walk found with at most k revisited cells, where
    a walk with k >= 1 is searched for only if it covers at least ``need[k]`` cells (fits the
    DR budget; shorter ones are useless to the planner, so the bound cuts them at once).

    Effort: k = 0 half (a third for kmax 2), then k = 1 (``_hub_search``), then k = 2
    (``_pair_search``) the rest; if no walk with a revisit fits (blocks dense at 1.5 %: a
    one-revisit walk must cover 67 of 70 cells), what is left deepens the k = 0 search, hinted
    by its walk. Measured on scattered medium seed 0 (40,000 nodes): 89.25 % mean k = 1 CR
    against 88.97-89.10 % for ``long_walks`` (seeds 1-3), the proved optimum 89.78 %."""
    m = len(adj)
    g0 = build_graph(adj, color)
    e0 = eff.part(1 / 2 if kmax == 1 else 1 / 3)
    r0 = e0.charge(longest_path(g0, start, max_nodes=e0.limit(1 << 40), time_s=e0.left_s(), seed=seed))
    eff.absorb(e0)
    k0 = LongWalk(0, r0.path, r0.weight, r0.proved)
    if m < 3:
        return _carry([k0], kmax)
    e1 = eff.part(1.0 if kmax == 1 else 1 / 2)
    found, ranked, closed = _hub_search(adj, color, start, copies, k0, max(0, need[1] - 1), e1, seed)
    eff.absorb(e1)
    k1 = LongWalk(1, found.walk, found.covered, closed) if found is not None else LongWalk(1, k0.walk, k0.covered, False)
    out = [k0, k1]
    if kmax >= 2:
        e2 = eff.part(1.0)
        out.append(_pair_search(adj, color, start, copies, k1, ranked, ranked[:pair_hubs], max(k1.covered, need[2] - 1), e2, seed))
        eff.absorb(e2)
    fits = any(w.covered >= need[w.hubs] and w.covered > k0.covered for w in out[1:])
    if not fits and not k0.proved and not eff.over():  # nothing with a revisit fits: the rest is k = 0's
        e = eff.part(1.0)
        r = e.charge(longest_path(g0, start, lower=k0.covered, max_nodes=e.limit(1 << 40), time_s=e.left_s(), seed=seed + 1, hint=k0.walk))
        eff.absorb(e)
        if r.path:
            k0 = LongWalk(0, r.path, r.weight, r.proved)
            out = [k0] + [w if w.covered > k0.covered else LongWalk(w.hubs, k0.walk, k0.covered, False) for w in out[1:]]
        else:
            k0.proved = r.proved
    return out


def revisited(walk: Sequence[int]) -> set[int]:
    """Cells a walk (start first) visits more than once."""
    seen: set[int] = set()
    again: set[int] = set()
    for v in walk:
        (again if v in seen else seen).add(v)
    return again


@dataclass
class Front:
    """Best walk found per number of distinct revisited cells (the CR-DR trade-off per map)."""

    best: dict[int, tuple[int, list[int]]]  # revisited cells -> (distinct cells covered, walk)

    def add(self, walk: list[int]) -> tuple[int, int]:
        r, v = len(revisited(walk)), len(set(walk))
        cur = self.best.get(r)
        if cur is None or v > cur[0]:
            self.best[r] = (v, walk)
        return r, v

    def walks(self) -> list[tuple[int, int, list[int]]]:
        """(revisited, covered, walk), dominated entries (more revisits, no more cells) dropped."""
        out = []
        top = 0
        for r in sorted(self.best):
            v, w = self.best[r]
            if v > top:
                out.append((r, v, w))
                top = v
        return out


def _copies(adj: Sequence[Sequence[int]], h: int, cap: int) -> int:
    return max(1, min(cap, len(adj[h]) - 1))


def hub_front(adj: Sequence[Sequence[int]], color: Sequence[int], start: int, seeds: Sequence[Sequence[int]], deadline: float, front: Front | None = None,
              seed: int = 0, probe_nodes: int = 300, max_copies: int = 3, effort: Effort | None = None) -> Front:
    """The trade-off between covered and revisited cells, from covering walks down: for each
    seed walk, its revisited cells are the hubs; repeatedly drop the hub whose loss costs the
    fewest covered cells (each hub set scored by the longest walk that revisits only those
    hubs: a path in the graph with hub copies), recording the best walk per revisit count,
    until no hubs are left. Repeats with deeper searches (3 x the nodes per hub set) until
    ``deadline`` (or until ``effort``, when given, is spent: a node budget is reproducible)."""
    front = front or Front({})
    if not available():
        return front
    eff = effort if effort is not None else Effort(deadline)
    rng = np.random.default_rng(seed)

    def score(H: Collection[int], nodes: int, hint: list[int]) -> PathResult:
        hs = sorted(H)
        g = build_graph(adj, color, hs, [_copies(adj, h, max_copies) for h in hs])
        return eff.charge(longest_path(g, start, first_limit=max(16, nodes // 4), max_nodes=eff.limit(nodes), time_s=eff.left_s(),
                                       seed=int(rng.integers(1 << 31)), hint=hint))

    def eliminate(walk: Sequence[int], probe: int) -> None:
        front.add(list(walk))
        H = revisited(walk)
        cur_walk = list(walk)
        while H and not eff.over():
            best_h, best_r = None, None
            for h in sorted(H, key=lambda _: rng.random()):
                if eff.over():
                    break
                r = score(H - {h}, probe, cur_walk)
                if r.path:
                    front.add(r.path)
                if best_r is None or r.weight > best_r.weight:
                    best_h, best_r = h, r
            if best_h is None or best_r is None:
                break
            H = H - {best_h}
            r = score(H, 10 * probe, best_r.path or cur_walk)
            cur_walk = r.path if r.weight >= best_r.weight else best_r.path
            front.add(cur_walk)
            H = revisited(cur_walk)

    # rounds while the budget lasts: each with deeper searches per hub set (new random ties)
    probe = probe_nodes
    while seeds and not eff.over():
        before = eff.used
        for walk in seeds:
            eliminate(walk, probe)
        if eff.used == before:  # nothing left to search (seed walks without revisits)
            break
        probe *= 3
    return front
