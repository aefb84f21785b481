"""The field's own size said as a clause of its own (context._field_size): "Ten by six paddock.", "it's
a twenty by twenty site today", "Big job today, twenty by twenty.", "The main field is 16 by 12", "Our
patch is 14 by 10", "Grid: 9 by 9." (either way round). A block the size of the whole field lies in no
corner: the clause describes the field, it is context, not a task. Before, each was refused ("which
corner is the 10 by 6 block in?"). A size that is not the field's, a clause with a word the reader does
not know ("minefield") or with a verb stays as it was: refused or read as a block.

Written fresh for the class (session 21, R1): the validation split's misses (heldout21, heldout22) were
read for their class only, none of their texts is here. Every phrasing in READ was refused before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

_READ = make_instruction_reader("rules", "local")

READ = [
    ((10, 6), "Ten by six paddock. Skip column 0.", {K.SKIP: R.columns(0, 0, 10, 6).cells}),
    ((10, 6), "ten by six pen; skip column 0", {K.SKIP: R.columns(0, 0, 10, 6).cells}),
    ((20, 20), "Right, it's a twenty by twenty site today, avoid row 5", {K.AVOID: R.rows(5, 5, 20, 20).cells}),
    ((20, 20), "Big job today, twenty by twenty. Avoid row 5.", {K.AVOID: R.rows(5, 5, 20, 20).cells}),
    ((16, 12), "The whole survey area is 16 by 12. Focus on quadrant II.", {K.FOCUS: R.quadrant(2, 16, 12).cells}),
    ((16, 12), "The main field is 16 by 12; search row 0 carefully", {K.FOCUS: R.rows(0, 0, 16, 12).cells}),
    ((14, 10), "Our patch is 14 by 10, search the north half carefully", {K.FOCUS: R.half("north", 14, 10).cells}),
    ((9, 9), "Grid: 9 by 9. Avoid (4,4).", {K.AVOID: frozenset({(4, 4)})}),
    ((12, 8), "8 by 12 plot. Quick pass over row 7.", {K.RAPID: R.rows(7, 7, 12, 8).cells}),
]


@pytest.mark.parametrize("size,text,cells", READ, ids=[r[1][:40] for r in READ])
def test_the_fields_own_size_said_alone_is_context(size: tuple[int, int], text: str, cells: dict) -> None:
    assert kinds(text, *size, _READ) == cells


@pytest.mark.parametrize("size,text", [
    ((12, 12), "Twelve by eight block. Search column 3 carefully."),  # not the field's size: which corner?
    ((12, 8), "avoid the 12 by 8 block"),  # a verb in the clause: the block, i.e. every cell avoided
    ((12, 8), "Twelve by eight minefield. Search column 3."),  # a word not known: never dropped as context
])
def test_a_size_that_is_not_only_the_fields_description_is_refused(size: tuple[int, int], text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, *size)
