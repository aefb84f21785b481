"""The planner node's instruction-reading thread (:class:`ReadWorker`), so a slow or hanging
instruction reader holds up nothing. Plans are computed by the core's
``skypilot.plan_runner.PlanRunner`` (its worker thread for slow planners).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from concurrent.futures import CancelledError, Future
from concurrent.futures import TimeoutError as FutureTimeout
from typing import TypeVar

from skypilot.plan_runner import PlanRunner, PlanTicket
from skypilot.session import PlanResult

T = TypeVar("T")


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
        self._current: tuple[str, Future, bool] | None = None  # the read in progress
        self._stale: set[Future] = set()  # topic reads an instruction adopted since made old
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

    def supersede(self) -> int:
        """An instruction was just adopted without the worker (the rules alone decided it, while a
        model read was queued or in progress): the topic reads said before it are old. The queued
        ones are cancelled, the one in progress marked :meth:`stale` (its Future completes as
        ever; its adopter drops it). Returns how many. Service reads are kept: a caller waits on
        each."""
        with self._cv:
            old = [q for q in self._queue if q[2]]
            for item in old:
                self._queue.remove(item)
                item[1].cancel()
            if self._current is not None and self._current[2] and not self._current[1].done():
                self._stale.add(self._current[1])
                old.append(self._current)
            self.superseded += len(old)
            return len(old)

    def stale(self, fut: Future) -> bool:
        """Whether ``fut``'s read was superseded by an instruction adopted after it was said."""
        with self._cv:
            if fut in self._stale:
                self._stale.discard(fut)
                return True
            return False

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
                self._current = self._queue.pop(0)
                text, fut, _ = self._current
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
                    self._reading, self._current = False, None
                    self._cv.notify_all()


def reads_on_worker(reading: ReadWorker | None, reader: object, grid: object, text: str) -> bool:
    """Whether the planner node reads ``text`` on its ReadWorker: a model may read it (the
    reader's ``rules_suffice`` is False, or the reader has none). A text the rules alone decide
    is read in the callback, as with the rule parser: milliseconds, and no model is loaded; also
    while the worker is busy (V1 session 20 item 4: an urgent "avoid row 3, fire there" waited
    behind a model read, the first one loading the model, 225 s at load 10): once it is adopted
    the topic reads said before it are superseded (:func:`superseded_note`), so the latest
    instruction still wins."""
    if reading is None:
        return False
    suffice = getattr(reader, "rules_suffice", None)
    if grid is None or not callable(suffice):
        return True
    return not suffice(text, grid.width, grid.height)  # type: ignore[attr-defined]


def superseded_note(reading: ReadWorker | None) -> str:
    """After an instruction is adopted in the callback: drop the topic reads said before it
    (:meth:`ReadWorker.supersede`); what the log line says of them ("" if none)."""
    n = reading.supersede() if reading is not None else 0
    return f" ({n} older instruction(s) still being read dropped)" if n else ""


def wait_for(fut: Future[T], stopping: Callable[[], bool], poll_s: float = 0.05) -> T:
    """``fut.result()``, but giving up (CancelledError) as soon as ``stopping()``: a service
    callback waiting on a read must not hold the executor when the node shuts down."""
    while True:
        try:
            return fut.result(timeout=poll_s)
        except FutureTimeout:
            if stopping():
                fut.cancel()
                raise CancelledError("the node is shutting down") from None


def wait_for_plan(runner: PlanRunner, ticket: PlanTicket, timeout_s: float,
                  stopping: Callable[[], bool]) -> PlanResult | None:
    """The ticket's result; None once ``timeout_s`` (> 0) passed or ``stopping()`` (the plan
    is then abandoned: neither adopted nor published)."""
    deadline = time.monotonic() + timeout_s if timeout_s > 0 else None
    while not ticket.done:
        if stopping() or (deadline is not None and time.monotonic() >= deadline):
            return runner.abandon(ticket)  # its result if it finished meanwhile
        ticket.wait_done(0.05 if deadline is None else max(0.0, min(0.05, deadline - time.monotonic())))
    return ticket.wait(0)
