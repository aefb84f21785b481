"""A mission item PX4 leaves the vehicle standing short of, outside the item's cell (PX4 SIH,
session 12 run m12: 1.13 m short, on the line's nearest point, until the watchdog landed it):
the bridge holds and resumes the mission from the same item, a bounded number of times, then
the progress watchdog's policy decides (``mission_resume.py``, ``bridge_watch.py``)."""

from __future__ import annotations

import threading

import pytest
from test_mavlink_support import start_bridge, start_sim, wait_until

from skypilot.mavlink.mission_resume import NONE, RESUME, ResumeConfig, ShortStop
from skypilot.mavlink.watchdog import WatchdogConfig
from skypilot.sim.faults import FaultConfig

PRODUCT = {"estimator_startup_s": 0.0, "params": {"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2}}
ROW = [(0, 0), (1, 0), (2, 0), (3, 0)]
ITEM = (7.0, 1.0, 0.8)


def _feed(stop: ShortStop, seq: int, where, t0: float, t1: float, target=ITEM) -> list[str]:
    """Positions ``where(t)`` every 0.1 s from t0 to t1."""
    return [stop.update(t0 + 0.1 * i, seq, where(t0 + 0.1 * i), target)
            for i in range(int(round((t1 - t0) * 10)) + 1)]


def test_standing_short_outside_the_cell_resumes_at_most_the_bound_per_item():
    stop = ShortStop(ResumeConfig(cell_m=2.0, window_s=3.0, max_resumes=2))
    # 1.2 m short in x (outside the cell, whose edge is 1 m from the item), not moving
    acts = _feed(stop, 5, lambda t: (5.8, 1.0, 0.8), 0.0, 12.0)
    assert acts[:30] == [NONE] * 30 and acts[30] == RESUME  # after the window, not before
    assert acts.count(RESUME) == 2 and acts[-1] == NONE      # the bound, then the watchdog's turn
    # the count stays with the item through a reset (a hold); a new item starts again
    stop.reset()
    assert set(_feed(stop, 5, lambda t: (5.8, 1.0, 0.8), 20.0, 25.0)) == {NONE}
    assert RESUME in _feed(stop, 6, lambda t: (5.8, 1.0, 0.8), 30.0, 35.0, target=(7.0, 1.0, 0.8))
    # a replanned mission reusing seq 6 for another item counts afresh
    assert RESUME in _feed(stop, 6, lambda t: (5.8, 3.0, 0.8), 40.0, 45.0, target=(7.0, 3.0, 0.8))


def test_inside_the_cell_off_height_or_getting_closer_is_never_resumed():
    stop = ShortStop(ResumeConfig(cell_m=2.0, window_s=3.0))
    assert set(_feed(stop, 1, lambda t: (6.1, 1.0, 0.8), 0.0, 6.0)) == {NONE}      # in the cell
    assert set(_feed(stop, 2, lambda t: (5.8, 1.0, 1.5), 10.0, 16.0)) == {NONE}    # climbing
    assert set(_feed(stop, 3, lambda t: (3.0 + 0.2 * (t - 20.0), 1.0, 0.8), 20.0, 30.0)) == {NONE}


def _clear_fault_on_hold(sim, stop: threading.Event) -> threading.Thread:
    """PX4's standoff ends with the hold: it flies the item on a new line from where the
    vehicle is. The fault is cleared the first time the simulated vehicle holds in the mission
    (not the hold that ends the take-off)."""
    def run() -> None:
        while not stop.wait(0.01):
            modes = [m for _, m in list(sim.mode_changes)]
            if "AUTO.MISSION" in modes and "AUTO.LOITER" in modes[modes.index("AUTO.MISSION"):]:
                with sim._lock:
                    sim.faults.hold_short_m = 0.0
                return
    t = threading.Thread(target=run, daemon=True)
    t.start()
    return t


@pytest.mark.parametrize("cured", [True, False], ids=["hold-cures", "never-cured"])
def test_a_vehicle_left_short_of_an_item_outside_its_cell_is_held_and_resumed(cured, caplog):
    # 1.2 m short of every item: outside the item's cell. The old bridge (no resume) stalls at
    # the first such item and lands: "no progress toward" after the watchdog's timeout.
    sim = start_sim(FaultConfig(hold_short_m=1.2), max_speed_m_s=4.0, max_climb_m_s=10.0,
                    **PRODUCT)
    bridge = start_bridge(sim, "mission", param_check="off", limits={"max_speed_m_s": 2.0},
                          mission_nudge_s=1.0,
                          progress=WatchdogConfig(timeout_s=5.0, action="land"))
    caplog.set_level("WARNING", logger="skypilot.mavlink.bridge")
    done = threading.Event()
    try:
        assert bridge.submit_plan(ROW).ok
        assert bridge.start().ok
        if cured:
            _clear_fault_on_hold(sim, done)
        assert wait_until(lambda: "plan complete" in bridge.status().status_text
                          or bool(bridge.status().stalled), 90.0), bridge.status()
        said = [r.getMessage() for r in caplog.records]
        resumed = [m for m in said if "outside its cell, without getting closer" in m]
        if cured:
            assert not bridge.status().stalled, (bridge.status().stalled, said)
            assert bridge.status().cells_reached == len(ROW)
            assert len(resumed) == 1 and "resuming from item 2 (resume 1 of 2)" in resumed[0], said
            # 1.2 m short as the fault holds it, give or take the centimetre PX4's acceleration (the
            # sim's 3 m/s^2) leaves as the vehicle brakes onto the point
            stays = float(resumed[0].split("PX4 stays ")[1].split(" m from it")[0])
            assert 1.05 <= stays <= 1.3, resumed[0]  # and outside its cell (over 1 m from its centre)
            assert any("stopped short (hold ACCEPTED), on to item 2" in m for m in said), said
            return
        assert len(resumed) == 2 and "resume 2 of 2" in resumed[1], said
        assert "no progress toward" in bridge.status().stalled
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 10.0), sim.snapshot()["mode"]
    finally:
        done.set()
        bridge.close()
        sim.stop()
