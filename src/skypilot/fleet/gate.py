"""In-flight deconfliction: each drone flies its plan in segments the fleet coordinator releases.

A drone's planner publishes its whole plan; the coordinator does not pass it on as it is but
releases it step by step (a *step* is one cell of the walk, the plan's start being step 0):
a drone may be sent a step only when

* **no other drone holds its cell**: a drone holds the cell it is in and every cell of the
  segment it was released and has not flown yet (a reservation: once sent, a segment is flown
  to its end without waiting, so every reservation is freed in time), and
* **no other drone is to pass that cell first**: the drones' remaining walks, from where they
  are now, are put on one schedule (``schedule.stays``) and deconflicted (``deconflict``:
  holds); in every cell two drones share, the one the schedule puts there first goes first,
  and the other is released into the cell only once the first has left it.

A drone whose next step is not released flies to the end of its segment and waits there, in
its cell, until the other has passed: the deconfliction's holds are flown, as waits on the
other drone's progress rather than on a clock, so they hold however late or early the drones
fly. Two drones are never released into one cell at once (the first rule alone gives that);
the second keeps the waiting in the order that a conflict-free schedule allows, so no two
drones wait on each other. A lost drone holds nothing (its failsafe takes it down; where it is
is not known). ``enforce=False`` releases every plan whole (the holds dropped), for comparison.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from skypilot.fleet.deconflict import deconflict
from skypilot.fleet.drone import Drone, FleetError, check_names
from skypilot.fleet.schedule import Stay, stays
from skypilot.fleet.walk import DroneWalk
from skypilot.grid import Cell


@dataclass
class GatedDrone:
    """One drone's plan at the gate: ``steps`` its cells from the plan's start (step 0),
    ``at`` the step it has reached, ``released`` the last step sent to it; ``sent`` the cells
    of the last segment sent (what its bridge flies, which may still be an older plan's) and
    ``sent_at`` how far along it the drone is."""

    steps: list[Cell] = field(default_factory=list)
    at: int = 0
    released: int = 0
    cell: Cell | None = None
    sent: list[Cell] = field(default_factory=list)
    sent_at: int = 0
    trailing: set[Cell] = field(default_factory=set)  # the old segment's next cell, until the drone moves
    fresh: bool = False  # a new plan not yet sent
    waiting_on: str = ""  # why its next step is not released ("" while nothing stops it)
    waits: int = 0  # times its release was stopped short of its plan's end (it waits if it gets there first)

    def held(self) -> set[Cell]:
        """The cells this drone holds: the one it is in and the segment sent that it has not flown."""
        out = set(self.sent[self.sent_at:]) | self.trailing
        if self.cell is not None:
            out.add(self.cell)
        return out


@dataclass(frozen=True)
class Release:
    """Send drone ``name`` its plan from step ``first`` (the cell it is in) to step ``last``."""

    name: str
    first: int
    last: int
    cells: tuple[Cell, ...]  # steps first+1 .. last (the plan's form: the start excluded)


@dataclass
class PlanGate:
    """Releases the drones' plans so that no two are in one cell at once (module docstring).
    ``speed_m_s`` (one for all, or ``speeds`` per drone) and ``resolution_m`` time the schedule; ``dwell_steps`` and ``margin`` are
    the fleet planner's (a drone stays ``dwell_steps`` of its steps in its last cell, stays
    are widened by ``margin`` of a step)."""

    names: list[str]
    speed_m_s: float = 5.0
    resolution_m: float = 1.0
    enforce: bool = True
    speeds: dict[str, float] = field(default_factory=dict)
    dwell_steps: float = 1.0
    margin: float = 0.25
    drones: dict[str, GatedDrone] = field(default_factory=dict)
    lost: set[str] = field(default_factory=set)

    def __post_init__(self) -> None:
        check_names(self.names)
        for label, value in (("speed_m_s", self.speed_m_s), ("resolution_m", self.resolution_m),
                             *((f"speeds[{n!r}]", v) for n, v in self.speeds.items())):
            if not _finite(value) or value <= 0:
                raise FleetError(f"gate: {label} must be a finite number > 0, got {value!r}")
        for label, value in (("dwell_steps", self.dwell_steps), ("margin", self.margin)):
            if not _finite(value) or value < 0:
                raise FleetError(f"gate: {label} must be a finite number >= 0, got {value!r}")
        stray = sorted(set(self.speeds) - set(self.names))
        if stray:
            raise FleetError(f"gate: speeds names {stray[0]!r}, not a drone of the fleet ({', '.join(self.names)})")
        self.drones = {n: GatedDrone() for n in self.names} | self.drones

    def _get(self, name: str) -> GatedDrone:
        if name not in self.drones:
            raise FleetError(f"drone {name!r} is not in the fleet ({', '.join(self.names)})")
        return self.drones[name]

    def set_plan(self, name: str, start: Cell, cells: list[Cell]) -> None:
        """A new plan from drone ``name``'s planner (it replaces the old, from where the drone is).
        A plan that is not a walk of 4-adjacent steps is refused (FleetError) and the old stands."""
        d = self._get(name)
        check_walk(name, start, cells)
        d.steps, d.at, d.released, d.fresh = [start, *cells], 0, 0, True
        if d.cell is not None and len(d.steps) > 1 and d.steps[1] == d.cell:
            d.at = d.released = 1  # it flew into the plan's first cell while the plan was made

    def moved(self, name: str, cell: Cell) -> None:
        """Drone ``name`` is in ``cell`` now (its measured position)."""
        d = self._get(name)
        if cell != d.cell:
            d.trailing = set()
        d.cell = cell
        self._advance(d)

    @staticmethod
    def _advance(d: GatedDrone) -> None:
        """The step reached, on the plan and on the segment sent: the first cell ahead on it
        that is the drone's cell (off it, e.g. pushed aside, it has reached nothing new)."""
        for k in range(d.at + 1, d.released + 1):
            if d.steps[k] == d.cell:
                d.at = k
                break
        for k in range(d.sent_at + 1, len(d.sent)):
            if d.sent[k] == d.cell:
                d.sent_at = k
                break

    def lose(self, name: str) -> None:
        """Drone ``name``'s link is lost: it holds no cell from now on."""
        self._get(name)
        self.lost.add(name)
        d = self.drones[name]
        d.steps, d.sent, d.trailing = [], [], set()

    def halt(self, name: str) -> None:
        """Drone ``name`` flies no more (its bridge ended the flight: held or coming down where it
        is): it is sent nothing from now on and holds only the cell it is in."""
        d = self._get(name)
        d.steps, d.sent, d.sent_at, d.at, d.released, d.fresh, d.waiting_on = [], [], 0, 0, 0, False, ""

    def releases(self) -> list[Release]:
        """The segments to send now: every drone whose released part grew since the last call,
        or whose new plan can start (each from the cell it is in to its last released step).
        A new plan that cannot start yet is not sent: the drone flies on the segment it has."""
        live = [n for n in self.names if n not in self.lost and self.drones[n].steps]
        order = self._first_in_cell(live) if self.enforce else {}
        out: list[Release] = []
        for n in live:
            d = self.drones[n]
            before = d.released
            blocked = ""
            while d.released + 1 < len(d.steps):
                blocked = self._blocker(n, d.released + 1, order) if self.enforce else ""
                if blocked:
                    break
                d.released += 1
            if blocked and not d.waiting_on:
                d.waits += 1
            d.waiting_on = blocked
            if d.fresh and d.steps[d.at:d.released + 1] == d.sent[d.sent_at:]:
                d.fresh = False  # a replan that repeats the segment in flight: nothing to send
                continue
            if d.released > before or (d.fresh and d.released > d.at):
                d.fresh = False
                # a bridge that takes a new segment may still cross into the old one's next cell
                # on its way back to the centre of its own: that cell stays held until it moves
                d.trailing = set(d.sent[d.sent_at + 1:d.sent_at + 2])
                d.sent, d.sent_at = list(d.steps[d.at:d.released + 1]), 0
                out.append(Release(n, d.at, d.released, tuple(d.steps[d.at + 1:d.released + 1])))
        return out

    def _blocker(self, name: str, k: int, order: dict[tuple[str, int], list[tuple[str, int]]]) -> str:
        """Why drone ``name`` may not be sent its step ``k`` now ("" if it may)."""
        cell = self.drones[name].steps[k]
        for other in self.names:
            if other == name or other in self.lost:
                continue
            if cell in self.drones[other].held():
                return f"{other} holds cell {cell}"
        for other, last in order.get((name, k), []):
            if other not in self.lost and self.drones[other].steps and self.drones[other].at <= last:
                return f"{other} passes cell {cell} first"
        return ""

    def _first_in_cell(self, live: list[str]) -> dict[tuple[str, int], list[tuple[str, int]]]:
        """For every (drone, step) ahead: the other drones (and their last step there) that the
        deconflicted schedule of the remaining walks puts in that cell before it."""
        walks = []
        for n in live:
            d = self.drones[n]
            rest = d.steps[d.at:]
            speed = self.speeds.get(n, self.speed_m_s)
            walks.append(DroneWalk(Drone(n, rest[0], speed), rest[1:], [(float(x), float(y)) for x, y in rest],
                                   float(len(rest) - 1), (len(rest) - 1) * self.resolution_m / speed))
        if len(walks) < 2:
            return {}
        step_s = self.resolution_m / max(w.drone.speed_m_s for w in walks)
        sched = deconflict(walks, self.resolution_m, self.dwell_steps * step_s, self.margin * step_s)
        by_cell: dict[Cell, list[Stay]] = {}
        for i, w in enumerate(walks):
            for s in stays(i, w, sched.holds[i], self.resolution_m, self.dwell_steps * step_s):
                by_cell.setdefault(s.cell, []).append(s)
        order: dict[tuple[str, int], list[tuple[str, int]]] = {}
        for group in by_cell.values():
            for s in group:
                first = [(live[r.drone], self.drones[live[r.drone]].at + r.last) for r in group
                         if r.drone != s.drone and (r.t_in, r.drone) < (s.t_in, s.drone)]
                if first:
                    for k in range(s.first, s.last + 1):
                        order.setdefault((live[s.drone], self.drones[live[s.drone]].at + k), []).extend(first)
        return order


