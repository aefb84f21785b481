"""A flight judged by the simulator's truth (PX4 SIH's own position, ``sih_truth``).

``truth_entries``: where the true vehicle went against the field, while airborne: entries into
an obstacle cell, a no-fly cell or out of the field (an entry is the step from an allowed cell
into a forbidden one, so a vehicle hovering over an obstacle counts once). ``track_errors``:
how far another track (the radar localizer's fixes, PX4's estimate) was from the truth of the
same instant, and how late it came: the quality of what PX4 flew on. Pure: tracks in, figures out.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from skypilot.grid import Cell, GridMap

AIRBORNE_M = 0.3  # above this height a sample is flying (px4_truth.py's --min-height)
MAX_GAP_NS = 500_000_000  # no truth within this of an instant: that instant is not judged

TruthSample = tuple[int, float, float, float]  # (ns, east, north, height) metres


@dataclass
class TruthEntries:
    """Entries by the truth, with the cells entered (first entry of each, in order)."""

    airborne_samples: int = 0
    obstacle: int = 0
    no_fly: int = 0
    outside: int = 0
    cells: list[Cell] = field(default_factory=list)

    def line(self) -> str:
        return (f"by SIH's truth ({self.airborne_samples} airborne samples): {self.obstacle} obstacle, "
                f"{self.no_fly} no-fly, {self.outside} outside entries"
                + (f" (cells {', '.join(map(str, self.cells))})" if self.cells else ""))


def truth_entries(track: Iterable[TruthSample], grid: GridMap, no_fly: frozenset[Cell],
                  airborne_m: float = AIRBORNE_M) -> TruthEntries:
    out = TruthEntries()
    previous = "ok"
    for _ns, x, y, z in track:
        if z <= airborne_m:
            previous = "ok"
            continue
        out.airborne_samples += 1
        cell = (math.floor((x - grid.origin[0]) / grid.resolution), math.floor((y - grid.origin[1]) / grid.resolution))
        kind = ("outside" if not grid.in_bounds(cell) else "obstacle" if not grid.is_free(cell)
                else "no_fly" if cell in no_fly else "ok")
        if kind != "ok" and kind != previous:
            setattr(out, kind, getattr(out, kind) + 1)
            if grid.in_bounds(cell) and cell not in out.cells:
                out.cells.append(cell)
        previous = kind
    return out


@dataclass(frozen=True)
class Percentiles:
    n: int
    p50: float
    p95: float
    max: float

    @staticmethod
    def of(values: Sequence[float]) -> Percentiles | None:
        if not values:
            return None
        v = sorted(values)
        return Percentiles(len(v), v[len(v) // 2], v[min(len(v) - 1, int(0.95 * len(v)))], v[-1])


class TruthTrack:
    """The truth by time, interpolated between samples (``at``)."""

    def __init__(self, samples: Iterable[TruthSample]) -> None:
        self.samples = sorted(samples)
        self.times = [s[0] for s in self.samples]

    def at(self, ns: int) -> tuple[float, float] | None:
        if not self.samples:
            return None
        i = bisect.bisect_left(self.times, ns)
        if i == 0 or i == len(self.times):
            near = self.samples[0] if i == 0 else self.samples[-1]
            return (near[1], near[2]) if abs(near[0] - ns) <= MAX_GAP_NS else None
        (t0, x0, y0, _), (t1, x1, y1, _) = self.samples[i - 1], self.samples[i]
        if t1 - t0 > MAX_GAP_NS:
            return None
        w = (ns - t0) / (t1 - t0) if t1 > t0 else 0.0
        return x0 + w * (x1 - x0), y0 + w * (y1 - y0)


@dataclass(frozen=True)
class TrackErrors:
    """A track against the truth: the error at the instant it describes (``at_stamp``), at the
    instant it arrived (``at_arrival``: what a consumer of it saw), and its age on arrival."""

    at_stamp: Percentiles | None
    at_arrival: Percentiles | None
    latency_s: Percentiles | None


def airborne_window(track: Iterable[TruthSample], airborne_m: float = AIRBORNE_M) -> tuple[int, int] | None:
    """From the first to the last airborne truth sample (take-off to landing), in ns."""
    times = [ns for ns, _x, _y, z in track if z > airborne_m]
    return (times[0], times[-1]) if times else None


def track_errors(truth: TruthTrack, track: Iterable[tuple[int, int, float, float]],
                 window: tuple[int, int] | None = None) -> TrackErrors:
    """``track``: (arrival ns, stamp ns, x, y) of each pose; a stamp 0 is taken as its arrival.
    ``window``: only poses that arrived in it (ns) are judged."""
    at_stamp: list[float] = []
    at_arrival: list[float] = []
    latency: list[float] = []
    for arrived, stamp, x, y in track:
        if window is not None and not window[0] <= arrived <= window[1]:
            continue
        stamp = stamp or arrived
        for when, out in ((stamp, at_stamp), (arrived, at_arrival)):
            where = truth.at(when)
            if where is not None:
                out.append(math.hypot(x - where[0], y - where[1]))
        latency.append((arrived - stamp) * 1e-9)
    return TrackErrors(Percentiles.of(at_stamp), Percentiles.of(at_arrival), Percentiles.of(latency))
