"""The committed recording of real PX4 (9ececfd SIH, GPS off) flying on the bridge's external vision
(test/fixtures/px4/px4_vision_offboard.cap.gz, made by record_vision_flight.py): both directions of
the link, so what the bridge sent and what PX4 made of it are checked here without PX4."""

from __future__ import annotations

import json
import math
import socket
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from pymavlink.dialects.v20 import common as mavlink2
from test_mavlink_support import wait_until

from skypilot.mavlink import BridgeConfig, LinkConfig, VehicleBridge
from skypilot.mavlink.estimate import horizontal_aiding
from skypilot.mavlink.frames import GeoPoint
from skypilot.mavlink.vision import VisionConfig, origin_matches

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "px4"
sys.path.insert(0, str(FIXTURES))
import capture  # noqa: E402  (the recording's reader, beside the recording)

RECORDING = FIXTURES / "px4_vision_offboard.cap.gz"
META = json.loads((FIXTURES / "px4_vision_offboard.json").read_text())
ORIGIN = GeoPoint(META["origin"][0], META["origin"][1])


def _frames() -> list[tuple[float, int, object]]:
    """(capture time, direction, message) of every MAVLink frame in the recording."""
    parsers = {d: mavlink2.MAVLink(None) for d in (capture.FROM_AUTOPILOT, capture.FROM_CLIENT, capture.FROM_RECORDER)}
    out = []
    for dg in capture.read(RECORDING):
        parser = parsers[dg.direction]
        parser.robust_parsing = True
        for msg in parser.parse_buffer(dg.data) or []:
            if msg.get_type() != "BAD_DATA":
                out.append((dg.t, dg.direction, msg))
    return out


@pytest.fixture(scope="module")
def frames():
    return _frames()


def _of(frames, direction: int, kind: str):
    return [(t, m) for t, d, m in frames if d == direction and m.get_type() == kind]


def test_the_origin_went_before_the_first_pose_and_px4_confirmed_it(frames) -> None:
    origin_sent = _of(frames, capture.FROM_CLIENT, "SET_GPS_GLOBAL_ORIGIN")
    poses = _of(frames, capture.FROM_CLIENT, "ODOMETRY")
    assert len(origin_sent) == 1 and poses and origin_sent[0][0] <= poses[0][0]
    sent = origin_sent[0][1]
    assert (sent.latitude, sent.longitude) == (ORIGIN.lat_e7, ORIGIN.lon_e7)
    answers = _of(frames, capture.FROM_AUTOPILOT, "GPS_GLOBAL_ORIGIN")
    after = [m for t, m in answers if t >= origin_sent[0][0]]
    assert after and all(origin_matches(m.latitude, m.longitude, ORIGIN) for m in after)


def test_every_pose_sent_is_the_encoding_px4_reads(frames) -> None:
    poses = [m for _, m in _of(frames, capture.FROM_CLIENT, "ODOMETRY")]
    assert len(poses) > 200  # about 10 Hz over the flight
    assert {(m.frame_id, m.child_frame_id, m.estimator_type) for m in poses} == {(1, 12, 2)}
    assert all(math.isnan(m.q[0]) and math.isnan(m.vx) and m.pose_covariance[0] > 0 for m in poses)
    xs = np.array([m.y for m in poses])  # east
    assert 1.0 < xs.min() and xs.max() < 9.0  # the 5-cell plan's cells (x 1-3) and no farther


def test_px4_had_no_position_before_the_poses_and_flew_on_them(frames) -> None:
    first_pose = _of(frames, capture.FROM_CLIENT, "ODOMETRY")[0][0]
    status = _of(frames, capture.FROM_AUTOPILOT, "ESTIMATOR_STATUS")
    assert not any(horizontal_aiding(m.flags) for t, m in status if t < first_pose)
    assert any(horizontal_aiding(m.flags) for t, m in status if t > first_pose)
    # PX4's position against the last pose sent before it, while PX4 fused vision and flew
    poses = [(t, m.x, m.y) for t, m in _of(frames, capture.FROM_CLIENT, "ODOMETRY")]
    pt = np.array([p[0] for p in poses])
    aided_since = next(t for t, m in status if t > first_pose and horizontal_aiding(m.flags))
    gaps = []
    for t, m in _of(frames, capture.FROM_AUTOPILOT, "LOCAL_POSITION_NED"):
        i = np.searchsorted(pt, t) - 1
        if t > aided_since + 2.0 and i >= 0:
            gaps.append(math.hypot(m.x - poses[i][1], m.y - poses[i][2]))
    assert len(gaps) > 100
    assert np.percentile(gaps, 95) < 0.3, np.percentile(gaps, 95)  # PX4 took the poses as its position


def test_the_bridge_replaying_px4_confirms_the_origin_and_sees_the_vision_position(frames) -> None:
    bridge = VehicleBridge(BridgeConfig(
        link=LinkConfig(url="udpin:127.0.0.1:0"), link_mode="offboard", param_check="off",
        origin_lat=ORIGIN.lat_deg, origin_lon=ORIGIN.lon_deg, vision=VisionConfig("on"))).open()
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        port = bridge.link.local_address[1]
        sent, start = 0, time.monotonic()
        for dg in capture.read(RECORDING):
            if dg.direction != capture.FROM_AUTOPILOT:
                continue
            if not bridge.vision.decided:  # in PX4's own time until the bridge sent its origin
                time.sleep(max(0.0, dg.t - (time.monotonic() - start)))
            sender.sendto(dg.data, ("127.0.0.1", port))
            sent += len(dg.data)
            if sent - bridge.link.stats.rx_bytes > 4096:  # stay within the socket's buffer
                assert wait_until(lambda n=sent: n - bridge.link.stats.rx_bytes <= 1024, 10.0, 0.002)
        assert wait_until(lambda: bridge.link.stats.rx_bytes >= sent, 10.0)
        assert bridge.vision.origin_confirmed, bridge.status().vision
        assert bridge.estimate.aiding  # PX4 fused a horizontal position: vision's (GPS is off)
    finally:
        sender.close()
        bridge.close()
