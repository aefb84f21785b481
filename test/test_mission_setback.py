"""Mission mode: a right-angle turn after a long leg moves back along it where the room beyond the
turn is short (``mission_setback``, issue 21). On PX4 SIH the demo's first turn, (19, 1) after the
16 m row 0 beside the east edge, carried the vehicle 0.15-1.02 m past the new leg's line in every
mission (s20 m1-m8; m1 0.03 m outside the field): PX4's velocity integrator, wound up against SIH's
drag on the long leg, pushes on through the turn. The simulated PX4's controller is ideal (no
integrator), so what is tested here is the mission's geometry and that it still flies."""

from __future__ import annotations

import math

import pytest
from test_mavlink_support import ready_sim, start_bridge, wait_until

from skypilot.mavlink.mission_setback import LONG_LEG_M, room_beyond, set_back_turns
from skypilot.mavlink.mission_turns import acceptance_radii

FIELD = {(x, y) for x in range(10) for y in range(10)}  # the sample field's 20 m x 20 m, 2 m cells


def centres(cells):
    return [(2.0 * x + 1.0, 2.0 * y + 1.0) for x, y in cells]


def test_the_demo_first_turn_moves_back_from_the_east_edge():
    # the demo's start: (1, 0) east along row 0 to (9, 0) (16 m), north to (9, 4), west to (8, 4)
    pts = centres([(1, 0), (9, 0), (9, 4), (8, 4)])
    out = set_back_turns(pts, FIELD, 2.0)
    # 1.3 m expected past the line + 0.2 m margin, 1.0 m of room to the edge: 0.5 m back along the row,
    # as far as it may go (0.3 m radius + 0.2 m margin inside its cell)
    assert out[1] == pytest.approx((18.5, 1.0))
    # (9, 4) after an 8 m leg (not a long one; free cells beyond it too): nothing moves; nor do the
    # first and the last points
    assert out[0] == pts[0] and out[2] == pts[2] and out[3] == pts[3]
    # the radius there follows the item's new place: 0.5 m to its cell's west edge, less 0.2
    radii = acceptance_radii(out, 0.3, 0.8, 2.0)
    assert radii[1] == pytest.approx(0.3)
    # PX4 taking it 0.3 m early is no farther off the next leg than that leg's radius (on track)
    assert radii[2] >= radii[1]


def test_only_where_the_room_beyond_is_short():
    long_row = [(1, 0), (9, 0), (9, 4)]
    # the cell beyond the turn is free (the row ends one short of the edge): 3 m of room, no move
    inner = centres([(1, 0), (8, 0), (8, 4)])
    assert set_back_turns(inner, FIELD, 2.0) == inner
    # beyond it an obstacle or a no-fly cell (not among the free cells): as at the edge
    blocked = centres([(1, 0), (8, 0), (8, 4)])
    assert set_back_turns(blocked, FIELD - {(9, 0)}, 2.0)[1] == pytest.approx((16.5, 1.0))
    # a short leg to the same edge keeps its place (0.6 + 0.2 m fits 1 m)
    short = centres([(7, 0), (9, 0), (9, 4)])
    assert set_back_turns(short, FIELD, 2.0) == short
    # a leg just under the long length keeps it; at the length it moves
    assert math.dist(*centres(long_row[:2])) >= LONG_LEG_M
    under = [(19.0 - (LONG_LEG_M - 0.5), 1.0), (19.0, 1.0), (19.0, 9.0)]
    assert set_back_turns(under, FIELD, 2.0) == under
    # straight on and reversals never move
    straight = centres([(1, 0), (5, 0), (9, 0)])
    assert set_back_turns(straight, FIELD, 2.0) == straight
    reversal = centres([(1, 0), (9, 0), (8, 0)])
    assert set_back_turns(reversal, FIELD, 2.0) == reversal


