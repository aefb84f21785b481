"""A land on vision comes down where the localizer's poses were good (bridge_landing
``_retreat_for_vision``, mavlink/vision_cells.py), against the simulated PX4 on a real UDP
MAVLink link with GPS off: PX4 SIH s15 w4 / v15 landed at the demo's end in (0, 1), where a
quarter of the poses carried 400 m^2 or none came, and PX4's estimate left the truth 1.2-17 m."""

from __future__ import annotations

import logging
import math
import threading
import time

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.frames import FieldFrame, GeoPoint
from skypilot.mavlink.vision import VisionConfig, VisionPose
from skypilot.sim.sim_config import PX4_SITL_HOME

FIELD = FieldFrame(geo_origin=PX4_SITL_HOME)
GPS_OFF = {"EKF2_GPS_CTRL": 0.0, "EKF2_EV_CTRL": 1.0, "EKF2_EV_DELAY": 10.0, "EKF2_HGT_REF": 2.0,
           "EKF2_RNG_CTRL": 2.0, "EKF2_EVP_NOISE": 0.05}
PLAN = [(0, 0), (1, 0), (2, 0)]
POOR = (2, 0)  # the plan's last cell: the localizer is unsure there


class TruthPoses:
    """The localizer's stand-in at 20 Hz: the simulated vehicle's truth in field ENU, with a
    variance of 400 m^2 (one side seen) while it is in ``POOR``: every pose there, or every
    other one (``every`` 2: the cell is poor, but poses still come at 10 Hz, 0.1 s apart: at
    10 Hz, 0.2 s apart, one late wake-up of this thread under load made a gap over the bridge's
    0.3 s, "the poses stopped", and the way back was cut short in (2, 0))."""

    def __init__(self, sim, bridge, every: int = 1) -> None:
        self.sim, self.bridge, self.stop, self.every, self.n = sim, bridge, threading.Event(), every, 0
        self.longest_gap_s, self._last = 0.0, time.monotonic()  # between two of its poses (a stall)
        self.longest_send_s, self.gap_cell = 0.0, (-1, -1)  # inside send_vision; where the gap ended
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def enu(self) -> tuple[float, float]:
        north, east, _ = self.sim.snapshot()["truth_ned"]
        off_n, off_e = self.sim._origin_offset  # the global origin in the vehicle's local NED
        return east - off_e, north - off_n

    def _run(self) -> None:
        while not self.stop.wait(0.05):
            x, y = self.enu()
            self.n += 1
            var = 400.0 if FIELD.enu_to_cell(x, y) == POOR and self.n % self.every == 0 else 1e-3
            now, t0 = time.time(), time.monotonic()
            self.bridge.send_vision(VisionPose(x, y, 0.0, var, var, 0.0, now), now)
            t1 = time.monotonic()
            self.longest_send_s = max(self.longest_send_s, t1 - t0)
            if t1 - self._last > self.longest_gap_s:
                self.longest_gap_s, self.gap_cell = t1 - self._last, FIELD.enu_to_cell(x, y)
            self._last = t1

    def close(self) -> None:
        self.stop.set()
        self.thread.join(2.0)


def _still(poses: TruthPoses) -> bool:
    """The vehicle moved under 2 cm in 0.3 s."""
    before = poses.enu()
    time.sleep(0.3)
    return math.dist(before, poses.enu()) < 0.02


def fly_and_land(link_mode: str, every: int, caplog) -> tuple[tuple[float, float], str]:
    """Fly PLAN on TruthPoses(every), land in POOR; return where the vehicle came down (ENU) and
    what the bridge knew (its poor cells, its trail, the stand-in's longest gap) for a failure."""
    lat, lon = FIELD.enu_to_geo(1.0, 1.0)  # home at cell (0, 0)'s centre
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, estimator_startup_s=0.0, params=GPS_OFF,
                    home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m))
    bridge = start_bridge(sim, link_mode, param_check="off", offboard_warmup_s=1.0, altitude_m=1.5,
                          limits={"max_speed_m_s": 2.0}, origin_lat=PX4_SITL_HOME.lat_deg,
                          origin_lon=PX4_SITL_HOME.lon_deg, vision=VisionConfig("on"))
    poses = TruthPoses(sim, bridge, every)
    track: list[tuple[float, float]] = []
    try:
        assert wait_until(lambda: bridge.position_enu() is not None, 15.0), bridge.status().vision
        assert bridge.submit_plan(PLAN).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached == len(PLAN), 60.0), bridge.status()
        assert wait_until(lambda: FIELD.enu_to_cell(*poses.enu()) == POOR and bridge.vision.uncertain > 3, 20.0)
        # land from a hover: the simulated vehicle reaches its speed in one step, and a land
        # commanded in that step carried it 8 m on (at 4 m/s, 1 m/s^2 of braking: CI, stop 33)
        assert wait_until(lambda: _still(poses), 20.0)
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.bridge"):
            out = bridge.land()
        assert out.ok, out.message
        assert wait_until(lambda: track.append(poses.enu()) or not sim.snapshot()["armed"], 60.0)
        cells = bridge.vision.cells
        return track[-1], (f"down at {track[-1]}; poor cells {sorted(cells.poor)}, trail {cells.trail}, "
                           f"the stand-in's longest gap {poses.longest_gap_s:.2f} s (ending in {poses.gap_cell}; "
                           f"the longest send_vision call {poses.longest_send_s:.2f} s)")
    finally:
        poses.close()
        bridge.close()
        sim.stop()


@pytest.mark.parametrize("link_mode", ["offboard", "mission"])
def test_a_land_where_the_poses_were_poor_comes_down_in_the_last_good_cell(link_mode: str, caplog) -> None:
    down, why = fly_and_land(link_mode, 2, caplog)  # half the poses in POOR dropped, the rest come
    assert FIELD.enu_to_cell(*down) == (1, 0), why  # the old bridge: landed in (2, 0)
    assert math.dist(down, FIELD.cell_to_enu((1, 0))) < 0.5, why
    assert "land: the poses in (2, 0) were poor; back through [(1, 0)] first" in caplog.text


@pytest.mark.parametrize("link_mode", ["offboard", "mission"])
def test_a_land_where_the_poses_stopped_comes_down_at_once_there(link_mode: str, caplog) -> None:
    """No pose in POOR at all: the hold does not wait out land_settle_s and no way back is flown
    blind (PX4 SIH s16 q6 / q14: it lost PX4's position); PX4 lands on its last poses."""
    down, why = fly_and_land(link_mode, 1, caplog)
    assert FIELD.enu_to_cell(*down) == POOR, why  # the old bridge: flew back to (1, 0)
    assert "land: the poses stopped" in caplog.text or "land: no pose for over 0.3 s" in caplog.text
    assert "back through" not in caplog.text
