"""A start on the ground waits for the autopilot's position estimate to settle (issue 21).

PX4 SIH streams a local position from boot that walks off by metres to hundreds of metres until
its estimator fuses a horizontal position, then converges for 5-8 s while arming is already
allowed (docs/px4.md). A start cell checked, or an offboard plan anchored, on that estimate is
wrong (two demo runs on PX4 were refused at start: "not in a cell of the field"). The simulator
walks off and converges the same way (``horizontal_error_ne``); the vehicle stands at the centre
of cell (0, 0) throughout.
"""

from __future__ import annotations

import math
import threading
import time
import types
from collections.abc import Iterator
from contextlib import contextmanager

from test_mavlink_support import EXACT_HEIGHT, RANGE_HEIGHT, start_bridge, start_sim, wait_until

from skypilot.mavlink import BridgeConfig
from skypilot.mavlink.bridge_takeoff import BridgeFlightStart
from skypilot.mavlink.estimate import EstimateWatch, SettleConfig, horizontal_aiding
from skypilot.sim.sim_estimator import FLAGS_AIDED, FLAGS_STARTING

FIELD = {"field_width": 6, "field_height": 6, "origin": (-1.0, -1.0)}  # home: cell (0, 0)'s centre


def _px4_like_sim(**kw):
    return start_sim(**EXACT_HEIGHT, params=RANGE_HEIGHT, estimator_startup_s=4.0,
                     position_wander_m=40.0, position_settle_error_m=3.0, position_settle_s=3.0, **kw)


@contextmanager
def _bridge_on_a_px4_like_sim(link_mode: str) -> Iterator[tuple]:
    sim = _px4_like_sim()
    # offboard_edge_inset_m 0: the walk stops on the plan's points (the end is checked at its centre)
    bridge = start_bridge(sim, link_mode, limits={**FIELD, "max_speed_m_s": 3.0},
                          param_check="off", arm_timeout_s=20.0, offboard_edge_inset_m=0.0)
    try:
        yield sim, bridge
    finally:
        bridge.close()
        sim.stop()


def test_px4s_estimator_flags_before_and_after_a_horizontal_position():
    assert not horizontal_aiding(FLAGS_STARTING)   # 0x00e4 as PX4 SIH sent it until ~21 s
    assert horizontal_aiding(FLAGS_AIDED)          # 0x037f after
    assert not horizontal_aiding(FLAGS_AIDED | 0x80)  # constant-position mode is no position


def test_settled_needs_a_still_estimate_over_the_whole_window():
    w = EstimateWatch(SettleConfig(window_s=2.0, tolerance_m=0.25))
    assert not w.valid() and not w.settled(now=0.0)  # no samples, no ESTIMATOR_STATUS yet: unknown
    w.on_estimator_status(FLAGS_STARTING, now=0.0)
    assert not w.valid()
    w.on_estimator_status(FLAGS_AIDED, now=1.0)
    for i in range(31):  # converging 1 m over 3 s: never still enough
        w.on_position(1.0 - i / 30, 0.0, now=1.0 + i * 0.1)
    assert w.valid() and not w.settled(now=4.0)
    for i in range(31):  # then standing within 5 cm for 3 s
        w.on_position(0.02 * (-1) ** i, 0.0, now=4.1 + i * 0.1)
    assert w.settled(now=7.1) and w.spread_m(now=7.1) <= 0.05
    w.on_estimator_status(FLAGS_STARTING, now=7.2)  # a lost position starts over
    assert not w.valid() and not w.settled(now=7.2)


def test_sim_walks_off_before_the_estimator_is_ready_and_converges_after():
    sim = _px4_like_sim()
    try:
        assert wait_until(lambda: math.hypot(*sim.horizontal_error_ne()) > 5.0, 6.0)
        assert not sim.estimator_ready()
        assert wait_until(sim.estimator_ready, 6.0)
        assert wait_until(lambda: math.hypot(*sim.horizontal_error_ne()) < 0.1, 6.0)
    finally:
        sim.stop()


def test_offboard_start_before_the_estimate_settles_waits_and_flies_from_the_true_cell():
    with _bridge_on_a_px4_like_sim("offboard") as (sim, bridge):
        # the estimate has walked off the field: no position is given for it
        assert wait_until(lambda: math.hypot(*sim.horizontal_error_ne()) > 3.0, 6.0)
        assert not sim.estimator_ready() and bridge.position_enu() is None
        assert math.isnan(bridge.status().position_enu[0])
        assert bridge.submit_plan([(0, 0), (1, 0), (2, 0)]).ok
        out = bridge.start()  # waits for the estimate to settle, then anchors and arms
        assert out.ok, out.message
        assert "from cell (0, 0)" in out.message
        assert math.hypot(*sim.horizontal_error_ne()) < 0.5  # it had converged when anchored
        assert wait_until(lambda: bridge.status().cells_reached >= 3, 30.0), bridge.status()
        n, e, _ = sim.snapshot()["pos_ned"]
        assert math.hypot(e - 4.0, n - 0.0) < 0.7  # truly over cell (2, 0)'s centre


def test_mission_start_on_the_ground_checks_the_plan_against_the_settled_cell():
    with _bridge_on_a_px4_like_sim("mission") as (sim, bridge):
        # uploaded while PX4 had no horizontal position: nothing to anchor it on yet
        assert bridge.position_enu() is None
        assert bridge.submit_plan([(2, 0), (3, 0)]).ok  # two cells from where the vehicle stands
        out = bridge.start()  # waits for the estimate, then finds the vehicle in cell (0, 0)
        assert not out.ok and "replan needed" in out.message, out.message
        assert bridge.status().replan_needed and not sim.snapshot()["armed"]
        assert math.hypot(*sim.horizontal_error_ne()) < 0.5
        assert bridge.submit_plan([(0, 0), (1, 0)]).ok
        out = bridge.start()
        assert out.ok, out.message
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 30.0), bridge.status()


class _Starting(BridgeFlightStart):
    """The start's wait alone: an estimate that keeps moving, a vehicle PX4 armed whose HEARTBEAT
    saying so comes ``armed_after_s`` later."""

    def __init__(self, armed_after_s: float) -> None:
        self.config = BridgeConfig(arm_timeout_s=3.0)
        self.link = types.SimpleNamespace(connected=True)  # type: ignore[assignment]
        self._stops, self._armed = 0, False
        self.estimate = EstimateWatch()
        self.done = threading.Event()
        t0 = time.monotonic()
        threading.Timer(armed_after_s, lambda: setattr(self, "_armed", True)).start()
        threading.Thread(target=self._moving, args=(t0,), daemon=True).start()

    def _moving(self, t0: float) -> None:
        """Positions 0.1 m apart every 0.05 s (2 m/s): never settled."""
        i = 0
        while not self.done.wait(0.0):
            self.estimate.on_position(0.1 * i, 0.0, now=t0 + 0.05 * i)
            i += 1
            time.sleep(0.05)


def test_a_start_waiting_for_the_estimate_goes_on_once_the_vehicle_is_armed():
    # PX4 SIH s16 m5: the executive's start came right after its take-off, before PX4's HEARTBEAT
    # said armed; the start then waited for the (now moving) estimate to settle for 25 s while
    # the vehicle hovered over the start corner, until PX4 lost its position there
    start = _Starting(armed_after_s=0.3)
    try:
        assert start._wait_estimate(since=0) == ""  # the old bridge: "... has not settled after 3 s"
        assert start._armed
    finally:
        start.done.set()
