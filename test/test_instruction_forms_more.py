"""More region forms and the take-off place (issue 22): each reading pinned with fresh phrasings.

* "x between 5 and 9 inclusive, y between 12 and 20 inclusive" is the rectangle, as without
  "inclusive" (it was the union of the columns and the rows: 305 cells for 45);
* "Start at column 0, search carefully": the start is a take-off place, the search a task of the
  whole field (it searched column 0 only); "start at row 0 and search it carefully" is row 0.
"""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.mission import DirectiveKind as K


def _cells_of(text: str, w: int, h: int, kind: K) -> frozenset:
    s = parse_instruction(text, w, h)
    return frozenset(c for c, k in s.effective_kinds().items() if k is kind)


@pytest.mark.parametrize("text,kind,box", [
    ("Target area: x between 5 and 9 inclusive, y between 12 and 20 inclusive. Please search it twice.", K.FOCUS,
     ((5, 12), (9, 20))),
    ("search x from 5 to 9 inclusive and y from 12 to 20 inclusive carefully", K.FOCUS, ((5, 12), (9, 20))),
    ("avoid x between 2 and 4 inclusive, y between 0 and 3", K.AVOID, ((2, 0), (4, 3))),
    ("x 3 to 6 included, y 10 to 12 included: no-fly", K.AVOID, ((3, 10), (6, 12))),
    ("skip x 0 to 4 (inclusive), y 20 to 24 (inclusive)", K.SKIP, ((0, 20), (4, 24))),
    ("rapid over x between 10 and 14 both inclusive, y between 1 and 2 both inclusive", K.RAPID, ((10, 1), (14, 2))),
    ("keep out of x 20 to 24 inclusive and y 0 to 5 inclusive", K.AVOID, ((20, 0), (24, 5))),
    ("search the box x 1 to 3 inclusive, y 1 to 3 inclusive, twice", K.FOCUS, ((1, 1), (3, 3))),
])
def test_an_x_range_and_a_y_range_said_inclusive_are_one_rectangle(text: str, kind: K, box: tuple) -> None:
    assert _cells_of(text, 25, 25, kind) == R.rectangle(box[0], box[1], 25, 25).cells


@pytest.mark.parametrize("text", [
    "Start at column 0, search carefully",
    "start at (0, 0) and search carefully",
    "start from the bottom row and search slowly",
    "take off from (0,0), sweep everything slowly",
    "start at (11,11), and search thoroughly",
    "Start at the south-west corner and then search slowly",
])
def test_a_take_off_place_then_a_search_searches_the_whole_field(text: str) -> None:
    s = parse_instruction(text, 12, 12)
    assert s.start is not None
    assert all(k is K.FOCUS for k in s.effective_kinds().values())


def test_a_take_off_place_keeps_the_tasks_said_after_it() -> None:
    s = parse_instruction("start at the top row, search carefully, skip column 5", 12, 12)
    assert s.kind_at((5, 3)) is K.SKIP and s.kind_at((4, 3)) is K.FOCUS and s.kind_at((4, 11)) is K.FOCUS
    assert s.start is not None and s.start.cells == R.rows(11, 11, 12, 12).cells


@pytest.mark.parametrize("text", ["start at row 0 and search it carefully", "start at row 0 and search there carefully",
                                  "start in the bottom row with a careful search"])
def test_a_start_place_that_the_task_names_is_the_task(text: str) -> None:
    assert _cells_of(text, 12, 12, K.FOCUS) == R.rows(0, 0, 12, 12).cells


@pytest.mark.parametrize("text,kind,cells", [
    ("First aid tents are at 2 9, 3 9 and 4 9 (x then y). Give those squares a careful look", K.FOCUS,
     [(2, 9), (3, 9), (4, 9)]),
    ("search 2 9, 3 9 and 4 9 carefully", K.FOCUS, [(2, 9), (3, 9), (4, 9)]),
    ("avoid 1 1 and 1 2", K.AVOID, [(1, 1), (1, 2)]),
    ("avoid cells 1 1 and 1 2", K.AVOID, [(1, 1), (1, 2)]),
    ("skip 6 6 and 7 6", K.SKIP, [(6, 6), (7, 6)]),
    ("the pond is at 6 6 and 7 6 skip them", K.SKIP, [(6, 6), (7, 6)]),
    ("the tents are at 2 9 and 3 9, avoid them", K.AVOID, [(2, 9), (3, 9)]),
    ("ok so the too sheds are at 1 1 and 1 2 dont go near them there full of chemicals", K.AVOID, [(1, 1), (1, 2)]),
    ("search cells 4 4, 5 5, 6 6 slowly", K.FOCUS, [(4, 4), (5, 5), (6, 6)]),
    ("keep off 0 11 & 1 11", K.AVOID, [(0, 11), (1, 11)]),
])
def test_cells_said_as_bare_pairs_in_a_list_are_every_cell(text: str, kind: K, cells: list) -> None:
    assert _cells_of(text, 12, 12, kind) == frozenset(cells)


