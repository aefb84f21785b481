"""A stop's mode confirmed by what PX4 reports after a NO_ACK, and asked again when PX4 did not take
it (issue 21, session 22, T1; ``mode_confirm``). The bridge said "land: NO_ACK" and did nothing more:
with the ACK lost PX4 was landing and the bridge reported a failed land; with the command lost PX4
went on as it was and nobody asked again. (The one "land: land: NO_ACK" seen on PX4, P2's tier at
661563b, was a land never sent: "NO_ACK after 0 attempt(s)", the test's teardown had closed the link.)

The logic alone on fakes, then the bridge on the simulated PX4 (PX4's 1 Hz HEARTBEAT) losing the
land's ACKs (``FaultConfig.ack_drop``) or the land itself (``command_drop``)."""

from __future__ import annotations

from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink import px4
from skypilot.mavlink.commands import CommandResult, CommandTimeouts
from skypilot.mavlink.mode_confirm import NO_ACK, set_mode_confirmed
from skypilot.sim.faults import FaultConfig

SET_MODE = px4.MAV_CMD_DO_SET_MODE
PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
ROW = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0)]
QUICK = CommandTimeouts(timeout_s=0.4)  # 4 attempts in 1.6 s: a NO_ACK sooner than PX4's 6 s


class Clock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t

    def sleep(self, dt: float) -> None:
        self.t += dt


def _answers(*results: int, attempts: int = 4):
    sent: list[int] = []

    def send() -> CommandResult:
        sent.append(1)
        return CommandResult(SET_MODE, results[len(sent) - 1], attempts)
    return send, sent


def test_an_answer_ends_it_at_once_and_a_no_ack_is_confirmed_by_the_mode_reported():
    clock = Clock()
    send, sent = _answers(px4.MAV_RESULT_ACCEPTED)
    a = set_mode_confirmed(send, lambda: False, lambda: True, clock=clock, sleep=clock.sleep)
    assert a.ok and not a.confirmed and len(sent) == 1
    send, sent = _answers(px4.MAV_RESULT_DENIED)
    a = set_mode_confirmed(send, lambda: True, lambda: True, clock=clock, sleep=clock.sleep)
    assert not a.ok and len(sent) == 1  # a refusal stands, whatever the mode shows
    # no ACK; PX4's HEARTBEAT shows the mode 0.6 s later: taken, not asked again
    send, sent = _answers(NO_ACK)
    t0 = clock.t
    a = set_mode_confirmed(send, lambda: clock.t - t0 >= 0.6, lambda: True, clock=clock, sleep=clock.sleep)
    assert a.ok and a.confirmed and len(sent) == 1
    assert "no ACK, but PX4 reports AUTO.LAND" in a.describe("AUTO.LAND", "AUTO.LAND")


def test_a_command_px4_did_not_take_is_asked_again_a_bounded_number_of_times():
    clock = Clock()
    send, sent = _answers(NO_ACK, px4.MAV_RESULT_ACCEPTED)
    a = set_mode_confirmed(send, lambda: False, lambda: True, clock=clock, sleep=clock.sleep)
    assert a.ok and a.rounds == 2 and len(sent) == 2
    send, sent = _answers(NO_ACK, NO_ACK, NO_ACK)
    a = set_mode_confirmed(send, lambda: False, lambda: True, clock=clock, sleep=clock.sleep)
    assert not a.ok and len(sent) == 2  # ROUNDS
    said = a.describe("AUTO.LAND", "AUTO.LOITER")
    assert "NO_ACK after 2 round(s)" in said and "still reports AUTO.LOITER, not AUTO.LAND" in said


def test_a_command_never_sent_or_a_link_lost_is_not_asked_again():
    clock = Clock()
    send, sent = _answers(NO_ACK, NO_ACK, attempts=0)  # the link closed (a bridge going down)
    a = set_mode_confirmed(send, lambda: False, lambda: True, clock=clock, sleep=clock.sleep)
    assert not a.ok and len(sent) == 1
    assert a.describe("AUTO.LAND", "AUTO.LOITER") == "NO_ACK: not sent (the link is closed)"
    send, sent = _answers(NO_ACK, NO_ACK)
    a = set_mode_confirmed(send, lambda: False, lambda: False, clock=clock, sleep=clock.sleep)
    assert not a.ok and len(sent) == 1


def _flying(faults: FaultConfig):
    sim = start_sim(faults, max_speed_m_s=4.0, max_climb_m_s=10.0, **PRODUCT)
    bridge = start_bridge(sim, "offboard", param_check="off", limits={"max_speed_m_s": 2.0},
                          commands=QUICK)
    assert bridge.submit_plan(ROW).ok and bridge.start().ok
    assert wait_until(lambda: bridge.status().cells_reached >= 2, 60.0), bridge.status()
    return sim, bridge


def test_a_land_whose_acks_are_lost_is_confirmed_by_px4s_mode_not_reported_failed():
    # on 4ab7466: "land: NO_ACK", a failed land (a fault) while PX4 was landing
    faults = FaultConfig()
    sim, bridge = _flying(faults)
    try:
        faults.ack_drop[SET_MODE] = 4  # every attempt of the land: carried out, never answered
        out = bridge.land()
        assert out.ok, out.message
        assert "no ACK, but PX4 reports AUTO.LAND" in out.message
        assert sim.snapshot()["mode"] == "AUTO.LAND"
        assert bridge.status().health[0] == 0, bridge.status().health  # no fault: the land holds
        assert wait_until(lambda: not sim.snapshot()["armed"], 60.0), sim.snapshot()
    finally:
        bridge.close()
        sim.stop()


def test_a_land_px4_never_heard_is_asked_again_and_flown():
    # on 4ab7466: "land: NO_ACK" and the vehicle left hovering in OFFBOARD's last setpoint
    faults = FaultConfig()
    sim, bridge = _flying(faults)
    try:
        faults.command_drop[SET_MODE] = 4  # the land's first round lost on the way in
        out = bridge.land()
        assert out.ok and "ACCEPTED (round 2)" in out.message, out.message
        assert sim.snapshot()["mode"] == "AUTO.LAND"
        assert wait_until(lambda: not sim.snapshot()["armed"], 60.0), sim.snapshot()
    finally:
        bridge.close()
        sim.stop()
