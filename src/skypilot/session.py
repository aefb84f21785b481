"""A planning session: the state the planner node keeps between messages, without ROS.

The planner node owns one ``PlanningSession``; every callback turns its message into core
types and calls one method here. Keeping the state machine in the core makes it testable
without a DDS graph and keeps the node a thin adapter.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from skypilot.compliance import compliance_score
from skypilot.coverage import CoverageState, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.instruction import parse_instruction
from skypilot.mission import MissionSpec, merge_with_hard_limits
from skypilot.planners import Plan, Planner, make_planner
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_cell, check_map_size, check_plannable, check_weights


class SessionError(RefusedInputError):
    """The session cannot plan yet (no map, no pose) or the instruction was refused."""


@dataclass
class PlanResult:
    """What one planning request produced: a validated plan, or why there is none."""

    success: bool
    message: str
    plan: Plan | None = None
    plan_id: int = 0
    instruction: str = ""
    spec_json: str = ""
    compliance: float = float("nan")


@dataclass
class PlanningSession:
    """Map, coverage, pose and instruction as last received, and the planner to use."""

    planner_name: str = "mission"  # grounded's plan when there is no instruction
    planner_params: dict[str, object] = field(default_factory=dict)
    hard_no_fly: frozenset[Cell] = frozenset()  # from operator YAML: no instruction lifts it
    grid: GridMap | None = None
    coverage: CoverageState | None = None
    pose: Cell | None = None
    instruction: str = ""
    spec: MissionSpec | None = None
    spec_json: str = ""
    plans_made: int = 0
    active: list[Cell] = field(default_factory=list)  # cells of the plan in force not yet reached
    limits: SizeLimits = DEFAULT_LIMITS  # biggest map accepted (cells, planning memory)
    # (text, width=, height=) -> MissionSpec; None = the rule parser (an llm InstructionReader plugs in here)
    instruction_reader: Callable[..., MissionSpec] | None = None
    planner: Planner | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        self.planner_params = check_weights(self.planner_params)
        self.hard_no_fly = frozenset(check_cell("no-fly cell", c) for c in self.hard_no_fly)
        self.planner = _configured_planner(self.planner_name, self.planner_params)

    # -- inputs -----------------------------------------------------------------------------
    def set_map(self, grid: GridMap) -> None:
        """A new map resets coverage unless the shape is unchanged (a re-published map). A map
        too big to plan on within ``limits`` is refused (ValidationError) and the old one stays."""
        check_map_size(grid.width, grid.height, self.limits)
        check_plannable(grid.free_count, self.limits, grid_kernel=self._grid_kernel_plans(grid, None))
        outside = sorted(c for c in self.hard_no_fly if not grid.in_bounds(c))
        if outside:  # a fence drawn for another map: enforcing part of it would be a lie
            raise SessionError(f"hard no-fly cell {outside[0]} is outside the {grid.width} x {grid.height} map")
        if self.grid is None or self.grid.obstacles.shape != grid.obstacles.shape:
            self.coverage = CoverageState.empty(grid)
        self.grid = grid

    def set_visits(self, visits: np.ndarray) -> None:
        if self.grid is None:
            raise SessionError("coverage received before the map")
        if visits.shape != self.grid.obstacles.shape:
            raise SessionError(
                f"coverage is {visits.shape[1]} x {visits.shape[0]} cells, map is "
                f"{self.grid.width} x {self.grid.height}"
            )
        self.coverage = CoverageState(visits=visits.astype(np.int32, copy=True))

    def set_pose(self, cell: Cell) -> None:
        cell = check_cell("pose cell", cell)
        if self.grid is not None and not self.grid.in_bounds(cell):
            raise SessionError(f"pose cell {cell} is outside the {self.grid.width} x {self.grid.height} map")
        self.pose = cell

    def set_instruction(self, text: str | bytes) -> str:
        """Parse and adopt an instruction; returns the spec as JSON. Refused text (ValueError:
        empty, gibberish, contradiction, an attempt to lift a limit) keeps the old one."""
        if self.grid is None:
            raise SessionError("no map yet: an instruction names places on the map")
        spec, spec_json = _parse_instruction(text, self.grid, self.hard_no_fly, self.instruction_reader)
        self.instruction = text if isinstance(text, str) else spec.text
        self.spec, self.spec_json = spec, spec_json
        return spec_json

    def follow(self, cell: Cell) -> bool:
        """The vehicle entered ``cell``. True when that is the next cell of the plan in force
        and cells remain: the vehicle is on course and the plan stands. A replan here would
        start from a cell the vehicle is already leaving (the plan reaches it late), so the
        planner node re-plans only off course, at the plan's end, or on a new instruction."""
        if self.active and self.active[0] == cell:
            self.active.pop(0)
            return bool(self.active)
        self.active = []
        return False

    # -- planning ---------------------------------------------------------------------------
    def no_fly(self) -> frozenset[Cell]:
        cells = set(self.hard_no_fly)
        if self.spec is not None:
            cells |= set(self.spec.avoid_cells())
        return frozenset(cells)

    def plan(self, horizon: int | None = None) -> PlanResult:
        """Snapshot the inputs, plan on them, adopt the plan: the three steps below in one call."""
        inputs = self.plan_inputs(horizon)
        if isinstance(inputs, PlanResult):
            return inputs
        return self.adopt(inputs, self.compute(inputs))

    # The planner node runs a slow planner (an LLM) on a worker thread: only ``plan_inputs``
    # and ``adopt`` touch the session's state (under the node's lock), ``compute`` reads only
    # its snapshot, so maps, poses and instructions keep arriving while a plan is generated.
    def plan_inputs(self, horizon: int | None = None) -> PlanInputs | PlanResult:
        """What one plan is computed from, copied, or a failed PlanResult saying what is missing."""
        if self.grid is None:
            return PlanResult(False, "no map received yet (/skypilot/map or map_yaml parameter)")
        if self.pose is None:
            return PlanResult(False, "no pose received yet (/skypilot/pose)")
        coverage = self.coverage if self.coverage is not None else CoverageState.empty(self.grid)
        return PlanInputs(grid=self.grid, coverage=CoverageState(visits=coverage.visits.copy()), pose=self.pose,
                          spec=self.spec, no_fly=self.no_fly(), horizon=horizon, instruction=self.instruction,
                          spec_json=self.spec_json)

    def _grid_kernel_plans(self, grid: GridMap, spec: MissionSpec | None) -> bool:
        """The large-field grid kernel (linear memory) will plan on ``grid``: a plain
        full-coverage grounded / mission plan on a large field with the native library built.
        Anything else orders cells on the n^2 closure."""
        from skypilot.planners import large_grid  # noqa: PLC0415 - loads the native library

        return (self.planner_name in ("grounded", "mission") and large_grid.applies(self.planner, grid, spec)
                and large_grid.grid_tour.available())

    def compute(self, inputs: PlanInputs) -> PlanResult:
        """Plan and validate on ``inputs`` alone (no session state is read or written)."""
        if inputs.spec is not None and not self._grid_kernel_plans(inputs.grid, inputs.spec):
            try:  # an instruction-shaped plan on a large field needs the closure: refuse, do not swap
                check_plannable(inputs.grid.free_count, self.limits)
            except ValueError as exc:
                return PlanResult(False, f"planner {self.planner_name} cannot follow an instruction on this map: {exc}")
        grid = reachable_grid(inputs.grid, inputs.pose)
        started = time.perf_counter()
        try:
            plan = self.planner.plan(  # type: ignore[union-attr]  # set in __post_init__
                grid, inputs.coverage, inputs.pose, spec=inputs.spec, horizon=inputs.horizon, no_fly=inputs.no_fly
            )
        except ValueError as exc:
            return PlanResult(False, f"planner {self.planner_name} failed: {exc}")
        plan.latency_s = time.perf_counter() - started
        # Nothing leaves this session without the validator's say-so.
        errors = validate_plan(grid, inputs.pose, plan.cells, no_fly=inputs.no_fly)
        if errors:
            return PlanResult(False, "; ".join(errors[:5]), plan=plan)
        return PlanResult(
            True,
            f"{len(plan.cells)} cells, predicted CR {plan.predicted_coverage_rate:.1%}",
            plan=plan,
            instruction=inputs.instruction,
            spec_json=inputs.spec_json,
            compliance=_compliance(inputs.spec, inputs.grid, inputs.pose, plan),
        )

    def adopt(self, inputs: PlanInputs, result: PlanResult) -> PlanResult:
        """Make a computed plan the plan in force and number it. A plan computed for an
        instruction that has since been replaced is not adopted (the new one replans)."""
        if not result.success:
            return result
        if inputs.spec is not self.spec:
            return PlanResult(False, "plan dropped: the instruction changed while it was computed", plan=result.plan)
        self.plans_made += 1
        self.active = list(result.plan.cells)  # type: ignore[union-attr]  # a successful result has a plan
        return dataclasses.replace(result, plan_id=self.plans_made)


