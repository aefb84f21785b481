"""Hostile input on the MAVLink side: stray datagrams on every port, junk bytes, well-formed
MAVLink from the wrong sender, spoofed autopilots, NaN in command params and settings.

Issue 9, items 2 (a stray sender hijacks the bridge's udpin link), 3 (a spoofed early HEARTBEAT
wins), 6 (NaN/inf/out-of-range settings), 7 (tracebacks for unknown host, missing device, port
in use) and 8 (the simulated PX4 is stricter than PX4). The acceptance test flies an OFFBOARD
plan while another socket floods the bridge's port at 500 Hz.

The bridge listens (``udpin``) and the simulated vehicle sends to it (``udpout``), as PX4 SITL's
onboard link does: that is the set-up in which a reply goes to whoever the link believes the
autopilot is.
"""

from __future__ import annotations

import logging
import math
import random
import socket
import threading
import time

import pytest
from test_mavlink_support import (
    BOOTED,
    FAST,
    RANGE_HEIGHT,
    lawnmower,
    start_bridge,
    start_link,
    start_sim,
    wait_until,
)

from skypilot.cli import main
from skypilot.errors import RefusedInputError
from skypilot.mavlink import px4
from skypilot.mavlink.bridge import BridgeConfig, VehicleBridge
from skypilot.mavlink.codec import FrameCodec, new_mavlink
from skypilot.mavlink.commands import CommandClient, CommandTimeouts
from skypilot.mavlink.link import LinkConfig
from skypilot.mavlink.mission import MissionItem, MissionTimeouts
from skypilot.mavlink.offboard import OffboardConfig
from skypilot.mavlink.safety import SafetyLimits
from skypilot.sim.faults import FaultConfig
from skypilot.sim.vehicle import MAV_SYS_STATUS_PREARM_CHECK, SENSOR_BITS, SimConfig, SimVehicle
from skypilot.validation import ValidationError

ORIGIN = "47.397742,8.545594"
# flights here test hostile input, not PX4's start-up: booted, and the range finder as height
# reference (what the bridge asks for at its 0.8 m default)
# flights accelerated to seconds (100 m/s, no acceleration limit: at PX4's 3 m/s^2, the sim's
# default, the 10 x 10 plan takes minutes): these tests are about the link, not the physics
FAST_FLIGHT = dict(max_speed_m_s=100.0, max_climb_m_s=50.0, max_acc_m_s2=0.0, params=RANGE_HEIGHT, **BOOTED)


# --- helpers ---------------------------------------------------------------------------------

def frames_from(sysid: int, compid: int = 1) -> FrameCodec:
    return FrameCodec(new_mavlink(sysid, compid))


def hostile_datagrams(seed: int = 0) -> list[bytes]:
    """What a fair but hostile tester throws at a port: junk, a truncated frame, a corrupt CRC,
    an autopilot with another sysid, and frames that claim our autopilot's own sysid/compid
    (from another address) with a wild position and a fake ACK."""
    rng = random.Random(seed)
    other, spoof = frames_from(42), frames_from(1, 1)
    hb = spoof.pack(spoof.mav.heartbeat_encode(2, 12, 128, 6 << 16, 4))  # armed, OFFBOARD
    bad_crc = bytearray(spoof.pack(spoof.mav.attitude_encode(0, 0.0, 0.0, 3.0, 0, 0, 0)))
    bad_crc[-1] ^= 0xFF
    return [
        bytes(rng.randrange(256) for _ in range(rng.randrange(1, 120))),
        b"\xfd\x09\x00\x00",                                   # a frame start, then nothing
        other.pack(other.mav.heartbeat_encode(2, 12, 0, 0, 4)),
        other.pack(other.mav.local_position_ned_encode(0, 500.0, 500.0, -50.0, 0, 0, 0)),
        hb,
        spoof.pack(spoof.mav.local_position_ned_encode(0, -300.0, 200.0, -40.0, 0, 0, 0)),
        spoof.pack(spoof.mav.command_ack_encode(176, 0, 0, 0, 1, 191)),
        spoof.pack(spoof.mav.mission_ack_encode(1, 191, 0, 0)),
        bytes(bad_crc),
    ]


