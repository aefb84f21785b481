"""Large fields: the grid covering-walk kernel (native/grid_tour.c), grounded's large-field path
(planners/large_grid.py) with warm replans, and ``skypilot bench scale``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from skypilot import native
from skypilot.bench.scale import lower_bound
from skypilot.bench.scale_maps import scale_episode, scale_field
from skypilot.cli import main
from skypilot.coverage import CoverageState, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridError, GridMap
from skypilot.planners import grid_tour, large_grid, make_planner
from skypilot.planners.pendant import pendant_trees

needs_native = pytest.mark.skipif(not grid_tour.available(), reason="native kernels not built (make setup builds them)")


def _covers(grid: GridMap, start, cells, need: np.ndarray) -> bool:
    seen = np.zeros_like(need)
    seen[start[1], start[0]] = True
    for x, y in cells:
        seen[y, x] = True
    return bool((need <= seen).all())


@needs_native
def test_open_field_gets_a_hamiltonian_walk():
    # 40 x 40 open, from a corner: a boustrophedon covers it in free - 1 moves; the search stops there
    grid = GridMap(np.zeros((40, 40), dtype=bool))
    h = grid_tour.grid_handle(grid)
    w = grid_tour.covering_walk(h, ~grid.obstacles, (0, 0), budget_s=10.0, kicks=20_000)
    assert w.moves == 1599
    assert not validate_plan(grid, (0, 0), w.cells())
    assert w.stats["nodes"] == 1600


@needs_native
@pytest.mark.parametrize("seed", range(6))
def test_random_large_plans_are_valid_complete_and_respect_no_fly(seed):
    rng = np.random.default_rng(seed)
    fam = ("blocks", "scattered")[seed % 2]
    size = int(rng.integers(40, 56))
    grid = scale_field(fam, float(rng.choice([0.15, 0.3])), size, size, seed)
    free = grid.free_cells()
    start = free[int(rng.integers(len(free)))]
    cov = CoverageState.empty(grid)
    for i in rng.choice(len(free), size=len(free) // 5, replace=False):  # a fifth flown already
        cov.visit(free[int(i)])
    no_fly = frozenset(free[int(i)] for i in rng.choice(len(free), size=3, replace=False)) - {start}
    plan = make_planner("grounded", time_budget_s=0.02, seed=seed).plan(grid, cov, start, no_fly=no_fly)
    assert plan.extras["search"] == "grid_tour"
    assert validate_plan(grid, start, plan.cells, no_fly) == []
    fly = ~grid.obstacles
    for x, y in no_fly:
        fly[y, x] = False
    from scipy import ndimage

    lab, _ = ndimage.label(fly)
    need = (lab == lab[start[1], start[0]]) & (cov.visits == 0)
    assert _covers(grid, start, plan.cells, need)
    assert plan.predicted_coverage_rate == pytest.approx(1.0 - ((~grid.obstacles) & ~need & (cov.visits == 0)).sum() / grid.free_count)


@needs_native
@pytest.mark.parametrize("name", ["grounded", "mission"])
def test_warm_replans_reuse_the_walk_and_never_grow(name):
    grid, start, _ = scale_episode("blocks", 0.15, 48, 0)
    planner = make_planner(name, time_budget_s=0.05)
    cov = CoverageState.empty(grid)
    cov.visit(start)
    plan = planner.plan(grid, cov, start)
    assert plan.planner == name and plan.extras["search"] == "grid_tour" and not plan.extras["warm"]
    pos = start
    for _ in range(6):
        pos = plan.cells[0]
        cov.visit(pos)
        nxt = planner.plan(grid, cov, pos)
        assert nxt.extras["warm"] and nxt.extras["previous_remainder"] == len(plan.cells) - 1
        assert len(nxt.cells) <= len(plan.cells) - 1
        assert validate_plan(grid, pos, nxt.cells) == []
        assert _covers(grid, pos, nxt.cells, (~grid.obstacles) & (cov.visits == 0))
        plan = nxt
    # off the walk (the drone drifted): a cold plan again
    far = max(grid.free_cells(), key=lambda c: abs(c[0] - pos[0]) + abs(c[1] - pos[1]))
    assert not planner.plan(grid, cov, far).extras["warm"]


@needs_native
def test_horizon_cuts_the_plan_not_the_walk():
    grid, start, _ = scale_episode("scattered", 0.15, 44, 1)
    plan = make_planner("grounded", time_budget_s=0.02).plan(grid, None, start, horizon=3)
    assert len(plan.cells) == 3 and plan.extras["walk_length"] >= grid.free_count - 1


def test_small_fields_keep_the_closure_search():
    grid, start, _ = scale_episode("blocks", 0.15, 10, 0)
    plan = make_planner("grounded").plan(grid, None, start)
    assert "search" not in plan.extras  # 10 x 10: the closure search, unchanged
    assert not large_grid.applies(make_planner("grounded"), grid, None)
    big, _, _ = scale_episode("blocks", 0.15, 48, 0)
    assert not large_grid.applies(make_planner("grounded", c2=4.0), big, None)  # trade-off: the closure path


@needs_native
def test_bad_input_gets_clear_errors():
    obs = np.zeros((40, 40), dtype=bool)
    obs[0:3, 30] = obs[2, 30:40] = True  # walls off (31..39, 0..1)
    grid = GridMap(obs)
    with pytest.raises(GridError, match=r"18 free cell\(s\) unreachable from start \(0, 0\)"):
        make_planner("grounded").plan(grid, None, (0, 0))
    open_grid = GridMap(np.zeros((40, 40), dtype=bool))
    with pytest.raises(GridError, match="inside the no-fly zone"):
        make_planner("grounded").plan(open_grid, None, (1, 1), no_fly=frozenset({(1, 1)}))
    with pytest.raises(GridError, match="coverage is 3 x 3 but the map is 40 x 40"):
        make_planner("grounded").plan(open_grid, CoverageState(np.zeros((3, 3), dtype=np.int32)), (0, 0))
    with pytest.raises(RefusedInputError, match="horizon must be at least 1"):
        make_planner("grounded").plan(open_grid, None, (0, 0), horizon=0)


def test_without_the_kernel_closure_or_a_clear_error(monkeypatch):
    monkeypatch.setenv("SKYPILOT_NATIVE", "0")
    assert not grid_tour.available() and not native.available()
    mid = GridMap(np.zeros((40, 40), dtype=bool))  # the closure still fits: its (slower) search answers
    plan = make_planner("grounded", time_budget_s=0.01).plan(mid, None, (0, 0))
    assert "search" not in plan.extras and validate_plan(mid, (0, 0), plan.cells) == []
    huge = GridMap(np.zeros((90, 90), dtype=bool))
    with pytest.raises(GridError, match="needs the native grid kernel"):
        make_planner("grounded").plan(huge, None, (0, 0))


def test_lower_bounds():
    open3 = GridMap(np.zeros((3, 3), dtype=bool))
    # from an edge middle (the minority colour, 4 of 9 cells): 2 * 5 - 1 = 9 moves at least
    assert lower_bound(open3, (1, 0)) == {"free_minus_1": 8, "parity": 9, "leaf": 8, "pendant": 8, "bridges": 8, "best": 9}
    assert lower_bound(open3, (0, 0))["best"] == 8  # a corner: a Hamiltonian path exists
    comb = np.ones((3, 7), dtype=bool)  # a spine (row 0) with four teeth (x = 0, 2, 4, 6 at row 1..2)
    comb[0, :] = False
    for x in (0, 2, 4, 6):
        comb[1:, x] = False
    lb = lower_bound(GridMap(comb), (3, 0))
    assert lb["leaf"] == 15 - 1 + 3  # 4 dead ends, one may be the walk's end
    # the comb is a tree: every edge twice except those on the way to the farthest cell (5 away)
    assert lb["pendant"] == lb["bridges"] == lb["best"] == 2 * 14 - 5


def test_pendant_bound_counts_dead_end_corridors_and_never_passes_the_optimum():
    obs = np.ones((3, 9), dtype=bool)  # a 3 x 3 block with a 3-cell corridor on either side
    obs[:, 3:6] = False
    obs[1, :] = False
    lb = lower_bound(GridMap(obs), (3, 0))
    # one corridor flown in and out (6 moves for 3 cells), the walk ends in the other
    assert lb["leaf"] == 15 - 1 + 1 and lb["pendant"] == 15 - 1 + 3 == lb["best"]
    ref = make_planner("reference")
    assert len(ref.plan(GridMap(obs), None, (3, 0)).cells) >= lb["best"]
    tight = 0
    for seed in (0, 2, 3, 4, 5, 6, 7):  # exact optima (MILP) on small scattered fields
        grid = scale_field("scattered", 0.3, 7, 7, seed)
        free = grid.free_cells()
        start = free[seed % len(free)]
        plan = ref.plan(grid, None, start)
        assert plan.extras["optimal"]
        lb = lower_bound(grid, start)
        assert len(plan.cells) >= lb["best"] >= lb["bridges"], (seed, len(plan.cells), lb)
        tight += lb["pendant"] > lb["leaf"]
    assert tight >= 4  # the pendant bound is the tighter one on most of these fields


def test_bridge_bound_counts_the_way_back_over_a_corridor():
    obs = np.ones((2, 11), dtype=bool)  # 2 x 3 blocks A | C | B joined by one-cell corridors, the start in C
    obs[:, 0:3] = obs[:, 4:7] = obs[:, 8:11] = False
    obs[0, 3] = obs[0, 7] = False
    grid = GridMap(obs)
    lb = lower_bound(grid, (5, 0))
    # no dead end (pendant = free - 1) and parity 20, but A or B is flown to and back over its
    # corridor: 5 parts, the farthest 2 bridges away: 20 - 2 + 5 - 2
    assert lb["pendant"] == 19 and lb["parity"] == 20 and lb["bridges"] == lb["best"] == 21
    plan = make_planner("reference").plan(grid, None, (5, 0))
    assert plan.extras["optimal"] and len(plan.cells) == 22


@needs_native
@pytest.mark.parametrize("fam", ["blocks", "scattered"])
def test_walks_respect_the_lower_bound(fam):
    for ep in range(2):
        grid, start, _ = scale_episode(fam, 0.3, 40, ep)
        w = grid_tour.covering_walk(grid_tour.grid_handle(grid), ~grid.obstacles, start, budget_s=5.0, kicks=3000, seed=ep)
        assert w.moves >= lower_bound(grid, start)["best"]
        assert not validate_plan(grid, start, w.cells())


def test_bench_scale_cli(tmp_path, capsys):
    out = tmp_path / "scale"
    rc = main(["bench", "scale", "--out", str(out), "--sizes", "10,40", "--episodes", "1", "--families", "blocks",
               "--fractions", "0.15", "--no-lkh", "--warm-steps", "3", "--no-plots"])
    assert rc == 0
    doc = json.loads((out / "results.json").read_text())
    assert [r["size"] for r in doc["summary"]] == [10, 40]
    assert all(r["valid"] and r["complete"] for r in doc["records"])
    assert doc["records"][1]["moves"] >= doc["records"][1]["lower_bound"]["best"]
    assert "| 40 x 40 | blocks 15 % | 1 |" in (out / "table.md").read_text()
    # the cold 40 x 40 plan runs grounded's default searches at once, the 10 x 10 one the closure search
    assert [r["threads"] for r in doc["records"]] == [1, grid_tour.default_threads()]
    assert f"s ({grid_tour.default_threads()}) |" in (out / "table.md").read_text().splitlines()[3]
    assert "| 40 x 40 | blocks 15 % |" in capsys.readouterr().out


@pytest.mark.parametrize("argv,msg", [
    (["--sizes", "ten"], "--sizes: expected a comma list of integers"),
    (["--sizes", "2"], "--sizes"),
    (["--families", "rocks"], "--families: unknown map family 'rocks'"),
    (["--fractions", "0.9"], "--fractions"),
    (["--episodes", "0"], "--episodes"),
])
def test_bench_scale_cli_refuses_bad_input(tmp_path, capsys, argv, msg):
    assert main(["bench", "scale", "--out", str(tmp_path), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and msg in err[0]


@needs_native
@pytest.mark.slow
def test_200_by_200_walk_is_valid_and_complete():
    for fam in ("blocks", "scattered"):
        grid, start, _ = scale_episode(fam, 0.3, 200, 0)
        plan = make_planner("grounded").plan(grid, None, start)
        assert validate_plan(grid, start, plan.cells) == []
        assert _covers(grid, start, plan.cells, ~grid.obstacles)
        assert len(plan.cells) >= lower_bound(grid, start)["best"]


@needs_native
@pytest.mark.slow
def test_64_by_64_quality_at_fixed_effort():
    # fixed effort (kicks, not seconds): blocks at 15 % within 1.5 % of the lower bound at 7.5 k
    # kicks (measured 0.9 %; LKH-3 at a 1 s limit is 0.5 % above it on these fields)
    gaps = []
    for ep in range(3):
        grid, start, _ = scale_episode("blocks", 0.15, 64, ep)
        w = grid_tour.covering_walk(grid_tour.grid_handle(grid), ~grid.obstacles, start, budget_s=60.0, kicks=7_500, seed=ep)
        gaps.append(w.moves / lower_bound(grid, start)["best"] - 1)
    assert float(np.mean(gaps)) < 0.015, gaps


@needs_native
@pytest.mark.slow
def test_64_by_64_scattered_30_at_fixed_effort():
    # the hardest family: single-cell obstacles at 30 %. At 7.5 k kicks the walks are 6.8 %
    # above the bridge bound on average (LKH-3 at 1 s: 5.7 %); before the greedy LK chains in
    # every kick's descent they were 8.1 % above it at 30 k kicks, before the rounds re-seeded
    # from the flown walk's first visits 12 %
    gaps = []
    for ep in range(3):
        grid, start, _ = scale_episode("scattered", 0.3, 64, ep)
        w = grid_tour.covering_walk(grid_tour.grid_handle(grid), ~grid.obstacles, start, budget_s=60.0, kicks=7_500, seed=ep)
        assert not validate_plan(grid, start, w.cells())
        gaps.append(w.moves / lower_bound(grid, start)["best"] - 1)
    assert float(np.mean(gaps)) < 0.08, gaps


@needs_native
def test_planning_session_replans_warm_on_a_large_field():
    # the planner node's path: PlanningSession("mission") -> MissionPlanner -> grounded -> large_grid
    from skypilot.session import PlanningSession
    from skypilot.validation import SizeLimits

    grid, start, _ = scale_episode("blocks", 0.15, 48, 2)
    session = PlanningSession("mission", planner_params={"time_budget_s": 0.05}, limits=SizeLimits(max_memory_mb=4096))
    session.set_map(grid)
    session.set_pose(start)
    first = session.plan()
    assert first.success and first.plan.extras["search"] == "grid_tour" and not first.plan.extras["warm"]
    visits = np.zeros(grid.obstacles.shape, dtype=np.int32)
    visits[start[1], start[0]] = 1
    pos, prev = start, first.plan
    for _ in range(3):
        pos = prev.cells[0]
        visits[pos[1], pos[0]] += 1
        session.set_visits(visits)
        session.set_pose(pos)
        res = session.plan()
        assert res.success and res.plan.planner == "mission" and res.plan.extras["warm"]
        assert len(res.plan.cells) <= len(prev.cells) - 1
        prev = res.plan


@needs_native
def test_nothing_left_and_cut_off_cells():
    grid = GridMap(np.zeros((30, 30), dtype=bool))
    done = CoverageState(np.ones((30, 30), dtype=np.int32))
    plan = make_planner("grounded").plan(grid, done, (4, 4))
    assert plan.cells == [] and plan.explanation.startswith("nothing left to cover") and plan.predicted_coverage_rate == 1.0
    wall = frozenset((x, 20) for x in range(30))  # a no-fly line cuts rows 21..29 (270 cells) off
    plan = make_planner("grounded", time_budget_s=0.02).plan(grid, None, (0, 0), no_fly=wall)
    assert "270 free cell(s) cut off by the no-fly zone" in plan.explanation
    assert validate_plan(grid, (0, 0), plan.cells, wall) == [] and max(y for _, y in plan.cells) == 19
    assert len(set(plan.cells) | {(0, 0)}) == 600


@needs_native
def test_scale_effort_prints_moves_at_a_fixed_effort(capsys):
    from skypilot.bench import scale_effort

    assert scale_effort.main(["--sizes", "32", "--families", "scattered-0.3", "--episodes", "1", "--kicks", "300"]) == 0
    row = capsys.readouterr().out.strip().splitlines()[-1]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[:3] == ["32 x 32", "scattered 30 %", "300"]
    grid, start, _ = scale_episode("scattered", 0.3, 32, 0)
    assert float(cells[3]) >= lower_bound(grid, start)["best"] and cells[5].endswith("%")  # the LKH-3 cache has this field
    with pytest.raises(SystemExit) as exc:
        scale_effort.main(["--sizes", "x"])
    assert exc.value.code == 2 and "--sizes takes integers" in capsys.readouterr().err


@needs_native
def test_search_nodes_fixes_the_large_field_effort_whatever_the_clock():
    # the planner's fixed effort reaches the grid kernel too (it was ignored there: large-field
    # plans stayed time-budgeted, so a replayed bag or a quality test depended on the load)
    grid, start, _ = scale_episode("scattered", 0.3, 32, 0)
    need = ~grid.obstacles
    need[start[1], start[0]] = False
    cells = int(pendant_trees(~grid.obstacles, need, start).core_need.sum())  # the kicks go by the core searched
    assert 0 < cells < grid.free_count - 1
    a = make_planner("grounded", search_nodes=1).plan(grid, None, start)
    b = make_planner("grounded", search_nodes=1, time_budget_s=1e-9).plan(grid, None, start)
    assert a.extras["search"] == "grid_tour" and a.cells == b.cells
    assert a.extras["grid_kicks"] == b.extras["grid_kicks"] == round(300 * cells / 100)
    fewer = make_planner("grounded", search_nodes=1, effort_kicks=30).plan(grid, None, start)
    assert fewer.extras["grid_kicks"] == round(30 * cells / 100)
    assert validate_plan(grid, start, a.cells) == [] and _covers(grid, start, a.cells, ~grid.obstacles)
    # a warm replan at a fixed effort: half of effort_kicks, one thread, never longer
    planner = make_planner("grounded", search_nodes=1)
    first = planner.plan(grid, None, start)
    cov = CoverageState.from_trajectory(grid, [start, first.cells[0]])
    nxt = planner.plan(grid, cov, first.cells[0])
    assert nxt.extras["warm"] and nxt.extras["grid_kicks"] == 150 and nxt.extras["grid_threads"] == 1
    assert len(nxt.cells) <= len(first.cells) - 1
