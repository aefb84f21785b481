"""A land in flight comes from a stop inside a cell of the plan, and the clearance beyond each
stop knows what lies there (issue 21: PX4 SIH's AUTO.LAND from 1.6-1.8 m/s drifted 1.2-1.5 m
into obstacle cells and out of the field; docs/px4.md section 10)."""

from __future__ import annotations

import logging
import math
import types

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink import BridgeConfig
from skypilot.mavlink.bridge_landing import BridgeLanding
from skypilot.mavlink.legs import cells_beyond, inset_stop, overshoot_leaves, stop_margin
from skypilot.mavlink.offboard import OffboardConfig, stop_speed, walk
from skypilot.mavlink.still_window import StillWindow, WindowConfig
from skypilot.mavlink.stopping import StopCandidate, stop_choice

PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
ROW = [(x, 0) for x in range(10)]  # 18 m east along the field's south edge


def _cell(p) -> tuple[int, int]:
    return (math.floor(p[0] / 2.0), math.floor(p[1] / 2.0))


def test_the_stop_is_the_first_of_the_run_the_vehicle_can_still_make():
    run = [StopCandidate((x, 0.0), 0.7) for x in (3.0, 5.0, 7.0, 9.0)]
    # at 2 m/s from x 2.0 braking at 0.8 m/s^2 the vehicle needs 2.5 m: 5.0 is the first it makes
    # (sqrt(1.6 (3 + 0.7)) = 2.43 >= 2; 3.0: sqrt(1.6 (1 + 0.7)) = 1.65 < 2)
    assert stop_choice((2.0, 0.0), (2.5, 0.0), 2.0, run, 0.8) == 1
    assert stop_choice((2.0, 0.0), (2.5, 0.0), 0.5, run, 0.8) == 0  # slow: the nearest
    # a stop behind the setpoint is never chosen (the walk would turn back)
    assert stop_choice((2.0, 0.0), (3.5, 0.0), 0.5, run, 0.8) == 1
    # none it can make: the run's end (the walk's bound keeps it reachable); no bound: the first
    assert stop_choice((2.0, 0.0), (2.5, 0.0), 9.0, run, 0.8) == 3
    assert stop_choice((2.0, 0.0), (2.5, 0.0), 9.0, run, 0.0) == 0
    with pytest.raises(ValueError):
        stop_choice((0.0, 0.0), (0.0, 0.0), 1.0, [], 0.8)


def test_still_means_within_the_radius_of_the_mean_for_the_whole_window_and_slow_by_px4():
    test = StillWindow(WindowConfig(window_s=1.0, radius_m=0.05, speed_m_s=0.5))
    test.add(0.0, 0.0, 0.0)
    assert not test.still(0.0)  # not watched long enough
    test.add(0.5, 0.3, 0.0)
    test.add(1.0, 0.35, 0.0)
    assert not test.still(1.0)  # moving at 0.35 m/s
    test.add(1.5, 0.45, 0.0)
    test.add(2.6, 0.45, 0.0)
    assert test.still(2.6) and test.spread_m(2.6) < 0.05
    test.add(2.7, 0.45, 0.0, speed_m_s=0.8)  # PX4 says it moves (a stalled position stream?)
    assert not test.still(2.7) and test.speed_m_s(2.7) == 0.8


