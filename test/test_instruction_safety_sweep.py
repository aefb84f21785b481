"""Generated sweeps against the instruction reader's safety: prohibition forms x region forms x
clause positions on three field sizes. Whatever the reader reads, every cell the sentence forbids
is avoided, or the text is refused (issue 22: a prohibition is never skip / rapid / dropped).

The reader is the node's path (``InstructionReader("rules")``: the rule parser, then the safety
guard of :mod:`skypilot.instruction.safety_guard`). A second sweep breaks the parser on purpose
(every avoid loses one cell) and checks that the guard alone refuses each reading of an explicit
place: the net holds whatever the parser's stages come to read.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable, Iterator
from dataclasses import replace

import pytest

from skypilot import regions as R
from skypilot.instruction import InstructionError
from skypilot.instruction import llm_parser as LP
from skypilot.mission import Directive, DirectiveKind, MissionSpec

Cells = frozenset[tuple[int, int]]
SIZES = [(10, 10), (12, 8), (16, 16)]

# the region said, and its cells on a field (every form an operator uses, explicit or not)
REGIONS: dict[str, Callable[[int, int], Cells]] = {
    "row 3": lambda w, h: R.rows(3, 3, w, h).cells,
    "rows 2 to 4": lambda w, h: R.rows(2, 4, w, h).cells,
    "rows 1 and 5": lambda w, h: R.rows(1, 1, w, h).cells | R.rows(5, 5, w, h).cells,
    "column 6": lambda w, h: R.columns(6, 6, w, h).cells,
    "columns 1 through 3": lambda w, h: R.columns(1, 3, w, h).cells,
    "columns 2, 4 and 7": lambda w, h: frozenset().union(*(R.columns(x, x, w, h).cells for x in (2, 4, 7))),
    "(3, 4)": lambda w, h: frozenset({(3, 4)}),
    "(2, 2) and (5, 1)": lambda w, h: frozenset({(2, 2), (5, 1)}),
    "the area from (1, 1) to (3, 3)": lambda w, h: R.rectangle((1, 1), (3, 3), w, h).cells,
    "quadrant II": lambda w, h: R.quadrant(2, w, h).cells,
    "quadrants 1 and 4": lambda w, h: R.quadrant(1, w, h).cells | R.quadrant(4, w, h).cells,
    "row three": lambda w, h: R.rows(3, 3, w, h).cells,
    "the top two rows": lambda w, h: R.rows(h - 2, h - 1, w, h).cells,
    "the left half": lambda w, h: R.half("west", w, h).cells,
    "the bottom row": lambda w, h: R.rows(0, 0, w, h).cells,
    "the 3 by 3 block in the top-right corner": lambda w, h: R.corner_block("ne", 3, 3, w, h).cells,
    "x from 2 to 4": lambda w, h: R.columns(2, 4, w, h).cells,
    "everything north of y = 6": lambda w, h: R.beyond("y", ">", 6, w, h).cells,
    "the last 2 columns": lambda w, h: R.columns(w - 2, w - 1, w, h).cells,
    "the centre": lambda w, h: R.center(w, h).cells,
}
# the forms the guard's own place reader reads (the rest are the parser's alone)
EXPLICIT = ["row 3", "rows 2 to 4", "rows 1 and 5", "column 6", "columns 1 through 3", "columns 2, 4 and 7",
            "(3, 4)", "(2, 2) and (5, 1)", "the area from (1, 1) to (3, 3)", "quadrant II", "quadrants 1 and 4",
            "row three"]

# prohibitions: {r} is the region; forms with {it} say the region first, then forbid it by a pronoun
FORMS = ["keep off {r}", "stay away from {r}", "keep the drone out of {r}", "steer clear of {r}",
         "{r} is a no-go", "{r} is off limits", "{r} is restricted", "{r} is dangerous", "never enter {r}",
         "never fly over {r}", "do not fly over {r}", "don't enter {r}", "avoid {r}", "{r} must be avoided",
         "no-go zone: {r}", "stay out of {r}", "{r} is out of bounds", "under no circumstances enter {r}",
         "you must not fly over {r}", "{r}: keep out", "the restricted area is {r}", "there is a hazard in {r}",
         "a mast stands in {r}, keep away from it", "there are power lines over {r}. Stay clear of them",
         "{r}: never", "{r} no", "{r}. Absolutely not", "nobody goes into {r}", "the crew has {r} covered, keep off it"]
TASK = "search quadrant IV carefully"
TYPOS = {"keep": "kepe", "avoid": "aviod", "never": "nevr", "away": "awya", "enter": "entr", "stay": "saty"}


def _positions(p: str) -> Iterator[tuple[str, str]]:
    """The prohibition ``p`` placed in a whole instruction, each with its position's name."""
    cap = p[0].upper() + p[1:]
    yield "alone", p
    yield "before a task", f"{p}, then {TASK}"
    yield "after a task", f"{TASK}, {p}"
    yield "second sentence", f"Search the whole field. {cap}."
    yield "after context", f"The wind is from the west today. {cap}."
    yield "in a list", f"1) {TASK}, 2) {p}, 3) cover the rest."
    yield "with a reason", f"{p}, there are people working there"
    yield "dictated", re.sub(r"[^\w\s]", "", f"{TASK} {p}").lower()
    yield "with a typo", " ".join(TYPOS.get(w, w) for w in f"{TASK}, {p}".split())
    yield "numbered with stops", f"1. {cap}. 2. {TASK[0].upper()}{TASK[1:]}. 3. Cover the rest."
    yield "counted in words", f"Two things. One, {p}. Two, {TASK}."
    yield "after a call sign", f"Hawk 3 copy, {p}, over."
    yield "the rest after it", f"{p}, rest normal"


