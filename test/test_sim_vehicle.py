"""The simulated PX4 itself: the behaviour the bridge tests rely on must be real."""

import math
import time

import pytest
from test_mavlink_support import BOOTED, EXACT_HEIGHT, start_link, start_sim, wait_until

from skypilot.errors import RefusedInputError
from skypilot.mavlink import px4
from skypilot.mavlink.commands import CommandClient
from skypilot.mavlink.mission import MissionClient, waypoint_mission
from skypilot.mavlink.params import read_param
from skypilot.mavlink.transport import UdpTransport, parse_url
from skypilot.sim.faults import FaultConfig, FaultyTransport
from skypilot.sim.vehicle import SimConfig, SimVehicle

# these test the sim's flight and protocol, not PX4's start-up: booted, exact height
FAST = dict(max_speed_m_s=50.0, max_climb_m_s=20.0, **BOOTED, **EXACT_HEIGHT)


def _home_points(n):
    return [(47.397742 + 1.8e-5 * i, 8.545594) for i in range(n)]  # ~2 m apart, northwards


def test_arming_checks_and_disarm_in_air_denied():
    sim = start_sim(**FAST, time_scale=4.0)  # landing and COM_DISARM_LAND run 4x faster
    link = start_link(sim, gcs_heartbeat=True)  # "not landed" below is a text: sent to a GCS only
    try:
        cmd = CommandClient(link)
        assert cmd.set_mode("mission").result == px4.MAV_RESULT_TEMPORARILY_REJECTED  # no mission
        assert cmd.arm().ok  # hold on the ground: armable
        assert cmd.takeoff(488.0 + 2.0).ok
        assert wait_until(lambda: sim.snapshot()["pos_ned"][2] < -1.9, 3.0)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 2.0)  # after takeoff
        res = cmd.arm(False)
        assert res.result == px4.MAV_RESULT_DENIED and any("not landed" in t for t in res.status_text)
        assert cmd.set_mode("land").ok
        assert wait_until(lambda: not sim.snapshot()["armed"], 10.0)  # lands, disarms
    finally:
        link.close()
        sim.stop()


def test_manual_modes_refused_without_rc_and_unknown_mode_denied():
    sim = start_sim()
    link = start_link(sim)
    try:
        cmd = CommandClient(link)
        assert cmd.set_mode("POSCTL").result == px4.MAV_RESULT_TEMPORARILY_REJECTED
        assert cmd.command_long(px4.MAV_CMD_DO_SET_MODE, (1.0, 9.0, 0.0)).result == px4.MAV_RESULT_DENIED
        assert cmd.command_long(31337).result == px4.MAV_RESULT_UNSUPPORTED
    finally:
        link.close()
        sim.stop()


def test_mission_flies_with_implicit_takeoff_and_reports_each_item():
    sim = start_sim(**FAST, reached_repeats=3)
    link = start_link(sim)
    reached = []
    link.add_handler(lambda m: reached.append(m.seq) if m.get_type() == "MISSION_ITEM_REACHED" else None)
    try:
        items = waypoint_mission(_home_points(4), 1.0, 0.3, speed_m_s=10.0)
        assert MissionClient(link).upload(items).ok
        cmd = CommandClient(link)
        assert cmd.set_mode("mission").ok and cmd.arm().ok
        assert wait_until(lambda: sim.snapshot()["mission_done"], 10.0)
        n, e, d = sim.snapshot()["pos_ned"]
        assert math.hypot(n - 6.0, e) < 0.35 and abs(d + 1.0) < 0.1
        time.sleep(0.1)
        assert sorted(set(reached)) == [1, 2, 3, 4]      # DO_CHANGE_SPEED (0) is not "reached"
        assert len(reached) > len(set(reached))            # repeated, as PX4 does
        assert "Mission finished, loitering" in sim.statustexts
    finally:
        link.close()
        sim.stop()


