"""The bridge node's callbacks under the error family (``skypilot.errors``).

Every callback (lifecycle transition, service, subscription, timer, parameter set) runs its
body through a :class:`CallbackGuard`: a ``SkypilotError`` is a refusal, one line, and the state
in force stays; any other exception is a fault, a programming error or an unforeseen failure:
logged at ERROR with its traceback, counted as ``faults`` / ``faults_<where>`` on /diagnostics
(``skypilot_common.faults.FaultCounter``), and the node keeps running. A callback that faults
at its rate (a 20 Hz timer) logs its traceback at most every ``trace_period_s``; every
occurrence is counted.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable

from rclpy.node import Node
from skypilot_common.diagnostics import ERROR, Health
from skypilot_common.faults import FaultCounter

from skypilot.errors import SkypilotError
from skypilot.mavlink import Outcome

__all__ = ["CallbackGuard", "RosLogHandler"]


class CallbackGuard:
    """Runs callback bodies: refusals are one line, faults are counted with their traceback."""

    def __init__(self, node: Node, health: Health, faults: FaultCounter, trace_period_s: float = 5.0) -> None:
        self._node = node
        self._health = health
        self.faults = faults
        self.trace_period_s = trace_period_s
        self._traced: dict[str, float] = {}  # where -> monotonic time of its last traceback

    def act(self, where: str, label: str, body: Callable[[], Outcome]) -> Outcome:
        """A command or an input whose body returns an Outcome: logged ``label: message`` as the
        node always did (INFO done, WARN refused); a SkypilotError is the refusal
        ``refused: <one line>``; a fault is logged as such and its summary is the message."""
        try:
            out = body()
        except SkypilotError as exc:
            out = Outcome(False, f"refused: {exc.one_line()}")
        except Exception as exc:  # noqa: BLE001 - a fault: traceback, counted, the node keeps running
            return Outcome(False, self.fault(where, exc))
        self.report(out.ok, f"{label}: {out.message}")
        return out

    def run(self, where: str, body: Callable[[], object]) -> bool:
        """A body without an outcome (a timer, the map, a transition's step). True when it ran
        without a refusal or a fault."""
        try:
            body()
        except SkypilotError as exc:
            self._node.get_logger().warning(f"{where} refused: {exc.one_line()}", throttle_duration_sec=2.0)
            return False
        except Exception as exc:  # noqa: BLE001 - a fault: traceback, counted, the node keeps running
            self.fault(where, exc)
            return False
        return True

    def fault(self, where: str, exc: BaseException) -> str:
        """Count ``exc`` raised in ``where`` and log it with its traceback (at most every
        ``trace_period_s`` per site); returns the one-line summary."""
        now = time.monotonic()
        if now - self._traced.get(where, -math.inf) >= self.trace_period_s:
            self._traced[where] = now
            return self.faults.report(self._node, self._health, where, exc)
        # traced a moment ago: counted, the same summary on /diagnostics, no second traceback
        self.faults.counts[where] = self.faults.counts.get(where, 0) + 1
        summary = f"internal error in {where}: {type(exc).__name__}: {' '.join(str(exc).split())}"
        self._health.set(ERROR, summary, **self.faults.values())
        return summary

    def report(self, ok: bool, text: str) -> None:
        # rclpy fixes a severity per call site: one site per severity
        if ok:
            self._node.get_logger().info(text)
        else:
            self._node.get_logger().warning(text)


class RosLogHandler(logging.Handler):
    """The core logs with ``logging``; show it in the node's ROS log."""

    def __init__(self, node: Node) -> None:
        super().__init__()
        self._logger = node.get_logger()

    def emit(self, record: logging.LogRecord) -> None:
        text = f"[{record.name.rsplit('.', 1)[-1]}] {record.getMessage()}"
        if record.levelno >= logging.ERROR:
            self._logger.error(text)
        elif record.levelno >= logging.WARNING:
            self._logger.warning(text)
        else:
            self._logger.info(text)
