"""Loading the C kernels: once per process, and every thread that asks sees the library."""

from __future__ import annotations

import ctypes
import threading
import time

import pytest

from skypilot import native

needs_native = pytest.mark.skipif(not native.LIB_PATH.exists(), reason="native kernels not built")


@needs_native
def test_threads_loading_at_once_all_get_the_library(monkeypatch):
    # the first loader is slow (a cold page cache on a Jetson): the others must wait for it,
    # not see "tried" with no library yet and fall back to the Python search
    real = ctypes.CDLL

    def slow_cdll(path, *a, **k):
        time.sleep(0.05)
        return real(path, *a, **k)

    monkeypatch.setattr(native, "_lib", None)
    monkeypatch.setattr(native, "_tried", False)
    monkeypatch.setattr(native, "_bound", {})
    monkeypatch.setattr(native.ctypes, "CDLL", slow_cdll)
    got: list[object] = []
    threads = [threading.Thread(target=lambda: got.append(native.function("sp_grid_free", None, [ctypes.c_void_p])))
               for _ in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(got) == 6 and all(f is not None for f in got)
    assert len({id(f) for f in got}) == 1  # one bound function, its signature set once


def test_disabled_by_environment_returns_none(monkeypatch):
    monkeypatch.setenv("SKYPILOT_NATIVE", "0")
    assert native.load() is None and not native.available()
    assert native.function("sp_grid_free", None, []) is None
