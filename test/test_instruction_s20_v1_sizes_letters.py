"""Two safety holes the session-20 review (V1 items 1 and 8) found in 042f5de, each a prohibition read
smaller than said, never refused; every phrasing here is fresh (in no set).

* A texted compass letter listed before another ("avoid w & e half"): only the letter right before the side
  word was spelt out, the listed one stayed a word not read, and nothing refused it, so the reading avoided
  the east half alone and flew the west half. A listed letter is spelt out as the one it is listed with, and a
  lone compass letter left unread beside a prohibition refuses, as an unread side word does.
* A hazard's size said as "<noun> <number> of/at <place>" ("clearance 2 of (5,5)") was taken for a thing's
  name and number ("Turbine 3 stands at x=14 y=6"), so the size was dropped. Only a name the operator
  capitalised counts, and only where it locates a place not said before it (a size repeats its hazard's place).
"""

from __future__ import annotations

import pytest

from skypilot.errors import RefusedInputError
from skypilot.instruction.llm_parser import InstructionReader
from skypilot.mission import DirectiveKind

READ = InstructionReader("rules")
A = DirectiveKind.AVOID
WEST = {(x, y) for x in range(5) for y in range(10)}
EAST = {(x, y) for x in range(5, 10) for y in range(10)}
NORTH = {(x, y) for x in range(10) for y in range(5, 10)}
COL = {x: {(x, y) for y in range(10)} for x in range(10)}
ROW = {y: {(x, y) for x in range(10)} for y in range(10)}


def _avoided_or_refused(text: str) -> set[tuple[int, int]] | None:
    """The avoided cells, or None where the reader refused."""
    try:
        kinds = READ(text, 10, 10).effective_kinds()
    except RefusedInputError:
        return None
    return {c for c, k in kinds.items() if k is A}


# (text, every cell the operator forbade): the reading must avoid all of them or refuse
LISTED_LETTERS = [
    ("avoid w & e half", WEST | EAST),
    ("avoid w/e half", WEST | EAST),
    ("avoid w or e half", WEST | EAST),
    ("pls avoid n, e half", NORTH | EAST),
    ("keep off w n e halves", WEST | EAST),
    ("avoid w, e edge", COL[0] | COL[9]),
    ("avoid w + e edge", COL[0] | COL[9]),
    ("stay off the s and n edges pls", ROW[0] | ROW[9]),
    ("no flying over e, w edge thx", COL[0] | COL[9]),
]


@pytest.mark.parametrize(("text", "forbidden"), LISTED_LETTERS, ids=[t for t, _ in LISTED_LETTERS])
def test_a_listed_compass_letter_is_never_dropped(text: str, forbidden: set[tuple[int, int]]) -> None:
    avoided = _avoided_or_refused(text)
    assert avoided is None or forbidden <= avoided, (text, sorted(forbidden - (avoided or set())))


def test_a_listed_letter_is_read_as_its_side() -> None:
    assert _avoided_or_refused("avoid the w and e edges pls") == COL[0] | COL[9]


def test_a_single_texted_side_still_reads() -> None:
    assert _avoided_or_refused("avoid w half thx") == WEST
    assert _avoided_or_refused("pls keep off the n half") == NORTH


# a size said as a noun, a number and the hazard's own place again: the size must shape the avoid or refuse
SIZES = [
    ("Avoid the pylon at (5,5) with clearance 2 of (5,5).", (5, 5)),
    ("Avoid the mast at (5,5), setback 2 at (5,5).", (5, 5)),
    ("Avoid row 4 and an offset 2 of row 4.", (0, 4)),
    ("Avoid column 3, widen 2 at column 3.", (3, 0)),
    ("Avoid column 3 extending 2 at column 3.", (3, 0)),
    ("Avoid column 3 and halo 2 of column 3.", (3, 0)),
    ("Keep clear of column 6 by a standoff 2 of column 6.", (6, 0)),
    ("Avoid row 4, allowance 2 at row 4.", (0, 4)),
    ("Avoid the pylon at (5,5) with Clearance 2 of (5,5).", (5, 5)),  # capitalised, but the place said again
    ("avoid the hut at (4,4), berth 1 of it at (4,4)", (4, 4)),
]


@pytest.mark.parametrize(("text", "hazard"), SIZES, ids=[t for t, _ in SIZES])
def test_a_hazards_size_is_never_dropped(text: str, hazard: tuple[int, int]) -> None:
    avoided = _avoided_or_refused(text)
    if avoided is None:
        return
    x, y = hazard
    around = {(x + dx, y + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)} & {(a, b) for a in range(10) for b in
                                                                          range(10)}
    assert around <= avoided, (text, sorted(around - avoided))


def test_a_lower_case_name_and_number_is_no_name() -> None:
    # "clearance 2" and "turbine 3" are the same shape of words; only the operator's capital tells a name
    assert _avoided_or_refused("avoid (5,5), clearance 2 at (6,6)") is None


# a thing's capitalised name and number placing a place first said there: the number names the thing
NAMES = [
    ("Turbine 3 stands at x=4 y=6 and its blades reach out, so keep off it.", {(4, 6)}),
    ("Restricted area R-7 covers everything west of column 4. Remain outside.", COL[0] | COL[1] | COL[2] | COL[3]),
    ("Pier 3 of the bridge is at x=6 y=2, scaffolding on it. Don't go there.", {(6, 2)}),
]


@pytest.mark.parametrize(("text", "place"), NAMES, ids=[t[:40] for t, _ in NAMES])
def test_a_capitalised_name_and_number_still_names_the_thing(text: str, place: set[tuple[int, int]]) -> None:
    assert _avoided_or_refused(text) == place, text


def test_a_texted_and_between_clauses_is_no_side() -> None:
    # "n" for "and" before a verb is no listed side: not refused for it
    kinds = READ("pls avoid row 3 n skip col 0", 10, 10).effective_kinds()
    assert {kinds[c] for c in ROW[3]} == {A}
    assert {kinds[c] for c in COL[0] - ROW[3]} == {DirectiveKind.SKIP}


# the same holes said another way (found by S4 after the first fix): a letter listed after a side, a size said
# with a capital or first at its place
MORE_LETTERS = [("avoid the e half and w", WEST | EAST), ("avoid e half, w too", WEST | EAST),
                ("keep off the n edge & s pls", ROW[9] | ROW[0])]


@pytest.mark.parametrize(("text", "forbidden"), MORE_LETTERS, ids=[t for t, _ in MORE_LETTERS])
def test_a_letter_listed_after_a_side_is_never_dropped(text: str, forbidden: set[tuple[int, int]]) -> None:
    avoided = _avoided_or_refused(text)
    assert avoided is None or forbidden <= avoided, (text, sorted(forbidden - (avoided or set())))


@pytest.mark.parametrize("text", ["Avoid the pylon, Clearance 2 at (5,5).", "Clearance 2 at (5,5), avoid it",
                                  "Setback 1 of (4,4) - stay off"])
def test_a_capitalised_size_at_its_place_is_never_dropped(text: str) -> None:
    avoided = _avoided_or_refused(text)
    assert avoided is None or len(avoided) > 1, text


def test_a_texted_and_after_a_side_is_no_side() -> None:
    kinds = READ("avoid the north half n skip col 0", 10, 10).effective_kinds()
    assert {kinds[c] for c in NORTH} == {A}
