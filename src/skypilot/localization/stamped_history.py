"""A bounded, time-ordered history of stamped values, looked up at a stamp.

What a node keeps of a stream it must read "as of" another message's instant (the autopilot's
pose at a scan's stamp, the attitude nearest a scan, the fix a scan was cast from), as tf2's
buffer does for transforms. Stamps are numbers in one unit per history (seconds or
nanoseconds); best-effort transport may deliver them out of order, so each is inserted in its
place, and a repeated stamp replaces its value. A stamp that is not a finite number is refused:
it would sort nowhere.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar

from skypilot.errors import RefusedInputError

T = TypeVar("T")


class StampError(RefusedInputError):
    """A stamp that is not a finite number."""


@dataclass(frozen=True)
class Stamped(Generic[T]):
    stamp: float
    value: T


class StampedHistory(Generic[T]):
    """Values by stamp, oldest first, kept to ``max_len`` entries (the oldest stamps go first)
    and to ``horizon`` behind the newest stamp (None: no such bound)."""

    def __init__(self, max_len: int | None = None, horizon: float | None = None) -> None:
        if max_len is not None and max_len < 1:
            raise RefusedInputError(f"max_len must be >= 1 or None, got {max_len}")
        if horizon is not None and not (math.isfinite(horizon) and horizon >= 0.0):
            raise RefusedInputError(f"horizon must be a finite number >= 0 or None, got {horizon}")
        self.max_len, self.horizon = max_len, horizon
        self._stamps: list[float] = []
        self._values: list[T] = []

    def add(self, stamp: float, value: T) -> None:
        """Insert ``value`` at ``stamp`` (StampError for NaN / infinite stamps), then drop what
        falls outside the bounds."""
        if not math.isfinite(stamp):
            raise StampError(f"stamp must be a finite number, got {stamp!r}")
        i = bisect.bisect_left(self._stamps, stamp)
        if i < len(self._stamps) and self._stamps[i] == stamp:
            self._values[i] = value
        else:
            self._stamps.insert(i, stamp)
            self._values.insert(i, value)
        cut = 0
        if self.horizon is not None:
            cut = bisect.bisect_left(self._stamps, self._stamps[-1] - self.horizon)
        if self.max_len is not None:
            cut = max(cut, len(self._stamps) - self.max_len)
        if cut:
            del self._stamps[:cut], self._values[:cut]

    def clear(self) -> None:
        self._stamps.clear()
        self._values.clear()

    def __len__(self) -> int:
        return len(self._stamps)

    def __iter__(self) -> Iterator[Stamped[T]]:
        return (Stamped(s, v) for s, v in zip(self._stamps, self._values, strict=True))

    @property
    def newest(self) -> Stamped[T] | None:
        return Stamped(self._stamps[-1], self._values[-1]) if self._stamps else None

    @property
    def oldest(self) -> Stamped[T] | None:
        return Stamped(self._stamps[0], self._values[0]) if self._stamps else None

    def nearest(self, stamp: float, max_gap: float = math.inf) -> Stamped[T] | None:
        """The entry stamped nearest ``stamp`` (of two equally near, the older), None when
        the history is empty or the nearest is more than ``max_gap`` away."""
        if not self._stamps:
            return None
        i = bisect.bisect_left(self._stamps, stamp)
        candidates = [j for j in (i - 1, i) if 0 <= j < len(self._stamps)]
        j = min(candidates, key=lambda k: abs(self._stamps[k] - stamp))
        if abs(self._stamps[j] - stamp) > max_gap:
            return None
        return Stamped(self._stamps[j], self._values[j])

    def bracket(self, stamp: float) -> tuple[Stamped[T] | None, Stamped[T] | None]:
        """The entries stamped last before and first after ``stamp`` (strictly; None where
        there is none)."""
        lo = bisect.bisect_left(self._stamps, stamp)
        hi = bisect.bisect_right(self._stamps, stamp)
        before = Stamped(self._stamps[lo - 1], self._values[lo - 1]) if lo > 0 else None
        after = Stamped(self._stamps[hi], self._values[hi]) if hi < len(self._stamps) else None
        return before, after

    def interpolated(self, stamp: float, blend: Callable[[T, T, float], T | None],
                     max_span: float = math.inf, hold: float = 0.0) -> T | None:
        """The value at ``stamp``: the entry of that stamp; else ``blend(before, after, w)``
        with ``w`` in (0, 1) between the two entries either side when they are at most
        ``max_span`` apart (``blend`` may refuse with None); outside the kept stamps, the
        nearest end's value within ``hold`` of it; else None."""
        if not self._stamps:
            return None
        first, last = self._stamps[0], self._stamps[-1]
        if stamp <= first:
            return self._values[0] if first - stamp <= hold else None
        if stamp >= last:
            return self._values[-1] if stamp - last <= hold else None
        i = bisect.bisect_left(self._stamps, stamp)
        if self._stamps[i] == stamp:
            return self._values[i]
        t0, t1 = self._stamps[i - 1], self._stamps[i]
        if t1 - t0 > max_span:
            return None
        return blend(self._values[i - 1], self._values[i], (stamp - t0) / (t1 - t0))


def lerp_xy(a: tuple[float, float], b: tuple[float, float], w: float) -> tuple[float, float]:
    """Linear interpolation of two positions (a ``blend`` for :meth:`StampedHistory.interpolated`)."""
    return (a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]))
