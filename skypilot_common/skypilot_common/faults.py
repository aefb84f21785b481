"""Faults: exceptions outside the core's error family (``skypilot.errors.SkypilotError``).

A node catches ``SkypilotError`` as a refusal (counted by ``params.RejectCounter``, one line);
anything else that reaches a callback is a programming error or an unforeseen failure. It is
logged at ERROR with its traceback, counted as ``faults`` / ``faults_<where>`` on /diagnostics,
and the node keeps running.
"""

from __future__ import annotations

import traceback
from typing import Any

from rclpy.node import Node

from skypilot_common.diagnostics import ERROR


class FaultCounter:
    """Faults per callback site, reported on /diagnostics as ``faults`` and ``faults_<where>``."""

    def __init__(self) -> None:
        self.counts: dict[str, int] = {}

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    def values(self) -> dict[str, int]:
        return {"faults": self.total, **{f"faults_{k}": v for k, v in self.counts.items()}}

    def report(self, node: Node, health: Any, where: str, exc: BaseException) -> str:
        """Count ``exc`` (raised in ``where``), log it at ERROR with its traceback and set
        /diagnostics to ERROR. Returns the one-line summary (for a service's message)."""
        self.counts[where] = self.counts.get(where, 0) + 1
        summary = f"internal error in {where}: {type(exc).__name__}: {' '.join(str(exc).split())}"
        trace = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
        node.get_logger().error(f"{summary} (fault {self.total})\n{trace}")
        health.set(ERROR, summary, **self.values())
        return summary
