"""One validation layer for numbers that enter the core: finite, in range, integral, bounded sizes.

Every check raises :class:`ValidationError` (a ``RefusedInputError``) whose message names the setting,
the value and what was expected, e.g. ``max_speed_m_s must be a finite number in (0, 20], got nan``.
Nodes catch it per message and keep running; the CLI prints it as one line and exits 2.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, fields
from numbers import Integral, Real
from pathlib import Path
from typing import Any

from skypilot import resources
from skypilot.errors import RefusedInputError

_REPO_LIMITS = resources.path("config/limits.yaml")


class ValidationError(RefusedInputError):
    """A value that must not enter the core; the message names it."""


@dataclass(frozen=True)
class SizeLimits:
    """Largest maps the planners and nodes accept (memory and time grow with cells).

    ``max_cells_per_side`` and ``max_cells`` bound any grid that is loaded, mapped or
    localized on; ``max_memory_mb`` bounds the biggest array one consumer builds from it (the
    planners' all-pairs shortest paths grow with free cells squared, the localizer's distance
    field with (metres / raster pitch) squared). Defaults: ``config/limits.yaml``; the nodes
    take the same three as parameters."""

    max_cells_per_side: int = 1024
    max_cells: int = 262_144  # 512 x 512
    min_resolution_m: float = 0.01
    max_resolution_m: float = 100.0
    max_memory_mb: float = 1024.0

    def __post_init__(self) -> None:
        check_int("max_cells_per_side", self.max_cells_per_side, 1, 1 << 20)
        check_int("max_cells", self.max_cells, 1, 1 << 32)
        check_number("min_resolution_m", self.min_resolution_m, 0.0, None, lo_open=True)
        check_number("max_resolution_m", self.max_resolution_m, self.min_resolution_m, None)
        check_number("max_memory_mb", self.max_memory_mb, 0.0, None, lo_open=True)

    @property
    def max_bytes(self) -> float:
        return self.max_memory_mb * 2**20

    @classmethod
    def from_mapping(cls, doc: Any, where: str = "limits") -> SizeLimits:
        """From a dict (a YAML file's ``limits:`` section, node parameters); unknown keys refused."""
        if doc is None:
            return cls()
        if not isinstance(doc, dict):
            raise ValidationError(f"{where} must be a mapping of limit names to numbers, got {doc!r}")
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(doc) - known)
        if unknown:
            raise ValidationError(f"{where}: unknown limit {unknown[0]!r}; known: {', '.join(sorted(known))}")
        return cls(**doc)

    @classmethod
    def load(cls, path: str | Path | None = None) -> SizeLimits:
        """The limits of ``path`` (YAML with a ``limits:`` mapping), else of $SKYPILOT_LIMITS,
        else of the repository's ``config/limits.yaml``, else the defaults above."""
        import yaml  # noqa: PLC0415 - only loading needs it

        candidates = [path] if path is not None else [os.environ.get("SKYPILOT_LIMITS") or None, _REPO_LIMITS]
        for c in candidates:
            if c is None:
                continue
            c = Path(c)
            if not c.is_file():
                if path is not None or c != _REPO_LIMITS:
                    raise ValidationError(f"limits file not found: {c}")
                continue
            try:
                doc = yaml.safe_load(c.read_text())
            except (yaml.YAMLError, OSError, UnicodeDecodeError) as exc:
                raise ValidationError(f"{c}: not a limits YAML ({_first_line(exc)})") from None
            return cls.from_mapping((doc or {}).get("limits") if isinstance(doc, dict) else doc, str(c))
        return cls()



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


DEFAULT_LIMITS = SizeLimits()


def check_map_size(width: Any, height: Any, limits: SizeLimits = DEFAULT_LIMITS, what: str = "map") -> tuple[int, int]:
    """Width and height of a grid within the configured limits."""
    w = check_int(f"{what} width", width, 1, limits.max_cells_per_side)
    h = check_int(f"{what} height", height, 1, limits.max_cells_per_side)
    if w * h > limits.max_cells:
        raise ValidationError(f"{what} of {w} x {h} = {w * h} cells exceeds the limit of {limits.max_cells} cells")
    return w, h


