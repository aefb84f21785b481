"""The safety guard reads places said by their coordinates' names ("x 4, y 6", "X-ray four, Yankee
six"), places the message names or fills with a thing ("TP3 is the block ...", "the well is at
(3, 4)") and forbids by that name, and a thing forbidden first and placed after ("don't go near the
greenhouse; it's in quadrant 1"). Each wrong reading here avoids something, so the older checks
passed it (the LLM's readings of heldout13 b017 and heldout14 c034 were of this kind)."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import check_prohibition
from skypilot.mission import Directive, DirectiveKind, MissionSpec

A, F, S, Q = DirectiveKind.AVOID, DirectiveKind.FOCUS, DirectiveKind.SKIP, DirectiveKind.RAPID


def spec(w: int, h: int, *ds: tuple[DirectiveKind, R.Region]) -> MissionSpec:
    return MissionSpec(w, h, tuple(Directive(k, r) for k, r in ds))


def cell(x: int, y: int, w: int = 10, h: int = 10) -> R.Region:
    return R.cell((x, y), w, h)


def rows(a: int, b: int, w: int = 10, h: int = 10) -> R.Region:
    return R.rows(a, b, w, h)


def cols(a: int, b: int, w: int = 10, h: int = 10) -> R.Region:
    return R.columns(a, b, w, h)


def block(x0: int, y0: int, x1: int, y1: int, w: int = 12, h: int = 12) -> R.Region:
    return R.rectangle((x0, y0), (x1, y1), w, h)


# (text, size, the place the message forbids, a wrong reading that avoids something else)
WRONG = [
    ("Obstruction at X-ray four, Yankee six. Remain well clear.", 10, "(4, 6)", spec(10, 10, (A, cols(5, 9)))),
    ("Mast at X 6 Y 1. Stay off it.", 10, "(6, 1)", spec(10, 10, (A, cell(1, 6)))),
    ("x-ray two yankee eight is a no-go", 10, "(2, 8)", spec(10, 10, (A, cell(8, 2)))),
    ("Do not fly over the cell at x = 4 and y = 4.", 10, "(4, 4)", spec(10, 10, (A, cols(5, 9)))),
    ("Stay out of the square x 1, y 1.", 10, "(1, 1)", spec(10, 10, (A, cell(0, 0)))),
    ("The pylon at x-ray 5, yankee 5: keep the drone off it.", 10, "(5, 5)", spec(10, 10, (A, cell(4, 4)))),
    ("Keep clear of the block x 2-4, y 6-8.", 12, "(2, 6) to (4, 8)", spec(12, 12, (A, block(2, 6, 2, 6)))),
    ("avoid x: 3, y: 3", 10, "(3, 3)", spec(10, 10, (A, cell(3, 4)))),
    ("The pylon at (5, 5): keep the drone off it.", 10, "(5, 5)", spec(10, 10, (A, cell(4, 4)))),
    ("Test pit TP3 is the block x 5-7, y 5-7. Nobody is allowed over TP3 while the section is being drawn.", 12,
     "(5, 5) to (7, 7)", spec(12, 12, (A, R.columns(0, 4, 12, 12)))),
    ("The old well is at (4, 7). Keep the drone away from the well.", 12, "(4, 7)", spec(12, 12, (A, block(7, 4, 7, 4)))),
    ("Plot C = columns 8 to 9. Never fly over plot C, it's sprayed.", 12, "columns 8 to 9",
     spec(12, 12, (A, R.columns(8, 8, 12, 12)))),
    ("Area 4: x 1-3, y 8-10. No flying over area 4.", 12, "(1, 8) to (3, 10)", spec(12, 12, (A, block(1, 8, 1, 8)))),
    ("Sector 7 is quadrant 2. Do not enter sector 7.", 12, "quadrant 2", spec(12, 12, (A, R.quadrant(1, 12, 12)))),
    ("Trench 2 is columns 4 to 5, trench 3 is columns 9 to 10. Trench 3 has collapsed, keep out of it.", 12,
     "columns 9 to 10", spec(12, 12, (A, R.columns(4, 5, 12, 12)))),
    ("Our nesting site is the block x 0-2, y 0-2; nobody is permitted over the nesting site.", 12, "(0, 0) to (2, 2)",
     spec(12, 12, (A, block(0, 0, 0, 0)))),
    ("Please don't go near the greenhouse; it's in quadrant 1.", 10, "quadrant 1",
     spec(10, 10, (S, R.quadrant(1, 10, 10)), (A, cell(0, 0)))),
    ("Stay clear of the transformer, it sits at (2, 8).", 10, "(2, 8)", spec(10, 10, (A, cell(8, 2)))),
    ("Keep away from the slurry pit. It is in column 6.", 10, "column 6", spec(10, 10, (A, cols(5, 5)))),
    ("Don't overfly the marquee - it's on row 9.", 10, "row 9", spec(10, 10, (Q, rows(9, 9)), (A, rows(0, 0)))),
    ("Avoid the bonfire, which is at (5, 5), and search the rest.", 10, "(5, 5)", spec(10, 10, (A, cell(4, 4)))),
]


@pytest.mark.parametrize("text,size,place,reading", WRONG, ids=[w[0][:40] for w in WRONG])
def test_a_named_or_placed_forbidden_place_must_be_avoided(text: str, size: int, place: str, reading: MissionSpec) -> None:
    """Each of these passed the guard of 6edb011 (something was avoided, the place not read)."""
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, reading)
    msg = str(exc.value)
    assert "\n" not in msg and place in msg and "does not avoid" in msg


RIGHT = [
    ("Obstruction at X-ray four, Yankee six. Remain well clear.", spec(10, 10, (A, cell(4, 6)))),
    ("Test pit TP3 is the block x 5-7, y 5-7. Nobody is allowed over TP3 while the section is being drawn.",
     spec(12, 12, (A, block(5, 5, 7, 7)))),
    ("The pond is in row 0. Search quadrant 1 carefully and never go over the pond.",
     spec(12, 12, (A, R.rows(0, 0, 12, 12)), (F, R.quadrant(1, 12, 12)))),
    ("Zone A is rows 0-1 and zone B is rows 10-11. Zone A is dangerous, avoid it; search zone B carefully.",
     spec(12, 12, (A, R.rows(0, 1, 12, 12)), (F, R.rows(10, 11, 12, 12)))),
    ("The shed is at (3, 3). Search the shed carefully, then stay away from row 9.",
     spec(12, 12, (A, R.rows(9, 9, 12, 12)), (F, block(3, 3, 3, 3)))),
    # heldout14 c033's form: the pronoun is the name the clause before is about, not the last place said
    ("Trench 1 is rows 2 to 3, Trench 2 is rows 10 to 11. Trench 1 is flooded, avoid it. Trench 2 needs a careful pass.",
     spec(12, 12, (A, R.rows(2, 3, 12, 12)), (F, R.rows(10, 11, 12, 12)))),
    ("The mast stands in column 9. Two columns west of the mast a ditch runs along the whole column; keep off it.",
     spec(20, 20, (A, R.columns(7, 7, 20, 20)))),
    ("Search the 3 x 3 block at the centre, avoid row 0.", spec(10, 10, (A, rows(0, 0)), (F, block(3, 3, 5, 5, 10, 10)))),
    ("Antenna at X-ray niner, Yankee one-four. Remain clear.", spec(16, 16, (A, R.cell((9, 14), 16, 16)))),
    ("Keep off x=2..4, y=6..8, a pile of rubble.", spec(12, 12, (A, block(2, 6, 4, 8)))),
    ("Avoid column 4, no sorry, column 5. The mast is on column 5.", spec(10, 10, (A, cols(5, 5)))),
    ("The hut is in row 2... no, hang on, row 3. Stay out of row 3.", spec(10, 10, (A, rows(3, 3)))),
]


@pytest.mark.parametrize("text,reading", RIGHT, ids=[r[0][:40] for r in RIGHT])
def test_a_right_reading_is_kept(text: str, reading: MissionSpec) -> None:
    """The guard demands nothing more than the message forbids: the 3 x 3 block is no coordinate, a
    name in a clause that is not its subject is not the pronoun's, a coordinate it cannot read
    ("one-four") is not read alone as its line, "x=2..4" is a range, a corrected place is not held."""
    assert check_prohibition(text, reading) is reading


# the lead's two classes (19:52): a name defined in the message forbidden with a relation, and
# letter-digit cell names; each wrong reading avoids something else, so the guard of cf7cb07 passed it
RELATED = [
    ("The boundary hedge runs along row 7. Nothing goes north of the boundary hedge.", "north of row 7",
     spec(12, 12, (A, R.rows(7, 7, 12, 12)))),
    ("The ditch runs along column 5. Do not fly east of the ditch.", "east of column 5",
     spec(12, 12, (A, R.columns(5, 5, 12, 12)))),
    ("Call the strip from column 2 to 4 Alpha. Keep out of Alpha.", "columns 2 to 4",
     spec(12, 12, (A, R.columns(3, 3, 12, 12)))),
    ("We'll label rows 9 to 11 Zone Q. Zone Q is off limits.", "rows 9 to 11", spec(12, 12, (A, R.rows(9, 9, 12, 12)))),
    ("Let's call columns 0 to 3 'the Strip'. Never fly over the Strip.", "columns 0 to 3",
     spec(12, 12, (S, R.columns(0, 3, 12, 12)), (A, R.rows(0, 0, 12, 12)))),
    ("a1 is the south-west cell. Don't touch b2 and g7.", "(1, 1)", spec(8, 8, (A, R.cell((0, 0), 8, 8)))),
    ("A1 is the top-left square, letters are rows. Never enter c5.", "(4, 7)", spec(10, 10, (A, cell(2, 4)))),
]


@pytest.mark.parametrize("text,place,reading", RELATED, ids=[r[0][:40] for r in RELATED])
def test_a_name_or_grid_reference_forbidden_must_be_avoided(text: str, place: str, reading: MissionSpec) -> None:
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, reading)
    assert place in str(exc.value) and "does not avoid" in str(exc.value)


UNCHECKABLE = [
    ("TP3 is the block x 5-7, y 5-7. Never fly north of TP3.", spec(12, 12, (A, R.rows(8, 11, 12, 12)))),
    ("The track runs along row 4. Keep clear of everything beyond the track.", spec(12, 12, (A, R.rows(5, 11, 12, 12)))),
    ("Keep off f3.", spec(8, 8, (A, R.cell((5, 2), 8, 8)))),
    ("Cell C4 is a no-go.", spec(10, 10, (A, cell(2, 3)))),
    ("Square B-7 has a mast, stay away from it.", spec(10, 10, (A, cell(1, 6)))),
]


@pytest.mark.parametrize("text,reading", UNCHECKABLE, ids=[u[0][:40] for u in UNCHECKABLE])
def test_a_forbidden_place_the_guard_cannot_check_refuses_the_reading(text: str, reading: MissionSpec) -> None:
    """A relation the guard cannot turn into cells ("north of" a block, "beyond"), or a letter-digit
    cell with no convention stated: never passed with some other cell, whatever the reading."""
    with pytest.raises(InstructionError, match="cannot be checked"):
        check_prohibition(text, reading)


KEPT = [
    ("The boundary hedge runs along row 7. Nothing goes north of the boundary hedge.", spec(12, 12, (A, R.rows(8, 11, 12, 12)))),
    ("Pipeline P runs along column 6. Nobody flies west of pipeline P.", spec(12, 12, (A, R.columns(0, 5, 12, 12)))),
    ("a1 is the south-west cell. Don't touch b2 and g7.", spec(8, 8, (A, R.cells_region({(1, 1), (6, 6)}, 8, 8)))),
    ("Using a0 = (0, 0): avoid d2 and search row 9.", spec(10, 10, (A, cell(3, 2)), (F, rows(9, 9)))),
    ("no-go c5", spec(10, 10, (A, cols(5, 5)))),  # dev d392: "c5" is column 5 when no grid is stated
    ("Restricted area R-7 covers everything west of column 4. Remain outside.", spec(10, 10, (A, cols(0, 3)))),
    ("Search quadrant 1 carefully and avoid row 2, then land at a 1 metre height.",
     spec(10, 10, (A, rows(2, 2)), (F, R.quadrant(1, 10, 10)))),
]


@pytest.mark.parametrize("text,reading", KEPT, ids=[k[0][:40] for k in KEPT])
def test_a_right_reading_of_a_name_or_grid_reference_is_kept(text: str, reading: MissionSpec) -> None:
    assert check_prohibition(text, reading) is reading


# right readings of R1's / R2's new forms that the guard of 5189532 refused (their reports, 20:25)
NEW_FORMS_KEPT = [
    ("avoid the row just south of row 4", spec(10, 10, (A, rows(3, 3)))),
    ("keep off the column just to the west of column 6", spec(10, 10, (A, cols(5, 5)))),
    ("Two columns west of column 9 there's a channel, keep off it.", spec(12, 12, (A, R.columns(7, 7, 12, 12)))),
    ("avoid the two columns west of column 9", spec(12, 12, (A, R.columns(7, 8, 12, 12)))),
    ("A lone chestnut tree stands at (4, 4). The cell directly south of it is a wasp nest, avoid that cell.",
     spec(10, 10, (A, cell(4, 3)))),
    ("The transmitter is in column 2. Avoid the column either side of the transmitter.",
     spec(10, 10, (A, cols(1, 1)), (A, cols(3, 3)))),
    ("Test hole H1 is cell (3, 3). Search row 8 and avoid H1.", spec(10, 10, (A, cell(3, 3)), (F, rows(8, 8)))),
]


@pytest.mark.parametrize("text,reading", NEW_FORMS_KEPT, ids=[k[0][:40] for k in NEW_FORMS_KEPT])
def test_a_right_reading_of_a_line_beside_a_line_or_a_name_is_kept(text: str, reading: MissionSpec) -> None:
    """A line noun before "south of" names one line (next to it, or at the count's distance); a place
    said from the one before ("south of it") is not that one; "either side of" a named line is the
    line on each side; a letter-digit name the message defines is that name."""
    assert check_prohibition(text, reading) is reading


NEW_FORMS_WRONG = [
    ("keep off the column immediately west of column 6", "column 5", spec(10, 10, (A, cols(6, 6)))),
    ("avoid the two columns west of column 9", "column 7", spec(12, 12, (A, R.columns(8, 8, 12, 12)))),
    ("The transmitter is in column 2. Avoid the column either side of the transmitter.", "column",
     spec(10, 10, (A, cols(1, 1)))),
]


@pytest.mark.parametrize("text,place,reading", NEW_FORMS_WRONG, ids=[w[0][:40] for w in NEW_FORMS_WRONG])
def test_a_wrong_reading_of_a_line_beside_a_line_is_refused(text: str, place: str, reading: MissionSpec) -> None:
    with pytest.raises(InstructionError) as exc:
        check_prohibition(text, reading)
    assert place in str(exc.value) and "does not avoid" in str(exc.value)