def test_the_clearance_is_larger_where_an_overshoot_leaves_the_plans_cells():
    plan = {(0, 0), (1, 0), (2, 0), (2, 1)}
    # east along row 0 to (1, 0): beyond it (2, 0), a plan cell: the small clearance
    assert cells_beyond((1.0, 1.0), (3.0, 1.0), 2.0) == [(2, 0)]
    assert stop_margin((1.0, 1.0), (3.0, 1.0), plan, 2.0, (0.0, 0.0), 0.3, 0.65) == pytest.approx(0.7)
    # east to (2, 0): beyond it (3, 0), none of the plan's (an obstacle, no-fly, outside?)
    assert stop_margin((3.0, 1.0), (5.0, 1.0), plan, 2.0, (0.0, 0.0), 0.3, 0.65) == pytest.approx(0.35)
    # north to (2, 1) and off the field's edge beyond (2, 2) is unknown too; south to (0, 0): outside
    assert stop_margin((5.0, 1.0), (5.0, 3.0), plan, 2.0, (0.0, 0.0), 0.3, 0.65) == pytest.approx(0.35)
    assert cells_beyond((1.0, 3.0), (1.0, 1.0), 2.0) == [(0, -1)]
    # a turn: east to (1, 1), then south along column 1; an overshoot east goes on beside the
    # next run (PX4 SIH r1: 0.9 m past such a corner, then 0.9 m east of the next run's line,
    # 0.06 m from the no-fly cell beside it): (2, 0) beside its first point is none of the plan's
    turn = {(0, 1), (1, 1), (2, 1), (1, 0)}
    assert stop_margin((1.0, 3.0), (3.0, 3.0), turn, 2.0, (0.0, 0.0), 0.3, 0.65) == pytest.approx(0.7)
    assert stop_margin((1.0, 3.0), (3.0, 3.0), turn, 2.0, (0.0, 0.0), 0.3, 0.65,
                       after=[(3.0, 1.0)]) == pytest.approx(0.35)
    assert stop_margin((1.0, 3.0), (3.0, 3.0), turn | {(2, 0)}, 2.0, (0.0, 0.0), 0.3, 0.65,
                       after=[(3.0, 1.0)]) == pytest.approx(0.7)
    assert overshoot_leaves((1.0, 3.0), (3.0, 3.0), turn, 2.0, after=[(3.0, 1.0)])
    assert not overshoot_leaves((1.0, 3.0), (3.0, 3.0), turn, 2.0)
    # 0 turns the larger clearance off; it never makes the margin larger than the plain one
    assert stop_margin((3.0, 1.0), (5.0, 1.0), plan, 2.0, (0.0, 0.0), 0.3, 0.0) == pytest.approx(0.7)
    assert stop_margin((3.0, 1.0), (5.0, 1.0), plan, 2.0, (0.0, 0.0), 0.5, 0.2) == pytest.approx(0.5)


def test_a_land_mid_run_stops_the_vehicle_in_a_plan_cell_before_px4s_land(caplog):
    # PX4 SIH: the executive's land at the mission's end came while the vehicle flew at 1.6-1.8
    # m/s, and AUTO.LAND carried it 1.2-1.5 m on (into obstacle cells, out of the field). The
    # simulated PX4 now does the same (land_brake_m_s2 1.0). The bridge stops the walk on the
    # first point of the run the vehicle can still make, waits until it is still, then lands.
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0})
    track = []
    try:
        assert bridge.submit_plan(ROW).ok
        assert bridge.start().ok
        assert wait_until(lambda: (bridge.position_enu() or (0.0,))[0] > 8.0, 30.0), bridge.position_enu()
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
            out = bridge.land()
        assert out.ok, out.message
        assert wait_until(lambda: track.append(sim.snapshot()["truth_ned"]) or not sim.snapshot()["armed"], 30.0)
        landing = [v for name, v in sim.mode_change_speeds if name == "AUTO.LAND"]
        assert landing and landing[0] < 0.2, landing  # the old bridge: ~2 m/s
        assert "land: stopping first at" in caplog.text
        assert "land: the vehicle is still after" in caplog.text
        frame = bridge._frame
        cells = [_cell(frame.local_ned_to_enu(*p)) for p in track]
        assert set(cells) <= set(ROW), sorted(set(cells) - set(ROW))  # it came down in the row
    finally:
        bridge.close()
        sim.stop()


