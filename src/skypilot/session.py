"""A planning session: the one way a plan is made (the planner node, ``skypilot plan``, tests).

The session holds map, coverage, pose, instruction and the planner as last received. A plan is
made in three steps: ``snapshot`` copies what the plan depends on into an immutable
:class:`PlanJob` (pose, grid, coverage, spec, and the planner with its generation); ``compute``
plans on the job alone (no session state read or written, so it may run on another thread);
``adopt`` makes the result the plan in force, unless the planner or the instruction changed
since the snapshot. A :class:`PlanResult` carries its own start, grid, cells and ENU waypoints,
so whatever publishes it needs nothing else. ``plan`` runs the three in one call.

The session decides whether a map can be planned: free cells walled off from the start become
obstacles for the planners (``reachable_grid``; the result counts them), and a map too big for
the planner's memory is refused. Planners called without a session require a map without
walled-in cells and raise on one (``planners.problem.check_reachable``).
"""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from skypilot.compliance import compliance_score
from skypilot.coverage import CoverageState, validate_plan
from skypilot.errors import ErrorKind, RefusedInputError, SkypilotError
from skypilot.grid import Cell, GridMap
from skypilot.instruction import parse_instruction
from skypilot.instruction.echo import said_back
from skypilot.instruction.safety_guard import check_prohibition
from skypilot.mission import MissionSpec
from skypilot.mission_limits import merge_with_hard_limits
from skypilot.planners import DEFAULT_PLANNER, Plan, Planner, make_planner
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_cell, check_map_size, check_plannable, check_weights

Point = tuple[float, float]


class SessionError(RefusedInputError):
    """The session cannot plan yet (no map, no pose) or the instruction was refused."""


class PlanCode(IntEnum):
    """Why a plan request has no plan (``NONE`` when it has one). The numbers are the error
    codes of skypilot_msgs/srv/PlanPath (a test checks they agree)."""

    NONE = 0
    UNKNOWN = 900  # a fault: an exception outside the error family (logged with its traceback)
    INVALID_REQUEST = 901  # refused input: the instruction, a parameter, the map
    NO_VALID_PLAN = 902  # infeasible: the request cannot be planned (too big, no valid plan)
    UNAVAILABLE = 903  # a resource is missing (a model file, the planner shutting down)
    NO_MAP = 904  # no map received yet
    NO_POSE = 905  # no pose received yet
    SUPERSEDED = 906  # the planner or the instruction changed while it was computed: ask again
    TIMEOUT = 907  # not planned within the request's timeout; the plan was abandoned


_KIND_CODES = {ErrorKind.REFUSED_INPUT: PlanCode.INVALID_REQUEST, ErrorKind.INFEASIBLE: PlanCode.NO_VALID_PLAN,
               ErrorKind.UNAVAILABLE: PlanCode.UNAVAILABLE}


def code_of(exc: SkypilotError) -> PlanCode:
    """The PlanPath code of an error of the family, by its kind."""
    return _KIND_CODES.get(exc.kind, PlanCode.UNKNOWN)


def build_planner(name: str, params: Mapping[str, object]) -> Planner:
    """The one place parameters become a planner: weights checked (finite, in range), then
    ``make_planner``, which refuses a parameter the planner does not take."""
    return make_planner(name, **check_weights(dict(params)))


@dataclass(frozen=True)
class PlanJob:
    """A snapshot of everything one plan depends on (the coverage is a copy), and the planner
    it is computed with; ``generation`` numbers the session's planner (``set_planner``)."""

    grid: GridMap
    coverage: CoverageState
    start: Cell
    spec: MissionSpec | None
    no_fly: frozenset[Cell]
    horizon: int | None
    instruction: str
    spec_json: str
    planner_name: str
    planner: Planner
    generation: int
    edge_margin_m: float
    limits: SizeLimits


@dataclass(frozen=True)
class PlanResult:
    """What one plan request produced: a validated plan and where it starts, or why there is
    none (``code``). ``grid`` is the map planned on (walled-in cells as obstacles);
    ``waypoints`` are ENU metres from the start (its point first), ``edge_margin_m`` inside the
    field; ``unreachable`` counts the free cells walled off from the start."""

    success: bool
    message: str
    code: PlanCode = PlanCode.NONE
    plan: Plan | None = None
    plan_id: int = 0
    start: Cell | None = None
    grid: GridMap | None = None
    cells: tuple[Cell, ...] = ()
    waypoints: tuple[Point, ...] = ()
    instruction: str = ""
    spec_json: str = ""
    compliance: float = float("nan")
    unreachable: int = 0