def check_resolution(value: Any, limits: SizeLimits = DEFAULT_LIMITS, name: str = "resolution") -> float:
    return check_number(name, value, limits.min_resolution_m, limits.max_resolution_m)


def check_cell(name: str, value: Any, width: int | None = None, height: int | None = None) -> tuple[int, int]:
    """An (x, y) cell of integers (``true`` is not 1, 2.5 and Infinity are not cells); with
    ``width``/``height``, inside that map."""
    if isinstance(value, dict) and set(value) >= {"x", "y"}:
        value = (value["x"], value["y"])
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
        raise ValidationError(f"{name} must be a cell [x, y], got {_short(value)}")
    x = check_int(f"{name} x", value[0])
    y = check_int(f"{name} y", value[1])
    if width is not None and height is not None and not (0 <= x < width and 0 <= y < height):
        raise ValidationError(f"{name} ({x}, {y}) is outside the {width} x {height} map")
    return (x, y)


def check_origin(name: str, value: Any, limit_m: float = 1e7) -> tuple[float, float]:
    """A map origin [x, y] or [x, y, yaw] in metres: finite, within ``limit_m`` (1e7 m: beyond
    any field; float32 messages and cell arithmetic lose metres long before inf)."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__len__") or len(value) not in (2, 3):
        raise ValidationError(f"{name} must be [x, y] or [x, y, yaw] in metres, got {_short(value)}")
    x = check_number(f"{name} x", value[0], -limit_m, limit_m)
    y = check_number(f"{name} y", value[1], -limit_m, limit_m)
    if len(value) == 3:
        check_number(f"{name} yaw", value[2])
    return (x, y)


def check_memory(what: str, nbytes: float, limits: SizeLimits = DEFAULT_LIMITS) -> None:
    """Refuse work whose biggest array would exceed ``limits.max_memory_mb``."""
    if not math.isfinite(nbytes) or nbytes > limits.max_bytes:
        raise ValidationError(f"{what} would need {nbytes / 2**20:,.0f} MB, over the limit of "
                              f"{limits.max_memory_mb:g} MB (max_memory_mb)")


# The planners' shortest-path closure: n x n float64 distances plus their int32 copy and a mask.
PLANNING_BYTES_PER_PAIR = 21


# The large-field grid kernel (native/grid_tour.c): a 15 x 15 window of int16 distances per
# cell plus the walk and its bookkeeping; measured 9 MB of tables at 200 x 200.
GRID_KERNEL_BYTES_PER_CELL = 600


def check_plannable(free_cells: int, limits: SizeLimits = DEFAULT_LIMITS, grid_kernel: bool = False) -> None:
    """A map the planners can plan on within the memory limit: their closure is n^2, the
    large-field grid kernel (``grid_kernel``: it will plan this map) linear in the cells."""
    if grid_kernel:
        check_memory(f"planning on {free_cells} free cells", GRID_KERNEL_BYTES_PER_CELL * float(free_cells), limits)
        return
    check_memory(f"planning on {free_cells} free cells", PLANNING_BYTES_PER_PAIR * float(free_cells) ** 2, limits)


# Score weights of Q = c1 CR - c2 DR + c3 E: finite, c1 positive (0 makes coverage worthless,
# so the empty plan wins), the others non-negative (negative c2 would reward revisits).
WEIGHT_RANGES: dict[str, tuple[float, float, bool]] = {"c1": (0.0, 1e6, True), "c2": (0.0, 1e6, False),
                                                       "c3": (0.0, 1e6, False)}


def check_weights(params: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """The planner's score weights among ``params`` checked (other keys pass through)."""
    out = dict(params)
    for name, (lo, hi, lo_open) in WEIGHT_RANGES.items():
        if name in out:
            out[name] = check_number(prefix + name, out[name], lo, hi, lo_open=lo_open)
    return out


def _short(value: Any, n: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= n else text[: n - 3] + "..."


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__
