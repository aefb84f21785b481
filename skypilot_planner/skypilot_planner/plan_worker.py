"""One background thread that runs the planner node's replans, so a slow planner (an LLM
generating for a second or more) does not hold up the node's callbacks.

Requests coalesce: while a plan is being computed, further requests leave one pending (the
latest reason wins), because a plan computed from an older map or pose is superseded anyway.
"""

from __future__ import annotations

import threading
from collections.abc import Callable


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
