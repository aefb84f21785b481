"""Open-tour search on a distance matrix: the core of the grounded planner.

A covering walk is an order of cells; its length is the sum of closure distances between
consecutive cells (the shortest Hamiltonian path of the closure = the shortest covering walk).
Node 0 is the drone's cell and stays first; the walk may end anywhere. We build orders greedily
and improve them with 2-opt and Or-opt moves restricted to near neighbours (candidate lists),
vectorised with numpy so a 10 x 10 field takes a few milliseconds, then kick (segment
reversal) and re-improve while the budget lasts (iterated local search).
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

BIG = np.int32(1 << 28)


def with_dummy(dist: np.ndarray) -> np.ndarray:
    """Append a node at distance 0 from all: an open path = a path ending at the dummy."""
    m = dist.shape[0]
    out = np.zeros((m + 1, m + 1), dtype=np.int32)
    out[:m, :m] = dist
    return out


def candidate_lists(dist: np.ndarray, k: int) -> np.ndarray:
    """(m + 1, k) nearest other nodes per node of the dummy-extended matrix (dummy excluded;
    rows padded with the node itself, which the moves treat as 'no candidate')."""
    m = dist.shape[0] - 1
    k = max(1, min(k, m - 1))
    d = dist[:m, :m].astype(np.int64) * (m + 1) + np.arange(m)[None, :] % (m + 1)  # stable tie-break
    np.fill_diagonal(d, np.iinfo(np.int64).max)
    if m - 1 > k:
        idx = np.argpartition(d, k - 1, axis=1)[:, :k]
    else:
        idx = np.argsort(d, axis=1)[:, : m - 1] if m > 1 else np.zeros((m, 0), dtype=np.int64)
    cand = np.empty((m + 1, k), dtype=np.int64)
    cand[:] = np.arange(m + 1)[:, None]
    cand[:m, : idx.shape[1]] = idx
    return cand


def tour_length(order: np.ndarray, dist: np.ndarray) -> int:
    return int(dist[order[:-1], order[1:]].sum())


Move = tuple[int, tuple]  # (delta, move in positions of the current P)
Dist = Callable[[np.ndarray, np.ndarray], np.ndarray]  # vectorised distance lookup


def _best_move(P: np.ndarray, pos: np.ndarray, D: np.ndarray, cand: np.ndarray) -> list[Move]:
    """Improving 2-opt / Or-opt moves for the path P (P[0] fixed, P[-1] the dummy), best few
    of each family, as (delta, move) with positions of the current P.

    Pruning that loses nothing: every added edge costs >= 1, so a move that removes only unit
    edges cannot shorten the walk; an improving move removes at least one transit (an edge of
    length > 1, or the free end). Few transits remain in a good walk, so each call is cheap.
    Variants are stacked into a few array operations (numpy call overhead dominates here)."""
    N = len(P)
    W = D.shape[0]
    Df = D.ravel()

    def d(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return Df[a * W + b]

    edge_len = d(P[:-1], P[1:])  # edge k = (P[k], P[k+1]), k = 0..N-2
    T = np.flatnonzero(edge_len != 1)  # transits and the free end (cost 0 to the dummy)
    if T.size == 0:
        return []
    found = _two_opt_moves(P, edge_len, T, d)  # a few good moves per family, for batch application
    if N < 4:
        return found
    found += _pocket_moves(P, pos, edge_len, T, cand, d)
    found += _short_segment_moves(P, edge_len, T, d)
    return found


def _two_opt_moves(P: np.ndarray, edge_len: np.ndarray, T: np.ndarray, d: Dist) -> list[Move]:
    """2-opt: remove edges k (a transit) and m (any, |k - m| >= 2); add (P[k], P[m]), (P[k+1], P[m+1])."""
    N = len(P)
    m = np.arange(N - 1)
    k = T[:, None]
    ok = np.abs(m[None, :] - k) >= 2
    delta = d(P[k], P[m][None, :]) + d(P[k + 1], P[m + 1][None, :]) - edge_len[k] - edge_len[m][None, :]
    delta = np.where(ok, delta, BIG)
    found: list[Move] = []
    for i in _top(delta):
        r, c = divmod(i, N - 1)
        ka, mm = int(T[r]), c
        found.append((int(delta.flat[i]), ("2opt", min(ka, mm) + 1, max(ka, mm))))
    return found


def _pocket_moves(P: np.ndarray, pos: np.ndarray, edge_len: np.ndarray, T: np.ndarray, cand: np.ndarray, d: Dist) -> list[Move]:
    """Or-opt (a): a segment next to a transit (lengths 1..MAX_SEGMENT) moves next to a
    candidate c of one of its ends; c precedes (k = pos c) or follows (k + 1 = pos c) it."""
    N = len(P)
    Tin = T[T <= N - 3]  # transit edges with a movable node after them
    L = np.arange(MAX_SEGMENT)
    s0 = (Tin + 1)[:, None] + 0 * L  # segments starting right after a transit
    e0 = s0 + L
    Tout = T[T >= 1]
    e1 = Tout[:, None] + 0 * L  # segments ending right before a transit
    s1 = e1 - L
    seg_s = np.concatenate((s0.ravel(), s1.ravel()))
    seg_e = np.concatenate((e0.ravel(), e1.ravel()))
    keep = (seg_s >= 1) & (seg_e <= N - 2)
    seg_s, seg_e = seg_s[keep], seg_e[keep]
    found: list[Move] = []
    if not seg_s.size:
        return found
    ps, pe = P[seg_s], P[seg_e]
    before, after = P[seg_s - 1], P[seg_e + 1]
    gain = edge_len[seg_s - 1] + edge_len[seg_e] - d(before, after)  # (G,)
    ends = np.stack((ps, pe))  # (2, G): end 0 = segment start, 1 = segment end
    Cx = cand[ends]  # (2, G, K)
    pcx = pos[Cx]
    kk = np.stack((pcx, pcx - 1))  # (2 precedes/follows, 2, G, K)
    s4, e4 = seg_s[None, None, :, None], seg_e[None, None, :, None]
    ok = (Cx != ends[..., None])[None] & (kk >= 0) & (kk <= N - 2) & ((kk < s4 - 1) | (kk > e4))
    kc = np.clip(kk, 0, N - 2)
    pk, pk1 = P[kc], P[kc + 1]
    first = np.where(_FIRST_IS_S, ps[None, None, :, None], pe[None, None, :, None])
    last = np.where(_FIRST_IS_S, pe[None, None, :, None], ps[None, None, :, None])
    delta = d(pk, first) + d(last, pk1) - edge_len[kc] - gain[None, None, :, None]
    delta = np.where(ok, delta, BIG)
    for io in _top(delta):
        pi, ei, gi, ci = np.unravel_index(io, delta.shape)
        rev = not bool(_FIRST_IS_S[pi, ei, 0, 0])
        found.append((int(delta.flat[io]), ("oropt", int(seg_s[gi]), int(seg_e[gi]), int(kc[pi, ei, gi, ci]), rev)))
    return found


def _short_segment_moves(P: np.ndarray, edge_len: np.ndarray, T: np.ndarray, d: Dist) -> list[Move]:
    """Or-opt (b): any short segment (1-3 cells) goes into a transit edge k, either way round."""
    N = len(P)
    base = np.arange(1, N - 1)
    ss = np.concatenate([base[: len(base) - L] for L in range(SHORT_SEGMENT)])
    ee = np.concatenate([base[: len(base) - L] + L for L in range(SHORT_SEGMENT)])
    ps, pe = P[ss], P[ee]
    gain = edge_len[ss - 1] + edge_len[ee] - d(P[ss - 1], P[ee + 1])
    k = T[:, None]
    ok = (k < ss[None, :] - 1) | (k > ee[None, :])
    pk, pk1 = P[k], P[k + 1]
    fwd = d(pk, ps[None, :]) + d(pe[None, :], pk1)
    rev_ = d(pk, pe[None, :]) + d(ps[None, :], pk1)
    delta = np.where(ok, np.minimum(fwd, rev_) - edge_len[k] - gain[None, :], BIG)
    found: list[Move] = []
    for io in _top(delta):
        r, c = divmod(io, len(ss))
        is_rev = bool(rev_[r, c] < fwd[r, c])
        found.append((int(delta.flat[io]), ("oropt", int(ss[c]), int(ee[c]), int(T[r]), is_rev)))
    return found


TOP_MOVES = 6  # improving moves kept per family and evaluation


def _top(delta: np.ndarray) -> list[int]:
    """Flat indices of up to TOP_MOVES negative (improving) entries, smallest first."""
    flat = delta.ravel()
    if flat.size == 0 or flat.min() >= 0:  # the common case near a local optimum: one call
        return []
    if flat.size > TOP_MOVES:
        idx = np.argpartition(flat, TOP_MOVES)[:TOP_MOVES]
    else:
        idx = np.arange(flat.size)
    idx = idx[flat[idx] < 0]
    return [int(i) for i in idx[np.argsort(flat[idx], kind="stable")]]


_FIRST_IS_S = np.array([True, False])[:, None, None, None] == np.array([True, False])[None, :, None, None]
MAX_SEGMENT = 12  # longest pocket visit Or-opt moves as one piece
SHORT_SEGMENT = 3  # segments of any position moved into transits


def _apply(P: np.ndarray, move: tuple) -> np.ndarray:
    if move[0] == "2opt":
        _, i, j = move
        P = P.copy()
        P[i : j + 1] = P[i : j + 1][::-1]
        return P
    _, s, e, k, rev = move
    seg = P[s : e + 1][::-1] if rev else P[s : e + 1]
    rest = np.concatenate((P[:s], P[e + 1 :]))
    kk = k if k < s else k - (e - s + 1)
    return np.concatenate((rest[: kk + 1], seg, rest[kk + 1 :]))


def _as_nodes(P: np.ndarray, move: tuple) -> tuple:
    """A position-based move in node terms, so it can be re-checked after other moves."""
    if move[0] == "2opt":
        _, i, j = move
        return ("2opt", int(P[i - 1]), int(P[i]), int(P[j]), int(P[j + 1]))
    _, s, e, k, rev = move
    return ("oropt", int(P[s]), int(P[e]), e - s, int(P[k]), int(P[k + 1]), rev)


def _recheck(P: np.ndarray, pos: np.ndarray, D: np.ndarray, nm: tuple) -> tuple[int, tuple] | None:
    """(delta, position move) if the node move still exists in P, else None."""
    if nm[0] == "2opt":
        _, a, b, c, d = nm
        i, j = int(pos[b]), int(pos[c])
        if pos[a] != i - 1 or pos[d] != j + 1 or j - i < 1:
            return None
        return int(D[a, c] + D[b, d] - D[a, b] - D[c, d]), ("2opt", i, j)
    _, x, y, span, u, v, rev = nm
    s, e, k = int(pos[x]), int(pos[y]), int(pos[u])
    if e - s != span or pos[v] != k + 1 or s < 1 or e > len(P) - 2 or not (k < s - 1 or k > e):
        return None
    pre, post = P[s - 1], P[e + 1]
    first, last = (y, x) if rev else (x, y)
    gain = D[pre, x] + D[y, post] - D[pre, post]
    return int(D[u, first] + D[last, v] - D[u, v] - gain), ("oropt", s, e, k, rev)


def local_search(P: np.ndarray, D: np.ndarray, cand: np.ndarray, max_moves: int = 100_000, deadline: float | None = None) -> np.ndarray:
    """Descend until no improving move is left (or the budget runs out). Each evaluation
    yields several improving moves; after the best, the others are re-checked against the
    changed walk and applied while they still improve it (fewer costly evaluations)."""
    pos = np.empty(len(P), dtype=np.int64)
    step = 0.0  # duration of the last evaluation: do not start one that would end past the deadline
    for it in range(max_moves):
        now = time.perf_counter()
        if it and deadline is not None and now + step > deadline:
            break
        pos[P] = np.arange(len(P))
        found = _best_move(P, pos, D, cand)
        step = time.perf_counter() - now
        if not found:
            break
        found.sort(key=lambda dm: dm[0])
        nodes = [_as_nodes(P, mv) for _, mv in found]
        P = _apply(P, found[0][1])
        for nm in nodes[1:]:
            pos[P] = np.arange(len(P))
            chk = _recheck(P, pos, D, nm)
            if chk is not None and chk[0] < 0:
                P = _apply(P, chk[1])
    return P


def greedy_order(D: np.ndarray, free_deg: np.ndarray, rng: np.random.Generator | None, adj: list[np.ndarray] | None = None) -> np.ndarray:
    """Nearest-unvisited order from node 0 (dummy excluded). Among unvisited 4-neighbours the
    one with fewest unvisited neighbours wins (Warnsdorff: hug walls, do not strand cells),
    ties at random; with none left nearby, fly to the nearest unvisited cell (fewest
    unvisited neighbours first). Pure Python on the common path: numpy only when stuck."""
    m = D.shape[0] - 1
    deg = [int(v) for v in free_deg[:m]]
    nbr = [a.tolist() for a in adj] if adj is not None else [[] for _ in range(m)]
    left = [True] * m
    nj = 5 * m
    jitter = (rng.random(nj) * 0.5).tolist() if rng is not None else [0.0] * nj
    jn = 0
    left[0] = False
    for j in nbr[0]:
        deg[j] -= 1
    order = [0]
    cur = 0
    for _ in range(m - 1):
        best, best_key = -1, 1e9
        for j in nbr[cur]:
            if left[j]:
                key = deg[j] + jitter[jn]
                jn = jn + 1 if jn + 1 < nj else 0
                if key < best_key:
                    best, best_key = j, key
        if best < 0:  # stuck: nearest unvisited, then fewest unvisited neighbours
            row = D[cur, :m] * 8.0 + np.array(deg, dtype=np.float64)
            row[~np.array(left)] = np.inf
            if rng is not None:
                row += rng.random(m) * 0.5
            best = int(row.argmin())
        left[best] = False
        for j in nbr[best]:
            deg[j] -= 1
        order.append(best)
        cur = best
    return np.array(order + [m], dtype=np.int64)


def kick(P: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Perturb: reverse a random inner segment, or swap two neighbouring segments (double
    bridge); the local search then repairs the walk, often into a shorter one."""
    N = len(P)
    if N < 5:
        return P
    if rng.random() < 0.5:
        i, j = sorted(rng.choice(np.arange(1, N - 1), size=2, replace=False))
        Q = P.copy()
        Q[i : j + 1] = Q[i : j + 1][::-1]
        return Q
    a, b, c = sorted(rng.choice(np.arange(1, N - 1), size=3, replace=False))
    return np.concatenate((P[:a], P[b:c], P[a:b], P[c:]))


