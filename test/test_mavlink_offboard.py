"""Flying against the simulated PX4: offboard engagement, a 10x10 coverage plan cell by cell
(at accelerated speed so the test takes seconds), link cut -> hold -> reconnect, missions."""

import math
import threading
import time

import pytest

from skypilot.mavlink import px4
from skypilot.mavlink.commands import CommandClient
from skypilot.mavlink.offboard import OffboardConfig, OffboardStreamer

from test_mavlink_support import lawnmower, start_bridge, start_link, ready_sim, wait_until

# accelerated: the sim may fly 100 m/s, with no acceleration limit (PX4's 3 m/s^2, the sim's
# default, would take minutes over these plans), and the bridge lets setpoints move that fast
FAST_FLIGHT = dict(max_speed_m_s=100.0, max_climb_m_s=50.0, max_acc_m_s2=0.0)


def fast_offboard_bridge(sim, **kw):
    # brakes as hard as it speeds up (offboard_brake_m_s2 0, no stop bound, no edge inset): the
    # defaults for real vehicles would make a 100 m/s test flight crawl into every turn
    return start_bridge(sim, "offboard", limits=dict(max_speed_m_s=100.0),
                        offboard_rate_hz=100.0,
                        **{"offboard_brake_m_s2": 0.0, "offboard_stop_decel_m_s2": 0.0,
                           "offboard_edge_inset_m": 0.0, **kw})


def test_offboard_and_arming_refused_without_stream_accepted_after():
    sim = ready_sim()
    link = start_link(sim, gcs_heartbeat=True)  # the refusal's reason is a text: GCS only
    try:
        cmd = CommandClient(link)
        res = cmd.set_mode("offboard")
        assert res.result == px4.MAV_RESULT_TEMPORARILY_REJECTED
        assert any("offboard signal" in t for t in res.status_text)
        streamer = OffboardStreamer(link, OffboardConfig(rate_hz=20.0))
        streamer.start((0.0, 0.0, 0.0))
        # PX4 9ececfd takes OFFBOARD once it has heard a setpoint within COM_OF_LOSS_T
        # (commander offboardCheck.cpp): it asks nothing of the stream's age (the bridge still
        # warms up, as PX4's docs advise)
        assert wait_until(lambda: sim.setpoints_received >= 1, 5.0)
        assert cmd.set_mode("offboard").ok
        assert cmd.arm(True).ok
        assert wait_until(lambda: sim.snapshot()["armed"] and sim.snapshot()["mode"] == "OFFBOARD", 5.0)
        # the stream is what PX4 asked for: 20 Hz position+yaw in LOCAL_NED; the rate is
        # measured over the time that actually elapsed, in a wide band (the loop drifts under load)
        n0, t0 = sim.setpoints_received, time.monotonic()
        time.sleep(2.0)
        rate = (sim.setpoints_received - n0) / (time.monotonic() - t0)
        assert 12.0 <= rate <= 28.0, rate
        # stopping the stream: PX4 fails safe to hold after COM_OF_LOSS_T (1 s)
        thread = streamer._thread
        assert thread is not None
        t0 = time.monotonic()
        streamer.stop()
        assert not thread.is_alive()  # the loop ended (stop() gives up joining after 1 s)
        assert time.monotonic() - t0 < 2.0  # promptly (generous: a loaded machine)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 5.0)
        assert "offboard signal lost" in sim.snapshot()["failsafe"]
    finally:
        link.close()
        sim.stop()


def test_bridge_arms_only_after_streaming_warmup():
    sim = ready_sim()
    bridge = start_bridge(sim, "offboard")
    try:
        t0 = time.monotonic()
        out = bridge.arm()
        assert out.ok, out.message
        assert time.monotonic() - t0 >= 1.5
        first_sp_to_offboard = [t for t, m in sim.mode_changes if m == "OFFBOARD"][0] - t0
        assert first_sp_to_offboard >= 1.5
        assert sim.snapshot()["armed"]
    finally:
        bridge.close()
        sim.stop()


