"""The DR-budgeted mode of ``grounded`` and ``mission`` (``dr_budget``): the highest CR whose
mission DR stays within the budget, one-shot and over a whole receding-horizon mission, with a
fixed search effort that makes plans reproducible."""

from __future__ import annotations

import numpy as np
import pytest

from skypilot import cli
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import generate_map
from skypilot.instruction import parse_instruction
from skypilot.planners import long_walk as lw
from skypilot.planners import make_planner, run_receding_horizon
from skypilot.planners.grounded import GroundedPlanner, admissible_revisits, budget_stop, walk_need

needs_native = pytest.mark.skipif(not lw.available(), reason="native kernels not built (scripts/build_native.sh)")
EFFORT = 20_000  # kernel nodes: a fixed search effort (reproducible, ~0.1 s a plan)


def test_budget_stop_takes_the_most_cr_that_fits() -> None:
    cr = np.array([0.1, 0.2, 0.3, 0.3, 0.4, 0.5])
    dr = np.array([0.0, 0.0, 0.5, 0.33, 0.25, 0.4])
    assert budget_stop(cr, dr, 0.3) == (4, pytest.approx(0.4 - 1e-7 * 0.25))
    assert budget_stop(cr, dr, 0.0)[0] == 1  # DR 0: the longest revisit-free prefix
    assert budget_stop(cr, dr, 0.35)[0] == 4  # equal CR 0.3 at k = 2, 3: never chosen over k = 4
    assert budget_stop(cr, dr, 1.0)[0] == 5
    # over budget already: the lowest DR, scored below anything that fits
    k, score = budget_stop(np.array([0.5, 0.6]), np.array([0.2, 0.1]), 0.05)
    assert k == 1 and score < -1.0e8


def test_admissible_revisits_counts_the_mission_so_far() -> None:
    assert admissible_revisits(1, 0, 70, 0.015) == 1  # 1 / 70 = 1.43 % fits, 2 / 70 does not
    assert admissible_revisits(1, 0, 70, 0.014) == 0
    assert admissible_revisits(40, 1, 80, 0.0173) == 0  # one revisit spent already
    assert admissible_revisits(1, 0, 90, 0.03) == 2


def test_walk_need_is_the_fewest_cells_that_fit() -> None:
    assert walk_need(1, 0, 1, 0.015) == 67  # 1 / 67 = 1.49 %, 1 / 66 = 1.52 %
    assert walk_need(1, 0, 1, 0.0173) == 58
    assert walk_need(1, 0, 2, 0.015) == 134  # more than a 10 x 10 map: k = 2 never fits there
    assert walk_need(1, 0, 0, 0.015) == 0 and walk_need(1, 0, 1, 0.0) > 10**6
    assert walk_need(30, 1, 1, 0.02) == 71  # (1 + 1) / (30 + 71 - 1) = 2 %
    for visited, revisited, k, budget in [(1, 0, 1, 0.015), (30, 1, 1, 0.02), (12, 0, 2, 0.03), (50, 2, 1, 0.05)]:
        n = walk_need(visited, revisited, k, budget)
        assert (revisited + k) / (visited + n - 1) <= budget + 1e-12 < (revisited + k) / (visited + n - 2)


@pytest.mark.parametrize("bad", [-0.1, 1.5, float("nan"), "0.1", True])
def test_bad_budgets_are_refused(bad: object) -> None:
    with pytest.raises(RefusedInputError, match="dr_budget must be a fraction in"):
        make_planner("grounded", dr_budget=bad)
    with pytest.raises(RefusedInputError, match="dr_budget must be a fraction in"):
        make_planner("mission", dr_budget=bad)


def test_budget_with_c2_prices_dr_within_the_limit() -> None:
    cr = np.array([0.5, 0.6, 0.62])
    dr = np.array([0.0, 0.01, 0.02])
    assert budget_stop(cr, dr, 0.05)[0] == 2  # c2 = 0: the most CR that fits
    assert budget_stop(cr, dr, 0.05, c2=3.0)[0] == 1  # +2 pp CR is not worth +1 pp DR at c2 = 3
    assert budget_stop(cr, dr, 0.015, c2=0.5)[0] == 1  # the limit still holds
    with pytest.raises(RefusedInputError, match="search_nodes must be a positive integer"):
        GroundedPlanner(dr_budget=0.01, search_nodes=0)