def ruin_recreate(P: np.ndarray, D: np.ndarray, rng: np.random.Generator, near: np.ndarray | None = None) -> np.ndarray:
    """Large-neighbourhood kick: take out the cells around a random cell and put each back
    where it lengthens the walk least (ties at random). Re-plans one area of the field while
    keeping the rest of the walk."""
    N = len(P)
    m = N - 1
    if m < 6:
        return P
    center = int(rng.integers(1, m))
    k = int(rng.integers(3, min(16, m - 2)))
    order = near[center] if near is not None else np.argsort(D[center, :m], kind="stable")
    out = order[order != 0][:k]
    keep = P[~np.isin(P, out)]
    for c in rng.permutation(out):
        a, b = keep[:-1], keep[1:]
        cost = D[a, c] + D[c, b] - D[a, b] + rng.random(len(a)) * 0.5
        i = int(cost.argmin())
        keep = np.insert(keep, i + 1, c)
    return keep


def fast_local_search(P: np.ndarray | list[int], Dl: list[list[int]], cand: list[list[int]], deadline: float | None = None, max_seg: int = 12, short_seg: int = 3) -> np.ndarray:
    """Pure-Python descent with neighbour lists (first improvement around each transit): on
    10 x 10 fields far cheaper per move than the array evaluation of ``local_search``. Same
    neighbourhood: 2-opt adding an edge to a near neighbour of a transit's end, Or-opt moving a
    segment next to a transit beside a near neighbour of one of its ends, and short segments
    (1..``short_seg`` cells) moved into a transit. ``Dl``: the dummy-extended distances as
    nested lists; ``cand``: near neighbours per node (lists)."""
    P = [int(v) for v in P]
    N = len(P)
    if N < 4:
        return np.array(P, dtype=np.int64)
    dummy = P[-1]
    pos = [0] * N
    perf = time.perf_counter
    while True:
        if deadline is not None and perf() > deadline:
            break
        for i, v in enumerate(P):
            pos[v] = i
        move: tuple | None = None
        for k in range(N - 1):
            if Dl[P[k]][P[k + 1]] == 1:  # unit edges cannot be improved on (see _best_move)
                continue
            move = _first_move_at(P, pos, Dl, cand, k, dummy, max_seg, short_seg)
            if move:
                break
        if move is None:
            break
        P = _apply_list_move(P, move)
    return np.array(P, dtype=np.int64)


