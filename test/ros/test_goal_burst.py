"""coverage_executive under a burst of CoverageSearch goals: every request is answered.

Before, the goal service kept the last 10 requests (the services' default QoS): of 50 sent at
once, 11 were answered (1 accepted, 10 rejected) and 39 never, their clients waiting forever.
"""

from __future__ import annotations

import threading
import time

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
from rclpy.action import ActionClient  # noqa: E402
from rclpy.executors import MultiThreadedExecutor, SingleThreadedExecutor  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from skypilot_bringup.coverage_executive import GOAL_QOS, CoverageExecutiveNode  # noqa: E402
from skypilot_msgs.action import CoverageSearch  # noqa: E402

pytestmark = pytest.mark.ros
BURST = 50


def _spin(executor, stop: threading.Event) -> None:
    while not stop.is_set():
        executor.spin_once(timeout_sec=0.05)


def test_fifty_goals_at_once_are_all_answered_and_one_is_accepted():
    server_ctx, client_ctx = rclpy.Context(), rclpy.Context()
    rclpy.init(context=server_ctx)
    rclpy.init(context=client_ctx)
    stop = threading.Event()
    # the executive as its main() runs it (a multi-threaded executor, default threads); the
    # accepted goal waits for a coverage map that never comes, so it stays active meanwhile
    executive = CoverageExecutiveNode(context=server_ctx, parameter_overrides=[
        Parameter("map_wait_s", value=120.0), Parameter("link_wait_s", value=120.0)])
    server = MultiThreadedExecutor(context=server_ctx)
    server.add_node(executive)
    node = rclpy.create_node("demo_operator", namespace="skypilot", context=client_ctx)
    # the client keeps every answer too (its own reader is the clients' business)
    action = ActionClient(node, CoverageSearch, "coverage_search", goal_service_qos_profile=GOAL_QOS)
    client = SingleThreadedExecutor(context=client_ctx)
    client.add_node(node)
    threads = [threading.Thread(target=_spin, args=(ex, stop), daemon=True) for ex in (server, client)]
    for t in threads:
        t.start()
    handles = []
    try:
        assert action.wait_for_server(timeout_sec=10.0)
        time.sleep(1.0)  # discovery settles (a goal sent the moment the server shows can go unanswered)
        sent = time.monotonic()
        futures = [action.send_goal_async(CoverageSearch.Goal(instruction=f"cover the whole field #{i}"))
                   for i in range(BURST)]
        deadline = sent + 60.0
        while not all(f.done() for f in futures) and time.monotonic() < deadline:
            time.sleep(0.02)
        took = time.monotonic() - sent
        answered = [f for f in futures if f.done()]
        assert len(answered) == BURST, f"{len(answered)} of {BURST} goals answered in {took:.1f} s"
        handles = [f.result() for f in answered]
        accepted = [h for h in handles if h.accepted]
        assert len(accepted) == 1, f"{len(accepted)} accepted"
        print(f"{BURST} goals answered in {took:.2f} s, 1 accepted")
        # the server still serves: the accepted goal can be canceled and gives its result
        cancel = accepted[0].cancel_goal_async()
        result = accepted[0].get_result_async()
        end = time.monotonic() + 30.0
        while not (cancel.done() and result.done()) and time.monotonic() < end:
            time.sleep(0.05)
        assert cancel.done() and result.done()
    finally:
        stop.set()
        for t in threads:
            t.join(timeout=5.0)
        action.destroy()
        node.destroy_node()
        executive.destroy_node()
        server.shutdown(timeout_sec=2.0)
        client.shutdown(timeout_sec=2.0)
        for ctx in (server_ctx, client_ctx):
            rclpy.try_shutdown(context=ctx)
            ctx.destroy()
