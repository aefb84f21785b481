"""Waiting on a condition in a test: polled until true or a deadline, never a fixed sleep (no
tests here). One helper, so a test's wait reads the same everywhere (duplicates, session 21)."""

from __future__ import annotations

import time
from collections.abc import Callable


def wait_until(pred: Callable[[], bool], timeout_s: float, period_s: float = 0.01) -> bool:
    """True as soon as ``pred()`` is; False if it is still false at the deadline (asked once more then)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(period_s)
    return pred()
