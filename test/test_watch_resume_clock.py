"""The bridge's own hold-and-resume does not restart the progress watchdog's clock (issue 21; the
PX4 tier's test_vehicle_stopped_mid_leg_in_mission_mode_is_detected_and_landed, failed at a5b226d
and 6b62b13 after 7568dc2): during a resume's hold (AUTO.LOITER, up to 3 s) the mission item was
no target (``_active_target`` None outside AUTO.MISSION), so the watchdog forgot it and counted
from AUTO.MISSION's return; two resumes put the stall past the tier's timeout + 10 s. A vehicle
that never gets closer is now stalled ``timeout_s`` after it stopped getting closer, resumes or not."""

from __future__ import annotations

import time

from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.watchdog import WatchdogConfig
from skypilot.sim.faults import FaultConfig

PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
ROW = [(0, 0), (1, 0), (2, 0), (3, 0)]
TIMEOUT_S = 5.0


def test_resumes_that_bring_the_vehicle_no_closer_do_not_delay_the_stall(caplog):
    # 1.2 m short of every item, never cured: two resumes (mission_nudge_s 1 s windows), then the
    # watchdog. Old bridge: each resume's hold reset the clock, the stall 7-8 s after the first resume
    # and PX4's 1 Hz HEARTBEAT only (mode_heartbeat off): the hold shows up to 1 s after the resume
    # (the tier at 39cf21c, without the hold's grace, failed so)
    sim = start_sim(FaultConfig(hold_short_m=1.2), max_speed_m_s=4.0, max_climb_m_s=10.0, mode_heartbeat=False,
                    **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          mission_nudge_s=1.0, progress=WatchdogConfig(timeout_s=TIMEOUT_S, action="land"))
    caplog.set_level("WARNING", logger="skypilot.mavlink.bridge")
    try:
        assert bridge.submit_plan(ROW).ok and bridge.start().ok

        def first_resume() -> float | None:
            return next((r.created for r in caplog.records
                         if "outside its cell, without getting closer" in r.getMessage()), None)

        assert wait_until(lambda: first_resume() is not None, 60.0), bridge.status()
        assert wait_until(lambda: bool(bridge.status().stalled), 30.0), bridge.status()
        stalled_after_s = time.time() - first_resume()
        said = [r.getMessage() for r in caplog.records]
        assert "no progress toward" in bridge.status().stalled
        # the first resume comes a window (1 s) after the vehicle stopped getting closer: the
        # stall TIMEOUT_S after that stop, not TIMEOUT_S after the last resume's hold
        assert stalled_after_s <= TIMEOUT_S + 0.8, (stalled_after_s, said)
    finally:
        bridge.close()
        sim.stop()
