"""The spec-aware planner obeys the mission: avoid is hard, tasks in order, a focus quadrant is
completed first and swept densely, rapid regions are only crossed, skip regions left alone;
every plan passes the validator, and the paper's outdoor mission scores a high E."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from skypilot import regions as R
from skypilot.compliance import cell_of, compliance, subcell_of
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridError, GridMap, generate_map, load_map
from skypilot.instruction import parse_instruction
from skypilot.mission import Directive, DirectiveKind, MissionSpec
from skypilot.planners import make_planner, run_receding_horizon
from skypilot.planners.grounded import GroundedPlanner
from skypilot.planners.mission import MissionPlanner, mission_stages, oriented_sweep, sweep_waypoints, waypoint_metres

OUTDOOR = ("normal coverage bottom-right first, then search the bottom-left carefully, "
           "then pass the top-left quickly, finally cover the top-right")
SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
EMPTY = GridMap(np.zeros((10, 10), dtype=bool))
EXACT = {"time_budget_s": 5.0, "kicks": 0}  # the budget never runs out and no random kicks: deterministic


def _maps():
    return st.builds(lambda f, d, s: generate_map(f, d, 10, 10, seed=s),
                     st.sampled_from(["blocks", "scattered"]), st.sampled_from(["sparse", "medium", "dense"]),
                     st.integers(0, 10_000))


def _bfs(grid: GridMap, start, allowed) -> dict:
    """BFS distances from start over ``allowed`` cells (start included)."""
    dist = {start: 0}
    q = deque([start])
    while q:
        c = q.popleft()
        for n in grid.neighbours(c):
            if n in allowed and n not in dist:
                dist[n] = dist[c] + 1
                q.append(n)
    return dist


def _connected(grid: GridMap, cells: set) -> bool:
    if not cells:
        return True
    first = next(iter(cells))
    return set(_bfs(grid, first, cells)) == cells


def _point_cells(points) -> list:
    """The cell sequence of the flown points, repeats collapsed."""
    out: list = []
    for p in points:
        c = cell_of(p)
        if not out or out[-1] != c:
            out.append(c)
    return out


def _check_waypoints(plan, start) -> None:
    """Waypoints start at the start cell, walk the plan's cells in order, never cut a corner."""
    pts = plan.extras["waypoints"]
    assert all(isinstance(v, float) for p in pts for v in p)
    assert _point_cells(pts) == [start, *plan.cells] or (not plan.cells and _point_cells(pts) == [start])
    idx = plan.extras["waypoint_index"]
    assert len(idx) == len(plan.cells) + 1 and idx[0] == 0
    assert all(cell_of(pts[i]) == c for i, c in zip(idx, [start, *plan.cells]))


# --- spec = None is grounded ---------------------------------------------------------------------
@pytest.mark.parametrize("seed", [0, 3])
def test_without_a_spec_it_is_grounded(seed: int) -> None:
    grid = generate_map("blocks", "medium", 10, 10, seed=seed)
    start = grid.free_cells()[seed]
    mine = MissionPlanner(time_budget_s=5.0, grounded_params={"kicks": 0}).plan(grid, None, start)  # see EXACT
    theirs = GroundedPlanner(time_budget_s=5.0, kicks=0).plan(grid, None, start)
    assert mine.cells == theirs.cells and mine.score == theirs.score
    assert mine.extras["waypoints"] == [(float(x), float(y)) for x, y in [start, *mine.cells]]


# --- avoid is hard, for every planner ------------------------------------------------------------
@st.composite
def avoid_scenes(draw):
    grid = draw(_maps())
    free = set(grid.free_cells())
    x0, y0 = draw(st.integers(0, 9)), draw(st.integers(0, 9))
    x1, y1 = draw(st.integers(x0, min(9, x0 + 4))), draw(st.integers(y0, min(9, y0 + 4)))
    region = R.rectangle((x0, y0), (x1, y1), 10, 10)
    rest = free - region.cells
    assume(len(rest) >= 2 and _connected(grid, rest))  # the rest stays connected
    extra = draw(st.sampled_from([(), (DirectiveKind.FOCUS, 2), (DirectiveKind.RAPID, 1), (DirectiveKind.COVER, 4)]))
    directives = [Directive(DirectiveKind.AVOID, region)]
    if extra:
        q = R.quadrant(draw(st.integers(1, 4)), 10, 10)
        assume(not q.cells <= region.cells)
        directives.append(Directive(extra[0], q, focus_factor=2 if extra[0] is DirectiveKind.FOCUS else 1))
    spec = MissionSpec(10, 10, tuple(directives))
    start = draw(st.sampled_from(sorted(rest)))
    return grid, spec, start


