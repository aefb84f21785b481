"""The simulated vehicle behaves as PX4 was measured to (issue 21 item 7): texts only to a GCS,
chunked; EVENTs for refusals; the estimator start-up; home re-set at arming; the height
estimate with and without the range finder; NAV_DLL_ACT without a GCS."""

from __future__ import annotations

import math

from test_mavlink_support import BOOTED, EXACT_HEIGHT, start_link, start_sim, wait_until

from skypilot.mavlink import events_wire, px4
from skypilot.mavlink import px4_events as ev
from skypilot.mavlink.commands import CommandClient
from skypilot.mavlink.statustext import TextAssembler
from skypilot.sim.vehicle import MAV_SYS_STATUS_PREARM_CHECK, SENSOR_BITS


def _collect(link, types, seconds):
    got = []
    with link.subscribe(types) as sub:
        import time
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            m = sub.get(deadline - time.monotonic())
            if m is not None:
                got.append(m)
    return got


def test_statustext_only_reaches_a_link_that_heartbeats_as_a_gcs():
    sim = start_sim(estimator_startup_s=3600.0)  # arming refused: PX4 explains
    onboard = start_link(sim, gcs_heartbeat=False)
    try:
        with onboard.subscribe({"STATUSTEXT", "EVENT"}) as sub:
            res = CommandClient(onboard).arm()
            assert res.result == px4.MAV_RESULT_TEMPORARILY_REJECTED
            kinds = set()
            while (m := sub.get(0.3)) is not None:
                kinds.add(m.get_type())
        assert "STATUSTEXT" not in kinds and "EVENT" in kinds  # events reach every link
        assert sim.texts_sent == 0
        gcs = start_link(sim, gcs_heartbeat=True)  # a second client, heartbeating as a GCS
        try:
            assert wait_until(lambda: sim.gcs_addresses(), 3.0)
            res = CommandClient(gcs).arm()
            assert "Arming denied: Resolve system health failures first" in res.status_text
        finally:
            gcs.close()
    finally:
        onboard.close()
        sim.stop()


def test_long_texts_arrive_in_50_character_chunks_with_one_id():
    sim = start_sim(**BOOTED)
    link = start_link(sim, gcs_heartbeat=True)  # texts go only to a GCS
    try:
        assert wait_until(lambda: sim.gcs_addresses(), 3.0)
        text = "Mission item 7 of 12: altitude 0.8 m is below the safe minimum for baro height"
        with link.subscribe({"STATUSTEXT"}) as sub:
            with sim._lock:
                sim._text(text, 4)
            chunks = [sub.get(2.0), sub.get(2.0)]
        assert all(c is not None for c in chunks)
        assert [c.chunk_seq for c in chunks] == [0, 1] and chunks[0].id == chunks[1].id
        assert len(chunks[0].text) == 50
        asm = TextAssembler()
        assert asm.add(chunks[0]) == [] and [t.text for t in asm.add(chunks[1])] == [text]
    finally:
        link.close()
        sim.stop()


def test_refused_arm_sends_px4_events_and_request_event_resends_them():
    sim = start_sim(estimator_startup_s=3600.0)
    link = start_link(sim, gcs_heartbeat=False)
    try:
        with link.subscribe({"EVENT"}) as sub:
            assert not CommandClient(link).arm().ok
            events = []
            while (m := sub.get(0.5)) is not None:
                events.append(m)
        ids = [m.id for m in events]
        assert ev.event_id("commander_arm_denied_resolve_failures") in ids
        assert not any(m.get_type() == "STATUSTEXT" for m in events)
        # the reasons: PX4's periodic arming check report, as measured on PX4 SITL
        report = _collect(link, {"EVENT"}, 2.5)  # every 2 s while the estimator starts
        names = [ev.decode_event_message(m).name for m in report]
        assert names[0] == "commander_arming_check_summary" or "commander_arming_check_summary" in names
        assert "check_modes_local_pos" in names and "commander_health_summary" in names
        check = next(m for m in report if m.id == ev.event_id("check_modes_local_pos"))
        decoded = ev.decode_event_message(check)
        assert decoded.text() == "No valid local position estimate" and decoded.level_name == "error"
        assert decoded.values == (0xFFFFFFFF, 17)  # all modes, health component 17 (PX4's args)
        seq = check.sequence
        with link.subscribe({"EVENT", "RESPONSE_EVENT_ERROR"}) as sub:
            link.send(events_wire.RequestEvent(1, 1, seq, seq))
            again = sub.get(2.0)
            assert again is not None and again.get_type() == "EVENT" and again.sequence == seq
            link.send(events_wire.RequestEvent(1, 1, (seq + 1000) & 0xFFFF, (seq + 1000) & 0xFFFF))
            err = sub.get(2.0)
            assert err is not None and err.get_type() == "RESPONSE_EVENT_ERROR"
        assert _collect(link, {"CURRENT_EVENT_SEQUENCE"}, 3.5)  # announced every 3 s
    finally:
        link.close()
        sim.stop()