@needs_native
@pytest.mark.parametrize("family,density,budget", [("blocks", "dense", 0.015), ("scattered", "medium", 0.0173), ("scattered", "dense", 0.03)])
def test_one_shot_plan_fits_the_budget_and_beats_a_revisit_free_path(family: str, density: str, budget: float) -> None:
    grid = generate_map(family, density, 10, 10, seed=21)
    start = grid.free_cells()[5]
    plan = GroundedPlanner(dr_budget=budget, search_nodes=EFFORT).plan(grid, None, start)
    assert validate_plan(grid, start, plan.cells) == []
    m = evaluate_trajectory(grid, [start, *plan.cells])
    assert m.duplicate_rate <= budget + 1e-12
    assert plan.predicted_duplicate_rate == pytest.approx(m.duplicate_rate)
    # never less than the longest revisit-free path (DR 0 always fits)
    cells = grid.free_cells()
    idx = {c: i for i, c in enumerate(cells)}
    adj = [[idx[(x + dx, y + dy)] for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0)) if (x + dx, y + dy) in idx] for x, y in cells]
    r = lw.longest_path(lw.build_graph(adj, [(x + y) & 1 for x, y in cells]), idx[start], time_s=1.0)
    assert r.proved
    assert m.coverage_rate * grid.free_count >= r.weight
    assert plan.extras["dr_budget"] == budget and plan.extras["search_nodes_used"] <= EFFORT * 1.01  # a call may overrun its limit by a node


@needs_native
def test_fixed_effort_is_reproducible() -> None:
    grid = generate_map("scattered", "dense", 10, 10, seed=4)
    start = grid.free_cells()[0]
    a = GroundedPlanner(dr_budget=0.03, search_nodes=EFFORT).plan(grid, None, start)
    b = GroundedPlanner(dr_budget=0.03, search_nodes=EFFORT).plan(grid, None, start)
    assert a.cells == b.cells and a.extras["search_nodes_used"] == b.extras["search_nodes_used"]
    assert not a.extras["search_capped"]


def test_full_budget_covers_everything_and_zero_budget_never_revisits() -> None:
    grid = generate_map("blocks", "medium", 10, 10, seed=3)
    start = grid.free_cells()[0]
    full = GroundedPlanner(dr_budget=1.0, search_nodes=EFFORT).plan(grid, None, start)
    assert evaluate_trajectory(grid, [start, *full.cells]).coverage_rate == 1.0
    none = GroundedPlanner(dr_budget=0.0, search_nodes=EFFORT).plan(grid, None, start)
    m = evaluate_trajectory(grid, [start, *none.cells])
    assert m.duplicate_rate == 0.0 and 0.5 < m.coverage_rate < 1.0
    assert "reaching them would take the mission's DR over the budget (0.00%)" in none.explanation


@needs_native
@pytest.mark.parametrize("name", ["grounded", "mission"])
@pytest.mark.parametrize("family,density,budget", [("blocks", "dense", 0.015), ("scattered", "dense", 0.03)])
def test_budget_holds_over_a_receding_horizon_mission(name: str, family: str, density: str, budget: float) -> None:
    grid = generate_map(family, density, 10, 10, seed=8)
    start = grid.free_cells()[7]
    params = {"search_nodes": EFFORT} if name == "grounded" else {"grounded_params": {"search_nodes": EFFORT}}
    one = make_planner(name, dr_budget=budget, **params).plan(grid, None, start)
    traj = run_receding_horizon(make_planner(name, dr_budget=budget, **params), grid, start, horizon=1)
    assert validate_plan(grid, start, traj[1:]) == []
    m = evaluate_trajectory(grid, traj)
    assert m.duplicate_rate <= budget + 1e-12  # the mission as flown, replanned at every cell
    assert m.coverage_rate >= evaluate_trajectory(grid, [start, *one.cells]).coverage_rate  # never worse than the first plan


def test_mission_over_budget_already_plans_fewest_revisits() -> None:
    grid = generate_map("blocks", "sparse", 10, 10, seed=1)
    a = grid.free_cells()[0]
    b = next(c for c in grid.free_cells() if abs(c[0] - a[0]) + abs(c[1] - a[1]) == 1)
    cov = CoverageState.empty(grid)
    for c in (a, b, a, b):  # both cells revisited: DR 100 % so far
        cov.visit(c)
    plan = GroundedPlanner(dr_budget=0.01, search_nodes=EFFORT).plan(grid, cov, b)
    assert validate_plan(grid, b, plan.cells) == []
    assert plan.predicted_duplicate_rate > 0.01 and "over the budget already" in plan.explanation
    m = evaluate_trajectory(grid, [b, *plan.cells], cov)
    assert m.revisited_count == 2 and m.coverage_rate > 0.9  # no new revisit; new cells dilute DR


