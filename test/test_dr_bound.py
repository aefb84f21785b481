"""skypilot bench dr-bound: the upper bound on the best mean CR at a mean-DR budget (issue 16)."""

from __future__ import annotations

import pytest

from skypilot.coverage import evaluate_trajectory
from skypilot.grid import GridMap, generate_map
from skypilot.planners import long_walk as lw
from skypilot.planners.closure import closure_for
from skypilot.planners.hub_bound import max_cover_with_hubs


def _dr_bound():
    from skypilot.bench.studies import dr_bound

    return dr_bound


def test_the_programme_on_a_hand_made_case() -> None:
    db = _dr_bound()
    assert db.suffix_min([5, 9, 8, 10]) == [5, 8, 8, 10]
    assert db.options(10, [5, 8]) == [(0, 0.5, 0.0), (1, 0.8, 1 / 8)]
    # map A: 5 / 8 / 10 of 10 cells with 0 / 1 / 2 revisited cells (DR 0, 1/8, 1/5); map B: 6 whatever k
    maps = [(10, [5, 8, 10]), (10, [6, 6, 6])]
    mix = db.mix_bound(maps, 1 / 16)  # A may spend DR 1/8: the integer choice k = 1 gives mean CR 0.7,
    assert mix.value == pytest.approx((0.8125 + 0.6) / 2)  # the mix of k = 0 and k = 2 (slope 2.5) 0.70625
    assert mix.lam == pytest.approx(2.5)
    assert {(i, k) for i, k, _w in mix.chosen} == {(0, 0), (0, 2), (1, 0)}
    assert db.lagrangian_bound(maps, 1 / 16, mix.lam) == pytest.approx(mix.value)
    assert db.lagrangian_bound(maps, 1 / 16, 1.0) >= mix.value and db.lagrangian_bound(maps, 1 / 16, 9.0) >= mix.value
    assert db.mix_bound(maps, 0.0).value == pytest.approx(0.55) and db.mix_bound(maps, 1.0).value == pytest.approx(0.8)
    # found walks: per r the most cells with AT MOST r revisits (a shorter list is padded by its last)
    assert db.real_choice(maps, 1 / 16) == pytest.approx(0.7)  # one walk per map: k = 1 on A
    assert db.real_mix([(10, [5, 4, 10])], 0.0) == pytest.approx(0.5) and db.real_mix([(10, [5, 4, 10])], 0.05) == pytest.approx(0.625)


def test_map_state_merges_exact_ilp_and_found_walks() -> None:
    db = _dr_bound()
    rec = {"free": 20, "exact": [10, 12, 13], "proved": [True, True, False], "front": [10, 12, 13, 13, 15]}
    solves = {2: {"bound": 15, "best": 0, "optimal": False, "time_limit_s": 10.0},
              4: {"bound": 16, "best": 16, "optimal": True, "time_limit_s": 10.0}}
    st = db.map_state(rec, 18, solves)
    assert st.ub[:5] == [10, 12, 15, 18, 16] and len(st.ub) == 19 and st.ub[18] == 18
    assert db.suffix_min(st.ub)[:5] == [10, 12, 15, 16, 16]
    assert st.found[:5] == [10, 12, 13, 13, 16]
    assert st.final(0, 99.0) and st.final(4, 99.0)  # proved
    assert st.final(2, 10.0) and not st.final(2, 30.0)  # a dual bound at 10 s
    assert not st.final(3, 1.0)  # never solved; its bound 16 (from k = 4) is above the walks found (13)
    assert db.map_state({**rec, "front": [10, 12, 13, 16]}, 18, solves).final(3, 99.0)  # a walk found reaches it: tight


def _walks(g: GridMap, start, max_revisited: int = 3, max_visits: int = 3):
    """(revisited cells, visited cells) of every walk from ``start`` with few revisited cells
    (visits per cell capped; tiny maps only), checked against the metrics on each walk's end."""
    seen: dict[tuple[int, int], list] = {}
    traj = [start]

    def go(cur, visits, revisited):
        seen.setdefault((revisited, len(visits)), list(traj))
        for c in g.neighbours(cur):
            n = visits.get(c, 0)
            r = revisited + (n == 1)
            if n >= max_visits or r > max_revisited:
                continue
            visits[c] = n + 1
            traj.append(c)
            go(c, visits, r)
            traj.pop()
            if n:
                visits[c] = n
            else:
                del visits[c]

    go(start, {start: 1}, 0)
    for (r, v), t in seen.items():
        m = evaluate_trajectory(g, t)
        assert (m.revisited_count, m.visited_count) == (r, v)
    return set(seen)


@pytest.mark.parametrize("start", [(0, 2), (0, 0)])
def test_the_bound_is_above_every_real_walk_and_mix_on_a_small_map(start) -> None:
    db = _dr_bound()
    g = GridMap.from_text(
        """
.#.#.#.
.#.#.#.
.......
"""
    )
    cl = closure_for(g)
    reach = len(cl.component(cl.index[start]))
    walks = _walks(g, start)
    strong = [max_cover_with_hubs(cl, cl.index[start], k, time_limit_s=20, strong_cuts=True) for k in range(4)]  # as dr_bound solves
    plain = [max_cover_with_hubs(cl, cl.index[start], k, time_limit_s=20) for k in range(4)]
    assert all(a.optimal and b.optimal and a.bound == b.bound for a, b in zip(strong, plain))  # the cuts are valid: same optimum
    ub = [r.bound for r in strong] + [reach] * (reach - 3)
    assert ub[3] < reach  # the walks cannot reach every cell with 3 revisits: k = 3's bound matters
    for k in range(4):
        best = max(v for r, v in walks if r <= k)
        assert ub[k] >= best, (k, ub[k], best)
    found = [max(v for r, v in walks if r <= min(k, 3)) for k in range(reach + 1)]
    for limit in (0.0, 0.05, 0.1, 0.2, 0.3):
        bound = db.mix_bound([(g.free_count, ub)], limit).value
        # every single walk whose own DR fits is under the bound; so is the best mix of the walks
        assert all(v / g.free_count <= bound + 1e-9 for r, v in walks if r / v <= limit + 1e-12)
        assert db.real_mix([(g.free_count, found)], limit) <= bound + 1e-9


@pytest.mark.skipif(not lw.available(), reason="native kernels not built (scripts/build_native.sh)")
def test_the_strong_ilp_is_above_the_proved_optimum_on_a_seeded_map() -> None:
    """The exact optimum (C branch and bound, revisit_front) for k = 0, 1, 2 on a 6 x 6 map of the
    benchmark's family is under the ILP bound, and equal to it where the ILP closes."""
    from skypilot.bench.studies import revisit_front as rf

    grid = generate_map("scattered", "dense", 6, 6, seed=3)
    start = grid.free_cells()[0]
    rec = rf.exact_front(grid, start, 2, need=[0, 0, 0], pair_nodes=50_000, effort=5_000)
    assert rec["proved"] == [True, True, True]
    cl = closure_for(grid)
    for k in range(3):
        r = max_cover_with_hubs(cl, cl.index[start], k, time_limit_s=20, strong_cuts=True)
        assert r.bound >= rec["exact"][k] and (not r.optimal or r.bound == rec["exact"][k]), (k, r, rec["exact"])