class Flooder:
    """A socket on another port that sends ``datagrams`` round-robin to ``port`` at
    ``rate_hz`` (catching up in bursts when the machine is busy, so the average holds), and
    counts what it receives: a link that answers it has been hijacked."""

    def __init__(self, port: int, datagrams: list[bytes], rate_hz: float = 500.0) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.setblocking(False)
        self.port, self.datagrams, self.rate_hz = port, datagrams, rate_hz
        self.sent = 0
        self.received = 0
        self.started = time.monotonic()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        period = 1.0 / self.rate_hz
        due = time.monotonic()
        while not self._stop.is_set():
            while due <= time.monotonic():
                try:
                    self.sock.sendto(self.datagrams[self.sent % len(self.datagrams)],
                                     ("127.0.0.1", self.port))
                except OSError:
                    pass  # nobody bound there yet
                self.sent += 1
                due += period
            try:
                while True:
                    self.sock.recvfrom(65535)
                    self.received += 1
            except (BlockingIOError, OSError):
                pass
            time.sleep(max(0.0, due - time.monotonic()))

    def rate(self) -> float:
        return self.sent / max(1e-9, time.monotonic() - self.started)

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)
        self.sock.close()


def listening_bridge(link_mode: str = "offboard", link: dict | None = None,
                     limits: dict | None = None, **kw) -> VehicleBridge:
    cfg = BridgeConfig(link=LinkConfig(url="udpin:127.0.0.1:0", **(link or {})),
                       link_mode=link_mode, limits=SafetyLimits(**(limits or {})),
                       param_check="off", **kw)
    return VehicleBridge(cfg).open()


def sending_sim(port: int, **kw) -> SimVehicle:
    """The sim as PX4 SITL's onboard link: it sends to ``port`` (and answers whoever writes)."""
    return SimVehicle(SimConfig(url=f"udpout:127.0.0.1:{port}", **{**FAST, **kw})).start()


def free_udp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


# --- item 2: the udpin link accepts only the autopilot it locked on to ------------------------

def test_stray_sender_on_the_bridge_port_is_counted_never_answered_and_never_redirects():
    bridge = listening_bridge("mission")
    port = bridge.link.local_address[1]
    sim = sending_sim(port, **BOOTED)  # a horizontal position from the start (it is checked below)
    flood = None
    try:
        assert bridge.wait_ready(5.0)
        sim_addr = sim.local_address[1]
        assert bridge.link.autopilot_address == ("127.0.0.1", sim_addr)
        flood = Flooder(port, hostile_datagrams(), rate_hz=200.0)
        # the flood is on and being dropped (about 1.5 s of it at 200 Hz) before we go on
        assert wait_until(lambda: flood.sent >= 300 and bridge.link.stats.rx_other_address > 100, 10.0), \
            (flood.sent, bridge.link.stats)
        hb_before = sim.received["HEARTBEAT"]
        # commands still reach the vehicle and their ACKs come back: the link was not redirected
        assert bridge.commands.request_message(242).ok
        assert wait_until(lambda: sim.received["HEARTBEAT"] > hb_before, 5.0)
        stats = bridge.link.stats
        assert stats.rx_other_address > 100, stats
        assert flood.received == 0  # not one of our frames went to the stray sender
        st = bridge.status()
        # the spoofed frames (sysid 1/1 from another port: armed, OFFBOARD, far away) never landed
        assert st.connected and not st.armed and st.flight_mode == "AUTO.LOITER"
        assert math.hypot(st.position_enu[0], st.position_enu[1]) < 1.0
        assert bridge.link.autopilot_address == ("127.0.0.1", sim_addr)
    finally:
        if flood:
            flood.stop()
        bridge.close()
        sim.stop()


