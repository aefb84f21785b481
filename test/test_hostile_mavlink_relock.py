"""Issue 23 item 1: after a link loss, a sender that reaches the bridge's port does not take the
link. The forged sequence of the attack (sysid 1 / compid 1 HEARTBEAT of a PX4 autopilot,
ATTITUDE, SYS_STATUS and LOCAL_POSITION_NED at (30, 30, -5), 40 Hz, sequence numbers advancing,
from another source port) leaves the bridge unlocked, answered with nothing and named on its
stats; the real autopilot returning is taken back. With a signing key, unsigned frames are
refused at all times."""

from __future__ import annotations

import socket
import threading
import time

from skypilot.mavlink import BridgeConfig, LinkConfig, SafetyLimits, VehicleBridge
from skypilot.mavlink.codec import FrameCodec, new_mavlink
from skypilot.mavlink.px4 import MAV_AUTOPILOT_PX4, MAV_TYPE_QUADROTOR
from skypilot.sim.vehicle import SimConfig, SimVehicle

from test_mavlink_support import BOOTED, EXACT_HEIGHT, RANGE_HEIGHT, wait_until


class Forger:
    """Another socket sending the attack's frames at 40 Hz; counts what it is sent back."""

    def __init__(self, port: int, key: bytes | None = None) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.005)
        self.codec = FrameCodec(new_mavlink(1, 1, key))
        self.port, self.sent, self.received = port, 0, 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    @property
    def address(self) -> tuple[str, int]:
        return self.sock.getsockname()

    def _frames(self, n: int) -> list[bytes]:
        m = self.codec.mav
        out = [self.codec.pack(m.attitude_encode(n, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)),
               self.codec.pack(m.local_position_ned_encode(n, 30.0, 30.0, -5.0, 0.0, 0.0, 0.0)),
               self.codec.pack(m.sys_status_encode(0, 0, 0, 0, 16000, -1, 90, 0, 0, 0, 0, 0, 0))]
        if n % 40 == 0:
            out.insert(0, self.codec.pack(m.heartbeat_encode(MAV_TYPE_QUADROTOR, MAV_AUTOPILOT_PX4,
                                                             0, 6 << 16, 4)))
        return out

    def _run(self) -> None:
        n = 0
        while not self._stop.is_set():
            for frame in self._frames(n):
                self.sock.sendto(frame, ("127.0.0.1", self.port))
                self.sent += 1
            n += 1
            deadline = time.monotonic() + 0.025
            while time.monotonic() < deadline:
                try:
                    self.sock.recvfrom(65535)
                    self.received += 1
                except (TimeoutError, BlockingIOError, OSError):
                    pass

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)
        self.sock.close()


def _bridge(key_file: str = "", link_mode: str = "offboard") -> VehicleBridge:
    link = LinkConfig(url="udpin:127.0.0.1:0", link_timeout_s=0.5, reconnect_interval_s=0.2,
                      signing_key_file=key_file)
    return VehicleBridge(BridgeConfig(link=link, link_mode=link_mode, limits=SafetyLimits(),
                                      param_check="off")).open()


def _sim(port: int, key_file: str = "") -> SimVehicle:
    return SimVehicle(SimConfig(url=f"udpout:127.0.0.1:{port}", telemetry_hz=50.0,
                                signing_key_file=key_file, params=RANGE_HEIGHT,
                                **BOOTED, **EXACT_HEIGHT)).start()


def test_forged_autopilot_after_a_link_loss_is_refused_and_the_real_one_taken_back():
    bridge = _bridge()
    port = bridge.link.local_address[1]
    sim = _sim(port)
    forger = None
    try:
        assert bridge.wait_ready(5.0)
        # the real autopilot's position known (its estimator has spoken: ESTIMATOR_STATUS, 1 Hz),
        # so that the check below tells "ours" from "the forger's", not from unknown (NaN)
        assert wait_until(lambda: bridge.position_enu() is not None, 3.0)
        real = bridge.link.autopilot_address
        sim.faults.link_cut = True  # the vehicle falls silent
        assert wait_until(lambda: not bridge.link.connected, 3.0)
        forger = Forger(port)
        assert wait_until(lambda: bridge.link.stats.rx_refused_peer > 200, 5.0)  # > 1.5 s of it
        link = bridge.link
        assert not link.connected and link.stats.reconnects == 0
        assert link.autopilot_address == real and (link.target_system, link.target_component) == (1, 1)
        host, fport = forger.address
        assert link.stats.refused_peer.startswith(f"{host}:{fport} (sysid 1 compid 1")
        assert bridge.status().stats["refused_peer"] == link.stats.refused_peer  # on /diagnostics
        x, y, _ = bridge.status().position_enu
        assert abs(x - 30.0) > 5 and abs(y - 30.0) > 5  # its position never became ours
        took_off = bridge.takeoff(1.0)  # a command now goes to nobody, least of all the forger
        assert not took_off.ok
        # the real autopilot comes back (the forger still sending): taken back at once
        sim.faults.link_cut = False
        assert wait_until(lambda: bridge.link.connected, 3.0)
        assert bridge.link.autopilot_address == real and bridge.link.stats.reconnects == 1
        assert bridge.commands.request_message(242).ok
        time.sleep(0.3)
        assert bridge.link.stats.rx_other_address > 0  # the forger, dropped undecoded again
        assert forger.received == 0  # it was sent nothing, ever
    finally:
        if forger:
            forger.stop()
        bridge.close()
        sim.stop()


