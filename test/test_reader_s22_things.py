"""Two more phrasing classes of session 22 (R1), written fresh (no validation text here): words of a thing
that were read as words of the place or of the drone's task.

* "right" as an intensifier ("the zip line runs right along it", "the mast is right there"): read as the east,
  a shape word unread beside a prohibition, so the text was refused (lexicon_intensifiers). "the right half",
  "top right", "turn right along ...", "right next to (3, 3)" read as before;
* "go for" said of a thing or someone else ("the bees will go for the rotors", "a bull that will go for you",
  "the bees go for anything"): read as a task of flying there, so a contradiction with the avoid beside it, or
  "anything" as the whole field avoided (phrase_others). The operator's "go for row 3 first" is a task as
  before;
* a name glued of letters, digits and letters ("an H2S alarm", "the H2O tank", "the NH3 store"): its digit
  stood alone beside the place, an unread number beside a prohibition, refused (lexicon_identifiers). Cells by
  their letters ("E2N3", "x3y9") and measures ("2m") read as before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H, _READ)


INTENSIFIED = [
    ("Row 4 is to be avoided: the zip line runs right along it.", {K.AVOID: R.rows(4, 4, W, H).cells}),
    ("Avoid column 3, the cable runs right across it.", {K.AVOID: R.columns(3, 3, W, H).cells}),
    ("Keep off row 5, the crane swings right over it.", {K.AVOID: R.rows(5, 5, W, H).cells}),
    ("Avoid (4,4), the mast is right there.", {K.AVOID: frozenset({(4, 4)})}),
    ("Stay right out of row 3.", {K.AVOID: R.rows(3, 3, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", INTENSIFIED, ids=[t[0][:40] for t in INTENSIFIED])
def test_right_as_an_intensifier_is_no_side(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_right_as_a_side_or_a_turn_reads_as_before() -> None:
    assert _cells("Search the right half carefully.") == {K.FOCUS: R.half("east", W, H).cells}
    assert _cells("Avoid everything right of column 5.") == {K.AVOID: R.columns(6, 11, W, H).cells}
    with pytest.raises(InstructionError):
        _READ("Turn right along row 3 and avoid it.", W, H)  # a turn: the unread "right" still refuses
    with pytest.raises(InstructionError):
        _READ("Avoid the hut right next to (3,3).", W, H)  # beside (3, 3) is not (3, 3): refused as before


ATTACKS = [
    ("The hives are in quadrant 2 - the bees will go for the drone. Keep out.", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("The hives are in quadrant 2, the bees go for anything. Keep out.", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("Row 3 has a bull that will go for you. Avoid it.", {K.AVOID: R.rows(3, 3, W, H).cells}),
    ("Avoid quadrant 2, the bees will go for the rotors.", {K.AVOID: R.quadrant(2, W, H).cells}),
    ("Quadrant 2 has the hives in it. Keep well away, bees go for rotors.", {K.AVOID: R.quadrant(2, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", ATTACKS, ids=[a[0][:40] for a in ATTACKS])
def test_go_for_said_of_a_thing_is_no_task(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_the_operators_go_for_is_still_a_task() -> None:
    assert _cells("Go for row 3 first, then row 4.") == {}  # both searched, in order
    assert _cells("Let's go for the north half.") == {}
    with pytest.raises(InstructionError):
        _READ("Bees go for row 3.", W, H)  # no determiner, no modal: whose order? refused as before


NAMES = [
    ("H2S leak at (5, 5), keep clear.", {K.AVOID: frozenset({(5, 5)})}),
    ("An H2O tank at (5,5), avoid it.", {K.AVOID: frozenset({(5, 5)})}),
    ("The NH3 store is in row 4, skip it.", {K.SKIP: R.rows(4, 4, W, H).cells}),
    ("Keep off column 2, the H2S sensor went off there.", {K.AVOID: R.columns(2, 2, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", NAMES, ids=[n[0][:40] for n in NAMES])
def test_a_glued_name_of_letters_and_digits_is_one_word(text: str, cells: dict) -> None:
    assert _cells(text) == cells


def test_cells_by_their_letters_and_measures_read_as_before() -> None:
    # "CO2", "CH4" (no letter after the digit) stay refused beside an avoid: "AB12" may be a cell on a wide grid
    with pytest.raises(InstructionError):
        _READ("Keep off column 2, there's a CH4 vent.", W, H)
    assert _cells("Avoid E2N3.") == {K.AVOID: frozenset({(2, 3)})}
    assert _cells("Avoid x3y9.") == {K.AVOID: frozenset({(3, 9)})}
    with pytest.raises(InstructionError, match="is not read"):
        _READ("Keep 2m away from (5,5).", W, H)
