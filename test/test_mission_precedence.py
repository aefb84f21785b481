"""MissionSpec precedence where two places of different kinds overlap (issue 22).

Avoid always wins; otherwise the smaller region wins, wholly or partly overlapping; two regions
of one size that cross give the crossing to the more thorough task; the same place given two
kinds stays a contradiction. Read end to end too: "skip row 0, search column 6 carefully".
"""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import parse_instruction
from skypilot.mission import Directive, MissionSpec, MissionSpecError
from skypilot.mission import DirectiveKind as K

W, H = 12, 10


def spec(*ds: Directive, w: int = W, h: int = H) -> MissionSpec:
    return MissionSpec(w, h, tuple(ds)).validate()


def test_a_row_and_a_column_of_different_sizes_cross_and_the_smaller_wins() -> None:
    # a column (10 cells) is smaller than a row (12 cells) on a 12 x 10 field
    s = spec(Directive(K.SKIP, R.rows(0, 0, W, H)), Directive(K.FOCUS, R.columns(6, 6, W, H), focus_factor=2))
    kinds = s.effective_kinds()
    assert kinds[(6, 0)] is K.FOCUS
    assert kinds[(5, 0)] is K.SKIP and kinds[(6, 5)] is K.FOCUS


def test_a_partial_overlap_of_different_sizes_goes_to_the_smaller_region() -> None:
    north = R.half("north", W, H)  # 60 cells
    east_strip = R.columns(8, 11, W, H)  # 40 cells, 20 of them in the north half
    s = spec(Directive(K.RAPID, north), Directive(K.FOCUS, east_strip, focus_factor=2))
    kinds = s.effective_kinds()
    assert kinds[(9, 8)] is K.FOCUS and kinds[(2, 8)] is K.RAPID and kinds[(9, 1)] is K.FOCUS


@pytest.mark.parametrize("first,second", [(K.SKIP, K.FOCUS), (K.FOCUS, K.SKIP), (K.RAPID, K.COVER),
                                          (K.COVER, K.RAPID), (K.SKIP, K.RAPID)])
def test_lines_of_one_size_crossing_give_the_crossing_to_the_more_thorough_task(first: K, second: K) -> None:
    n = 12
    ff = {K.FOCUS: 2}
    s = spec(Directive(first, R.rows(0, 0, n, n), focus_factor=ff.get(first, 1)),
             Directive(second, R.columns(6, 6, n, n), focus_factor=ff.get(second, 1)), w=n, h=n)
    rank = [K.SKIP, K.RAPID, K.COVER, K.FOCUS]
    assert s.kind_at((6, 0)) is max(first, second, key=rank.index)
    assert s.kind_at((0, 0)) is first and s.kind_at((6, 11)) is second


@pytest.mark.parametrize("a,b", [
    (Directive(K.SKIP, R.columns(3, 3, W, H)), Directive(K.COVER, R.columns(3, 3, W, H))),
    (Directive(K.SKIP, R.rows(2, 4, W, H)), Directive(K.FOCUS, R.rows(2, 4, W, H), focus_factor=2)),
    (Directive(K.AVOID, R.rows(2, 4, W, H)), Directive(K.COVER, R.cell((3, 3), W, H))),
    (Directive(K.RAPID, R.half("north", W, H)), Directive(K.FOCUS, R.half("east", W, H), focus_factor=2)),
])
def test_the_same_place_given_two_kinds_is_still_a_contradiction(a: Directive, b: Directive) -> None:
    with pytest.raises(MissionSpecError, match="contradiction"):
        spec(a, b)


def test_avoid_still_wins_over_a_crossing_task() -> None:
    s = spec(Directive(K.FOCUS, R.rows(4, 4, W, H), focus_factor=2), Directive(K.AVOID, R.columns(9, 9, W, H)))
    assert s.kind_at((9, 4)) is K.AVOID and s.kind_at((8, 4)) is K.FOCUS


@pytest.mark.parametrize("text,w,h,cell,kind", [
    ("search row 4 carefully and leave column 9 alone", 12, 12, (9, 4), K.FOCUS),
    ("skip row 0 and search column 6 carefully", 12, 10, (6, 0), K.FOCUS),
    ("skip row 0 and search column 6 carefully", 12, 12, (6, 0), K.FOCUS),
    ("pass quickly over row 7 and skip column 2", 10, 10, (2, 7), K.RAPID),
    ("fly fast along column 3 and search row 5 slowly", 10, 10, (3, 5), K.FOCUS),
])
def test_crossing_places_with_two_tasks_read_as_a_person_reads_them(text: str, w: int, h: int, cell: tuple[int, int],
                                                                    kind: K) -> None:
    s = parse_instruction(text, w, h)
    assert s.kind_at(cell) is kind


@pytest.mark.parametrize("a,b,n", [
    (R.rows(2, 8, 20, 20), R.rows(6, 12, 20, 20), 20),  # parallel bands sharing rows 6-8
    (R.half("north", 10, 10), R.half("east", 10, 10), 10),  # halves sharing a quadrant
    (R.rectangle((0, 0), (5, 5), 20, 20), R.rectangle((3, 3), (8, 8), 20, 20), 20),  # boxes sharing a corner block
])
def test_overlaps_that_are_no_crossing_stay_contradictions(a: R.Region, b: R.Region, n: int) -> None:
    with pytest.raises(MissionSpecError, match="contradiction"):
        MissionSpec(n, n, (Directive(K.FOCUS, a, focus_factor=2), Directive(K.RAPID, b))).validate()
