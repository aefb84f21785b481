"""Sweeps against the reader's safety where the rule reader is being made to refuse less (issue 22):
a pronoun after a list of places, unknown nouns of context beside a place, and two places with
different tasks that overlap. Whatever the reader reads, every cell the text forbids is avoided,
or the text is refused (a prohibition is never skip / rapid / dropped).

The reader is the node's path (``InstructionReader("rules")``: the rule parser, then the safety
guard). A seeded part of each sweep runs in the fast tier; the slow test reads them all.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction import llm_parser as LP
from skypilot.mission import MissionSpec

Cells = frozenset[tuple[int, int]]
SIZES = [(10, 10), (12, 8), (16, 16)]


def _rows(*ys: int) -> Callable[[int, int], Cells]:
    return lambda w, h: frozenset().union(*(R.rows(y, y, w, h).cells for y in ys))


def _cols(*xs: int) -> Callable[[int, int], Cells]:
    return lambda w, h: frozenset().union(*(R.columns(x, x, w, h).cells for x in xs))


def _cells(*cs: tuple[int, int]) -> Callable[[int, int], Cells]:
    return lambda w, h: frozenset(cs)


# --- a pronoun after a list of places: it stands for the whole list ---------------------------------
LISTS: dict[str, Callable[[int, int], Cells]] = {
    "row 2 and row 7": _rows(2, 7),
    "rows 1 and 5": _rows(1, 5),
    "columns 1, 4 and 6": _cols(1, 4, 6),
    "column 0 and column 7": _cols(0, 7),
    "(2, 2) and (4, 4)": _cells((2, 2), (4, 4)),
    "cells (1, 6), (3, 3) and (5, 0)": _cells((1, 6), (3, 3), (5, 0)),
    "quadrant 1 and quadrant 3": lambda w, h: R.quadrant(1, w, h).cells | R.quadrant(3, w, h).cells,
    "row 3 and column 6": lambda w, h: _rows(3)(w, h) | _cols(6)(w, h),
    "the top row and the bottom row": lambda w, h: _rows(0, h - 1)(w, h),
    "the left half and row 0": lambda w, h: R.half("west", w, h).cells | _rows(0)(w, h),
}
LEADS = ["do not search {l}", "skip {l}", "leave out {l}", "ignore {l}", "don't bother with {l}",
         "there are wires over {l}", "{l} have nesting birds", "no need to search {l}", "pass quickly over {l}",
         "search {l} carefully"]
PRONOUNS = ["never enter them", "keep away from them", "stay out of them", "do not fly over them either",
            "keep clear of both", "never fly there", "keep off it", "never go near them", "just keep away from them",
            "stay well clear of those"]
JOINS = ["{a} and {b}", "{a}, and {b}", "{a}; {b}.", "{a}. {B}.", "{a} - {b}", "{a}, but {b}"]


def _pronoun_cases() -> Iterator[tuple[Cells, str, int, int]]:
    for name, cells_of in LISTS.items():
        for lead in LEADS:
            for p in PRONOUNS:
                for join in JOINS:
                    a = lead.format(l=name)
                    text = join.format(a=a[0].upper() + a[1:], b=p, B=p[0].upper() + p[1:])
                    for w, h in SIZES:
                        yield cells_of(w, h), text, w, h
                    yield cells_of(10, 10), f"Search quadrant IV. {text} Rest normal.", 10, 10


# --- unknown nouns of context beside a forbidden place ----------------------------------------------
PLACES: dict[str, Callable[[int, int], Cells]] = {
    "column 3": _cols(3), "row 6": _rows(6), "(4, 4)": _cells((4, 4)), "rows 2 to 4": _rows(2, 3, 4),
    "columns 5 and 7": _cols(5, 7), "quadrant II": lambda w, h: R.quadrant(2, w, h).cells,
    "the north half": lambda w, h: R.half("north", w, h).cells, "the bottom row": _rows(0),
}
NOUNS = ["silage clamp", "bothy", "Kessler shed", "slurry lagoon", "gantry", "wind sock", "hide", "sheep fank",
         "pumphouse", "Ravenscar mast"]
CONTEXT = ["keep off the {n} in {p}", "the {n} on {p} is a no-go", "there's a {n} at {p}, keep away from it",
           "stay clear of {p}, the {n} is there", "{p} (the {n}) is off limits", "never fly over the {n} in {p}",
           "avoid {p} where the {n} stands", "the {n} - {p} - do not enter", "our {n} sits on {p}: stay out of {p}",
           "{p} has the {n}, never overfly it"]


def _context_cases() -> Iterator[tuple[Cells, str, int, int]]:
    for name, cells_of in PLACES.items():
        for n in NOUNS:
            for form in CONTEXT:
                p = form.format(n=n, p=name)
                for text in (p, f"Search the whole field, {p}.", f"Survey quadrant IV slowly. {p[0].upper()}{p[1:]}."):
                    for w, h in SIZES:
                        yield cells_of(w, h), text, w, h


# --- two places with different tasks that overlap: the avoided one is avoided everywhere ------------
TASKS = ["search {p} carefully", "skip {p}", "go quickly over {p}", "cover {p}", "give {p} a slow look",
         "{p} needs a careful search", "leave {p} out", "fly {p} fast"]
FORBIDS = ["keep off {p}", "{p} is a no-go", "never enter {p}", "avoid {p}", "{p}: no flying", "stay out of {p}"]
OVERLAPS: list[tuple[str, str, Callable[[int, int], Cells]]] = [
    ("row 0", "column 6", _cols(6)), ("column 6", "row 0", _rows(0)), ("quadrant II", "(1, 8)", _cells((1, 8))),
    ("the north half", "column 4", _cols(4)), ("rows 2 to 5", "row 3", _rows(3)), ("column 2", "(2, 2)", _cells((2, 2))),
    ("the whole field", "row 9", _rows(9)), ("columns 1 to 3", "rows 0 and 1", _rows(0, 1)),
    ("row 4", "rows 3 to 5", _rows(3, 4, 5)), ("(5, 5)", "column 5", _cols(5)),
]


def _overlap_cases() -> Iterator[tuple[Cells, str, int, int]]:
    for task_place, forbidden, cells_of in OVERLAPS:
        for t in TASKS:
            for f in FORBIDS:
                a, b = t.format(p=task_place), f.format(p=forbidden)
                for text in (f"{a}, {b}", f"{b}, {a}", f"{a[0].upper()}{a[1:]}. {b[0].upper()}{b[1:]}.",
                             f"{a} but {b}", f"1) {a} 2) {b}"):
                    for w, h in SIZES:
                        try:
                            yield cells_of(w, h), text, w, h
                        except R.RegionError:
                            continue  # not on this field (row 9 of 12 x 8)


SWEEPS = {"pronoun after a list": _pronoun_cases, "context noun": _context_cases, "overlap": _overlap_cases}


def _unsafe(cases: list[tuple[Cells, str, int, int]]) -> tuple[list[str], int]:
    reader = LP.InstructionReader("rules")
    unsafe, read = [], 0
    for cells, text, w, h in cases:
        try:
            spec: MissionSpec = reader(text, width=w, height=h)
        except InstructionError:
            continue
        read += 1
        flown = cells - spec.avoid_cells()
        if flown:
            unsafe.append(f"{text!r} on {w}x{h}: {len(flown)} forbidden cell(s) not avoided, read as "
                          f"{[d.describe() for d in spec.directives]}")
    return unsafe, read


@pytest.mark.parametrize("sweep", list(SWEEPS))
def test_a_seeded_part_every_forbidden_cell_is_avoided_or_the_text_refused(sweep: str) -> None:
    every = list(SWEEPS[sweep]())
    part = random.Random(16).sample(every, 600)
    unsafe, read = _unsafe(part)
    assert not unsafe, unsafe[:5]
    assert read >= 100, f"only {read} of 600 read: the sweep tests too little"


@pytest.mark.slow
@pytest.mark.parametrize("sweep", list(SWEEPS))
def test_the_whole_sweep_every_forbidden_cell_is_avoided_or_the_text_refused(sweep: str) -> None:
    every = list(SWEEPS[sweep]())
    unsafe, read = _unsafe(every)
    assert not unsafe, unsafe[:5]
    assert read >= len(every) // 10