def _fly_while_flooded(plan, timeout_s: float):
    # a 100 m/s flight brakes as hard as it speeds up (offboard_brake_m_s2 0, no stop bound), not
    # at 2 m/s^2
    bridge = listening_bridge(limits=dict(max_speed_m_s=100.0), offboard_rate_hz=100.0,
                              offboard_brake_m_s2=0.0, offboard_stop_decel_m_s2=0.0)
    port = bridge.link.local_address[1]
    sim = sending_sim(port, **FAST_FLIGHT)
    flood = Flooder(port, hostile_datagrams(1), rate_hz=500.0)
    try:
        assert bridge.wait_ready(5.0), bridge.link.heard()
        assert bridge.submit_plan(plan).ok
        assert bridge.start().ok
        done = wait_until(lambda: bridge.status().cells_reached == len(plan), timeout_s)
        st = bridge.status()
        assert done, (st.status_text, sim.snapshot()["failsafe"], bridge.link.stats)
        assert wait_until(lambda: "plan complete" in bridge.status().status_text, 2.0)
        # the vehicle never lost the setpoint stream and ended over the last cell
        assert sim.snapshot()["failsafe"] == "" and sim.snapshot()["armed"]
        assert not any("failsafe: offboard signal lost" in e for _, e in sim.events)
        x, y, _ = bridge.status().position_enu
        cx, cy = plan[-1]
        assert math.hypot(x - (2 * cx + 1), y - (2 * cy + 1)) < 0.35
        # the flood ran at 500 Hz all along, every datagram of it dropped undecoded
        assert flood.rate() > 400.0, flood.rate()
        assert bridge.link.stats.rx_other_address > 0.8 * flood.sent - 50
        assert flood.received == 0
    finally:
        flood.stop()
        bridge.close()
        sim.stop()


def test_offboard_coverage_mission_completes_while_the_bridge_port_is_flooded_at_500hz():
    """ACCEPTANCE (issue 9): the whole 10 x 10 coverage plan, flown in OFFBOARD (accelerated:
    100 m/s setpoints, about 5 s) while another socket floods the bridge's port at 500 Hz."""
    _fly_while_flooded(lawnmower(10, 10), 30.0)


# --- item 3: lock-on that a spoofed early HEARTBEAT cannot win --------------------------------

def _spoof_heartbeats(port: int, sysid: int, compid: int = 1) -> Flooder:
    spoof = frames_from(sysid, compid)
    return Flooder(port, [spoof.pack(spoof.mav.heartbeat_encode(2, 12, 0, 0, 4))], rate_hz=20.0)


@pytest.mark.parametrize("spoof_id", [(42, 1), (1, 1)], ids=["other-sysid", "same-sysid"])
def test_spoofed_early_heartbeat_does_not_win_the_lock_on(spoof_id, caplog):
    bridge = listening_bridge("mission")
    port = bridge.link.local_address[1]
    spoofer = _spoof_heartbeats(port, *spoof_id)
    sim = None
    try:
        # the spoofer's HEARTBEATs arrive first: heard, and for half a second (10 at 20 Hz)
        assert wait_until(lambda: spoofer.sent >= 10
                          and any(f"sysid {spoof_id[0]}" in h for h in bridge.link.heard()), 5.0), \
            bridge.link.heard()
        assert not bridge.link.connected and not bridge.link.locked
        with caplog.at_level(logging.INFO, logger="skypilot.mavlink.link"):
            sim = sending_sim(port)
            assert bridge.wait_ready(5.0)
        assert (bridge.link.target_system, bridge.link.target_component) == (1, 1)
        assert bridge.link.autopilot_address == ("127.0.0.1", sim.local_address[1])
        # the choice is logged, with the reason and who else was heard
        lines = [r.getMessage() for r in caplog.records if "autopilot locked" in r.getMessage()]
        assert len(lines) == 1 and "telemetry" in lines[0] and "also heard" in lines[0], lines
        assert spoofer.received == 0
        # and the link works: a mission round trip with the real vehicle
        items = [MissionItem(0, px4.MAV_CMD_NAV_WAYPOINT, x=473977420, y=85455940, z=1.0)]
        assert bridge.missions.upload(items).ok
    finally:
        spoofer.stop()
        bridge.close()
        if sim:
            sim.stop()


def test_configured_target_sysid_ignores_another_sysid_streaming_everything():
    """With ``target_system`` set, even a spoofer that streams HEARTBEAT and telemetry (it
    passes the telemetry rule) is never taken unless its sysid is the configured one."""
    bridge = listening_bridge("mission", link=dict(target_system=1))
    port = bridge.link.local_address[1]
    fake = frames_from(42)
    spoofer = Flooder(port, [fake.pack(fake.mav.heartbeat_encode(2, 12, 0, 0, 4)),
                             fake.pack(fake.mav.attitude_encode(0, 0, 0, 1.0, 0, 0, 0)),
                             fake.pack(fake.mav.local_position_ned_encode(0, 9, 9, -9, 0, 0, 0))],
                      rate_hz=100.0)
    sim = None
    try:
        time.sleep(0.5)
        assert not bridge.link.locked
        sim = sending_sim(port)
        assert bridge.wait_ready(5.0)
        assert bridge.link.target_system == 1 and spoofer.received == 0
    finally:
        spoofer.stop()
        bridge.close()
        if sim:
            sim.stop()