def test_the_move_is_bounded_inside_the_turn_cell():
    # a 4 m grid: 2 m of room to the edge (no move needed) ...
    assert set_back_turns([(2.0, 2.0), (38.0, 2.0), (38.0, 18.0)], {(x, 0) for x in range(10)}, 4.0)[1] == (38.0, 2.0)
    # ... a corner 0.6 m from its cell's east edge (the field's): 1.5 - 0.6 = 0.9 m back (1.4 - 0.5 allowed)
    out = set_back_turns([(3.4, 1.0), (19.4, 1.0), (19.4, 9.0)], FIELD, 2.0)
    assert out[1] == pytest.approx((19.4 - 0.9, 1.0))
    # on a 1 m grid a centre is 0.5 m from its cell's edges: it wants 1.5 - 0.5 = 1.0 m but may go
    # back only so far that it stays base + margin inside its cell: 0 with base 0.3, 0.2 with base 0.1
    small = [(0.5, 0.5), (15.5, 0.5), (15.5, 5.5)]
    grid = {(x, y) for x in range(16) for y in range(16)}
    assert set_back_turns(small, grid, 1.0) == small
    assert set_back_turns(small, grid, 1.0, base_m=0.1)[1] == pytest.approx((15.3, 0.5))


def test_room_beyond_counts_free_cells_up_to_three():
    assert room_beyond((19.0, 1.0), (1.0, 0.0), FIELD, 2.0) == pytest.approx(1.0)
    assert room_beyond((17.0, 1.0), (1.0, 0.0), FIELD, 2.0) == pytest.approx(3.0)
    assert room_beyond((1.0, 1.0), (1.0, 0.0), FIELD, 2.0) == pytest.approx(7.0)  # 1 + 3 cells
    assert room_beyond((1.0, 1.0), (-1.0, 0.0), FIELD, 2.0) == pytest.approx(1.0)
    assert room_beyond((5.0, 18.6), (0.0, 1.0), FIELD, 2.0) == pytest.approx(1.4)


# a 16 m row along the south edge of the plan, then north beside cells the plan does not cover
LONG_ROW = [(x, 0) for x in range(9)] + [(8, 1), (8, 2), (8, 3), (7, 3)]


def test_the_bridge_uploads_the_turn_set_back_and_the_plan_flies_to_its_end():
    sim = ready_sim(max_speed_m_s=4.0, max_climb_m_s=2.0)
    bridge = start_bridge(sim, "mission", param_check="off", altitude_m=1.0, height_policy="off",
                          limits={"max_speed_m_s": 2.0}, offboard_warmup_s=1.0)
    outside: list[tuple[float, float]] = []
    try:
        assert bridge.submit_plan(LONG_ROW).ok
        frame = bridge._frame.field
        items = [it for it in sim.snapshot()["mission"] if it.command == 16]  # NAV_WAYPOINT
        places = [frame.geo_to_enu(it.x / 1e7, it.y / 1e7) for it in items]
        corner = min(places, key=lambda p: math.dist(p, (17.0, 1.0)))
        # (8, 0): the cell beyond, (9, 0), is not the plan's: 0.5 m back along the row, in its cell
        assert corner == pytest.approx((16.5, 1.0), abs=0.02), places
        assert frame.enu_to_cell(*corner) == (8, 0)
        # the plan's own points stay the cells' centres
        assert (17.0, 1.0) in [tuple(round(v, 6) for v in p) for p in bridge._plan]
        assert bridge.start().ok

        def watch() -> bool:
            n, e, _ = sim.snapshot()["truth_ned"]
            if frame.enu_to_cell(e, n) not in LONG_ROW and sim.snapshot()["pos_ned"][2] < -0.5:
                outside.append((e, n))
            return bool(sim.snapshot()["mission_done"])
        assert wait_until(watch, 40.0), bridge.status()
        assert not outside, outside[:5]
        assert bridge.status().cells_reached >= len(LONG_ROW) - 1
        assert sim.off_track_items == (), sim.off_track_items
    finally:
        bridge.close()
        sim.stop()
