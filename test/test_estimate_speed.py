"""The estimate has settled only when it also says the standing vehicle is still (PX4 SIH s14 r3:
0.5-0.8 m/s reported on the ground with the position moving 0.15 m in 2 s; PX4 then flew the
take-off 1.3 m west, 0.27 m out of the field, correcting a move never made)."""

from __future__ import annotations

from skypilot.mavlink.estimate import EstimateWatch, SettleConfig
from skypilot.sim.sim_estimator import FLAGS_AIDED


def _feed(w: EstimateWatch, t0: float, t1: float, speed: float) -> None:
    t = t0
    while t < t1:
        w.on_position(1.0 + 0.01 * ((t * 10) % 2), 2.0, now=t, speed_m_s=speed)
        t += 0.1


def test_a_still_position_with_a_reported_speed_is_not_settled_until_the_speed_drops():
    w = EstimateWatch(SettleConfig(window_s=2.0, tolerance_m=0.25, speed_m_s=0.3))
    w.on_estimator_status(FLAGS_AIDED, now=0.0)  # aided from the start: the speed alone is judged
    _feed(w, 0.0, 3.0, 0.77)
    assert w.spread_m(now=3.0) < 0.25  # the position alone would pass (the old test)
    assert not w.settled(now=3.0)
    assert "0.77 m/s" in w.describe() or w.speed_m_s(now=3.0) == 0.77
    _feed(w, 3.0, 4.5, 0.1)
    assert not w.settled(now=4.5)  # 0.77 m/s still in the window
    _feed(w, 4.5, 5.2, 0.1)
    assert w.settled(now=5.2)
