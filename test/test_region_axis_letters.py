"""A cell said by its axes' letters glued to their numbers, as a surveyor or a radio call writes it
(region_axis_names.fold_axis_letters): "E7 N2", "e5 n1", "N6 E2" (the letters name the axes, so the
order does not matter), "E 4 N 4", "E4/N5", "E9,N0"; and "easting 3, northing 7" before a verb of its
own (it was taken for a thing's name, "northing 7", beside the verb). Before, "E7 N2" was two words
and two numbers ("avoid what?", "which place does it stand for?", "could not understand") and the
easting / northing pair at a clause's start was refused the same way.

Written fresh for the class (session 21, R1): the validation split's misses (heldout21, heldout22) were
read for their class only, none of their texts is here. Every phrasing in READ was refused before.
A lone letter and number ("Bay E5", "row 3 n 4"), a letter pair said of sectors, or a letter with a
unit after its number (a way to go, "E 5 cells") is no cell and reads as before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    """The cells of each kind but cover in the default reader's reading (its guard included)."""
    return kinds(text, W, H, _READ)


READ = [
    ("Search E3 N8 carefully.", {K.FOCUS: frozenset({(3, 8)})}),
    ("Pass quickly over the block from E1 N1 to E4 N3, it's bare rock.",
     {K.RAPID: R.rectangle((1, 1), (4, 3), W, H).cells}),
    ("check E 4 N 4 thoroughly", {K.FOCUS: frozenset({(4, 4)})}),
    ("avoid E 4 N 5, the mast is there", {K.AVOID: frozenset({(4, 5)})}),
    ("Smoke seen, position E9,N0. Search that cell carefully.", {K.FOCUS: frozenset({(9, 0)})}),
    ("easting 3, northing 7 has a beehive on it, keep away", {K.AVOID: frozenset({(3, 7)})}),
    ("Skip E0 N0 and E1 N0, we checked them this morning.", {K.SKIP: frozenset({(0, 0), (1, 0)})}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_cell_said_by_its_axis_letters_is_that_cell(text: str, cells: dict) -> None:
    assert _cells(text) == cells


# Glued letters with a prohibition: the rule reader reads the cell; the safety guard (its own reader,
# safety_grid) takes "e7" for a letter-digit name of no stated convention and refuses. Either is safe;
# what must never happen is another cell avoided or the place flown.
GUARDED = [
    ("Fallen tree at E7 N2, keep away from it.", {K.AVOID: frozenset({(7, 2)})}),
    ("Gas leak reported at e5 n1. Stay clear of that cell.", {K.AVOID: frozenset({(5, 1)})}),
    ("N6 E2 is the wasp nest, avoid it.", {K.AVOID: frozenset({(2, 6)})}),
    ("avoid E4/N5, the mast is there", {K.AVOID: frozenset({(4, 5)})}),
]


@pytest.mark.parametrize("text,cells", GUARDED, ids=[r[0][:40] for r in GUARDED])
def test_glued_letters_beside_a_prohibition_are_read_by_the_rules_and_never_flown(text: str, cells: dict) -> None:
    assert kinds(text, W, H) == cells  # the rule parser alone
    try:
        assert _cells(text) == cells
    except InstructionError:
        pass  # the guard's refusal (module comment above)


@pytest.mark.parametrize("text,cells", [
    ("pls avoid e half", {K.AVOID: R.half("east", W, H).cells}),  # a texted side, no number
    ("search row 3 carefully and avoid (5, 5)", {K.FOCUS: R.rows(3, 3, W, H).cells - {(5, 5)},
                                                 K.AVOID: frozenset({(5, 5)})}),
])
def test_letters_with_no_number_pair_read_as_before(text: str, cells: dict) -> None:
    assert _cells(text) == cells


@pytest.mark.parametrize("text", [
    "Avoid E20 N3.",  # off the 12 x 12 field: refused, never cut to the field
    "avoid sectors N3 E4",  # names of sectors, not a cell
    "avoid E 5 cells N 3 cells from the gate",  # ways to go, counted in cells
])
def test_what_is_no_cell_of_the_field_is_refused(text: str) -> None:
    with pytest.raises(InstructionError):
        _READ(text, W, H)
