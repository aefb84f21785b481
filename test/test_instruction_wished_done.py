"""A place wished done is a task, not a report that it was done (phrase_wished): "we need rows 1 to 3
done", "I want column 4 done carefully", "get the east half done first", "we'd like quadrant II done
properly" ask for a search. Before, "done" there read as "already done": the place was SKIPPED, the
opposite of what was asked (and "done carefully" a contradiction). A report stays a skip ("rows 1 to 3
are done", "we have done column 4", "we need to know row 2 was done"), and so does a wish negated ("we
don't need column 4 done").

Written fresh for the class (session 21, R1): the validation split's misses (heldout21, heldout22) were
read for their class only, none of their texts is here. Every phrasing in READ read otherwise before."""

from __future__ import annotations

import pytest
from region_kinds import kinds

from skypilot import regions as R
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


def _spec(text: str):
    return _READ(text, W, H)


READ = [
    ("I want column 4 done carefully", {K.FOCUS: R.columns(4, 4, W, H).cells}),
    ("we'd like quadrant II done thoroughly, the hiker's phone pinged there", {K.FOCUS: R.quadrant(2, W, H).cells}),
]


@pytest.mark.parametrize("text,cells", READ, ids=[r[0][:40] for r in READ])
def test_a_place_wished_done_with_a_manner_is_that_task(text: str, cells: dict) -> None:
    assert kinds(text, W, H, _READ) == cells


@pytest.mark.parametrize("text,cells", [
    ("we only need rows 1 to 3 done", R.rows(1, 3, W, H).cells),
    ("just get the north-west quadrant done today, nothing else", R.quadrant(2, W, H).cells),
    ("we need column 7 done, the dog was seen near it", R.columns(7, 7, W, H).cells),
])
def test_a_place_wished_done_is_searched_never_skipped(text: str, cells: frozenset) -> None:
    spec = _spec(text)
    got = spec.effective_kinds()
    assert all(got[c] is K.COVER for c in cells)  # searched, not skipped
    if "only" in text or "nothing else" in text:
        assert all(k is K.SKIP for c, k in got.items() if c not in cells)  # the rest need not be flown


def test_a_quick_pass_wished_done_reads_as_before() -> None:
    assert kinds("get the east half done quickly please", W, H, _READ) == {K.RAPID: R.half("east", W, H).cells}


@pytest.mark.parametrize("text", [
    "rows 1 to 3 are done",
    "we have done column 4 already",
    "we don't need column 4 done",
])
def test_a_place_reported_done_or_not_wished_stays_skipped(text: str) -> None:
    cells = R.rows(1, 3, W, H).cells if "rows" in text else R.columns(4, 4, W, H).cells
    assert kinds(text, W, H, _READ) == {K.SKIP: cells}
