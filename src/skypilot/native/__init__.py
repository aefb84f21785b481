"""C search kernels, loaded with ctypes (no Python C API, so no build per Python version).

``make`` builds ``lib/libskypilot_native.so`` here from the ``*.c`` files beside this module
(``scripts/build_native.sh``). Every caller has a pure-Python fallback: when the library is
missing, or ``SKYPILOT_NATIVE=0`` is set, ``load()`` returns None and logs why once, and the
planners run their Python search (same results in kind, fewer iterations per millisecond).
"""

from __future__ import annotations

import ctypes
import logging
import os
import threading
from pathlib import Path

LIB_PATH = Path(__file__).parent / "lib" / "libskypilot_native.so"
_log = logging.getLogger(__name__)
_lib: ctypes.CDLL | None = None
_tried = False
_bound: dict[str, object] = {}
_lock = threading.Lock()  # two planner threads loading at once must both see the library


def load() -> ctypes.CDLL | None:
    """The native library, or None (missing, or disabled by SKYPILOT_NATIVE=0)."""
    global _lib, _tried
    if os.environ.get("SKYPILOT_NATIVE", "1") == "0":
        return None
    if _tried:
        return _lib
    with _lock:
        if not _tried:
            if not LIB_PATH.exists():
                _log.warning("native search kernels not built (%s missing; run `make setup`): using the slower Python search", LIB_PATH.name)
            else:
                try:
                    _lib = ctypes.CDLL(str(LIB_PATH))
                except OSError as exc:
                    _log.warning("cannot load %s (%s): using the slower Python search", LIB_PATH, exc)
            _tried = True  # after _lib: a thread that sees _tried also sees the library
    return _lib


def available() -> bool:
    return load() is not None


def function(name: str, restype: object, argtypes: list[object]):  # -> ctypes function or None
    """The library's function ``name`` with its C signature set (once per process), or None
    when the library (or that symbol, in a stale build) is missing."""
    lib = load()
    if lib is None or not hasattr(lib, name):
        return None
    f = _bound.get(name)
    if f is None:
        with _lock:
            f = _bound.get(name)
            if f is None:
                f = getattr(lib, name)
                f.restype = restype
                f.argtypes = argtypes
                _bound[name] = f  # published with its signature set
    return f
