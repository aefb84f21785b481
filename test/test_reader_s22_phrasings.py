"""Three phrasing classes of session 22 (R1), each general, each written fresh (none of the validation
split's texts, heldout23 / heldout24, is here; their misses were read for their class only):

* a line counted from an edge with the way it is counted between ("the fifth row up from the bottom", "the
  second column in from the east edge", "the 3rd row down from the north edge"): refused before ("which
  row?"); read as "the fifth row from the bottom" always was (regions._read_lead). "up from the top" says two
  edges and stays refused;
* "and" texted as "n" / "nd" / "an" between two places ("skip row 2 n row 5", "col 3 n 4", "(2,2) n (3,3)"):
  the second place was refused as one with no action, or dropped ("skip rows 1 n 2" skipped row 1 alone)
  (lexicon_texting.fold_texted_and); a compass letter of a coordinate ("e 5 n 3") is left alone;
* a skip word said of the thing searched for ("search row 3 for dropped tools" was "skip row 3"; "check
  column 2 carefully for a dropped wallet" a contradiction) is a word of the thing (phrase_sought); said of a
  place ("row 3 can be dropped", "drop row 3") it is a skip as before;
* an edge band said as how far to keep from the edge, in lines ("keep 2 columns off the east edge", "keep three
  rows back from the southern boundary"): refused before ("which column?"); the band of that many lines along
  that edge (phrase_edge_bands), as "keep off the east 2 columns" always read. Lines that do not run along the
  edge named ("2 columns off the north edge") stay refused;
* a manner said as a sentence of its own right after a task of flying ("Search row 7. Carefully.", "Row 7.
  Slow. Careful."): read before as a careful search of the WHOLE field beside the task; it is the task's
  manner (phrases._manner_of), as it was said in the task's own sentence;
* a place said to hold trees / buildings ("row 3 has tall trees, keep out", "column 2 is lined with old
  buildings, skip it"): the words were read as the field's configured obstacles, the place left with no
  action ("..., skip it" skipped nothing; "..., keep out" was refused); the place is the one meant
  (region_named._said_to_hold)."""

from __future__ import annotations

import pytest
from region_kinds import Field

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")

_F = Field(W, H, _READ)  # the shared test field (region_kinds): cells(text), rows(a, b), cols(a, b)
_cells, _rows, _cols = _F.cells, _F.rows, _F.cols


COUNTED = [
    ("Search the third row up from the bottom carefully.", {K.FOCUS: _rows(2, 2)}),
    ("Search the second column in from the east edge carefully.", {K.FOCUS: _cols(10, 10)}),
    ("Avoid the 3rd row down from the north edge.", {K.AVOID: _rows(9, 9)}),
    ("Avoid the fourth column in from the left.", {K.AVOID: _cols(3, 3)}),
    ("Skip the 2nd col in from the west side.", {K.SKIP: _cols(1, 1)}),
    ("Search the first row in from the south boundary quickly.", {K.RAPID: _rows(0, 0)}),
    ("Keep off the sixth row down from the top, the zip line runs there.", {K.AVOID: _rows(6, 6)}),
]


@pytest.mark.parametrize("text,cells", COUNTED, ids=[c[0][:40] for c in COUNTED])
def test_a_line_counted_up_down_or_in_from_an_edge(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "Avoid the third row up from the top.",  # up from the top: two edges said, which is meant?
    "Avoid the second row down from the bottom.",
    "Avoid the third column up from the west.",  # a column is not counted up
    "Avoid the fifteenth row in from the south.",  # no such row on a side of 12
])
def test_a_line_counted_against_its_edge_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


TEXTED = [
    ("skip row 2 n row 5", {K.SKIP: _rows(2, 2) | _rows(5, 5)}),
    ("search col 3 n 4 carefully", {K.FOCUS: _cols(3, 4)}),
    ("avoid (2,2) n (3,3)", {K.AVOID: frozenset({(2, 2), (3, 3)})}),
    ("pls skip rows 1 n 2", {K.SKIP: _rows(1, 2)}),
    ("avoid rows 1 nd 2", {K.AVOID: _rows(1, 2)}),
    ("keep off cols 7 an 8 thx", {K.AVOID: _cols(7, 8)}),
    ("u can skip row 0 n row 1, rest normal", {K.SKIP: _rows(0, 1)}),
]