def _first_move_at(P: list[int], pos: list[int], Dl: list[list[int]], cand: list[list[int]], k: int, dummy: int,
                   max_seg: int, short_seg: int) -> tuple | None:
    """The first improving move that removes the transit (P[k], P[k+1]): 2-opt, then Or-opt of
    a segment beside it, then a short segment moved into it; None if there is none."""
    a = P[k]
    b = P[k + 1]
    L = Dl[a][b]
    move = _two_opt_at(P, pos, Dl, cand, k, dummy)
    if move:
        return move
    move = _or_opt_beside(P, pos, Dl, cand, k, max_seg)
    if move:
        return move
    # short segments anywhere move into the transit (a, b), either way round
    move = _short_segment_into(P, pos, Dl, cand[a], k, a, b, L, short_seg, at_b=False)
    if move:
        return move
    if b != dummy:
        return _short_segment_into(P, pos, Dl, cand[b], k, b, a, L, short_seg, at_b=True)
    return None


def _two_opt_at(P: list[int], pos: list[int], Dl: list[list[int]], cand: list[list[int]], k: int, dummy: int) -> tuple | None:
    """2-opt removing the transit (a, b) = (P[k], P[k+1]): a new edge (a, c) or (b, c) to a
    near neighbour c; the first improving reversal, or None."""
    N = len(P)
    a = P[k]
    b = P[k + 1]
    Da = Dl[a]
    L = Da[b]
    for c in cand[a]:  # new edge (a, c)
        dac = Da[c]
        if dac >= L:
            continue
        j = pos[c]
        if j > k + 1 and j <= N - 2:
            nx = P[j + 1]
            if dac + Dl[b][nx] - L - Dl[c][nx] < 0:
                return ("rev", k + 1, j)
        elif j < k:
            nx = P[j + 1]
            if dac + Dl[nx][b] - Dl[c][nx] - L < 0:
                return ("rev", j + 1, k)
    if b == dummy:
        return None
    Db = Dl[b]
    for c in cand[b]:  # new edge (b, c)
        dbc = Db[c]
        if dbc >= L:
            continue
        j = pos[c]
        if j > k + 2:
            pv = P[j - 1]
            if Da[pv] + dbc - L - Dl[pv][c] < 0:
                return ("rev", k + 1, j - 1)
        elif 1 <= j < k:
            pv = P[j - 1]
            if Dl[pv][a] + dbc - Dl[pv][c] - L < 0:
                return ("rev", j, k)
    return None


