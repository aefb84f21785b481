"""The planner node's session on a large field at the default limits: the grid kernel's
linear memory is what is checked (a 100 x 100 map is accepted and planned), while a plan that
needs the n^2 closure there (an instruction-shaped plan) is refused with the reason."""

from __future__ import annotations

import pytest

from skypilot.bench.scale_maps import scale_episode
from skypilot.errors import RefusedInputError
from skypilot.planners import grid_tour
from skypilot.session import PlanningSession
from skypilot.validation import DEFAULT_LIMITS, ValidationError, check_plannable

needs_native = pytest.mark.skipif(not grid_tour.available(), reason="native grid kernel not built")


def test_closure_memory_refuses_what_the_grid_kernel_accepts():
    with pytest.raises(ValidationError, match="over the limit"):
        check_plannable(8_500, DEFAULT_LIMITS)
    check_plannable(8_500, DEFAULT_LIMITS, grid_kernel=True)
    with pytest.raises(ValidationError, match="max_memory_mb"):
        check_plannable(10**7, DEFAULT_LIMITS, grid_kernel=True)


@needs_native
def test_a_100_by_100_field_is_planned_at_the_default_limits_and_an_instruction_is_refused():
    grid, start, _ = scale_episode("blocks", 0.15, 100, 0)
    session = PlanningSession("mission", planner_params={"time_budget_s": 0.05})
    assert session.limits == DEFAULT_LIMITS
    session.set_map(grid)  # the closure estimate (1.4 GB) would refuse it
    session.set_pose(start)
    result = session.plan()
    assert result.success, result.message
    assert result.plan.extras["search"] == "grid_tour"
    session.set_instruction("search quadrant II carefully")
    refused = session.plan()
    assert not refused.success
    assert "cannot follow an instruction on this map" in refused.message and "max_memory_mb" in refused.message


def test_a_small_field_still_uses_the_closure_check():
    grid, start, _ = scale_episode("blocks", 0.15, 10, 0)
    session = PlanningSession("grounded")
    assert not session._grid_kernel_plans(grid, None)  # 10 x 10: the closure search plans it


@needs_native
def test_skypilot_plan_plans_a_100_by_100_map_at_the_default_limits(tmp_path, capsys):
    import json

    from skypilot.cli import main
    from skypilot.grid import save_map

    grid, start, _ = scale_episode("blocks", 0.15, 100, 1)
    path = save_map(grid, tmp_path / "big.yaml")
    assert main(["plan", "--map", str(path), "--start", f"{start[0]},{start[1]}", "--planner", "grounded", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["valid"] and doc["metrics"]["coverage_rate"] == pytest.approx(1.0)
    # an instruction there needs the closure: one line, exit 2, the limit named
    assert main(["plan", "--map", str(path), "--start", f"{start[0]},{start[1]}", "--instruction",
                 "search quadrant II carefully"]) == 2
    assert "max_memory_mb" in capsys.readouterr().err


@needs_native
@pytest.mark.parametrize("name", ["mission", "grounded"])
def test_search_threads_reaches_the_large_field_search(name):
    # the planner node's search_threads parameter: through the session to grounded's cold plans
    # (mission passes it on when it answers with grounded's plan)
    grid, start, _ = scale_episode("blocks", 0.15, 32, 0)
    for threads in (1, 3):
        session = PlanningSession(name, planner_params={"search_threads": threads, "search_nodes": 1, "effort_kicks": 30})
        session.set_map(grid)
        session.set_pose(start)
        result = session.plan()
        assert result.success and result.plan.extras["grid_threads"] == threads
    from skypilot.planners import make_planner

    for bad in (0, -1, True, float("nan"), 65, "2"):
        with pytest.raises(RefusedInputError, match="search_threads"):
            make_planner(name, search_threads=bad)
