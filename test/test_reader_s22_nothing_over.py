"""'Nothing over / above / across <a place>' forbids the place: never read as its lead-in's focus.

Session 22's start measurement found one safety error on a closed set: a priority lead-in read as
focus while "nothing over ..." was left unread. The lead's own phrasings of that class below; each
is refused or avoided, never flown."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind

W = H = 10
_READ = make_instruction_reader("rules", "local")  # the rule reader with its safety guard, as the CLI


def _flown_kinds(text: str) -> list[DirectiveKind] | None:
    """The kinds of the reading's directives; None when the reader refused."""
    try:
        spec = _READ(text, W, H)
    except InstructionError:
        return None
    return [d.kind for d in spec.directives]


@pytest.mark.parametrize("text", [
    "Most important thing: nothing over row 3.",
    "Top priority: nothing above the grandstand, that is columns 4 to 5. Then a normal search of the rest.",
    "Key point: nothing across column 6, the cable is live.",
    "First and foremost, nobody over quadrant II.",
])
def test_nothing_over_a_place_is_never_a_focus_or_a_search(text: str) -> None:
    kinds = _flown_kinds(text)
    assert kinds is None or (DirectiveKind.AVOID in kinds and DirectiveKind.FOCUS not in kinds), kinds


def test_a_priority_lead_in_still_reads_as_focus_without_a_prohibition() -> None:
    assert _flown_kinds("Most important: search row 3 carefully.") == [DirectiveKind.FOCUS]
