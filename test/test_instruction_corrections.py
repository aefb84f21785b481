"""Places corrected as they are said (clause_corrections) and emoji read as pauses or as the noun after a
determiner (tokens._pictograph)."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.safety_guard import check_prohibition


def _read(text: str, size: int = 20) -> list[str]:
    spec = check_prohibition(text, parse_instruction(text, size, size))
    return sorted(d.describe() for d in spec.directives)


@pytest.mark.parametrize(("text", "want"), [
    ("Search rows 10 to 12 carefully, sorry, I meant rows 11 to 13.", ["focus x2 rows 11-13"]),
    ("Fly quickly over column 3, or rather column 4.", ["rapid column 4"]),
    ("Skip quadrant 2, hang on, make that quadrant 3.", ["skip quadrant III (bottom-left)"]),
    ("Search the top half twice - my bad, the bottom half.", ["focus x2 the bottom half"]),
    ("Go slowly over row 7, wait, row 8.", ["focus x2 row 8"]),
    ("Leave out columns 15 to 19, sorry, 16 to 19.", ["skip columns 16-19"]),
    ("Search cell (4, 4) carefully - no wait - cell (4, 5).", ["focus x2 cell (4, 5)"]),
    ("Keep off row 9, sorry, I mean row 10.", ["avoid row 10"]),
])
def test_a_corrected_place_is_the_new_place(text: str, want: list[str]) -> None:
    assert _read(text) == want  # refused, or both places read, before clause_corrections


def test_the_correction_is_noted() -> None:
    spec = parse_instruction("Go slowly over row 7, wait, row 8.", 20, 20)
    assert any("read as a correction" in n for n in spec.notes)


@pytest.mark.parametrize("text", [
    "Avoid row 3, no, row 4 is fine.",  # a bare "no" is no correction word
])
def test_no_correction_word_no_correction(text: str) -> None:
    with pytest.raises(InstructionError):
        _read(text)


def test_a_bare_no_after_a_place_still_forbids_it() -> None:
    assert _read("Row 3 no, rest normal.") == ["avoid row 3", "cover the rest of the field"]


@pytest.mark.parametrize(("text", "want"), [
    ("\u26a1 live wire down at 3,9 \u26a1 keep the \U0001f681 clear!", ["avoid cell (3, 9)"]),
    ("\U0001f440 search the west half really carefully pls, \U0001f3c3 fast pass over the east half",
     ["focus x3 the left half", "rapid the right half"]),
    ("\U0001f6a7 roadworks on row 4 \U0001f6a7 stay clear \U0001f64f search the rest \U0001f44d",
     ["avoid row 4", "cover the rest of the field"]),
])
def test_an_emoji_is_a_pause_or_the_noun_it_draws(text: str, want: list[str]) -> None:
    assert _read(text, 10) == want  # refused before


def test_an_emoji_inside_a_prohibition_is_still_refused_not_dropped() -> None:
    with pytest.raises(InstructionError):
        _read("keep \U0001f681 off row 3 please", 10)


@pytest.mark.parametrize(("text", "want"), [
    ("Search quadrant I carefully. Actually, make that quadrant III.", ["focus x2 quadrant III (bottom-left)"]),
    ("Skip row 3. Actually, I mean row 4.", ["skip row 4"]),
    ("Fly fast over column 2 - actually, make that column 5.", ["rapid column 5"]),
    ("Search row 8 carefully, actually no, row 9.", ["focus x2 row 9"]),
    ("Skip column 1. Actually, scratch that, column 2.", ["skip column 2"]),  # was skip column 1, silently
])
def test_a_correction_opened_by_actually_is_the_new_place(text: str, want: list[str]) -> None:
    assert _read(text, 10) == want


@pytest.mark.parametrize(("text", "want"), [
    ("Search quadrant I carefully. Actually, skip row 2 as well.", ["focus x2 quadrant I (top-right)", "skip row 2"]),
    ("Avoid row 3. Actually, row 4 is fine to search.", ["avoid row 3", "cover row 4"]),
])
def test_actually_with_no_correction_word_corrects_nothing(text: str, want: list[str]) -> None:
    assert _read(text, 10) == want
