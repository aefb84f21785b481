"""Background threads of the planner node: one runs its replans, so a slow planner (an LLM
generating for a second or more) does not hold up the node's callbacks; one reads its
instructions (:class:`ReadWorker`), so a slow or hanging instruction reader holds up nothing.

Requests coalesce: while a plan is being computed, further requests leave one pending (the
latest reason wins), because a plan computed from an older map or pose is superseded anyway.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from concurrent.futures import CancelledError, Future
from concurrent.futures import TimeoutError as FutureTimeout


class PlanWorker:
    """Runs ``work(reason)`` on its own thread for the latest request; never two at once."""

    def __init__(self, work: Callable[[str], None], on_error: Callable[[BaseException], None]) -> None:
        self._work = work
        self._on_error = on_error
        self._wake = threading.Condition()
        self._pending: str | None = None
        self._busy = False
        self._stopped = False
        self.runs = 0  # plans computed
        self.coalesced = 0  # requests that replaced a pending one
        self._thread = threading.Thread(target=self._loop, name="planner-worker", daemon=True)
        self._thread.start()

    def request(self, reason: str) -> None:
        with self._wake:
            if self._pending is not None:
                self.coalesced += 1
            self._pending = reason
            self._wake.notify()

    @property
    def busy(self) -> bool:
        """A plan is being computed or one is waiting."""
        with self._wake:
            return self._busy or self._pending is not None

    def wait_idle(self, timeout_s: float) -> bool:
        """Block until nothing is computing or pending (tests, shutdown); False on timeout."""
        with self._wake:
            return self._wake.wait_for(lambda: not self._busy and self._pending is None, timeout_s)

    def stop(self, timeout_s: float = 5.0) -> None:
        with self._wake:
            self._stopped = True
            self._pending = None
            self._wake.notify_all()
        self._thread.join(timeout_s)

    def _loop(self) -> None:
        while True:
            with self._wake:
                self._wake.wait_for(lambda: self._stopped or self._pending is not None)
                if self._stopped:
                    return
                reason, self._pending, self._busy = self._pending, None, True
            try:
                self._work(reason)
                self.runs += 1
            except BaseException as exc:  # noqa: BLE001 - the worker outlives any one plan
                self._on_error(exc)
            finally:
                with self._wake:
                    self._busy = False
                    self._wake.notify_all()


class ReadWorker:
    """Reads instructions on its own daemon thread, in the order they came, so the callback
    that receives one (and the executor's threads) never wait on a reader that may take seconds
    (a model) or hang (a server that never answers). ``submit`` returns a Future of
    ``read(text)``; a ``coalesce`` submission (the instruction topic) replaces a pending
    ``coalesce`` one, whose Future is cancelled. ``stop`` cancels what is pending and calls
    ``on_stop`` (e.g. the reader's cancel) without waiting for a read in progress: the thread is
    a daemon, so a process shutting down is never held by it."""

    def __init__(self, read: Callable[[str], object], on_stop: Callable[[], None] | None = None) -> None:
        self._read = read
        self._on_stop = on_stop
        self._cv = threading.Condition()
        self._queue: list[tuple[str, Future, bool]] = []
        self._stopped = False
        self.reads = 0  # instructions read (refused ones too)
        self.superseded = 0  # topic instructions replaced before they were read
        self._thread = threading.Thread(target=self._loop, name="instruction-reader", daemon=True)
        self._thread.start()

    def submit(self, text: str, coalesce: bool = False) -> Future:
        fut: Future = Future()
        with self._cv:
            if self._stopped:
                fut.cancel()
                return fut
            if coalesce:
                for item in [q for q in self._queue if q[2]]:
                    self._queue.remove(item)
                    item[1].cancel()
                    self.superseded += 1
            self._queue.append((text, fut, coalesce))
            self._cv.notify()
        return fut

    @property
    def busy(self) -> bool:
        with self._cv:
            return bool(self._queue) or self._reading

    _reading = False

    def stop(self) -> None:
        with self._cv:
            self._stopped = True
            for _, fut, _ in self._queue:
                fut.cancel()
            self._queue.clear()
            self._cv.notify_all()
        if self._on_stop is not None:
            self._on_stop()

    def _loop(self) -> None:
        while True:
            with self._cv:
                self._cv.wait_for(lambda: self._stopped or bool(self._queue))
                if self._stopped:
                    return
                text, fut, _ = self._queue.pop(0)
                self._reading = True
            try:
                if fut.set_running_or_notify_cancel():
                    try:
                        fut.set_result(self._read(text))
                    except BaseException as exc:  # noqa: BLE001 - the Future carries it to the caller
                        fut.set_exception(exc)
                    self.reads += 1
            finally:
                with self._cv:
                    self._reading = False
                    self._cv.notify_all()


def wait_for(fut: Future, stopping: Callable[[], bool], poll_s: float = 0.05) -> object:
    """``fut.result()``, but giving up (CancelledError) as soon as ``stopping()``: a service
    callback waiting on a read must not hold the executor when the node shuts down."""
    while True:
        try:
            return fut.result(timeout=poll_s)
        except FutureTimeout:
            if stopping():
                fut.cancel()
                raise CancelledError("the node is shutting down") from None
