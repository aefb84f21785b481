"""Runs a planning session's plans, one at a time, in the caller's thread or on one worker.

One lock, :attr:`PlanRunner.lock`, guards the session: every read or write of its state holds
it (the planner node's callbacks take it for each message). A plan is a snapshot under the
lock, a compute, then adopt and publish under the lock (so plans go out in the order they are
numbered). Where the compute runs is the one mode switch:

* inline (``background`` off): in the caller's thread, holding the lock (fast planners, a few
  milliseconds; inputs wait for the plan, which keeps recorded missions reproducible);
* background: on the runner's single worker thread, WITHOUT the lock, so inputs keep arriving
  during a slow plan (an LLM). Once on, every plan goes to the worker, so two computations
  never overlap (planners keep caches) and no second lock is needed.

Replans coalesce (a plan from an older pose is superseded anyway: the latest reason wins);
requests (:meth:`PlanRunner.submit`) are answered in order through a :class:`PlanTicket`, which
the caller may abandon: its result is then neither adopted nor published.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

from skypilot.session import PlanCode, PlanJob, PlanningSession, PlanResult, compute, failed

Publish = Callable[[str, PlanResult], None]  # (reason, result) after an adopting plan, under the lock


@dataclass(frozen=True)
class PlanOrder:
    """One plan to make: its horizon, why, whether its result becomes the plan in force
    (``adopt``; a query leaves the session as it was), and an instruction read for it alone."""

    horizon: int | None
    reason: str
    adopt: bool = True
    reading: tuple | None = None  # (text, spec, spec JSON) of a query's instruction


class PlanTicket:
    """A submitted plan: ``wait`` for its result; ``PlanRunner.abandon`` gives up on it."""

    def __init__(self, order: PlanOrder) -> None:
        self.order = order
        self.result: PlanResult | None = None
        self.error: BaseException | None = None  # a fault of the planner, raised again by ``wait``
        self.abandoned = False
        self._done = threading.Event()

    def finish(self, result: PlanResult | None, error: BaseException | None = None) -> None:
        self.result, self.error = result, error
        self._done.set()

    @property
    def done(self) -> bool:
        return self._done.is_set()

    def wait_done(self, timeout_s: float | None = None) -> bool:
        """Block until done (True) or ``timeout_s`` passed (False); raises nothing."""
        return self._done.wait(timeout_s)

    def wait(self, timeout_s: float | None = None) -> PlanResult | None:
        """The result, or None when not done within ``timeout_s``; a fault is raised here."""
        if not self._done.wait(timeout_s):
            return None
        if self.error is not None:
            raise self.error
        return self.result


class PlanRunner:
    """Makes ``session``'s plans (see the module docstring for the lock and the two modes)."""

    def __init__(self, session: PlanningSession, publish: Publish,
                 on_fault: Callable[[BaseException], None], background: bool = False) -> None:
        self.session = session
        self.lock = threading.RLock()
        self._publish = publish
        self._on_fault = on_fault
        self._wake = threading.Condition(self.lock)
        self._pending: PlanOrder | None = None  # the coalesced replan
        self._queue: list[PlanTicket] = []
        self._busy = False
        self._stopped = False
        self._thread: threading.Thread | None = None
        self.runs = 0  # plans computed on the worker
        self.coalesced = 0  # replans that replaced a pending one
        if background:
            self.start_background()

    @property
    def background(self) -> bool:
        return self._thread is not None

    def start_background(self) -> None:
        """Compute every plan on the worker from now on (a slow planner set in flight)."""
        with self.lock:
            if self._thread is None:
                self._thread = threading.Thread(target=self._loop, name="planner-worker", daemon=True)
                self._thread.start()

    # -- requests -----------------------------------------------------------------------------
    def replan(self, horizon: int | None, reason: str) -> PlanResult | None:
        """Plan, adopt and publish; inline now (the result), in background later (None)."""
        with self.lock:
            if self._thread is None:
                return self._make(PlanOrder(horizon, reason))
            if self._pending is not None:
                self.coalesced += 1
            self._pending = PlanOrder(horizon, reason)
            self._wake.notify_all()
            return None

    def submit(self, order: PlanOrder) -> PlanTicket:
        """A plan request answered through its ticket: inline done on return, in background
        queued behind the plan in progress (faults go to the ticket, not ``on_fault``)."""
        ticket = PlanTicket(order)
        with self.lock:
            if self._stopped:
                ticket.finish(failed(PlanCode.UNAVAILABLE, "the planner is shutting down"))
            elif self._thread is None:
                try:
                    ticket.finish(self._make(order))
                except Exception as exc:  # noqa: BLE001 - a fault travels with its ticket
                    ticket.finish(None, exc)
            else:
                self._queue.append(ticket)
                self._wake.notify_all()
        return ticket

    def abandon(self, ticket: PlanTicket) -> PlanResult | None:
        """Give up on ``ticket``: its plan is neither adopted nor published. Returns its result
        when it finished before the abandonment (then it stands)."""
        with self.lock:
            if ticket.done:
                return ticket.wait(0)
            ticket.abandoned = True
            if ticket in self._queue:
                self._queue.remove(ticket)
            ticket.finish(failed(PlanCode.TIMEOUT, "abandoned before it was planned"))
            return None

    # -- state --------------------------------------------------------------------------------
    @property
    def busy(self) -> bool:
        """A plan is being computed on the worker or one is waiting."""
        with self.lock:
            return self._busy or self._pending is not None or bool(self._queue)

    def wait_idle(self, timeout_s: float) -> bool:
        """Block until the worker has nothing to do (tests, shutdown); False on timeout."""
        with self._wake:
            return self._wake.wait_for(lambda: not (self._busy or self._pending is not None or self._queue), timeout_s)

    def stop(self, timeout_s: float = 5.0) -> None:
        """No more plans: pending ones are dropped, waiting tickets answered UNAVAILABLE."""
        with self._wake:
            self._stopped = True
            self._pending = None
            for ticket in self._queue:
                ticket.finish(failed(PlanCode.UNAVAILABLE, "the planner is shutting down"))
            self._queue.clear()
            self._wake.notify_all()
        if self._thread is not None:
            self._thread.join(timeout_s)

    # -- making one plan ----------------------------------------------------------------------
    def _make(self, order: PlanOrder) -> PlanResult:
        """Inline: snapshot, compute, adopt and publish, all under the lock (held by the caller)."""
        job = self.session.snapshot(order.horizon, order.reading)
        result = job if isinstance(job, PlanResult) else compute(job)
        return self._conclude(order, job, result)

    def _conclude(self, order: PlanOrder, job: PlanJob | PlanResult, result: PlanResult) -> PlanResult:
        """Under the lock: an adopting order's result is adopted and published; a query's is not."""
        if not order.adopt:
            return result
        if isinstance(job, PlanJob):
            result = self.session.adopt(job, result)
        self._publish(order.reason, result)
        return result

    def _next(self) -> tuple[PlanOrder, PlanTicket | None] | None:
        """The next order for the worker (under the lock): requests first, then the replan."""
        if self._queue:
            ticket = self._queue.pop(0)
            return ticket.order, ticket
        if self._pending is not None:
            order, self._pending = self._pending, None
            return order, None
        return None

    def _loop(self) -> None:
        while True:
            with self._wake:
                self._wake.wait_for(lambda: self._stopped or self._pending is not None or bool(self._queue))
                if self._stopped:
                    return
                order, ticket = self._next()  # type: ignore[misc]  # the wait says there is one
                self._busy = True
                job = self.session.snapshot(order.horizon, order.reading)
            try:
                self._work(order, ticket, job)
            finally:
                with self._wake:
                    self._busy = False
                    self._wake.notify_all()

    def _work(self, order: PlanOrder, ticket: PlanTicket | None, job: PlanJob | PlanResult) -> None:
        """Compute without the lock, conclude under it; a fault goes to the ticket or ``on_fault``."""
        try:
            result = job if isinstance(job, PlanResult) else compute(job)
        except Exception as exc:  # noqa: BLE001 - the worker outlives any one plan
            self.runs += 1
            if ticket is not None:
                ticket.finish(None, exc)
            else:
                self._on_fault(exc)
            return
        self.runs += 1
        with self.lock:
            if ticket is not None and ticket.abandoned:
                return  # the caller gave up: nothing adopted, nothing published
            if self._stopped:  # shut down meanwhile: nothing adopted, nothing published
                if ticket is not None:
                    ticket.finish(failed(PlanCode.UNAVAILABLE, "the planner is shutting down"))
                return
            try:
                result = self._conclude(order, job, result)
            except Exception as exc:  # noqa: BLE001 - publishing failed: reported like a fault
                if ticket is None:
                    self._on_fault(exc)
                    return
                ticket.finish(None, exc)
                return
            if ticket is not None:
                ticket.finish(result)
