"""The fewest-revisits walk search (skypilot.planners.long_walk, C kernel native/paths.c) and
its use by the grounded planner for c2 > 0, with and without the native library."""

from __future__ import annotations

import itertools
from collections import Counter

import numpy as np
import pytest

from skypilot import native
from skypilot.coverage import validate_plan
from skypilot.grid import GridMap, generate_map
from skypilot.planners import long_walk as lw
from skypilot.planners.grounded import GroundedPlanner, hub_walk

needs_native = pytest.mark.skipif(not lw.available(), reason="native kernels not built (scripts/build_native.sh)")


def grid_graph(obstacles: np.ndarray) -> tuple[list[tuple[int, int]], list[list[int]], list[int]]:
    """Cells (x, y), 4-neighbour lists and colours of the free cells of a mask (row 0 = south)."""
    H, W = obstacles.shape
    cells = [(x, y) for y in range(H) for x in range(W) if not obstacles[y, x]]
    idx = {c: i for i, c in enumerate(cells)}
    adj = [[idx[(x + dx, y + dy)] for dx, dy in ((0, 1), (1, 0), (0, -1), (-1, 0)) if (x + dx, y + dy) in idx] for x, y in cells]
    return cells, adj, [(x + y) & 1 for x, y in cells]


def brute_force(adj: list[list[int]], start: int, k: int) -> int:
    """Most cells a walk from start covers with at most k distinct revisited cells (exact)."""
    best, seen, stack = 1, set(), [(start, 1 << start, 0)]
    while stack:
        state = stack.pop()
        if state in seen:
            continue
        seen.add(state)
        cur, vis, rev = state
        best = max(best, bin(vis).count("1"))
        for u in adj[cur]:
            b = 1 << u
            if not vis & b:
                stack.append((u, vis | b, rev))
            elif rev & b:
                stack.append((u, vis, rev))
            elif bin(rev).count("1") < k:
                stack.append((u, vis, rev | b))
    return best


def check_walk(adj: list[list[int]], walk: list[int], start: int, max_revisited: int) -> None:
    assert walk[0] == start
    assert all(b in adj[a] for a, b in zip(walk, walk[1:])), "consecutive cells must be 4-neighbours"
    assert sum(1 for v in Counter(walk).values() if v > 1) <= max_revisited


@needs_native
def test_hamiltonian_path_on_open_field() -> None:
    cells, adj, color = grid_graph(np.zeros((3, 3), dtype=bool))
    r = lw.longest_path(lw.build_graph(adj, color), 0)  # from a corner: a snake covers all 9
    assert r.weight == 9 and r.proved
    check_walk(adj, r.path, 0, 0)
    assert len(r.path) == 9
    # from an edge middle of 3 x 3 no Hamiltonian path exists (colour classes 5 / 4): 8 cells
    mid = cells.index((1, 0))
    r = lw.longest_path(lw.build_graph(adj, color), mid)
    assert r.weight == 8 and r.proved
    assert lw.root_bound(lw.build_graph(adj, color), mid) == 8


@needs_native
def test_matches_brute_force_on_small_maps() -> None:
    rng = np.random.default_rng(3)
    for _ in range(40):
        obs = rng.random((int(rng.integers(2, 5)), int(rng.integers(2, 5)))) < 0.25
        cells, adj, color = grid_graph(obs)
        if len(cells) < 2:
            continue
        start = int(rng.integers(len(cells)))
        for k in (0, 1, 2):
            best = 0
            for hubs in itertools.combinations(range(len(cells)), k):
                r = lw.longest_path(lw.build_graph(adj, color, list(hubs), 3), start)
                assert r.proved
                check_walk(adj, r.path, start, k)
                assert len(set(r.path)) == r.weight
                best = max(best, r.weight)
            assert best == brute_force(adj, start, k), (obs.astype(int).tolist(), start, k)


