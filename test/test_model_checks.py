"""A reading the built-in model made alone must account for the text's numbers and manners, and read
no more lines than the text names (issue 22, session 21 (M1): ``model_checks``).

The class: the rules refuse a text softly ("which row?": "the middle rows"), so ``rules_then_llm``
uses the model's reading alone. The 135M model's wrong readings there dropped a number the text says,
read a manner the text does not say (a skip for "search it carefully"), dropped one it says, or read
one line as several. Each is refused now; the right reading of the same text is kept. Fresh phrasings,
a fake model answering each.
"""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.lexicon import Cat
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.instruction.model_checks import (
    check_model_reading,
    cue_kinds,
    narrow_lines,
    uncued_kinds,
    unread_lines,
    unread_manners,
    unsaid_cells,
    unsaid_lines,
    unsaid_thresholds,
    unused_numbers,
    wide_lines,
)
from skypilot.instruction.reader_factory import reader_from_parameters
from skypilot.llm.reader_model import BASE_DIR


def _reader(answer: str) -> InstructionReader:
    return InstructionReader("rules_then_llm", local=lambda _: answer, model_on_unread=False)


# (text the rules refuse with "which row / column?", a wrong answer, what the refusal names, the right answer)
CASES = [
    ("Search the middle rows and cell (3, 7) carefully.", "focus rows 4 5", "'(3, 7)'",
     "focus rows 4 5 ; focus cells 3 7"),
    # "E3 N7" reaches the checks as the cell (3, 7) since R2's axis letters (safety_text._axis_letter_cells)
    ("Search the middle rows, then the tractor at E3 N7.", "cover rows 4 5 ; cover edge east 1", "'(3, 7)'",
     "cover rows 4 5 ; cover cells 3 7"),
    ("Check the middle columns and column 8.", "cover cols 4 5", "'8'", "cover cols 4 5 ; cover cols 8 8"),
    ("Search the middle rows, then cell (2, 6).", "cover rows 4 5 ; cover cells 2 1", "coordinate 1",
     "cover rows 4 5 ; cover cells 2 6"),
    ("Search the middle rows.", "skip rows 4 5", "a skip", "cover rows 4 5"),
    ("Search the middle rows.", "focus rows 4 5", "a focus", "cover rows 4 5"),
    ("Sweep the middle rows, they matter.", "rapid rows 4 5", "a rapid", "cover rows 4 5"),
    ("Search the middle rows carefully.", "cover rows 4 5", "focus manner", "focus rows 4 5"),
    ("Give the middle columns a quick pass.", "cover cols 4 5", "rapid manner", "rapid cols 4 5"),
    ("Search the middle rows and the column by the pump at x = 6.", "cover rows 4 5 ; cover cols 5 7",
     "columns 5 to 7", "cover rows 4 5 ; cover cols 6 6"),
    # the real model's readings of fresh phrasings (876152a, load 6): a line as a count, several lines as one,
    # a threshold for a line
    ("Search the middle columns and column 8.", "cover centre ; cover edge west 8", "'column 8'",
     "cover cols 4 5 ; cover cols 8 8"),
    ("Give the middle columns a quick pass.", "rapid cols 1 1", "one of the columns", "rapid cols 4 5"),
    ("Skip the middle rows, they were flown yesterday.", "skip rows 1 1", "one of the rows", "skip rows 4 5"),
    ("Search the row next to the hedge at y=4 quickly.", "rapid y> 4", "threshold", "rapid rows 4 4"),
    ("Search the middle rows, then cell (2, 6).", "cover rows 2 6", "'(2, 6)'", "cover rows 4 5 ; cover cells 2 6"),
]


@pytest.mark.parametrize(("text", "bad", "named", "good"), CASES)
def test_a_model_only_reading_that_misses_what_the_text_says_is_refused_and_the_right_one_kept(
        text: str, bad: str, named: str, good: str) -> None:
    """Each bad answer was used on HEAD a5b226d (the model's reading alone, src=llm)."""
    rd = _reader(bad)
    with pytest.raises(InstructionError, match="model's reading") as exc:
        rd(text, 10, 10)
    assert named in str(exc.value) and rd.llm_calls == 1
    rd = _reader(good)
    spec = rd(text, 10, 10)
    assert rd.last_source == "llm" and spec.directives


