"""Until the autopilot's estimator has said anything (its first ESTIMATOR_STATUS), its position on
the ground is unknown, not valid (``estimate.EstimateWatch.valid``).

PX4 streams LOCAL_POSITION_NED from boot and ESTIMATOR_STATUS at 1 Hz, and its position walks off
by metres to hundreds of metres before its estimator fuses one (docs/px4.md section 3). The bridge
took the positions heard before the first ESTIMATOR_STATUS at their word (``not seen or aiding``):
a bridge connecting mid-start-up gave up to a second of a walking position as the vehicle's, and
against an autopilot that sends no ESTIMATOR_STATUS it anchored and flew on whatever it heard.
Session 19's test_bridge_vision_sim race was this window (docs/architecture.md, session 19 F1).
"""

from __future__ import annotations

import math

from test_mavlink_support import BOOTED, EXACT_GNSS, EXACT_HEIGHT, FAST, RANGE_HEIGHT, start_bridge, wait_until

from skypilot.mavlink.estimate import EstimateWatch, SettleConfig
from skypilot.sim.sim_config import SimConfig
from skypilot.sim.sim_estimator import FLAGS_AIDED
from skypilot.sim.vehicle import SimVehicle

ESTIMATOR_STATUS = 230  # the message id (the sim's stream table)
FIELD = {"field_width": 6, "field_height": 6, "origin": (-1.0, -1.0)}  # home: cell (0, 0)'s centre


def _still(w: EstimateWatch, t0: float, t1: float) -> None:
    t = t0
    while t < t1:
        w.on_position(1.0, 2.0, now=t)
        t += 0.1


def test_positions_before_any_estimator_status_are_unknown_however_still() -> None:
    w = EstimateWatch(SettleConfig(window_s=2.0, tolerance_m=0.25))
    _still(w, 0.0, 3.0)
    # the old watch: valid, and settled on the spread alone (3 s standing still)
    assert not w.valid() and not w.settled(now=3.0)
    assert "no ESTIMATOR_STATUS" in w.describe()
    w.on_estimator_status(FLAGS_AIDED, now=3.0)
    assert w.valid() and not w.settled(now=3.0)  # aided, but not yet for the window
    _still(w, 3.0, 5.1)
    assert w.settled(now=5.1)


def _sim_without_estimator_status() -> SimVehicle:
    """A booted simulated PX4 whose ESTIMATOR_STATUS stream is off from the start (PX4's stream
    not yet come round, or an autopilot that sends none); everything else as the bridge's tests fly."""
    sim = SimVehicle(SimConfig(url="udpin:127.0.0.1:0", params=RANGE_HEIGHT,
                               **{**FAST, **EXACT_GNSS, **EXACT_HEIGHT, **BOOTED}))
    sim.intervals[ESTIMATOR_STATUS] = None
    return sim.start()


def test_the_bridge_gives_no_position_until_the_estimator_speaks() -> None:
    sim = _sim_without_estimator_status()
    bridge = start_bridge(sim, "offboard", limits=FIELD, param_check="off")
    try:
        # LOCAL_POSITION_NED has come (50 Hz), ESTIMATOR_STATUS not: no position, NaN in the state
        assert wait_until(lambda: bridge._pos_ned is not None, 3.0)
        assert bridge.position_enu() is None, bridge.position_enu()
        assert math.isnan(bridge.status().position_enu[0])
        sim.intervals[ESTIMATOR_STATUS] = 1.0  # PX4's 1 Hz stream comes round: aided
        assert wait_until(lambda: bridge.position_enu() is not None, 3.0)
        x, y, _ = bridge.position_enu()
        assert math.hypot(x, y) < 0.1  # at home, where it stands (ENU from home)
    finally:
        bridge.close()
        sim.stop()


def test_a_start_against_an_autopilot_that_never_reports_its_estimator_is_refused_with_why() -> None:
    sim = _sim_without_estimator_status()
    # 4 s: positions over the whole settle window (2 s) have come, so the estimate can be judged
    bridge = start_bridge(sim, "offboard", limits=FIELD, param_check="off", arm_timeout_s=4.0)
    try:
        assert bridge.submit_plan([(0, 0), (1, 0)]).ok
        out = bridge.start()  # the old bridge: settled on the spread alone, armed and flew
        assert not out.ok, out.message
        assert "no ESTIMATOR_STATUS" in out.message, out.message
        assert not sim.snapshot()["armed"]
    finally:
        bridge.close()
        sim.stop()
