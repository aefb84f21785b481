"""Property tests: whatever the map, start, coverage and no-fly zone, every plan any planner
returns passes the validator, and complete-coverage planners cover every reachable cell."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.grid import GridError, GridMap
from skypilot.planners import make_planner

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def scenes(draw, max_side: int = 7):
    w = draw(st.integers(1, max_side))
    h = draw(st.integers(1, max_side))
    obs = np.array(draw(st.lists(st.booleans(), min_size=w * h, max_size=w * h)), dtype=bool).reshape(h, w)
    free = [(x, y) for y in range(h) for x in range(w) if not obs[y, x]]
    if not free:
        obs[0, 0] = False
        free = [(0, 0)]
    grid = GridMap(obs)
    start = draw(st.sampled_from(free))
    no_fly = frozenset(draw(st.lists(st.sampled_from(free), max_size=3))) - {start}
    visited = draw(st.lists(st.sampled_from(free), max_size=4))
    cov = CoverageState.from_trajectory(grid, visited) if visited else None
    return grid, start, no_fly, cov


def _reachable(grid: GridMap, start, no_fly) -> set:
    return grid.reachable_from(start, no_fly)


@SETTINGS
@given(scenes(), st.sampled_from(["grounded", "lawnmower", "greedy"]), st.sampled_from([0.0, 0.0, 1.0, 50.0]))
def test_every_plan_passes_the_validator(scene, name, c2):
    grid, start, no_fly, cov = scene
    params = {"allow_unreachable": True}
    if name == "grounded":
        params["c2"] = c2
    plan = make_planner(name, **params).plan(grid, cov, start, no_fly=no_fly)
    assert validate_plan(grid, start, plan.cells, no_fly) == []
    if name != "grounded" or c2 == 0.0:
        # complete coverage of everything reachable without entering the no-fly zone
        covered = set(plan.cells) | {start}
        if cov is not None:
            covered |= {c for c in grid.free_cells() if cov.visited(c)}
        assert _reachable(grid, start, no_fly) <= covered


@settings(max_examples=15, deadline=None)
@given(scenes(max_side=4))
def test_reference_plans_are_valid_and_no_longer_than_grounded(scene):
    grid, start, no_fly, _ = scene
    ref = make_planner("reference", time_limit_s=10, allow_unreachable=True).plan(grid, None, start, no_fly=no_fly)
    gr = make_planner("grounded", allow_unreachable=True).plan(grid, None, start, no_fly=no_fly)
    assert validate_plan(grid, start, ref.cells, no_fly) == []
    assert ref.extras["optimal"]
    assert len(ref.cells) <= len(gr.cells)
    assert evaluate_trajectory(grid, [start, *ref.cells]).visited_count == len(_reachable(grid, start, no_fly))


@SETTINGS
@given(scenes())
def test_unreachable_free_cells_are_refused_by_default(scene):
    grid, start, _, _ = scene
    reach = grid.reachable_from(start)
    try:
        make_planner("grounded").plan(grid, None, start)
    except GridError as exc:
        assert len(reach) < grid.free_count and "unreachable from start" in str(exc)
    else:
        assert len(reach) == grid.free_count
