"""The reader's safety fixes of session 19 (S1, issue 22), from V1's review: a prohibition is never
read as fewer avoided cells than the operator forbade.

1. A box noun and two bands joined by "and" ("the area rows 5 to 7 and columns 0 to 2") is both bands
   (every cell of both) or a refusal, never the crossing; the crossing stays for ",", "by", "x".
2. A thing the reader cannot locate, listed in an avoid beside a place it can ("Avoid the barn and
   row 3"), refuses the reading (it was dropped: row 3 alone was avoided).
3. "Column 3, and the whole extent of the field east of it, is a no-fly zone": column 3 is avoided too.
Every phrasing but V1's own is fresh. The field is 12 x 12 as in V1's probes.
"""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.mission import DirectiveKind

READ = InstructionReader("rules")
N = 12


def _rows(a: int, b: int) -> set[tuple[int, int]]:
    return {(x, y) for x in range(N) for y in range(a, b + 1)}


def _cols(a: int, b: int) -> set[tuple[int, int]]:
    return {(x, y) for x in range(a, b + 1) for y in range(N)}


def _avoided(text: str) -> set[tuple[int, int]]:
    kinds = READ(text, N, N).effective_kinds()
    return {c for c, k in kinds.items() if k is DirectiveKind.AVOID}


# 1. "and" between the bands: every cell of both (ffe1d4a's reading), or refused
BANDS_WITH_AND = [
    "No flying over the area rows 5 to 7 and columns 0 to 2, both are hazardous.",  # V1's
    "Avoid the area of rows 5-7 and columns 0-2.",  # V1's
    "The block rows 5-7 and columns 0-2 is off limits.",  # V1's
    "Keep out of the zone rows 5 to 7 and columns 0 to 2.",
    "Never fly over the section columns 0-2 and rows 5-7.",
    "The patch rows 5 to 7 and columns 0 to 2 is a no-go.",
    "Stay clear of the region covering rows 5-7 and columns 0-2.",
    "the box covering columns 0-2 and rows 5-7 must be avoided",  # was test_region_boxes' crossing case
]


@pytest.mark.parametrize("text", BANDS_WITH_AND)
def test_box_noun_with_and_avoids_both_bands_or_refuses(text: str) -> None:
    both = _rows(5, 7) | _cols(0, 2)
    try:
        avoided = _avoided(text)
    except InstructionError:
        return  # a refusal is safe
    assert both <= avoided, f"{text!r} flies {len(both - avoided)} of the {len(both)} forbidden cells"


@pytest.mark.parametrize("text", [
    "Avoid the block rows 5-7, columns 0-2.",
    "The rectangle columns 0 to 2, rows 5 to 7 is off limits.",
])
def test_box_noun_with_comma_is_still_the_crossing(text: str) -> None:
    assert _avoided(text) == _rows(5, 7) & _cols(0, 2)


# 2. an unlocated thing beside a located place in an avoid list
UNLOCATED_BESIDE_PLACE = [
    "Avoid the field gate and row 3.",  # V1's
    "Avoid the grid substation and column 2.",  # V1's
    "No-fly: the field pylon and row 9.",  # V1's
    "Avoid the farm next door and row 3.",  # V1's
    "Avoid the barn and row 3.",  # V1's (older)
    "Avoid the pylon, and row 3.",  # V1's (older)
    "Keep away from the slurry lagoon and column 7.",
    "Avoid row 4 and the kennels.",
    "Do not fly over the chicken sheds or row 6.",
    "Stay clear of column 1, the gazebo and row 10.",
]


@pytest.mark.parametrize("text", UNLOCATED_BESIDE_PLACE)
def test_unlocated_thing_in_an_avoid_list_refuses(text: str) -> None:
    with pytest.raises(InstructionError):
        READ(text, N, N)


@pytest.mark.parametrize("text, cells", [
    ("The barn is at (3, 4). Avoid the barn and row 3.", {(3, 4)} | _rows(3, 3)),  # placed: both avoided
    ("Row 2, the full width of the field, is a hedge. Avoid it.", _rows(2, 2)),  # a span, no thing
    ("Avoid row 3 and search the rest.", _rows(3, 3)),
])
def test_located_or_no_thing_still_reads(text: str, cells: set[tuple[int, int]]) -> None:
    assert cells <= _avoided(text)


# 3. the named line and the side of it, after "the whole extent / full width of the field"
LINE_AND_SIDE_EXTENT = [
    ("Column 3, and the whole extent of the field east of it, is a no-fly zone.", _cols(3, 11)),  # V1's
    ("Row 3, and the full width of the field north of it, is a no-fly zone.", _rows(3, 11)),  # V1's
    ("Column 8, and the entire length of the field west of it, is off limits.", _cols(0, 8)),
    ("Row 9, and the whole width of the field south of it, is restricted.", _rows(0, 9)),
    ("Column 5 and the full extent of the site east of it are a no-fly zone.", _cols(5, 11)),
    ("Column 6, and the site east of it, is a no-fly zone.", _cols(6, 11)),
]


@pytest.mark.parametrize("text, cells", LINE_AND_SIDE_EXTENT)
def test_line_and_the_field_beyond_it_both_avoided(text: str, cells: set[tuple[int, int]]) -> None:
    try:
        avoided = _avoided(text)
    except InstructionError:
        return  # a refusal is safe
    assert cells <= avoided, f"{text!r} flies {sorted(cells - avoided)[:4]}"