def _or_opt_beside(P: list[int], pos: list[int], Dl: list[list[int]], cand: list[list[int]], k: int, max_seg: int) -> tuple | None:
    """Or-opt: a segment right after / right before the transit (P[k], P[k+1]) moves next to a
    near cell of one of its ends; the first improving move, or None."""
    N = len(P)
    segs = []
    for e in range(k + 1, min(k + max_seg, N - 2) + 1):
        segs.append((k + 1, e))
    for s in range(k, max(k - max_seg + 1, 1) - 1, -1):
        if s >= 1:
            segs.append((s, k))
    for s, e in segs:
        ps, pe = P[s], P[e]
        pre, post = P[s - 1], P[e + 1]
        gain = Dl[pre][ps] + Dl[pe][post] - Dl[pre][post]
        if gain <= 1:  # inserting costs at least 1 (two new edges minus one >= 1)
            continue
        for end, other in ((ps, pe), (pe, ps)):
            De = Dl[end]
            for c in cand[end]:
                q = pos[c]
                if s - 1 <= q <= e:
                    continue
                dce = De[c]
                # c precedes: insert between c and its successor, end first
                if q <= N - 2 and (q < s - 1 or q > e):
                    nxt = P[q + 1]
                    if dce + Dl[other][nxt] - Dl[c][nxt] - gain < 0:
                        return ("or", s, e, q, end != ps)
                # c follows: insert between its predecessor and c, end last
                if q >= 1 and (q - 1 < s - 1 or q - 1 > e):
                    prv = P[q - 1]
                    if Dl[prv][other] + dce - Dl[prv][c] - gain < 0:
                        return ("or", s, e, q - 1, end != pe)
    return None


