"""A multi-threaded executor whose shutdown waits, bounded, for the callbacks in flight.

rclpy Jazzy's ``Executor.shutdown`` returns without waiting for callbacks that are running (a
scan being matched, an action goal's mission): destroying their nodes then makes those
callbacks fail on destroyed handles. This executor is built on the public extension point
(``wait_for_ready_callbacks``) with a pool of its own, so it knows what is still running.
"""

from __future__ import annotations

import concurrent.futures
import functools
import logging
import threading
from typing import Any

from rclpy.exceptions import InvalidHandle
from rclpy.executors import Executor, ExternalShutdownException, ShutdownException, TimeoutException

log = logging.getLogger("skypilot.graph_executor")


class DrainingExecutor(Executor):
    """Callbacks run on ``num_threads`` threads; :meth:`shutdown` stops taking new ones and
    waits up to its timeout for those running."""

    def __init__(self, num_threads: int, *, context: Any = None) -> None:
        super().__init__(context=context)
        self._pool = concurrent.futures.ThreadPoolExecutor(num_threads, thread_name_prefix="graph")
        self._running: set[concurrent.futures.Future] = set()
        self._lock = threading.Lock()

    def spin_once(self, timeout_sec: float | None = None) -> None:
        try:
            handler = self.wait_for_ready_callbacks(timeout_sec=timeout_sec)[0]  # (task, entity, node)
        except (ShutdownException, ExternalShutdownException, TimeoutException):
            return
        except (AttributeError, InvalidHandle):
            # rclpy's shutdown destroys the executor's guard condition without waiting for the
            # thread inside this wait, which then fails on it: the end of spin, not an error
            if self._is_shutdown:
                return
            raise
        with self._lock:  # registered before it can run: a callback is never running but uncounted
            future = self._pool.submit(handler)
            self._running.add(future)
        future.add_done_callback(functools.partial(self._finished, handler=handler))

    def _finished(self, future: concurrent.futures.Future, handler: Any) -> None:
        with self._lock:
            self._running.discard(future)
        exc = handler.exception() if hasattr(handler, "exception") else None
        if exc is not None:  # a callback's error: logged, the graph goes on (rclpy re-raises it in spin)
            log.error("a callback raised %s: %s", type(exc).__name__, exc, exc_info=exc)

    def running(self) -> int:
        """Callbacks running now."""
        with self._lock:
            return len(self._running)

    def shutdown(self, timeout_sec: float | None = None) -> bool:
        """Stop taking callbacks, then wait up to ``timeout_sec`` (None: for ever) for those
        running; True when none is left."""
        super().shutdown(timeout_sec=0)
        with self._lock:
            running = list(self._running)
        _done, left = concurrent.futures.wait(running, timeout=timeout_sec)
        self._pool.shutdown(wait=False)
        return not left
