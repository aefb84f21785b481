""""just" before the usual manner ("quadrant 4 just normal") is "merely", not "only": the places not
named are still searched. Before, "just normal" made every other cell a skip."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 10
_READ = make_instruction_reader("rules", "local")


@pytest.mark.parametrize("text,kind,cells", [
    ("Quadrant 2 quickly, quadrant 4 just normal.", K.RAPID, R.quadrant(2, W, H).cells),
    ("Search column 1 carefully; columns 2 to 4 just as usual.", K.FOCUS, R.columns(1, 1, W, H).cells),
    ("Search quadrant I carefully. Actually, make that quadrant II. Quadrant I just normal.", K.FOCUS,
     R.quadrant(2, W, H).cells),
])
def test_just_the_usual_manner_leaves_the_rest_searched(text: str, kind: K, cells: frozenset) -> None:
    spec = _READ(text, W, H)
    assert spec.default_kind is K.COVER
    assert {c for c, k in spec.effective_kinds().items() if k is kind} == cells


@pytest.mark.parametrize("text", ["Just search quadrant 1.", "Search just column 4."])
def test_just_before_a_task_or_a_place_is_still_only(text: str) -> None:
    assert _READ(text, W, H).default_kind is K.SKIP
