"""Covering walks on large grids in C without the all-pairs closure (src/skypilot/native/grid_tour.c).

``grid_handle(grid, no_fly)`` builds (and caches) the kernel's per-map window table: exact
distances between cells up to 7 steps apart, one small BFS per cell (O(cells), about 2 MB at
100 x 100). ``covering_walk`` then searches a walk from the start over the cells asked for:
Warnsdorff construction, transit-removing 2-opt / Or-opt / 3-opt / Lin-Kernighan descents,
iterated local search with local kicks in rounds re-seeded from the flown walk's first visits,
optionally warm-started from a previous walk. Returns None when the native library
is not built (the caller decides what to do: see ``large_grid``).

``threads`` > 1 runs that many independent searches (seeds ``seed``, ``seed + 1``, ...) at once
on one handle (the kernel reads the handle only, each call has its own scratch, and ctypes
releases the GIL during the call) and keeps the shortest walk (ties: the lowest seed), so at a
fixed effort the result does not depend on the threads' scheduling.
"""

from __future__ import annotations

import ctypes
import math
import numbers
import os
import threading
from collections import OrderedDict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from skypilot import native
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap

_U8P = np.ctypeslib.ndpointer(dtype=np.uint8, flags="C_CONTIGUOUS")
_I32P = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")
_I64P = np.ctypeslib.ndpointer(dtype=np.int64, flags="C_CONTIGUOUS")
_PLAN_ARGS = [ctypes.c_void_p, _U8P, ctypes.c_int, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_long, ctypes.c_double,
              ctypes.c_uint64, _I32P, ctypes.c_long, _I64P]
KICKS_UNBOUNDED = 1 << 40  # grid_tour.c's: from here on kicks are no count, the clock ends the search (anytime)
_STATS = ("constructed", "descended", "searched", "kicks", "kicks_improved", "far_bfs", "nodes", "setup_us", "descent_us")
_HANDLES: OrderedDict[tuple[GridMap, frozenset[Cell]], GridHandle] = OrderedDict()
_HANDLES_KEPT = 4  # the mission map and a few no-fly variants
_HANDLES_LOCK = threading.Lock()  # planners on several threads share the cache
MAX_THREADS = 64


def usable_cpus() -> int:
    """Cores this process may run on (its affinity mask, else the machine's count)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def default_threads() -> int:
    """Threads of a cold large-field plan by default: 2 where the process may use 2 cores."""
    return min(2, usable_cpus())


def check_threads(value: object, name: str = "threads") -> int:
    """``value`` as a thread count (1 .. MAX_THREADS), or a ValueError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        shown = "nan" if isinstance(value, float) and math.isnan(value) else repr(value)
        raise RefusedInputError(f"{name} must be an integer from 1 to {MAX_THREADS}, got {shown}")
    if not 1 <= int(value) <= MAX_THREADS:
        raise RefusedInputError(f"{name} must be an integer from 1 to {MAX_THREADS}, got {int(value)}")
    return int(value)


def available() -> bool:
    return native.function("sp_grid_plan", ctypes.c_long, _PLAN_ARGS) is not None


class GridHandle:
    """The kernel's window table for one flyable mask (freed with the object)."""

    def __init__(self, fly: np.ndarray):
        new = native.function("sp_grid_new", ctypes.c_void_p, [ctypes.c_int, ctypes.c_int, _U8P])
        self._free = native.function("sp_grid_free", None, [ctypes.c_void_p])
        if new is None or self._free is None:
            raise RuntimeError("native grid kernels not built")
        self.shape = fly.shape
        self.fly = np.ascontiguousarray(fly, dtype=np.uint8)
        self.ptr = new(int(fly.shape[1]), int(fly.shape[0]), self.fly)
        if not self.ptr:
            raise MemoryError(f"native grid kernel: no memory for a {fly.shape[1]} x {fly.shape[0]} map")

    def __del__(self) -> None:
        ptr, free = getattr(self, "ptr", None), getattr(self, "_free", None)
        if ptr and free is not None:
            free(ptr)
            self.ptr = None


def grid_handle(grid: GridMap, no_fly: frozenset[Cell] = frozenset()) -> GridHandle | None:
    """The cached handle for ``grid`` minus ``no_fly`` (None without the native library)."""
    if not available():
        return None
    key = (grid, frozenset(no_fly))
    with _HANDLES_LOCK:  # a handle dropped from the cache lives on while a caller holds it
        hit = _HANDLES.get(key)
        if hit is not None:
            _HANDLES.move_to_end(key)
            return hit
        h = GridHandle(grid.flyable(no_fly))
        _HANDLES[key] = h
        if len(_HANDLES) > _HANDLES_KEPT:
            _HANDLES.popitem(last=False)
        return h


