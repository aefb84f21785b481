"""One DiagnosticStatus per node on /diagnostics, as ROS 2 tooling (rqt_robot_monitor) expects.

The status is named ``<namespace>: <node>`` (``skypilot: planner``; ``uav2: planner`` for a
second drone), so one global /diagnostics tells the drones apart.
"""

from __future__ import annotations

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
        self.level, self.message, self.values = OK, "starting", {}

    def set(self, level: bytes, message: str, **values: object) -> None:
        self.level, self.message = level, message
        self.values.update({k: str(v) for k, v in values.items()})

    def publish(self) -> None:
        status = DiagnosticStatus(
            level=self.level,
            name=f"{status_prefix(self._node.get_namespace())}: {self._node.get_name()}",
            message=self.message,
            hardware_id=self._hardware_id,
            values=[KeyValue(key=k, value=v) for k, v in self.values.items()],
        )
        array = DiagnosticArray(status=[status])
        array.header.stamp = self._node.get_clock().now().to_msg()
        self._pub.publish(array)
