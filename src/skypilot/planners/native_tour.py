"""The grounded planner's open-tour search in C (src/skypilot/native/tour.c), via ctypes."""

from __future__ import annotations

import numpy as np


def native_search_order(D: np.ndarray, adj: list[np.ndarray], deg: np.ndarray, rng: np.random.Generator, restarts: int, deadline: float,
                        warm: np.ndarray | None = None, kicks: int = 10_000) -> np.ndarray | None:
    """Best open tour (node 0 first, dummy last) found in C before ``deadline``, or None when
    the native library is not available (the caller then runs the Python search)."""
    return None