@SETTINGS
@given(avoid_scenes(), st.sampled_from(["mission", "grounded", "lawnmower", "greedy"]))
def test_no_planner_enters_an_avoid_region(scene, name) -> None:
    grid, spec, start = scene
    planner = MissionPlanner() if name == "mission" else make_planner(name)
    plan = planner.plan(grid, None, start, spec=spec)
    avoid = spec.avoid_cells()
    assert validate_plan(grid, start, plan.cells, avoid) == []
    assert not avoid & set(plan.cells)
    if name == "mission":
        assert not avoid & {cell_of(p) for p in plan.extras["waypoints"]}
        assert compliance(spec, plan.extras["waypoints"], grid).violations == ()
    # the rest is connected, so every required cell outside the avoid region is covered
    need = spec.required_cells(set(grid.free_cells())) - avoid
    assert need <= set(plan.cells) | {start}


# --- every plan is valid, whatever the spec, coverage and horizon ---------------------------------
@st.composite
def spec_scenes(draw):
    grid = draw(_maps())
    free = grid.free_cells()
    kinds = [DirectiveKind.FOCUS, DirectiveKind.COVER, DirectiveKind.RAPID, DirectiveKind.SKIP]
    quads = draw(st.lists(st.integers(1, 4), min_size=1, max_size=4, unique=True))
    ordered = draw(st.booleans())
    ds = []
    for i, q in enumerate(quads):
        k = draw(st.sampled_from(kinds))
        ds.append(Directive(k, R.quadrant(q, 10, 10), order=i if ordered else None,
                            focus_factor=draw(st.integers(2, 3)) if k is DirectiveKind.FOCUS else 1))
    default = draw(st.sampled_from([DirectiveKind.COVER, DirectiveKind.SKIP]))
    spec = MissionSpec(10, 10, tuple(ds), default_kind=default, return_home=draw(st.booleans()))
    start = draw(st.sampled_from(free))
    visited = draw(st.lists(st.sampled_from(free), max_size=6))
    cov = CoverageState.from_trajectory(grid, visited) if visited else None
    horizon = draw(st.sampled_from([None, None, 1, 5]))
    return grid, spec, start, cov, horizon


@SETTINGS
@given(spec_scenes())
def test_every_mission_plan_passes_the_validator(scene) -> None:
    grid, spec, start, cov, horizon = scene
    plan = MissionPlanner().plan(grid, cov, start, spec=spec, horizon=horizon)
    assert validate_plan(grid, start, plan.cells, spec.avoid_cells()) == []
    _check_waypoints(plan, start)
    if horizon is not None:
        assert len(plan.cells) <= horizon
    else:
        # every required cell gets covered (the map is connected and nothing is avoided)
        done = {c for c in grid.free_cells() if cov is not None and cov.visited(c)}
        assert spec.required_cells(grid.free_cells()) <= set(plan.cells) | {start} | done
        assert 0.0 <= plan.extras["compliance"] <= 1.0


# --- focus first, completely, densely ------------------------------------------------------------
@st.composite
def focus_scenes(draw):
    grid = draw(_maps())
    q = draw(st.integers(1, 4))
    F = R.quadrant(q, 10, 10).cells & set(grid.free_cells())
    assume(F and _connected(grid, F))  # the quadrant's free cells connect within it
    words = {1: "quadrant I", 2: "the top-left", 3: "the south-west quadrant", 4: "quadrant IV"}[q]
    text = draw(st.sampled_from([f"search {words} carefully", f"search {words} thoroughly and cover the rest",
                                 f"cover quadrant {'II' if q != 2 else 'I'}, search {words} in detail"]))
    start = draw(st.sampled_from(grid.free_cells()))
    return grid, parse_instruction(text, 10, 10), F, start