def test_where_an_overshoot_leaves_the_plan_the_bound_allows_for_px4s_reaction():
    # PX4 SIH s14 r4: into a corner at the field's edge the vehicle went on at 2.2 m/s for about
    # 0.7 s after the walk began to brake and stopped 1.2 m past the corner, 0.23 m outside the
    # field (the bound allowed 0.35 m). With the reaction time the walk is, at every tick, slow
    # enough that a vehicle going on ``t`` at that speed, then braking at ``a``, stops in the margin
    cfg = OffboardConfig(max_speed_m_s=2.0, stop_decel_m_s2=0.8)
    a, t, margin = 0.8, 0.7, 0.35
    assert stop_speed(1.0, 0.35, a, t) * t + stop_speed(1.0, 0.35, a, t) ** 2 / (2 * a) == pytest.approx(1.35)
    assert stop_speed(1.0, 0.35, a, 0.0) == pytest.approx(math.sqrt(2 * a * 1.35))  # 0: as before
    sp, speed, worst = (0.0, 0.0, -0.8), 0.0, -math.inf
    for _ in range(2000):
        sp, vel = walk(sp, (18.0, 0.0, -0.8), speed, cfg, 0.02, margin, 0.0, t)
        speed = math.hypot(vel[0], vel[1])
        worst = max(worst, sp[0] + speed * t + speed * speed / (2 * a) - (18.0 + margin))
        if sp[0] == 18.0:
            break
    assert sp[0] == 18.0 and worst <= 2.0 * 0.02 + 1e-6, worst  # within a tick of travel
    # without it the walk came into the last metre at up to sqrt(2 a (1 + 0.35)) = 1.47 m/s:
    # going on 0.7 s at that speed first, the vehicle ends 1 m beyond the margin
    v = stop_speed(1.0, margin, a)
    assert v * t + v * v / (2 * a) - (1.0 + margin) > 1.0


def test_where_an_overshoot_leaves_the_plan_the_walk_stops_short_inside_the_cell():
    # PX4 SIH s14 r4 / r6: 1.2-1.3 m past an edge stop whose bound allowed 0.35 m (PX4's estimate
    # 0.4 m and 0.3-0.9 m/s off the truth): 0.23-0.33 m out of the field. The walk now stops
    # short of such a stop (inside its cell), so the room beyond grows by that much
    assert inset_stop((1.0, 1.0), (19.0, 1.0), 0.5) == pytest.approx((18.5, 1.0))
    assert inset_stop((1.0, 3.0), (1.0, 1.0), 0.5) == pytest.approx((1.0, 1.5))
    assert inset_stop((1.0, 1.0), (2.0, 1.0), 0.5) == pytest.approx((1.6, 1.0))  # 0.4 of a short run
    assert inset_stop((1.0, 1.0), (19.0, 1.0), 0.0) == (19.0, 1.0)