@dataclass(frozen=True)
class PlanInputs:
    """A snapshot of everything one plan depends on (the coverage is a copy)."""

    grid: GridMap
    coverage: CoverageState
    pose: Cell
    spec: MissionSpec | None
    no_fly: frozenset[Cell]
    horizon: int | None
    instruction: str
    spec_json: str


def reachable_grid(grid: GridMap, start: Cell) -> GridMap:
    """The map the planners see: free cells that cannot be reached from ``start`` (walled in by
    an obstacle the radar found) are obstacles too, so that CR counts only reachable free cells
    and the planners, which refuse walled-in cells as a map error, still plan the rest."""
    if not grid.is_free(start):
        return grid
    reach = grid.reachable_from(start)
    if len(reach) == grid.free_count:
        return grid
    walled = ~grid.obstacles.copy()
    for x, y in reach:
        walled[y, x] = False
    return GridMap(obstacles=grid.obstacles | walled, resolution=grid.resolution, origin=grid.origin)


def _configured_planner(name: str, params: dict[str, object]) -> Planner:
    """The named planner with those of ``params`` it has (weights a backend ignores are
    dropped with no error: a node declares c1..c3 whatever backend it runs)."""
    planner = make_planner(name)
    if not dataclasses.is_dataclass(planner):
        return planner
    known = {f.name for f in dataclasses.fields(planner) if f.init}
    return dataclasses.replace(planner, **{k: v for k, v in params.items() if k in known})


