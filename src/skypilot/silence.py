"""How long a stream has been silent, counted on the time its watcher was itself served.

A watchdog that reads ``now - last_arrival`` mistakes its own starvation for its source's
silence: where the source and the watcher share one interpreter (``mission_demo``'s graph, the
tests), a stall of the whole process (every thread queued for the GIL on a loaded machine)
stops the source's sending and the watcher's reading alike, and the thread that polls the
watch may wake before the watcher has read (or the source re-sent) what the stall held back.
So silence is counted on the watcher's own *ticks* (a :class:`ServedClock`: a timer on the
executor that delivers the stream, or each turn of the loop that reads a socket). Between two
ticks (or a tick and an arrival) at most ``max_gap_s`` counts; a longer gap is the watcher's own
stall, not evidence about the source. With the watcher served as usual (ticks every
``max_gap_s`` or sooner) a silent source is judged at ``timeout_s``, as before; a watcher
starved for good still judges it once the plain wall-clock age passes ``timeout_s + grace_s``
(the bound on what its own stalls may excuse).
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


def _positive(name: str, value: float) -> None:
    if not (math.isfinite(value) and value > 0.0):
        raise RefusedInputError(f"{name} must be > 0 s, got {value}")


class ServedClock:
    """Time that passes only while its owner is served: :meth:`tick` from the owner's thread,
    :meth:`read` from any; of each gap between two ticks at most ``max_gap_s`` counts. Several
    :class:`SilenceWatch` can share one (streams read by one loop). Thread-safe."""

    def __init__(self, max_gap_s: float = MAX_GAP_S) -> None:
        _positive("max_gap_s", max_gap_s)
        self.max_gap_s = max_gap_s
        self._lock = threading.Lock()
        self._served_at = -math.inf  # the last tick (monotonic)
        self._value = 0.0  # the served time counted up to _served_at

    def tick(self, t: float) -> None:
        with self._lock:
            self._value = self._read(t)
            self._served_at = max(self._served_at, t)

    def read(self, t: float) -> float:
        with self._lock:
            return self._read(t)

    def _read(self, t: float) -> float:
        if not math.isfinite(self._served_at):
            return self._value
        return self._value + min(max(0.0, t - self._served_at), self.max_gap_s)


class SilenceWatch:
    """Silence of one stream: :meth:`heard` on each arrival (it serves the clock too),
    :meth:`tick` from the watcher's executor (or a shared ``clock`` ticked by the reading loop),
    :meth:`silent` from any thread. Thread-safe; times are one monotonic clock."""

    def __init__(self, timeout_s: float, max_gap_s: float = MAX_GAP_S, grace_s: float = GRACE_S,
                 clock: ServedClock | None = None) -> None:
        for name, value in (("timeout_s", timeout_s), ("grace_s", grace_s)):
            _positive(name, value)
        self.timeout_s, self.grace_s = timeout_s, grace_s
        self.clock = clock if clock is not None else ServedClock(max_gap_s)
        self._lock = threading.Lock()
        self._heard_at = -math.inf  # the last arrival (monotonic)
        self._heard_served = 0.0  # the clock's reading at the last arrival

    def heard(self, t: float) -> None:
        self.clock.tick(t)
        with self._lock:
            self._heard_at, self._heard_served = t, self.clock.read(t)

    def tick(self, t: float) -> None:
        self.clock.tick(t)

    def silence_s(self, now: float) -> float:
        """The silence counted so far (inf: nothing heard yet)."""
        with self._lock:
            heard_at, heard_served = self._heard_at, self._heard_served
        if not math.isfinite(heard_at):
            return math.inf
        return max(0.0, self.clock.read(now) - heard_served)

    def silent(self, now: float) -> bool:
        """Nothing heard yet, ``timeout_s`` of counted silence, or the wall-clock age past
        ``timeout_s + grace_s`` (a watcher starved for good)."""
        with self._lock:
            heard_at = self._heard_at
        return self.silence_s(now) > self.timeout_s or now - heard_at > self.timeout_s + self.grace_s
