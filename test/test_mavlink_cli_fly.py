"""``skypilot mavlink arm | takeoff | start | hold | land | fly`` against the simulated PX4,
through the real CLI entry point: outcomes printed with PX4's own reason on refusal."""

from __future__ import annotations

import json
import time

import pytest
from test_mavlink_support import BOOTED, EXACT_HEIGHT, RANGE_HEIGHT, lawnmower, start_sim, wait_until

from skypilot.cli import main

ORIGIN = "47.397742,8.545594"


def _run(sim, *argv):
    return main(["mavlink", *argv, "--url", sim.url_for_client, "--connect-timeout", "5"])


def test_arm_refused_prints_px4s_reasons(capsys):
    sim = start_sim(estimator_startup_s=3600.0)  # PX4 still starting: arming refused
    try:
        assert wait_until(lambda: sim.sim_time > 2.5, 5.0)  # a check report went out
        rc = _run(sim, "arm")
        out = capsys.readouterr().out
        assert rc == 1
        assert "TEMPORARILY_REJECTED" in out
        assert "Arming denied: Resolve system health failures first" in out
        assert "No valid local position estimate" in out
        assert not sim.snapshot()["armed"]
    finally:
        sim.stop()


def test_arm_nav_dll_act_without_gcs_says_so(capsys, caplog):
    sim = start_sim(**BOOTED, params={"NAV_DLL_ACT": 2})
    try:
        rc = _run(sim, "arm")  # by default no GCS identity: PX4's reason comes as an event
        out = capsys.readouterr().out
        assert rc == 1 and "No connection to the ground control station" in out
        rc = _run(sim, "arm", "--no-gcs-heartbeat")  # the old flag, still accepted: the default
        assert rc == 1 and not sim.snapshot()["armed"], capsys.readouterr().out
        rc = _run(sim, "arm", "--gcs-heartbeat")  # asked for: PX4 takes us for its data link
        out = capsys.readouterr().out
        assert rc == 0 and sim.snapshot()["armed"], out
        assert "PX4 counts this companion as its GCS link" in caplog.text  # said, as a warning
    finally:
        sim.stop()


def test_takeoff_hold_land_from_the_terminal(capsys):
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, time_scale=4.0, max_climb_m_s=10.0)
    try:
        assert _run(sim, "takeoff", "--altitude", "3.0") == 0, capsys.readouterr().out
        assert wait_until(lambda: sim.snapshot()["pos_ned"][2] < -2.8, 10.0)
        assert _run(sim, "hold") == 0 and sim.snapshot()["mode"] == "AUTO.LOITER"
        assert _run(sim, "land") == 0
        out = capsys.readouterr().out
        assert "land: ACCEPTED" in out
        assert wait_until(lambda: not sim.snapshot()["armed"], 15.0)  # landed, disarmed
    finally:
        sim.stop()


def test_a_slow_takeoff_from_the_terminal_is_handed_to_px4s_hold_only_at_its_altitude(capsys):
    """PX4's AUTO.LOITER holds where the switch finds the vehicle: the take-off's 0.3 m band
    (the mission start's) handed over while still climbing, and the vehicle held 0.28 m low
    (cc38, at load 10: z 2.72 m after "at 3.00 m"). A slow climb puts every poll in that band.
    In sim time at wall speed (time_scale 1, 6 s of climb): at time_scale 4 a loaded machine's late
    loop is 4 times the sim time (physics steps up to 0.8 s, 0.4 m of this climb; z 2.81 m once at
    load 13, s21), so what it measured was the load, not the hand-over."""
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, time_scale=1.0, max_climb_m_s=0.5)
    try:
        rc = _run(sim, "takeoff", "--altitude", "3.0")
        out = capsys.readouterr().out
        snap = sim.snapshot()
        assert rc == 0 and snap["mode"] == "AUTO.LOITER" and abs(snap["pos_ned"][2] + 3.0) <= 0.1, (snap, out)
        time.sleep(1.0)  # and PX4 holds it there
        assert abs(sim.snapshot()["pos_ned"][2] + 3.0) <= 0.1, sim.snapshot()
    finally:
        sim.stop()


