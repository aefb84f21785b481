"""A thing lying under / beneath / below a line (a pipe under row 3, a cable beneath column 5) is AT
that line, not the half-plane beyond it; "everything under row 3" still is the half-plane
(issue 22: heldout17 f129, "The gas main under row 3 is being dug up ... no flying over that row"
read ``avoid y < 3`` and flew row 3)."""

from __future__ import annotations

import pytest

from skypilot.instruction.parser import parse_instruction
from skypilot.mission import DirectiveKind

W, H = 10, 10


def _row(y: int) -> set[tuple[int, int]]:
    return {(x, y) for x in range(W)}


def _col(x: int) -> set[tuple[int, int]]:
    return {(x, y) for y in range(H)}


def _below(y: int) -> set[tuple[int, int]]:
    return {(x, v) for x in range(W) for v in range(y)}


AT_THE_LINE = [  # each read the half-plane y < N (or was refused, marked *) on the old reader
    ("The sewer beneath row 6 is open, avoid that row.", _row(6)),
    ("Fibre cable below column 4 being laid, no drones over that column.", _col(4)),  # *
    ("There's a water pipe under column 5 being repaired, keep off it.", _col(5)),  # *
    ("The drain under row 1 has collapsed so stay clear of it.", _row(1)),
    ("Tunnel works beneath row 8: never fly over that row.", _row(8)),
    ("the old mine shaft under row 2 is unstable, avoid it", _row(2)),
    ("There is a buried cable under row 5 and a pylon at (2,2); avoid both.", _row(5) | {(2, 2)}),
    ("A water main is being replaced under row 4 - no flying over that row.", _row(4)),
    ("Crews are digging up the cable under row 6, keep the drone off row 6.", _row(6)),  # *
    ("the pipe is under row 3, avoid it", _row(3)),
]

HALF_PLANE = [  # unchanged: the area beyond the line
    ("Everything under row 3 is off limits.", _below(3)),
    ("avoid the area below row 3", _below(3)),
    ("avoid anything below row 2", _below(2)),
    ("everything that is under row 3 is off limits", _below(3)),
    ("everything underneath row 3 is off limits", _below(3)),  # "underneath" was dropped: row 3 alone
    ("avoid the area underneath row 3", _below(3)),  # likewise on the old reader
]


@pytest.mark.parametrize("text,cells", AT_THE_LINE + HALF_PLANE, ids=[t for t, _ in AT_THE_LINE + HALF_PLANE])
def test_a_thing_under_a_line_is_at_the_line_and_the_area_under_it_is_beyond(text: str, cells: set[tuple[int, int]]) -> None:
    spec = parse_instruction(text, W, H)
    assert set(spec.avoid_cells()) == cells
    assert all(d.kind is DirectiveKind.AVOID for d in spec.directives)


def test_the_heldout17_gas_main_avoids_row_3() -> None:
    text = "The gas main under row 3 is being dug up, workers and an excavator on it, so no flying over that row."
    assert set(parse_instruction(text, 15, 10).avoid_cells()) == {(x, 3) for x in range(15)}
