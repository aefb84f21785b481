"""Session 22 (S2): the rule reader's open safety items from the review (notes/V1.md), each a place to avoid
that the reader SHRANK or a stated hazard it FLEW. A refusal (a clear InstructionError) is always a safe answer;
a reading that leaves a place to avoid flyable, or flies a place said to hold obstacles, never is.

* V1-A: "Row 3 has tall trees, search it." was read as cover row 3 (b800c50 dropped the trees as what the row
  holds); it is refused again, as at a598971, unless the order keeps out of the place ("..., skip it").
* V1-B: a fractional or vague margin ("Keep 2.5 away", "Keep a couple away") was dropped (the hazard's cell
  alone avoided); it is refused.
* V1-I / V1-J: "Avoid row 3 through to row 6." (rows 3 and 6 only) and "Avoid the area N of row 5." (row 5 only):
  an unread word between a line and "to <line>", or a side word not read before "of <place>", is refused
  (reading_no_shape.check_unread_links). ("Avoid row 3 onto row 6." still reads rows 3 and 6: open.)

Every text in the FLOWN / ODD_MARGINS / UNREAD_LINKS lists read wrongly at 596bb4b (V1's repros); written fresh, none taken
from the validation split (heldout23, heldout24)."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 10
_READ = make_instruction_reader("rules", "local")


def _cells(text: str) -> dict[K, frozenset]:
    return kinds(text, W, H, _READ)


def _row(y: int) -> frozenset:
    return frozenset((x, y) for x in range(W))


def _col(x: int) -> frozenset:
    return frozenset((x, y) for y in range(H))


# V1-A: a hazard stated on a place, then a task of flying that place: refused (fly into obstacles)
FLOWN = [
    "Row 3 has tall trees, search it.",
    "Row 3 has tall trees, so fly over it.",
    "Column 4 has buildings, search it.",
    "Row 3 has tall trees. Search it.",
    "Row 3 has dead trees, go carefully.",
    "Row 3 has tall trees, fly it slowly.",
    "Row 3 has tall walls, search it.",
]


@pytest.mark.parametrize("text", FLOWN)
def test_a_place_said_to_hold_obstacles_is_not_flown(text):
    with pytest.raises(InstructionError):
        _READ(text, W, H)


# ... while an order that keeps out of the place still reads the place (b800c50's intent kept)
KEPT_OUT = [
    ("Row 3 has tall trees, keep out.", K.AVOID, _row(3)),
    ("Row 3 has tall trees, don't fly over it.", K.AVOID, _row(3)),
    ("Column 2 is lined with old buildings, avoid it.", K.AVOID, _col(2)),
]


@pytest.mark.parametrize("text,kind,cells", KEPT_OUT)
def test_a_place_said_to_hold_obstacles_and_kept_out_of_is_avoided(text, kind, cells):
    assert cells <= _cells(text).get(kind, frozenset())


# V1-B: a margin said as a fraction or vaguely: refused, never dropped
ODD_MARGINS = [
    "Avoid the pylon at (5, 5). Keep 2.5 away.",
    "Avoid the pylon at (5, 5). Keep 1.5 away.",
    "Avoid the pylon at (5, 5). Keep 2.5 clear.",
    "Avoid the pylon at (5, 5). Keep 2.5 m away.",
    "Avoid the pylon at (5, 5). Keep a couple away.",
]


@pytest.mark.parametrize("text", ODD_MARGINS)
def test_a_fractional_or_vague_margin_is_refused(text):
    with pytest.raises(InstructionError, match="margin|distance"):
        _READ(text, W, H)


def test_a_whole_margin_is_still_read():
    around = R.grow(R.cell((5, 5), W, H), 2, W, H).cells
    assert _cells("Avoid the pylon at (5, 5). Keep 2 away.")[K.AVOID] == around


# V1-I: an unread word between a line and "to <line>": refused (read as the two lines, the lines between flown)
# V1-J: a side said in a word not read as one before "of <place>" / "behind <line>": refused (the line alone)
UNREAD_LINKS = [
    "Avoid row 3 through to row 6.",
    "Avoid row 3 right through to row 6.",
    "Keep out of row 3 right through to row 6.",
    "Avoid row 3 on to row 6.",
    "Avoid row 3 along to row 6.",
    "Avoid the area N of row 5.",
    "Avoid the cells n of row 5.",
    "Don't fly W of column 2.",
    "No-fly zone: S of row 2.",
    "Avoid the area nth of row 5.",
    "Avoid the area northward of row 5.",
    "Avoid the area uphill of row 5.",
    "Avoid behind row 5.",
    "Avoid the area seaward of column 5.",
]


@pytest.mark.parametrize("text", UNREAD_LINKS)
def test_an_unread_link_or_side_word_beside_an_avoided_line_is_refused(text):
    with pytest.raises(InstructionError, match="not understood"):
        _READ(text, W, H)


READ_RIGHT = [
    ("Avoid row 3 up to row 6.", frozenset().union(*(_row(y) for y in range(3, 7)))),
    ("Avoid the area north of row 5.", frozenset().union(*(_row(y) for y in range(6, H)))),
]


@pytest.mark.parametrize("text,cells", READ_RIGHT)
def test_a_range_or_side_said_in_read_words_is_still_avoided(text, cells):
    assert _cells(text)[K.AVOID] == cells
