"""How long a stream has been silent, counted on the time its watcher was itself served.

A watchdog that reads ``now - last_arrival`` mistakes its own starvation for its source's
silence: where the source and the watcher share one interpreter (``mission_demo``'s graph, the
tests), a stall of the whole process (every thread queued for the GIL on a loaded machine)
stops the source's publishing and the watcher's deliveries alike, and the thread that polls the
watch may wake before the executor has delivered (or the source re-published) what the stall
held back. So silence is counted on the watcher's own *ticks*: a timer on the executor that
delivers the stream. Between two ticks (or a tick and an arrival) at most ``max_gap_s`` counts;
a longer gap is the watcher's own stall, not evidence about the source. With the watcher served
as usual (ticks every ``max_gap_s`` or sooner) a silent source is judged at ``timeout_s``, as
before; a watcher starved for good still judges it once the plain wall-clock age passes
``timeout_s + grace_s`` (the bound on what its own stalls may excuse).
"""

from __future__ import annotations

import math
import threading

from skypilot.errors import RefusedInputError

#: A gap between two of the watcher's ticks longer than this is its own stall (it ticks at 0.1 s).
MAX_GAP_S = 0.5
#: The most a watcher's own stalls may add to a silent source's timeout (measured stalls of a
#: loaded test process: 0.5-2 s, one of about 2.6 s).
GRACE_S = 3.0


class SilenceWatch:
    """Silence of one stream: :meth:`heard` on each arrival, :meth:`tick` from the watcher's
    executor, :meth:`silent` from any thread. Thread-safe; times are one monotonic clock."""

    def __init__(self, timeout_s: float, max_gap_s: float = MAX_GAP_S, grace_s: float = GRACE_S) -> None:
        for name, value in (("timeout_s", timeout_s), ("max_gap_s", max_gap_s), ("grace_s", grace_s)):
            if not (math.isfinite(value) and value > 0.0):
                raise RefusedInputError(f"{name} must be > 0 s, got {value}")
        self.timeout_s, self.max_gap_s, self.grace_s = timeout_s, max_gap_s, grace_s
        self._lock = threading.Lock()
        self._heard_at = -math.inf  # the last arrival
        self._served_at = -math.inf  # the last arrival or tick: silence is counted up to here
        self._counted = 0.0  # silence since the last arrival, up to _served_at

    def heard(self, t: float) -> None:
        with self._lock:
            self._heard_at = self._served_at = t
            self._counted = 0.0

    def tick(self, t: float) -> None:
        with self._lock:
            self._counted = self._silence(t)
            self._served_at = max(self._served_at, t)

    def silence_s(self, now: float) -> float:
        """The silence counted so far (inf: nothing heard yet)."""
        with self._lock:
            return self._silence(now)

    def silent(self, now: float) -> bool:
        """Nothing heard yet, ``timeout_s`` of counted silence, or the wall-clock age past
        ``timeout_s + grace_s`` (a watcher starved for good)."""
        with self._lock:
            return self._silence(now) > self.timeout_s or now - self._heard_at > self.timeout_s + self.grace_s

    def _silence(self, now: float) -> float:
        if not math.isfinite(self._heard_at):
            return math.inf
        return self._counted + min(max(0.0, now - self._served_at), self.max_gap_s)
