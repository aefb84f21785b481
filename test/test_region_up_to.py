"""Plural lines with a far end only ("rows up to (and including) 4", "columns up to column 3",
"rows until 3", "up to but not including 4") and "from A up to B" (region_counted). Before, the
first were refused ("which row?") and "skip rows from 5 up to 8" skipped rows 5 to the top edge
("up" read as an open end, "to 8" dropped), "skip columns from 2 up to 4" columns 2 to 9."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.mission import DirectiveKind as K

W, H = 10, 20


def _kinds(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H)


@pytest.mark.parametrize("text,kind,axis,lo,hi", [
    ("The rows up to and including 3 are done, skip them", K.SKIP, "y", 0, 3),
    ("skip rows up to 4", K.SKIP, "y", 0, 4),
    ("skip rows up to but not including 4", K.SKIP, "y", 0, 3),
    ("avoid columns up to and including 2", K.AVOID, "x", 0, 2),
    ("skip the rows up to row 4 inclusive", K.SKIP, "y", 0, 4),
    ("skip rows as far as 6", K.SKIP, "y", 0, 6),
    ("avoid columns up to column 3", K.AVOID, "x", 0, 3),
    ("skip rows until 3", K.SKIP, "y", 0, 3),
    ("avoid columns through 2", K.AVOID, "x", 0, 2),
    ("skip rows from 5 up to 8", K.SKIP, "y", 5, 8),
    ("skip rows from 5 all the way to 8", K.SKIP, "y", 5, 8),
    ("skip columns from 2 up to 4", K.SKIP, "x", 2, 4),
])
def test_lines_up_to_a_line_run_from_the_field_edge_or_the_start_said(text: str, kind: K, axis: str, lo: int,
                                                                       hi: int) -> None:
    lines = (R.rows if axis == "y" else R.columns)(lo, hi, W, H).cells
    assert _kinds(text) == {kind: lines}


def test_lines_from_a_line_upwards_still_run_to_the_edge() -> None:
    assert _kinds("skip rows from 15 up") == {K.SKIP: R.rows(15, 19, W, H).cells}
