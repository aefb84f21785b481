"""The pure parts of the bridge's flight behaviour: the progress watchdog, straight runs, the
setpoint's walk and the altitude decision on a height source."""

from __future__ import annotations

import math

import pytest

from skypilot.mavlink.arrival import ArrivalConfig, ArrivalTest
from skypilot.mavlink.height import HeightSource, decide_altitude, range_height
from skypilot.mavlink.legs import passed, room_in_cell, run_end, turn_radius
from skypilot.mavlink.mission_guard import INSIDE, LEFT, OUTSIDE, LegGuard, outside_by
from skypilot.mavlink.mission_nudge import ADVANCE, NONE, MissionNudge, NudgeConfig
from skypilot.mavlink.offboard import OffboardConfig, lag_behind, stop_speed, walk
from skypilot.mavlink.watchdog import NO_PROGRESS, ON_GROUND, TOO_LOW, ProgressWatchdog, WatchdogConfig

T = (7.0, 1.0, 0.8)
IN_AIR, ON_GROUND_STATE = 2, 1


def dog(**kw) -> ProgressWatchdog:
    return ProgressWatchdog(WatchdogConfig(**{"timeout_s": 2.0, "landed_s": 0.5, **kw}), 0.35, 0.25)


def test_no_progress_for_the_timeout_is_a_stall_and_progress_or_a_new_target_is_not():
    w = dog()
    h = {"estimate": 0.8}
    assert w.update(0.0, T, (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is None
    assert w.update(1.9, T, (3.1, 1.0, 0.8), IN_AIR, h, 0.8) is None      # 0.1 m: not progress
    stall = w.update(2.1, T, (3.1, 1.0, 0.8), IN_AIR, h, 0.8)
    assert stall is not None and stall.kind == NO_PROGRESS and not stall.grounded
    assert "no progress toward (7.00, 1.00, 0.80) m for 2.1 s (3.90 m away)" == stall.message
    w = dog()
    for i in range(40):  # 0.5 m/s toward the target: progress all the way
        assert w.update(i * 0.1, T, (3.0 + 0.05 * i, 1.0, 0.8), IN_AIR, h, 0.8) is None
    w = dog()
    w.update(0.0, T, (3.0, 1.0, 0.8), IN_AIR, h, 0.8)
    assert w.update(1.9, (3.0, 3.0, 0.8), (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is None  # new target
    assert w.update(3.5, (3.0, 3.0, 0.8), (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is None
    w = dog()  # at the target, waiting for the bridge to move on: not a stall
    assert all(w.update(t, T, (6.8, 1.0, 0.8), IN_AIR, h, 0.8) is None for t in (0.0, 5.0, 10.0))


def test_on_the_ground_while_flying_is_a_stall_only_after_being_in_the_air():
    w = dog(timeout_s=100.0)
    h = {"estimate": 0.0}
    assert all(w.update(t, T, (1.0, 1.0, 0.0), ON_GROUND_STATE, h, 0.8) is None for t in (0.0, 1.0, 2.0))
    w.update(2.1, T, (1.0, 1.0, 0.5), IN_AIR, {"estimate": 0.5}, 0.8)
    assert w.update(2.2, T, (1.0, 1.0, 0.0), ON_GROUND_STATE, h, 0.8) is None
    stall = w.update(2.8, T, (1.0, 1.0, 0.0), ON_GROUND_STATE, h, 0.8)
    assert stall is not None and stall.kind == ON_GROUND and stall.grounded


def test_a_height_below_the_floor_after_reaching_flight_height_is_a_stall_on_any_source():
    w = dog(timeout_s=100.0)
    # climbing from the ground: low, but not yet at flight height
    assert w.update(0.0, T, (1.0, 1.0, 0.1), IN_AIR, {"estimate": 0.1, "range finder": 0.1}, 0.8) is None
    assert w.update(1.0, T, (1.0, 1.0, 0.1), IN_AIR, {"estimate": 0.1, "range finder": 0.1}, 0.8) is None
    assert w.update(2.0, T, (1.0, 1.0, 0.8), IN_AIR, {"estimate": 0.8, "range finder": 0.8}, 0.8) is None
    # the estimate holds 0.8 m, the range finder says 0.1 m (the SIH incident)
    low = {"estimate": 0.8, "range finder": 0.1, "nan": math.nan}
    assert w.update(3.0, T, (2.0, 1.0, 0.8), IN_AIR, low, 0.8) is None
    stall = w.update(3.6, T, (2.3, 1.0, 0.8), IN_AIR, low, 0.8)
    assert stall is not None and stall.kind == TOO_LOW
    assert stall.message == "height below 0.25 m while flying (range finder 0.10 m)"


def test_straight_runs_end_at_a_turn_and_points_count_as_passed():
    pts = [(3.0, 1.0), (5.0, 1.0), (5.0, 1.0), (7.0, 1.0), (7.0, 3.0), (5.0, 3.0)]
    assert run_end((1.0, 1.0), pts, 0) == 3
    assert run_end((7.0, 1.0), pts, 4) == 4
    assert run_end((7.0, 3.0), pts, 5) == 5
    assert run_end((1.0, 1.0), [(1.0, 3.0), (3.0, 3.0)], 0) == 0
    start, end = (1.0, 1.0), (7.0, 1.0)
    assert passed(start, end, (5.0, 1.0), (4.75, 1.2), 0.3, 1.0)      # within 0.3 m along
    assert not passed(start, end, (5.0, 1.0), (4.5, 1.0), 0.3, 1.0)   # not yet
    assert not passed(start, end, (5.0, 1.0), (6.0, 2.5), 0.3, 1.0)   # past, but off the row


def test_the_turn_radius_stays_inside_the_corners_cell_and_the_shorter_leg():
    # cell centres of 2 m cells: 0.8 m (within the 1 m to the cell's edge)
    assert room_in_cell((9.0, 1.0), 2.0) == pytest.approx(1.0)
    assert turn_radius((1.0, 1.0), (9.0, 1.0), (9.0, 3.0), 0.8, 2.0) == pytest.approx(0.8)
    assert turn_radius((1.0, 1.0), (9.0, 1.0), (9.0, 3.0), 1.0, 2.0) == pytest.approx(0.8)  # 0.4 x 2 m
    # a sub-cell sweep point 0.5 m from its cell's edge, 1 m legs: 0.4 m; an origin shifts cells
    assert turn_radius((0.5, 0.5), (1.5, 0.5), (1.5, 1.5), 0.8, 2.0) == pytest.approx(0.4)
    assert room_in_cell((1.25, 1.0), 2.0, (0.5, 0.0)) == pytest.approx(0.75)
    assert turn_radius((9.0, 1.0), (9.0, 2.0), (7.0, 2.0), 0.8, 2.0) == 0.0  # a corner on a cell edge
    assert turn_radius((9.0, 1.0), (9.0, 1.0), (9.0, 3.0), 0.8, 2.0) == 0.0  # no leg in
    assert turn_radius((1.0, 1.0), (9.0, 1.0), (9.0, 3.0), 0.0, 2.0) == 0.0  # off


def test_at_a_turn_the_vehicle_within_the_turn_radius_has_arrived_without_hovering():
    corner = (9.0, 1.0, 0.8)
    moving = [(0.0, (7.9, 1.1, 0.8)), (0.1, (8.1, 1.1, 0.8)), (0.2, (8.3, 1.1, 0.8))]  # 0.7 m short
    old, new = ArrivalTest(ArrivalConfig()), ArrivalTest(ArrivalConfig())
    for t, pos in moving:
        assert not old.arrived(t, pos, corner, True)        # the plan's end: 0.3 m, or hover
        arrived = new.arrived(t, pos, corner, True, 0.8)
    assert arrived
    assert not ArrivalTest(ArrivalConfig()).arrived(0.0, (8.3, 1.1, 0.8), corner, False, 0.8)  # setpoint not there yet
    assert not ArrivalTest(ArrivalConfig()).arrived(0.0, (8.1, 1.0, 0.8), corner, True, 0.8)   # 0.9 m: not yet
    assert not ArrivalTest(ArrivalConfig()).arrived(0.0, (8.5, 1.0, 1.5), corner, True, 0.8)   # too high


def _walk_to(target, cfg, dt=0.05, steps=400, margin_m=0.0, track=None):
    """Walk the setpoint from the origin to ``target`` at rest; (last setpoint, speed per tick).
    ``track`` collects (distance to the target, speed) per tick."""
    sp, speed, speeds = (0.0, 0.0, 0.0), 0.0, []
    for _ in range(steps):
        sp, vel = walk(sp, target, speed, cfg, dt, margin_m)
        speed = math.hypot(*vel)
        speeds.append(speed)
        if track is not None:
            track.append((math.dist(sp, target), speed))
        if sp == target:
            break
    return sp, speeds


# PX4 SIH (session 12 o4, SIH truth): at 1.8 m/s 0.68 m before a corner the vehicle stopped
# 1.27 m past it. A vehicle that reacts after REACTION_S and then brakes at PX4_DECEL stops
# within v * REACTION_S + v^2 / (2 * PX4_DECEL) of where it is.
REACTION_S, PX4_DECEL = 0.45, 1.4


@pytest.mark.parametrize("leg_m", [2.0, 6.0, 18.0])
def test_the_walk_into_a_stop_is_slow_enough_for_a_trailing_vehicle_to_stop_in_the_cell(leg_m):
    cfg = OffboardConfig(max_speed_m_s=2.0, ramp_s=0.5)  # the defaults: a = 0.8 m/s^2
    room, margin = 1.0, 0.7  # a cell centre's room in a 2 m cell, less the 0.3 m clearance
    track = []
    sp, _ = _walk_to((leg_m, 0.0, 0.0), cfg, margin_m=margin, track=track)
    assert sp == (leg_m, 0.0, 0.0)  # it still stops on the stop
    for d, v in track:
        assert v <= stop_speed(d, margin, cfg.stop_decel_m_s2) + 0.05, (d, v)
        # a vehicle at the setpoint (it trails it) with its speed stops inside the stop's cell
        assert v * REACTION_S + v * v / (2 * PX4_DECEL) <= d + room, (d, v)
    assert max(v for _, v in track) == pytest.approx(2.0 if leg_m > 2 else 1.9, abs=0.1)
    # the old walk (braking at 2 m/s^2 only) came in too fast: 2 m/s 1 m before the stop
    old = []
    _walk_to((leg_m, 0.0, 0.0), OffboardConfig(max_speed_m_s=2.0, ramp_s=0.5, stop_decel_m_s2=0.0), track=old)
    assert any(v * REACTION_S + v * v / (2 * PX4_DECEL) > d + room for d, v in old)


def test_a_vehicle_trailing_the_walk_is_commanded_no_faster_than_it_can_stop_in_the_cell():
    # PX4 SIH (session 13 r2): on an 18 m row the vehicle trailed the setpoint by 0.7 m at
    # 2.5 m/s (PX4 adds MPC_XY_P x the lag to the walk's 2 m/s) and stopped 1.3 m past the row's
    # end. PX4's command (walk speed + 0.95 x lag) stays under the bound from the vehicle.
    cfg, margin = OffboardConfig(max_speed_m_s=2.0, ramp_s=0.5), 0.7
    assert lag_behind((5.0, 0.0, 0.0), (9.0, 0.0, 0.0), (4.3, 0.2, 0.0)) == pytest.approx(0.7)
    assert lag_behind((5.0, 0.0, 0.0), (5.0, 0.0, 0.0), (4.3, 0.0, 0.0)) == 0.0
    for lag in (0.0, 0.3, 0.7, 1.2):
        sp, speed, target = (0.0, 0.0, 0.0), 2.0, (18.0, 0.0, 0.0)
        while sp != target:
            sp, vel = walk(sp, target, speed, cfg, 0.05, margin, lag)
            speed = math.hypot(*vel)
            d_vehicle = target[0] - sp[0] + lag
            assert speed + cfg.px4_xy_p * lag <= stop_speed(d_vehicle, margin, cfg.stop_decel_m_s2) + 0.1 \
                or speed == 0.0, (lag, sp, speed)
    # far from the stop the lag changes nothing: it cruises at 2 m/s
    sp, vel = walk((0.0, 0.0, 0.0), (18.0, 0.0, 0.0), 2.0, cfg, 0.05, margin, 0.7)
    assert math.hypot(*vel) == pytest.approx(2.0)
    # 1.5 m before the stop, 0.7 m behind: the old bound let the walk go 2.0 m/s (PX4: 2.7)
    _, vel = walk((16.5, 0.0, 0.0), (18.0, 0.0, 0.0), 2.0, cfg, 0.05, margin, 0.7)
    assert math.hypot(*vel) < 1.6


def test_the_stop_bound_is_horizontal_and_a_climb_is_not_slowed():
    cfg = OffboardConfig(max_speed_m_s=2.0, ramp_s=0.5, brake_m_s2=4.0)
    _, speeds = _walk_to((0.0, 0.0, 6.0), cfg)
    assert max(speeds) == pytest.approx(2.0)
    assert len(speeds) * 0.05 == pytest.approx(6.0 / 2.0 + 0.5, abs=0.15)  # as without the bound
    assert stop_speed(1.0, 0.7, 0.8) == pytest.approx(math.sqrt(2 * 0.8 * 1.7))
    assert stop_speed(0.0, -0.5, 0.8) == 0.0


def test_the_walk_ramps_up_cruises_and_stops_on_the_target_with_its_velocity():
    cfg = OffboardConfig(max_speed_m_s=2.0, ramp_s=0.5, brake_m_s2=4.0, stop_decel_m_s2=0.0)  # brakes as it ramps up
    sp, speeds = _walk_to((6.0, 0.0, 0.0), cfg)
    assert sp == (6.0, 0.0, 0.0) and speeds[-1] == 0.0
    assert speeds[0] == pytest.approx(0.2) and max(speeds) == pytest.approx(2.0)  # 4 m/s2 ramp
    assert all(b - a <= 0.2 + 1e-9 for a, b in zip(speeds, speeds[1:]))
    assert len(speeds) * 0.05 == pytest.approx(6.0 / 2.0 + 0.5, abs=0.15)  # one ramp's worth longer
    sp, vel = walk((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.0, cfg, 0.05)
    assert vel == (0.0, 0.0, 0.0)


def test_the_walk_brakes_gently_into_a_corner():
    # a corner braked at 4 m/s^2 left PX4's velocity estimate biased (+0.6 m/s for 8 s) and the
    # vehicle held short of the corner: the walk brakes at brake_m_s2 (2) whatever its ramp
    cfg = OffboardConfig(max_speed_m_s=2.0, ramp_s=0.5, stop_decel_m_s2=0.0)  # the brake alone
    assert cfg.brake_m_s2 == 2.0
    sp, speeds = _walk_to((8.0, 0.0, 0.0), cfg)
    assert sp == (8.0, 0.0, 0.0) and speeds[-1] == 0.0
    assert speeds[0] == pytest.approx(0.2)  # it still speeds up over ramp_s (4 m/s2)
    slowing = [a - b for a, b in zip(speeds, speeds[1:-1])]  # the last tick snaps onto the target
    assert max(slowing) <= 2.0 * 0.05 * 1.15, max(slowing)
    braking_s = 0.05 * sum(1 for d in slowing if d > 1e-9)
    assert braking_s == pytest.approx(2.0 / 2.0, abs=0.15)  # 2 m/s to 0 at 2 m/s2


@pytest.mark.parametrize("ref, rng, policy, want, words", [
    (2, 2, "refuse", 0.8, ""), (3, 0, "refuse", 0.8, ""), (None, None, "refuse", 0.8, ""),
    (1, 1, "refuse", None, "refused: 0.80 m is below the safe 2.50 m"),
    (2, 0, "refuse", None, "EKF2_RNG_CTRL 0"),
    (0, 2, "raise", 2.5, "raised to 2.50 m"), (1, 1, "off", 0.8, ""),
])
def test_the_altitude_on_a_height_source(ref, rng, policy, want, words):
    d = decide_altitude(0.8, HeightSource(ref, rng), 2.5, policy)
    assert d.altitude_m == want and words in d.message
    assert decide_altitude(2.6, HeightSource(1, 1), 2.5, "refuse").altitude_m == 2.6


class _Range:
    def __init__(self, cm: int, orientation: int = 25) -> None:
        self.current_distance, self.min_distance, self.max_distance = cm, 10, 4000
        self.orientation = orientation


def test_a_downward_range_finder_is_a_height_and_others_are_not():
    assert range_height(_Range(85)) == 0.85
    assert math.isnan(range_height(_Range(85, orientation=0)))
    assert math.isnan(range_height(_Range(4000)))  # at its maximum: out of range


def test_hovering_near_a_target_already_reached_is_no_stall_but_short_of_one_not_reached_is():
    cfg = WatchdogConfig(timeout_s=2.0)
    for reached, stalls in ((True, False), (False, True)):
        w = ProgressWatchdog(cfg, arrived_m=0.35, low_m=0.3, settled_m=0.65)
        out = None
        for k in range(60):  # 6 s hovering 0.5 m from the target
            out = w.update(k * 0.1, (5.0, 1.0, 0.8), (4.5, 1.0, 0.8), 2, {"estimate": 0.8}, 0.8,
                           reached=reached) or out
        assert (out is not None and out.kind == NO_PROGRESS) == stalls, out


def _feed(nudge: MissionNudge, seq: int, track, target, t0: float, t1: float) -> list[str]:
    """Positions ``track(t)`` every 0.1 s from t0 to t1."""
    return [nudge.update(t0 + 0.1 * i, seq, track(t0 + 0.1 * i), target)
            for i in range(int(round((t1 - t0) * 10)) + 1)]


def test_the_mission_nudge_moves_on_once_from_an_item_px4_stays_short_of_in_its_cell():
    item = (7.0, 1.0, 0.8)
    n = MissionNudge(NudgeConfig(cell_m=2.0, radius_m=0.3, window_s=3.0))
    # hovering 0.9 m short inside the cell: nothing for the window, then ADVANCE, once
    acts = _feed(n, 5, lambda t: (6.1, 1.0, 0.8), item, 0.0, 6.0)
    assert acts[:30] == [NONE] * 30 and acts.count(ADVANCE) == 1 and acts[-1] == NONE
    # drifting about inside the cell without getting closer (PX4's setpoint walked off): ADVANCE
    acts = _feed(n, 6, lambda t: (6.1, 1.0 + 0.05 * (t - 10.0), 0.8), item, 10.0, 16.0)
    assert acts.count(ADVANCE) == 1
    # outside the cell (1.2 m off in x), within PX4's own acceptance radius, at the wrong
    # height, or still getting closer: never
    assert set(_feed(n, 7, lambda t: (5.8, 1.0, 0.8), item, 20.0, 25.0)) == {NONE}
    assert set(_feed(n, 8, lambda t: (6.8, 1.0, 0.8), item, 30.0, 35.0)) == {NONE}
    assert set(_feed(n, 9, lambda t: (6.1, 1.0, 1.5), item, 40.0, 45.0)) == {NONE}
    assert set(_feed(n, 10, lambda t: (6.0 + 0.1 * (t - 50.0), 1.0, 0.8), item, 50.0, 56.0)) == {NONE}


def test_a_restarted_clock_gives_the_watchdog_its_whole_timeout_again():
    # a nudge 0.9 s before the deadline: the watchdog fired on the old item before PX4's
    # MISSION_CURRENT for the next one came (PX4 SIH, session 11 m6)
    w = dog()
    h = {"estimate": 0.8}
    assert w.update(0.0, T, (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is None
    assert w.update(1.5, T, (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is None
    w.restart_clock(1.5)
    assert w.update(3.0, T, (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is None   # stalled at 2.1 without it
    assert w.update(3.6, T, (3.0, 1.0, 0.8), IN_AIR, h, 0.8) is not None


def test_the_leg_guard_fires_once_beyond_the_margin_and_again_only_after_coming_back():
    leg = [(1, 0), (2, 0), (2, 1)]  # previous, current, next item's cells (2 m)
    assert outside_by((3.0, 1.0), leg, 2.0) == 0.0
    assert outside_by((6.5, 1.0), leg, 2.0) == pytest.approx(0.5)   # east of (2, 0)
    assert outside_by((2.5, 2.5), leg, 2.0) == pytest.approx(0.5)   # north of (1, 0)
    assert outside_by((3.0, 1.0), leg, 2.0, origin=(2.0, 0.0)) == pytest.approx(1.0)
    g = LegGuard(0.3)
    assert g.update((6.0, 1.0), leg, 2.0) == INSIDE            # on the edge
    assert g.update((6.2, 1.0), leg, 2.0) == OUTSIDE           # within the margin
    assert g.update((6.5, 1.0), leg, 2.0) == LEFT and g.away_m == pytest.approx(0.5)
    assert g.update((7.0, 1.0), leg, 2.0) == OUTSIDE           # once
    assert g.update((5.5, 3.0), leg, 2.0) == INSIDE            # back on the next leg's cell
    assert g.update((5.5, 4.5), leg, 2.0) == LEFT              # and off again