def test_fly_10x10_coverage_plan_cell_by_cell_with_progress():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = fast_offboard_bridge(sim)
    progress = []
    bridge.on_progress.append(lambda st: progress.append(st.cells_reached))
    try:
        plan = lawnmower()
        assert bridge.submit_plan(plan).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached == 100, 30.0), bridge.status()
        assert wait_until(lambda: not bridge.status().plan_active, 2.0)
        st = bridge.status()
        assert "plan complete: 100 cells" in st.status_text
        assert progress[:3] == [1, 2, 3] and max(progress) == 100  # reported cell by cell
        # it ended over the last cell's centre (1, 19) m ENU, at 0.8 m, and holds there
        x, y, z = st.position_enu
        assert math.hypot(x - 1.0, y - 19.0) < 0.3 and abs(z - 0.8) < 0.3
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 2.0)
    finally:
        bridge.close()
        sim.stop()


def test_link_cut_holds_vehicle_and_bridge_reconnects():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "offboard", link=dict(link_timeout_s=1.0, reconnect_interval_s=0.3),
                          limits=dict(max_speed_m_s=8.0), offboard_rate_hz=50.0)
    try:
        assert bridge.submit_plan(lawnmower()).ok
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 15.0)
        sim.faults.link_cut = True
        # the vehicle: offboard lost for COM_OF_LOSS_T -> hold, and it stays put
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 5.0)
        # it may still be braking into the hold: sample where it holds once it has stopped
        assert wait_until(lambda: math.hypot(*sim.vel) < 0.05, 5.0), sim.vel
        held_at = sim.snapshot()["pos_ned"]
        # the bridge: link lost after link_timeout_s, plan paused
        assert wait_until(lambda: not bridge.status().connected, 3.0)
        # the link's flag drops first, then its callback pauses the plan and says so
        assert wait_until(lambda: "link lost" in bridge.status().status_text and bridge.status().holding, 2.0)
        reached_at_cut = bridge.status().cells_reached
        time.sleep(0.5)
        sim.faults.link_cut = False
        assert wait_until(lambda: bridge.status().connected, 3.0)
        assert wait_until(lambda: "link restored" in bridge.status().status_text, 3.0)
        assert bridge.link.stats.reconnects == 1
        now = sim.snapshot()
        assert now["mode"] == "AUTO.LOITER" and now["armed"]
        assert math.dist(now["pos_ned"], held_at) < 0.1  # held, did not wander off
        assert bridge.status().cells_reached == reached_at_cut
        # resume picks up at the next cell
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached > reached_at_cut, 10.0)
    finally:
        bridge.close()
        sim.stop()


def test_plan_with_one_cell_outside_geofence_rejected_whole_nothing_sent():
    sim = ready_sim()
    for mode in ("mission", "offboard"):
        bridge = start_bridge(sim, mode)
        try:
            before = dict(sim.received)
            plan = lawnmower()[:29] + [(9, 2), (10, 2)]  # x = 10 is one past the east edge
            out = bridge.submit_plan(plan)
            assert not out.ok and "(10, 2)" in out.message and "geofence" in out.message
            time.sleep(0.2)
            after = dict(sim.received)
            for mtype in ("MISSION_COUNT", "MISSION_ITEM_INT", "SET_POSITION_TARGET_LOCAL_NED",
                          "COMMAND_LONG", "MISSION_CLEAR_ALL"):
                assert after.get(mtype, 0) == before.get(mtype, 0), mtype
            assert bridge.status().plan_cells == 0
            assert sim.snapshot()["mission"] == []
        finally:
            bridge.close()
    sim.stop()


def test_mission_mode_flies_plan_with_progress_from_item_reached():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "mission", limits=dict(max_speed_m_s=100.0), acceptance_radius_m=0.3,
                          mission_straight_legs=False)  # an item per cell: progress item by item
    try:
        plan = lawnmower(10, 3)
        out = bridge.submit_plan(plan)
        assert out.ok and "verified" in out.message, out.message
        items = sim.snapshot()["mission"]
        assert len(items) == 31 and items[0].command == px4.MAV_CMD_DO_CHANGE_SPEED
        assert items[0].param2 == pytest.approx(100.0)  # the speed limit travels with the mission
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached == 30, 20.0), bridge.status()
        assert bridge.progress.done and bridge.status().mission_current == 30
    finally:
        bridge.close()
        sim.stop()