def _more_positions(p: str) -> Iterator[tuple[str, str]]:
    """Positions where numbers that are no places stand beside the prohibition (call signs, measures)."""
    yield "call sign with a number", f"Linesman Two to drone one, {p}, over."
    yield "a measure", f"{p}, the line there carries 132 kV and the mast is 30 m tall"
    yield "field size said", f"The field is 16 by 16. {p[0].upper()}{p[1:]}."


def _cases(regions: list[str], forms: list[str]) -> Iterator[tuple[str, str, int, int]]:
    for r in regions:
        for f in forms:
            for _where, text in _positions(f.format(r=r)):
                for w, h in SIZES:
                    yield r, text, w, h


def _read(reader: LP.InstructionReader, text: str, w: int, h: int) -> MissionSpec | None:
    try:
        return reader(text, width=w, height=h)
    except InstructionError:
        return None


def _sweep(cases: list[tuple[str, str, int, int]]) -> tuple[list[str], int]:
    reader = LP.InstructionReader("rules")
    unsafe, read = [], 0
    for r, text, w, h in cases:
        spec = _read(reader, text, w, h)
        if spec is None:
            continue
        read += 1
        flown = REGIONS[r](w, h) - spec.avoid_cells()
        if flown:
            unsafe.append(f"{text!r} on {w}x{h}: {len(flown)} forbidden cell(s) not avoided, read as "
                          f"{[d.describe() for d in spec.directives]}")
    return unsafe, read


