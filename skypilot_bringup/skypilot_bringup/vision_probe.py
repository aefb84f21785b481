"""The demo's probe of what PX4 flies on (``mission_demo --vision``): every radar localizer pose
(``pose``, what the bridge sends PX4 as external vision) and every PX4 estimate (the bridge's
``vehicle_pose``), each with the instant it arrived, to be judged against SIH's truth
(``skypilot.sim.truth_check``)."""

from __future__ import annotations

from collections import deque

from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from rclpy.node import Node
from rclpy.time import Time
from skypilot_common.names import node_kwargs
from skypilot_common.qos import RELIABLE, SENSOR

Sample = tuple[int, int, float, float]  # (arrival ns, stamp ns, x, y)


class VisionProbe(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("vision_probe", **node_kwargs(kwargs))
        self.fixes: deque[Sample] = deque(maxlen=100_000)
        self.estimates: deque[Sample] = deque(maxlen=100_000)
        self.create_subscription(PoseWithCovarianceStamped, "pose", self._on_fix, RELIABLE)
        self.create_subscription(PoseStamped, "vehicle_pose", self._on_estimate, SENSOR)

    def _arrival(self) -> int:
        return self.get_clock().now().nanoseconds

    def _on_fix(self, msg: PoseWithCovarianceStamped) -> None:
        p = msg.pose.pose.position
        self.fixes.append((self._arrival(), Time.from_msg(msg.header.stamp).nanoseconds, p.x, p.y))

    def _on_estimate(self, msg: PoseStamped) -> None:
        p = msg.pose.position
        now = self._arrival()
        self.estimates.append((now, now, p.x, p.y))  # PX4's estimate as the bridge has it now