@SETTINGS
@given(focus_scenes())
def test_a_focus_quadrant_is_completed_before_anything_else_is_covered(scene) -> None:
    """Precisely: until the last focus cell is first visited, the walk enters no cell outside
    the quadrant except the fewest transit cells that reach it (its BFS distance from the
    start); so no cell is covered for another directive's sake before the quadrant is done."""
    grid, spec, F, start = scene
    plan = MissionPlanner().plan(grid, None, start, spec=spec)
    traj = [start, *plan.cells]
    first = {}
    for i, c in enumerate(traj):
        first.setdefault(c, i)
    assert F <= set(first)
    done = max(first[c] for c in F)
    outside = {c for c in traj[: done + 1] if c not in F}
    dist = _bfs(grid, start, set(grid.free_cells()))
    transit = 0 if start in F else min(dist[c] for c in F)  # start + (distance - 1) cells between
    assert len(outside) == transit
    rep = compliance(spec, plan.extras["waypoints"], grid)
    assert rep.by_kind()["focus"] == 1.0  # every k x k sub-cell swept
    assert rep.order in (None, 1.0)


def test_focus_cells_are_swept_at_their_factor() -> None:
    spec = MissionSpec(10, 10, (Directive(DirectiveKind.FOCUS, R.quadrant(3, 10, 10), focus_factor=3),))
    plan = MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec)
    pts = plan.extras["waypoints"]
    for c in R.quadrant(3, 10, 10).cells:
        subs = {subcell_of(p, 3) for p in pts if cell_of(p) == c}
        assert len(subs) == 9
    others = [p for p in pts if cell_of(p) not in R.quadrant(3, 10, 10).cells]
    assert all(float(p[0]).is_integer() and float(p[1]).is_integer() for p in others)  # centres only
    assert compliance(spec, pts, EMPTY).overall == 1.0
    # consecutive points never jump more than one cell
    cells = [cell_of(p) for p in pts]
    assert all(abs(a[0] - b[0]) + abs(a[1] - b[1]) <= 1 for a, b in zip(cells, cells[1:]))


def test_oriented_sweep_joins_entry_and_exit() -> None:
    pts = oriented_sweep((2, 2), 2, before=(1.0, 2.0), after=(3.0, 2.0))
    assert len(set(pts)) == 4 and all(cell_of(p) == (2, 2) for p in pts)
    assert pts[0][0] < 2 and pts[-1][0] > 2  # enters on the west side, leaves on the east
    pts, idx = sweep_waypoints((0, 0), [(1, 0)], None, set())
    assert pts == [(0.0, 0.0), (1.0, 0.0)] and idx == [0, 1]


# --- the paper's outdoor mission -----------------------------------------------------------------
def test_the_outdoor_mission_parses_as_four_ordered_quadrant_tasks() -> None:
    spec = parse_instruction(OUTDOOR, 10, 10)
    got = [(d.kind.value, d.region.name.split()[1], d.order) for d in spec.directives_in_order()]
    assert got == [("cover", "IV", 0), ("focus", "III", 1), ("rapid", "II", 2), ("cover", "I", 3)]
    stages = mission_stages(spec, frozenset(EMPTY.free_cells()))
    assert [s.kind.value for s in stages] == ["cover", "focus", "rapid", "cover"]


@pytest.mark.parametrize("where", ["sample_field", "blocks/dense/1", "scattered/medium/2", "blocks/sparse/4"])
def test_the_outdoor_mission_scores_a_high_e_and_grounded_does_not(where: str, sample_map) -> None:
    """Floor 0.95: on a connected map the planner can meet every term exactly (cover 1, focus 1
    by k x k sweeps, rapid 1 by shortest passes, order 1), so E = 1 is expected and measured on
    every map tried; 0.95 leaves room for one imperfect rapid pass around obstacles. Grounded
    sweeps cell centres only (focus = 1/4 at factor 2) and ignores the order: measured 0.57-0.76."""
    if where == "sample_field":
        grid = load_map(sample_map)
    else:
        fam, dens, seed = where.split("/")
        grid = generate_map(fam, dens, 10, 10, seed=int(seed))
    spec = parse_instruction(OUTDOOR, 10, 10)
    start = grid.free_cells()[0]
    plan = MissionPlanner().plan(grid, None, start, spec=spec)
    assert validate_plan(grid, start, plan.cells) == []
    rep = compliance(spec, plan.extras["waypoints"], grid)
    assert rep.overall >= 0.95, rep
    assert rep.order == 1.0 and rep.by_kind()["focus"] == 1.0 and rep.by_kind()["cover"] == 1.0
    assert plan.extras["compliance"] == pytest.approx(rep.overall)
    m = evaluate_trajectory(grid, [start, *plan.cells])
    assert plan.score == pytest.approx(m.coverage_rate - 0.0 * m.duplicate_rate + rep.overall)
    g = make_planner("grounded").plan(grid, None, start, spec=spec)
    e_g = compliance(spec, [start, *g.cells], grid).overall
    assert e_g <= 0.8 and e_g < rep.overall - 0.15


