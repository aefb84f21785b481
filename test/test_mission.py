"""MissionSpec: precedence, contradictions, ordering, JSON and hard limits."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skypilot import regions as R
from skypilot.mission import (
    ORIGIN_HARD_LIMIT,
    Directive,
    MissionSpec,
    MissionSpecError,
)
from skypilot.mission import DirectiveKind as K
from skypilot.mission_limits import merge_with_hard_limits

W = H = 10
Q = {n: R.quadrant(n, W, H) for n in range(1, 5)}
ALL = R.whole(W, H)


def spec(*ds: Directive, **kw) -> MissionSpec:
    return MissionSpec(W, H, tuple(ds), **kw)


def test_precedence_avoid_then_specific_then_focus() -> None:
    s = spec(
        Directive(K.COVER, ALL),
        Directive(K.RAPID, Q[2]),
        Directive(K.FOCUS, R.cell((1, 8), W, H), focus_factor=3),
        Directive(K.AVOID, R.cell((0, 9), W, H)),
    ).validate()
    kinds = s.effective_kinds()
    assert kinds[(0, 9)] is K.AVOID
    assert kinds[(1, 8)] is K.FOCUS and s.focus_factor_at((1, 8)) == 3
    assert kinds[(2, 8)] is K.RAPID
    assert kinds[(9, 0)] is K.COVER and s.focus_factor_at((9, 0)) == 1
    assert s.avoid_cells() == {(0, 9)}
    rapid = s.of_kind(K.RAPID)[0]
    assert s.effective_cells(rapid) == Q[2].cells - {(0, 9), (1, 8)}
    assert (0, 9) not in s.required_cells() and (1, 8) in s.required_cells()
    assert (2, 8) not in s.required_cells()  # transit need not be covered


def test_default_kind_decides_unnamed_cells() -> None:
    only = spec(Directive(K.COVER, Q[2]), default_kind=K.SKIP).validate()
    assert only.required_cells() == Q[2].cells
    full = spec(Directive(K.FOCUS, Q[2], focus_factor=2)).validate()
    assert full.required_cells() == ALL.cells


@pytest.mark.parametrize("a,b", [
    (Directive(K.AVOID, Q[1]), Directive(K.FOCUS, Q[1], focus_factor=2)),
    (Directive(K.AVOID, R.half("north", W, H)), Directive(K.COVER, Q[1])),
    (Directive(K.FOCUS, Q[1], focus_factor=2), Directive(K.RAPID, Q[1])),
    (Directive(K.COVER, Q[1]), Directive(K.SKIP, Q[1])),
    (Directive(K.FOCUS, R.half("north", W, H), focus_factor=2), Directive(K.RAPID, R.half("east", W, H))),
])
def test_contradictions(a: Directive, b: Directive) -> None:
    with pytest.raises(MissionSpecError, match="contradiction"):
        spec(a, b).validate()


def test_holes_and_refinements_are_not_contradictions() -> None:
    spec(Directive(K.COVER, Q[1]), Directive(K.AVOID, R.cell((6, 6), W, H))).validate()
    spec(Directive(K.COVER, R.rows(0, 1, W, H)), Directive(K.AVOID, R.columns(0, 0, W, H))).validate()
    spec(Directive(K.COVER, ALL), Directive(K.RAPID, Q[2]), Directive(K.SKIP, Q[4])).validate()
    spec(Directive(K.FOCUS, Q[1], focus_factor=2), Directive(K.COVER, Q[1])).validate()
    spec(Directive(K.SKIP, Q[1]), Directive(K.AVOID, Q[1])).validate()


@pytest.mark.parametrize("bad,needle", [
    (spec(Directive(K.FOCUS, Q[1], focus_factor=1)), "focus factor"),
    (spec(Directive(K.COVER, Q[1], focus_factor=2)), "only focus"),
    (spec(Directive(K.COVER, Q[1], order=-1)), "order"),
    (spec(Directive(K.COVER, R.Region("nothing", frozenset()))), "no cells"),
    (spec(Directive(K.COVER, R.Region("off", frozenset({(10, 1)})))), "outside"),
    (spec(Directive(K.AVOID, ALL)), "every cell"),
    (spec(Directive(K.AVOID, Q[3]), start=R.cell((0, 0), W, H)), "start"),
])
def test_validate_lists_problems(bad: MissionSpec, needle: str) -> None:
    with pytest.raises(MissionSpecError, match=needle):
        bad.validate()


def test_validate_with_obstacles() -> None:
    obstacles = np.zeros((H, W), dtype=bool)
    obstacles[9, 0] = True  # obstacles[y, x]
    s = spec(Directive(K.FOCUS, R.cell((0, 9), W, H), focus_factor=2))
    with pytest.raises(MissionSpecError, match="obstacle"):
        s.validate(obstacles)
    s.validate()  # fine without the map


def test_directives_in_order() -> None:
    s = spec(
        Directive(K.AVOID, R.cell((5, 5), W, H)),
        Directive(K.COVER, Q[4]),
        Directive(K.RAPID, Q[2]),
        Directive(K.FOCUS, Q[3], focus_factor=2),
    )
    assert [d.kind for d in s.directives_in_order()] == [K.FOCUS, K.COVER, K.RAPID]
    ordered = spec(
        Directive(K.COVER, Q[4], order=0), Directive(K.FOCUS, Q[3], order=1, focus_factor=2),
        Directive(K.RAPID, Q[2], order=2), Directive(K.COVER, Q[1]),
    )
    assert [d.region for d in ordered.directives_in_order()] == [Q[4], Q[3], Q[2], Q[1]]


_kinds = st.sampled_from([K.COVER, K.AVOID, K.SKIP, K.RAPID])
_cells = st.frozensets(st.tuples(st.integers(0, W - 1), st.integers(0, H - 1)), min_size=1, max_size=12)
_directive = st.builds(
    lambda k, c, o: Directive(k, R.cells_region(c, W, H), o if k is not K.AVOID else None, 1, "t"),
    _kinds, _cells, st.one_of(st.none(), st.integers(0, 3)),
)


@settings(max_examples=80, deadline=None)
@given(st.lists(_directive, max_size=5), st.booleans())
def test_json_round_trip(ds: list[Directive], exclusive: bool) -> None:
    s = spec(*ds, default_kind=K.SKIP if exclusive else K.COVER, text="t", notes=("n",))
    again = MissionSpec.from_json(s.to_json(), validate=False)
    assert again == s
    assert json.loads(s.to_json())["directives"] == [d.to_dict() for d in ds]


@pytest.mark.parametrize("payload", [
    "not json", "[]", '{"width": 10}', '{"width": 10, "height": 10, "directives": [{"kind": "hover"}]}',
    '{"width": 10, "height": 10, "directives": [{"kind": "cover", "region": "r", "cells": [[1]]}]}',
    '{"width": 10, "height": 10, "directives": [{"kind": "cover", "region": "r", "cells": [[99, 1]]}]}',
    '{"width": 10, "height": 10, "directives": [{"kind": "cover", "region": "r", "cells": [[true, 1]]}]}',
    '{"width": 10, "height": 10, "default_kind": "avoid"}',
    '{"width": 10, "height": 10, "directives": [{"kind": "avoid", "region": "q", "cells": [[1, 1]]},'
    ' {"kind": "cover", "region": "q", "cells": [[1, 1]]}]}',
    "[" * 100000,
])
def test_from_json_rejects_malformed(payload: str) -> None:
    with pytest.raises(MissionSpecError):
        MissionSpec.from_json(payload)


@settings(max_examples=80, deadline=None)
@given(st.lists(_directive, max_size=5), _cells, st.one_of(st.none(), _cells))
def test_merge_only_adds_restrictions(ds, no_fly, fence) -> None:
    s = spec(*ds)
    try:
        s.validate()
    except MissionSpecError:
        return
    try:
        out = merge_with_hard_limits(s, no_fly, fence)
    except MissionSpecError:
        return  # refused outright is safe too
    outside = ALL.cells - fence if fence is not None else frozenset()
    assert out.avoid_cells() >= s.avoid_cells() | no_fly | outside
    assert not any(d.cells & (no_fly | outside) for d in out.directives if d.kind is not K.AVOID)
    assert any(d.origin == ORIGIN_HARD_LIMIT for d in out.directives)


def test_merge_keeps_instruction_avoids_and_trims_tasks() -> None:
    s = spec(Directive(K.COVER, Q[1]), Directive(K.AVOID, R.cell((0, 0), W, H))).validate()
    out = merge_with_hard_limits(s, {(5, 5)}, geofence=ALL.cells - {(9, 9)})
    assert out.avoid_cells() == {(0, 0), (5, 5), (9, 9)}
    cover = out.of_kind(K.COVER)[0]
    assert cover.cells == Q[1].cells - {(5, 5), (9, 9)} and "limits" in cover.region.name
    assert merge_with_hard_limits(s) is s


def test_tasks_in_order_gives_the_cells_to_fly() -> None:
    s = spec(
        Directive(K.COVER, ALL),
        Directive(K.FOCUS, Q[3], focus_factor=2),
        Directive(K.AVOID, R.cell((0, 0), W, H)),
        Directive(K.RAPID, R.cell((9, 9), W, H)),
    ).validate()
    free = ALL.cells - {(1, 1)}
    plan = s.tasks_in_order(free)
    assert [d.kind for d, _ in plan] == [K.FOCUS, K.COVER, K.RAPID]
    focus_cells = plan[0][1]
    assert focus_cells == Q[3].cells - {(0, 0), (1, 1)}
    assert plan[1][1] == ALL.cells - Q[3].cells - {(9, 9)}
    assert all(not (cells & s.avoid_cells()) for _, cells in plan)