def test_upload_cli_succeeds_with_a_spoofer_and_a_flood_on_the_port_and_says_who_was_heard(tmp_path, capsys):
    plan = tmp_path / "plan.json"
    plan.write_text("[[0, 0], [1, 0], [2, 0]]")
    port = free_udp_port()
    url = f"udpin:127.0.0.1:{port}"
    spoofer = _spoof_heartbeats(port, 42)
    try:
        # only the spoofer: the message says it was heard and why it was not taken
        rc = main(["mavlink", "upload", "--url", url, "--origin", ORIGIN, "--plan", str(plan),
                   "--connect-timeout", "1"])
        out = capsys.readouterr().out
        assert rc == 1 and "no autopilot locked" in out and "sysid 42" in out, out
        # the vehicle, and on top of the spoofer a 500 Hz flood of junk and spoofed frames
        sim = sending_sim(port, **BOOTED)  # the upload anchors at the vehicle's cell: a position
        flood = Flooder(port, hostile_datagrams(4), rate_hz=500.0)
        try:
            rc = main(["mavlink", "upload", "--url", url, "--origin", ORIGIN, "--plan", str(plan),
                       "--connect-timeout", "5"])
            out = capsys.readouterr().out
            assert rc == 0 and "uploaded" in out and "verified" in out, out
            assert len(sim.snapshot()["mission"]) == 4  # DO_CHANGE_SPEED + 3 cells
            assert main(["mavlink", "status", "--url", url, "--connect-timeout", "5"]) == 0
            out = capsys.readouterr().out
            assert f"autopilot 1/1 at 127.0.0.1:{sim.local_address[1]}" in out, out
            assert "locked on: HEARTBEAT" in out
        finally:
            flood.stop()
            sim.stop()
        assert spoofer.received == 0 and flood.received == 0
    finally:
        spoofer.stop()


def test_after_link_loss_only_the_same_autopilot_locks_on_again():
    bridge = listening_bridge("mission", link=dict(link_timeout_s=0.5, reconnect_interval_s=0.2))
    port = bridge.link.local_address[1]
    sim = sending_sim(port)
    other = None
    try:
        assert bridge.wait_ready(5.0)
        sim.faults.link_cut = True
        assert wait_until(lambda: not bridge.link.connected, 3.0)
        # another vehicle (sysid 7, streaming everything) on the port: not ours
        other = sending_sim(port, sysid=7)
        time.sleep(1.0)
        assert not bridge.link.connected and bridge.link.target_system == 1
        sim.faults.link_cut = False
        assert wait_until(lambda: bridge.link.connected, 3.0)
        assert bridge.link.target_system == 1 and bridge.link.stats.reconnects == 1
        assert bridge.link.autopilot_address == ("127.0.0.1", sim.local_address[1])
        # the vehicle restarts on another port (a restarted SITL): refused (issue 23 item 1: a
        # new address is any sender) until the operator says so, then it locks on there
        sim.stop()
        assert wait_until(lambda: not bridge.link.connected, 3.0)
        sim = sending_sim(port)
        new = ("127.0.0.1", sim.local_address[1])
        assert wait_until(lambda: new in bridge.link.refused_peers, 3.0)
        assert not bridge.link.connected
        assert bridge.link.refused_peers[new].startswith(
            f"127.0.0.1:{sim.local_address[1]} (sysid 1 compid 1")
        bridge.link.accept_new_address()
        assert wait_until(lambda: bridge.link.connected, 3.0)
        assert bridge.link.autopilot_address == ("127.0.0.1", sim.local_address[1])
        assert bridge.commands.request_message(242).ok  # and our frames go there now
    finally:
        bridge.close()
        sim.stop()
        if other:
            other.stop()


# --- the sim's own port ----------------------------------------------------------------------