def _apply_list_move(P: list[int], move: tuple) -> list[int]:
    """``move`` ("rev", i, j) or ("or", s, e, q, rev) applied to the list walk P (in place for a reversal)."""
    if move[0] == "rev":
        _, i, j = move
        P[i : j + 1] = P[i : j + 1][::-1]
        return P
    _, s, e, q, rev = move
    seg = P[s : e + 1]
    if rev:
        seg.reverse()
    rest = P[:s] + P[e + 1 :]
    qi = q if q < s else q - (e - s + 1)  # q's place once the segment is out
    return rest[: qi + 1] + seg + rest[qi + 1 :]


def _short_segment_into(P: list[int], pos: list[int], Dl: list[list[int]], near: list[int], k: int, end: int, other: int, L: int,
                        short_seg: int, at_b: bool) -> tuple | None:
    """Or-opt into the transit (P[k], P[k+1]) = (a, b): a segment of 1..``short_seg`` cells
    with a near neighbour c of ``end`` (a, or b when ``at_b``) at one of its ends, moved in
    with c next to ``end`` and its far end next to ``other``. The first improving move, or None."""
    N = len(P)
    De = Dl[end]
    for c in near:
        j = pos[c]
        dce = De[c]
        if dce >= L:
            continue
        for l in range(short_seg):  # noqa: E741 (segment length, as in the Or-opt notation)
            for s, e in ((j, j + l), (j - l, j)):
                if s < 1 or e > N - 2 or (s - 1 <= k <= e):
                    continue
                far = P[e] if s == j else P[s]
                pre, post = P[s - 1], P[e + 1]
                gain = Dl[pre][P[s]] + Dl[P[e]][post] - Dl[pre][post]
                added = dce + (Dl[other][far] if at_b else Dl[far][other])
                if added - L - gain < 0:
                    return ("or", s, e, k, e != j if at_b else s != j)
    return None
