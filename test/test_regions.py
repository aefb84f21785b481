"""Named regions: docs/architecture.md orientation, partitions, and errors for regions off the field."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from skypilot import regions as R

sides = st.integers(min_value=1, max_value=40)


def test_quadrants_follow_design_orientation() -> None:
    # y counts north from the south edge; I top-right, II top-left, III bottom-left, IV bottom-right
    assert (9, 9) in R.quadrant(1, 10, 10) and (5, 5) in R.quadrant(1, 10, 10)
    assert (0, 9) in R.quadrant(2, 10, 10) and (4, 5) in R.quadrant(2, 10, 10)
    assert (0, 0) in R.quadrant(3, 10, 10) and (4, 4) in R.quadrant(3, 10, 10)
    assert (9, 0) in R.quadrant(4, 10, 10) and (5, 4) in R.quadrant(4, 10, 10)
    assert R.quadrant(2, 10, 10).name == "quadrant II (top-left)"
    assert all(len(R.quadrant(n, 10, 10)) == 25 for n in range(1, 5))
    assert R.half("north", 10, 10).cells == R.quadrant(1, 10, 10).cells | R.quadrant(2, 10, 10).cells
    assert R.half("west", 10, 10).cells == R.quadrant(2, 10, 10).cells | R.quadrant(3, 10, 10).cells


@given(w=st.integers(2, 40), h=st.integers(2, 40))
def test_quadrants_partition_the_field(w: int, h: int) -> None:
    qs = [R.quadrant(n, w, h).cells for n in range(1, 5)]
    assert sum(len(q) for q in qs) == w * h
    assert frozenset().union(*qs) == R.whole(w, h).cells
    for side_a, side_b in (("north", "south"), ("east", "west")):
        a, b = R.half(side_a, w, h).cells, R.half(side_b, w, h).cells
        assert not (a & b) and a | b == R.whole(w, h).cells


@given(w=sides, h=sides)
def test_odd_middle_goes_to_bottom_and_left(w: int, h: int) -> None:
    south, west = R.half("south", w, h), R.half("west", w, h)
    assert len(south) == w * ((h + 1) // 2)
    assert len(west) == h * ((w + 1) // 2)
    centre = R.center(w, h)
    assert centre.cells and centre.cells <= R.whole(w, h).cells


def test_empty_quadrant_on_a_one_cell_wide_field_is_an_error() -> None:
    with pytest.raises(R.RegionError, match="empty"):
        R.quadrant(1, 1, 5)
    assert len(R.quadrant(2, 1, 5)) == 2


def test_rows_columns_edges_rectangles_cells() -> None:
    assert R.rows(2, 3, 4, 5).cells == {(x, y) for x in range(4) for y in (2, 3)}
    assert R.columns(3, 1, 4, 5).cells == {(x, y) for x in (1, 2, 3) for y in range(5)}
    assert R.edge_rows("north", 2, 4, 5).cells == R.rows(3, 4, 4, 5).cells
    assert R.edge_rows("east", 1, 4, 5).cells == R.columns(3, 3, 4, 5).cells
    assert R.rectangle((4, 6), (1, 1), 10, 10).cells == {(x, y) for x in range(1, 5) for y in range(1, 7)}
    assert R.cell((3, 4), 10, 10).cells == {(3, 4)}


@pytest.mark.parametrize("make", [
    lambda: R.rows(0, 10, 10, 10),
    lambda: R.columns(-1, 2, 10, 10),
    lambda: R.cell((10, 0), 10, 10),
    lambda: R.rectangle((0, 0), (3, 12), 10, 10),
    lambda: R.quadrant(5, 10, 10),
    lambda: R.half("up", 10, 10),
    lambda: R.whole(0, 10),
    lambda: R.whole(10, R.MAX_SIDE + 1),
    lambda: R.cells_region([(1, 1), (20, 1)], 10, 10),
])
def test_off_field_regions_raise(make) -> None:
    with pytest.raises(R.RegionError):
        make()


@given(st.frozensets(st.tuples(st.integers(0, 9), st.integers(0, 9)), min_size=1, max_size=30))
def test_region_dict_round_trip(cells) -> None:
    reg = R.cells_region(cells, 10, 10, name="some cells")
    assert R.Region.from_dict(reg.to_dict(), 10, 10) == reg


def test_union_names_are_readable() -> None:
    u = R.union([R.cell((1, 1), 5, 5), R.cell((1, 1), 5, 5), R.cell((2, 2), 5, 5)])
    assert u.name == "cell (1, 1) and cell (2, 2)" and len(u) == 2