def test_sim_port_survives_junk_foreign_frames_and_nan_everywhere():
    sim = start_sim()
    host, port = sim.local_address
    spoof = frames_from(255, 190)  # a GCS: the ACKs it provokes are addressed to it, not to us
    nan = math.nan
    bad = hostile_datagrams(2) + [
        spoof.pack(spoof.mav.command_long_encode(1, 1, cmd, 0, nan, nan, nan, nan, nan, nan, nan))
        for cmd in (400, 176, 22, 21, 20, 224, 512, 511, 510, 520, 31337)] + [
        spoof.pack(spoof.mav.set_position_target_local_ned_encode(
            0, 1, 1, 1, 2552, nan, nan, nan, 0, 0, 0, 0, 0, 0, nan, 0)),
        spoof.pack(spoof.mav.param_set_encode(1, 1, b"COM_OF_LOSS_T", nan, 9)),
        spoof.pack(spoof.mav.mission_count_encode(1, 1, 1, 0)),
        spoof.pack(spoof.mav.mission_item_int_encode(1, 1, 0, 6, 16, 0, 1, nan, nan, nan, nan,
                                                     473977420, 85455940, nan, 0)),
    ]
    flood = Flooder(port, bad, rate_hz=500.0)
    try:
        time.sleep(1.5)
        assert sim.alive and sim.loop_errors == 0
        snap = sim.snapshot()
        assert all(math.isfinite(v) for v in snap["pos_ned"]) and not snap["armed"]
        assert math.isfinite(sim.param("COM_OF_LOSS_T")) and sim.snapshot()["mission"] == []
        assert sim.rejected["non-finite setpoint"] > 0 and sim.rejected["non-finite parameter"] > 0
        link = start_link(sim)  # and it still serves a client
        try:
            assert CommandClient(link).request_message(242).ok
        finally:
            link.close()
    finally:
        flood.stop()
        sim.stop()


# --- item 8: the simulated PX4 handles commands as PX4 does ----------------------------------

@pytest.fixture
def sim_and_link():
    sim = start_sim(**BOOTED)
    link = start_link(sim, gcs_heartbeat=True)  # the refusals' reasons below are texts: GCS only
    yield sim, link
    link.close()
    sim.stop()


def test_nan_in_unused_command_params_is_answered_like_px4(sim_and_link):
    sim, link = sim_and_link
    cmd = CommandClient(link, CommandTimeouts(timeout_s=2.0, retries=1))
    nan = math.nan
    # params a command does not use may be NaN (ground-station libraries send them so)
    assert cmd.command_long(px4.MAV_CMD_REQUEST_MESSAGE, (242.0, nan, nan, nan, nan, nan, nan)).ok
    assert cmd.command_long(px4.MAV_CMD_DO_SET_MODE, (1.0, 4.0, 3.0, nan, nan, nan, nan)).ok
    assert cmd.command_long(px4.MAV_CMD_COMPONENT_ARM_DISARM, (1.0, nan, nan, nan, nan, nan, nan)).ok
    assert sim.snapshot()["armed"]
    assert cmd.command_long(px4.MAV_CMD_COMPONENT_ARM_DISARM, (0.0, nan)).ok
    # a NaN where the command needs a value: DENIED with a reason, never silence
    res = cmd.command_long(px4.MAV_CMD_COMPONENT_ARM_DISARM, (nan,))
    assert res.result == px4.MAV_RESULT_DENIED and any("param1" in t for t in res.status_text)
    assert cmd.command_long(px4.MAV_CMD_DO_SET_MODE, (1.0, nan, 0.0)).result == px4.MAV_RESULT_DENIED
    assert not sim.snapshot()["armed"] and sim.loop_errors == 0


def test_every_command_is_acked_failed_when_handling_it_raises(sim_and_link):
    sim, link = sim_and_link

    def broken(*_a, **_k):
        raise ZeroDivisionError("bug in the vehicle")

    sim._arm_disarm = broken
    res = CommandClient(link, CommandTimeouts(timeout_s=2.0, retries=1)).arm(True)
    assert res.result == px4.MAV_RESULT_FAILED and res.attempts == 1
    assert any("failed" in t for t in res.status_text)
    assert sim.alive


