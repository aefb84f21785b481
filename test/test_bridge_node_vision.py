"""The bridge node with ``vision: on`` against the simulated PX4 with GPS off (no position until
the poses flow): it configures and activates anyway, publishes the attitude the localizer needs,
and PX4's position comes from the poses it forwards."""

from __future__ import annotations

import threading
import time

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
pytest.importorskip("skypilot_msgs", reason="needs the built workspace (make setup)")

from geometry_msgs.msg import PoseWithCovarianceStamped  # noqa: E402
from skypilot_common.qos import RELIABLE  # noqa: E402
from test_bridge_node import Harness, wait_until  # noqa: E402
from test_mavlink_support import ready_sim  # noqa: E402

from skypilot.sim.sim_config import PX4_SITL_HOME  # noqa: E402

GPS_OFF = {"EKF2_GPS_CTRL": 0.0, "EKF2_EV_CTRL": 1.0, "EKF2_EV_DELAY": 10.0}


def _pose(stamp_ns: int) -> PoseWithCovarianceStamped:
    msg = PoseWithCovarianceStamped()
    msg.header.frame_id = "map"
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
    msg.pose.pose.orientation.w = 1.0
    cov = [0.0] * 36
    cov[0] = cov[7] = 1e-3
    msg.pose.covariance = cov
    return msg  # at the field's origin, where the simulated vehicle stands


def test_with_vision_the_node_configures_without_px4s_position_and_gives_it_one() -> None:
    sim = ready_sim(params=GPS_OFF)
    h = Harness({"url": sim.url_for_client, "link_mode": "offboard", "vision": "on",
                 "origin_lat": PX4_SITL_HOME.lat_deg, "origin_lon": PX4_SITL_HOME.lon_deg})
    stop = threading.Event()
    try:
        # configure waited for PX4's horizontal position, which with GPS off comes only from the
        # poses this node sends once configured: it failed for ever (s15, P2's first flight)
        assert wait_until(lambda: h.node.lifecycle == "active", 30.0), h.node._closed_message
        assert not sim.position_valid()
        assert wait_until(lambda: len(h.attitudes) >= 3, 10.0), "no attitude before PX4 has a position"
        pub = h.probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)

        def localizer() -> None:
            while not stop.wait(0.1):
                pub.publish(_pose(h.probe.get_clock().now().nanoseconds))

        threading.Thread(target=localizer, daemon=True).start()
        assert wait_until(lambda: sim.position_valid() and sim.vision_fused > 3, 20.0), h.node.bridge.status().vision
        assert wait_until(lambda: bool(h.poses), 10.0)
        p = h.poses[-1].pose.position
        assert abs(p.x) < 0.3 and abs(p.y) < 0.3, (p.x, p.y)
        assert "origin confirmed" in h.node.bridge.status().vision
    finally:
        stop.set()
        time.sleep(0.15)
        h.close()
        sim.stop()
