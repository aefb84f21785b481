"""Plans by effort, not by the clock: the default planners make the same plans with the CPU
starved, and a plan the wall-clock safety cap cut says so."""

from __future__ import annotations

import logging
import os
import subprocess
import sys
import time

import pytest

from skypilot.bench.episode import episode_map
from skypilot.grid import GridMap, generate_map
from skypilot.instruction import parse_instruction
from skypilot.planners import grid_tour, large_grid, make_planner, run_receding_horizon
from skypilot.planners.closure import clear_cache

BUSY = 3  # busy loops pinned to the planner's core while it plans the second time


def _default_plans() -> list[list[tuple[int, int]]]:
    """A fixed set of plans with every planner's default settings: complete coverage on all six
    Table I cells, a c2 trade-off, a DR budget, an instruction, a receding-horizon flight and a
    large field."""
    out = []
    for family in ("blocks", "scattered"):
        for density in ("sparse", "medium", "dense"):
            grid, start = episode_map(family, density, 3, 11, (10, 10))
            clear_cache()
            out.append(make_planner("grounded").plan(grid, None, start).cells)
    grid, start = episode_map("blocks", "dense", 5, 11, (10, 10))
    out.append(make_planner("grounded", c2=2.6).plan(grid, None, start).cells)
    out.append(make_planner("grounded", dr_budget=0.015).plan(grid, None, start).cells)
    spec = parse_instruction("cover the north half first, then the rest", width=10, height=10)
    out.append(make_planner("mission").plan(grid, None, start, spec=spec).cells)
    out.append(run_receding_horizon(make_planner("grounded"), grid, start, horizon=1))
    big = generate_map("scattered", "medium", 36, 36, seed=1)  # a large field: the grid kernel; its second search wins
    out.append(make_planner("grounded").plan(big, None, big.free_cells()[7]).cells)
    return out


def _busy_loops(cpu: int, n: int) -> list[subprocess.Popen]:
    code = f"import os\nos.sched_setaffinity(0, {{{cpu}}})\nwhile 1:\n    pass\n"
    return [subprocess.Popen([sys.executable, "-c", code]) for _ in range(n)]


@pytest.mark.skipif(not hasattr(os, "sched_setaffinity"), reason="needs os.sched_setaffinity (Linux)")
def test_default_plans_are_the_same_with_the_cpu_starved():
    idle = _default_plans()
    before = os.sched_getaffinity(0)
    cpu = min(before)
    loops = _busy_loops(cpu, BUSY)
    try:
        os.sched_setaffinity(0, {cpu})  # this process shares one core with the busy loops
        assert all(p.poll() is None for p in loops)  # they run while it plans
        starved = _default_plans()
    finally:
        os.sched_setaffinity(0, before)
        for p in loops:
            p.kill()
            p.wait()
    assert len(starved) == len(idle)
    for i, (a, b) in enumerate(zip(idle, starved)):
        assert a == b, f"plan {i} differs with the CPU starved"


@pytest.mark.skipif(not grid_tour.available(), reason="needs the native grid kernel")
def test_a_fixed_kick_count_is_searched_whole_well_inside_the_cap():
    """The kernel's kick rounds once ended at equal shares of the budget, the first share
    counted from before the set-up and the descents: a starved process lost kicks (another plan,
    reported as cut at 2 s of a 5 s cap, clean clone cc36). A budget 6 x an unhurried search
    leaves the first round's share under the descents' time: every kick must still run."""
    grid = generate_map("scattered", "medium", 64, 64, seed=1)
    start = grid.free_cells()[7]
    handle = grid_tour.grid_handle(grid, frozenset())
    need = grid.flyable(frozenset()).copy()
    need[start[1], start[0]] = False
    tried = 0
    for _ in range(5):  # a try counts only if the hurried search ended well inside its budget
        began = time.perf_counter()
        whole = grid_tour.covering_walk(handle, need, start, 60.0, seed=0, restarts=1, kicks=100)
        budget = 6 * (time.perf_counter() - began)
        began = time.perf_counter()
        hurried = grid_tour.covering_walk(handle, need, start, budget, seed=0, restarts=1, kicks=100)
        if time.perf_counter() - began > 0.5 * budget:
            continue
        tried += 1
        assert hurried.stats["kicks"] == whole.stats["kicks"] == 100
        assert hurried.flat.tolist() == whole.flat.tolist()
    assert tried > 0, "every try ran past half its budget (the machine too loaded to tell)"


def test_default_effort_is_fixed_and_says_so():
    grid, start = episode_map("scattered", "dense", 2, 11, (10, 10))
    plan = make_planner("grounded").plan(grid, None, start)
    assert plan.extras["effort"] == "fixed" and plan.extras["search_capped"] is False
    assert plan.extras["tour_kicks"] == 800 and plan.extras["effort_cap_s"] == 5.0
    trade = make_planner("grounded", c2=2.0).plan(grid, None, start)
    assert trade.extras["search_nodes_used"] >= 120_000 and not trade.extras["search_capped"]
    # only an explicit time budget asks for the anytime search (plans then depend on the load)
    assert make_planner("grounded", time_budget_s=0.01).plan(grid, None, start).extras["effort"] == "anytime"
    # search_nodes (the bags' effort) keeps its tour kicks, whatever the time budget says
    assert make_planner("grounded", search_nodes=20_000, time_budget_s=0.01).plan(grid, None, start).extras["tour_kicks"] == 300


@pytest.mark.parametrize("params", [{}, {"c2": 2.0}, {"dr_budget": 0.015}])
def test_the_cap_cutting_a_search_is_reported(params, caplog):
    grid, start = episode_map("blocks", "dense", 1, 11, (10, 10))
    with caplog.at_level(logging.WARNING, logger="skypilot.planners.effort"):
        plan = make_planner("grounded", effort_cap_s=1e-6, **params).plan(grid, None, start)
    assert plan.extras["search_capped"] is True
    assert "search cut by its 1e-06 s safety cap" in plan.explanation
    assert any("wall-clock cap" in r.getMessage() for r in caplog.records)


def test_the_cap_is_reported_by_mission_and_on_large_fields(monkeypatch, caplog):
    grid, start = episode_map("scattered", "medium", 4, 11, (10, 10))
    spec = parse_instruction("cover the north half first, then the rest", width=10, height=10)
    with caplog.at_level(logging.WARNING, logger="skypilot.planners.effort"):
        plan = make_planner("mission", effort_cap_s=1e-6).plan(grid, None, start, spec=spec)
    assert plan.extras["search_capped"] is True and "safety cap" in plan.explanation
    assert make_planner("mission").plan(grid, None, start, spec=spec).extras["search_capped"] is False
    big: GridMap = generate_map("blocks", "medium", 40, 40, seed=3)
    start = big.free_cells()[0]
    assert make_planner("grounded").plan(big, None, start).extras["search_capped"] is False
    monkeypatch.setattr(large_grid, "CAP_FACTOR", 0.0)  # the cap is then effort_cap_s alone
    with caplog.at_level(logging.WARNING, logger="skypilot.planners.effort"):
        capped = make_planner("grounded", effort_cap_s=1e-6).plan(big, None, start)
    assert capped.extras["search"] == "grid_tour" and capped.extras["search_capped"] is True
    assert "safety cap" in capped.explanation
