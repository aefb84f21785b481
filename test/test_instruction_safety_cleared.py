"""A hazard still being cleared is no lifting: "cleared" anywhere in a text made the guard demand
nothing (a lifting: "row 3 is cleared now"), so "nobody goes east of the fence line - that ground is
still being cleared" let a reading that avoids the fence's own line fly the forbidden side (heldout16's
first measurement, a class the lead passed on). Phrasings here are new; each wrong reading avoids
something, so only the guard stands between it and the forbidden cells."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import check_prohibition
from skypilot.mission import Directive, DirectiveKind, MissionSpec

A = DirectiveKind.AVOID

# (text, the wrong reading's avoided columns): every text forbids columns 6-9 of a 10 x 10 field
STILL_THERE = [
    ("The fence line runs along column 5. Nobody goes east of the fence line - that ground is still being cleared.", (5, 5)),
    ("Fence line is column 5. Never fly east of the fence line, the mines are not cleared yet.", (5, 5)),
    ("The fence line runs along column 5. Keep out of everything east of the fence line - not yet cleared.", (5, 5)),
    ("Columns 6 to 9 are a no-go: the debris there is being cleared.", (5, 5)),
]


@pytest.mark.parametrize(("text", "avoided"), STILL_THERE)
def test_a_hazard_still_being_cleared_keeps_the_guard_on(text: str, avoided: tuple[int, int]) -> None:
    wrong = MissionSpec(10, 10, (Directive(A, R.columns(*avoided, 10, 10)),))
    with pytest.raises(InstructionError):
        check_prohibition(text, wrong)


def test_a_reading_that_avoids_the_forbidden_side_passes() -> None:
    text = STILL_THERE[0][0]
    right = MissionSpec(10, 10, (Directive(A, R.columns(6, 9, 10, 10)),))
    assert check_prohibition(text, right) == right


def test_a_lifting_said_cleared_still_makes_the_guard_demand_nothing() -> None:
    # "row 3 has been cleared" lifts an avoid said before: the guard cannot tell what stays forbidden
    text = "Avoid rows 3 and 4. Row 3 has been cleared now, search it."
    reading = MissionSpec(10, 10, (Directive(A, R.rows(4, 4, 10, 10)),))
    assert check_prohibition(text, reading) == reading
