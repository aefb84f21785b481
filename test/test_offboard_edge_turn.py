"""At a turn where an overshoot leaves the plan's cells, the next run starts once the vehicle has
slowed along the old one (issue 21; PX4 SIH s21 o1: arrived within 0.3 m of such a stop at 1.6 m/s,
the next run's feed-forward took PX4's acceleration, the vehicle braked at ~1 m/s^2 and went 1.55 m
past the stop, 0.02 m into the obstacle beyond the corner; ``bridge_offboard_walk._SlowAlong``)."""

from __future__ import annotations

import math
import time

from test_mavlink_support import ready_sim, start_bridge, wait_until

from skypilot.mavlink.bridge_offboard_walk import EDGE_SLOW_WAIT_S, EDGE_TURN_SPEED_M_S, _SlowAlong

# the east edge of a 3 x 2 field beyond the corner (2, 0): an overshoot there leaves the field
FIELD = {"field_width": 3, "field_height": 2, "max_speed_m_s": 2.0}
PLAN = [(0, 0), (1, 0), (2, 0), (2, 1)]


def test_slow_along_waits_for_the_vehicle_to_slow_or_for_its_bound():
    slow = _SlowAlong((1.0, 1.0), (5.0, 1.0))
    # arriving at 1.6 m/s east: not yet, however long the window
    assert not any(slow.ready(0.05 * i, (4.7 + 0.08 * i, 1.0)) for i in range(8))
    # slowed to 0.2 m/s: ready once the window holds only the slow positions
    t = 0.4
    ready = [slow.ready(t + 0.05 * i, (5.3 + 0.01 * i, 1.0)) for i in range(12)]
    assert ready[-1] and not ready[0]
    # a vehicle that never slows (a biased estimate): ready at the bound, never stuck
    stuck = _SlowAlong((1.0, 1.0), (5.0, 1.0))
    assert not stuck.ready(0.0, (4.8, 1.0))
    assert stuck.ready(EDGE_SLOW_WAIT_S, (4.8 + 1.6 * EDGE_SLOW_WAIT_S, 1.0))


def test_the_next_run_at_an_edge_turn_starts_once_the_vehicle_has_slowed():
    # a guard on the simulated PX4, which brakes onto the setpoint's position as it goes (its
    # OFFBOARD has no velocity loop lagging behind a P term on the position: PX4's does): the old
    # walk passes here too, the PX4 case is _SlowAlong's test above and the flights (docs/px4.md)
    sim = ready_sim(max_speed_m_s=4.0)
    bridge = start_bridge(sim, "offboard", limits=FIELD, param_check="off", altitude_m=1.0)
    seen: list[tuple[float, float]] = []  # (the setpoint's north speed, the vehicle's east speed)
    try:
        assert bridge.submit_plan(PLAN).ok and bridge.start().ok, bridge.status().status_text
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and bridge.status().cells_reached < len(PLAN):
            vel = bridge.offboard._velocity if bridge.offboard.streaming else (0.0, 0.0, 0.0)
            seen.append((vel[0], sim.vel[1]))
            time.sleep(0.01)
        assert bridge.status().cells_reached == len(PLAN), bridge.status().status_text
        # the first tick of the run north: the vehicle no longer runs on east toward the edge
        first = next(v for v in seen if v[0] > 0.05)
        assert first[1] <= EDGE_TURN_SPEED_M_S + 0.25, (first, seen[-5:])
        assert wait_until(lambda: math.isfinite(bridge.status().position_enu[0]), 1.0)
    finally:
        bridge.close()
        sim.stop()
