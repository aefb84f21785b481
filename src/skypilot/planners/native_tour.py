"""The grounded planner's open-tour search in C (src/skypilot/native/tour.c), via ctypes.

Same search as ``grounded.search_order`` (greedy restarts, 2-opt / Or-opt descents, iterated
local search) at roughly a hundred times the moves per millisecond, so the 8 ms budget of a
10 x 10 plan reaches walks the Python search needs about 40 ms or more for.
"""

from __future__ import annotations

import ctypes
import time

import numpy as np

from skypilot import native
from skypilot.errors import RefusedInputError

K_CAND = 8  # near neighbours per cell for Or-opt insertions

_I32P = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")
_I64P = np.ctypeslib.ndpointer(dtype=np.int64, flags="C_CONTIGUOUS")
_ARGTYPES = [ctypes.c_int, _I32P, ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int,
             ctypes.c_double, ctypes.c_uint64, _I64P, _I64P]


def native_search_order(D: np.ndarray, adj: list[np.ndarray], deg: np.ndarray, rng: np.random.Generator, restarts: int, deadline: float,
                        warm: np.ndarray | None = None, kicks: int = 10_000, stats: dict[str, int] | None = None) -> np.ndarray | None:
    """Best open tour (node 0 first, dummy last) found in C before ``deadline`` (a
    ``time.perf_counter()`` instant), or None when the native library is not available (the
    caller then runs the Python search). ``adj``/``deg`` are implied by D (unit distances)."""
    f = native.function("sp_tour_search", ctypes.c_long, _ARGTYPES)
    if f is None:
        return None
    n = D.shape[0]
    Dc = np.ascontiguousarray(D, dtype=np.int32)
    out = np.empty(n, dtype=np.int64)
    st = np.zeros(2, dtype=np.int64)
    w = None
    if warm is not None:
        w = np.ascontiguousarray(warm, dtype=np.int64)
        if w.shape != (n,) or w[0] != 0 or w[-1] != n - 1 or len(np.unique(w)) != n:
            raise RefusedInputError("warm start must be a permutation of all nodes, node 0 first, dummy last")
    seed = int(rng.integers(0, 2**63 - 1))
    budget = max(0.0, deadline - time.perf_counter())
    # candidate lists (the K_CAND nearest cells of each) are built in C: on a 48 x 48 field
    # numpy's version alone took longer than the search budget
    length = f(n, Dc, K_CAND, None, None if w is None else w.ctypes.data, max(0, int(restarts)), max(0, int(kicks)), budget, seed, out, st)
    if length < 0:
        raise RuntimeError("native tour search failed (bad input or out of memory)")
    if stats is not None:
        stats.update(descents=int(st[0]), kicks=int(st[1]), length=int(length))
    return out
