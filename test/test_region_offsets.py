"""Lines beside a line or a cell, and a line placed by its distance (region_offsets): "the row
just south of row 4" (row 3), "the column immediately west of column 12", "the row right below
row 8", "the row immediately north of (3, 7)", "Two columns west of column 9 there's a channel"
(column 7, a distance), beside the band that stays a band ("skip the two columns west of column 9").
Each was refused ("which row?") or read as a band of lines before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.mission import DirectiveKind as K

W = H = 20


def _kinds(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H)


def _rows(a: int, b: int) -> frozenset:
    return R.rows(a, b, W, H).cells


def _cols(a: int, b: int) -> frozenset:
    return R.columns(a, b, W, H).cells


@pytest.mark.parametrize("text,kind,cells", [
    ("Two columns west of column 9 there's a slurry channel along the whole column; keep off it.", K.AVOID, _cols(7, 7)),
    ("Three columns east of column 15 is the fence line, treat that column as a no-fly.", K.AVOID, _cols(18, 18)),
    ("Four rows south of (12, 19), along the whole row, there is a platform. Avoid that row.", K.AVOID, _rows(15, 15)),
    ("Two rows north of row 12 runs a power line; stay out of that row.", K.AVOID, _rows(14, 14)),
    ("One column west of column 3 is a ditch, avoid it", K.AVOID, _cols(2, 2)),
    ("Five columns east of column 2, there is a hedge along the whole column. Don't fly over it.", K.AVOID, _cols(7, 7)),
    ("The row just south of row 4 has a marquee, avoid it.", K.AVOID, _rows(3, 3)),
    ("Focus on the column immediately west of column 12.", K.FOCUS, _cols(11, 11)),
    ("Skip the row directly above row 10.", K.SKIP, _rows(11, 11)),
    ("the column just east of x = 5 needs a quick pass", K.RAPID, _cols(6, 6)),
    ("avoid the row immediately north of (3, 7)", K.AVOID, _rows(8, 8)),
    ("The column just to the west of column 6 is muddy, go over it quickly", K.RAPID, _cols(5, 5)),
    ("Search the row right below row 8 twice", K.FOCUS, _rows(7, 7)),
])
def test_a_line_beside_a_line_or_at_a_distance_from_one_is_that_one_line(text: str, kind: K, cells: frozenset) -> None:
    assert _kinds(text) == {kind: cells}


@pytest.mark.parametrize("text,kind,cells", [
    ("skip the two columns west of column 9", K.SKIP, _cols(7, 8)),
    ("avoid the 2 rows below row 5", K.AVOID, _rows(3, 4)),
    ("avoid two columns west of column 9", K.AVOID, _cols(7, 8)),  # the object of a verb: the band
    ("Two columns west of column 9 are muddy, skip them", K.SKIP, _cols(7, 8)),
])
def test_a_count_of_lines_that_is_no_distance_stays_the_band(text: str, kind: K, cells: frozenset) -> None:
    assert _kinds(text) == {kind: cells}