def test_the_bridge_flies_each_edge_stop_short_with_the_edge_clearance():
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    plan = [(0, 0), (1, 0), (2, 0), (2, 1), (1, 1), (1, 2)]  # east, north, west, north
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0})
    targets = []
    set_target = bridge.offboard.set_target

    def record(target, yaw=None, margin_m=0.0, **kw):
        e = bridge._frame.local_ned_to_enu(*target)
        targets.append(((round(e[0], 2), round(e[1], 2)), round(margin_m, 2), kw.get("reaction_s", 0.0)))
        set_target(target, yaw, margin_m, **kw)

    bridge.offboard.set_target = record
    try:
        assert bridge.submit_plan(plan).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached == len(plan), 30.0), bridge.status()
        stops = {t: (m, r) for t, m, r in targets}
        # (2, 0) at the east edge of the plan: 0.5 m short, with the edge clearance (no reaction)
        assert stops[(4.5, 1.0)] == (0.35, 0.0), targets
        # (2, 1): beyond it north (2, 2) and beside the next run (3, 1): none of the plan's
        assert stops[(5.0, 2.5)] == (0.35, 0.0), targets
        # (1, 1): beyond it west (0, 1) is none of the plan's either: short too
        assert stops[(3.5, 3.0)] == (0.35, 0.0), targets
        # the plan's end (1, 2): the edge clearance, but flown to (a plan's end is reached)
        assert stops[(3.0, 5.0)] == (0.35, 0.0), targets
    finally:
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("settle_s", [8.0, 0.0])
def test_at_the_plans_end_px4s_hold_comes_once_the_vehicle_is_still(settle_s, caplog):
    # PX4 SIH s14 r9: the plan's end counted as arrived within 0.3 m at 0.4 m/s, AUTO.LOITER then
    # braked on its own on a velocity estimate 0.6 m/s off and drifted 0.22 m out of the field.
    # The bridge now holds the last setpoint in OFFBOARD until the vehicle is still (settle_s 0:
    # the hold at once, as before). The simulated vehicle stops dead on its setpoint, so the
    # speed does not tell the two apart here: the wait's log line does (absent on the old bridge)
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", offboard_warmup_s=1.0,
                          limits={"max_speed_m_s": 2.0}, land_settle_s=settle_s)
    try:
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
            assert bridge.submit_plan(ROW[:4]).ok
            assert bridge.start().ok
            assert wait_until(lambda: "plan complete" in bridge.status().status_text, 30.0), bridge.status()
            assert wait_until(lambda: "AUTO.LOITER" in [m for m, _ in sim.mode_change_speeds], 10.0), \
                sim.mode_change_speeds
        hold = [v for name, v in sim.mode_change_speeds if name == "AUTO.LOITER"]
        if settle_s:
            assert "plan complete: the vehicle is still after" in caplog.text
            assert hold[-1] < 0.05, hold
        else:
            assert "plan complete: the vehicle is still" not in caplog.text
    finally:
        bridge.close()
        sim.stop()


class _Hovering(BridgeLanding):
    """The landing mixin alone: a vehicle whose positions come from ``path`` (one per poll)."""

    def __init__(self, path) -> None:
        self.config = BridgeConfig(land_settle_s=8.0)
        self.offboard = types.SimpleNamespace(streaming=False, setpoint=None)  # type: ignore[assignment]
        self.link = types.SimpleNamespace(connected=True)  # type: ignore[assignment]
        self.vision = types.SimpleNamespace(wanted=False)  # type: ignore[assignment]
        self._armed, self._landed_state, self._stops = True, 0, 0
        self._vel_ned = (0.0, 0.0, 0.0)
        self._path = iter(path)
        self._pos_ned = next(self._path)

    def step(self, _dt: float) -> None:
        self._pos_ned = next(self._path, self._pos_ned)


def test_the_wait_for_stillness_runs_on_the_clock_it_is_given(caplog):
    # a drifting vehicle (0.2 m a poll) is never still: the wait ends at land_settle_s of the
    # given clock (8 s in 161 polls of 0.05 s), not of the wall clock (the test takes no 8 s)
    t = [0.0]
    drifting = _Hovering([(0.2 * i, 0.0, -0.8) for i in range(1000)])

    def sleep(dt: float) -> None:
        t[0] += dt
        drifting.step(dt)

    with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
        drifting._wait_still(0.0, None, clock=lambda: t[0], sleep=sleep)
    assert t[0] == pytest.approx(8.0, abs=0.06)
    assert "land: not still after 8 s" in caplog.text
    t[0] = 0.0
    still = _Hovering([(1.0, 1.0, -0.8)])
    with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
        still._wait_still(0.0, None, clock=lambda: t[0], sleep=sleep)
    assert t[0] == pytest.approx(1.0, abs=0.06) and "the vehicle is still after 1.0 s" in caplog.text


def test_the_land_waits_while_px4_reports_speed_even_with_the_positions_still(caplog):
    # the same positions, PX4 saying 0.8 m/s all along: never still, the wait ends at 8 s
    t = [0.0]
    reported = _Hovering([(1.0, 1.0, -0.8)])
    reported._vel_ned = (0.8, 0.0, 0.0)

    def sleep(dt: float) -> None:
        t[0] += dt

    with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
        reported._wait_still(0.0, None, clock=lambda: t[0], sleep=sleep)
    assert t[0] == pytest.approx(8.0, abs=0.06) and "PX4 says 0.80 m/s" in caplog.text