@needs_native
def test_long_walks_k0_revisit_free_k1_one_hub() -> None:
    grid = generate_map("blocks", "dense", 10, 10, seed=7)
    cells, adj, color = grid_graph(grid.obstacles)
    start = 0
    res = lw.long_walks(adj, color, start, 2, 0.05, seed=1)
    assert res is not None and [r.hubs for r in res] == [0, 1, 2]
    assert len(res[0].walk) == len(set(res[0].walk)) == res[0].covered  # k = 0: no cell twice
    check_walk(adj, res[0].walk, start, 0)
    check_walk(adj, res[1].walk, start, 1)
    check_walk(adj, res[2].walk, start, 2)
    assert res[0].covered <= res[1].covered <= res[2].covered
    if res[1].covered > res[0].covered:  # a longer k = 1 walk must revisit exactly one cell
        assert sum(1 for v in Counter(res[1].walk).values() if v > 1) == 1


@needs_native
def test_budget_walks_are_exact_at_k0_and_k1_with_the_effort_to_prove() -> None:
    rng = np.random.default_rng(5)
    for _ in range(25):
        obs = rng.random((int(rng.integers(3, 5)), int(rng.integers(3, 5)))) < 0.25
        cells, adj, color = grid_graph(obs)
        if len(cells) < 3:
            continue
        start = int(rng.integers(len(cells)))
        res = lw.budget_walks(adj, color, start, 2, [0, 0, 0], lw.Effort.start(5.0, 200_000), seed=3, copies=3)
        assert [r.hubs for r in res] == [0, 1, 2]
        for k, r in enumerate(res):
            check_walk(adj, r.walk, start, k)
            assert len(set(r.walk)) == r.covered
        assert res[0].covered == brute_force(adj, start, 0) and res[0].proved
        assert res[1].covered == brute_force(adj, start, 1), (obs.astype(int).tolist(), start)
        assert res[1].covered <= res[2].covered <= brute_force(adj, start, 2)


@needs_native
def test_budget_walks_skip_revisits_that_cannot_fit_and_give_k0_the_rest() -> None:
    grid = generate_map("blocks", "dense", 10, 10, seed=7)
    cells, adj, color = grid_graph(grid.obstacles)
    start = 0
    r1 = lw.long_walks(adj, color, start, 1, 5.0, seed=1, copies=2)
    assert r1 is not None
    need = r1[1].covered + 1  # no walk with one revisit covers this many (k = 1 proved below)
    assert r1[1].proved
    eff = lw.Effort.start(5.0, 20_000)
    res = lw.budget_walks(adj, color, start, 1, [0, need], eff, seed=1, copies=2)
    assert res[1].walk == res[0].walk and res[1].covered == res[0].covered  # nothing with a revisit fits
    assert res[0].covered == r1[0].covered and len(lw.revisited(res[0].walk)) == 0
    # through long_walks: the same search, and k above 2 carries k = 2's walk
    via = lw.long_walks(adj, color, start, 3, 0.0, seed=1, copies=2, effort=lw.Effort.start(5.0, 20_000), need=[0, need, 2 * need, 3 * need])
    assert via is not None and [w.hubs for w in via] == [0, 1, 2, 3] and via[3].covered == via[2].covered


@needs_native
def test_budget_search_covers_more_than_the_plain_one_at_the_same_effort() -> None:
    # The DR-budget search (hubs by neighbours off the revisit-free walk, hinted) against the
    # plain long_walks at the benchmark's 40,000 nodes on the first 6 scattered medium maps of
    # seed 0 (deterministic: a fixed effort). Measured over 50 maps: 89.2 % against 89.0-89.1 %.
    from skypilot.bench.episode import episode_map

    plain = budget = 0
    for e in range(6):
        grid, start = episode_map("scattered", "medium", e, 0, (10, 10))
        cells, adj, color = grid_graph(grid.obstacles)
        s = cells.index(start)
        a = lw.long_walks(adj, color, s, 1, 0.0, seed=1, copies=2, effort=lw.Effort.start(5.0, 40_000))
        b = lw.long_walks(adj, color, s, 1, 0.0, seed=1, copies=2, effort=lw.Effort.start(5.0, 40_000), need=[0, 58])
        assert a is not None and b is not None
        check_walk(adj, b[1].walk, s, 1)
        plain += a[1].covered
        budget += b[1].covered
    assert budget >= plain


