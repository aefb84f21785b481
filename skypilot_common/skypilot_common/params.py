"""Node parameters through the core's validation: a NaN, inf or out-of-range setting stops the
node at start with a message naming it, instead of flying with it."""

from __future__ import annotations

from typing import Any

from rclpy.node import Node
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_int, check_number

LIMIT_PARAMETERS = ("max_cells_per_side", "max_cells", "max_memory_mb")


def number(node: Node, name: str, lo: float | None = None, hi: float | None = None, **kw: Any) -> float:
    return check_number(name, node.get_parameter(name).value, lo, hi, **kw)


def integer(node: Node, name: str, lo: int | None = None, hi: int | None = None) -> int:
    return check_int(name, node.get_parameter(name).value, lo, hi)


def declare_limits(node: Node) -> SizeLimits:
    """``max_cells_per_side``, ``max_cells``, ``max_memory_mb``: the biggest map this node takes."""
    node.declare_parameter("max_cells_per_side", DEFAULT_LIMITS.max_cells_per_side)
    node.declare_parameter("max_cells", DEFAULT_LIMITS.max_cells)
    node.declare_parameter("max_memory_mb", float(DEFAULT_LIMITS.max_memory_mb))
    return SizeLimits.from_mapping({k: node.get_parameter(k).value for k in LIMIT_PARAMETERS}, "node parameters")


class RejectCounter:
    """Messages refused per input, reported on /diagnostics as ``rejected_<input>``."""

    def __init__(self) -> None:
        self.counts: dict[str, int] = {}

    def add(self, what: str) -> int:
        self.counts[what] = self.counts.get(what, 0) + 1
        return self.counts[what]

    def values(self) -> dict[str, int]:
        return {f"rejected_{k}": v for k, v in self.counts.items()}
