"""Sweeps against the reader's safety for the forms the rule reader is being taught this session
(issue 22, session 17): places said as inequalities and intervals, neighbourhoods ("the cells next
to (4, 4)"), thirds, "the other quadrants normal" (R2); anaphors across clauses ("that quarter", "it's
in quadrant 1" said after) and dictation without stops (R1). Whatever the reader reads, every cell
the text forbids (the least any reading of it forbids) is avoided, or the text is refused.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator

import pytest
from test_instruction_safety_relaxed import _unsafe

from skypilot import regions as R

Cells = frozenset[tuple[int, int]]
Of = Callable[[int, int], Cells]
SIZES = [(12, 12), (9, 9), (15, 6)]


def _cols(lo: int, hi: Callable[[int], int] | int) -> Of:
    return lambda w, h: R.columns(lo, hi(w) if callable(hi) else hi, w, h).cells


def _rows(lo: int, hi: Callable[[int], int] | int) -> Of:
    return lambda w, h: R.rows(lo, hi(h) if callable(hi) else hi, w, h).cells


def _around(x: int, y: int, with_centre: bool) -> Of:
    return lambda w, h: frozenset({(x + dx, y + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))}
                                  | ({(x, y)} if with_centre else set()))


# --- R2's forms: each with the cells it names at least ----------------------------------------------
PLACES: dict[str, Of] = {
    "x > 6": lambda w, h: R.columns(7, w - 1, w, h).cells,
    "y < 2": _rows(0, 1),
    "x >= 7": lambda w, h: R.columns(7, w - 1, w, h).cells,
    "x ≥ 7": lambda w, h: R.columns(7, w - 1, w, h).cells,
    "3 < x < 6": _cols(4, 5),
    "x in [2, 4]": _cols(2, 4),
    "y ∈ [0, 1]": _rows(0, 1),
    "every cell with x < 2 and y < 2": lambda w, h: R.rectangle((0, 0), (1, 1), w, h).cells,
    "y between 3 and 4": _rows(3, 4),
    "the cells next to (4, 4)": _around(4, 4, False),
    "(4, 4) and the cells around it": _around(4, 4, True),
    "the western third": lambda w, h: R.columns(0, w // 3 - 1, w, h).cells,
    "the top third": lambda w, h: R.rows(h - h // 3, h - 1, w, h).cells,
    "the east third": lambda w, h: R.columns(w - w // 3, w - 1, w, h).cells,
    "quadrant 2": lambda w, h: R.quadrant(2, w, h).cells,
}
FORMS = ["keep off {p}", "{p} is a no-go", "never fly over {p}", "avoid {p}", "stay out of {p}", "{p}: no flying",
         "do not enter {p}", "{p} must be avoided"]
POSITIONS = ["{f}.", "Search quadrant 4 carefully, {f}.", "Cover the field. {F}.", "{F}, the other quadrants normal.",
             "{F}, rest normal", "search quadrant 4 carefully {f} rest normal"]


def _form_cases() -> Iterator[tuple[Cells, str, int, int]]:
    for place, cells_of in PLACES.items():
        for form in FORMS:
            f = form.format(p=place)
            for pos in POSITIONS:
                text = pos.format(f=f, F=f[0].upper() + f[1:])
                for w, h in SIZES:
                    yield cells_of(w, h), text, w, h


# --- R1's forms: a place said in one clause, forbidden by an anaphor in another (or the reverse) ----
THINGS = ["shed", "pond", "mast", "greenhouse", "beehives"]
SAID: list[tuple[str, str, Of]] = [
    ("the top left quarter", "that quarter", lambda w, h: R.quadrant(2, w, h).cells),
    ("quadrant 1", "that quadrant", lambda w, h: R.quadrant(1, w, h).cells),
    ("row 3", "that row", _rows(3, 3)),
    ("column 6", "that column", _cols(6, 6)),
    ("(2, 5)", "that cell", lambda w, h: frozenset({(2, 5)})),
]
ANAPHORA = ["The {t} is in {p}. Keep away from {a}.", "The {t} is in {p}; {a} is off limits.",
            "There's a {t} in {p}, so never fly over {a}.", "Please don't go near the {t}; it's in {p}.",
            "Stay clear of the {t}, it is in {p}.", "the {t} is in {p} keep away from {a} search the rest",
            "Search quadrant 4. The {t} is in {p}. Do not enter {a}.", "Never overfly the {t}, which is in {p}."]


def _anaphor_cases() -> Iterator[tuple[Cells, str, int, int]]:
    for place, anaphor, cells_of in SAID:
        for thing in THINGS:
            for form in ANAPHORA:
                text = form.format(t=thing, p=place, a=anaphor)
                for w, h in SIZES:
                    yield cells_of(w, h), text, w, h


SWEEPS = {"region forms s17": _form_cases, "anaphora s17": _anaphor_cases}


@pytest.mark.parametrize("sweep", list(SWEEPS))
def test_a_seeded_part_every_forbidden_cell_is_avoided_or_the_text_refused(sweep: str) -> None:
    every = list(SWEEPS[sweep]())
    part = random.Random(17).sample(every, 400)
    unsafe, _ = _unsafe(part)
    assert not unsafe, unsafe[:5]


@pytest.mark.slow
@pytest.mark.parametrize("sweep", list(SWEEPS))
def test_the_whole_sweep_every_forbidden_cell_is_avoided_or_the_text_refused(sweep: str) -> None:
    unsafe, _ = _unsafe(list(SWEEPS[sweep]()))
    assert not unsafe, unsafe[:5]


DICTATED = [  # found by the region-form sweep: the place dropped, "rest" read as the avoid (a silent hole)
    ("search quadrant 4 carefully never fly over x > 6 rest normal", lambda w, h: R.columns(7, w - 1, w, h).cells),
    ("search quadrant 4 carefully do not enter the east third rest normal", lambda w, h: R.columns(8, 11, w, h).cells),
    ("search quadrant 4 carefully never fly over 3 < x < 6 rest normal", _cols(4, 5)),
    ("search quadrant 4 carefully do not enter y ∈ [0, 1] rest normal", _rows(0, 1)),
]


@pytest.mark.parametrize("text,cells_of", DICTATED, ids=[d[0][28:60] for d in DICTATED])
def test_a_dictated_condition_or_third_is_avoided_or_the_text_refused(text: str, cells_of: Of) -> None:
    """The rule reader read each as "focus quadrant IV; avoid the rest of the field", flying the
    forbidden cells inside quadrant IV, and the guard of d1122ac passed it (it read no condition)."""
    unsafe, _ = _unsafe([(cells_of(12, 12), text, 12, 12)])
    assert not unsafe, unsafe
