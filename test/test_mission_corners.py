"""Holds at a mission's turns (``mission.turns``, ``waypoint_mission(turn_hold_s=...)``): with a
hold time PX4 stops on an item before it turns. Off in the bridge (``TURN_HOLD_S`` 0): on PX4
SIH the stops made PX4 hover short of the items more often, with no fewer truth entries
(docs/px4_mission_mode.md)."""

from __future__ import annotations

import math

from skypilot.mavlink.mission import turns, waypoint_mission
from skypilot.mavlink.px4 import MAV_CMD_NAV_WAYPOINT

LAT, LON = 47.397742, 8.545594
M = 1.0 / 111_320.0  # degrees of latitude a metre (near enough for a 20 m field)


def _geo(points_m):
    """(east, north) metres to (lat, lon) near LAT, LON."""
    return [(LAT + n * M, LON + e * M / math.cos(math.radians(LAT))) for e, n in points_m]


def test_turns_are_the_points_where_the_path_changes_direction():
    # a row east, a corner north, a U back west, a repeated point, a last point
    path = _geo([(1, 1), (3, 1), (5, 1), (5, 3), (3, 3), (3, 3), (1, 3), (1, 5)])
    assert turns(path) == {2, 3, 6}
    assert turns(path[:3]) == set()  # a straight row has none; the ends are not turns
    assert turns(_geo([(1, 1), (3, 1.1), (5, 1.2)])) == set()  # 3 degrees: straight on


def test_every_turn_item_holds_so_px4_stops_on_it_and_straight_items_fly_through():
    path = _geo([(1, 1), (3, 1), (5, 1), (5, 3), (3, 3)])
    items = waypoint_mission(path, 0.8, 0.3, speed_m_s=2.0, turn_hold_s=0.5)
    wps = [it for it in items if it.command == MAV_CMD_NAV_WAYPOINT]
    assert [it.param1 for it in wps] == [0.0, 0.0, 0.5, 0.5, 0.0]
    # a longer hold everywhere stays; without turn holds nothing changes
    assert {it.param1 for it in waypoint_mission(path, 0.8, 0.3, hold_s=1.0, turn_hold_s=0.5)} == {1.0}
    assert {it.param1 for it in waypoint_mission(path, 0.8, 0.3)} == {0.0}
