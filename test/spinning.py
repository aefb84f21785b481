"""An executor spun on a thread of its own, for tests whose nodes must run while the test thread
waits (a multi-threaded graph as mission_demo spins it).

Why not ``threading.Thread(target=executor.spin)``: rclpy Jazzy (7.1) ends ``spin`` on any
exception out of a callback (MultiThreadedExecutor re-raises it from ``spin_once``), and three
things the tests did raised one in the executor's own thread: a node added to a spinning
executor, then removed and destroyed from the test thread (InvalidHandle: "cannot use Destroyable
because destruction was requested"; reproduced: a node added, removed and destroyed every few ms
beside a spinning executor ended its spin within 3 to 6 cycles, 3 runs of 3); a timer cancelled from
the test thread ("failed to call timer: timer is canceled", rclpy#1485); and ``shutdown`` called
while the thread spins (it destroys the executor's guard condition without waiting for that
thread). So: the loop here is ``spin_once`` until ``stop``, which ends the thread before anything
is shut down or destroyed; an exception ends it with its traceback kept in ``error`` (and, by
test/conftest.py, fails the test); ``assert_alive`` says so in a test's own words."""

from __future__ import annotations

import threading
import traceback
from typing import Any


class Spinner:
    """``Spinner(executor).start()``; ``stop()`` before ``executor.shutdown()`` and the nodes'
    ``destroy_node()``. Nodes are added before ``start`` or from a callback, never removed or
    destroyed while it runs."""

    def __init__(self, executor: Any, name: str = "spinner") -> None:
        self.executor = executor
        self.error = ""
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._run, name=name, daemon=True)

    def start(self) -> Spinner:
        self.thread.start()
        return self

    def _run(self) -> None:
        try:
            while not self._stop.is_set() and self.executor.context.ok():  # ok: as spin() (Ctrl-C)
                self.executor.spin_once(timeout_sec=0.05)
        except BaseException:
            self.error = traceback.format_exc()
            raise

    def alive(self) -> bool:
        return self.thread.is_alive() and not self.error

    def assert_alive(self) -> None:
        assert self.alive(), f"the executor's thread ended: {self.error or 'no exception (stopped?)'}"

    def stop(self, timeout_s: float = 10.0) -> None:
        """End the loop and wait for it (one ``spin_once`` in flight: 0.05 s, or its callback)."""
        self._stop.set()
        if self.thread.is_alive():
            self.thread.join(timeout=timeout_s)