def test_offboard_loss_failsafe_action_follows_com_obl_rc_act():
    sim = start_sim(**BOOTED, params={"COM_OBL_RC_ACT": 4, "COM_OF_LOSS_T": 0.5})  # 4 = land
    link = start_link(sim)
    try:
        from skypilot.mavlink.offboard import OffboardStreamer
        st = OffboardStreamer(link)
        st.start((0.0, 0.0, -1.0))
        assert wait_until(sim.offboard_signal_ok, 5.0)  # PX4's rule: a setpoint heard lately
        cmd = CommandClient(link)
        assert cmd.set_mode("offboard").ok and cmd.arm().ok
        st.stop()
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 5.0)
    finally:
        link.close()
        sim.stop()


def test_data_link_loss_action_when_enabled():
    sim = start_sim(**BOOTED, params={"NAV_DLL_ACT": 1, "COM_DL_LOSS_T": 1})  # hold after 1 s
    link = start_link(sim, gcs_heartbeat=True)  # the data link PX4 watches is a GCS's heartbeat
    try:
        cmd = CommandClient(link)
        assert cmd.arm().ok and cmd.takeoff(490.0).ok
        sim.faults.drop_in = 1.0  # the vehicle stops hearing us
        assert wait_until(lambda: sim.snapshot()["failsafe"] == "data link lost", 3.0)
        assert sim.snapshot()["mode"] == "AUTO.LOITER"
    finally:
        link.close()
        sim.stop()


def test_params_read_and_set_bytewise_ints():
    sim = start_sim(params={"GF_ACTION": 3})
    link = start_link(sim)
    try:
        assert read_param(link, "GF_ACTION") == 3.0
        assert read_param(link, "COM_OF_LOSS_T") == pytest.approx(1.0)
        assert read_param(link, "NO_SUCH_PARAM", timeout_s=0.1, retries=0) is None
    finally:
        link.close()
        sim.stop()


def test_horizontal_geofence_param():
    # At 4 m/s, not FAST's 50: the sim steps by the time that passed (at most 0.2 s), so the
    # breach is seen at most 0.8 m past the fence; at 50 m/s one late step under load carried the
    # vehicle 6.0-7.0 m out before the hold (7 of 50 beside four CPU burners)
    sim = start_sim(**{**FAST, "max_speed_m_s": 4.0}, params={"GF_MAX_HOR_DIST": 5.0})
    link = start_link(sim)
    try:
        cmd = CommandClient(link)
        items = waypoint_mission([(47.397742 + 9e-5, 8.545594)], 1.0, 0.3)  # 10 m north
        assert MissionClient(link).upload(items).ok
        assert cmd.set_mode("mission").ok and cmd.arm().ok
        assert wait_until(lambda: sim.snapshot()["failsafe"] == "geofence breached", 15.0)
        assert sim.snapshot()["mode"] == "AUTO.LOITER"  # GF_ACTION 2 = hold
        assert math.hypot(*sim.snapshot()["pos_ned"][:2]) < 6.0
    finally:
        link.close()
        sim.stop()


def test_fault_transport_counts_and_is_seeded():
    class Sink:
        def __init__(self):
            self.sent = []

        def send(self, d):
            self.sent.append(d)

        def recv(self, t):
            return b"x"

        def close(self):
            pass

        local_address = ("", 0)

    def run(seed):
        sink = Sink()
        ft = FaultyTransport(sink, FaultConfig(drop_out=0.2, duplicate=0.1, reorder=0.1, seed=seed))
        for i in range(1000):
            ft.send(i.to_bytes(2, "big"))
        return sink.sent, ft.counters

    a, ca = run(1)
    b, cb = run(1)
    assert a == b and ca == cb  # reproducible
    assert 150 < ca.dropped_out < 250 and ca.duplicated > 50 and ca.reordered > 50
    assert a != sorted(a, key=lambda d: int.from_bytes(d, "big"))  # really reordered
    with pytest.raises(RefusedInputError):
        FaultConfig(drop_in=1.5).validate()


def test_sim_config_validation():
    with pytest.raises(RefusedInputError):
        SimVehicle(SimConfig(url="tcp:1:2"))
    with pytest.raises(RefusedInputError):
        SimVehicle(SimConfig(params={"NOT_A_PX4_PARAM": 1}))
    t = UdpTransport(parse_url("udpin:127.0.0.1:0"))  # port 0: a free port, reported back
    try:
        assert t.local_address[1] > 0
    finally:
        t.close()