def test_sys_status_reports_sensors_and_prearm_check_like_px4(sim_and_link):
    sim, link = sim_and_link

    def sys_status():
        with link.subscribe({"SYS_STATUS"}) as sub:
            msg = sub.get(2.0)
            assert msg is not None
            return msg

    st = sys_status()
    needed = SENSOR_BITS["gyro"] | SENSOR_BITS["accel"] | SENSOR_BITS["mag"] | \
        SENSOR_BITS["baro"] | SENSOR_BITS["gps"] | SENSOR_BITS["ahrs"] | SENSOR_BITS["battery"]
    assert st.onboard_control_sensors_present & needed == needed
    assert st.onboard_control_sensors_enabled & needed == needed
    assert st.onboard_control_sensors_health & needed == needed
    assert not st.onboard_control_sensors_present & SENSOR_BITS["rc"]  # no RC fitted
    assert st.onboard_control_sensors_health & MAV_SYS_STATUS_PREARM_CHECK  # armable in hold
    sim.faults.preflight_fail = "gyro not calibrated"
    assert wait_until(lambda: not sys_status().onboard_control_sensors_health
                      & MAV_SYS_STATUS_PREARM_CHECK, 3.0)
    sim.faults.preflight_fail = ""
    sim.battery_pct = 10.0  # low battery: the battery unhealthy (and enabled), not armable
    assert wait_until(lambda: not sys_status().onboard_control_sensors_health
                      & SENSOR_BITS["battery"], 3.0)
    st = sys_status()
    assert not st.onboard_control_sensors_health & MAV_SYS_STATUS_PREARM_CHECK
    assert st.onboard_control_sensors_enabled & SENSOR_BITS["battery"]


def test_message_interval_capabilities_and_autopilot_version(sim_and_link):
    sim, link = sim_and_link
    cmd = CommandClient(link, CommandTimeouts(timeout_s=2.0, retries=1))
    attitude = 30
    with link.subscribe({"AUTOPILOT_VERSION", "MESSAGE_INTERVAL", "ATTITUDE"}) as sub:
        def next_of(mtype, timeout_s=2.0):
            deadline = time.monotonic() + timeout_s
            while time.monotonic() < deadline:
                m = sub.get(deadline - time.monotonic())
                if m is not None and m.get_type() == mtype:
                    return m
            return None

        assert cmd.command_long(520, (1.0,)).ok  # REQUEST_AUTOPILOT_CAPABILITIES
        ver = next_of("AUTOPILOT_VERSION")
        assert ver is not None and ver.capabilities & px4.mavlink2.MAV_PROTOCOL_CAPABILITY_MISSION_INT
        assert ver.capabilities & px4.mavlink2.MAV_PROTOCOL_CAPABILITY_MAVLINK2
        assert cmd.request_message(148).ok and next_of("AUTOPILOT_VERSION") is not None
        # ATTITUDE off (-1), then its rate asked for, then back to the default (0)
        assert cmd.command_long(511, (attitude, -1.0, math.nan, math.nan, math.nan, math.nan, 0)).ok
        # frames already on their way may still arrive: wait for a 0.6 s gap (never at 50 Hz)
        assert wait_until(lambda: next_of("ATTITUDE", 0.6) is None, 5.0)
        assert cmd.command_long(510, (attitude,)).ok
        assert next_of("MESSAGE_INTERVAL").interval_us == -1
        assert cmd.command_long(511, (attitude, 0.0)).ok
        assert next_of("ATTITUDE") is not None
        assert cmd.command_long(511, (attitude, 100000.0)).ok  # 10 Hz
        assert cmd.command_long(510, (attitude,)).ok
        assert next_of("MESSAGE_INTERVAL").interval_us == 100000
        # a message the vehicle does not stream: FAILED, as PX4 answers it
        assert cmd.command_long(511, (9999.0, 1000.0)).result == px4.MAV_RESULT_FAILED


# --- item 6: settings refuse NaN, inf and out-of-range at load, naming the setting -----------

NAN, INF = math.nan, math.inf