def test_before_any_lock_the_forger_is_refused_by_a_signed_link(tmp_path):
    key = tmp_path / "mavlink.key"
    key.write_text("mission key 2026\n")
    bridge = _bridge(str(key))
    port = bridge.link.local_address[1]
    forger = Forger(port)  # unsigned, streaming everything the lock-on rule wants
    sim = None
    try:
        assert wait_until(lambda: bridge.link.stats.rx_bad_signature > 100, 5.0)
        assert not bridge.link.locked and forger.received == 0
        sim = _sim(port, str(key))  # the real, signed autopilot
        assert bridge.wait_ready(5.0)
        assert bridge.link.autopilot_address == ("127.0.0.1", sim.local_address[1])
        sim.faults.link_cut = True
        assert wait_until(lambda: not bridge.link.connected, 3.0)
        before = bridge.link.stats.rx_bad_signature
        assert wait_until(lambda: bridge.link.stats.rx_bad_signature > before + 100, 5.0)
        assert not bridge.link.connected and forger.received == 0
        sim.faults.link_cut = False
        assert wait_until(lambda: bridge.link.connected, 3.0)
    finally:
        forger.stop()
        bridge.close()
        if sim:
            sim.stop()


def test_a_forger_with_the_wrong_key_is_refused_like_an_unsigned_one(tmp_path):
    key, wrong = tmp_path / "k", tmp_path / "w"
    key.write_text("right")
    wrong.write_text("wrong")
    from skypilot.mavlink.codec import load_signing_key
    bridge = _bridge(str(key))
    forger = Forger(bridge.link.local_address[1], key=load_signing_key(wrong))
    try:
        assert wait_until(lambda: bridge.link.stats.rx_bad_signature > 100, 5.0)
        assert not bridge.link.locked and forger.received == 0
    finally:
        forger.stop()
        bridge.close()


def test_the_simulated_px4_signs_and_refuses_unsigned_commands(tmp_path):
    key = tmp_path / "k"
    key.write_text("shared")
    bridge = _bridge(str(key))
    sim = _sim(bridge.link.local_address[1], str(key))
    try:
        assert bridge.wait_ready(5.0)
        assert bridge.commands.request_message(242).ok  # signed both ways
        plain = FrameCodec(new_mavlink(1, 191))
        before = sim.received["COMMAND_LONG"]
        sim.transport.inner.send_to(
            plain.pack(plain.mav.command_long_encode(1, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0)),
            sim.local_address)  # an unsigned arm, to the sim's own port
        time.sleep(0.3)
        assert sim.received["COMMAND_LONG"] == before and not sim.snapshot()["armed"]
    finally:
        bridge.close()
        sim.stop()


def test_setup_signing_gives_the_sim_our_key_then_only_signed_frames_pass(tmp_path, capsys):
    from skypilot.cli import main
    from skypilot.mavlink.link import MavLink

    from test_mavlink_support import start_sim
    sim = start_sim(**BOOTED)
    key = tmp_path / "new.key"
    try:
        rc = main(["mavlink", "setup-signing", "--key", str(key), "--new", "--url",
                   sim.url_for_client, "--connect-timeout", "5"])
        out = capsys.readouterr().out
        assert rc == 0 and "SETUP_SIGNING sent to autopilot 1/1" in out, out
        assert len(key.read_text().strip()) == 64 and (key.stat().st_mode & 0o777) == 0o600
        assert wait_until(lambda: sim.mav.signing.sign_outgoing, 2.0)
        # a second --new never overwrites the key
        rc = main(["mavlink", "setup-signing", "--key", str(key), "--new", "--url", sim.url_for_client])
        assert rc == 2 and "never overwritten" in capsys.readouterr().err
        signed = MavLink(LinkConfig(url=sim.url_for_client, signing_key_file=str(key))).start()
        plain = MavLink(LinkConfig(url=sim.url_for_client)).start()
        try:
            assert signed.wait_connected(3.0)
            from skypilot.mavlink.commands import CommandClient, CommandTimeouts
            assert CommandClient(signed).request_message(242).ok
            # a client without the key may read the signed stream, but is not obeyed
            assert plain.wait_connected(3.0)
            # a command the signed client never sent (520, autopilot capabilities): a late or repeated
            # ACK of its REQUEST_MESSAGE, heard on the same port, read as this one's (a clean clone
            # under load: result 0 for 512)
            res = CommandClient(plain, CommandTimeouts(timeout_s=0.3, retries=1)).command_long(520, (1.0,))
            assert res.result == -1  # NO_ACK: the sim dropped the unsigned command
        finally:
            signed.close()
            plain.close()
    finally:
        sim.stop()
