"""Where the localizer's poses were good (mavlink/vision_cells.py): poor cells, the trail, and
the way back to a good cell before a land."""

from __future__ import annotations

from skypilot.mavlink.vision_cells import VisionCells


def flown(*cells: tuple[int, int], t0: float = 0.0, dt: float = 0.1) -> VisionCells:
    """Poses sent at 10 Hz, three in each cell, in order."""
    v, t = VisionCells(), t0
    for c in cells:
        for _ in range(3):
            v.sent(c, t)
            t += dt
    return v


def test_a_cell_is_poor_after_a_dropped_pose_or_a_gap_and_the_trail_is_the_cells_flown() -> None:
    v = flown((0, 3), (0, 2), (0, 1))
    assert v.poor == set() and v.trail == [(0, 3), (0, 2), (0, 1)]
    v.dropped((0, 1))
    assert v.poor == {(0, 1)}
    v.sent((0, 1), 10.0)  # 9 s after the last pose: a gap there
    v.sent((1, 0), 10.1)
    assert v.poor == {(0, 1)} and v.trail[-1] == (1, 0)
    v.sent((1, 0), 10.5)  # 0.4 s > gap_s 0.3
    assert (1, 0) in v.poor


def test_a_land_in_a_poor_cell_goes_back_to_the_nearest_good_one_along_the_trail() -> None:
    v = flown((0, 4), (0, 3), (0, 2), (0, 1))
    now = 1.2  # the last pose 0.1 s ago
    assert v.retreat_path((0, 1), now) == []  # good: land here
    v.dropped((0, 1))
    assert v.retreat_path((0, 1), now) == [(0, 2)]
    v.dropped((0, 2))
    assert v.retreat_path((0, 1), now) == [(0, 2), (0, 3)]


def test_no_pose_for_a_while_makes_the_cell_poor_at_the_land() -> None:
    v = flown((0, 2), (0, 1))
    assert v.retreat_path((0, 1), 0.6) == []
    assert v.retreat_path((0, 1), 2.0) == [(0, 2)]  # 1.5 s without a pose in (0, 1)


def test_no_retreat_off_the_trail_past_a_jump_or_beyond_max_cells() -> None:
    v = flown((0, 4), (0, 3), (0, 2), (0, 1))
    for c in ((0, 1), (0, 2), (0, 3)):
        v.dropped(c)
    assert v.retreat_path((0, 1), 1.2, max_cells=2) == []  # (0, 4) is three back
    assert v.retreat_path((0, 1), 1.2) == [(0, 2), (0, 3), (0, 4)]
    assert v.retreat_path((5, 5), 1.2) == []  # the vehicle is not where the last poses were
    jump = flown((3, 3), (0, 1))  # not edge-adjacent: no flown line between them
    jump.dropped((0, 1))
    assert jump.retreat_path((0, 1), 0.7) == []


def test_the_trail_is_bounded() -> None:
    v = VisionCells()
    for i in range(100):
        v.sent((i, 0), i * 0.1)
    assert len(v.trail) == 32 and v.trail[-1] == (99, 0)


def test_a_cell_where_no_pose_was_sent_retreats_to_the_cell_flown_from() -> None:
    v = flown((0, 3), (0, 2))
    v.dropped((0, 1))  # every pose in (0, 1) dropped: the trail ends in (0, 2)
    assert v.retreat_path((0, 1), 0.65) == [(0, 2)]
    assert v.retreat_path((1, 1), 0.65) == []  # beside no cell of the trail's end
