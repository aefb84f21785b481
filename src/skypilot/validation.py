"""One validation layer for numbers that enter the core: finite, in range, integral, bounded sizes.

Every check raises :class:`ValidationError` (a ``ValueError``) whose message names the setting,
the value and what was expected, e.g. ``max_speed_m_s must be a finite number in (0, 20], got nan``.
Nodes catch it per message and keep running; the CLI prints it as one line and exits 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Integral, Real
from typing import Any


class ValidationError(ValueError):
    """A value that must not enter the core; the message names it."""


@dataclass(frozen=True)
class SizeLimits:
    """Largest maps the planners and nodes accept (memory and time grow with cells)."""

    max_cells_per_side: int = 1024
    max_cells: int = 262_144  # 512 x 512
    min_resolution_m: float = 0.01
    max_resolution_m: float = 100.0


DEFAULT_LIMITS = SizeLimits()


def _fmt(lo: float | None, hi: float | None, lo_open: bool, hi_open: bool) -> str:
    a = "-inf" if lo is None else f"{lo:g}"
    b = "inf" if hi is None else f"{hi:g}"
    return f"{'(' if lo_open or lo is None else '['}{a}, {b}{')' if hi_open or hi is None else ']'}"


def check_number(name: str, value: Any, lo: float | None = None, hi: float | None = None, *,
                 lo_open: bool = False, hi_open: bool = False) -> float:
    """``value`` as a finite float inside the range, else ValidationError naming ``name``.
    Booleans are not numbers here (``true`` in a YAML is a mistake, not 1)."""
    if isinstance(value, bool) or not isinstance(value, (Real, str)):
        raise ValidationError(f"{name} must be a number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ValidationError(f"{name} must be a number, got {value!r}") from None
    rng = _fmt(lo, hi, lo_open, hi_open)
    if not math.isfinite(v):
        raise ValidationError(f"{name} must be a finite number in {rng}, got {v}")
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise ValidationError(f"{name} must be a finite number in {rng}, got {v:g}")
    if hi is not None and (v > hi or (hi_open and v == hi)):
        raise ValidationError(f"{name} must be a finite number in {rng}, got {v:g}")
    return v


def check_int(name: str, value: Any, lo: int | None = None, hi: int | None = None) -> int:
    """``value`` as an int inside [lo, hi]; floats are accepted only when integral (3.0)."""
    if isinstance(value, bool):
        raise ValidationError(f"{name} must be an integer, got {value!r}")
    if isinstance(value, Integral):
        v = int(value)
    else:
        f = check_number(name, value)
        if not f.is_integer():
            raise ValidationError(f"{name} must be an integer, got {value!r}")
        v = int(f)
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        raise ValidationError(f"{name} must be an integer in [{lo if lo is not None else '-inf'}, "
                              f"{hi if hi is not None else 'inf'}], got {v}")
    return v


def check_map_size(width: Any, height: Any, limits: SizeLimits = DEFAULT_LIMITS, what: str = "map") -> tuple[int, int]:
    """Width and height of a grid within the configured limits."""
    w = check_int(f"{what} width", width, 1, limits.max_cells_per_side)
    h = check_int(f"{what} height", height, 1, limits.max_cells_per_side)
    if w * h > limits.max_cells:
        raise ValidationError(f"{what} of {w} x {h} = {w * h} cells exceeds the limit of {limits.max_cells} cells")
    return w, h


def check_resolution(value: Any, limits: SizeLimits = DEFAULT_LIMITS, name: str = "resolution") -> float:
    return check_number(name, value, limits.min_resolution_m, limits.max_resolution_m)
