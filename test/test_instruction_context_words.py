"""Words of context that are no task: a plural noun or a verb of its own subject in -s is no typo of our
verb ("road works", "the rapids"), the job said as a source or an activity ("From the survey:", "crew at
work"), a state said of the place before ("..., it's already been checked"), "that quarter" / "that half"
for the place said before, and a pronoun with no place before it is refused, not read as the whole field."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.safety_guard import check_prohibition
from skypilot.instruction.spelling import correct_word


def _kinds(text: str, w: int = 10, h: int = 10) -> dict[str, set[tuple[int, int]]]:
    spec = check_prohibition(text, parse_instruction(text, w, h))
    out: dict[str, set[tuple[int, int]]] = {}
    for cell, kind in spec.effective_kinds().items():
        if kind.value != "cover":
            out.setdefault(kind.value, set()).add(cell)
    return out


def _row(y: int) -> set[tuple[int, int]]:
    return {(x, y) for x in range(10)}


def _col(x: int) -> set[tuple[int, int]]:
    return {(x, y) for y in range(10)}


@pytest.mark.parametrize(("text", "want"), [
    ("Road works at (3,3): keep clear.", {"avoid": {(3, 3)}}),
    ("There are bridge works on row 2, so stay off row 2.", {"avoid": _row(2)}),
    ("The pipeline works in column 8 are still open, no overflight.", {"avoid": _col(8)}),
    ("Hot works in column 4 today: no-go.", {"avoid": _col(4)}),
    ("Electricians at work in column 5, avoid that column.", {"avoid": _col(5)}),
    ("From the survey: rows 0 to 1 are bare rock, skip them.", {"skip": _row(0) | _row(1)}),
    ("The rapids in column 3 are loud, search column 3 carefully.", {"focus": _col(3)}),
    ("Leaves have piled up in row 2; search it carefully.", {"focus": _row(2)}),
])
def test_a_word_of_context_is_no_task(text: str, want: dict[str, set[tuple[int, int]]]) -> None:
    assert _kinds(text) == want  # each refused as a contradiction (or read as a skip) before


def test_a_plural_or_third_person_form_is_not_folded_into_our_verb() -> None:
    assert correct_word("works") is None and correct_word("rapids") is None and correct_word("leaves") is None
    assert correct_word("focuss") == "focus"  # a typo is still a typo
    assert correct_word("forbids") == "forbid"  # a forbidding word keeps its fold


@pytest.mark.parametrize("text", [
    "Search everything apart from the north-west quarter, it's already been checked.",
    "Sweep the whole ground apart from the north-west quarter, that's the horse arena and it's already been checked.",
    "Cover the field except quadrant 2, its been searched.",
])
def test_a_state_said_with_its_contraction_is_of_the_place_before(text: str) -> None:
    nw = {(x, y) for x in range(5) for y in range(5, 10)}
    assert _kinds(text) == {"skip": nw}  # "Search everything ... it's already been checked" skipped all but it


@pytest.mark.parametrize(("text", "kind", "cells"), [
    ("The shed is in the top left quarter, keep away from that quarter.", "avoid",
     {(x, y) for x in range(5) for y in range(5, 10)}),
    ("Our bull is in the east half. Stay out of that half.", "avoid", {(x, y) for x in range(5, 10) for y in range(10)}),
    ("The kids play in the bottom right quarter; search that quarter slowly.", "focus",
     {(x, y) for x in range(5, 10) for y in range(5)}),
])
def test_that_quarter_stands_for_the_place_before(text: str, kind: str, cells: set[tuple[int, int]]) -> None:
    assert _kinds(text) == {kind: cells}


@pytest.mark.parametrize("text", [
    "Row 4 is fine. Search that half carefully.",
    "Row 4 is fine. Search that column carefully.",
    "Search that quarter carefully.",
])
def test_a_pronoun_with_no_place_before_it_is_refused(text: str) -> None:
    with pytest.raises(InstructionError, match="which place does it stand for"):
        parse_instruction(text, 10, 10)  # read as "focus the whole field" before


@pytest.mark.parametrize(("text", "want"), [
    ("The top three rows are forest canopy, too tall to fly through. Avoid.", {"avoid": _row(7) | _row(8) | _row(9)}),
    ("Column 4 is scaffolding, far too high to fly over. Keep out.", {"avoid": _col(4)}),
    ("Row 6 has a crane too tall to fly over, avoid row 6.", {"avoid": _row(6)}),
    ("The bottom row is too steep to cross on foot; give it a careful look.", {"focus": _row(0)}),
])
def test_too_high_to_fly_over_is_a_reason_not_a_task(text: str, want: dict[str, set[tuple[int, int]]]) -> None:
    assert _kinds(text) == want  # "fly over" / "cross" read as a task of its own before: refused


def test_too_dangerous_to_enter_still_forbids() -> None:
    assert _kinds("Row 8 is too dangerous to enter.") == {"avoid": _row(8)}