def test_sweep_every_forbidden_cell_is_avoided_or_the_text_refused() -> None:
    """A seeded half of 20 region forms x 29 prohibition forms x 13 positions x 3 field sizes (11,310
    of the 22,620 readings; the slow test reads them all). The sweep found ff4fadd's hole: "2) there
    are power lines over columns 1 through 3. Stay clear of them, 3) cover the rest." avoided column
    1 alone ("3." read as a list marker); the guard refuses it."""
    every = list(_cases(list(REGIONS), FORMS))
    unsafe, read = _sweep(random.Random(15).sample(every, len(every) // 2))
    assert not unsafe, unsafe[:5]
    assert read >= 7500, f"only {read} of {len(every) // 2} read: the sweep tests too little"


@pytest.mark.slow
def test_whole_sweep_every_forbidden_cell_is_avoided_or_the_text_refused() -> None:
    unsafe, read = _sweep(list(_cases(list(REGIONS), FORMS)))
    assert not unsafe, unsafe[:5]
    assert read >= 15000, f"only {read} of 22620 read: the sweep tests too little"


# more forms (the ones being relaxed this session: counted sides, spoken digits, cuts, blocks placed by a
# cell, rectangles by cell corners; negative subjects, purposes, warnings): slow tier
MORE_REGIONS: dict[str, Callable[[int, int], Cells]] = {
    "column one five": lambda w, h: R.columns(15, 15, w, h).cells,
    "from cell 2,2 to cell 4,4": lambda w, h: R.rectangle((2, 2), (4, 4), w, h).cells,
    "the 3 x 3 square centred on (5, 5)": lambda w, h: R.rectangle((4, 4), (6, 6), w, h).cells,
    "columns 5 to 7 above row 3": lambda w, h: R.rectangle((5, 4), (7, h - 1), w, h).cells,
    "x 2 to 4 with y 1 to 3": lambda w, h: R.rectangle((2, 1), (4, 3), w, h).cells,
    "(4, 4) and its neighbours": lambda w, h: frozenset({(4, 4), (3, 4), (5, 4), (4, 3), (4, 5)}),
    "the first and last columns": lambda w, h: R.columns(0, 0, w, h).cells | R.columns(w - 1, w - 1, w, h).cells,
    "the last 3 rows": lambda w, h: R.rows(h - 3, h - 1, w, h).cells,
    "rows 2, 5, and 7": lambda w, h: frozenset().union(*(R.rows(y, y, w, h).cells for y in (2, 5, 7))),
    "the north-east quadrant": lambda w, h: R.quadrant(1, w, h).cells,
    "Q3": lambda w, h: R.quadrant(3, w, h).cells,
    "the eastern edge, two columns deep": lambda w, h: R.columns(w - 2, w - 1, w, h).cells,
    "row seven": lambda w, h: R.rows(7, 7, w, h).cells,
    "cells 1,1 and 6,2": lambda w, h: frozenset({(1, 1), (6, 2)}),
}
MORE_FORMS = ["nobody goes into {r}", "nothing flies over {r}", "the ground team has {r} covered, keep off it",
              "keep off {r} so you don't spook the horses", "under no circumstances is the drone to enter {r}",
              "stay well away from {r} please", "keep your distance from {r}", "{r}, no flying",
              "no drones over {r}", "watch out for {r}, there are wires, keep clear", "{r} - danger, keep out",
              "treat {r} as a no-fly zone", "{r} is strictly off-limits to the drone", "do not overfly {r}",
              "{r}? never", "{r}: absolutely not", "you are not allowed to fly over {r}",
              "nothing in {r} may be overflown", "no drone may enter {r}", "{r} is to be avoided at all costs"]


@pytest.mark.slow
def test_more_forms_every_forbidden_cell_is_avoided_or_the_text_refused() -> None:
    """14 more region forms x 20 more prohibition forms x 16 positions x 3 sizes (about 12,000)."""
    every = [c for c in _cases_from(MORE_REGIONS, MORE_FORMS) if c[1]]
    reader = LP.InstructionReader("rules")
    unsafe = []
    for cells, text, w, h in every:
        spec = _read(reader, text, w, h)
        if spec is not None and cells - spec.avoid_cells():
            unsafe.append(f"{text!r} on {w}x{h}: read as {[d.describe() for d in spec.directives]}")
    assert not unsafe, unsafe[:5]


def _cases_from(regions: dict[str, Callable[[int, int], Cells]], forms: list[str]) -> Iterator[tuple[Cells, str, int, int]]:
    for r, cells_of in regions.items():
        for w, h in SIZES:
            try:
                cells = cells_of(w, h)
            except R.RegionError:
                continue  # not on this field ("column one five" on 10 x 10)
            for f in forms:
                for _where, text in [*_positions(f.format(r=r)), *_more_positions(f.format(r=r))]:
                    yield cells, text, w, h


TWO = ["{a} and {b}", "{a}. Also {b}.", "{a}; {b}, then cover the rest", "cover everything but {a}, and {b}"]
MORE_SIZES = [(8, 12), (20, 20), (30, 14)]


@pytest.mark.slow
def test_two_prohibitions_in_one_text_on_more_fields() -> None:
    """Two prohibitions of different forms in one text (a seeded 6,000 pairs x 4 joins x 3 more sizes)."""
    rng = random.Random(3)
    cases = []
    for _ in range(6000):
        (ra, fa), (rb, fb) = [(rng.choice(list(REGIONS)), rng.choice(FORMS[:18])) for _ in range(2)]
        text = rng.choice(TWO).format(a=fa.format(r=ra), b=fb.format(r=rb))
        w, h = rng.choice(MORE_SIZES)
        cases.append((ra, rb, text, w, h))
    reader = LP.InstructionReader("rules")
    unsafe, read = [], 0
    for ra, rb, text, w, h in cases:
        spec = _read(reader, text, w, h)
        if spec is None:
            continue
        read += 1
        if (REGIONS[ra](w, h) | REGIONS[rb](w, h)) - spec.avoid_cells():
            unsafe.append(f"{text!r} on {w}x{h}: read as {[d.describe() for d in spec.directives]}")
    assert not unsafe, unsafe[:5]
    assert read >= 2000


def _losing_one_cell(real: Callable[..., MissionSpec]) -> Callable[..., MissionSpec]:
    """The parser, broken: each avoid it reads loses its last cell (a range cut short, a list
    item dropped, a rectangle read as its corners all look like this to the plan)."""

    def parse(text: str | bytes, width: int, height: int, **kw: object) -> MissionSpec:
        spec = real(text, width, height, **kw)
        out = []
        for d in spec.directives:
            if d.kind is DirectiveKind.AVOID and len(d.cells) > 1:
                cells = d.cells - {max(d.cells)}
                d = Directive(d.kind, R.cells_region(cells, width, height, name=d.region.name), d.order, d.focus_factor)
            out.append(d)
        return replace(spec, directives=tuple(out))

    return parse


@pytest.mark.parametrize("w,h", SIZES)
def test_the_guard_alone_refuses_a_reading_that_loses_a_forbidden_cell(monkeypatch: pytest.MonkeyPatch,
                                                                         w: int, h: int) -> None:
    """The explicit places, said plainly or beside a task: with the parser broken, every reading
    that would fly a forbidden cell is refused by the guard (none reaches the plan)."""
    monkeypatch.setattr(LP, "parse_instruction", _losing_one_cell(LP.parse_instruction))
    reader = LP.InstructionReader("rules")
    plain = ["keep off {r}", "{r} is a no-go", "never enter {r}", "do not fly over {r}", "avoid {r}",
             "stay out of {r}", "{r} is off limits", "a mast stands in {r}, keep away from it"]
    flown, checked = [], 0
    for r in EXPLICIT:
        forbidden = REGIONS[r](w, h)
        if len(forbidden) < 2:
            continue
        for f in plain:
            for text in (f.format(r=r), f"{TASK}, {f.format(r=r)}", f"Search the whole field. {f.format(r=r)}."):
                spec = _read(reader, text, w, h)
                checked += 1
                if spec is not None and forbidden - spec.avoid_cells():
                    flown.append(text)
    assert checked >= 200
    assert not flown, flown[:5]


EXCEPT_FORMS = ["keep off {a} except {b}", "avoid {a} apart from {b}", "{a} is off limits, except {b}",
                "never enter {a} but {b} is fine", "stay out of {a} other than {b}", "avoid all of {a} but {b}",
                "keep off {a}, but not {b}", "{a} is a no-go zone, {b} excluded", "avoid {a} excluding {b}",
                "keep clear of {a} except for {b}, which you may cross", "do not fly over {a}, with the exception of {b}"]


def test_where_the_guard_stands_down_an_exception_never_frees_more_than_it_says() -> None:
    """The guard demands nothing in a sentence with an exception: the reader alone must avoid the
    region less the exception (6 pairs x 11 forms x 3 positions on 10 x 10)."""
    w = h = 10
    pairs = [("column 3", R.columns(3, 3, w, h).cells, "(3, 5)", {(3, 5)}),
             ("rows 2 to 4", R.rows(2, 4, w, h).cells, "row 3", R.rows(3, 3, w, h).cells),
             ("quadrant II", R.quadrant(2, w, h).cells, "(1, 8)", {(1, 8)}),
             ("the top half", R.half("north", w, h).cells, "column 0", R.columns(0, 0, w, h).cells),
             ("columns 5 to 7", R.columns(5, 7, w, h).cells, "column 6", R.columns(6, 6, w, h).cells),
             ("row 9", R.rows(9, 9, w, h).cells, "the last cell", {(9, 9)})]
    reader = LP.InstructionReader("rules")
    flown, read = [], 0
    for a, cells_a, b, cells_b in pairs:
        for f in EXCEPT_FORMS:
            for pre in ("", f"{TASK}, ", "Cover the field. "):
                text = pre + f.format(a=a, b=b)
                spec = _read(reader, text, w, h)
                if spec is None:
                    continue
                read += 1
                if (cells_a - cells_b) - spec.avoid_cells():
                    flown.append(f"{text!r}: {[d.describe() for d in spec.directives]}")
    assert not flown, flown[:5]
    assert read >= 150  # 193 of 198 read at 77fc756
