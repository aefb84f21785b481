"""The waypoint <-> mission item numbering (mission_numbers.MissionNumbers)."""

from __future__ import annotations

import pytest

from skypilot.mavlink.mission import MissionItem, MissionProgress, waypoint_mission
from skypilot.mavlink.mission_numbers import MissionNumbers
from skypilot.mavlink.px4 import MAV_CMD_DO_CHANGE_SPEED, MAV_CMD_NAV_WAYPOINT

POINTS = [(47.0, 8.0), (47.0, 8.00003), (47.0, 8.00006)]


def test_the_bridges_layout_numbers_waypoint_k_as_item_k_plus_one():
    items = waypoint_mission(POINTS, 3.0, 0.3, speed_m_s=2.0)
    numbers = MissionNumbers.of(items)
    assert numbers.waypoint_seqs == (1, 2, 3) and numbers.total == 4
    assert [numbers.waypoint(s) for s in range(5)] == [None, 0, 1, 2, None]
    assert numbers.seq(2) == 3 and numbers.start_seq(0) == 0 and numbers.start_seq(2) == 3
    assert numbers.after(2) == 3 and numbers.after(3) is None and numbers.is_last(3)
    with pytest.raises(IndexError):
        numbers.seq(3)


def test_a_speed_item_in_mid_mission_shifts_the_later_waypoints_only():
    wp = MAV_CMD_NAV_WAYPOINT
    cmds = [MAV_CMD_DO_CHANGE_SPEED, wp, wp, MAV_CMD_DO_CHANGE_SPEED, wp, MAV_CMD_DO_CHANGE_SPEED, wp]
    numbers = MissionNumbers.of([MissionItem(seq=i, command=c) for i, c in enumerate(cmds)])
    assert numbers.waypoint_seqs == (1, 2, 4, 6)
    assert numbers.waypoint(3) is None and numbers.waypoint(4) == 2 and numbers.waypoint(6) == 3
    assert numbers.start_seq(2) == 3  # set current there: the speed item runs first
    assert numbers.after(2) == 3


def test_progress_counts_waypoints_not_items():
    wp = MAV_CMD_NAV_WAYPOINT
    cmds = [MAV_CMD_DO_CHANGE_SPEED, wp, wp, MAV_CMD_DO_CHANGE_SPEED, wp]
    numbers = MissionNumbers.of([MissionItem(seq=i, command=c) for i, c in enumerate(cmds)])
    progress = MissionProgress()
    progress.reset(5, numbers.seq(1), numbers)
    progress.reached.update({0, 1, 2, 3})
    assert progress.reached_waypoints == {0, 1} and progress.cells_reached == 1
    progress.current = 3
    assert progress.current_waypoint is None
    progress.current = 4
    assert progress.current_waypoint == 2


def test_bad_numberings_are_refused():
    with pytest.raises(ValueError, match="not increasing"):
        MissionNumbers((2, 1), 3)
    with pytest.raises(ValueError, match="not increasing"):
        MissionNumbers((0, 3), 3)
    with pytest.raises(ValueError, match="one or the other"):
        waypoint_mission(POINTS, 3.0, 0.3, current_seq=1, current_waypoint=0)


def test_current_waypoint_marks_the_nav_item():
    items = waypoint_mission(POINTS, 3.0, 0.3, speed_m_s=2.0, current_waypoint=1)
    assert [it.current for it in items] == [0, 0, 1, 0]
    assert items == waypoint_mission(POINTS, 3.0, 0.3, speed_m_s=2.0, current_seq=2)
