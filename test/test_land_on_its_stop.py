"""A land starts ON its stop, not merely still near it (issue 21, session 22 S1).

PX4 SIH (test_offboard_flight_lands_and_disarms on GPS, docs/bridge.md "session 22 (S1)"): told to
stop on the plan's end (7, 5) for the land, PX4 held the vehicle still 0.56 m off it for 6 s (its
velocity estimate 0.48 m/s off the vehicle's: a proportional position loop stands off by bias / P);
the bridge's stillness test passed and AUTO.LAND from there drifted 0.28 m on, 0.12 m into the
obstacle cell beside. The simulated PX4's ``hold_short_m`` fault is that standing offset."""

from __future__ import annotations

import logging
import math
import re

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.stopping import MAX_PULLS, ON_STOP_M, pull_beyond
from skypilot.sim.faults import FaultConfig

PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
PLAN = [(0, 0), (1, 0), (2, 0)]  # 4 m east along the south edge; its end (5, 1) m


def test_the_pull_moves_the_setpoint_by_the_standing_offset_within_the_cells_room():
    # held 0.5 m west of the stop: aim 0.5 m east of it
    assert pull_beyond((5.0, 1.0), (5.0, 1.0), (4.5, 1.0), 0.7) == pytest.approx((5.5, 1.0))
    # cumulative: still 0.2 m short after the first pull, the aim moves 0.2 m more
    assert pull_beyond((5.5, 1.0), (5.0, 1.0), (4.8, 1.0), 0.7) == pytest.approx((5.7, 1.0))
    # the offset gone (the vehicle now follows the aim exactly): back onto the stop
    assert pull_beyond((5.5, 1.0), (5.0, 1.0), (5.5, 1.0), 0.7) == pytest.approx((5.0, 1.0))
    # never beyond the room its cell leaves (a vehicle following it stays inside)
    x, y = pull_beyond((5.0, 1.0), (5.0, 1.0), (4.0, 0.0), 0.7)
    assert math.hypot(x - 5.0, y - 1.0) == pytest.approx(0.7)
    assert pull_beyond((5.0, 1.0), (5.0, 1.0), (4.0, 1.0), -1.0) == pytest.approx((5.0, 1.0))
    assert ON_STOP_M < 0.3 and MAX_PULLS >= 1


def _fly_and_land(hold_short_m: float, caplog):
    sim = start_sim(FaultConfig(hold_short_m=hold_short_m), max_speed_m_s=4.0, max_climb_m_s=10.0,
                    **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0})
    try:
        assert bridge.submit_plan(PLAN).ok
        assert bridge.start().ok
        # the operator's land right as the last cell is counted (the PX4 test's _fly and land())
        assert wait_until(lambda: bridge.status().cells_reached >= len(PLAN), 40.0), bridge.status()
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
            out = bridge.land()
        assert out.ok, out.message
        assert wait_until(lambda: not sim.snapshot()["armed"], 30.0), sim.snapshot()
        n, e, _ = sim.snapshot()["truth_ned"]
        return bridge._frame.local_ned_to_enu(n, e, 0.0)
    finally:
        bridge.close()
        sim.stop()


def test_a_vehicle_held_off_its_stop_is_pulled_onto_it_before_px4s_land(caplog):
    # held 0.5 m short (inside the 0.6 m settle radius: the plan's end counts as reached); the
    # old bridge landed there, 0.5 m off the stop (still was all it asked)
    x, y, _ = _fly_and_land(0.5, caplog)
    assert math.hypot(x - 5.0, y - 1.0) <= ON_STOP_M, (x, y)  # came down on its stop
    assert re.search(r"still 0\.(4[5-9]|5\d) m off its stop .* pulled 0\.(4[5-9]|5\d) m beyond the stop",
                     caplog.text), caplog.text
    assert "land: the vehicle is still after" in caplog.text


def test_a_vehicle_on_its_stop_lands_without_a_pull(caplog):
    x, y, _ = _fly_and_land(0.0, caplog)
    assert math.hypot(x - 5.0, y - 1.0) <= 0.1, (x, y)
    assert "pulled" not in caplog.text