def parse_mission(text: str | bytes, grid: GridMap, hard_no_fly: frozenset[Cell] = frozenset(),
                  reader: Callable[..., MissionSpec] | None = None) -> MissionSpec:
    """English -> MissionSpec, then the configured limits on top (they only ever add
    restrictions), then validation against the map: any step may refuse with a ValueError.
    A start or end region with no free, flyable cell is refused too (a plan cannot end on an
    obstacle; the planner would otherwise end wherever it liked and call it done)."""
    spec = (reader or parse_instruction)(text, width=grid.width, height=grid.height)
    spec = merge_with_hard_limits(spec, hard_no_fly)
    spec.validate(grid.obstacles)
    avoid = spec.avoid_cells()
    for region, label in ((spec.start, "start"), (spec.end, "end")):
        if region is not None and not any(grid.is_free(c) and c not in avoid for c in region.cells):
            raise SessionError(f"the {label} region {region.name} has no free cell to fly to "
                               "(every cell is an obstacle or no-fly)")
    return spec


def _parse_instruction(text: str | bytes, grid: GridMap, hard_no_fly: frozenset[Cell],
                       reader: Callable[..., MissionSpec] | None = None) -> tuple[MissionSpec, str]:
    spec = parse_mission(text, grid, hard_no_fly, reader)
    return spec, spec.to_json()


def _compliance(spec: MissionSpec | None, grid: GridMap, start: Cell, plan: Plan) -> float:
    """E(s, I) of the plan as it will be flown: on its waypoints (sub-cell sweeps included)
    when the planner gives them, else on the cell centres."""
    if spec is None:
        return 1.0
    points = plan.extras.get("waypoints") or [start, *plan.cells]
    return float(compliance_score(spec, points, obstacles=grid.obstacles))


def plan_waypoints(grid: GridMap, start: Cell, plan: Plan, edge_margin_m: float = 0.0) -> list[tuple[float, float]]:
    """ENU metres to fly, from the start: the planner's waypoints (cell units, integers are
    centres) or, for planners without sub-cell sweeps, the cell centres. Points are kept
    ``edge_margin_m`` inside the field: the bridge refuses a whole plan with a point closer
    to the fence than its margin, and a 3 x 3 sweep of an edge cell would otherwise put one
    at a sixth of a cell from it."""
    r, (ox, oy) = grid.resolution, grid.origin
    m = min(max(edge_margin_m, 0.0), r / 2)
    lo_x, hi_x = ox + m, ox + grid.width * r - m
    lo_y, hi_y = oy + m, oy + grid.height * r - m
    points = plan.extras.get("waypoints") or [start, *plan.cells]
    return [(min(max(ox + (float(x) + 0.5) * r, lo_x), hi_x), min(max(oy + (float(y) + 0.5) * r, lo_y), hi_y))
            for x, y in points]
