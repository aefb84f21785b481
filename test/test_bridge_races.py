"""A stop (land, hold) and a plan that arrives at the same moment: the stop always wins.

Seen in the coverage-action test at mission complete: the executive's land and the planner's
next one-cell plan crossed in the bridge; the plan's start turned LANDING into IDLE, waited out
the landing, then re-armed the landed vehicle and flew the cell in OFFBOARD. Here each crossing
is forced in a fixed order (an event holds the arriving plan's start mid-way) against the
simulated PX4 on loopback UDP, and the sim's own mode log says what the vehicle was told.
"""

from __future__ import annotations

import threading

from test_mavlink_support import start_bridge, ready_sim, wait_until

from skypilot.mavlink.bridge import BridgeState


def fly_short_plan_to_completion():
    """Offboard, airborne at 0.8 m, a two-cell plan flown: the bridge awaits the next plan."""
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    bridge = start_bridge(sim, "offboard", limits=dict(max_speed_m_s=8.0), offboard_rate_hz=100.0,
                          offboard_warmup_s=1.0, acceptance_radius_m=0.1, param_check="off")
    assert bridge.takeoff(0.8).ok
    assert bridge.submit_plan([(0, 0), (1, 0)]).ok
    assert bridge.start().ok
    assert wait_until(lambda: bridge.machine.state is BridgeState.AWAITING_PLAN, 15.0), bridge.machine.history
    assert sim.snapshot()["armed"]
    return sim, bridge


def modes_after(sim, name: str) -> list[str]:
    """The modes the sim entered after the last time it entered ``name``."""
    changes = [m for _, m in sim.mode_changes]
    last = max(i for i, m in enumerate(changes) if m == name)
    return changes[last + 1:]


def states_after(bridge, state: BridgeState) -> list[BridgeState]:
    hist = [t.new for t in bridge.machine.history]
    last = max(i for i, s in enumerate(hist) if s is state)
    return hist[last + 1:]


def cross_arriving_plan_with(bridge, stop):
    """A plan arrives while plans fly as they come; its start is held just before it flies
    until ``stop`` (bridge.land, bridge.hold) has preempted it; returns (plan's, stop's) answers."""
    entered, release = threading.Event(), threading.Event()
    freeze = bridge._freeze_at_vehicle_cell

    def held_freeze():
        entered.set()
        release.wait(10.0)
        return freeze()

    bridge._freeze_at_vehicle_cell = held_freeze
    answers: dict[str, object] = {}
    plan = threading.Thread(target=lambda: answers.update(plan=bridge.submit_plan([(1, 0), (2, 0)])))
    plan.start()
    assert entered.wait(10.0)
    stopper = threading.Thread(target=lambda: answers.update(stop=stop()))
    stopper.start()
    assert wait_until(lambda: bridge._stops > 0, 5.0)  # the stop has preempted; now let the start go on
    release.set()
    plan.join(20.0)
    stopper.join(20.0)
    return answers["plan"], answers["stop"]


def test_a_land_during_an_arriving_plans_start_wins_and_nothing_flies_after_it():
    sim, bridge = fly_short_plan_to_completion()
    try:
        out, landed = cross_arriving_plan_with(bridge, bridge.land)
        assert landed.ok, landed
        assert not out.ok and out.message == "start overtaken by land; nothing flown", out
        assert bridge.machine.state is BridgeState.LANDING
        assert wait_until(lambda: not sim.snapshot()["armed"], 15.0)  # landed and disarmed
        assert sim.snapshot()["mode"] == "AUTO.LAND" and modes_after(sim, "AUTO.LAND") == []
        assert not bridge.status().plan_active
    finally:
        bridge.close()
        sim.stop()


def test_a_plan_arriving_after_the_land_is_kept_not_flown_and_never_rearms():
    sim, bridge = fly_short_plan_to_completion()
    try:
        assert bridge.land().ok
        out = bridge.submit_plan([(1, 0), (2, 0)])
        assert out.ok and out.message == "plan of 2 cells accepted for offboard", out  # kept for a start
        assert not wait_until(lambda: bridge.status().plan_active, 0.5)
        assert wait_until(lambda: not sim.snapshot()["armed"], 15.0)
        out = bridge.submit_plan([(1, 0)])  # landed and disarmed: still nothing
        assert out.ok and out.message == "plan of 1 cells accepted for offboard", out
        assert not wait_until(lambda: sim.snapshot()["armed"], 1.0)
        assert modes_after(sim, "AUTO.LAND") == [] and states_after(bridge, BridgeState.LANDING) == []
        # the operator's own start is still the way to fly it again
        assert bridge.start().ok
        assert wait_until(lambda: sim.snapshot()["armed"] and sim.snapshot()["mode"] == "OFFBOARD", 10.0)
    finally:
        bridge.close()
        sim.stop()


