"""``main()`` of every node: init, spin until Ctrl-C or shutdown, clean up."""

from __future__ import annotations

from collections.abc import Callable

import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.node import Node


def run_node(factory: Callable[[], Node], args: list[str] | None = None,
             executor: Callable[[], Executor] | None = None) -> None:
    """Build the node after ``rclpy.init`` (parameters come from the command line) and spin it."""
    rclpy.init(args=args)
    node = None
    try:
        node = factory()
        if executor is None:
            rclpy.spin(node)
        else:
            ex = executor()
            ex.add_node(node)
            ex.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
