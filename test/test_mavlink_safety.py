"""Safety rules as pure functions: whole-plan checks, breach reaction, setpoint speed limit,
and the PX4 parameter check."""

import math

import pytest

from skypilot.errors import RefusedInputError
from skypilot.mavlink.params import check_safety_params, decode_param_value
from skypilot.mavlink.safety import (BreachMonitor, SafetyLimits, anchor_legs, check_cells,
                                     check_points, limit_step, reanchor_check, vehicle_cell)

LIM = SafetyLimits()  # 10 x 10 cells of 2 m, margin 0.5 m, 0.5..3 m


def test_full_field_lawnmower_is_accepted():
    cells = [(x if y % 2 == 0 else 9 - x, y) for y in range(10) for x in range(10)]
    assert check_cells(LIM, cells, 0.8).ok


@pytest.mark.parametrize("bad", [(-1, 0), (10, 0), (0, 10), (0, -1)])
def test_any_cell_outside_rejects_the_whole_plan_and_names_it(bad):
    cells = [(0, 0), (1, 0), (2, 0)]
    plan = cells + [bad]
    check = check_cells(LIM, plan, 0.8)
    assert not check.ok and f"({bad[0]}, {bad[1]})" in check.message


def test_margin_applies_to_cell_centres_on_a_finer_grid():
    # 1 m cells: the edge cell's centre is 0.5 m in, exactly on the margin (ok); a 0.6 m margin rejects it
    fine = SafetyLimits(field_width=20, field_height=20, resolution=1.0)
    assert check_cells(fine, [(0, 0)], 0.8).ok
    stricter = SafetyLimits(field_width=20, field_height=20, resolution=1.0, plan_margin_m=0.6)
    assert not check_cells(stricter, [(0, 0)], 0.8).ok


def test_jumps_altitude_count_and_emptiness():
    assert "jump" in check_cells(LIM, [(0, 0), (2, 0)], 0.8).message
    assert "jump" in check_cells(LIM, [(0, 0), (1, 1)], 0.8).message  # diagonal is not 4-connected
    assert "altitude" in check_cells(LIM, [(0, 0)], 3.5).message
    assert "altitude" in check_cells(LIM, [(0, 0)], 0.2).message
    assert "altitude" in check_cells(LIM, [(0, 0)], math.nan).message
    assert "empty" in check_cells(LIM, [], 0.8).message
    long_plan = [(0, 0), (1, 0)] * 251
    assert "more than 500" in check_cells(LIM, long_plan, 0.8).message