@pytest.mark.parametrize("text,cells", TEXTED, ids=[t[0][:40] for t in TEXTED])
def test_and_texted_as_n_between_two_places(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_a_texted_n_that_is_no_and_is_left_alone() -> None:
    # attack on the fold: a compass letter of a coordinate, or an "n" that joins two tasks, reads as before
    assert _cells("avoid e 5 n 3") == {K.AVOID: frozenset({(5, 3)})}
    assert _cells("avoid the centre n skip col 0") == {K.AVOID: R.center(W, H).cells, K.SKIP: _cols(0, 0)}
    with pytest.raises(InstructionError):
        _READ("avoid the cell at 5 n 3 e", W, H)  # "5 north 3 east"? never folded to "5 and 3"


SOUGHT = [
    ("Search row 3 for dropped tools.", {}),
    ("Check column 2 carefully for a dropped wallet.", {K.FOCUS: _cols(2, 2)}),
    ("Sweep quadrant 1, looking for dropped cargo.", {}),
    ("Search row 3 for debris dropped from the plane.", {}),
    ("Comb column 5 thoroughly for any removed markers.", {K.FOCUS: _cols(5, 5)}),
    ("Avoid rows 0-2. Focus on column 10, where the ring was dropped.", {K.AVOID: _rows(0, 2), K.FOCUS: _cols(10, 10) - _rows(0, 2)}),
    ("Search column 4, the keys were dropped there.", {}),
]


@pytest.mark.parametrize("text,cells", SOUGHT, ids=[s[0][:40] for s in SOUGHT])
def test_a_skip_word_said_of_the_thing_sought_is_no_skip(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_a_skip_word_said_of_a_place_is_still_a_skip() -> None:
    assert _cells("Row 3 can be dropped.") == {K.SKIP: _rows(3, 3)}
    assert _cells("Drop row 3.") == {K.SKIP: _rows(3, 3)}
    assert _cells("Rows 1 to 3 removed from the plan.") == {K.SKIP: _rows(1, 3)}
    assert _cells("Avoid row 3, the removed fence posts are there.") == {K.AVOID: _rows(3, 3)}


BANDS = [
    ("Keep 2 columns off the east edge.", {K.AVOID: _cols(10, 11)}),
    ("Keep three rows back from the southern boundary, the motorway is there.", {K.AVOID: _rows(0, 2)}),
    ("Stay 2 rows away from the north edge.", {K.AVOID: _rows(10, 11)}),
    ("Stay 2 columns clear of the east side.", {K.AVOID: _cols(10, 11)}),
    ("Keep the drone at least 2 columns in from the west edge.", {K.AVOID: _cols(0, 1)}),
    ("Keep 1 row off the top border and search row 4 carefully.", {K.AVOID: _rows(11, 11), K.FOCUS: _rows(4, 4)}),
]


@pytest.mark.parametrize("text,cells", BANDS, ids=[b[0][:40] for b in BANDS])
def test_an_edge_band_said_as_lines_to_keep_from_the_edge(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "Keep 2 columns off the north edge.",  # columns do not run along the north edge: which lines?
    "Keep 2 rows off the east edge, that's the road.",
])
def test_lines_that_do_not_run_along_the_edge_are_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


MANNERS = [
    ("Search row 7. Carefully.", {K.FOCUS: _rows(7, 7)}),
    ("Row 7. Slow. Careful.", {K.FOCUS: _rows(7, 7)}),
    ("Sweep column 3. Thoroughly please.", {K.FOCUS: _cols(3, 3)}),
    ("Avoid row 2. Search row 7. Slowly and carefully.", {K.AVOID: _rows(2, 2), K.FOCUS: _rows(7, 7)}),
    ("Check columns 4 to 6. Quickly.", {K.RAPID: _cols(4, 6)}),
]


@pytest.mark.parametrize("text,cells", MANNERS, ids=[m[0][:40] for m in MANNERS])
def test_a_manner_in_a_sentence_of_its_own_is_the_task_befores(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_a_manner_after_a_skip_or_with_words_of_its_own_reads_as_before() -> None:
    # attack on the reach: a skip flies nothing, so its "manner" is no manner of it (the field's, as before)
    assert _cells("Skip row 3. Carefully.")[K.SKIP] == _rows(3, 3)
    assert _cells("Search row 7. Then the rest, carefully.") == {K.FOCUS: R.whole(W, H).cells - _rows(7, 7)}


HOLDS = [
    ("Row 3 has dead trees, keep out.", {K.AVOID: _rows(3, 3)}),
    ("Row 3 has tall trees, skip it.", {K.SKIP: _rows(3, 3)}),
    ("Column 2 is lined with old buildings, keep clear.", {K.AVOID: _cols(2, 2)}),
    ("The south-east quadrant has dead trees that could come down, stay well out.", {K.AVOID: R.quadrant(4, W, H).cells}),
    ("The north half has old buildings, skip it.", {K.SKIP: R.half("north", W, H).cells}),
]


@pytest.mark.parametrize("text,cells", HOLDS, ids=[h[0][:40] for h in HOLDS])
def test_a_place_said_to_hold_trees_is_the_place_meant(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_a_place_holding_trees_with_no_action_is_still_refused() -> None:
    with pytest.raises(InstructionError):
        _READ("Row 3 has tall trees.", W, H)
    with pytest.raises(InstructionError):
        _READ("Search row 2, the east half has trees.", W, H)
