"""Node parameters through the core's validation: a NaN, inf or out-of-range setting stops the
node at start with a message naming it, instead of flying with it."""

from __future__ import annotations

import time
from typing import Any

from rclpy.node import Node

from skypilot.validation import SizeLimits, check_int, check_number
from skypilot_common.diagnostics import ERROR
from skypilot_common.parameters import LIMIT_SPECS, declare, limits_from

LIMIT_PARAMETERS = tuple(s.name for s in LIMIT_SPECS)


def number(node: Node, name: str, lo: float | None = None, hi: float | None = None, **kw: Any) -> float:
    return check_number(name, node.get_parameter(name).value, lo, hi, **kw)


def integer(node: Node, name: str, lo: int | None = None, hi: int | None = None) -> int:
    return check_int(name, node.get_parameter(name).value, lo, hi)


def declare_limits(node: Node) -> SizeLimits:
    """``max_cells_per_side``, ``max_cells``, ``max_memory_mb``: the biggest map this node takes
    (declared from ``parameters.LIMIT_SPECS``, read-only, with their ranges)."""
    return limits_from(declare(node, LIMIT_SPECS))


class RejectCounter:
    """Messages refused per input, reported on /diagnostics as ``rejected_<input>``, and a log
    throttle per input (rclpy's throttles per call site: one flood would hide another input)."""

    def __init__(self, log_period_s: float = 2.0) -> None:
        self.counts: dict[str, int] = {}
        self.log_period_s = log_period_s
        self._logged: dict[str, tuple[float, int]] = {}  # input -> (when, count then)

    def add(self, what: str) -> int:
        self.counts[what] = self.counts.get(what, 0) + 1
        return self.counts[what]

    def log_due(self, what: str) -> int | None:
        """None while the input's last log line is recent, else how many were refused since."""
        now = time.monotonic()
        last, count = self._logged.get(what, (-1e18, 0))
        if now - last < self.log_period_s:
            return None
        self._logged[what] = (now, self.counts.get(what, 0))
        return self.counts.get(what, 0) - count

    def values(self) -> dict[str, int]:
        return {f"rejected_{k}": v for k, v in self.counts.items()}

    def report(self, node: Node, health: Any, what: str, why: str, level: bytes) -> None:
        """Count a refused ``what`` message, set /diagnostics to ``level`` with ``why`` and the
        counts, and log it at most every ``log_period_s`` with how many were refused since."""
        self.add(what)
        health.set(level, why, **self.values())
        since = self.log_due(what)
        if since is None:
            return
        text = f"{why} ({since} {what} refused since the last report, {self.counts[what]} in all)"
        if level == ERROR:  # one call site per severity: rclpy refuses a site that changes it
            node.get_logger().error(text)
        else:
            node.get_logger().warn(text)
