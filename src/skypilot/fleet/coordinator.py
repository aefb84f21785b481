"""What a fleet coordinator keeps: the shared coverage map, each drone's part, and when to re-split.

The node that coordinates a fleet (one per fleet, over the namespaced per-drone graphs) is a
thin adapter over this class. Each drone reports its own coverage (visit counts), the obstacles
its radar found and its cell; the coordinator merges them, splits the work (``FleetPlanner``),
and gives each drone's planner a *view*: the merged coverage with every required cell outside
that drone's part marked visited. A drone's planner then plans only its part, unchanged, and a
cell one drone covers is visited in every view, so it leaves the others' plans at their next
replan. A re-split happens on request, when a drone is lost, and when an obstacle is found.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from skypilot.coverage import CoverageState
from skypilot.fleet.drone import Drone, FleetError
from skypilot.fleet.planner import FleetPlan, FleetPlanner
from skypilot.grid import Cell, GridMap
from skypilot.mission import MissionSpec


@dataclass
class FleetCoordinator:
    grid: GridMap
    drones: list[Drone]
    spec: MissionSpec | None = None
    planner: FleetPlanner = field(default_factory=FleetPlanner)
    no_fly: frozenset[Cell] = frozenset()
    visits: dict[str, np.ndarray] = field(default_factory=dict)
    found: np.ndarray | None = None  # obstacles the drones' radars found (H x W bool)
    positions: dict[str, Cell] = field(default_factory=dict)
    lost: set[str] = field(default_factory=set)
    plan: FleetPlan | None = None

    def __post_init__(self) -> None:
        self.positions = {d.name: d.start for d in self.drones} | self.positions
        self.found = np.zeros(self.grid.obstacles.shape, dtype=bool) if self.found is None else self.found

    def _known(self, name: str) -> None:
        if name not in {d.name for d in self.drones}:
            raise FleetError(f"drone {name!r} is not in the fleet ({', '.join(d.name for d in self.drones)})")

    def report(self, name: str, visits: np.ndarray | None = None, obstacles: np.ndarray | None = None,
               cell: Cell | None = None) -> bool:
        """A drone's coverage, found obstacles and cell; True when that needs a re-split (a new obstacle)."""
        self._known(name)
        shape = self.grid.obstacles.shape
        for label, arr in (("visits", visits), ("obstacles", obstacles)):
            if arr is not None and arr.shape != shape:
                raise FleetError(f"drone {name}: {label} is {arr.shape[1]} x {arr.shape[0]} but the field is {shape[1]} x {shape[0]}")
        if visits is not None:
            self.visits[name] = visits.astype(np.int64)
        if cell is not None:
            self.positions[name] = (int(cell[0]), int(cell[1]))
        new = False
        if obstacles is not None:
            assert self.found is not None
            added = obstacles.astype(bool) & ~self.found & ~self.grid.obstacles
            new = bool(added.any())
            self.found |= added
        return new

    def field(self) -> GridMap:
        """The field with the obstacles found in flight."""
        assert self.found is not None
        if not self.found.any():
            return self.grid
        return GridMap(self.grid.obstacles | self.found, self.grid.resolution, self.grid.origin)

    def coverage(self) -> CoverageState:
        """Every drone's visits together (lost drones' too: what they flew stays flown)."""
        total = np.zeros(self.grid.obstacles.shape, dtype=np.int64)
        for v in self.visits.values():
            total += v
        return CoverageState(total.astype(np.int32))

    def resplit(self) -> FleetPlan:
        """Plan the fleet that is left from where it is over what is still to cover."""
        live = [Drone(d.name, self.positions[d.name], d.speed_m_s, d.endurance_s, d.layer) for d in self.drones if d.name not in self.lost]
        if not live:
            raise FleetError("every drone of the fleet is lost: nothing can fly the remaining cells")
        grid = self.field()
        live = [d for d in live if grid.is_free(d.start)]
        self.plan = self.planner.plan(grid, self.coverage(), live, self.spec, self.no_fly)
        return self.plan

    def lose(self, name: str) -> FleetPlan:
        """A drone's link is lost (or its battery low, or it was told to land): its cells go to the others."""
        self._known(name)
        self.lost.add(name)
        return self.resplit()

    def view(self, name: str) -> np.ndarray:
        """The visit counts drone ``name``'s planner plans from: the merged coverage, every
        required cell outside its part marked visited (a lost drone's view: everything visited)."""
        self._known(name)
        plan = self.plan or self.resplit()
        out = self.coverage().visits.astype(np.int64)
        names = plan.names
        mine = np.zeros(out.shape, dtype=bool)
        if name in names:
            i = names.index(name)
            for x, y in plan.part(i):
                mine[y, x] = True
        others = plan.task.want & ~mine
        out[others] = np.maximum(out[others], 1)
        return out
