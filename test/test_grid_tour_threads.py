"""The grid kernel on several threads: concurrent plans on one map handle (each sp_grid_plan call
has its own BFS scratch), ``covering_walk(threads=...)`` (the shortest of independent seeds,
independent of scheduling) and grounded's ``search_threads`` setting for large cold plans."""

from __future__ import annotations

import math
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from skypilot.bench.scale_maps import scale_episode
from skypilot.coverage import CoverageState, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.planners import grid_tour, large_grid, make_planner
from skypilot.planners.grounded import GroundedPlanner

needs_native = pytest.mark.skipif(not grid_tour.available(), reason="native kernels not built (make setup builds them)")
KICKS = 300  # a fixed effort: the same inputs give the same walk


def _field(fam: str = "scattered", size: int = 40, ep: int = 0):
    grid, start, _ = scale_episode(fam, 0.3, size, ep)
    return grid, start, grid_tour.grid_handle(grid)


@needs_native
def test_concurrent_plans_on_one_handle_match_the_plans_alone():
    grid, start, h = _field()
    need = ~grid.obstacles
    jobs = [(s, None) for s in range(4)]
    alone = {s: grid_tour.covering_walk(h, need, start, 1e6, seed=s, kicks=KICKS) for s, _ in jobs}
    # warm-started plans (the replan path, other scratch use) run beside the cold ones too
    warm_walk = np.concatenate(([start[1] * grid.width + start[0]], alone[0].flat)).astype(np.int32)
    jobs += [(10 + s, warm_walk) for s in range(2)]
    for s in (10, 11):
        alone[s] = grid_tour.covering_walk(h, need, start, 1e6, seed=s, kicks=KICKS, warm=warm_walk, restarts=0)
    assert len({w.moves for s, w in alone.items() if s < 10}) > 1  # the seeds differ: a mix-up would show
    for _ in range(8):
        with ThreadPoolExecutor(max_workers=len(jobs)) as pool:
            got = {s: pool.submit(grid_tour.covering_walk, h, need, start, 1e6, seed=s, kicks=KICKS, warm=w, restarts=0 if w is not None else 1)
                   for s, w in jobs}
            for s, fut in got.items():
                walk = fut.result()
                assert np.array_equal(walk.flat, alone[s].flat), s
                assert walk.stats["far_bfs"] == alone[s].stats["far_bfs"]  # the same distances measured
    assert not validate_plan(grid, start, alone[10].cells())


@needs_native
def test_threads_keep_the_shortest_seed_lowest_on_ties():
    for ep in range(3):
        grid, start, h = _field(ep=ep)
        need = ~grid.obstacles
        one = [grid_tour.covering_walk(h, need, start, 1e6, seed=5 + i, kicks=KICKS) for i in range(3)]
        for threads in (2, 3):
            w = grid_tour.covering_walk(h, need, start, 1e6, seed=5, kicks=KICKS, threads=threads)
            won = min(range(threads), key=lambda i: (one[i].moves, i))
            assert np.array_equal(w.flat, one[won].flat)
            assert w.stats["seed"] == 5 + won and w.stats["threads"] == threads
            assert w.stats["moves_worst"] == max(x.moves for x in one[:threads])
            assert w.stats["kicks"] == one[won].stats["kicks"]
        assert grid_tour.covering_walk(h, need, start, 1e6, seed=5, kicks=KICKS).stats["threads"] == 1


@pytest.mark.parametrize("bad", [0, -1, True, False, math.nan, 2.0, "2", None, 10**6, 1e30, grid_tour.MAX_THREADS + 1])
def test_bad_thread_counts_are_refused(bad):
    with pytest.raises(RefusedInputError, match="search_threads must be an integer from 1 to 64"):
        GroundedPlanner(search_threads=bad) if bad is not None else grid_tour.check_threads(bad, "search_threads")
    if grid_tour.available():
        grid, start, h = _field(size=32)
        with pytest.raises(RefusedInputError, match="threads must be an integer"):
            grid_tour.covering_walk(h, ~grid.obstacles, start, 1e6, kicks=10, threads=bad)


def test_thread_count_settings():
    assert GroundedPlanner().search_threads is None
    assert GroundedPlanner(search_threads=np.int64(3)).search_threads == 3
    assert make_planner("grounded", search_threads=2).search_threads == 2
    assert 1 <= grid_tour.default_threads() <= 2
    assert large_grid.cold_threads(GroundedPlanner()) == grid_tour.default_threads()
    assert large_grid.cold_threads(GroundedPlanner(search_threads=3)) == 3
    assert large_grid.cold_threads(object()) == grid_tour.default_threads()  # a planner without the field


@needs_native
@pytest.mark.parametrize("threads", [None, 1, 2])
def test_cold_plans_use_the_setting_and_warm_replans_one_thread(threads):
    grid, start, _ = scale_episode("blocks", 0.15, 40, 1)
    planner = make_planner("grounded", time_budget_s=0.03, search_threads=threads)
    cov = CoverageState.empty(grid)
    cov.visit(start)
    plan = planner.plan(grid, cov, start)
    want = grid_tour.default_threads() if threads is None else threads
    assert not plan.extras["warm"] and plan.extras["grid_threads"] == want
    assert plan.extras["grid_seed"] in range(want) and plan.extras["grid_moves_worst"] >= plan.extras["grid_core_moves"]  # the searches' walks of the core
    assert validate_plan(grid, start, plan.cells) == []
    pos = plan.cells[0]
    cov.visit(pos)
    nxt = planner.plan(grid, cov, pos)
    assert nxt.extras["warm"] and nxt.extras["grid_threads"] == 1 and len(nxt.cells) <= len(plan.cells) - 1


@needs_native
def test_handle_cache_from_many_threads():
    maps = [scale_episode("blocks", 0.15, 32, ep)[0] for ep in range(6)]
    barrier = threading.Barrier(6)

    def get(i: int):
        barrier.wait()
        return [grid_tour.grid_handle(maps[(i + k) % 6]) for k in range(12)]

    with ThreadPoolExecutor(max_workers=6) as pool:
        for handles in pool.map(get, range(6)):
            assert all(h is not None and h.ptr for h in handles)
    assert len(grid_tour._HANDLES) <= grid_tour._HANDLES_KEPT


@needs_native
def test_scale_effort_threads(capsys):
    from skypilot.bench import scale_effort

    argv = ["--sizes", "32", "--families", "scattered-0.3", "--episodes", "1", "--kicks", "300"]
    assert scale_effort.main([*argv, "--threads", "2"]) == 0
    cells = [c.strip() for c in capsys.readouterr().out.strip().splitlines()[-1].strip("|").split("|")]
    assert cells[:3] == ["32 x 32", "scattered 30 %", "300"] and cells[-1] == "2"
    grid, start, h = _field(size=32)
    best = min(grid_tour.covering_walk(h, ~grid.obstacles, start, 1e6, seed=s, kicks=300).moves for s in (0, 1))
    assert float(cells[3]) == best
    with pytest.raises(SystemExit) as exc:
        scale_effort.main([*argv, "--threads", "0"])
    assert exc.value.code == 2 and "--threads must be an integer from 1 to 64" in capsys.readouterr().err