@needs_native
def test_front_of_a_covering_walk_is_valid_walks() -> None:
    grid = generate_map("scattered", "medium", 10, 10, seed=11)
    cells, adj, color = grid_graph(grid.obstacles)
    full = hub_walk(adj, len(cells), np.random.default_rng(0))  # revisit-free paths + fewest-revisit transits
    assert full is not None
    assert set(full) == set(range(len(cells)))
    check_walk(adj, full, 0, len(cells))
    import time

    front = lw.hub_front(adj, color, 0, [full], time.perf_counter() + 0.05, seed=2)
    walks = front.walks()
    assert walks and walks[-1][1] == len(cells)
    for r, v, w in walks:
        check_walk(adj, w, 0, r)
        assert len(set(w)) == v and len(lw.revisited(w)) == r
    assert [v for _, v, _ in walks] == sorted(v for _, v, _ in walks)


def _plan_and_check(grid: GridMap, start: tuple[int, int], c2: float) -> None:
    plan = GroundedPlanner(c2=c2, seed=0).plan(grid, None, start)
    assert validate_plan(grid, start, plan.cells) == []
    assert 0 < plan.predicted_coverage_rate <= 1


@pytest.mark.parametrize("family,density", [("blocks", "dense"), ("scattered", "medium")])
def test_planner_c2_walks_valid_native(family: str, density: str) -> None:
    grid = generate_map(family, density, 10, 10, seed=5)
    start = grid.free_cells()[3]
    _plan_and_check(grid, start, 2.0)
    _plan_and_check(grid, start, 0.5)


def test_planner_c2_python_fallback(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SKYPILOT_NATIVE", "0")
    assert native.load() is None and not lw.available()
    assert lw.long_walks([[1], [0]], [0, 1], 0, 2, 0.01) is None
    grid = generate_map("blocks", "dense", 10, 10, seed=5)
    start = grid.free_cells()[0]
    plan = GroundedPlanner(c2=2.0, seed=0, hub_budget_s=0.02, path_budget_s=0.01).plan(grid, None, start)
    assert validate_plan(grid, start, plan.cells) == []
    assert "fewest-revisits" not in plan.explanation


@needs_native
def test_planner_native_no_worse_than_k0_path() -> None:
    """With a high c2 the plan is at least the longest revisit-free path (DR 0)."""
    grid = generate_map("blocks", "dense", 10, 10, seed=9)
    start = grid.free_cells()[10]
    plan = GroundedPlanner(c2=100.0, seed=0, search_nodes=20_000).plan(grid, None, start)  # fixed effort: any load
    assert validate_plan(grid, start, plan.cells) == []
    assert plan.predicted_duplicate_rate == 0
    cells, adj, color = grid_graph(grid.obstacles)
    r = lw.longest_path(lw.build_graph(adj, color), cells.index(start), time_s=1.0)
    assert len(plan.cells) + 1 >= r.weight - (0 if r.proved else 2)


@pytest.mark.slow
@needs_native
def test_no_walk_found_beats_the_cached_ilp_bounds() -> None:
    # The README's scattered-dense impossibility rests on the cached per-map ILP bounds (a
    # relaxation, so an upper bound). Cross-check them against real walks: on every cached map
    # and k, the C search's best walk must not cover more cells than the bound allows.
    import json
    from pathlib import Path

    from skypilot.bench.episode import episode_map

    cache = json.loads((Path(__file__).resolve().parents[1] / "bench/results/table1-seed0/hub_bound_cache.json").read_text())
    checked = 0
    for key, rec in cache.items():
        family, density, ep = key.split("/")[:3]
        grid, start = episode_map(family, density, int(ep), 0, (10, 10))
        cells, adj, color = grid_graph(grid.obstacles)
        walks = lw.long_walks(adj, color, cells.index(start), len(rec["bounds"]) - 1, 0.3, seed=int(ep), copies=2)
        assert walks is not None
        for k, bound in enumerate(rec["bounds"]):
            assert walks[k].covered <= bound, (key, k, walks[k].covered, bound)
            check_walk(adj, walks[k].walk, cells.index(start), k)
        checked += 1
    assert checked == 150  # blocks dense, scattered medium, scattered dense: 50 maps each