def failed(code: PlanCode, message: str, plan: Plan | None = None) -> PlanResult:
    """A result without a plan."""
    return PlanResult(False, message, code=code, plan=plan)


@dataclass
class PlanningSession:
    """Map, coverage, pose and instruction as last received, and the planner to use."""

    planner_name: str = DEFAULT_PLANNER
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
    edge_margin_m: float = 0.5  # waypoints stay this far inside the field (the bridge's plan_margin_m default)
    planner: Planner | None = field(default=None, init=False)
    generation: int = field(default=0, init=False)  # bumped by every set_planner

    def __post_init__(self) -> None:
        self.hard_no_fly = frozenset(check_cell("no-fly cell", c) for c in self.hard_no_fly)
        self.planner = build_planner(self.planner_name, self.planner_params)
        self.planner_params = dict(self.planner_params)

    def set_planner(self, name: str, params: Mapping[str, object]) -> None:
        """Plan with a new planner from now on. It is built first, so one it refuses changes
        nothing; a plan computed with the old one is not adopted (``generation``)."""
        planner = build_planner(name, params)
        self.planner_name, self.planner_params, self.planner = name, dict(params), planner
        self.generation += 1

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

    def adopt_reading(self, text: str, spec: MissionSpec, read_for: GridMap, spec_json: str) -> None:
        """Adopt an instruction read off the session (a model reads for seconds) for the map
        ``read_for``: a map received meanwhile must still hold it (same size, its regions
        free), else it is refused (SessionError / the spec's error) and the old one stays."""
        now = self.grid
        if now is not read_for:
            if now is None or (now.width, now.height) != (read_for.width, read_for.height):
                raise SessionError("the map changed size while the instruction was read; send it again")
            spec.validate(now.obstacles)
        self.instruction, self.spec, self.spec_json = text, spec, spec_json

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
        """Snapshot, compute, adopt: a plan in force now (or why there is none)."""
        job = self.snapshot(horizon)
        if isinstance(job, PlanResult):
            return job
        return self.adopt(job, compute(job))

    def snapshot(self, horizon: int | None = None, reading: tuple[str, MissionSpec, str] | None = None
                 ) -> PlanJob | PlanResult:
        """What one plan is computed from, copied, or a failed result saying what is missing.
        ``reading`` (text, spec, spec JSON) plans for an instruction not adopted (a query)."""
        if self.grid is None:
            return failed(PlanCode.NO_MAP, "no map received yet (/skypilot/map or map_yaml parameter)")
        if self.pose is None:
            return failed(PlanCode.NO_POSE, "no pose received yet (/skypilot/pose)")
        coverage = self.coverage if self.coverage is not None else CoverageState.empty(self.grid)
        text, spec, spec_json = reading if reading is not None else (self.instruction, self.spec, self.spec_json)
        no_fly = self.hard_no_fly | (spec.avoid_cells() if spec is not None else frozenset())
        return PlanJob(grid=self.grid, coverage=CoverageState(visits=coverage.visits.copy()), start=self.pose,
                       spec=spec, no_fly=frozenset(no_fly), horizon=horizon, instruction=text, spec_json=spec_json,
                       planner_name=self.planner_name, planner=self.planner,  # type: ignore[arg-type]  # set in __post_init__
                       generation=self.generation, edge_margin_m=self.edge_margin_m, limits=self.limits)

    def compute(self, job: PlanJob) -> PlanResult:
        """``compute(job)``: kept as a method for callers that hold a session."""
        return compute(job)

    def adopt(self, job: PlanJob, result: PlanResult) -> PlanResult:
        """Make a computed plan the plan in force and number it. A plan computed with a planner
        or for an instruction since replaced is not adopted (SUPERSEDED: the new one replans)."""
        if not result.success:
            return result
        if job.generation != self.generation:
            return failed(PlanCode.SUPERSEDED, "plan dropped: the planner changed while it was computed", result.plan)
        if job.spec is not self.spec:
            return failed(PlanCode.SUPERSEDED, "plan dropped: the instruction changed while it was computed",
                          result.plan)
        self.plans_made += 1
        self.active = list(result.cells)
        return dataclasses.replace(result, plan_id=self.plans_made)

    def _grid_kernel_plans(self, grid: GridMap, spec: MissionSpec | None) -> bool:
        return grid_kernel_plans(self.planner_name, self.planner, grid, spec)  # type: ignore[arg-type]


def grid_kernel_plans(name: str, planner: Planner, grid: GridMap, spec: MissionSpec | None) -> bool:
    """The large-field grid kernel (linear memory) will plan on ``grid``: a plain full-coverage
    grounded / mission plan on a large field with the native library built. Anything else
    orders cells on the n^2 closure."""
    from skypilot.planners import large_grid  # noqa: PLC0415 - loads the native library

    return name in ("grounded", "mission") and large_grid.applies(planner, grid, spec) and large_grid.grid_tour.available()