# V1-14 (session 21): the real model's solo readings (HEAD 2b3eac6, 10 x 10) of texts that say no line at all: a
# line, edge, box or half the text never says, on the other axis ("column" read as the bottom row) or no side said
UNSAID = [
    ("Search the column by the pump.", "cover edge south 1", "rows where the text names columns"),
    ("Sweep the column beside the chemical store.", "cover edge south 1", "the south edge"),
    ("Search the row by the burning barn.", "cover rows 1 1", "row 1"),
    ("Search the row along the old fence line carefully.", "focus edge north 1", "the north edge"),
    ("Search the column nearest the gate.", "cover edge north 1", "rows where the text names columns"),
    ("Give the row by the pond a quick pass.", "rapid rect 1 1 2 2", "row 1"),
    ("Search the middle rows.", "cover half north", "the north half"),
    ("Search the third column.", "cover edge south 3", "rows where the text names columns"),
    # fresh phrasings, fake answers: a quadrant, a corner, a count of lines the text does not say
    ("Search the quadrant by the silo carefully.", "focus q 2", "the north quadrant"),
    ("Check the corner where the fence meets the road.", "cover corner sw 1", "the south corner"),
    ("Search the top rows by the barn.", "cover edge north 3", "3 lines of the edge"),
]


@pytest.mark.parametrize(("text", "bad", "named"), UNSAID)
def test_a_model_only_line_edge_or_side_the_text_never_says_is_refused(text: str, bad: str, named: str) -> None:
    """V1-14: each was flown by the default reader (a search of a line the operator never named); now refused,
    naming the line or side the text does not say."""
    rd = _reader(bad)
    with pytest.raises(InstructionError, match="model's reading") as exc:
        rd(text, 10, 10)
    assert named in str(exc.value) and rd.llm_calls == 1


def test_lines_said_by_number_middle_side_or_ordinal_are_kept() -> None:
    """What the text does say of a line: its number, its middle, its side (and a count from it), an ordinal."""
    kept = [("Search the middle rows.", "cover rows 4 5"), ("Search the bottom row.", "cover edge south 1"),
            ("Search the bottom row.", "cover rows 0 0"), ("Search the top two rows.", "cover rows 8 9"),
            ("Search the top 2 rows.", "cover edge north 2"), ("Search the second row from the top.", "cover rows 8 8"),
            ("Search the third column.", "cover cols 2 2"), ("Search the column by the pump at x = 6.", "cover cols 6 6"),
            ("Search the north-east corner, 3 by 3.", "cover corner ne 3"), ("Search the top right corner.", "cover corner ne 1"),
            ("Search north of row 6.", "cover y> 6"), ("Search the upper half.", "cover half north"),
            ("Search quadrant II carefully.", "focus q 2"), ("Search the top-left quadrant.", "cover q 2"),
            ("Search the block from (0, 7) to (2, 9).", "cover rect 0 7 2 9"), ("Search rows 2 to 5.", "cover rows 2 5"),
            ("Search the west strip, 3 columns wide.", "cover edge west 3"), ("Search the last row.", "cover rows 9 9"),
            ("plese skip the souther half, alredy serched", "skip half south"),  # heldout7 r067, the model's exact
            ("Search the nothern rwo.", "cover edge north 1")]
    for text, answer in kept:
        assert unsaid_lines(text, answer, 10, 10) == [], (text, answer)
    assert unsaid_lines("Search the row by the barn, the one with the red roof.", "cover rows 1 1", 10, 10) == ["row 1"]
    assert unsaid_lines("the column by the hedge on the east side", "cover cols 1 1", 10, 10) == ["column 1"]
    assert unsaid_lines("Search the nothern colum.", "cover edge north 1", 10, 10) == [  # misspelt, still columns
        "rows where the text names columns"]
    assert unsaid_lines("Search column 3.", "cover rows 3 3", 10, 10) == ["rows where the text names columns"]
    assert unsaid_lines("Search the middle rows.", "cover rows 4 5", 10, 9) == []  # 9 rows: 3 to 5 in the middle
    assert unsaid_lines("Search the last column.", "cover edge east 1", 10, 10) == ["the east edge"]  # no side said


def test_numbers_said_as_a_unit_a_field_size_or_one_need_no_place() -> None:
    text = "This 12 by 8 field, one pass, the mast is 30 metres tall: search the middle rows."
    assert unused_numbers(text, "cover rows 3 4", 12, 8) == []
    assert unused_numbers("search rows 2 to 5", "cover rows 2 5", 10, 10) == []  # 3, 4 inside the span
    assert unused_numbers("the top two rows", "cover edge north 2", 10, 10) == []
    assert unused_numbers("row 9, the top one", "cover edge north 1", 10, 10) == []  # the edge's own line
    assert unused_numbers("north of y = 6", "cover y> 6", 10, 10) == []
    assert unused_numbers("rows 2 and 7", "cover rows 2 2", 10, 10) == ["7"]
    assert unused_numbers("quadrant 3", "cover q 3", 10, 10) == []
    assert unused_numbers("cell (2, 6)", "cover rows 2 6", 10, 10) == ["(2, 6)"]  # a cell's numbers read as lines
    assert unused_numbers("the block from (2, 2) to (4, 4)", "cover rect 2 2 4 4", 10, 10) == []


