"""A spaced slash between places is a list, as a comma is (tokens._slash_between_places, session 20, R1):
"cells 2,6 / 4,6 / 6,6", "(4,4) / (5,5)", "x 3 / y 4" (one cell's coordinates). Written fresh for the class
(the validation split's slashed cell lists were read for their class only, none of their texts is here); each
phrasing in LISTED was refused ("names a place with words not understood") or read wrong on HEAD 1814d74. A
glued slash stays a cell ("1/1") and a fraction stays refused."""

from __future__ import annotations

import pytest

from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader

_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[str, frozenset]:
    spec = _READ(text, 10, 10)
    out: dict[str, set] = {}
    for c, k in spec.effective_kinds().items():
        if k.value != "cover":
            out.setdefault(k.value, set()).add(c)
    return {k: frozenset(v) for k, v in out.items()}


LISTED = [
    ("Careful look at 2,6 / 4,6 / 6,6 please", {"focus": frozenset({(2, 6), (4, 6), (6, 6)})}),
    ("search the cells 1,8 / 2,8 / 3,8 quickly", {"rapid": frozenset({(1, 8), (2, 8), (3, 8)})}),
    ("avoid (4,4) / (5,5)", {"avoid": frozenset({(4, 4), (5, 5)})}),
    ("focus on 3,3 / 4,4 and 5,5", {"focus": frozenset({(3, 3), (4, 4), (5, 5)})}),
    ("search x 3 / y 4 carefully", {"focus": frozenset({(3, 4)})}),  # was column 3 and row 4
]


@pytest.mark.parametrize(("text", "want"), LISTED, ids=[x[0][:40] for x in LISTED])
def test_a_spaced_slash_between_places_lists_them(text: str, want: dict) -> None:
    assert _cells(text) == want


def test_a_glued_slash_is_still_a_cell() -> None:
    assert _cells("skip cells 1/1 and 2/2") == {"skip": frozenset({(1, 1), (2, 2)})}


def test_a_fraction_is_still_refused() -> None:
    with pytest.raises(InstructionError):
        _READ("avoid the top 1/3", 10, 10)