def test_mission_with_an_instruction_stops_where_the_budget_still_holds() -> None:
    """With an instruction the spec-obeying walk is cut at its best prefix within the budget."""
    grid = generate_map("scattered", "medium", 10, 10, seed=2)
    spec = parse_instruction("cover the whole field, never enter the no-fly zone at (5, 5)", width=10, height=10)
    start = next(c for c in grid.free_cells() if c != (5, 5))
    fixed = {"kicks": 40, "time_budget_s": 10.0}  # a fixed search effort: both plans see the same walk
    full = make_planner("mission", **fixed).plan(grid, None, start, spec=spec)
    for budget in (0.05, 0.1):
        plan = make_planner("mission", dr_budget=budget, **fixed).plan(grid, None, start, spec=spec)
        assert validate_plan(grid, start, plan.cells, {(5, 5)}) == []
        assert plan.cells == full.cells[: len(plan.cells)] and plan.extras["dr_budget"] == budget
        prefixes = [evaluate_trajectory(grid, [start, *full.cells[:k]]) for k in range(len(full.cells) + 1)]
        best = max(p.coverage_rate for p in prefixes if p.duplicate_rate <= budget)
        m = evaluate_trajectory(grid, [start, *plan.cells])
        assert m.duplicate_rate <= budget and m.coverage_rate == best
    assert evaluate_trajectory(grid, [start, *full.cells]).duplicate_rate > 0.1  # so the cut is real


def test_cli_plan_dr_budget(capsys: pytest.CaptureFixture[str]) -> None:
    rc = cli.main(["plan", "--map", "config/maps/sample_field.yaml", "--start", "0,0", "--dr-budget", "1.5%", "--json"])
    assert rc == 0
    import json

    doc = json.loads(capsys.readouterr().out)
    assert doc["valid"] and doc["metrics"]["duplicate_rate"] <= 0.015 and doc["extras"]["dr_budget"] == 0.015
    assert cli.main(["plan", "--map", "config/maps/sample_field.yaml", "--start", "0,0", "--dr-budget", "2"]) == 2
    assert "between 0 and 1" in capsys.readouterr().err
    assert cli.main(["plan", "--map", "config/maps/sample_field.yaml", "--start", "0,0", "--dr-budget", "0.01", "--planner", "lawnmower"]) == 2
    assert "grounded and mission planners only" in capsys.readouterr().err


def _revisit_front():
    from skypilot.bench.studies import revisit_front

    return revisit_front


def test_revisit_front_per_mission_optimum_and_when_it_is_proved() -> None:
    rf = _revisit_front()
    rec = {"free": 70, "cells": 70, "exact": [60, 66, 68], "proved": [True, True, False]}
    assert rf.per_mission_best(rec, 0.015) == 60  # one revisit over 66 cells is DR 1.52 %: does not fit
    assert rf.per_mission_best({**rec, "exact": [60, 67, 68]}, 0.015) == 67
    assert rf.per_mission_proved(rec, 0.015)  # k = 2 cannot fit on 70 cells (2 / 70 > 1.5 %): its proof is not needed
    assert not rf.per_mission_proved({**rec, "proved": [True, False, True]}, 0.015)
    assert not rf.per_mission_proved({**rec, "exact": [60], "proved": [True]}, 0.015)  # k = 1 fits and was not searched
    assert not rf.per_mission_proved(rec, 0.03)  # k = 2 could fit at 3 % and is not proved
    assert rf.mean_cr_lp([rec], 0.0) == pytest.approx(60 / 70) and rf.mean_cr_lp([rec], 1.0) == pytest.approx(68 / 70)


@needs_native
def test_revisit_front_exact_bounds_the_search() -> None:
    rf = _revisit_front()
    grid = generate_map("scattered", "dense", 6, 6, seed=3)
    start = grid.free_cells()[0]
    rec = rf.exact_front(grid, start, 2, need=[0, 0, 0], pair_nodes=50_000, effort=5_000)
    assert rec["proved"] == [True, True, True]
    assert rec["exact"] == sorted(rec["exact"]) and all(s <= e for s, e in zip(rec["search"], rec["exact"]))
    again = rf.exact_front(grid, start, 1, need=[0, 0], effort=5_000, known=rec)  # reuses the exact figures
    assert again["exact"] == rec["exact"][:2] and again["proved"] == [True, True] and len(again["search"]) == 2
