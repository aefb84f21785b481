"""The link: identity, heartbeat, filtering, hostile input, link loss and reconnect, signing."""

import os
import socket
import time

import pytest
from test_mavlink_support import BOOTED, EXACT_HEIGHT, start_bridge, start_link, start_sim, wait_until

from skypilot.mavlink import px4
from skypilot.mavlink.codec import FrameCodec, load_signing_key, new_mavlink
from skypilot.mavlink.commands import CommandClient, CommandTimeouts
from skypilot.mavlink.link import LinkConfig, MavLink


@pytest.fixture
def sim():
    s = start_sim(**BOOTED, **EXACT_HEIGHT)  # link tests: PX4's start-up is tested elsewhere
    yield s
    s.stop()


def test_learns_autopilot_and_heartbeats_as_onboard_controller(sim):
    link = start_link(sim)
    try:
        assert (link.target_system, link.target_component) == (1, 1)
        hb = link.subscribe({"HEARTBEAT"})
        assert hb.get(2.0).autopilot == px4.MAV_AUTOPILOT_PX4
        # our own heartbeat, seen from the wire: a plain socket stands in for the vehicle
        raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        raw.bind(("127.0.0.1", 0))
        raw.settimeout(0.5)
        probe = MavLink(LinkConfig(url=f"udpout:127.0.0.1:{raw.getsockname()[1]}",
                                   heartbeat_hz=10.0)).start()
        decoder = FrameCodec(new_mavlink(200, 200))
        seen = []
        try:
            deadline = time.monotonic() + 2.0
            while time.monotonic() < deadline and len(seen) < 3:
                try:
                    seen += decoder.unpack(raw.recv(2048))
                except TimeoutError:
                    pass
        finally:
            probe.close()
            raw.close()
        assert len(seen) >= 3
        m = seen[0]
        assert (m.type, m.autopilot, m.get_srcSystem(), m.get_srcComponent()) == (18, 8, 1, 191)
    finally:
        link.close()


def test_heartbeat_rate_is_1hz(sim):
    link = start_link(sim, gcs_heartbeat=False)  # the onboard heartbeat alone
    try:
        # the vehicle counts what it heard from us; 1 Hz -> three more heartbeats take about
        # 3 s after one arrives (measured on the clock; a wide band, the loop drifts under load)
        n0 = sim.received["HEARTBEAT"]
        assert wait_until(lambda: sim.received["HEARTBEAT"] > n0, 5.0)
        n1, t1 = sim.received["HEARTBEAT"], time.monotonic()
        assert wait_until(lambda: sim.received["HEARTBEAT"] >= n1 + 3, 10.0)
        elapsed = time.monotonic() - t1
        assert 2.0 <= elapsed <= 4.5, f"3 heartbeats in {elapsed:.2f} s"
    finally:
        link.close()


def test_garbage_truncated_and_foreign_frames_ignored_and_counted(sim):
    bridge = start_bridge(sim)
    try:
        stats = bridge.link.stats
        before_msgs = stats.rx_messages
        # 1) random garbage on the link (no frame start) and a frame start with junk
        sim.send_raw(bytes(range(1, 200)))
        sim.send_raw(os.urandom(64).replace(b"\xfd", b"\x00").replace(b"\xfe", b"\x00"))
        # 2) a truncated frame, then a valid one in the next datagram (must still be parsed)
        foreign = FrameCodec(new_mavlink(42, 1))
        frame = foreign.pack(foreign.mav.heartbeat_encode(2, 12, 0, 0, 4))
        sim.send_raw(frame[:7])
        # 3) a corrupted CRC
        good = FrameCodec(new_mavlink(1, 1))
        bad = bytearray(good.pack(good.mav.local_position_ned_encode(0, 99.0, 99.0, -99.0, 0, 0, 0)))
        bad[-1] ^= 0xFF
        sim.send_raw(bytes(bad))
        # 4) a whole vehicle with another sysid claiming a wild position
        for _ in range(5):
            sim.send_raw(foreign.pack(foreign.mav.heartbeat_encode(2, 12, 128, 6 << 16, 4)))
            sim.send_raw(foreign.pack(foreign.mav.local_position_ned_encode(0, 500.0, 500.0, -50.0, 0, 0, 0)))
        # 5) mission traffic addressed to another component
        sim.send_raw(good.pack(good.mav.mission_ack_encode(255, 190, 0, 0)))
        assert wait_until(lambda: stats.rx_foreign >= 10 and stats.rx_not_for_us >= 1
                          and stats.rx_truncated >= 1 and stats.rx_garbage >= 2
                          and stats.rx_bad_frames >= 1, 3.0), stats
        # the good stream keeps flowing and the foreign position never reached the state
        assert wait_until(lambda: stats.rx_messages > before_msgs + 20, 2.0)
        # (the position is known once the sim's 1 Hz ESTIMATOR_STATUS has come: unknown before)
        assert wait_until(lambda: bridge.position_enu() is not None, 3.0)
        st = bridge.status()
        assert st.connected and st.position_enu[0] < 50 and not st.armed
        assert st.flight_mode == "AUTO.LOITER"
    finally:
        bridge.close()


