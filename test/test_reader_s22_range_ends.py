"""A range's end lost (session 22, R1): safety errors found attacking the session's own "up to and including"
fix, each a range of lines to avoid read as its first line alone, the lines between flown (all at a598971):

* "Avoid rows 1 to incl. 4." / "... up to and incl. 4." avoided row 1 ("incl" spelt "inch", its dot a sentence
  end); "Avoid rows 1 to approx. 4." / "to no. 4" / "to ca. 4" row 1; "Avoid col. 3 to col. 5." columns 3 and 5:
  an abbreviation's dot before a number is no sentence end (lexicon_abbreviations; spelling keeps "incl");
* "Avoid rows 1 to the 4th." row 1, "Avoid rows 1 to row no 4." rows 1 and 4, "Avoid rows 1 to... 4." row 1:
  a plural line noun with one number, then "to", is refused (reading_no_shape.check_range_ends);
* "Skip columns from 0 up to and including 3." skipped columns 0 to 11, "Search columns 2 up to and including
  5." column 2 alone: "[up] to and including" is "to" before a range's end (region_range_words).

Written fresh; none of the validation split's texts is here."""

from __future__ import annotations

import pytest
from region_kinds import Field

from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")

_F = Field(W, H, _READ)  # the shared test field (region_kinds): cells(text), rows(a, b), cols(a, b)
_cells, _rows, _cols = _F.cells, _F.rows, _F.cols


READ = [
    ("Avoid rows 1 to incl. 4.", {K.AVOID: _rows(1, 4)}),
    ("Avoid rows 1 up to and incl. 4.", {K.AVOID: _rows(1, 4)}),
    ("Avoid col. 3 to col. 5.", {K.AVOID: _cols(3, 5)}),
    ("Skip columns from 0 up to and including 3.", {K.SKIP: _cols(0, 3)}),
    ("Search columns 2 up to and including 5 carefully.", {K.FOCUS: _cols(2, 5)}),
    ("Avoid rows 1 up to and including row 4.", {K.AVOID: _rows(1, 4)}),
    ("Search col. 3 carefully.", {K.FOCUS: _cols(3, 3)}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_range_end_said_with_including_or_an_abbreviation_is_read(text: str, cells: dict) -> None:
    assert _cells(text) == cells


REFUSED = [
    "Avoid rows 1 to approx. 4.",
    "Avoid rows 1 to no. 4.",
    "Avoid rows 1 to ca. 4.",
    "Avoid rows 1 to the 4th.",
    "Avoid rows 1 to row no 4.",
    "Avoid rows 1 to... 4.",
    "Keep off columns 2 until the fence.",
]


@pytest.mark.parametrize("text", REFUSED, ids=[t[:40] for t in REFUSED])
def test_a_range_whose_end_is_not_read_is_refused_never_its_first_line(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)


def test_ranges_and_answers_read_as_before() -> None:
    assert _cells("Avoid rows 1 to 4 and columns 2 to 3.") == {K.AVOID: _rows(1, 4) | _cols(2, 3)}
    assert _cells("Rows 3 to the north edge are off limits.") == {K.AVOID: _rows(3, 11)}
    assert _cells("Skip rows 8 and 9.") == {K.SKIP: _rows(8, 9)}
    assert _cells("Rows up to and including 4: skip them.") == {K.SKIP: _rows(0, 4)}  # from the edge, as before
    assert _cells("Avoid row 3? No. 4 is fine.") == {K.AVOID: _rows(3, 3)}  # "No." an answer, not "number"