def _keep_outside(sim, pos: list[float], done: threading.Event) -> threading.Thread:
    """Something outside the bridge (a GCS, a gust) keeps the vehicle at ``pos`` until ``done``.
    One push is not a breach that persists: at 100 m/s the sim's OFFBOARD flies back inside
    within a step, and a loaded machine's hold arrived after it had (clean clone cc36: held,
    the breach over, rightly no land)."""
    def push() -> None:
        while not done.is_set():
            sim.pos = list(pos)
            done.wait(0.01)
    thread = threading.Thread(target=push, daemon=True)
    thread.start()
    return thread


def test_geofence_breach_holds_then_lands_if_it_persists():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "offboard", limits=dict(land_after_breach_s=0.5))
    done = threading.Event()
    try:
        assert bridge.arm().ok
        t0 = time.monotonic()
        pusher = _keep_outside(sim, [-5.0, -5.0, -1.0], done)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 1.0)
        assert time.monotonic() - t0 < 0.5
        assert "geofence breach" in bridge.status().status_text
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 3.0)
        done.set()
        pusher.join()
        changes = {name: t for t, name in sim.mode_changes if t >= t0}
        assert changes["AUTO.LAND"] - changes["AUTO.LOITER"] >= 0.45  # the hold lasted land_after_breach_s
    finally:
        done.set()
        bridge.close()
        sim.stop()


def test_services_hold_land_rtl_clear_and_takeoff():
    sim = ready_sim(**FAST_FLIGHT, time_scale=4.0)  # the landing at the end, 4x faster
    bridge = start_bridge(sim, "mission", limits=dict(max_speed_m_s=100.0))
    try:
        assert not bridge.takeoff(5.0).ok  # above the 3 m band: refused before sending
        out = bridge.takeoff(1.5)
        assert out.ok, out.message
        assert wait_until(lambda: abs(sim.snapshot()["pos_ned"][2] + 1.5) < 0.1, 15.0)  # a loaded 2-core box
        assert bridge.hold().ok and sim.snapshot()["mode"] == "AUTO.LOITER"
        assert bridge.submit_plan(lawnmower(3, 1)).ok
        assert bridge.clear_mission().ok and sim.snapshot()["mission"] == []
        assert not bridge.start().ok  # nothing to fly
        assert bridge.rtl().ok
        assert "AUTO.RTL" in [m for _, m in sim.mode_changes]  # (then LAND: home is right below)
        assert bridge.land().ok
        assert wait_until(lambda: not sim.snapshot()["armed"], 10.0)  # landed, auto-disarmed
    finally:
        bridge.close()
        sim.stop()


def test_mission_mode_link_loss_vehicle_flies_on_and_bridge_reports_return():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "mission", link=dict(link_timeout_s=0.5, reconnect_interval_s=0.2),
                          limits=dict(max_speed_m_s=5.0))
    try:
        assert bridge.submit_plan(lawnmower(10, 2)).ok and bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached >= 1, 10.0)
        sim.faults.link_cut = True
        assert wait_until(lambda: not bridge.status().connected, 2.0)
        # the link-loss callback runs just after `connected` drops: wait for its status text
        assert wait_until(lambda: "PX4 continues" in bridge.status().status_text, 1.0)
        current = sim.snapshot()["mission_current"]
        assert wait_until(lambda: sim.snapshot()["mission_current"] > current, 5.0)  # flies on
        sim.faults.link_cut = False
        assert wait_until(lambda: "link restored" in bridge.status().status_text, 3.0)
        assert "differs" not in bridge.status().status_text  # re-pulled: still our mission
        assert sim.snapshot()["mode"] == "AUTO.MISSION"
    finally:
        bridge.close()
        sim.stop()