def test_estimator_start_up_refuses_arming_and_shows_in_sys_status():
    sim = start_sim(estimator_startup_s=4.0)
    link = start_link(sim)
    try:
        with link.subscribe({"SYS_STATUS"}) as sub:
            st = sub.get(3.0)
        assert st is not None and not st.onboard_control_sensors_health & MAV_SYS_STATUS_PREARM_CHECK
        assert st.onboard_control_sensors_present & SENSOR_BITS["position"]
        assert not st.onboard_control_sensors_health & SENSOR_BITS["position"]
        cmd = CommandClient(link)
        assert wait_until(lambda: link.reports.checks, 3.0)  # PX4's check report came
        early = cmd.arm()
        assert early.result == px4.MAV_RESULT_TEMPORARILY_REJECTED
        assert "No valid local position estimate (AUTO.LOITER)" in early.status_text
        assert wait_until(lambda: sim.estimator_ready(), 8.0)
        with link.subscribe({"SYS_STATUS"}) as sub:
            st = sub.get(3.0)
        assert st is not None and st.onboard_control_sensors_health & MAV_SYS_STATUS_PREARM_CHECK
        assert cmd.arm().ok
    finally:
        link.close()
        sim.stop()


def test_start_up_default_is_px4s_thirty_seconds():
    sim = start_sim()
    try:
        assert sim.config.estimator_startup_s >= 30.0 and not sim.estimator_ready()
        assert sim.prearm_failure() == "No valid attitude estimate"
    finally:
        sim.stop()


def test_home_is_re_set_at_arming_by_the_height_error():
    sim = start_sim(**BOOTED, baro_bias_m=0.6, baro_swing_m=0.0)
    link = start_link(sim)
    try:
        with link.subscribe({"HOME_POSITION"}) as sub:
            before = sub.get(3.0)
            assert CommandClient(link).arm().ok
            after = None
            while (m := sub.get(2.0)) is not None:
                if m.altitude != before.altitude:
                    after = m
                    break
        assert before is not None and after is not None
        assert math.isclose((before.altitude - after.altitude) / 1000.0, 0.6, abs_tol=0.01)
        assert math.isclose(after.z, 0.6, abs_tol=0.01)  # home's NED z: the estimate at arming
    finally:
        link.close()
        sim.stop()


def _fly_and_sample(params, seconds=2.0):
    sim = start_sim(**BOOTED, max_climb_m_s=10.0, time_scale=10.0, params=params)
    link = start_link(sim)
    try:
        cmd = CommandClient(link)
        assert cmd.arm().ok and cmd.takeoff(488.0 + 1.0).ok
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 5.0)
        errors, ranges = [], []
        with link.subscribe({"DISTANCE_SENSOR"}) as sub:
            import time
            end = time.monotonic() + seconds  # 20 s of sim time at 10x
            while time.monotonic() < end:
                snap = sim.snapshot()
                errors.append(snap["pos_ned"][2] - snap["truth_ned"][2])
                m = sub.get(0.05)
                if m is not None:
                    ranges.append((m.current_distance / 100.0, -sim.snapshot()["truth_ned"][2]))
        return errors, ranges
    finally:
        link.close()
        sim.stop()


