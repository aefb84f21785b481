"""Pendant trees: the cold large-field search covers the core, dead ends are flown as excursions."""

from __future__ import annotations

import numpy as np
import pytest

from skypilot.coverage import CoverageState, validate_plan
from skypilot.grid import GridMap
from skypilot.planners import grid_tour, make_planner
from skypilot.planners.pendant import pendant_trees

needs_native = pytest.mark.skipif(not grid_tour.available(), reason="native grid kernel not built")


def comb(width: int = 40, height: int = 40) -> GridMap:
    """A spine along the south edge, teeth up every even column: one tree of 820 cells."""
    obs = np.ones((height, width), dtype=bool)
    obs[0, :] = False
    obs[:, 0::2] = False
    return GridMap(obs)


def test_a_dead_end_corridor_is_peeled_and_toured_there_and_back():
    # a 3 x 3 block with a corridor of 3 cells off its east side (y = 1)
    obs = np.ones((3, 6), dtype=bool)
    obs[:, :3] = False
    obs[1, 3:] = False
    fly = ~obs
    need = fly.copy()
    need[0, 0] = False  # the start
    trees = pendant_trees(fly, need, (0, 0), keep_deepest=0)
    assert trees.cells == 3 and not trees.core_need[1, 3:].any() and trees.core_need[1, 2]
    attach = 1 * 6 + 2
    assert trees.excursions == {attach: [1 * 6 + 3, 1 * 6 + 4, 1 * 6 + 5, 1 * 6 + 4, 1 * 6 + 3, attach]}
    # spliced at the attachment's first visit; nothing covered twice needlessly at the end
    core_walk = np.array([1, 2, 8, 7, 6, 12, 13, 14], dtype=np.int32)  # (1,0) (2,0) (2,1) (1,1) (0,1) (0,2) (1,2) (2,2)
    flat = trees.splice((0, 0), core_walk, 6, np.zeros_like(need))
    cells = list(zip((flat % 6).tolist(), (flat // 6).tolist()))
    assert validate_plan(GridMap(obs), (0, 0), cells) == []
    assert set(cells) | {(0, 0)} == set(GridMap(obs).free_cells())
    assert len(cells) == len(core_walk) + 2 * 3


def test_covered_trees_get_no_excursion_and_the_deepest_way_stays_in_the_core():
    grid = comb()
    fly = ~grid.obstacles
    need = fly.copy()
    need[0, 0] = False
    need[1:, 0] = False  # the first tooth was flown already
    trees = pendant_trees(fly, need, (0, 0), keep_deepest=1)
    assert all(c % 40 != 0 or c < 40 for t in trees.excursions.values() for c in t)
    # the way to the far end (tooth 38's tip) is core: the walk may end there
    assert trees.core_need[0, 1:39].all() and trees.core_need[1:, 38].all() and not trees.core_need[1:, 2].any()
    assert trees.cells == 819 - 39 - 77


@needs_native
def test_a_field_that_is_one_tree_is_flown_at_its_optimum():
    # on a tree the best walk flies every edge twice but those on the way to its end, which is
    # the cell farthest from the start: 2 (free - 1) - eccentricity = 2 * 819 - 77
    grid = comb()
    assert grid.free_count == 820
    plan = make_planner("grounded", search_nodes=1).plan(grid, None, (0, 0))
    # the core: the ways into the deepest trees (tooth 0, the spine to tooth 38's tip), 39 x 2 + 77
    assert plan.extras["search"] == "grid_tour" and plan.extras["grid_core_moves"] == 155
    assert validate_plan(grid, (0, 0), plan.cells) == []
    assert set(plan.cells) | {(0, 0)} == set(grid.free_cells())
    assert len(plan.cells) == 2 * 819 - 77
    # part of it flown already: the rest only, still valid and complete
    cov = CoverageState.from_trajectory(grid, [(0, y) for y in range(40)] + [(1, 0)])
    rest = make_planner("grounded", search_nodes=1).plan(grid, cov, (1, 0))
    assert validate_plan(grid, (1, 0), rest.cells) == [] and (0, 5) not in rest.cells
    assert set(rest.cells) | {(1, 0)} | {c for c in grid.free_cells() if cov.visited(c)} == set(grid.free_cells())


@needs_native
@pytest.mark.parametrize("seed", range(16))
def test_random_fields_with_flown_cells_and_no_fly_stay_valid_and_complete(seed):
    # dead ends everywhere (30 % obstacles), a part flown already, no-fly cells that make new dead
    # ends: the spliced walk is 4-connected, avoids the no-fly cells, covers every reachable cell
    from scipy import ndimage

    from skypilot.bench.scale_maps import scale_field

    rng = np.random.default_rng(100 + seed)
    size = int(rng.integers(30, 37))
    grid = scale_field(("scattered", "blocks")[seed % 2], 0.3, size, size, seed)
    free = grid.free_cells()
    start = free[int(rng.integers(len(free)))]
    cov = CoverageState.empty(grid)
    for i in rng.choice(len(free), size=int(rng.integers(0, len(free) // 3)), replace=False):
        cov.visit(free[int(i)])
    no_fly = frozenset(free[int(i)] for i in rng.choice(len(free), size=6, replace=False)) - {start}
    plan = make_planner("grounded", search_nodes=1, effort_kicks=20, seed=seed).plan(grid, cov, start, no_fly=no_fly)
    assert plan.extras["search"] == "grid_tour" and plan.extras["grid_pendant_cells"] > 0
    assert validate_plan(grid, start, plan.cells, no_fly) == []
    fly = grid.flyable(no_fly)
    labels, _ = ndimage.label(fly)
    reach = labels == labels[start[1], start[0]]
    seen = cov.visits > 0
    seen[start[1], start[0]] = True
    for x, y in plan.cells:
        seen[y, x] = True
    assert (reach <= seen).all()
    if plan.cells:  # no useless tail: the walk ends on a cell it covers for the first time
        assert not cov.visited(plan.cells[-1]) and plan.cells.count(plan.cells[-1]) == 1 and plan.cells[-1] != start
