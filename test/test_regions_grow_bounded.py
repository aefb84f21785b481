"""regions.grow with a margin far beyond the field: the same cells as the field's size, at once.

V1-K (session 22): "Avoid the pylon at (5, 5). Keep 100000 away." held the rule reader for over
60 s (the margin's square was walked cell by cell); the planner node reads instructions."""

from __future__ import annotations

import time

import pytest

from skypilot import regions as R
from skypilot.instruction import parse_instruction
from skypilot.instruction.errors import ContradictionError


def test_a_huge_margin_gives_the_same_cells_as_one_the_size_of_the_field() -> None:
    cell = R.Region("(5, 5)", frozenset({(5, 5)}))
    t0 = time.process_time()
    assert R.grow(cell, 3000, 10, 10).cells == R.grow(cell, 10, 10, 10).cells
    assert time.process_time() - t0 < 2.0  # the old walk of the 6001 x 6001 square: ~10 s
    assert len(R.grow(cell, 10**9, 10, 10).cells) == 100
    assert R.grow(cell, 2, 10, 10).cells == frozenset((x, y) for x in range(3, 8) for y in range(3, 8))


def test_the_reader_answers_a_huge_keep_away_margin_at_once() -> None:
    t0 = time.process_time()  # CPU time: a bound on work done (over 60 s before), not on load
    with pytest.raises(ContradictionError, match="every cell of the field is avoided"):
        parse_instruction("Avoid the pylon at (5, 5). Keep 3000 away.", width=10, height=10)
    assert time.process_time() - t0 < 5.0