def test_height_estimate_wanders_without_the_range_finder_and_not_with_it():
    errors, ranges = _fly_and_sample({})  # PX4's default height source
    assert max(abs(e) for e in errors) > 0.5
    assert ranges and all(abs(r - truth) < 0.05 for r, truth in ranges)  # the finder: truth
    errors, _ = _fly_and_sample({"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2})
    assert max(abs(e) for e in errors) <= 0.13


def test_nav_dll_act_refuses_arming_without_a_gcs_heartbeat():
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, params={"NAV_DLL_ACT": 2})
    onboard = start_link(sim, gcs_heartbeat=False)
    try:
        with onboard.subscribe({"EVENT"}) as sub:
            res = CommandClient(onboard).arm()
            assert res.result == px4.MAV_RESULT_TEMPORARILY_REJECTED
            ids = set()
            while (m := sub.get(0.3)) is not None:
                ids.add(m.id)
        assert ev.event_id("commander_arm_denied_resolve_failures") in ids
        assert "No connection to the ground control station (AUTO.LOITER)" in res.status_text
    finally:
        onboard.close()
    link = start_link(sim, gcs_heartbeat=True)
    try:
        assert wait_until(lambda: sim.gcs_addresses(), 3.0)
        assert CommandClient(link).arm().ok
    finally:
        link.close()
        sim.stop()


def test_sim_cli_knobs_refuse_bad_input_with_one_line(capsys):
    from skypilot.cli import main
    for argv, named in ((["--param", "NAV_DLL_ACT"], "--param"), (["--param", "BOGUS=1"], "BOGUS"),
                        (["--startup", "-1"], "--startup"), (["--startup", "nan"], "--startup")):
        rc = main(["sim", "vehicle", "--url", "udpin:127.0.0.1:0", "--duration", "0.1", *argv])
        err = capsys.readouterr().err.strip().splitlines()
        assert rc == 2 and len(err) == 1 and named in err[0], (argv, err)


def test_sim_cli_starts_px4_like_or_booted_with_the_range_finder(capsys):
    from skypilot.cli import main
    rc = main(["sim", "vehicle", "--url", "udpin:127.0.0.1:0", "--duration", "0.3", "--startup", "0",
               "--range-height", "--param", "NAV_DLL_ACT=2"])
    assert rc == 0 and "AUTO.LOITER" in capsys.readouterr().out


def test_no_attitude_or_global_position_until_the_estimator_is_ready():
    sim = start_sim(estimator_startup_s=3.0)
    link = start_link(sim)  # locks on LOCAL_POSITION_NED / SYS_STATUS, as on PX4 SITL
    try:
        early = _collect(link, {"ATTITUDE", "GLOBAL_POSITION_INT", "LOCAL_POSITION_NED"}, 1.0)
        kinds = {m.get_type() for m in early}
        assert not sim.estimator_ready() and kinds == {"LOCAL_POSITION_NED"}
        assert wait_until(lambda: sim.estimator_ready(), 5.0)
        later = {m.get_type() for m in _collect(link, {"ATTITUDE", "GLOBAL_POSITION_INT"}, 1.0)}
        assert later == {"ATTITUDE", "GLOBAL_POSITION_INT"}
    finally:
        link.close()
        sim.stop()


def test_home_moves_every_two_seconds_while_disarmed_during_start_up():
    sim = start_sim(estimator_startup_s=60.0, time_scale=4.0, baro_swing_m=1.6)
    link = start_link(sim)
    try:
        homes = {m.altitude for m in _collect(link, {"HOME_POSITION"}, 3.0)}  # 12 sim seconds
        assert len(homes) >= 3  # a new home (altitude) every 2 s, as PX4 SITL re-homed
    finally:
        link.close()
        sim.stop()


def test_failsafes_are_told_as_px4_events_and_reach_the_command_side():
    sim = start_sim(**BOOTED, **EXACT_HEIGHT, params={"NAV_DLL_ACT": 3, "COM_DL_LOSS_T": 1})
    link = start_link(sim, gcs_heartbeat=True)  # heartbeats as a GCS too: PX4's data link
    try:
        cmd = CommandClient(link)
        assert cmd.arm().ok and cmd.takeoff(490.0).ok
        with link.subscribe({"EVENT"}) as sub:
            sim.faults.drop_in = 1.0  # the vehicle stops hearing its GCS
            event = None
            import time
            deadline = time.monotonic() + 4.0
            while event is None and time.monotonic() < deadline:
                m = sub.get(0.2)
                if m is not None and m.id == ev.event_id("commander_failsafe_enter"):
                    event = ev.decode_event_message(m)
        assert event is not None and event.text() == "GCS connection loss: switching to land"
        assert sim.snapshot()["mode"] == "AUTO.LAND"
        assert wait_until(lambda: any(r.text == event.text() for r in link.reports.recent), 2.0)
    finally:
        link.close()
        sim.stop()