# --- rapid, skip, end / home -------------------------------------------------------------------------
def test_rapid_is_crossed_only_when_needed_and_never_swept() -> None:
    spec = parse_instruction("fly through quadrant I quickly", 10, 10)
    plan = MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec)
    q1 = R.quadrant(1, 10, 10).cells
    assert not q1 & set(plan.cells)  # nothing beyond it needs it on an open field
    assert spec.required_cells() <= set(plan.cells) | {(0, 0)}
    # a field whose only way east runs through quadrant I: crossed once, on a shortest pass
    obs = np.zeros((10, 10), dtype=bool)
    obs[0:5, 5] = True  # wall between the bottom quadrants
    grid = GridMap(obs)
    spec = parse_instruction("pass the top-right rapidly, cover the rest", 10, 10)
    spec = MissionSpec(10, 10, spec.directives[:1] + (Directive(DirectiveKind.COVER, R.quadrant(4, 10, 10)),))
    plan = MissionPlanner().plan(grid, None, (0, 0), spec=spec)
    rep = compliance(spec, plan.extras["waypoints"], grid)
    assert rep.by_kind()["rapid"] == 1.0 and rep.order in (None, 1.0)
    assert len(q1 & set(plan.cells)) < 10  # a pass, not a sweep


@pytest.mark.parametrize("start", [(0, 9), (2, 6), (9, 9)])
def test_a_rapid_step_flown_over_early_is_passed_again_at_its_turn(start) -> None:
    """E dates a rapid task by its last pass: starting in (or crossing) the top-left before
    its step, the walk passes it again after the bottom-left search, before the top-right."""
    spec = parse_instruction(OUTDOOR, 10, 10)
    plan = MissionPlanner().plan(EMPTY, None, start, spec=spec)
    rep = compliance(spec, plan.extras["waypoints"], EMPTY)
    assert rep.overall == 1.0 and rep.order == 1.0
    traj = [start, *plan.cells]
    q2, q3 = R.quadrant(2, 10, 10).cells, R.quadrant(3, 10, 10).cells
    q3_done = max(traj.index(c) for c in q3)
    if any(c in q2 for c in traj[:q3_done]):
        assert any(c in q2 for c in traj[q3_done:])


def test_skip_and_only_leave_cells_alone() -> None:
    spec = parse_instruction("only search quadrant III", 10, 10)
    plan = MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec)
    assert set(plan.cells) | {(0, 0)} == R.quadrant(3, 10, 10).cells
    spec = parse_instruction("search quadrant II carefully, skip the bottom half", 10, 10)
    plan = MissionPlanner().plan(EMPTY, None, (9, 9), spec=spec)
    assert not set(plan.cells) & R.half("south", 10, 10).cells
    assert compliance(spec, plan.extras["waypoints"], EMPTY).overall == 1.0


def test_end_region_and_return_home() -> None:
    spec = parse_instruction("cover everything and end in the top-right", 10, 10)
    plan = MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec)
    assert plan.cells[-1] in R.quadrant(1, 10, 10).cells
    spec = MissionSpec(10, 10, (Directive(DirectiveKind.COVER, R.quadrant(1, 10, 10)),), default_kind=DirectiveKind.SKIP,
                       return_home=True)
    plan = MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec)
    assert plan.cells[-1] == (0, 0)
    assert compliance(spec, plan.extras["waypoints"], EMPTY).home == 1.0