@pytest.mark.parametrize("make, name", [
    (lambda: BridgeConfig(limits=SafetyLimits(max_speed_m_s=NAN)), "max_speed_m_s"),
    (lambda: BridgeConfig(limits=SafetyLimits(max_speed_m_s=INF)), "max_speed_m_s"),
    (lambda: BridgeConfig(limits=SafetyLimits(resolution=NAN)), "resolution"),
    (lambda: BridgeConfig(limits=SafetyLimits(origin=(NAN, 0.0))), "grid_origin_x"),
    (lambda: BridgeConfig(limits=SafetyLimits(max_altitude_m=INF)), "max_altitude_m"),
    (lambda: BridgeConfig(limits=SafetyLimits(land_after_breach_s=NAN)), "land_after_breach_s"),
    (lambda: BridgeConfig(altitude_m=NAN), "altitude_m"),
    (lambda: BridgeConfig(acceptance_radius_m=NAN), "acceptance_radius_m"),
    (lambda: BridgeConfig(offboard_rate_hz=INF), "offboard_rate_hz"),
    (lambda: BridgeConfig(origin_lat=47.0), "origin_lat and origin_lon"),
    (lambda: BridgeConfig(origin_lat=47.0, origin_lon=INF), "origin_lon"),
    (lambda: BridgeConfig(mission=MissionTimeouts(item_s=NAN)), "mission_item_timeout_s"),
    (lambda: BridgeConfig(mission=MissionTimeouts(item_s=-1.0)), "mission_item_timeout_s"),
    (lambda: BridgeConfig(mission=MissionTimeouts(retries=-1)), "mission_retries"),
    (lambda: BridgeConfig(commands=CommandTimeouts(timeout_s=NAN)), "command_timeout_s"),
    (lambda: BridgeConfig(link=LinkConfig(heartbeat_hz=NAN)), "heartbeat_hz"),
    (lambda: BridgeConfig(link=LinkConfig(sysid=300)), "sysid"),
    (lambda: BridgeConfig(hold_s=INF), "hold_s"),
    (lambda: BridgeConfig(watchdog_s=NAN), "watchdog_s"),
])
def test_bridge_settings_refuse_nan_inf_and_out_of_range(make, name):
    with pytest.raises(RefusedInputError, match=name):
        make().validate()


def test_offboard_streamer_and_sim_settings_refuse_nan_inf_and_out_of_range():
    with pytest.raises(RefusedInputError, match="max_speed_m_s"):
        OffboardConfig(max_speed_m_s=NAN).validate()
    for kw, name in ((dict(time_scale=NAN), "time_scale"), (dict(time_scale=INF), "time_scale"),
                     (dict(sysid=300), "sysid"), (dict(max_speed_m_s=INF), "max_speed_m_s"),
                     (dict(telemetry_hz=0.0), "telemetry_hz"),
                     (dict(params={"COM_OF_LOSS_T": NAN}), "COM_OF_LOSS_T")):
        with pytest.raises(ValidationError, match=name):
            SimConfig(**kw).validate()
    with pytest.raises(ValidationError, match="drop_in"):
        FaultConfig(drop_in=NAN).validate()


# --- the CLI: rc 2 and one line on stderr for every hostile flag (items 6 and 7) -------------

def _one_line_rc2(argv, capsys):
    rc = main(argv)
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert rc == 2, (rc, captured.out, err)
    assert len(err.splitlines()) == 1 and "Traceback" not in err and "error" in err, err
    return err


@pytest.mark.parametrize("flags, named", [
    (["--speed", "nan"], "--speed"), (["--speed", "inf"], "--speed"),
    (["--speed", "0"], "--speed"), (["--item-timeout", "nan"], "--item-timeout"),
    (["--item-timeout", "-1"], "--item-timeout"), (["--retries", "-1"], "--retries"),
    (["--connect-timeout", "nan"], "--connect-timeout"),
    (["--connect-timeout", "inf"], "--connect-timeout"),
    (["--altitude", "nan"], "--altitude"), (["--resolution", "inf"], "--resolution"),
    (["--acceptance-radius", "nan"], "--acceptance-radius"),
    (["--width", "0"], "field_width"), (["--grid-origin", "nan,0"], "--grid-origin"),
    (["--origin", "47.3,nan"], "--origin"), (["--origin", "47.3,8.5,inf"], "--origin"),
    (["--sysid", "300"], "sysid"), (["--compid", "0"], "compid"),
    (["--url", "udpout:nohost.invalid:14540"], "unknown host"),
    (["--url", "serial:/dev/ttyNOSUCHDEVICE:57600"], "no such device"),
    (["--url", "serial:/dev/ttyACM0:fast"], "baud"),
])
def test_mavlink_upload_hostile_flags_exit_2_with_one_line(flags, named, tmp_path, capsys):
    plan = tmp_path / "plan.json"
    plan.write_text("[[0, 0], [1, 0]]")
    argv = ["mavlink", "upload", "--url", "udpout:127.0.0.1:9", "--origin", ORIGIN,
            "--plan", str(plan), "--connect-timeout", "0.2"]
    assert named in _one_line_rc2(argv + flags, capsys)