def compute(job: PlanJob) -> PlanResult:
    """Plan and validate on ``job`` alone. A refusal of the error family is a failed result
    (its code by kind); any other exception is a fault and propagates to the caller."""
    if job.spec is not None and not grid_kernel_plans(job.planner_name, job.planner, job.grid, job.spec):
        try:  # an instruction-shaped plan on a large field needs the closure: refuse, do not swap
            check_plannable(job.grid.free_count, job.limits)
        except SkypilotError as exc:
            return failed(PlanCode.NO_VALID_PLAN,
                          f"planner {job.planner_name} cannot follow an instruction on this map: {exc}")
    grid = reachable_grid(job.grid, job.start)
    started = time.perf_counter()
    try:
        plan = job.planner.plan(grid, job.coverage, job.start, spec=job.spec, horizon=job.horizon, no_fly=job.no_fly)
    except SkypilotError as exc:
        return failed(code_of(exc), f"planner {job.planner_name} failed: {exc}")
    plan.latency_s = time.perf_counter() - started
    # Nothing leaves this session without the validator's say-so.
    errors = validate_plan(grid, job.start, plan.cells, no_fly=job.no_fly)
    if errors:
        return failed(PlanCode.NO_VALID_PLAN, "; ".join(errors[:5]), plan)
    return PlanResult(
        True,
        f"{len(plan.cells)} cells, predicted CR {plan.predicted_coverage_rate:.1%}",
        plan=plan, start=job.start, grid=grid, cells=tuple(plan.cells),
        waypoints=tuple(plan_waypoints(grid, job.start, plan, job.edge_margin_m)),
        instruction=job.instruction, spec_json=job.spec_json,
        compliance=_compliance(job.spec, job.grid, job.start, plan),
        unreachable=job.grid.free_count - grid.free_count,
    )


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


def parse_mission(text: str | bytes, grid: GridMap, hard_no_fly: frozenset[Cell] = frozenset(),
                  reader: Callable[..., MissionSpec] | None = None) -> MissionSpec:
    """English -> MissionSpec, then the configured limits on top (they only ever add
    restrictions), then validation against the map: any step may refuse with a ValueError.
    A start or end region with no free, flyable cell is refused too (a plan cannot end on an
    obstacle; the planner would otherwise end wherever it liked and call it done)."""
    spec = (reader or parse_instruction)(text, width=grid.width, height=grid.height)
    spec = check_prohibition(spec.text, spec)  # the safety guard, whatever read it (the rules alone too)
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
    return spec, spec_document(spec)


def spec_document(spec: MissionSpec) -> str:
    """The spec as JSON (mission_spec, PathPlan, ``skypilot plan``), with the one-line reading
    said back (``said``)."""
    doc = spec.to_dict()
    doc["said"] = said_back(spec)
    return json.dumps(doc)


def _compliance(spec: MissionSpec | None, grid: GridMap, start: Cell, plan: Plan) -> float:
    """E(s, I) of the plan as it will be flown: on its waypoints (sub-cell sweeps included)
    when the planner gives them, else on the cell centres."""
    if spec is None:
        return 1.0
    return float(compliance_score(spec, _points(start, plan), obstacles=grid.obstacles))


def _points(start: Cell, plan: Plan) -> list:
    """The flown points in cell units from the start: the planner's sub-cell sweeps
    (``Plan.extras["waypoints"]``, mission's) or the cell centres."""
    return plan.extras.get("waypoints") or [start, *plan.cells]


def plan_waypoints(grid: GridMap, start: Cell, plan: Plan, edge_margin_m: float = 0.0) -> list[Point]:
    """ENU metres to fly, from the start: the planner's waypoints (cell units, integers are
    centres) or, for planners without sub-cell sweeps, the cell centres. Points are kept
    ``edge_margin_m`` inside the field: the bridge refuses a whole plan with a point closer
    to the fence than its margin, and a 3 x 3 sweep of an edge cell would otherwise put one
    at a sixth of a cell from it."""
    r, (ox, oy) = grid.resolution, grid.origin
    m = min(max(edge_margin_m, 0.0), r / 2)
    lo_x, hi_x = ox + m, ox + grid.width * r - m
    lo_y, hi_y = oy + m, oy + grid.height * r - m
    return [(min(max(ox + (float(x) + 0.5) * r, lo_x), hi_x), min(max(oy + (float(y) + 0.5) * r, lo_y), hi_y))
            for x, y in _points(start, plan)]