def test_link_loss_detected_and_reconnects_without_restart(sim):
    link = start_link(sim, link_timeout_s=0.5, reconnect_interval_s=0.2)
    events = []
    link.on_connection_change.append(events.append)
    try:
        sim.faults.link_cut = True
        assert wait_until(lambda: not link.connected, 2.0)
        assert link.stats.link_losses == 1
        sim.faults.link_cut = False
        assert wait_until(lambda: link.connected, 3.0)
        # the flag is set before the connection callbacks run: wait for them
        assert wait_until(lambda: events == [False, True], 2.0), events
        assert link.stats.reconnects == 1
        # and it works again: a command round trip
        assert CommandClient(link).request_message(242).ok
    finally:
        link.close()


def test_signed_link_accepts_signed_and_rejects_unsigned(tmp_path):
    key = tmp_path / "mavlink.key"
    key.write_text("correct horse battery staple\n")
    assert len(load_signing_key(key)) == 32
    sim = start_sim(signing_key_file=str(key))
    link = start_link(sim, signing_key_file=str(key))
    try:
        assert CommandClient(link).request_message(242).ok
        unsigned = FrameCodec(new_mavlink(1, 1))
        sim.send_raw(unsigned.pack(unsigned.mav.local_position_ned_encode(0, 7.0, 7.0, -7.0, 0, 0, 0)))
        assert wait_until(lambda: link.stats.rx_bad_signature >= 1, 2.0)
    finally:
        link.close()
        sim.stop()
    # a client with the wrong key hears nothing it trusts
    other = tmp_path / "other.key"
    other.write_text("a different passphrase")
    sim = start_sim(signing_key_file=str(key))
    try:
        wrong = MavLink(LinkConfig(url=sim.url_for_client, signing_key_file=str(other))).start()
        try:
            assert not wrong.wait_connected(1.5)
            assert wrong.stats.rx_bad_signature > 0
        finally:
            wrong.close()
    finally:
        sim.stop()


def test_command_retries_with_confirmation_and_reports_no_ack(sim):
    link = start_link(sim)
    try:
        sim.faults.drop_in = 1.0
        client = CommandClient(link, CommandTimeouts(timeout_s=0.1, retries=2))
        res = client.arm(True)
        assert res.result == -1 and res.attempts == 3 and res.result_name == "NO_ACK"
        sim.faults.drop_in = 0.0
    finally:
        link.close()


