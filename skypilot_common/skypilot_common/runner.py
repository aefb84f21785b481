"""``main()`` of every node: init, spin until Ctrl-C or shutdown, clean up."""

from __future__ import annotations

import sys
from collections.abc import Callable

import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.node import Node

from skypilot.errors import SkypilotError


def run_node(factory: Callable[[], Node], args: list[str] | None = None,
             executor: Callable[[], Executor] | None = None) -> None:
    """Build the node after ``rclpy.init`` (parameters come from the command line) and spin it."""
    rclpy.init(args=args)
    node = None
    try:
        try:
            node = factory()
        except SkypilotError as exc:  # a setting refused at load (NaN, out of range, bad map file)
            rclpy.logging.get_logger(getattr(factory, "__name__", "node")).fatal(f"refusing to start: {exc}")
            print(f"{getattr(factory, '__name__', 'node')}: error: {exc}", file=sys.stderr)
            raise SystemExit(2) from None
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
