"""One DiagnosticStatus per node on /diagnostics, as ROS 2 tooling (rqt_robot_monitor) expects.

The status is named ``<namespace>: <node>`` (``skypilot: planner``; ``uav2: planner`` for a
second drone), so one global /diagnostics tells the drones apart.
"""

from __future__ import annotations

import threading
from collections.abc import Callable

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node

from skypilot_common.names import status_prefix

OK, WARN, ERROR = DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR


class Health:
    """Publishes the node's health: a level, a message, and key figures."""

    def __init__(self, node: Node, hardware_id: str = "skypilot") -> None:
        self._node = node
        self._pub = node.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self._hardware_id = hardware_id
        self.level, self.message = OK, "starting"
        self.values: dict[str, str] = {}
        # set() and publish() may run on two executor threads (a node whose timer has its own
        # callback group): one status is never half of two
        self._lock = threading.Lock()
        # checks folded into every publish: (level or None, message, values); a level above the
        # node's own wins with its message (a source conflict outranks "localizing")
        self._checks: list[Callable[[], tuple[bytes | None, str, dict[str, object]]]] = []

    def add_check(self, check: Callable[[], tuple[bytes | None, str, dict[str, object]]]) -> None:
        self._checks.append(check)

    def set(self, level: bytes, message: str, **values: object) -> None:
        with self._lock:
            self.level, self.message = level, message
            self.values.update({k: str(v) for k, v in values.items()})

    def update(self, **values: object) -> None:
        """More key figures; the level and message stand."""
        with self._lock:
            self.values.update({k: str(v) for k, v in values.items()})

    def publish(self) -> None:
        overlays = [check() for check in self._checks]  # outside the lock: a check may publish
        with self._lock:
            level, message, values = self.level, self.message, dict(self.values)
        for o_level, o_message, o_values in overlays:
            values.update({k: str(v) for k, v in o_values.items()})
            if o_level is not None and o_level > level:
                level, message = o_level, o_message
        status = DiagnosticStatus(
            level=level,
            name=f"{status_prefix(self._node.get_namespace())}: {self._node.get_name()}",
            message=message,
            hardware_id=self._hardware_id,
            values=[KeyValue(key=k, value=v) for k, v in values.items()],
        )
        array = DiagnosticArray(status=[status])
        array.header.stamp = self._node.get_clock().now().to_msg()
        self._pub.publish(array)
