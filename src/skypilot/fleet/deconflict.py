"""Deconfliction: holds inserted so that no two drones on one altitude share a cell at a time.

Drones are taken in a priority order; each keeps its schedule and reserves its stays, and each
later drone, at its first stay that meets a reserved one, holds at its previous cell until the
other has left (plus the margin), then the check runs again from the start, until it meets
none; a drone that meets another while holding holds one cell earlier instead (the hold moves
back along its walk, the times after it unchanged). A meeting in a drone's start cell cannot be waited out; nor can one that keeps pushing
back (a corridor met head-on): after ``MAX_HOLDS`` holds the drone's conflicts are reported as
unresolved, never hidden. The check (``find_conflicts``) then runs on the whole result, so what
is published says how many conflicts were found, how many holds resolved them and how many are
left.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from skypilot.fleet.schedule import Conflict, Stay, apart, find_conflicts, point_times, stays
from skypilot.fleet.walk import DroneWalk

MAX_HOLDS = 200  # holds tried per drone before its conflicts are reported as unresolved
PERMUTE_MAX = 4  # up to this many drones every priority order is tried (24 orders)


@dataclass
class Deconfliction:
    """The holds (per drone: point index -> seconds), the conflicts of the walks as planned and
    those left after the holds, and each drone's time with its holds."""

    holds: list[dict[int, float]]
    found: list[Conflict]
    left: list[Conflict]
    seconds: list[float] = field(default_factory=list)

    @property
    def resolved(self) -> int:
        return len(self.found) - len(self.left)

    @property
    def hold_s(self) -> float:
        return float(sum(sum(h.values()) for h in self.holds))


def deconflict(walks: list[DroneWalk], resolution_m: float, dwell_s: float, margin_s: float) -> Deconfliction:
    """Holds that clear every conflict waiting can clear. The priority order (who keeps its
    schedule) is chosen among every order for up to ``PERMUTE_MAX`` drones, else longest walk
    first: fewest conflicts left, then the shortest makespan with the holds."""
    none: list[dict[int, float]] = [{} for _ in walks]
    found = find_conflicts(walks, none, resolution_m, dwell_s, margin_s)
    if not found:
        return Deconfliction(none, [], [], [point_times(w, {}, resolution_m)[-1] for w in walks])
    n = len(walks)
    longest = tuple(sorted(range(n), key=lambda i: (-walks[i].seconds, i)))
    orders = [longest] + ([p for p in itertools.permutations(range(n)) if p != longest] if n <= PERMUTE_MAX else [])
    floor = max(w.seconds for w in walks)  # no order can end sooner than the longest walk
    best: Deconfliction | None = None
    for order in orders:
        d = _with_order(walks, order, found, resolution_m, dwell_s, margin_s)
        if best is None or (len(d.left), max(d.seconds)) < (len(best.left), max(best.seconds)):
            best = d
        if not best.left and max(best.seconds) <= floor + 1e-9:
            break  # the holds cost the mission nothing: no other order can do better
    assert best is not None
    return best


def _with_order(walks: list[DroneWalk], order: tuple[int, ...], found: list[Conflict], resolution_m: float,
                dwell_s: float, margin_s: float) -> Deconfliction:
    holds: list[dict[int, float]] = [{} for _ in walks]
    reserved: list[Stay] = []
    for i in order:
        holds[i] = _hold_until_clear(i, walks, reserved, resolution_m, dwell_s, margin_s)
        reserved += stays(i, walks[i], holds[i], resolution_m, dwell_s)
    left = find_conflicts(walks, holds, resolution_m, dwell_s, margin_s)
    return Deconfliction(holds, found, left, [point_times(w, holds[i], resolution_m)[-1] for i, w in enumerate(walks)])


def _hold_until_clear(i: int, walks: list[DroneWalk], reserved: list[Stay], resolution_m: float, dwell_s: float,
                      margin_s: float) -> dict[int, float]:
    """Holds for drone ``i`` that keep its stays clear of ``reserved`` (as far as waiting can)."""
    holds: dict[int, float] = {}
    others = [r for r in reserved if not apart(walks, i, r.drone)]
    for _ in range(MAX_HOLDS):
        hit = _first_meeting(stays(i, walks[i], holds, resolution_m, dwell_s), others, margin_s)
        if hit is None:
            return holds
        mine, theirs, prev = hit
        if prev is None:
            return holds  # met in its start cell: waiting cannot help; left for the report (or a re-route)
        if mine.last in holds:  # it meets the other while holding here: hold one cell earlier instead
            holds[prev.last] = holds.get(prev.last, 0.0) + holds.pop(mine.last)
            continue
        wait = theirs.t_out + margin_s - mine.t_in + 1e-6
        holds[prev.last] = holds.get(prev.last, 0.0) + wait  # a hold there moves the crossing by as much
    return holds


def _first_meeting(mine: list[Stay], others: list[Stay], margin_s: float) -> tuple[Stay, Stay, Stay | None] | None:
    """The earliest of ``mine`` that overlaps one of ``others`` (and the stay before it)."""
    by_cell: dict[tuple[int, int], list[Stay]] = {}
    for r in others:
        by_cell.setdefault(r.cell, []).append(r)
    for k, s in enumerate(mine):
        for r in by_cell.get(s.cell, ()):
            if s.t_in < r.t_out + margin_s and r.t_in < s.t_out + margin_s:
                return s, r, (mine[k - 1] if k > 0 else None)
    return None
