"""A thing placed, then used to place another (phrase_landmarks): "The pylon stands in column 9. Two columns
west of the pylon ..."; a thing never said again, placed twice, or said by the wrong line is left alone."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.safety_guard import check_prohibition


def _read(text: str) -> list[str]:
    spec = check_prohibition(text, parse_instruction(text, 20, 20))
    return sorted(d.describe() for d in spec.directives)


@pytest.mark.parametrize(("text", "want"), [
    ("The silo is in column 6. Search the column just east of the silo carefully.", ["focus x2 column 7"]),
    ("The shed is on row 10. Everything north of the shed's row is done, skip it.", ["skip y > 10"]),
    ("The pond is at (10, 10). Three rows north of the pond there's a power line along the whole row; keep off it.",
     ["avoid row 13"]),
    ("Our caravan is in column 18. Fly quickly over everything west of the caravan's column.", ["rapid x < 18"]),
    ("The chapel is on row 7. Search the row immediately north of the chapel's row twice.", ["focus x2 row 8"]),
    ("There's a wind turbine in column 4. Two columns east of it is a drainage ditch; skip that column.",
     ["skip column 6"]),
    ("The stile is on row 3. Everything south of the stile's row is a bog: no-fly.", ["avoid y < 3"]),
    ("The bonfire site is at (15, 5). Keep clear of the cell directly west of it.", ["avoid the cell west of (15, 5)"]),
    ("The hide is in column 11. Search the column just west of the hide slowly.", ["focus x2 column 10"]),
    ("The scarecrow is at (2, 8). Avoid the scarecrow.", ["avoid cell (2, 8)"]),
])
def test_a_place_said_by_a_thing_placed_before(text: str, want: list[str]) -> None:
    assert _read(text) == want  # each refused before phrase_landmarks


def test_the_landmark_clause_is_noted() -> None:
    spec = parse_instruction("The silo is in column 6. Search the column just east of the silo carefully.", 20, 20)
    assert any("read as where a thing is" in n for n in spec.notes)


def test_a_thing_said_only_by_a_pronoun_reads_as_before() -> None:
    assert _read("The pylon stands in column 9. Keep off it.") == ["avoid column 9"]


@pytest.mark.parametrize("text", [
    "The barn is in column 3. Search the barn's row.",  # placed by a column: which row?
    "The pylon stands in column 9. The pylon stands in column 12. Avoid the pylon.",  # placed twice
])
def test_a_thing_that_cannot_place_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _read(text)
