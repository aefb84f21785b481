""""only" of a place makes a quick pass exclusive too (clause_only): "Only the north half, and quickly"
flies the north half alone, the rest skipped (before, the rest was searched as usual: only a search was
ever exclusive). "only" of the manner ("quick pass only", "only needs a brief pass") says nothing of the
rest. Written fresh for the class (session 19, R1), none is a held-out case; every READ case read the
rest as covered before."""

from __future__ import annotations

import pytest

from skypilot import regions as R
from skypilot.instruction.reader_factory import make_instruction_reader
from skypilot.mission import DirectiveKind as K

W = H = 12
_READ = make_instruction_reader("rules", "local")


def _read(text: str) -> tuple[frozenset, K]:
    """The rapid cells and the kind of every cell no directive names."""
    spec = _READ(text, W, H)
    rapid = frozenset(c for c, k in spec.effective_kinds().items() if k is K.RAPID)
    return rapid, spec.default_kind


EXCLUSIVE = [
    ("Only the north half, and quickly.", R.half("north", W, H).cells),
    ("only row 3 and row 7, fast please", R.rows(3, 3, W, H).cells | R.rows(7, 7, W, H).cells),
    ("Just the west half, quick pass.", R.half("west", W, H).cells),
    ("Fly over only quadrant II, at speed.", R.quadrant(2, W, H).cells),
    ("just columns 0 to 2, quickly, nothing more", R.columns(0, 2, W, H).cells),
    ("quadrant IV only, and make it a fast pass", R.quadrant(4, W, H).cells),
    ("only the bottom row, zip over it", R.rows(0, 0, W, H).cells),
]


@pytest.mark.parametrize("text,cells", EXCLUSIVE, ids=[r[0][:40] for r in EXCLUSIVE])
def test_only_at_the_place_of_a_quick_pass_skips_the_rest(text: str, cells: frozenset) -> None:
    assert _read(text) == (cells, K.SKIP)


MANNER = [
    ("Rows 10-11: rapid transit only, it's a car park.", R.rows(10, 11, W, H).cells),
    ("the SE quadrant gets a fast pass only", R.quadrant(4, W, H).cells),
    ("column 9 only needs a brief pass", R.columns(9, 9, W, H).cells),
    ("NE quadrant: quick look only.", R.quadrant(1, W, H).cells),
    ("only a quick pass over quadrant II please", R.quadrant(2, W, H).cells),
]


@pytest.mark.parametrize("text,cells", MANNER, ids=[r[0][:40] for r in MANNER])
def test_only_of_the_manner_leaves_the_rest_covered(text: str, cells: frozenset) -> None:
    assert _read(text) == (cells, K.COVER)
