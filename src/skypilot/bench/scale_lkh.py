"""LKH-3 (through the PyPI package ``elkai``, optional) as the yardstick of ``bench scale``.

The covering walk is a shortest open Hamiltonian path on the all-pairs shortest-path closure of
the free cells: a dummy node at 0 from the start and at a large M from every other cell closes
the path into a tour (the dummy sits between the start and the walk's end), LKH-3 solves the
tour with a time limit, and the tour's closure length (minus M) is the walk's move count.

Only a yardstick: it materialises the n^2 closure (72 M entries at 100 x 100) and LKH's own
set-up (candidate sets by subgradient ascent) takes minutes there, which is why results are
cached by map (``LkhCache``).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap

MAX_LKH_NODES = 12_000  # beyond this the closure alone is over a GB of text: not run


def available() -> bool:
    try:
        import elkai  # noqa: F401, PLC0415
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class LkhResult:
    moves: int  # length of the covering walk LKH's tour gives
    setup_s: float  # closure + problem text (ours) and LKH's reading / candidate sets
    total_s: float  # wall time of the whole call
    time_limit_s: float


def _closure(grid: GridMap) -> tuple[np.ndarray, list[Cell]]:
    free = ~grid.obstacles
    ys, xs = np.nonzero(free)
    n = len(xs)
    ids = np.full(free.shape, -1, dtype=np.int64)
    ids[ys, xs] = np.arange(n)
    rows, cols = [], []
    H, W = free.shape
    for dx, dy in ((1, 0), (0, 1)):
        tx, ty = xs + dx, ys + dy
        ok = (tx < W) & (ty < H)
        j = np.full(n, -1, dtype=np.int64)
        j[ok] = ids[ty[ok], tx[ok]]
        keep = j >= 0
        rows.append(np.arange(n)[keep])
        cols.append(j[keep])
    r, c = np.concatenate(rows), np.concatenate(cols)
    adj = csr_matrix((np.ones(len(r)), (r, c)), shape=(n, n))
    dist = shortest_path(adj, method="D", unweighted=True, directed=False)
    if not np.isfinite(dist).all():
        raise RefusedInputError("LKH yardstick: the map's free cells are not all connected")
    return dist.astype(np.int32), [(int(x), int(y)) for x, y in zip(xs, ys)]


def lkh_walk_moves(grid: GridMap, start: Cell, time_limit_s: float = 1.0, seed: int = 1) -> LkhResult:
    """LKH-3's covering walk from ``start`` over every free cell (elkai must be installed)."""
    import elkai._elkai as lkh  # noqa: PLC0415

    t0 = time.perf_counter()
    D, cells = _closure(grid)
    n = len(cells)
    if n + 1 > MAX_LKH_NODES:
        raise RefusedInputError(f"LKH yardstick: {n} free cells is over {MAX_LKH_NODES}")
    s = cells.index((start[0], start[1]))
    big = int(4 * D.max() + 4)  # > any detour a misplaced dummy could save
    full = np.full((n + 1, n + 1), big, dtype=np.int32)
    full[:n, :n] = D
    full[n, n] = 0
    full[n, s] = full[s, n] = 0
    body = "\n".join(" ".join(map(str, row)) for row in full.tolist())
    problem = (f"TYPE : TSP\nDIMENSION : {n + 1}\nEDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : FULL_MATRIX\n"
               f"EDGE_WEIGHT_SECTION\n{body}\nEOF\n")
    params = f"RUNS = 1\nTIME_LIMIT = {time_limit_s:g}\nSEED = {seed}\nPROBLEM_FILE = :stdin:\n"
    t1 = time.perf_counter()
    tour = [i - 1 for i in lkh.solve_problem(params, problem)]
    total = time.perf_counter() - t0
    k = tour.index(n)
    path = tour[k + 1 :] + tour[:k]  # the dummy's two neighbours are the path's ends
    if path[0] != s:
        path.reverse()
    if path[0] != s:
        raise RuntimeError("LKH tour does not put the start next to the dummy")
    moves = int(sum(D[a, b] for a, b in zip(path, path[1:])))
    return LkhResult(moves=moves, setup_s=t1 - t0, total_s=total, time_limit_s=time_limit_s)


class LkhCache:
    """LKH results by map key in a JSON file (its set-up takes minutes on 100 x 100)."""

    def __init__(self, path: str | Path | None):
        self.path = Path(path) if path else None
        self.data: dict[str, dict] = {}
        if self.path is not None and self.path.exists():
            self.data = json.loads(self.path.read_text())

    def get(self, key: str) -> LkhResult | None:
        d = self.data.get(key)
        return LkhResult(**d) if d else None

    def put(self, key: str, res: LkhResult) -> None:
        self.data[key] = asdict(res)
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.path.with_suffix(".tmp")
            tmp.write_text(json.dumps(self.data, indent=1, sort_keys=True))
            tmp.replace(self.path)
