"""Conflicts in what was flown: two drones in one cell at the same moment, read from tracks.

The tracks are the vehicles' true positions sampled together (one clock, every drone at each
instant), as cells. A conflict is a pair of drones in one cell at a sample, or a pair that
swapped two cells between two samples (they passed each other on the border); consecutive
samples of one meeting count once.
"""

from __future__ import annotations

from dataclasses import dataclass

from skypilot.grid import Cell

Sample = tuple[float, dict[str, Cell]]  # time (s), each drone's cell at that time
Point = tuple[float, float]
PointSample = tuple[float, dict[str, Point]]  # time (s), each drone's position (cell units: integers are centres)


@dataclass(frozen=True)
class FlownConflict:
    a: str
    b: str
    cell: Cell
    t0: float
    t1: float

    def describe(self) -> str:
        return f"{self.a} and {self.b} both in cell {self.cell} at t = {self.t0:.2f}-{self.t1:.2f} s (flown)"


def flown_conflicts(samples: list[Sample]) -> list[FlownConflict]:
    """Every meeting of two drones in one cell in the sampled tracks (module docstring)."""
    out: list[FlownConflict] = []
    open_: dict[tuple[str, str, Cell], tuple[float, float]] = {}
    prev: dict[str, Cell] = {}
    for t, cells in samples:
        now: set[tuple[str, str, Cell]] = set()
        names = sorted(cells)
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                if cells[a] == cells[b]:
                    now.add((a, b, cells[a]))
                elif prev.get(a) == cells[b] and prev.get(b) == cells[a]:
                    now.add((a, b, cells[a]))  # swapped through each other's cells
        for key in now:
            t0, _ = open_.get(key, (t, t))
            open_[key] = (t0, t)
        for key in [k for k in open_ if k not in now]:
            t0, t1 = open_.pop(key)
            out.append(FlownConflict(key[0], key[1], key[2], t0, t1))
        prev = dict(cells)
    out += [FlownConflict(k[0], k[1], k[2], t0, t1) for k, (t0, t1) in open_.items()]
    return sorted(out, key=lambda c: (c.t0, c.a, c.b))


def flown_trajectory(samples: list[PointSample]) -> list[Point]:
    """The fleet's union of flown paths in time order (at one sample, the drones by name), the
    form ``skypilot.compliance.compliance`` reads E from: a region is covered or swept by
    whoever flew it, and one drone entering an avoid cell is a violation of the fleet."""
    return [pts[n] for _, pts in samples for n in sorted(pts)]
