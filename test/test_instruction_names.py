"""Names given to places in the message itself (phrase_names): the definition is no task, each later
mention is the place; a name never used again, defined twice, or holding an order word is left alone."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.safety_guard import check_prohibition


def _read(text: str, w: int = 20, h: int = 20) -> list[str]:
    spec = check_prohibition(text, parse_instruction(text, w, h))
    return sorted(d.describe() for d in spec.directives)


@pytest.mark.parametrize(("text", "size", "want"), [
    ("Trench A2 is rows 5 to 6. Trench A2 is open, keep out of it.", 20, ["avoid rows 5-6"]),
    ("We'll call rows 0 to 2 'the Apron'. Skip the Apron.", 20, ["skip rows 0-2"]),
    ("Let's name columns 10 to 14 'the Orchard' and search the Orchard carefully.", 20, ["focus x2 columns 10-14"]),
    ("The Paddock North is rows 15 to 19; the Paddock South is rows 0 to 4. Survey the Paddock North carefully "
     "and skip the Paddock South.", 20, ["focus x2 rows 15-19", "skip rows 0-4"]),
    ("Test hole TH1 is cell (3, 3). Test hole TH2 is cell (7, 7). Avoid TH1 and TH2.", 20,
     ["avoid cell (3, 3) and cell (7, 7)"]),
    ("Strip C is columns 12 to 13. Fly quickly over Strip C.", 20, ["rapid columns 12-13"]),
    ("Let's label rows 3 to 4 Lane Two and rows 7 to 8 Lane Five. Skip Lane Two, search Lane Five twice.", 20,
     ["focus x2 rows 7-8", "skip rows 3-4"]),
    ("Bay 3 is the block (2,2) to (4,4). Go over Bay 3 slowly and carefully.", 10, ["focus x2 rectangle (2, 2)-(4, 4)"]),
    ("Call the square from (6,6) to (8,8) Site Echo. Site Echo has old ordnance, never fly over it.", 10,
     ["avoid rectangle (6, 6)-(8, 8)"]),
    ("Marquee M is the 2 by 2 block in the north-east corner. Keep well clear of Marquee M.", 10,
     ["avoid the 2 x 2 block in the north-east corner"]),
    ("Plot North is y 20-29, Plot South is y 0-9. Plot North is a firing range, never enter. Plot South has been "
     "searched; skip it.", 30, ["avoid rows 20-29", "skip rows 0-9"]),
    ("Bund Kilo is cells (1,1), (2,1) and (2,2). Bund Kilo has a fuel spill: no-fly.", 10,
     ["avoid cell (1, 1) and cell (2, 1) and cell (2, 2)"]),
])
def test_a_named_place_reads_as_its_place(text: str, size: int, want: list[str]) -> None:
    assert _read(text, size, size) == want  # each refused or read with the name unread before phrase_names


def test_the_definition_is_noted_not_a_task() -> None:
    spec = parse_instruction("Grid Delta is x 0-3, y 0-3. No-go over Grid Delta.", 20, 20)
    assert [d.describe() for d in spec.directives] == ["avoid rectangle (0, 0)-(3, 3)"]
    assert not spec.unparsed
    assert any("read as a name for a place" in n for n in spec.notes)


@pytest.mark.parametrize("text", [
    "Trench 1 is rows 2 to 3. Trench 1 is rows 5 to 6. Avoid Trench 1.",  # defined twice: which?
    "Trench 4 is flooded, avoid it.",  # no definition
    "Danger Area K is rows 0 to 2. Skip Area K.",  # a hazard word in the definition: never folded away
])
def test_a_name_that_cannot_be_placed_is_still_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _read(text)


def test_a_definition_never_used_again_is_not_folded_away() -> None:
    spec = parse_instruction("Hot Works Area A is rows 1 to 2, fly over it quickly.", 20, 20)
    assert not any("read as a name" in n for n in spec.notes)  # said once: a statement, read as before
    assert [d.describe() for d in spec.directives] == ["rapid rows 1-2"]


def test_a_line_said_with_its_number_is_no_name() -> None:
    with pytest.raises(InstructionError):  # "Row 5 is ..." names no new place: the region is left with no action
        _read("Row 5 is the north edge. Avoid row 5.")