def test_jump_names_the_step_as_the_planner_validator_does():
    # step 1 is the vehicle's cell -> cells[0]; cells[5] -> cells[6] is step 7
    cells = [(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (4, 2), (5, 2)]
    check = check_cells(LIM, cells, 0.8)
    assert not check.ok and check.problems == ("step 7 jumps from (2, 2) to (4, 2)",)
    assert check_cells(LIM, [(0, 0), (0, 0), (1, 0)], 0.8).ok  # a repeat flies nowhere


def test_reanchor_check_accepts_the_vehicle_cell_and_its_four_neighbours_only():
    v = (2, 2)
    for first in [(2, 2), (3, 2), (1, 2), (2, 3), (2, 1)]:
        assert reanchor_check([first, (9, 9)], v) is None, first  # only the first cell matters
    for first in [(3, 3), (1, 1), (4, 2), (2, 0), (3, 4)]:
        why = reanchor_check([first], v)
        assert why == (f"plan starts at ({first[0]}, {first[1]}), not at or next to the "
                       "vehicle's cell (2, 2)"), why
    assert reanchor_check([], v) == "plan is empty"


def test_vehicle_cell_from_position_and_outside_the_field():
    assert vehicle_cell(LIM, 5.9, 1.0) == (2, 0)
    assert vehicle_cell(LIM, 6.0, 1.0) == (3, 0)  # on a border: the cell east of it
    assert vehicle_cell(LIM, 0.0, 0.0) == (0, 0) and vehicle_cell(LIM, -0.005, 20.0) == (0, 9)
    assert vehicle_cell(LIM, -0.5, 1.0) is None and vehicle_cell(LIM, 5.0, 20.5) is None
    assert vehicle_cell(LIM, math.nan, 1.0) is None
    shifted = SafetyLimits(origin=(-10.0, 4.0), resolution=1.0)
    assert vehicle_cell(shifted, -9.5, 4.2) == (0, 0)


def test_anchor_legs_are_axis_aligned_inside_the_cell():
    # mid-leg east along the row centre: straight back (no corner)
    assert anchor_legs((5.8, 1.0), (5.0, 1.0)) == [(5.0, 1.0)]
    # off both axes: the smaller offset first, then the larger, ending on the centre
    assert anchor_legs((5.8, 1.3), (5.0, 1.0)) == [(5.8, 1.0), (5.0, 1.0)]
    assert anchor_legs((5.1, 0.2), (5.0, 1.0)) == [(5.0, 0.2), (5.0, 1.0)]
    assert anchor_legs((5.0, 1.0), (5.0, 1.0)) == [(5.0, 1.0)]
    for start in [(4.01, 0.01), (5.99, 1.99), (4.5, 1.7), (5.0004, 1.5)]:
        legs = anchor_legs(start, (5.0, 1.0))
        at = start
        for p in legs:
            assert min(abs(p[0] - at[0]), abs(p[1] - at[1])) < 1e-3  # axis-aligned
            assert 4.0 <= p[0] <= 6.0 and 0.0 <= p[1] <= 2.0      # inside cell (2, 0)
            at = p
        assert legs[-1] == (5.0, 1.0)


def test_points_check_rejects_nan_and_outside():
    assert check_points(LIM, [(5.0, 5.0)], 0.8).ok
    assert not check_points(LIM, [(math.nan, 5.0)], 0.8).ok
    assert not check_points(LIM, [(19.8, 5.0)], 0.8).ok  # inside the field but inside the margin
    assert not check_points(LIM, [(25.0, 5.0)], 0.8).ok


def test_breach_holds_at_once_and_lands_if_it_persists():
    mon = BreachMonitor(SafetyLimits(land_after_breach_s=5.0))
    assert mon.update(10.0, 10.0, 0.8, now=0.0) is None
    assert mon.update(20.5, 10.0, 0.8, now=1.0) is None  # within the 1 m breach margin
    assert mon.update(21.5, 10.0, 0.8, now=2.0) == "hold"
    assert mon.update(21.6, 10.0, 0.8, now=4.0) is None
    assert mon.update(21.6, 10.0, 0.8, now=7.5) == "land"
    assert mon.update(21.6, 10.0, 0.8, now=9.0) is None  # land ordered once
    assert mon.update(10.0, 10.0, 0.8, now=10.0) is None and mon.breach_since is None
    assert mon.update(10.0, 10.0, 3.5, now=11.0) == "hold" and "altitude" in mon.reason


def test_limit_step_caps_setpoint_motion():
    assert limit_step((0, 0, 0), (10, 0, 0), 0.05) == pytest.approx((0.05, 0, 0))
    assert limit_step((0, 0, 0), (0.01, 0, 0), 0.05) == (0.01, 0, 0)
    s = limit_step((0, 0, 0), (3, 4, 0), 1.0)
    assert math.dist(s, (0, 0, 0)) == pytest.approx(1.0)


def test_safety_limits_validate():
    with pytest.raises(RefusedInputError):
        SafetyLimits(min_altitude_m=3.0, max_altitude_m=1.0).validate()
    with pytest.raises(RefusedInputError):
        SafetyLimits(max_speed_m_s=0).validate()


def test_param_check_and_int_decoding():
    import struct
    as_float = struct.unpack("<f", struct.pack("<i", 3))[0]
    assert decode_param_value(as_float, 6) == 3.0
    assert decode_param_value(0.75, 9) == 0.75
    good = {"COM_OF_LOSS_T": 1.0, "COM_OBL_RC_ACT": 5, "NAV_DLL_ACT": 0, "GF_ACTION": 2}
    assert check_safety_params(good) == []
    bad = check_safety_params({"COM_OF_LOSS_T": 0.0, "COM_OBL_RC_ACT": 6, "NAV_DLL_ACT": 0,
                               "GF_ACTION": 1})
    assert len(bad) == 3  # NAV_DLL_ACT 0 is right for a companion-only set-up (test_px4_params)
    assert len(check_safety_params({})) == 4  # unread = not verified
