"""The C open-tour search (src/skypilot/native/tour.c) behind the grounded planner."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import numpy as np
import pytest

from skypilot import native
from skypilot.bench.episode import episode_map
from skypilot.coverage import validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap
from skypilot.planners import make_planner
from skypilot.planners.grounded import search_order
from skypilot.planners.native_tour import native_search_order
from skypilot.planners.problem import build_problem
from skypilot.planners.tour import greedy_order, tour_length

needs_native = pytest.mark.skipif(not native.available(), reason="native kernels not built (make setup builds them)")


def _problem(grid: GridMap, start=(0, 0)):
    p = build_problem(grid, None, start, frozenset(), False, None)
    D = p.local_dist()
    adj, deg = p.local_adjacency()
    return p, D, adj, deg


def _is_order(o: np.ndarray, n: int) -> bool:
    return o.shape == (n,) and o[0] == 0 and o[-1] == n - 1 and sorted(o.tolist()) == list(range(n))


@pytest.mark.skipif(os.environ.get("SKYPILOT_MAKE_TEST") != "1", reason="meaningful under `make test`, which builds the kernels")
def test_make_builds_the_native_kernels():
    assert native.LIB_PATH.exists() and native.available()


@needs_native
def test_open_field_gets_a_hamiltonian_path():
    # a 6 x 5 open field from a corner: a boustrophedon visits every cell once (29 moves)
    _, D, adj, deg = _problem(GridMap(np.zeros((5, 6), dtype=bool)))
    st: dict[str, int] = {}
    o = native_search_order(D, adj, deg, np.random.default_rng(0), 10, time.perf_counter() + 0.05, stats=st)
    assert _is_order(o, D.shape[0])
    assert tour_length(o, D) == 29 == st["length"]
    assert st["descents"] >= 1  # and it stopped there: nothing is shorter than a Hamiltonian path


@needs_native
@pytest.mark.parametrize("family,density", [("blocks", "dense"), ("scattered", "medium")])
def test_native_walks_are_valid_and_beat_greedy(family, density):
    for ep in range(5):
        grid, start = episode_map(family, density, ep, 0, (10, 10))
        p, D, adj, deg = _problem(grid, start)
        o = native_search_order(D, adj, deg, np.random.default_rng(ep), 40, time.perf_counter() + 0.008)
        assert _is_order(o, D.shape[0])
        assert tour_length(o, D) <= tour_length(greedy_order(D, deg, None, adj), D)
        cells = p.cells_of_order(o)
        assert validate_plan(grid, start, cells) == []
        assert set(cells) | {start} == set(grid.free_cells())


@needs_native
def test_native_matches_the_proved_minimum_on_bench_maps():
    # reference (MILP) minimum walk lengths of seed-0 episodes, from the committed benchmark run
    import json
    from pathlib import Path

    doc = json.loads((Path(__file__).resolve().parents[1] / "bench/results/table1-seed0/results.json").read_text())
    excess = []
    for family in ("blocks", "scattered"):
        for ep in range(10):
            grid, start = episode_map(family, "dense", ep, 0, (10, 10))
            _, D, adj, deg = _problem(grid, start)
            lb = doc["episodes"][family]["dense"]["reference"][ep]["lower_bound"]
            o = native_search_order(D, adj, deg, np.random.default_rng(0), 40, time.perf_counter() + 0.02)
            L = tour_length(o, D)
            assert L >= lb  # nothing beats a proved minimum (else the bound or D is wrong)
            excess.append(L / lb - 1)
    assert np.mean(excess) < 0.01  # the Python search at this budget averages about 1.5 %


@needs_native
def test_warm_start_is_descended_and_checked():
    grid, start = episode_map("blocks", "medium", 3, 0, (10, 10))
    _, D, adj, deg = _problem(grid, start)
    n = D.shape[0]
    warm = greedy_order(D, deg, np.random.default_rng(1), adj)
    o = native_search_order(D, adj, deg, np.random.default_rng(0), 0, time.perf_counter() + 0.002, warm=warm, kicks=0)
    assert _is_order(o, n) and tour_length(o, D) <= tour_length(warm, D)
    bad = warm.copy()
    bad[[1, 2]] = bad[[2, 1]]
    bad[1] = bad[2]  # a repeated node: not a permutation
    with pytest.raises(RefusedInputError, match="permutation"):
        native_search_order(D, adj, deg, np.random.default_rng(0), 0, time.perf_counter() + 0.002, warm=bad)


def test_python_fallback_when_disabled():
    # SKYPILOT_NATIVE=0: the loader says no, and the planner still plans (the Python search)
    code = (
        "from skypilot import native; from skypilot.planners import make_planner; from skypilot.bench.episode import episode_map;"
        "from skypilot.coverage import validate_plan;"
        "g, s = episode_map('blocks', 'medium', 0, 0, (10, 10)); p = make_planner('grounded').plan(g, None, s);"
        "assert native.load() is None; assert validate_plan(g, s, p.cells) == []; print(len(p.cells))"
    )
    env = dict(os.environ, SKYPILOT_NATIVE="0")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert int(out.stdout.strip()) > 50


def test_search_order_falls_back_without_the_library(monkeypatch):
    monkeypatch.setattr(native, "load", lambda: None)
    assert native_search_order(np.zeros((4, 4), dtype=np.int32), [], np.zeros(3), np.random.default_rng(0), 1, time.perf_counter()) is None
    grid, start = episode_map("scattered", "sparse", 1, 0, (10, 10))
    p, D, adj, deg = _problem(grid, start)
    o = search_order(D, adj, deg, np.random.default_rng(0), 8, 2, time.perf_counter() + 0.01, fast=True)
    assert _is_order(o, D.shape[0])


def test_grounded_plans_with_either_search_cover_everything():
    grid, start = episode_map("blocks", "dense", 7, 0, (10, 10))
    plan = make_planner("grounded").plan(grid, None, start)
    assert validate_plan(grid, start, plan.cells) == []
    assert set(plan.cells) | {start} == set(grid.free_cells())


@needs_native
def test_big_field_uses_the_neighbour_list_descent_and_improves_on_greedy():
    # 24 x 24 (about 460 cells, above tour.c's FULL_SCAN_MAX): moves are drawn from the
    # candidate lists, which C builds itself; the walk must still shorten the greedy one a lot
    from skypilot.grid import generate_map

    grid = generate_map("blocks", "medium", 24, 24, seed=1)
    start = grid.free_cells()[0]
    p, D, adj, deg = _problem(grid, start)
    m = D.shape[0] - 1
    assert m > 200
    greedy = tour_length(greedy_order(D, deg, None, adj), D)
    # one greedy walk and its descent, no kicks: what the descent alone gains
    one = native_search_order(D, adj, deg, np.random.default_rng(0), 1, time.perf_counter() + 1.0, kicks=0)
    assert _is_order(one, m + 1) and tour_length(one, D) < 0.95 * greedy
    # a fixed effort (the kick count ends it; the deadline is only a cap): the same order at any load
    o = native_search_order(D, adj, deg, np.random.default_rng(0), 40, time.perf_counter() + 30.0, kicks=3000)
    assert _is_order(o, m + 1)
    assert tour_length(o, D) <= min(tour_length(one, D), 1.05 * (m - 1))
    assert validate_plan(grid, start, p.cells_of_order(o)) == []
