"""A multi-threaded executor whose shutdown waits, bounded, for the callbacks in flight.

rclpy Jazzy's ``Executor.shutdown`` returns without waiting for callbacks that are running (a
scan being matched, an action goal's mission): destroying their nodes then makes those
callbacks fail on destroyed handles. This executor is built on the public extension point
(``wait_for_ready_callbacks``) with a pool of its own, so it knows what is still running.
Jazzy's shutdown also destroys the executor's guard condition at once, and every callback
already handed to the pool triggers it as it starts: a callback queued behind a busy one then
failed on it ("a callback raised InvalidHandle", the demo's teardown). So this shutdown first
stops taking callbacks, waits for those handed over, and only then lets rclpy tear down.
"""

from __future__ import annotations

import concurrent.futures
import functools
import logging
import threading
import time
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
        self._stopping = threading.Event()  # shutdown began: no new callback is handed over

    def spin_once(self, timeout_sec: float | None = None) -> None:
        if self._stopping.is_set():  # shutdown waits for the callbacks handed over; spin ends after it
            self._stopping.wait(0.05 if timeout_sec is None else min(0.05, timeout_sec))
            return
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
            if self._stopping.is_set():  # its wait began before the shutdown: not handed over (the
                return  # pool may be gone; shutdown takes no new callbacks)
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
        """Stop taking callbacks, wait up to ``timeout_sec`` (None: for ever) for those handed
        over (running or queued), then shut down; True when none is left."""
        with self._lock:  # after this no spin thread hands a callback over (spin_once checks it)
            self._stopping.set()
        deadline = None if timeout_sec is None else time.monotonic() + timeout_sec
        left: set[concurrent.futures.Future] = set()
        while True:
            with self._lock:
                running = set(self._running)
            if not running:
                break
            wait_s = None if deadline is None else max(0.0, deadline - time.monotonic())
            _done, left = concurrent.futures.wait(running, timeout=wait_s)
            if left:
                break
        super().shutdown(timeout_sec=0)  # destroys the guard condition those callbacks trigger
        self._pool.shutdown(wait=False)
        return not left
