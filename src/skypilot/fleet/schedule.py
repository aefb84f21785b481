"""When each drone is in which cell: the time-expanded form of the fleet's walks.

A drone flies its points (cell units, from its start) at its speed and may hold at a point
(``holds[k]``: seconds waited at point k before flying on). It is in a cell from the moment it
crosses into it (half-way between the last point outside and the first point inside, in time)
until it crosses out; it is in its start cell from time 0 and in its last cell until
``dwell_s`` after it arrives (landing there). Two drones on one altitude conflict when they are
in the same cell at overlapping times, widened by ``margin_s`` on each side: a swap of two
neighbouring cells (each flying into the other's) overlaps too, and so does a drone entering a
cell at the instant another leaves it (one cell behind is too close to count as apart).
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

from skypilot.compliance import cell_of
from skypilot.fleet.walk import DroneWalk
from skypilot.grid import Cell


@dataclass(frozen=True)
class Stay:
    """Drone ``drone`` is in ``cell`` from ``t_in`` to ``t_out`` (s); ``first``/``last``: its points there."""

    drone: int
    cell: Cell
    t_in: float
    t_out: float
    first: int
    last: int


@dataclass(frozen=True)
class Conflict:
    """Two drones in one cell at once: who, where and when (the overlap, seconds)."""

    a: int
    b: int
    cell: Cell
    t0: float
    t1: float

    def describe(self, names: list[str]) -> str:
        return f"{names[self.a]} and {names[self.b]} both in cell {self.cell} at t = {self.t0:.1f}-{self.t1:.1f} s"


def point_times(walk: DroneWalk, holds: dict[int, float], resolution_m: float) -> list[float]:
    """Arrival time at each point (s); a hold at point k delays every later point."""
    step = resolution_m / walk.drone.speed_m_s
    times = [0.0]
    t = 0.0
    pts = walk.points
    for k in range(1, len(pts)):
        t += holds.get(k - 1, 0.0)
        a, b = pts[k - 1], pts[k]
        t += step * ((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) ** 0.5
        times.append(t)
    return times


def stays(i: int, walk: DroneWalk, holds: dict[int, float], resolution_m: float, dwell_s: float) -> list[Stay]:
    """Drone ``i``'s stays, in time order."""
    times = point_times(walk, holds, resolution_m)
    cells = [cell_of(p) for p in walk.points]
    out: list[Stay] = []
    first, t_in = 0, 0.0
    for k in range(1, len(cells) + 1):
        if k < len(cells) and cells[k] == cells[first]:
            continue
        if k == len(cells):
            out.append(Stay(i, cells[first], t_in, times[-1] + dwell_s, first, k - 1))
            break
        leave = times[k - 1] + holds.get(k - 1, 0.0)
        cross = 0.5 * (leave + times[k])
        out.append(Stay(i, cells[first], t_in, cross, first, k - 1))
        first, t_in = k, cross
    return out


def apart(walks: list[DroneWalk], a: int, b: int) -> bool:
    """Drones on different configured altitude layers never meet."""
    la, lb = walks[a].drone.layer, walks[b].drone.layer
    return la is not None and lb is not None and la != lb


def find_conflicts(walks: list[DroneWalk], holds: list[dict[int, float]], resolution_m: float, dwell_s: float,
                   margin_s: float) -> list[Conflict]:
    """Every pair of stays of two drones in one cell at overlapping (widened) times."""
    by_cell: dict[Cell, list[Stay]] = defaultdict(list)
    for i, w in enumerate(walks):
        for s in stays(i, w, holds[i], resolution_m, dwell_s):
            by_cell[s.cell].append(s)
    found: list[Conflict] = []
    for cell, group in by_cell.items():
        for x in range(len(group)):
            for y in range(x + 1, len(group)):
                p, q = group[x], group[y]
                if p.drone == q.drone or apart(walks, p.drone, q.drone):
                    continue
                if p.t_in < q.t_out + margin_s and q.t_in < p.t_out + margin_s:
                    a, b = sorted((p.drone, q.drone))
                    found.append(Conflict(a, b, cell, max(p.t_in, q.t_in), min(p.t_out, q.t_out)))
    return sorted(found, key=lambda c: (c.t0, c.a, c.b, c.cell))