# --- receding horizon, horizon, trade-off ---------------------------------------------------------
def test_receding_horizon_flies_the_same_mission() -> None:
    grid = generate_map("blocks", "medium", 10, 10, seed=5)
    spec = parse_instruction(OUTDOOR, 10, 10)
    start = grid.free_cells()[0]
    plans = []
    traj = run_receding_horizon(MissionPlanner(), grid, start, spec=spec, horizon=1, on_plan=plans.append)
    # the drone followed the first plan: its walk is kept, not re-searched (the search is
    # time-budgeted, so a second search could differ)
    assert traj == [start, *plans[0].extras["walk"]]
    assert all(p.explanation.startswith("kept the previous walk") for p in plans[1:-1])
    assert all(len(p.cells) == 1 for p in plans[:-1]) and plans[-1].cells == []
    rep = compliance(spec, traj, grid)
    assert rep.order == 1.0 and rep.by_kind()["cover"] == 1.0


def test_a_replan_from_mid_mission_coverage_plans_what_is_left() -> None:
    grid = generate_map("scattered", "sparse", 10, 10, seed=2)
    spec = parse_instruction(OUTDOOR, 10, 10)
    start = grid.free_cells()[0]
    full = MissionPlanner(**EXACT).plan(grid, None, start, spec=spec)
    half = len(full.cells) // 2
    flown = [start, *full.cells[: half]]
    cov = CoverageState.from_trajectory(grid, flown)
    rest = MissionPlanner(reuse_walk=False, **EXACT).plan(grid, cov, flown[-1], spec=spec)
    assert validate_plan(grid, flown[-1], rest.cells) == []
    traj = flown + rest.cells
    assert spec.required_cells(grid.free_cells()) <= set(traj)
    assert compliance(spec, traj, grid).order == 1.0


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spec_scenes())
def test_receding_horizon_is_valid_for_any_spec(scene) -> None:
    grid, spec, start, _, _ = scene
    plans = []
    traj = run_receding_horizon(MissionPlanner(), grid, start, spec=spec, horizon=1, on_plan=plans.append)
    assert validate_plan(grid, start, traj[1:], spec.avoid_cells()) == []
    assert spec.required_cells(grid.free_cells()) <= set(traj)
    assert traj == [start, *plans[0].extras["walk"]]  # one cell per plan flies the first plan's walk


def test_waypoints_in_metres() -> None:
    grid = GridMap(np.zeros((2, 2), dtype=bool), resolution=2.0, origin=(10.0, -4.0))
    assert waypoint_metres(grid, [(0.0, 0.0), (1.25, 0.75)]) == [grid.cell_center((0, 0)), (13.5, -1.5)]


def test_horizon_cuts_cells_and_waypoints() -> None:
    spec = parse_instruction("search quadrant III carefully", 10, 10)
    plan = MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec, horizon=3)
    assert len(plan.cells) == 3
    _check_waypoints(plan, (0, 0))
    assert len(plan.extras["waypoints"]) == 16  # four focus cells, 2 x 2 sub-cells each


def test_priced_duplicates_may_stop_early_but_never_score_worse() -> None:
    grid = generate_map("blocks", "dense", 10, 10, seed=1)
    spec = parse_instruction(OUTDOOR, 10, 10)
    start = grid.free_cells()[0]
    full = MissionPlanner(**EXACT).plan(grid, None, start, spec=spec)
    m = evaluate_trajectory(grid, [start, *full.cells])
    full_q = m.coverage_rate - 5 * m.duplicate_rate + full.extras["compliance"]
    plan = MissionPlanner(c2=5.0, **EXACT).plan(grid, None, start, spec=spec)
    assert validate_plan(grid, start, plan.cells) == []
    assert plan.score >= full_q - 1e-9 and len(plan.cells) <= len(full.cells) + 5


# --- fixed search effort (search_nodes): the same inputs give the same plan -------------------------
DEMO = "cover the whole field, never enter the no-fly zone at (6, 1)"


def _mid_mission(grid: GridMap) -> tuple[CoverageState, tuple[int, int]]:
    """Coverage after the first 20 cells of the demo's walk, the drone one cell off it (a replan)."""
    spec = parse_instruction(DEMO, grid.width, grid.height)
    walk = [(0, 0), *MissionPlanner(search_nodes=1000).plan(grid, None, (0, 0), spec=spec).cells]
    cov = CoverageState.from_trajectory(grid, walk[:20])
    off = next(n for n in grid.neighbours(walk[19]) if n not in walk[:21] and n not in spec.avoid_cells())
    cov.visit(off)
    return cov, off


