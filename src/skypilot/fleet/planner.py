"""The fleet planner: split the cells to cover among N drones, a walk each, the longest as short as it gets.

``FleetPlanner.plan(grid, coverage, drones, spec, no_fly)``:

1. the cells to cover (``FleetTask``: the spec's required cells, avoid regions as no-fly),
2. a first split by balanced region growing from the drones' cells (``partition``),
3. each drone's walk over its part by ``grounded`` / ``mission`` at a fixed effort (``walk``),
4. balancing on the walks' times: border cells move from the longest walk's part to a
   neighbour's while that shortens the longer of the two (``balance``; ``rounds`` steps at most),
5. the walks replanned at the final effort (each kept if not longer than the balanced one),
6. deconfliction (``deconflict``: holds, so no two drones on one altitude share a cell at a
   time), every walk checked by the project's validator, and the lower bound (``bound``).

Everything is counted (kicks, steps), nothing timed, so the same request gives the same plan set
on any machine and at any load.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.errors import SkypilotError
from skypilot.fleet.balance import Split, balance, plan_split
from skypilot.fleet.bound import MakespanBound, makespan_bound
from skypilot.fleet.deconflict import Deconfliction, deconflict
from skypilot.fleet.drone import Drone
from skypilot.fleet.partition import grow_regions, part_mask
from skypilot.fleet.strips import best_order, coordinate_order, strip_owner
from skypilot.fleet.task import FleetTask
from skypilot.fleet.tour_split import tour_owner
from skypilot.fleet.walk import DroneWalk, WalkEffort, plan_walk
from skypilot.grid import Cell, GridMap
from skypilot.mission import MissionSpec


@dataclass
class FleetPlan:
    """A plan set: each drone's walk and holds, the split, and the figures the bench reports."""

    task: FleetTask
    owner: np.ndarray  # H x W: index of the drone whose region holds the cell (-1: none)
    walks: list[DroneWalk]
    schedule: Deconfliction
    bound: MakespanBound
    plan_s: float
    plan_cpu_s: float = 0.0  # this process's CPU time for the plan (walks run on one thread): what a shared machine does not stretch
    steps_tried: int = 0
    steps_kept: int = 0
    extras: dict[str, Any] = field(default_factory=dict)

    @property
    def names(self) -> list[str]:
        return [w.drone.name for w in self.walks]

    @property
    def makespan_s(self) -> float:
        """The mission's time: the longest walk with its holds (s)."""
        return max(self.schedule.seconds, default=0.0)

    @property
    def makespan_moves(self) -> int:
        return max((w.moves for w in self.walks), default=0)

    @property
    def valid(self) -> bool:
        """Every walk passes the validator, every cell to cover is on a walk, no conflict is left."""
        return all(w.valid for w in self.walks) and not self.uncovered() and not self.schedule.left

    def uncovered(self) -> list[Cell]:
        """Cells to cover that no walk flies over (an empty list for every plan the planner makes)."""
        left = self.task.need.copy()
        for w in self.walks:
            for x, y in w.cells:
                left[y, x] = False
        ys, xs = np.nonzero(left)
        return [(int(x), int(y)) for y, x in zip(ys, xs)]

    @property
    def over_bound(self) -> float:
        """Makespan over the lower bound, as a fraction (0.1 = 10 % above it)."""
        return self.makespan_s / self.bound.seconds - 1.0 if self.bound.seconds > 0 else 0.0

    def part(self, i: int) -> list[Cell]:
        ys, xs = np.nonzero(part_mask(self.task, self.owner, i))
        return [(int(x), int(y)) for y, x in zip(ys, xs)]

    def over_endurance(self) -> list[str]:
        """Drones whose walk (holds included) is longer than the flight time they have left."""
        return [w.drone.name for w, s in zip(self.walks, self.schedule.seconds) if s > w.drone.endurance_s]

    def summary(self) -> dict[str, Any]:
        return {
            "drones": self.names, "makespan_s": self.makespan_s, "makespan_moves": self.makespan_moves,
            "bound_s": self.bound.seconds, "bound_term": self.bound.which, "over_bound": self.over_bound,
            "moves": [w.moves for w in self.walks], "seconds": self.schedule.seconds, "valid": self.valid,
            "uncovered": len(self.uncovered()),
            "conflicts_found": len(self.schedule.found), "conflicts_resolved": self.schedule.resolved,
            "conflicts_left": len(self.schedule.left), "hold_s": self.schedule.hold_s, "plan_s": self.plan_s, "plan_cpu_s": self.plan_cpu_s,
            "balance_steps": self.steps_tried, "balance_kept": self.steps_kept, "over_endurance": self.over_endurance(),
        }