@pytest.mark.parametrize("link_mode", ["offboard", "mission"])
def test_a_takeoff_from_the_terminal_is_left_in_px4s_own_hold_at_its_altitude(capsys, link_mode):
    """The take-off climbs in OFFBOARD (either link mode), whose setpoints stream only while the
    command runs: it exited at once and PX4 took their end for an offboard loss (here
    COM_OBL_RC_ACT 4: land). Now the command waits for the altitude and hands PX4 AUTO.LOITER,
    which PX4 keeps without any stream: still there, armed, no failsafe, well after the exit."""
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, time_scale=4.0, max_climb_m_s=10.0,
                    params={"COM_OBL_RC_ACT": 4})
    try:
        rc = _run(sim, "takeoff", "--altitude", "3.0", "--link-mode", link_mode)
        out = capsys.readouterr().out
        assert rc == 0, out
        time.sleep(sim.param("COM_OF_LOSS_T") + 1.5)  # past PX4's offboard-loss timeout
        snap = sim.snapshot()
        assert snap["mode"] == "AUTO.LOITER" and snap["armed"] and not snap["failsafe"], (snap, out)
        assert snap["pos_ned"][2] < -2.7, snap["pos_ned"]
        assert "PX4 holds there on its own" in out, out
    finally:
        sim.stop()


def test_start_flies_the_uploaded_mission_and_refuses_without_one(tmp_path, capsys):
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, params=RANGE_HEIGHT)
    try:
        rc = _run(sim, "start")
        out = capsys.readouterr().out
        assert rc == 1 and "mission mode: TEMPORARILY_REJECTED" in out
        plan = tmp_path / "plan.json"
        plan.write_text(json.dumps(lawnmower(3, 1)))
        assert _run(sim, "upload", "--origin", ORIGIN, "--plan", str(plan)) == 0
        rc = _run(sim, "start")
        out = capsys.readouterr().out
        assert rc == 0 and "arm: ACCEPTED" in out, out
        assert sim.snapshot()["mode"] == "AUTO.MISSION" and sim.snapshot()["armed"]
    finally:
        sim.stop()


def test_fly_a_plan_prints_progress_to_the_end(tmp_path, capsys):
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, params=RANGE_HEIGHT, time_scale=5.0,
                    max_speed_m_s=10.0, max_climb_m_s=10.0)
    try:
        plan = tmp_path / "plan.json"
        plan.write_text(json.dumps(lawnmower(3, 2)))
        rc = _run(sim, "fly", str(plan), "--origin", ORIGIN, "--speed", "5", "--timeout", "60",
                  "--land")
        out = capsys.readouterr().out
        assert rc == 0, out
        assert "6/6 cells" in out
        assert wait_until(lambda: not sim.snapshot()["armed"], 20.0)
    finally:
        sim.stop()


def test_fly_refuses_a_plan_outside_the_field_without_connecting(tmp_path, capsys):
    sim = start_sim(**BOOTED)
    try:
        plan = tmp_path / "plan.json"
        plan.write_text(json.dumps([[0, 0], [1, 0], [1, -1]]))
        rc = _run(sim, "fly", str(plan), "--origin", ORIGIN)
        assert rc == 1 and "outside the geofence" in capsys.readouterr().out
        assert sim.received["HEARTBEAT"] == 0
    finally:
        sim.stop()


def test_status_during_px4s_start_up_says_the_position_is_unknown_and_arm_has_no_height_noise(capsys):
    # PX4 sends no ATTITUDE yet, and no horizontal position (its estimate walks off meanwhile)
    sim = start_sim(estimator_startup_s=3600.0)
    try:
        assert _run(sim, "status") == 0
        out = capsys.readouterr()
        assert "position unknown: no HOME_POSITION yet, or the autopilot has no horizontal" in out.out
        assert "position ENU" not in out.out
        _run(sim, "hold")
        assert "safe 2.50 m" not in capsys.readouterr().err  # no flight at an altitude here
    finally:
        sim.stop()