@pytest.mark.parametrize("instruction", [DEMO, OUTDOOR, None])
def test_search_nodes_gives_the_same_plan_twice_whatever_the_clock(instruction, sample_map) -> None:
    grid = load_map(sample_map)
    spec = parse_instruction(instruction, grid.width, grid.height) if instruction else None
    cov, start = _mid_mission(grid)
    # a budget of 1 ns would end a time-budgeted search after one descent, 5 s would let it run
    # all its kicks: with search_nodes the counts decide, so all three plans are one plan
    plans = [make_planner("mission", search_nodes=1000, time_budget_s=t).plan(grid, cov, start, spec=spec)
             for t in (1e-9, 5.0, None)]
    assert plans[0].cells == plans[1].cells == plans[2].cells and plans[0].cells
    assert plans[0].score == plans[1].score == plans[2].score
    assert validate_plan(grid, start, plans[0].cells) == []
    if spec is None:  # grounded answered, with the fixed effort passed on
        assert plans[0].cells == GroundedPlanner(search_nodes=1000, time_budget_s=1e-9).plan(grid, cov, start).cells
    # and as good as the time-budgeted search on the same replan (the demo's field)
    timed = make_planner("mission").plan(grid, cov, start, spec=spec)
    assert len(plans[0].cells) <= len(timed.cells) + 1


def test_the_effort_reaches_every_stage_search() -> None:
    # no kicks at all (effort_kicks=0 -> one per stage) vs 300: the kicks are what the stages
    # search with, so the counts, not a clock, shape the walk
    spec = parse_instruction(OUTDOOR, 10, 10)
    grid = generate_map("blocks", "medium", 10, 10, seed=5)
    start = grid.free_cells()[0]
    a = MissionPlanner(search_nodes=1, effort_kicks=0, restarts=1).plan(grid, None, start, spec=spec)
    b = MissionPlanner(search_nodes=1, effort_kicks=0, restarts=1).plan(grid, None, start, spec=spec)
    c = MissionPlanner(search_nodes=1, effort_kicks=3000).plan(grid, None, start, spec=spec)
    assert a.cells == b.cells
    assert len(c.cells) <= len(a.cells)


def test_search_nodes_is_checked_and_reaches_the_session() -> None:
    from skypilot.session import PlanningSession

    assert make_planner("mission", search_nodes=1000).search_nodes == 1000
    for bad in (0, -3, 2.5, True):
        with pytest.raises(RefusedInputError, match="search_nodes must be a positive integer"):
            make_planner("mission", search_nodes=bad)
    with pytest.raises(RefusedInputError, match="effort_cap_s"):
        MissionPlanner(search_nodes=10, effort_cap_s=0.0)
    # the planner node passes search_nodes through the session: it must not be dropped for mission
    session = PlanningSession("mission", planner_params={"search_nodes": 500})
    assert session.planner.search_nodes == 500  # type: ignore[union-attr]


def test_a_full_plan_is_fast_enough() -> None:
    grid = generate_map("scattered", "dense", 10, 10, seed=0)
    spec = parse_instruction(OUTDOOR, 10, 10)
    plan = MissionPlanner().plan(grid, None, grid.free_cells()[0], spec=spec)
    assert plan.latency_s < 5.0  # the bench measures it (tens of ms); this only catches blow-ups, at any load


def test_bad_inputs_are_refused_clearly() -> None:
    spec = parse_instruction("search quadrant II carefully", 8, 8)
    with pytest.raises(RefusedInputError, match="8 x 8"):
        MissionPlanner().plan(EMPTY, None, (0, 0), spec=spec)
    with pytest.raises(TypeError, match="MissionSpec"):
        MissionPlanner().plan(EMPTY, None, (0, 0), spec="search quadrant II")
    with pytest.raises(RefusedInputError, match="horizon"):
        MissionPlanner().plan(EMPTY, None, (0, 0), spec=parse_instruction("cover everything", 10, 10), horizon=0)
    with pytest.raises(GridError, match="no-fly"):
        MissionPlanner().plan(EMPTY, None, (0, 0), spec=parse_instruction("avoid (0, 0) and cover the rest", 10, 10))