@pytest.mark.parametrize("content", ["[[0, Infinity]]", "[[true, false]]", "[[0, NaN]]",
                                     "[" * 100000 + "]" * 100000, "\xff\xfe", '{"cells": 3}'])
def test_mavlink_upload_hostile_plan_files_exit_2_with_one_line(content, tmp_path, capsys):
    plan = tmp_path / "plan.json"
    plan.write_bytes(content.encode("latin-1"))
    _one_line_rc2(["mavlink", "upload", "--url", "udpout:127.0.0.1:9", "--origin", ORIGIN,
                   "--plan", str(plan)], capsys)
    _one_line_rc2(["mavlink", "upload", "--url", "udpout:127.0.0.1:9", "--origin", ORIGIN,
                   "--plan", str(tmp_path)], capsys)  # a directory


def test_port_in_use_exits_2_with_one_line_for_mavlink_and_sim(capsys):
    taken = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    taken.bind(("127.0.0.1", 0))
    url = f"udpin:127.0.0.1:{taken.getsockname()[1]}"
    try:
        assert "in use" in _one_line_rc2(["mavlink", "status", "--url", url,
                                          "--connect-timeout", "0.2"], capsys)
        assert "in use" in _one_line_rc2(["sim", "vehicle", "--url", url, "--duration", "0.2"],
                                         capsys)
    finally:
        taken.close()


@pytest.mark.parametrize("flags, named", [
    (["--time-scale", "nan"], "--time-scale"), (["--time-scale", "inf"], "--time-scale"),
    (["--time-scale", "0"], "--time-scale"), (["--sysid", "300"], "--sysid"),
    (["--sysid", "0"], "--sysid"), (["--speed", "inf"], "--speed"),
    (["--drop-in", "nan"], "--drop-in"), (["--drop-out", "1.5"], "--drop-out"),
    (["--delay", "-1"], "--delay"), (["--duration", "nan"], "--duration"),
    (["--home", "47,8,nan"], "--home"), (["--url", "udpout:nohost.invalid:14540"], "unknown host"),
])
def test_sim_vehicle_hostile_flags_exit_2_with_one_line(flags, named, capsys):
    argv = ["sim", "vehicle", "--url", "udpin:127.0.0.1:0", "--duration", "0.2"]
    assert named in _one_line_rc2(argv + flags, capsys)


def test_sim_cli_exits_1_when_the_vehicle_thread_dies(monkeypatch, capsys):
    monkeypatch.setattr(SimVehicle, "_run", lambda self: None)  # the thread ends at once
    rc = main(["sim", "vehicle", "--url", "udpin:127.0.0.1:0", "--duration", "2"])
    assert rc == 1 and "thread stopped" in capsys.readouterr().err


# --- a vehicle that leaves OFFBOARD on its own is reported, never "flying" -------------------

def test_px4_leaving_offboard_mid_plan_is_reported_and_the_plan_paused():
    """The symptom of item 2: setpoints no longer arriving, PX4's offboard-loss failsafe holds,
    and the bridge said "flying ... in OFFBOARD". Here the setpoints are lost on the way in
    (the vehicle still talks to us, so the link stays up): the bridge must notice the mode."""
    sim = start_sim(**FAST_FLIGHT)
    bridge = start_bridge(sim, "offboard", limits=dict(max_speed_m_s=8.0), offboard_rate_hz=50.0,
                          param_check="off")
    try:
        assert bridge.submit_plan(lawnmower()).ok and bridge.start().ok
        assert wait_until(lambda: bridge.status().cells_reached >= 2, 15.0)
        sim.faults.drop_in = 1.0  # nothing reaches the vehicle; its telemetry still reaches us
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 3.0)
        assert wait_until(lambda: "left OFFBOARD for AUTO.LOITER" in bridge.status().status_text, 2.0), \
            bridge.status().status_text
        st = bridge.status()
        assert st.connected and st.holding and not st.plan_active
        assert wait_until(lambda: not bridge.offboard.streaming, 1.0)
        sim.faults.drop_in = 0.0
        reached = bridge.status().cells_reached
        assert bridge.start().ok  # resumes from the next cell
        assert wait_until(lambda: bridge.status().cells_reached > reached, 10.0)
    finally:
        bridge.close()
        sim.stop()
