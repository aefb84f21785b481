"""Mission mode's take-off (``BridgeConfig.mission_takeoff``): by default flown in OFFBOARD to the
flight altitude, then AUTO.MISSION, the setpoint stream ending once PX4 flies the mission; "auto"
keeps PX4's AUTO.TAKEOFF. On PX4 SIH with GPS off AUTO.TAKEOFF's height estimate ran away while
the vehicle sat on the ground (s18 m1, m3); OFFBOARD's take-off lifted every time
(docs/px4_mission_mode.md, session 19)."""

from __future__ import annotations

import threading
import time

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.errors import RefusedInputError
from skypilot.mavlink.bridge_types import BridgeConfig

RANGE_REFERENCE = {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}
ROW = [(0, 0), (1, 0), (2, 0), (3, 0)]


class ModeLog:
    """Every flight mode the simulated PX4 was in, in order, sampled every 10 ms."""

    def __init__(self, sim) -> None:
        self.sim, self.modes, self._stop = sim, [], threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.wait(0.01):
            mode = self.sim.snapshot()["mode"]
            if not self.modes or self.modes[-1] != mode:
                self.modes.append(mode)

    def stop(self) -> list[str]:
        self._stop.set()
        self._thread.join(1.0)
        return self.modes


@pytest.mark.parametrize("takeoff, climbs_in", [("offboard", "OFFBOARD"), ("auto", "AUTO.TAKEOFF")])
def test_a_mission_takes_off_in_the_configured_mode_then_flies_to_its_end(takeoff, climbs_in):
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=2.0, estimator_startup_s=0.0, params=RANGE_REFERENCE)
    bridge = start_bridge(sim, "mission", param_check="off", offboard_warmup_s=1.0, altitude_m=1.0,
                          limits={"max_speed_m_s": 2.0}, mission_takeoff=takeoff)
    modes = ModeLog(sim)
    try:
        assert bridge.submit_plan(ROW).ok
        out = bridge.start()
        assert out.ok, out.message
        assert wait_until(lambda: bridge.status().cells_reached >= len(ROW), 30.0), bridge.status()
        seen = modes.stop()
        # the climb in the configured mode, the plan in AUTO.MISSION, nothing else in between
        assert climbs_in in seen and "AUTO.MISSION" in seen, seen
        assert seen.index(climbs_in) < seen.index("AUTO.MISSION")
        assert ({"OFFBOARD", "AUTO.TAKEOFF"} - {climbs_in}).isdisjoint(seen), seen
        if takeoff == "offboard":
            # the setpoints stop once PX4 flies the mission (PX4 would fly on them in OFFBOARD)
            n = sim.setpoints_received
            time.sleep(0.5)
            assert sim.setpoints_received == n and not bridge.offboard.streaming
    finally:
        modes.stop()
        bridge.close()
        sim.stop()


def test_the_mission_takeoff_setting_is_checked():
    with pytest.raises(RefusedInputError, match="mission_takeoff must be one of"):
        BridgeConfig(mission_takeoff="NAV_TAKEOFF").validate()
