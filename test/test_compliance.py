"""E(s, I): each term of the formula in skypilot.compliance, on hand-made trajectories."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skypilot import regions as R
from skypilot.compliance import cell_of, compliance, compliance_score, subcell_of, subcell_sweep
from skypilot.errors import RefusedInputError
from skypilot.instruction import parse_instruction
from skypilot.mission import Directive, DirectiveKind as K, MissionSpec

W = H = 4


def spec(*ds: Directive, **kw) -> MissionSpec:
    return MissionSpec(W, H, tuple(ds), **kw).validate()


def snake(cells: frozenset) -> list[tuple[int, int]]:
    rows = sorted({y for _, y in cells})
    out = []
    for i, y in enumerate(rows):
        xs = sorted(x for x, yy in cells if yy == y)
        out += [(x, y) for x in (xs if i % 2 == 0 else xs[::-1])]
    return out


Q1 = R.quadrant(1, W, H)  # x 2..3, y 2..3
Q3 = R.quadrant(3, W, H)


def test_cell_and_subcell_mapping() -> None:
    assert cell_of((3, 4)) == (3, 4) and cell_of((2.6, 4.4)) == (3, 4) and cell_of((2.5, 3.5)) == (3, 4)
    pts = subcell_sweep((3, 4), 2)
    assert {cell_of(p) for p in pts} == {(3, 4)}
    assert len({subcell_of(p, 2) for p in pts}) == 4


def test_cover_is_the_fraction_of_free_cells_visited() -> None:
    s = spec(Directive(K.COVER, Q1))
    assert compliance(s, snake(Q1.cells)).overall == 1.0
    assert compliance(s, [(2, 2), (3, 2)]).overall == pytest.approx(0.5)
    obstacles = np.zeros((H, W), dtype=bool)
    obstacles[3, 2] = obstacles[3, 3] = True  # the top row of Q1 is blocked: only 2 free cells
    assert compliance(s, [(2, 2), (3, 2)], obstacles).overall == 1.0


def test_focus_needs_sub_cell_sweeps() -> None:
    s = spec(Directive(K.FOCUS, Q1, focus_factor=2))
    assert compliance(s, snake(Q1.cells)).overall == pytest.approx(0.25)  # centres only: 1/k^2
    dense = [p for c in snake(Q1.cells) for p in subcell_sweep(c, 2)]
    assert compliance(s, dense).overall == pytest.approx(1.0)
    half = [p for c in snake(Q1.cells)[:2] for p in subcell_sweep(c, 2)]
    assert compliance(s, half).overall == pytest.approx(0.5)


def test_rapid_rewards_short_passes_and_allows_no_entry() -> None:
    s = spec(Directive(K.RAPID, Q1))
    assert compliance(s, [(0, 0), (1, 0)]).overall == 1.0  # never entered
    straight = [(1, 2), (2, 2), (3, 2)]
    assert compliance(s, straight).overall == 1.0
    dawdle = [(1, 2), (2, 2), (2, 3), (3, 3), (3, 2)]  # 4 cells where 2 would do
    assert compliance(s, dawdle).overall == pytest.approx(0.5)


def test_skip_penalises_sweeping_where_not_needed() -> None:
    s = spec(Directive(K.SKIP, Q1))
    assert compliance(s, [(0, 0)]).overall == 1.0
    assert compliance(s, snake(Q1.cells)).overall == 0.0
    assert compliance(s, [(2, 2)]).overall == pytest.approx(0.75)


def test_any_avoid_entry_zeroes_everything_and_says_where() -> None:
    s = spec(Directive(K.COVER, R.whole(W, H)), Directive(K.AVOID, R.cell((1, 1), W, H)))
    full = snake(R.whole(W, H).cells)
    rep = compliance(s, full)
    assert rep.overall == 0.0
    assert "path enters no-fly zone at (1, 1)" in rep.violations
    around = [c for c in full if c != (1, 1)]
    assert compliance(s, around).overall == 1.0


def test_leaving_the_field_is_a_violation() -> None:
    s = spec(Directive(K.COVER, Q3))
    rep = compliance(s, snake(Q3.cells) + [(-1, 0)])
    assert rep.overall == 0.0 and "leaves the field" in rep.violations[0]


def test_order_term_counts_completion_order() -> None:
    s = spec(Directive(K.COVER, Q3, order=0), Directive(K.COVER, Q1, order=1))
    good = snake(Q3.cells) + [(1, 2)] + snake(Q1.cells)
    bad = snake(Q1.cells) + [(1, 2)] + snake(Q3.cells)
    assert compliance(s, good).order == 1.0 and compliance(s, good).overall == 1.0
    rep = compliance(s, bad)
    assert rep.order == 0.0 and rep.overall == pytest.approx(2 / 3)


def test_unordered_focus_must_be_done_before_other_tasks() -> None:
    s = spec(Directive(K.COVER, Q1), Directive(K.FOCUS, Q3, focus_factor=2))
    dense_q3 = [p for c in snake(Q3.cells) for p in subcell_sweep(c, 2)]
    first = compliance(s, dense_q3 + [(1, 2)] + snake(Q1.cells))
    later = compliance(s, snake(Q1.cells) + [(1, 2)] + dense_q3)
    assert first.order == 1.0 and first.overall == 1.0
    assert later.order == 0.0 and later.overall == pytest.approx(2 / 3)


def test_start_end_home() -> None:
    s = spec(Directive(K.COVER, Q3), start=R.cell((0, 0), W, H), end=R.cell((1, 1), W, H))
    rep = compliance(s, [(0, 0), (0, 1), (1, 1)])
    assert rep.start == 1.0 and rep.end == 1.0
    rep = compliance(s, [(1, 0), (1, 1), (0, 1)])
    assert rep.start == 0.0 and rep.end == 0.0
    home = spec(Directive(K.COVER, Q3), return_home=True)
    assert compliance(home, [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]).home == 1.0
    assert compliance(home, [(0, 0), (1, 0)]).home == 0.0


def test_empty_spec_and_empty_trajectory() -> None:
    assert compliance_score(MissionSpec(W, H), []) == 1.0
    assert compliance_score(spec(Directive(K.COVER, Q1)), []) == 0.0
    with pytest.raises(RefusedInputError):
        compliance(spec(Directive(K.COVER, Q1)), [(1, 2, 3)])
    with pytest.raises(RefusedInputError):
        compliance(spec(Directive(K.COVER, Q1)), [(float("nan"), 1)])


def test_per_kind_means_for_the_bench() -> None:
    s = parse_instruction("search quadrant III carefully, pass quadrant I quickly, avoid (3,0)", W, H)
    rep = compliance(s, [p for c in snake(Q3.cells) for p in subcell_sweep(c, 2)] + [(1, 2), (2, 2), (3, 2)])
    assert rep.by_kind() == {"focus": 1.0, "rapid": 1.0, "avoid": 1.0}
    assert rep.overall == 1.0


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(-1, W), st.integers(-1, H)), max_size=40))
def test_score_is_always_in_unit_interval(traj) -> None:
    s = spec(Directive(K.COVER, R.whole(W, H)), Directive(K.FOCUS, Q1, focus_factor=2),
             Directive(K.RAPID, Q3, order=0), Directive(K.SKIP, R.cell((3, 0), W, H)),
             start=R.cell((0, 0), W, H))
    rep = compliance(s, traj)
    assert 0.0 <= rep.overall <= 1.0
    assert all(0.0 <= d.score <= 1.0 for d in rep.directives)


def test_a_transit_never_flown_does_not_break_the_order() -> None:
    s = spec(Directive(K.RAPID, Q1, order=0), Directive(K.COVER, Q3, order=1))
    rep = compliance(s, snake(Q3.cells))
    assert rep.order is None and rep.overall == 1.0


def test_obstacles_from_a_gridmap_and_bad_masks() -> None:
    from skypilot.grid import GridMap

    obstacles = np.zeros((H, W), dtype=bool)
    obstacles[3, 2] = obstacles[3, 3] = True
    s = spec(Directive(K.COVER, Q1))
    assert compliance(s, [(2, 2), (3, 2)], GridMap(obstacles)).overall == 1.0
    with pytest.raises(RefusedInputError, match="does not match"):
        compliance(s, [(2, 2)], np.zeros((H + 1, W), dtype=bool))
