"""Planners: completeness, hard constraints, input errors, receding horizon, the reference."""

from __future__ import annotations

from pathlib import Path

import pytest

from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridError, GridMap, generate_map, load_map
from skypilot.planners import PLANNER_NAMES, Plan, Planner, make_planner, run_receding_horizon
from skypilot.planners.closure import closure_for
from skypilot.planners.reference import min_covering_walk

EFFORT = 20_000  # kernel nodes: a fixed search effort, so quality and equality hold on a loaded machine

FAST = ("grounded", "lawnmower", "greedy")
TINY_MODEL = Path(__file__).resolve().parents[1] / "models" / "skypilot-tiny"  # committed by `make model`


def build(name: str):
    """Every planner by name; ``llm`` needs a model directory (the committed small model)."""
    return make_planner(name, model=str(TINY_MODEL)) if name == "llm" else make_planner(name)
# a corridor with a dead end: every covering walk from S must back-track
CORRIDOR = GridMap.from_text(
    """
#.###
.....
"""
)


@pytest.fixture(scope="module")
def field(sample_map_path=None):
    from pathlib import Path

    return load_map(Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml")


@pytest.mark.parametrize("name", FAST)
def test_every_fast_planner_covers_the_sample_field_validly(field, name):
    plan = make_planner(name).plan(field, None, (0, 0))
    assert isinstance(plan, Plan) and plan.planner == name
    assert validate_plan(field, (0, 0), plan.cells) == []
    m = evaluate_trajectory(field, [(0, 0), *plan.cells])
    assert m.coverage_rate == 1.0 and m.success
    assert abs(plan.cells[0][0]) + abs(plan.cells[0][1]) == 1  # cells[0] = next waypoint, adjacent
    assert plan.predicted_coverage_rate == pytest.approx(1.0)
    assert plan.predicted_duplicate_rate == pytest.approx(m.duplicate_rate)
    assert plan.latency_s > 0 and plan.explanation


def test_protocol_and_factory():
    for name in PLANNER_NAMES:
        assert isinstance(build(name), Planner)
    assert make_planner("grounded", c2=3.0).c2 == 3.0
    with pytest.raises(RefusedInputError, match="unknown planner 'nope'"):
        make_planner("nope")
    with pytest.raises(RefusedInputError, match="planner greedy takes no parameter c2"):
        make_planner("greedy", c2=1.0)


def test_grounded_beats_the_baselines_on_the_sample_field(field):
    lengths = {n: len((make_planner(n, search_nodes=EFFORT) if n == "grounded" else make_planner(n)).plan(field, None, (0, 0)).cells)
               for n in FAST}
    assert lengths["grounded"] <= lengths["greedy"] < lengths["lawnmower"]
    assert lengths["grounded"] <= 89  # the proved minimum here is 87 (86 free cells)


def test_reference_proves_the_minimum_on_a_corridor():
    # from (0, 0): 6 free cells, the spur (1, 1) forces one back-track: 6 moves is optimal
    plan = make_planner("reference").plan(CORRIDOR, None, (0, 0))
    assert plan.extras["optimal"] and plan.extras["lower_bound"] == 6 == len(plan.cells)
    assert validate_plan(CORRIDOR, (0, 0), plan.cells) == []
    assert evaluate_trajectory(CORRIDOR, [(0, 0), *plan.cells]).coverage_rate == 1.0


def test_reference_matches_a_brute_force_minimum():
    g = GridMap.from_text("...\n.#.\n...\n..#")
    # a 3 x 4 field: brute force every covering walk up to length 14 from (0, 0)
    free = set(g.free_cells())
    best = None
    frontier = [((0, 0), frozenset({(0, 0)}), 0)]
    seen = set()
    while frontier and best is None:
        nxt = []
        for c, vis, n in frontier:
            if vis == free:
                best = n
                break
            for nb in g.neighbours(c):
                key = (nb, vis | {nb})
                if key not in seen:
                    seen.add(key)
                    nxt.append((nb, vis | {nb}, n + 1))
        frontier = nxt
    cl = closure_for(g)
    res = min_covering_walk(cl, cl.index[(0, 0)])
    assert res.optimal and res.length == best
    assert len(res.walk) == best + 1 and res.walk[0] == cl.index[(0, 0)]


@pytest.mark.parametrize("name", FAST)
def test_no_fly_cells_are_never_entered(field, name):
    no_fly = frozenset((x, y) for x in range(4, 7) for y in range(0, 3))
    plan = make_planner(name).plan(field, None, (0, 0), no_fly=no_fly)
    assert validate_plan(field, (0, 0), plan.cells, no_fly) == []
    assert not set(plan.cells) & no_fly
    m = evaluate_trajectory(field, [(0, 0), *plan.cells])
    assert m.visited_count == field.free_count - len([c for c in no_fly if field.is_free(c)])


def test_no_fly_that_cuts_off_cells_is_explained_not_fatal():
    g = GridMap.from_text(".....\n.....")
    wall = frozenset({(2, 0), (2, 1)})
    plan = make_planner("grounded").plan(g, None, (0, 0), no_fly=wall)
    assert validate_plan(g, (0, 0), plan.cells, wall) == []
    assert {c[0] for c in plan.cells} <= {0, 1}
    assert "cut off by the no-fly zone" in plan.explanation


def test_spec_avoid_cells_are_hard(field):
    class Spec:  # duck-typed MissionSpec
        def avoid_cells(self):
            return frozenset({(1, 0), (0, 2)})

    plan = make_planner("grounded").plan(field, None, (0, 0), spec=Spec())
    assert validate_plan(field, (0, 0), plan.cells, {(1, 0), (0, 2)}) == []


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_invalid_inputs_raise_clear_errors(name):
    p = build(name)
    walled = GridMap.from_text("..#.\n..#.")
    with pytest.raises(GridError, match=r"2 free cell\(s\) unreachable from start \(0, 0\): \(3, 0\), \(3, 1\)"):
        p.plan(walled, None, (0, 0))
    with pytest.raises(GridError, match="on an obstacle"):
        p.plan(walled, None, (2, 0))
    with pytest.raises(GridError, match="outside"):
        p.plan(walled, None, (4, 0))
    with pytest.raises(GridError, match="empty map: the 2 x 2 map has no free cells"):
        p.plan(GridMap.from_text("##\n##"), None, (0, 0))


def test_all_obstacle_map_is_an_empty_map_error():
    from skypilot.planners.closure import closure_for as cf

    with pytest.raises(GridError, match="no free cells"):
        cf(GridMap.from_text("##\n##"))


def test_unreachable_cells_can_be_allowed_explicitly():
    walled = GridMap.from_text("..#.\n..#.")
    plan = make_planner("grounded", allow_unreachable=True).plan(walled, None, (0, 0))
    assert set(plan.cells) | {(0, 0)} == {(0, 0), (1, 0), (0, 1), (1, 1)}


def test_horizon_cuts_the_plan_but_predictions_cover_the_whole_walk(field):
    # a fixed effort: two time-budgeted searches may find different (equally short) walks at load (CI did)
    full = make_planner("grounded", search_nodes=EFFORT).plan(field, None, (0, 0))
    short = make_planner("grounded", search_nodes=EFFORT).plan(field, None, (0, 0), horizon=5)
    assert len(short.cells) == 5 and short.cells == full.cells[:5]
    assert short.predicted_coverage_rate == pytest.approx(1.0)
    with pytest.raises(RefusedInputError, match="horizon"):
        make_planner("grounded").plan(field, None, (0, 0), horizon=0)


def test_partial_coverage_plans_only_what_is_left(field):
    cov = CoverageState.empty(field)
    for x in range(10):
        cov.visit((x, 0))
    plan = make_planner("grounded", search_nodes=EFFORT).plan(field, cov, (9, 0))
    m = evaluate_trajectory(field, [(9, 0), *plan.cells], coverage=cov)
    assert m.coverage_rate == 1.0
    assert sum(1 for c in plan.cells if c[1] == 0) <= 2  # the flown row is not re-flown


def test_nothing_left_gives_an_empty_plan():
    g = GridMap.from_text("..")
    cov = CoverageState.from_trajectory(g, [(0, 0), (1, 0)])
    for name in PLANNER_NAMES:
        plan = build(name).plan(g, cov, (1, 0))
        assert plan.cells == []


def test_receding_horizon_covers_everything_with_warm_replans(field):
    latencies = []
    traj = run_receding_horizon(make_planner("grounded", search_nodes=EFFORT), field, (0, 0), horizon=1, on_plan=lambda p: latencies.append(p.latency_s))
    m = evaluate_trajectory(field, traj)
    assert traj[0] == (0, 0) and m.coverage_rate == 1.0 and m.success
    assert m.path_length <= 92  # replanning keeps the walk near-minimal (optimum 87)
    assert len(latencies) == len(traj)  # one plan per flown cell, plus the final empty plan


def test_receding_horizon_max_steps():
    g = generate_map("scattered", "sparse", seed=4)
    start = g.free_cells()[0]
    traj = run_receding_horizon(make_planner("greedy"), g, start, max_steps=7)
    assert len(traj) == 8


def test_high_c2_stops_before_costly_back_tracking():
    # comb: three teeth; covering them all costs revisits
    comb = GridMap.from_text(
        """
.#.#.
.#.#.
.....
"""
    )
    full = make_planner("grounded", c2=0.0).plan(comb, None, (0, 2))
    stingy = make_planner("grounded", c2=100.0).plan(comb, None, (0, 2))
    mf = evaluate_trajectory(comb, [(0, 2), *full.cells])
    ms = evaluate_trajectory(comb, [(0, 2), *stingy.cells])
    assert mf.coverage_rate == 1.0 and mf.duplicate_rate > 0
    assert ms.duplicate_rate == 0.0 and ms.coverage_rate < 1.0
    assert "unvisited" in stingy.explanation
    assert stingy.score >= ms.coverage_rate - 100 * ms.duplicate_rate - 1e-9


def test_grounded_is_near_the_reference_on_generated_maps():
    excess = []
    for seed in range(3):
        g = generate_map("blocks", "sparse", seed=seed)
        start = g.free_cells()[seed * 7]
        ref = make_planner("reference", time_limit_s=30).plan(g, None, start)
        gr = make_planner("grounded", search_nodes=EFFORT).plan(g, None, start)  # fixed effort: the same at any load
        assert len(gr.cells) >= ref.extras["lower_bound"]
        excess.append(len(gr.cells) / len(ref.cells) - 1)
    assert sum(excess) / len(excess) < 0.05


def _brute_force_max_cover(g: GridMap, start, hubs: int) -> int:
    """Most cells a walk from ``start`` visits with at most ``hubs`` distinct revisited cells
    (DFS over walks; tiny maps only)."""
    best = 0

    def go(cur, visits, revisited):
        nonlocal best
        best = max(best, len(visits))
        for c in g.neighbours(cur):
            k = visits.get(c, 0)
            r = revisited + (1 if k == 1 else 0)
            if r > hubs or k >= 3:
                continue
            visits[c] = k + 1
            go(c, visits, r)
            if k == 0:
                del visits[c]
            else:
                visits[c] = k

    go(start, {start: 1}, 0)
    return best


def test_hub_bound_matches_brute_force_on_a_comb():
    from skypilot.planners.hub_bound import max_cover_with_hubs

    comb = GridMap.from_text(
        """
.#.#.
.#.#.
.....
"""
    )
    cl = closure_for(comb)
    for start in ((0, 2), (2, 0), (4, 1)):
        for k in (0, 1, 2):
            r = max_cover_with_hubs(cl, cl.index[start], k, time_limit_s=20)
            assert r.optimal and r.bound == _brute_force_max_cover(comb, start, k), (start, k)


def test_reroute_keeps_coverage_and_never_adds_revisited_cells():
    import numpy as np

    from skypilot.planners.problem import build_problem, reroute_transits

    for seed in range(4):
        g = generate_map("scattered", "dense", seed=seed)
        start = g.free_cells()[0]
        plan = make_planner("grounded", reroute_weight=None).plan(g, None, start)
        prob = build_problem(g, None, start)
        cl = prob.closure
        base = np.zeros(cl.size, dtype=np.int64)
        base[prob.s] = 1
        ids = reroute_transits(cl, prob.s, [cl.index[c] for c in plan.cells], base, weight=0.5)
        cells = [cl.cells[i] for i in ids]
        assert not validate_plan(g, start, cells)
        before = evaluate_trajectory(g, [start, *plan.cells])
        after = evaluate_trajectory(g, [start, *cells])
        assert after.coverage_rate == 1.0 and len(cells) <= len(plan.cells)
        assert after.revisited_count <= before.revisited_count


def test_one_hub_paths_beat_revisit_free_ones_where_a_hub_pays():
    # a plus: from the end of one arm, a walk without revisits covers two arms; one hub (the
    # centre, flown twice) opens the other two
    plus = GridMap.from_text(
        """
#.#
...
#.#
"""
    )
    plan = make_planner("grounded", c2=0.5).plan(plus, None, (1, 0))
    m = evaluate_trajectory(plus, [(1, 0), *plan.cells])
    assert not validate_plan(plus, (1, 0), plan.cells)
    assert m.revisited_count <= 2 and m.coverage_rate > 3 / 5
