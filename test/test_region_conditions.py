"""Cells by conditions on x and y (region_conditions): chained inequalities, intervals with open
and closed ends, the unicode signs, and two conditions on the two axes that hold together. Each
case below was refused or misread by the reader before (e.g. "skip everything with 4 < y" skipped
the whole field, "search y ∈ [8, 11] carefully" searched the one cell (8, 11), "cells where
x >= 9 and y >= 9 are a hazard" avoided the union of the two bands)."""

from __future__ import annotations

import re

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.bench.reading import make_reader
from skypilot.instruction import InstructionError
from skypilot.mission import DirectiveKind as K

W = H = 12
READ = make_reader("rules")  # the default reader, safety guard included


def _kinds(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H, READ)


def _box(x0: int, x1: int, y0: int, y1: int) -> frozenset:
    return R.rectangle((x0, y0), (x1, y1), W, H).cells


@pytest.mark.parametrize("text,kind,box", [
    ("avoid 3 < x < 8", K.AVOID, (4, 7, 0, 11)),
    ("please skip the cells with 2 <= x <= 5", K.SKIP, (2, 5, 0, 11)),
    ("the strip 1 < y < 4 is a no-fly zone", K.AVOID, (0, 11, 2, 3)),
    ("search y ∈ [8, 11] carefully", K.FOCUS, (0, 11, 8, 11)),
    ("skip x in (2, 6)", K.SKIP, (3, 5, 0, 11)),
    ("skip x in [2, 6)", K.SKIP, (2, 5, 0, 11)),
    ("avoid every cell with x < 3 and y < 3", K.AVOID, (0, 2, 0, 2)),
    ("cells where x >= 9 and y >= 9 are a hazard, keep out", K.AVOID, (9, 11, 9, 11)),
    ("skip the region 0 ≤ x ≤ 3, 0 ≤ y ≤ 3", K.SKIP, (0, 3, 0, 3)),
    ("the zone x ≥ 6, y ≤ 2 is off limits", K.AVOID, (6, 11, 0, 2)),
    ("skip everything with 4 < y", K.SKIP, (0, 11, 5, 11)),
    ("Region where x > 7 and y < 4: search it twice", K.FOCUS, (8, 11, 0, 3)),
    ("skip 2 <= x <= 5 and 3 <= y <= 6", K.SKIP, (2, 5, 3, 6)),
    ("the cells with y in [6, 8] and x in [0, 5] get a quick pass", K.RAPID, (0, 5, 6, 8)),
])
def test_conditions_on_x_and_y_read_as_the_cells_that_meet_them(text: str, kind: K, box: tuple) -> None:
    assert _kinds(text) == {kind: _box(*box)}


def test_two_one_sided_conditions_joined_by_a_bare_and_stay_two_places() -> None:
    # no word introduces conditions: read as a list of two places (as before), never narrowed
    assert _kinds("skip x < 3 and y > 8") == {K.SKIP: _box(0, 2, 0, 11) | _box(0, 11, 9, 11)}


@pytest.mark.parametrize("text,said", [
    ("avoid 3 < x > 8", "points both ways"),
    ("avoid x in (2, 3)", "no cell has x in (2, 3)"),
    ("skip the cells with x > 20", "no cell has x > 20"),
])
def test_a_condition_no_cell_meets_or_that_points_both_ways_is_refused(text: str, said: str) -> None:
    with pytest.raises(InstructionError, match=re.escape(said)):
        READ(text, W, H)
