"""Fixtures for tests over real rclpy / Fast DDS."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
from rclpy.executors import SingleThreadedExecutor  # noqa: E402


class Graph:
    """An rclpy context and executor; nodes added here are spun by ``wait_for``."""

    def __init__(self) -> None:
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.nodes: list = []

    def add(self, node):
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def node(self, name: str):
        return self.add(rclpy.create_node(name, context=self.context))

    # A wait returns as soon as its condition holds; its timeout is only how long a failing run
    # takes. 20 s by default: DDS discovery and a service's first answer on the 2-core CI box
    # with its test workers took several seconds (waits of 2-5 s for them were the flakes).
    def wait_for(self, condition: Callable[[], bool], timeout_s: float = 20.0, step: Callable[[], None] | None = None) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if step is not None:
                step()
            self.executor.spin_once(timeout_sec=0.02)
            if condition():
                return True
        return condition()

    def call(self, client, request, timeout_s: float = 20.0):
        assert self.wait_for(client.service_is_ready, timeout_s), f"service {client.srv_name} not available"
        future = client.call_async(request)
        self.executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        assert future.done(), f"no response from {client.srv_name} within {timeout_s} s"
        return future.result()

    def close(self) -> None:
        for node in self.nodes:
            self.executor.remove_node(node)
            node.destroy_node()
        self.executor.shutdown()
        rclpy.shutdown(context=self.context)
        # the DDS participant goes now: a shut-down context left alive keeps its nodes in the
        # graph of later tests (seen: three coverage_executive nodes, a goal sent to a dead one)
        self.context.destroy()


@pytest.fixture
def graph() -> Iterator[Graph]:
    g = Graph()
    try:
        yield g
    finally:
        g.close()