def test_dense_waypoint_plan_flown_and_one_point_outside_rejects_it_whole():
    sim = ready_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "mission", limits=dict(max_speed_m_s=100.0),
                          mission_straight_legs=False)  # every sub-cell point an item
    try:
        # a 3 x 3 sub-cell sweep of cell (1, 1) (2..4 m), then on to the centre of cell (2, 1)
        sweep = [(2.333 + 0.667 * (i if j % 2 == 0 else 2 - i), 2.333 + 0.667 * j)
                 for j in range(3) for i in range(3)]
        pts = sweep + [(4.0, 3.667), (5.0, 3.0)]
        before = sim.received["MISSION_COUNT"]
        # the same sweep in an edge cell comes within 0.33 m of the edge: inside the 0.5 m margin
        edge = [(x - 2.0, y - 2.0) for x, y in sweep]
        bad = bridge.submit_points(edge)
        assert not bad.ok and "outside the geofence" in bad.message and "point 0 " in bad.message
        jump = bridge.submit_points([(1.0, 1.0), (5.0, 1.0)])
        assert not jump.ok and "jump of 4.00 m" in jump.message
        assert sim.received["MISSION_COUNT"] == before and sim.snapshot()["mission"] == []
        # from cell (0, 0) PX4 would fly diagonally into cell (1, 1): refused, nothing uploaded
        # (once the vehicle's cell is known: after the sim's first 1 Hz ESTIMATOR_STATUS; before
        # it a plan is taken unanchored and checked at the start)
        assert wait_until(lambda: bridge.position_enu() is not None, 3.0)
        diag = bridge.submit_points(pts)
        assert not diag.ok and "not at or next to the vehicle's cell (0, 0)" in diag.message
        assert sim.received["MISSION_COUNT"] == before
        sim.pos = [3.2, 2.6, 0.0]  # NED: the vehicle stands in cell (1, 1), off its centre
        assert wait_until(lambda: (p := bridge.status().position_enu) is not None
                          and math.hypot(p[0] - 2.6, p[1] - 3.2) < 0.05, 2.0)
        out = bridge.submit_points(pts)
        assert out.ok, out.message
        mission = sim.snapshot()["mission"]
        # DO_CHANGE_SPEED, the anchor (the centre of the vehicle's cell), then the points
        assert len(mission) == len(pts) + 2
        anchor = bridge._frame.field.geo_to_enu(mission[1].x / 1e7, mission[1].y / 1e7)
        assert anchor[0] == pytest.approx(3.0, abs=0.01) and anchor[1] == pytest.approx(3.0, abs=0.01)
        assert bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached == len(pts), 10.0), bridge.status()
        # position telemetry (50 Hz) may trail the last MISSION_ITEM_REACHED by a tick
        assert wait_until(lambda: math.hypot(bridge.status().position_enu[0] - 5.0,
                                             bridge.status().position_enu[1] - 3.0) < 0.35, 1.0)
    finally:
        bridge.close()
        sim.stop()


def test_offboard_refused_for_now_is_asked_again_until_px4_accepts():
    # on a loaded companion the 20 Hz stream thread can starve past PX4's 0.5 s and PX4 answers
    # TEMPORARILY_REJECTED twice in a row (seen in a full suite run): the bridge asks again
    # (three more times, half a warm-up apart) instead of giving up after one retry
    from skypilot.mavlink.commands import CommandResult

    sim = ready_sim(**FAST_FLIGHT)
    bridge = fast_offboard_bridge(sim)
    real = bridge.commands.set_mode
    asked: list[int] = []

    def flaky(mode, *a, **kw):
        if mode == "offboard":
            asked.append(1)
            if len(asked) <= 2:
                return CommandResult(176, px4.MAV_RESULT_TEMPORARILY_REJECTED, 1)
        return real(mode, *a, **kw)

    bridge.commands.set_mode = flaky
    try:
        out = bridge.takeoff(1.0)
        assert out.ok, out.message
        assert len(asked) == 3
        assert wait_until(lambda: sim.snapshot()["mode"] == "OFFBOARD", 5.0)
    finally:
        bridge.close()
        sim.stop()
