"""Parser: a table of operator instructions, each with the spec it must produce."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction import parse_instruction
from skypilot.mission import DirectiveKind as K

W = H = 10


def Q(*ns: int) -> frozenset:
    return frozenset().union(*(R.quadrant(n, W, H).cells for n in ns))


def HALF(side: str) -> frozenset:
    return R.half(side, W, H).cells


def C(*cells: tuple[int, int]) -> frozenset:
    return frozenset(cells)


def ROWS(a: int, b: int) -> frozenset:
    return R.rows(a, b, W, H).cells


def COLS(a: int, b: int) -> frozenset:
    return R.columns(a, b, W, H).cells


def RECT(a, b) -> frozenset:
    return R.rectangle(a, b, W, H).cells


ALL = R.whole(W, H).cells
CENTRE = R.center(W, H).cells


def d(kind: K, cells: frozenset, order: int | None = None, factor: int | None = None) -> tuple:
    return (kind, cells, order, factor)


# (instruction as an operator types it, expected directives, extra expectations)
TABLE: list[tuple[str, list[tuple], dict]] = [
    # --- quadrants by number and by name --------------------------------------------------
    ("search quadrant II carefully", [d(K.FOCUS, Q(2), factor=2)], {}),
    ("Search Quadrant 2 carefully", [d(K.FOCUS, Q(2))], {}),
    ("search the second quadrant thoroughly", [d(K.FOCUS, Q(2))], {}),
    ("SEARCH QUADRANT IV IN DETAIL", [d(K.FOCUS, Q(4))], {}),
    ("cover quadrant one", [d(K.COVER, Q(1))], {}),
    ("sweep Q3", [d(K.COVER, Q(3))], {}),
    ("scan the north-east quadrant", [d(K.COVER, Q(1))], {}),
    ("survey the upper right", [d(K.COVER, Q(1))], {}),
    ("explore the top-left corner closely", [d(K.FOCUS, Q(2))], {}),
    ("search the bottom left meticulously", [d(K.FOCUS, Q(3))], {}),
    ("cover the lower-right quadrant", [d(K.COVER, Q(4))], {}),
    ("scan the SW quadrant", [d(K.COVER, Q(3))], {}),
    ("search the northwest carefully", [d(K.FOCUS, Q(2))], {}),
    ("cover quadrants I and III", [d(K.COVER, Q(1, 3))], {}),
    ("search quadrants 1, 2 and 4 quickly", [d(K.RAPID, Q(1, 2, 4))], {}),
    ("the top left quadrant and the bottom right quadrant should be searched carefully",
     [d(K.FOCUS, Q(2, 4))], {}),
    # --- rapid -------------------------------------------------------------------------------
    ("pass the top-left quickly", [d(K.RAPID, Q(2))], {}),
    ("just pass through quadrant I", [d(K.RAPID, Q(1))], {}),
    ("fly through the bottom half rapidly", [d(K.RAPID, HALF("south"))], {}),
    ("cross the left side fast", [d(K.RAPID, HALF("west"))], {}),
    ("rapid transit through the top-left", [d(K.RAPID, Q(2))], {}),
    ("pass through the NE quickly and search the SW carefully", [d(K.RAPID, Q(1)), d(K.FOCUS, Q(3))], {}),
    ("rapid traversal", [d(K.RAPID, ALL)], {}),
    # --- avoid ---------------------------------------------------------------------------------
    ("never enter the no-fly zone at (3, 4)", [d(K.AVOID, C((3, 4)))], {}),
    ("avoid (3,4)", [d(K.AVOID, C((3, 4)))], {}),
    ("Avoid cell 7,7", [d(K.AVOID, C((7, 7)))], {}),
    ("avoid (3,4), (5,6) and (7,8)", [d(K.AVOID, C((3, 4), (5, 6), (7, 8)))], {}),
    ("(2, 2) is a no-fly zone", [d(K.AVOID, C((2, 2)))], {}),
    ("quadrant I is off limits", [d(K.AVOID, Q(1))], {}),
    ("keep out of rows 2-3", [d(K.AVOID, ROWS(2, 3))], {}),
    ("stay away from x=3, y=4", [d(K.AVOID, C((3, 4)))], {}),
    ("do not fly over the top row", [d(K.AVOID, ROWS(9, 9))], {}),
    ("Don't enter quadrant III", [d(K.AVOID, Q(3))], {}),
    ("no-fly zone: from (6,6) to (7,8)", [d(K.AVOID, RECT((6, 6), (7, 8)))], {}),
    ("steer clear of the rightmost column", [d(K.AVOID, COLS(9, 9))], {}),
    ("keep clear of the area between (0,0) and (1,1)", [d(K.AVOID, RECT((0, 0), (1, 1)))], {}),
    # --- skip ----------------------------------------------------------------------------------
    ("skip column 0", [d(K.SKIP, COLS(0, 0))], {}),
    ("don't search the left half", [d(K.SKIP, HALF("west"))], {}),
    ("don't bother with the bottom row", [d(K.SKIP, ROWS(0, 0))], {}),
    ("leave quadrant I alone", [d(K.SKIP, Q(1))], {}),
    ("quadrant IV is already searched", [d(K.SKIP, Q(4))], {}),
    ("no need to cover the top half", [d(K.SKIP, HALF("north"))], {}),
    # --- cover, rows, columns, cells, rectangles ---------------------------------------------------
    ("complete coverage", [d(K.COVER, ALL)], {}),
    ("cover everything", [d(K.COVER, ALL)], {}),
    ("cover columns 0 to 2", [d(K.COVER, COLS(0, 2))], {}),
    ("sweep rows 4 through 6", [d(K.COVER, ROWS(4, 6))], {}),
    ("search from (1,1) to (4,6) thoroughly", [d(K.FOCUS, RECT((1, 1), (4, 6)))], {}),
    ("inspect the rectangle (2,2)-(3,5) in detail", [d(K.FOCUS, RECT((2, 2), (3, 5)))], {}),
    ("search the centre carefully", [d(K.FOCUS, CENTRE)], {}),
    ("cover the top two rows", [d(K.COVER, ROWS(8, 9))], {}),
    ("search cell (0, 9) carefully", [d(K.FOCUS, C((0, 9)))], {}),
    ("cover the whole field except quadrant I", [d(K.COVER, ALL - Q(1)), d(K.SKIP, Q(1))], {}),
    ("search everything but quadrant IV", [d(K.COVER, ALL - Q(4)), d(K.SKIP, Q(4))], {}),
    ("only search quadrant II", [d(K.COVER, Q(2))], {"default": K.SKIP}),
    ("search quadrant II very carefully", [d(K.FOCUS, Q(2), factor=3)], {}),
    ("search quadrant 2 at factor 4", [d(K.FOCUS, Q(2), factor=4)], {}),
    # --- typos and mixed case ---------------------------------------------------------------------
    ("SEARCH QUADRENT 2 CAREFULY", [d(K.FOCUS, Q(2))], {}),
    ("Serach the uper left quadrent thouroughly", [d(K.FOCUS, Q(2))], {}),
    ("aviod (3,4)", [d(K.AVOID, C((3, 4)))], {}),
    ("pls cover evrything quikly", [d(K.RAPID, ALL)], {}),
    ("pass the bottom-rigth quickley", [d(K.RAPID, Q(4))], {}),
    ("sEaRcH qUaDrAnT iii CaReFuLlY", [d(K.FOCUS, Q(3))], {}),
    # --- several sentences and ordering -----------------------------------------------------------
    ("First cover quadrant IV, then search quadrant III carefully, finally pass quadrant II quickly.",
     [d(K.COVER, Q(4), 0), d(K.FOCUS, Q(3), 1), d(K.RAPID, Q(2), 2)], {}),
    ("Search Q2 carefully. Then sweep Q4. Avoid cell 7,7.",
     [d(K.FOCUS, Q(2), 0), d(K.COVER, Q(4), 1), d(K.AVOID, C((7, 7)))], {}),
    ("search III carefully before quadrant I", [d(K.FOCUS, Q(3), 0), d(K.COVER, Q(1), 1)], {}),
    ("cover quadrant I after quadrant III", [d(K.COVER, Q(3), 0), d(K.COVER, Q(1), 1)], {}),
    ("After quadrant III, cover quadrant I", [d(K.COVER, Q(3), 0), d(K.COVER, Q(1), 1)], {}),
    ("Before quadrant III, search quadrant I carefully", [d(K.FOCUS, Q(1), 0), d(K.COVER, Q(3), 1)], {}),
    ("cover quadrant IV first, then quadrant I", [d(K.COVER, Q(4), 0), d(K.COVER, Q(1), 1)], {}),
    ("search quadrant II thoroughly, then cover the rest",
     [d(K.FOCUS, Q(2), 0), d(K.COVER, ALL - Q(2), 1)], {}),
    ("Search the top left carefully, then quickly cross the top right, and finally cover the bottom half",
     [d(K.FOCUS, Q(2), 0), d(K.RAPID, Q(1), 1), d(K.COVER, HALF("south"), 2)], {}),
    ("scan the lower right quickly then the upper left carefully",
     [d(K.RAPID, Q(4), 0), d(K.FOCUS, Q(2), 1)], {}),
    ("cover everything. never fly over rows 0-1.", [d(K.COVER, ALL), d(K.AVOID, ROWS(0, 1))], {}),
    ("Don't enter quadrant III, but search quadrant IV with care", [d(K.AVOID, Q(3)), d(K.FOCUS, Q(4))], {}),
    ("search quadrant II carefully but pass the top half quickly", [d(K.FOCUS, Q(2)), d(K.RAPID, HALF("north"))], {}),
    ("search the bottom two rows and avoid the left column", [d(K.COVER, ROWS(0, 1)), d(K.AVOID, COLS(0, 0))], {}),
    ("fly over quadrants I and III normally but keep clear of (8,8)", [d(K.COVER, Q(1, 3)), d(K.AVOID, C((8, 8)))], {}),
    # the paper's outdoor flight, quadrant by quadrant
    ("Normal coverage in the bottom-right, fine-grained search in the bottom-left, rapid transit "
     "through the top-left, then dense-obstacle coverage in the top-right.",
     [d(K.COVER, Q(4), 0), d(K.FOCUS, Q(3), 0), d(K.RAPID, Q(2), 0), d(K.COVER, Q(1), 1)], {}),
    ("Quadrant IV: normal coverage. Quadrant III: fine-grained search. Quadrant II: rapid transit. "
     "Quadrant I: dense obstacle coverage.",
     [d(K.COVER, Q(4)), d(K.FOCUS, Q(3)), d(K.RAPID, Q(2)), d(K.COVER, Q(1))], {}),
    # --- start / end ------------------------------------------------------------------------------
    ("start at (0,0) and cover the north-east quadrant, then land in the bottom left",
     [d(K.COVER, Q(1), 0)], {"start": C((0, 0)), "end": Q(3)}),
    ("cover the whole field, start from the bottom-right corner cell, and return home",
     [d(K.COVER, ALL)], {"start": C((9, 0)), "home": True}),
    ("I want you to search quadrant two thoroughly please", [d(K.FOCUS, Q(2))], {}),
    # --- phrasings seen in chat ---------------------------------------------------------------------
    ("it is forbidden to enter (3,4)", [d(K.AVOID, C((3, 4)))], {}),
    ("entering (3,4) is not allowed", [d(K.AVOID, C((3, 4)))], {}),
    ("(3,4) must not be entered", [d(K.AVOID, C((3, 4)))], {}),
    ("please stay inside quadrant II", [d(K.AVOID, ALL - Q(2))], {}),
    ("don't leave the left half", [d(K.AVOID, HALF("east"))], {}),
    ("do not search quadrant I or quadrant II", [d(K.SKIP, Q(1, 2))], {}),
    ("search quadrant II carefully, not quadrant III", [d(K.FOCUS, Q(2)), d(K.SKIP, Q(3))], {}),
    ("Quadrant 2 carefully, quadrant 4 quickly", [d(K.FOCUS, Q(2)), d(K.RAPID, Q(4))], {}),
    ("carefully search quadrant II and quickly pass quadrant I", [d(K.FOCUS, Q(2)), d(K.RAPID, Q(1))], {}),
    ("avoid quadrants I and II, cover the rest", [d(K.AVOID, Q(1, 2)), d(K.COVER, Q(3, 4))], {}),
    ("search the top-right, top-left, and bottom-left quadrants", [d(K.COVER, Q(1, 2, 3))], {}),
    ("search quadrant I, then II, then III carefully",
     [d(K.COVER, Q(1), 0), d(K.COVER, Q(2), 1), d(K.FOCUS, Q(3), 2)], {}),
    ("start with quadrant IV", [d(K.COVER, Q(4), 0)], {}),
    ("start in quadrant IV", [], {"start": Q(4)}),
    ("the drone should avoid the northern half", [d(K.AVOID, HALF("north"))], {}),
    ("avoid 3,4 and 5,6", [d(K.AVOID, C((3, 4), (5, 6)))], {}),
    ("Sweep the field but slow down in quadrant 3", [d(K.COVER, ALL), d(K.FOCUS, Q(3))], {}),
    ("search the middle of the field thoroughly", [d(K.FOCUS, CENTRE)], {}),
    ("keep the drone out of (4,4) and (4,5)", [d(K.AVOID, C((4, 4), (4, 5)))], {}),
    ("no need to go into quadrant III", [d(K.SKIP, Q(3))], {}),
    ("you don't have to search quadrant I", [d(K.SKIP, Q(1))], {}),
    ("Thoroughly search Q2; quickly pass Q1; avoid (7,7); finish in Q4.",
     [d(K.FOCUS, Q(2)), d(K.RAPID, Q(1)), d(K.AVOID, C((7, 7)))], {"end": Q(4)}),
    ("hurry through quadrant 4", [d(K.RAPID, Q(4))], {}),
    ("Search II. Then avoid (3,4) and cover III.",
     [d(K.COVER, Q(2), 0), d(K.AVOID, C((3, 4))), d(K.COVER, Q(3), 1)], {}),
    ("be careful in quadrant 1", [d(K.FOCUS, Q(1))], {}),
    ("search the 2nd quadrant carefully", [d(K.FOCUS, Q(2))], {}),
    ("Do a careful search of quadrant II", [d(K.FOCUS, Q(2))], {}),
    ("Search quadrant II but don't search (1,8)", [d(K.COVER, Q(2)), d(K.SKIP, C((1, 8)))], {}),
    ("search quadrant II with a factor of 3", [d(K.FOCUS, Q(2), factor=3)], {}),
    ("search quadrant II carefully. Then quadrant III.", [d(K.FOCUS, Q(2), 0), d(K.COVER, Q(3), 1)], {}),
    ("avoid the no-fly zone", [], {}),
]


def _norm(spec) -> list[tuple]:
    return sorted(
        ((x.kind, x.cells, x.order, x.focus_factor if x.kind is K.FOCUS else None) for x in spec.directives),
        key=repr,
    )


@pytest.mark.parametrize("text,expected,extra", TABLE, ids=[t[0][:50] for t in TABLE])
def test_table(text: str, expected: list[tuple], extra: dict) -> None:
    spec = parse_instruction(text, W, H)
    want = sorted(
        ((k, cells, order, (factor or 2) if k is K.FOCUS else None) for k, cells, order, factor in expected),
        key=repr,
    )
    assert _norm(spec) == want
    assert spec.unparsed == ()
    assert spec.default_kind is extra.get("default", K.COVER)
    assert (spec.start.cells if spec.start else None) == extra.get("start")
    assert (spec.end.cells if spec.end else None) == extra.get("end")
    assert spec.return_home is extra.get("home", False)


def test_table_is_big_enough() -> None:
    assert len(TABLE) >= 60


def test_seeded_instruction_sets_parse_cleanly_and_repeat() -> None:
    from skypilot.instruction import instruction_set

    texts = instruction_set(seed=7, n=40)
    assert texts == instruction_set(seed=7, n=40) and texts != instruction_set(seed=8, n=40)
    for text in texts:
        spec = parse_instruction(text, W, H)
        assert spec.directives and spec.unparsed == (), text


@pytest.mark.parametrize("text,expected,extra", TABLE[::3], ids=[t[0][:40] for t in TABLE[::3]])
def test_case_politeness_and_spacing_do_not_change_the_meaning(text: str, expected, extra) -> None:
    base = _norm(parse_instruction(text, W, H))
    for variant in (text.upper(), f"Please {text}", f"  {text}  thanks", text.replace(" ", "  ")):
        assert _norm(parse_instruction(variant, W, H)) == base, variant