def test_command_denied_carries_statustext_and_in_progress_waits(sim):
    link = start_link(sim, gcs_heartbeat=True)  # the refusal's reason is a text: GCS only
    try:
        client = CommandClient(link, CommandTimeouts(timeout_s=0.3, retries=1, in_progress_timeout_s=2.0))
        sim.faults.preflight_fail = "sensors not calibrated"
        res = client.arm(True)
        assert res.result == px4.MAV_RESULT_TEMPORARILY_REJECTED  # as PX4's commander answers
        assert any("sensors not calibrated" in t for t in res.status_text), res
        sim.faults.preflight_fail = ""
        # IN_PROGRESS for 0.8 s: longer than timeout_s, yet one attempt and a final ACCEPTED
        sim.faults.command_in_progress_s[px4.MAV_CMD_REQUEST_MESSAGE] = 0.8
        t0 = time.monotonic()
        res = client.request_message(242)
        assert res.ok and res.attempts == 1 and time.monotonic() - t0 >= 0.7
        sim.faults.command_nack[px4.MAV_CMD_NAV_LAND] = px4.MAV_RESULT_FAILED
        res = client.command_long(px4.MAV_CMD_NAV_LAND)
        assert res.result_name == "FAILED" and any("NACK" in t for t in res.status_text)
    finally:
        link.close()


def test_command_ack_confirmation_increments_on_resend(sim):
    link = start_link(sim)
    try:
        sim.faults.drop_out = 1.0  # the vehicle hears every attempt, we hear no ACK
        seen = []
        orig = sim._on_command_long
        sim._on_command_long = lambda msg, src: (seen.append(msg.confirmation), orig(msg, src))
        CommandClient(link, CommandTimeouts(timeout_s=0.1, retries=3)).request_message(242)
        # the last attempt may reach the vehicle's loop after the client gave up on it
        assert wait_until(lambda: len(seen) >= 4, 5.0), seen
        sim.faults.drop_out = 0.0
        assert seen == [0, 1, 2, 3]
    finally:
        link.close()


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_GOOD = FrameCodec(new_mavlink(1, 1))
_FRAMES = [_GOOD.pack(_GOOD.mav.heartbeat_encode(2, 12, 0, 0, 4)),
           _GOOD.pack(_GOOD.mav.local_position_ned_encode(1, 1.0, 2.0, -3.0, 0, 0, 0)),
           _GOOD.pack(_GOOD.mav.mission_ack_encode(1, 191, 0, 0))]


@settings(max_examples=300, deadline=None)
@given(junk=st.lists(st.binary(max_size=300), max_size=6), cut=st.integers(0, 40))
def test_decoder_survives_any_bytes_and_recovers_at_the_next_datagram(junk, cut):
    codec = FrameCodec(new_mavlink(1, 191))
    for blob in junk:
        codec.unpack(blob)                       # never raises
        codec.unpack(_FRAMES[1][:cut] + blob)    # truncated frame + junk
    got = codec.unpack(b"".join(_FRAMES))        # the next good datagram decodes in full
    assert [m.get_type() for m in got] == ["HEARTBEAT", "LOCAL_POSITION_NED", "MISSION_ACK"]


def test_heartbeat_stops_when_the_owner_stops_feeding_the_watchdog(sim):
    bridge = start_bridge(sim, link=dict(heartbeat_hz=10.0), watchdog_s=0.3)
    try:
        n0 = sim.received["HEARTBEAT"]
        # fed: heartbeats flow (10 Hz)
        assert wait_until(lambda: (bridge.feed_watchdog(), sim.received["HEARTBEAT"] - n0 >= 3)[1], 5.0)
        # not fed for longer than watchdog_s: silence. Heartbeats already on their way may still
        # arrive, so wait until the count stands still for 0.5 s (5 periods; never, while they flow)
        stable = {"n": -1, "since": 0.0}

        def stood_still() -> bool:
            n, now = sim.received["HEARTBEAT"], time.monotonic()
            if n != stable["n"]:
                stable["n"], stable["since"] = n, now
            return now - stable["since"] >= 0.5

        assert wait_until(stood_still, 5.0), "heartbeats went on without the watchdog being fed"
        n2 = sim.received["HEARTBEAT"]
        time.sleep(0.5)
        assert sim.received["HEARTBEAT"] == n2
        # fed again (and kept fed, so a busy loop's late heartbeat still counts): they resume
        assert wait_until(lambda: (bridge.feed_watchdog(), sim.received["HEARTBEAT"] > n2)[1], 5.0)
    finally:
        bridge.close()
