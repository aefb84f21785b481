"""A region around a place with no distance ("search the area around (3, 3)", "avoid the zone near
(3, 3)") is refused with a question (regions._read_head); before, it was read as the place alone
(the one cell searched, "area around" dropped). With the distance said after it, it reads."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.mission import DirectiveKind as K


@pytest.mark.parametrize("text", [
    "search the area around (3, 3)",
    "avoid the zone near (3, 3)",
    "skip the area around (3, 3), it has been checked",
    "everything around the centre is done, skip it",
])
def test_a_region_around_a_place_with_no_distance_is_refused(text: str) -> None:
    with pytest.raises(InstructionError, match="how far is"):
        parse_instruction(text, 10, 10)


def test_a_region_around_a_place_with_its_distance_reads() -> None:
    spec = parse_instruction("avoid the area around (4, 4) by one cell", 10, 10)
    avoided = {c for c, k in spec.effective_kinds().items() if k is K.AVOID}
    assert avoided == set(R.rectangle((3, 3), (5, 5), 10, 10).cells)