def clear_handles() -> None:
    """Forget cached window tables (benchmarks time cold plans)."""
    with _HANDLES_LOCK:
        _HANDLES.clear()


@dataclass(frozen=True)
class GridWalk:
    flat: np.ndarray  # flown cells as y * W + x (int32), start excluded, 4-connected
    width: int
    stats: dict[str, int] = field(default_factory=dict)

    @property
    def moves(self) -> int:
        return int(len(self.flat))

    def cells(self) -> list[Cell]:
        return list(zip((self.flat % self.width).tolist(), (self.flat // self.width).tolist()))


def covering_walk(handle: GridHandle, need: np.ndarray, start: Cell, budget_s: float, seed: int = 0, warm: np.ndarray | None = None,
                  restarts: int = 1, kicks: int = KICKS_UNBOUNDED, threads: int = 1) -> GridWalk:
    """A short walk from ``start`` over every cell where ``need`` (H x W bool) is set; every
    such cell must be flyable and reachable from the start (the caller checks). ``warm``: a
    previous walk's cells in order as y * W + x (start first or not), descended first.
    ``kicks``: a count the search runs whole, ``budget_s`` then only a cap on all of it (the same
    walk at any load); ``KICKS_UNBOUNDED``: the budget ends the search. ``threads``: independent searches with seeds seed, seed + 1, ... run at once, each with the
    whole budget and ``kicks``; the shortest walk is kept (ties: the lowest seed). Its stats say
    the seed that won (``seed``), ``threads`` and every search's length (``moves_worst``)."""
    threads = check_threads(threads)
    f = native.function("sp_grid_plan", ctypes.c_long, _PLAN_ARGS)  # bound here, not in the workers
    if f is None:
        raise RuntimeError("native grid kernels not built")
    H, W = handle.shape
    if need.shape != (H, W):
        raise RefusedInputError(f"need mask is {need.shape[1]} x {need.shape[0]} but the map is {W} x {H}")
    needs = np.ascontiguousarray(need, dtype=np.uint8)
    s = int(start[1]) * W + int(start[0])
    w = None if warm is None or len(warm) == 0 else np.ascontiguousarray(warm, dtype=np.int32)
    args = (needs, s, w, max(0, int(restarts)), max(0, int(kicks)), max(0.0, float(budget_s)))
    if threads == 1:
        return _search(f, handle, *args, int(seed))
    with ThreadPoolExecutor(max_workers=threads - 1, thread_name_prefix="grid_tour") as pool:
        others = [pool.submit(_search, f, handle, *args, int(seed) + i) for i in range(1, threads)]
        walks = [_search(f, handle, *args, int(seed))] + [o.result() for o in others]
    won = min(range(threads), key=lambda i: (walks[i].moves, i))
    stats = dict(walks[won].stats, seed=int(seed) + won, threads=threads, moves_worst=max(x.moves for x in walks))
    return GridWalk(flat=walks[won].flat, width=W, stats=stats)


def _search(f, handle: GridHandle, needs: np.ndarray, s: int, w: np.ndarray | None, restarts: int, kicks: int, budget_s: float,
            seed: int) -> GridWalk:
    """One kernel search (the GIL is released during the call)."""
    W = handle.shape[1]
    cap = 8 * int(needs.sum()) + 64
    for _ in range(3):  # the walk fits 8 moves per cell in practice; grow the buffer if not
        out = np.empty(cap, dtype=np.int32)
        st = np.zeros(9, dtype=np.int64)
        L = f(handle.ptr, needs, s, None if w is None else w.ctypes.data, 0 if w is None else len(w), restarts, kicks, budget_s,
              seed & (2**64 - 1), out, cap, st)
        if L != -3:
            break
        cap *= 4
    if L < 0:
        raise RuntimeError({-1: "native grid walk: bad input (start not flyable?)", -2: "native grid walk: out of memory"}.get(int(L), f"native grid walk failed ({L})"))
    stats = dict(zip(_STATS, (int(v) for v in st)))
    stats.update(seed=seed, threads=1, moves_worst=int(L))
    return GridWalk(flat=out[:L].copy(), width=W, stats=stats)