def test_a_number_of_one_pair_is_never_the_first_of_the_next() -> None:
    # "2 9, 3 9" read "9, 3" as the cell (9, 3): a number right after a number is no bare "x, y" pair
    s = parse_instruction("search 2 9, 3 9 and 4 9 carefully", 12, 12)
    assert s.kind_at((9, 3)) is K.COVER


@pytest.mark.parametrize("text,kind,side,n", [
    ("Electric fence along the western edge, the outermost column. Stay off it.", K.AVOID, "west", 1),
    ("Run a quick pass down the western edge, the one column along the fence.", K.RAPID, "west", 1),
    ("Could you swing by the west edge, the outer four columns, real quick?", K.RAPID, "west", 4),
    ("skip the north edge, the outermost two rows", K.SKIP, "north", 2),
    ("avoid the south edge, the one row along the road", K.AVOID, "south", 1),
    ("search the eastern edge, the last column, carefully", K.FOCUS, "east", 1),
    ("fly fast along the east edge, the outer 3 columns", K.RAPID, "east", 3),
    ("avoid the east edge, two columns deep", K.AVOID, "east", 2),
    ("keep away from the outermost column on the west side", K.AVOID, "west", 1),
])
def test_an_edge_and_an_apposition_of_its_lines_is_that_many_lines(text: str, kind: K, side: str, n: int) -> None:
    assert _cells_of(text, 18, 18, kind) == R.edge_rows(side, n, 18, 18).cells


def test_an_apposition_of_the_other_axis_is_refused() -> None:
    with pytest.raises(InstructionError, match="rows, not column"):
        parse_instruction("avoid the north edge, the outer column", 18, 18)


@pytest.mark.parametrize("text,rest,kind", [
    ("Search everything apart from quadrant 2, quadrant 2 is done", (15, 5), K.COVER),
    ("Search everything except row 3, row 3 was done yesterday", (4, 4), K.COVER),
    ("cover the field except column 0, column 0 has been flown", (5, 5), K.COVER),
    ("skip everything except row 5, row 5 needs a careful look", (4, 4), K.SKIP),
])
def test_a_place_said_again_before_a_verb_is_a_clause_of_its_own(text: str, rest: tuple, kind: K) -> None:
    # it was an apposition ("X, X"): "is done" then skipped the whole field except quadrant II (inverted)
    s = parse_instruction(text, 20, 20)
    assert s.kind_at(rest) is kind
    named = {"quadrant": (2, 15), "row 3": (7, 3), "column 0": (0, 9), "row 5": (9, 5)}
    cell = next(v for k, v in named.items() if k in text)
    assert s.kind_at(cell) is (K.FOCUS if "careful" in text else K.SKIP)


def test_a_place_said_again_in_other_words_is_still_one_place() -> None:
    s = parse_instruction("x 0-9, y 10-19, in other words quadrant II, is to be avoided", 20, 20)
    assert s.avoid_cells() == R.quadrant(2, 20, 20).cells


@pytest.mark.parametrize("text,kind,a,b", [
    ("Hazard box: lower-left (8,8), upper-right (11,11). A crane is working there. Keep out.", K.AVOID, (8, 8), (11, 11)),
    ("search the box with lower-left (2,2) and upper-right (5,6) carefully", K.FOCUS, (2, 2), (5, 6)),
    ("avoid the rectangle SW corner (1, 1) and NE corner (4, 4)", K.AVOID, (1, 1), (4, 4)),
    ("the box: top-left (0,11), bottom-right (3,8) is a no-go", K.AVOID, (0, 8), (3, 11)),
    ("skip the rectangle north-west corner at (2, 9), south-east corner at (6, 5)", K.SKIP, (2, 5), (6, 9)),
    ("rectangle: bottom-left is 4,4 and top-right is 7,7, search it slowly", K.FOCUS, (4, 4), (7, 7)),
    ("search the area with bottom left (1,1) and top right (3,3)", K.COVER, (1, 1), (3, 3)),
    ("avoid lower left (2,2), upper right (5,5)", K.AVOID, (2, 2), (5, 5)),
])
def test_a_rectangle_by_two_named_corners(text: str, kind: K, a: tuple, b: tuple) -> None:
    want = R.rectangle(a, b, 12, 12).cells
    s = parse_instruction(text, 12, 12)
    assert frozenset(c for c in want if s.kind_at(c) is kind) == want
    if kind is K.AVOID:
        assert s.avoid_cells() == want