def _finite(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def check_walk(name: str, start: Cell, cells: list[Cell], shape: tuple[int, int] | None = None) -> None:
    """Refuse drone ``name``'s plan unless every step is 4-adjacent to the one before it and,
    given the field's (height, width) ``shape``, every cell is on the field; one line naming it."""
    prev = start
    for k, c in enumerate([start, *cells]):
        if shape is not None and not (0 <= c[0] < shape[1] and 0 <= c[1] < shape[0]):
            raise FleetError(f"plan for {name}: step {k} {c} is off the {shape[1]} x {shape[0]} field")
        if k and abs(c[0] - prev[0]) + abs(c[1] - prev[1]) != 1:
            raise FleetError(f"plan for {name}: step {k} {c} is not next to step {k - 1} {prev}")
        prev = c


def point_steps(steps: list[Cell], point_cells: list[Cell]) -> list[int] | None:
    """The step each flown point belongs to (points from the plan's start, sub-cell sweeps
    included: consecutive points in one cell are one step), or None when they do not follow
    the steps in order."""
    out: list[int] = []
    k = 0
    for c in point_cells:
        if c != steps[k]:
            if k + 1 >= len(steps) or c != steps[k + 1]:
                return None
            k += 1
        out.append(k)
    return out if k == len(steps) - 1 else None
