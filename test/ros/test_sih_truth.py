"""sih_truth over real DDS: SIH's HIL_STATE_QUATERNION datagrams on UDP in, the true pose out on
/skypilot/sim_truth_pose; stray bytes, refused truths and a silent port never crash it."""

from __future__ import annotations

import math
import socket

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_common.diagnostics import WARN
from skypilot_common.qos import SENSOR
from skypilot_localization.radar_sim_node import RadarSimNode
from skypilot_localization.sih_truth_node import SihTruthNode
from test_sim_sih_truth import frame, hil

pytestmark = pytest.mark.ros


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def truth(graph):
    port = _free_port()
    node = graph.add(SihTruthNode(context=graph.context, parameter_overrides=[
        Parameter("port", value=port), Parameter("silent_after_s", value=0.5)]))
    probe = graph.node("truth_probe")
    poses: list[PoseStamped] = []
    probe.create_subscription(PoseStamped, "/skypilot/sim_truth_pose", poses.append, SENSOR)
    statuses: list = []
    probe.create_subscription(DiagnosticArray, "/diagnostics", lambda m: statuses.extend(
        s for s in m.status if s.name == "skypilot: sih_truth"), 10)
    out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    yield node, poses, statuses, lambda data: out.sendto(data, ("127.0.0.1", port))
    out.close()


def test_a_truth_datagram_is_published_as_the_pose_in_field_enu(graph, truth):
    _node, poses, _statuses, send = truth
    datagram = frame(hil(north=7.3, east=12.6, height=0.8, yaw_ned=math.pi / 2))
    assert graph.wait_for(lambda: bool(poses), step=lambda: send(datagram))
    p = poses[-1].pose
    assert (p.position.x, p.position.y, p.position.z) == (pytest.approx(13.6, abs=0.02),
                                                          pytest.approx(8.3, abs=0.02), pytest.approx(0.8, abs=0.01))
    assert abs(p.orientation.z) == pytest.approx(0.0, abs=1e-6)  # facing east: ENU yaw 0
    assert poses[-1].header.frame_id == "map" and poses[-1].header.stamp.sec > 0


def test_stray_bytes_and_refused_truths_publish_nothing_are_counted_and_the_node_goes_on(graph, truth):
    node, poses, statuses, send = truth
    send(b"\xfd\x01garbage" * 10)
    send(frame(hil(q=[math.nan, 0.0, 0.0, 1.0])))
    send(frame(hil(lat_e7=0)))
    assert graph.wait_for(lambda: node.stream.refused == 2 and node.stream.stats.rx_bytes > 0)
    assert poses == []
    assert graph.wait_for(lambda: any(("refused", "2") in {(kv.key, kv.value) for kv in s.values}
                                      for s in statuses), timeout_s=15.0)
    datagram = frame(hil(north=2.0))
    assert graph.wait_for(lambda: bool(poses), step=lambda: send(datagram))  # still listening
    assert poses[-1].pose.position.y == pytest.approx(3.0, abs=0.02)


def test_a_silent_port_is_a_warn_naming_it(graph, truth):
    node, poses, statuses, _send = truth
    port = node.address[1]
    assert graph.wait_for(lambda: any(f"UDP 127.0.0.1:{port}" in s.message and s.level == WARN for s in statuses),
                          timeout_s=15.0)
    assert poses == []


def test_a_port_in_use_refuses_to_start_naming_it(graph):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        port = taken.getsockname()[1]
        with pytest.raises(Exception, match=f"cannot listen on UDP 127.0.0.1:{port}"):
            SihTruthNode(context=graph.context, parameter_overrides=[Parameter("port", value=port)])


def test_radar_sim_casts_from_the_truth_pose_when_told(graph, truth, sample_map):
    _node, _poses, _statuses, send = truth
    radar = graph.add(RadarSimNode(context=graph.context, parameter_overrides=[
        Parameter("map_yaml", value=str(sample_map)), Parameter("pose_topic", value="sim_truth_pose"),
        Parameter("noise_std_m", value=0.0), Parameter("dropout", value=0.0)]))
    scans: list[LaserScan] = []
    graph.node("scan_probe").create_subscription(LaserScan, "/skypilot/scan", scans.append, SENSOR)
    datagram = frame(hil(north=4.0, east=6.0, height=0.8))
    assert graph.wait_for(lambda: bool(scans), step=lambda: send(datagram))
    _stamp, x, y = radar.cast_poses[-1]
    assert (x, y) == (pytest.approx(7.0, abs=0.02), pytest.approx(5.0, abs=0.02))


def test_a_recorder_started_before_sih_truth_records_its_truth_pose(graph, tmp_path):
    """The demo's recorder subscribes before the flight process's sih_truth is discovered: it must
    take the QoS the node offers (best effort), not guess RELIABLE (no message would match)."""
    from skypilot_bringup.bag_tools import BagRecorder

    from skypilot.bags import BagWriter, read_bag
    port = _free_port()
    with BagWriter(tmp_path / "bag", "mcap") as writer:
        recorder = BagRecorder(graph.node("truth_recorder"), writer,
                               {"/skypilot/sim_truth_pose": "geometry_msgs/msg/PoseStamped"})
        graph.add(SihTruthNode(context=graph.context, parameter_overrides=[Parameter("port", value=port)]))
        out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            assert graph.wait_for(lambda: recorder.counts.get("/skypilot/sim_truth_pose", 0) >= 3, timeout_s=20.0,
                                  step=lambda: out.sendto(frame(hil(north=2.0, east=3.0)), ("127.0.0.1", port))), \
                "the recorder received no truth pose (a QoS mismatch drops them all)"
        finally:
            out.close()
    assert sum(1 for m in read_bag(tmp_path / "bag") if m.topic == "/skypilot/sim_truth_pose") >= 3
