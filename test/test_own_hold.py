"""The bridge's own hold-and-resume as an explicit state of commanded vs reported mode (issue 21,
session 22, T1): ``own_hold.OwnHold`` replaced ``OWN_HOLD_GRACE_S`` (93e3b08: the hold counted
2.5 s past the resume, a wall-clock patch for PX4's 1 Hz HEARTBEAT).

The state machine alone, then two flights on the simulated PX4 with PX4's 1 Hz mode reports
(``mode_heartbeat`` False): a resume PX4 refuses leaves the vehicle in the bridge's hold, a real
stall the grace hid (the item was no target 2.5 s after the resume: the watchdog never fired). The
tier's class (PX4 still reporting the hold after an accepted resume: the item stays the target) is
test_watch_resume_clock's, which flies PX4's 1 Hz HEARTBEAT too."""

from __future__ import annotations

import time

from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink import px4
from skypilot.mavlink.own_hold import OwnHold, OwnHoldPhase
from skypilot.mavlink.watchdog import WatchdogConfig
from skypilot.sim.faults import FaultConfig

PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
ROW = [(0, 0), (1, 0), (2, 0), (3, 0)]
TIMEOUT_S = 8.0  # the product's default (WatchdogConfig); longer than two resumes and their grace
LOITER, MISSION = "AUTO.LOITER", "AUTO.MISSION"


def test_a_loiter_is_the_bridges_own_only_between_its_hold_and_px4s_report_of_the_resume():
    h = OwnHold()
    assert not h.holds(LOITER)  # PX4's own (or an operator's) hold: no item to fly
    h.hold_asked()
    h.reported(MISSION)  # a HEARTBEAT from before the hold
    assert h.phase is OwnHoldPhase.HOLDING and h.holds(LOITER)
    h.reported(LOITER)
    h.resume_accepted()
    # PX4's next HEARTBEAT still says AUTO.LOITER (1 Hz): still the bridge's hold, however late
    for _ in range(5):
        h.reported(LOITER)
        assert h.phase is OwnHoldPhase.RESUMING and h.holds(LOITER)
    h.reported(MISSION)  # the resume confirmed
    assert h.phase is OwnHoldPhase.NONE and not h.holds(LOITER)
    h.reported(LOITER)  # a hold after that is PX4's
    assert not h.holds(LOITER)


def test_a_mode_of_px4s_own_or_a_stop_ends_the_bridges_hold():
    for end in ("AUTO.LAND", "AUTO.RTL", "POSCTL"):
        h = OwnHold()
        h.hold_asked()
        h.reported(end)
        assert h.phase is OwnHoldPhase.NONE and not h.holds(LOITER), end
    h = OwnHold()
    h.hold_asked()
    h.reset()  # a stop came first
    assert not h.holds(LOITER)
    h.resume_accepted()  # an accept without a hold of its own changes nothing
    assert h.phase is OwnHoldPhase.NONE


def test_a_mission_reported_after_the_hold_or_a_resume_without_answer_ends_the_bridges_hold():
    # V1-D (s22): a resume whose ACK was lost left HOLDING for the rest of the flight (every
    # AUTO.MISSION 'a report from before the hold'): a later AUTO.LOITER of PX4's own was then the
    # bridge's, a stall, a land. Now the bridge counts an unanswered resume as asked (RESUMING), and
    # an AUTO.MISSION after the hold was reported ends it whoever asked
    h = OwnHold()
    h.hold_asked()
    h.resume_accepted()  # NO_ACK (bridge_watch: 'no answer: PX4 may have taken it')
    for _ in range(3):
        h.reported(MISSION)
    assert h.phase is OwnHoldPhase.NONE and not h.holds(LOITER)
    h = OwnHold()
    h.hold_asked()
    h.reported(LOITER)
    h.reported(MISSION)  # PX4 left the hold for the mission
    assert h.phase is OwnHoldPhase.NONE and not h.holds(LOITER)


def test_a_resume_px4_refuses_leaves_the_vehicle_in_the_bridges_hold_and_is_a_stall(caplog):
    # 1.2 m short of every item (outside its cell): the short-stop resume holds, then asks for
    # AUTO.MISSION, which PX4 refuses. At 93e3b08 the hold counted 2.5 s past the refusal, then the
    # item was no target: the watchdog forgot it and the vehicle hovered in LOITER, "flying", for good
    # (two refused resumes, the last ~3.5 s after the stop, its grace to ~6 s: inside 8 s)
    faults = FaultConfig(hold_short_m=1.2)
    sim = start_sim(faults, max_speed_m_s=4.0, max_climb_m_s=10.0, mode_heartbeat=False, **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          mission_nudge_s=1.0, progress=WatchdogConfig(timeout_s=TIMEOUT_S, action="land"))
    caplog.set_level("WARNING", logger="skypilot.mavlink.bridge")
    try:
        assert bridge.submit_plan(ROW).ok and bridge.start().ok
        faults.mode_nack[MISSION] = px4.MAV_RESULT_DENIED  # from now on: no resume
        assert wait_until(lambda: any("AUTO.MISSION DENIED" in r.getMessage() for r in caplog.records),
                          60.0), bridge.status()
        refused = next(r.created for r in caplog.records if "AUTO.MISSION DENIED" in r.getMessage())
        assert sim.snapshot()["mode"] == LOITER
        assert wait_until(lambda: bool(bridge.status().stalled), TIMEOUT_S + 5.0), (
            bridge.status(), [r.getMessage() for r in caplog.records])
        # no progress since the vehicle stood short, a window (1 s) and the hold before the refusal
        assert time.time() - refused <= TIMEOUT_S + 1.0
        assert "no progress toward" in bridge.status().stalled
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 10.0), sim.snapshot()["mode"]
    finally:
        bridge.close()
        sim.stop()