def test_a_hold_during_an_arriving_plans_start_wins_too():
    sim, bridge = fly_short_plan_to_completion()
    try:
        out, held = cross_arriving_plan_with(bridge, bridge.hold)
        assert held.ok and out.message == "start overtaken by hold; nothing flown", (out, held)
        assert bridge.machine.state is BridgeState.HOLDING
        assert not wait_until(lambda: bridge.status().plan_active, 1.0)  # no cell of the plan flown
        assert sim.snapshot()["mode"] == "AUTO.LOITER" and modes_after(sim, "AUTO.LOITER") == []
    finally:
        bridge.close()
        sim.stop()


def test_a_plan_arriving_while_plans_fly_on_never_arms_a_vehicle_that_disarmed():
    sim, bridge = fly_short_plan_to_completion()
    try:
        # PX4 disarms on its own (a kill switch, a pilot) while the bridge awaits the next plan
        with sim._lock:
            sim._disarm("kill switch")
        assert wait_until(lambda: not bridge.status().armed, 5.0)
        out = bridge.submit_plan([(1, 0), (2, 0)])
        assert not out.ok and "the vehicle is disarmed (call start to arm and fly it)" in out.message, out
        assert not wait_until(lambda: sim.snapshot()["armed"], 1.0)
        assert not bridge.machine.flies_next_plan  # nothing flies on its own from here
    finally:
        bridge.close()
        sim.stop()


def test_a_start_during_the_first_mission_upload_waits_for_it_and_flies():
    # PX4 SIH s16 m2 (load 14): 89 items took 2.7 s to go up, the executive's start came in the
    # meantime and was refused "no accepted plan"; the demo ended START_FAILED on the ground.
    # Here each datagram from the vehicle is 20 ms late, so the upload takes seconds too.
    from skypilot.sim.faults import FaultConfig
    sim = ready_sim(FaultConfig(delay_s=0.02), max_speed_m_s=100.0, max_climb_m_s=50.0)
    bridge = start_bridge(sim, "mission", limits=dict(max_speed_m_s=8.0), param_check="off",
                          verify_upload=False)
    try:
        plan = [(x, y) for y in range(3) for x in (range(10) if y % 2 == 0 else range(9, -1, -1))]
        submitted: list = []
        upload = threading.Thread(target=lambda: submitted.append(bridge.submit_plan(plan)))
        upload.start()
        assert wait_until(lambda: sim._upload is not None, 5.0)  # the sim is taking the items
        out = bridge.start()
        upload.join(30.0)
        assert submitted and submitted[0].ok, submitted
        assert out.ok, out.message  # the old bridge: "start refused: no accepted plan"
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.MISSION" and sim.snapshot()["armed"], 15.0), \
            sim.snapshot()["mode"]
    finally:
        bridge.close()
        sim.stop()


def test_a_start_after_a_landing_holds_first_then_arms_in_mission_mode(caplog):
    # PX4 arms in no mode with mode_req_prevent_arming (AUTO.LAND among them) and its SYS_STATUS
    # pre-arm bit stays unhealthy there: landed, the vehicle sits disarmed in AUTO.LAND, and a
    # start waited out arm_timeout_s, then armed "all the same" and was DENIED (mission mode)
    import logging
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    bridge = start_bridge(sim, "mission", limits=dict(max_speed_m_s=8.0), param_check="off",
                          arm_timeout_s=5.0)
    try:
        assert bridge.takeoff(0.8).ok
        assert wait_until(lambda: sim.snapshot()["armed"] and not sim.snapshot()["landed"], 15.0)
        assert bridge.land().ok
        assert wait_until(lambda: not sim.snapshot()["armed"] and sim.snapshot()["mode"] == "AUTO.LAND", 30.0)
        assert bridge.submit_plan([(0, 0), (1, 0)]).ok
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
            out = bridge.start()
        assert out.ok, out.message  # the old bridge: refused after 5 s, the arm DENIED in AUTO.LAND
        assert "arm: PX4 does not arm in AUTO.LAND; hold first" in caplog.text
        changes = [m for _, m in sim.mode_changes]
        landed = max(i for i, m in enumerate(changes) if m == "AUTO.LAND")
        assert changes[landed + 1] == "AUTO.LOITER", changes[landed:]  # hold, then the take-off
    finally:
        bridge.close()
        sim.stop()