@pytest.mark.parametrize("text,match", [
    ("avoid the box lower-left (8,8), lower-right (11,8)", "not opposite"),
    ("avoid the box lower-left (8,8), upper-right (5,5)", "cannot be the SW corner"),
    ("avoid the box lower-left (8,8)", "two opposite corners"),
])
def test_named_corners_that_make_no_rectangle_are_refused(text: str, match: str) -> None:
    with pytest.raises(InstructionError, match=match):
        parse_instruction(text, 12, 12)


def test_the_fields_own_corner_cells_named_are_no_rectangle() -> None:
    s = parse_instruction("avoid the SW corner (0,0) and the NE corner (11,11)", 12, 12)
    assert {(0, 0), (11, 11)} <= s.avoid_cells() and len(s.avoid_cells()) < 144


@pytest.mark.parametrize("text,named,kind,rest", [
    ("Only the rows 4 to 6, nothing more, the other rows are already done.", R.rows(4, 6, 14, 10), K.COVER, K.SKIP),
    ("Please you make careful search in column 4 and column 5, the other columns not necessary.",
     R.columns(4, 5, 14, 10), K.FOCUS, K.SKIP),
    ("search rows 2 and 3 carefully, the other rows normally", R.rows(2, 3, 14, 10), K.FOCUS, K.COVER),
    ("skip rows 0 to 2, all the other rows need a careful search", R.rows(0, 2, 14, 10), K.SKIP, K.FOCUS),
    ("Search column 7 slowly and the other columns quickly", R.columns(7, 7, 14, 10), K.FOCUS, K.RAPID),
    ("fly fast over rows 8 and 9; the remaining rows get a normal sweep", R.rows(8, 9, 14, 10), K.RAPID, K.COVER),
])
def test_the_other_lines_after_lines_said_are_the_rest(text: str, named: R.Region, kind: K, rest: K) -> None:
    kinds = parse_instruction(text, 14, 10).effective_kinds()
    assert all(kinds[c] is kind for c in named.cells)
    assert all(k is rest for c, k in kinds.items() if c not in named.cells)


def test_the_other_lines_with_no_lines_said_are_refused() -> None:
    with pytest.raises(InstructionError, match="which are the other rows"):
        parse_instruction("search (3,3) carefully, the other rows normally", 14, 10)


@pytest.mark.parametrize("text,kind,cells", [
    ("the NE corner (11,11) is a no-go", K.AVOID, [(11, 11)]),
    ("search the north-east corner, (11, 11), carefully", K.FOCUS, [(11, 11)]),
    ("avoid the SW corner (0,0) and the NE corner (11,11)", K.AVOID, [(0, 0), (11, 11)]),
    ("the south-west corner at 0,0 has a mast, keep off", K.AVOID, [(0, 0)]),
])
def test_a_corner_said_with_its_cell_is_the_cell(text: str, kind: K, cells: list) -> None:
    # it was the corner's quadrant and the cell (36 cells for 1)
    assert _cells_of(text, 12, 12, kind) == frozenset(cells)


def test_a_cell_outside_the_corner_named_keeps_both_places() -> None:
    s = parse_instruction("avoid the NE corner (2,2)", 12, 12)
    assert R.quadrant(1, 12, 12).cells | {(2, 2)} <= s.avoid_cells()


@pytest.mark.parametrize("text,kind,cells", [
    ("Warning, chlorine leak at the pool: cells 9,9 9,10 10,9 10,10 are a no-go", K.AVOID,
     [(9, 9), (9, 10), (10, 9), (10, 10)]),
    ("avoid cells 1,1 2,2 3,3", K.AVOID, [(1, 1), (2, 2), (3, 3)]),
    ("Focus cells 3,9 4,9 5,9", K.FOCUS, [(3, 9), (4, 9), (5, 9)]),
])
def test_comma_pairs_said_one_after_another_are_still_every_cell(text: str, kind: K, cells: list) -> None:
    # 9961216 stopped "9,10" after "9,9" from being read (a number right after a number): refused / lost cells
    assert _cells_of(text, 12, 12, kind) == frozenset(cells)


@pytest.mark.parametrize("text", ["bar the drone from north-east of (10,10)", "north-east of (10,10) is out of bounds",
                                  "avoid north-east of (10,10)"])
def test_a_direction_of_a_cell_is_never_read_as_the_cell_in_a_corner(text: str) -> None:
    # cc4b16f read "north-east of (10,10)" as the corner's cell (10, 10): 24 forbidden cells flown (safety)
    want = R.rectangle((11, 11), (15, 15), 16, 16).cells
    assert want <= parse_instruction(text, 16, 16).avoid_cells()