@dataclass(frozen=True)
class FleetPlanner:
    """Fixed effort: ``balance_effort`` while balancing, ``final_effort`` for the published walks,
    at most ``rounds`` balancing steps. ``dwell_s`` (in cell-steps of the drone) and ``margin``
    (fraction of the fastest drone's step) shape the conflict check (``schedule``)."""

    balance_effort: WalkEffort = WalkEffort(kicks=200, large_kicks=60)
    final_effort: WalkEffort = WalkEffort(kicks=800, large_kicks=200)
    rounds: int = 24
    dwell_steps: float = 1.0
    margin: float = 0.25

    def plan(self, grid: GridMap, coverage: CoverageState | None, drones: list[Drone], spec: MissionSpec | None = None,
             no_fly: frozenset[Cell] = frozenset()) -> FleetPlan:
        t0, c0 = time.perf_counter(), time.process_time()
        task = FleetTask.build(grid, coverage, spec, drones, no_fly)
        return self.plan_task(task, t0, c0)

    def first_splits(self, task: FleetTask) -> list[np.ndarray]:
        """The candidate first splits: balanced region growing, vertical and horizontal bands
        with the best assignment of bands to drones, one covering walk cut into pieces, and the
        baseline's strips (drones by their start's coordinate)."""
        owners = [grow_regions(task)]
        if len(task.drones) > 1:
            owners += [strip_owner(task, v, best_order(task, v)) for v in (True, False)]
            owners.append(tour_owner(task, self.balance_effort))
            vertical = task.grid.width >= task.grid.height  # the baseline's own split, so balancing starts no worse
            owners.append(strip_owner(task, vertical, coordinate_order(task, vertical)))
        return owners

    def plan_task(self, task: FleetTask, t0: float | None = None, c0: float | None = None) -> FleetPlan:
        """The plan set for ``task``: the best first split by its walks' makespan, balanced."""
        t0 = time.perf_counter() if t0 is None else t0
        c0 = time.process_time() if c0 is None else c0
        splits = [plan_split(task, owner, self.balance_effort) for owner in self.first_splits(task)]
        first = min(splits, key=lambda s: s.makespan_s)  # the first of equals: region growing before bands
        split = balance(task, first, self.balance_effort, self.rounds)
        res = task.grid.resolution
        step = min(res / d.speed_m_s for d in task.drones)
        owner, walks, sched = self._better_of(task, split, self._final(task, split), step)
        if sched.left:
            walks, sched = self._reroute(task, replace(split, owner=owner), walks, sched, step)
        bound = makespan_bound(task)
        return FleetPlan(task, owner, walks, sched, bound, time.perf_counter() - t0, time.process_time() - c0,
                         split.steps_tried, split.steps_kept)

    def _better_of(self, task: FleetTask, split: Split, walks: list[DroneWalk], step: float
                   ) -> tuple[np.ndarray, list[DroneWalk], Deconfliction]:
        """The balanced walks, or the baseline's strips planned at the same final effort, whichever
        has the shorter makespan (fewer conflicts left first). Balancing judges splits at the
        lower balancing effort, so a split it left could still win at the final effort: the
        planner is then never worse than the baseline's split. Strips that win are balanced
        further at the final effort (their walks are planned at it, so a kept step is a gain)."""
        res = task.grid.resolution
        sched = deconflict(walks, res, self.dwell_steps * step, self.margin * step)
        if len(task.drones) < 2:
            return split.owner, walks, sched
        vertical = task.grid.width >= task.grid.height
        strips = plan_split(task, strip_owner(task, vertical, coordinate_order(task, vertical)), self.final_effort)
        if not all(w.valid for w in strips.walks):
            return split.owner, walks, sched
        alt = deconflict(strips.walks, res, self.dwell_steps * step, self.margin * step)
        if (len(alt.left), max(alt.seconds)) >= (len(sched.left), max(sched.seconds)):
            return split.owner, walks, sched
        # the strips won at the final effort: balance them at that effort (their walks are
        # already planned at it, so a kept step is a real gain)
        rebalanced = balance(task, strips, self.final_effort, self.rounds)
        again = rebalanced.walks
        third = deconflict(again, res, self.dwell_steps * step, self.margin * step)
        if all(w.valid for w in again) and (len(third.left), max(third.seconds)) < (len(alt.left), max(alt.seconds)):
            return rebalanced.owner, again, third
        return strips.owner, strips.walks, alt

    def _reroute(self, task: FleetTask, split: Split, walks: list[DroneWalk], sched: Deconfliction,
                 step: float) -> tuple[list[DroneWalk], Deconfliction]:
        """Conflicts waiting cannot clear (two drones leaving through each other's start cells,
        a corridor met head-on at the start): every drone in one is replanned once, keeping out of
        the other drones' start cells; the new walks are kept when fewer conflicts are left."""
        res = task.grid.resolution
        starts = [d.start for d in task.drones]
        trial = list(walks)
        for i in sorted({c.a for c in sched.left} | {c.b for c in sched.left}):
            keep_out = frozenset(s for j, s in enumerate(starts) if j != i)
            try:
                # its part and every cell its old walk covered (other parts may rely on those)
                part = (part_mask(task, split.owner, i) | (task.need & _mask_of(task, frozenset(walks[i].cells)))) & ~_mask_of(task, keep_out)
                w = plan_walk(task, i, part, self.final_effort, keep_out)
            except SkypilotError:
                continue  # the other starts wall it in: it keeps its walk
            if w.valid and not _left_uncovered(task, trial, i, w):
                trial[i] = w
        d = deconflict(trial, res, self.dwell_steps * step, self.margin * step)
        return (trial, d) if len(d.left) < len(sched.left) else (walks, sched)

    def _final(self, task: FleetTask, split: Split) -> list[DroneWalk]:
        """The published walks at the final effort, shortest first: each later drone's part
        loses the cells the walks already fixed fly over (covered on the way; focus cells,
        which a fly-over does not sweep, excepted), so
        borders are not flown twice; a walk is kept only if it is not longer than before.
        Every cell to cover stays on some fixed walk, since fixed walks never change."""
        order = sorted(range(len(split.walks)), key=lambda i: (split.walks[i].seconds, i))
        flown = np.zeros(task.need.shape, dtype=bool)
        sweep = _focus_mask(task)  # a focus cell flown over is not swept: it stays in its part
        out: list[DroneWalk | None] = [None] * len(split.walks)
        for i in order:
            w = split.walks[i]
            part = part_mask(task, split.owner, i) & ~flown
            f = plan_walk(task, i, part, self.final_effort)
            out[i] = f if f.valid and f.seconds <= w.seconds else w
            for x, y in out[i].cells:  # type: ignore[union-attr]
                flown[y, x] = not sweep[y, x]
        return [w for w in out if w is not None]


def _focus_mask(task: FleetTask) -> np.ndarray:
    """Cells the spec asks to sweep densely (focus factor above 1)."""
    m = np.zeros(task.need.shape, dtype=bool)
    if task.spec is not None:
        for x, y in task.need_cells():
            m[y, x] = task.spec.focus_factor_at((x, y)) > 1
    return m


def _mask_of(task: FleetTask, cells: frozenset[Cell]) -> np.ndarray:
    m = np.zeros(task.need.shape, dtype=bool)
    for x, y in cells:
        m[y, x] = True
    return m


def _left_uncovered(task: FleetTask, walks: list[DroneWalk], i: int, new: DroneWalk) -> bool:
    """Whether replacing walk ``i`` by ``new`` leaves a cell to cover on no walk."""
    left = task.need.copy()
    for w in walks[:i] + [new] + walks[i + 1:]:
        for x, y in w.cells:
            left[y, x] = False
    return bool(left.any())