def test_cells_must_be_said_but_counts_and_quadrants_need_not() -> None:
    assert unsaid_cells("cells (2, 6) and (4, 4)", "cover cells 2 6 4 4") == []
    assert unsaid_cells("cell (2, 6)", "cover cells 2 5") == [5]
    assert unsaid_cells("the south-west quadrant", "cover q 3") == []
    assert unsaid_cells("the grid square e4 n7", "cover cells 4 7") == []


def test_kinds_need_their_cue_and_said_manners_their_kind() -> None:
    assert Cat.FOCUS in cue_kinds("look hard at the middle rows")
    assert Cat.FOCUS in cue_kinds("search it carefuly")  # misspelt as the rules correct it
    assert Cat.RAPID in cue_kinds("no need to be careful there")  # the longest phrase first
    assert Cat.FOCUS not in cue_kinds("no need to be careful there")
    assert uncued_kinds("everything except the east half", "skip half east") == []  # an exception is a skip
    assert uncued_kinds("the middle rows", "avoid rows 4 5") == []  # an avoid is never refused for want of a cue
    assert uncued_kinds("search the middle rows", "skip rows 4 5") == ["skip"]
    assert unread_manners("check the middle rows thoroughly", "cover rows 4 5") == ["focus"]
    assert unread_manners("check the middle rows thoroughly", "focus rows 4 5") == []
    assert unread_manners("the south half must be left alone", "avoid half south") == []  # an avoid reads a skip cue


def test_several_lines_need_a_plural_or_a_range() -> None:
    assert wide_lines("rows 3 to 5", "cover rows 3 5") == []
    assert wide_lines("row 3 to row 5", "cover rows 3 5") == []
    assert wide_lines("from row 3 through 5", "cover rows 3 5") == []
    assert wide_lines("the column by the shed at x = 4", "cover cols 3 5") == ["columns 3 to 5"]
    assert wide_lines("row 3 and row 5", "cover rows 3 5") == []  # each end after its noun: the span is the reading's
    assert wide_lines("the row at y = 3", "cover rows 3 3") == []


def test_a_reading_without_an_answer_line_is_not_checked() -> None:
    """A server's model answers JSON: no region-language line, nothing here to compare."""
    from skypilot.instruction import parse_instruction  # noqa: PLC0415

    spec = parse_instruction("search row 3", 10, 10)
    assert check_model_reading(spec) is spec


def test_lines_said_by_number_are_read_as_lines_of_their_axis() -> None:
    assert unread_lines("column 8 and rows 2 to 4", "cover cols 8 8 ; cover rows 2 4", 10, 10) == []
    assert unread_lines("the east column, column 9", "cover edge east 1", 10, 10) == []  # the edge's own line
    assert unread_lines("column 8", "cover edge west 8", 10, 10) == ["column 8"]
    assert unread_lines("row 3", "cover cols 3 3", 10, 10) == ["row 3"]
    assert unread_lines("rows 6 and up", "cover y>= 6", 10, 10) == []


def test_lines_named_in_the_plural_are_read_as_several() -> None:
    assert narrow_lines("the middle rows", "cover rows 4 5", 10, 10) == []
    assert narrow_lines("the middle rows", "cover rows 4 4", 10, 10) == ["rows"]
    assert narrow_lines("rows 3 and 5", "cover rows 3 3 ; cover rows 5 5", 10, 10) == []
    assert narrow_lines("the row between the rows of trees", "cover rows 4 4", 10, 10) == []  # one said too


def test_a_threshold_needs_a_word_of_comparison() -> None:
    assert unsaid_thresholds("north of y = 6", "cover y> 6") == []
    assert unsaid_thresholds("x 5 and up", "cover x>= 5") == []
    assert unsaid_thresholds("y > 4", "cover y> 4") == []
    assert unsaid_thresholds("the row at y = 4", "cover y> 4") == ["y> 4"]


@pytest.mark.skipif(not (BASE_DIR / "model.safetensors").is_file(), reason="the reader's model comes with `make reader-base`")
def test_the_real_model_reading_alone_a_line_the_text_never_says_is_refused() -> None:
    """V1-14 with the real converted model (the default reader): on HEAD 2b3eac6 it read the first three as the
    bottom row, the bottom row and row 1, the last as the top row; every one is refused now, after the model's
    read (whatever it answers, it names no line, edge or side the text does not say), and a line the text says
    by number is still read by the model."""
    rd = reader_from_parameters({})
    for text in ("Search the column by the pump.", "Sweep the column beside the chemical store.",
                 "Search the row by the burning barn.", "Search the column nearest the gate."):
        calls = rd.llm_calls
        with pytest.raises(InstructionError, match="model's reading"):
            rd(text, 10, 10)
        assert rd.llm_calls == calls + 1, text
    spec = rd("Search the column by the pump at x = 6.", 10, 10)
    assert rd.last_source == "llm" and {c for d in spec.directives for c in d.cells} == {(6, y) for y in range(10)}
