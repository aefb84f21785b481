"""bag_record as a process: Ctrl-C ends it cleanly (exit 0, one line, the bag complete), a
SIGKILL after 6 s of 50 Hz leaves a bag `skypilot bag info` reads with everything flushed
before the last second, and two publishers of one topic show in the bag as a foreign publisher."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from skypilot_common.qos import RELIABLE
from std_msgs.msg import String

from skypilot.bags import bag_topics, read_bag, read_layout
from skypilot.bags.health import check_bag
from skypilot.cli import main

pytestmark = pytest.mark.ros

REPO = Path(__file__).resolve().parents[2]
BAG_RECORD = REPO / "install" / "skypilot_bringup" / "lib" / "skypilot_bringup" / "bag_record"


def _record(out: Path, *args: str) -> subprocess.Popen:
    assert BAG_RECORD.is_file(), f"{BAG_RECORD} missing: is the workspace built (make setup)?"
    return subprocess.Popen([sys.executable, str(BAG_RECORD), str(out), *args], env=dict(os.environ),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _publish_until(graph, pub, condition, period_s: float = 0.02, timeout_s: float = 60.0) -> list[float]:
    """Publish String(i) every ``period_s`` until ``condition(sent_times)``; returns the times."""
    sent: list[float] = []
    deadline = time.monotonic() + timeout_s
    next_t = time.monotonic()
    while not condition(sent) and time.monotonic() < deadline:
        graph.executor.spin_once(timeout_sec=max(0.0, next_t - time.monotonic()))
        if time.monotonic() >= next_t:
            pub.publish(String(data=str(len(sent))))
            sent.append(time.monotonic())
            next_t += period_s
    return sent


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_or_sigterm_ends_a_recording_with_exit_0_and_a_complete_bag(graph, tmp_path, sig):
    # before: SIGTERM always, SIGINT when rclpy's shutdown won the race with the KeyboardInterrupt:
    # an ExternalShutdownException traceback and exit 1, though the bag was complete
    pub = graph.node("talker").create_publisher(String, "/chatter", RELIABLE)
    proc = _record(tmp_path / "bag", "--topics", "/chatter:std_msgs/msg/String")
    try:
        assert graph.wait_for(lambda: pub.get_subscription_count() > 0, timeout_s=20.0)
        _publish_until(graph, pub, lambda sent: len(sent) >= 20)
    finally:
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=20)
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "ExternalShutdownException" not in err, err
    (line,) = [ln for ln in out.splitlines() if ln.startswith("bag_record:")]
    assert "interrupted" in line and "written to" in line and "(closed, complete)" in line, line
    assert not read_layout(tmp_path / "bag").in_progress
    assert 1 <= bag_topics(tmp_path / "bag")["/chatter"][1] <= 20


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_a_recorder_killed_after_6_s_of_50_hz_keeps_all_but_the_last_second(graph, tmp_path, capsys, storage):
    pub = graph.node("talker50").create_publisher(String, "/chatter", RELIABLE)
    bag = tmp_path / "bag"
    proc = _record(bag, "--topics", "/chatter:std_msgs/msg/String", "--storage", storage)
    try:
        assert graph.wait_for(lambda: pub.get_subscription_count() > 0, timeout_s=20.0)
        sent = _publish_until(graph, pub, lambda s: len(s) >= 300)  # 6 s at 50 Hz
    finally:
        proc.kill()  # SIGKILL: no handler runs, nothing is closed
        proc.communicate(timeout=20)
    killed_at = time.monotonic()
    assert len(sent) == 300
    assert read_layout(bag).in_progress  # the metadata the recorder wrote as it went
    assert main(["bag", "info", str(bag)]) == 0
    info = capsys.readouterr().out
    got = [int(m.decode().data) for m in read_bag(bag, ["/chatter"])]
    # every message sent more than a second before the kill was flushed (a chunk or commit a second)
    before_last_second = sum(1 for t in sent if t < killed_at - 1.0)
    first = min(got)  # the subscription may match after the first few were sent
    assert got == sorted(got) and len(set(got)) == len(got)
    assert max(got) + 1 >= before_last_second and len(got) >= before_last_second - first, (len(got), before_last_second)
    assert re.search(rf"^  /chatter\s+{len(got)}\s+std_msgs/msg/String$", info, re.M), info
    if storage == "mcap":
        assert "warning: damaged" in info and "truncated MCAP" in info, info
    # recovery writes a whole bag beside it; the killed one is untouched
    before = sorted((p.name, p.stat().st_size) for p in bag.iterdir())
    assert main(["bag", "recover", str(bag)]) == 0
    assert "wrote" in capsys.readouterr().out
    assert sorted((p.name, p.stat().st_size) for p in bag.iterdir()) == before
    recovered = tmp_path / "bag.recovered"
    assert not read_layout(recovered).in_progress and bag_topics(recovered)["/chatter"][1] == len(got)


def test_two_publishers_of_the_pose_show_as_a_foreign_publisher(graph, tmp_path, capsys):
    # two graphs on one domain: each localizer publishes /skypilot/pose; the recorder notes both
    # publishers and each message's sequence number, and the bag says so before any replay
    pubs = [graph.node(f"radar_localizer_{i}").create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
            for i in range(2)]
    proc = _record(tmp_path / "bag", "--topics", "/skypilot/pose:geometry_msgs/msg/PoseWithCovarianceStamped")
    try:
        assert graph.wait_for(lambda: all(p.get_subscription_count() > 0 for p in pubs), timeout_s=20.0)
        msg = PoseWithCovarianceStamped()
        for i in range(40):
            msg.header.stamp.sec, msg.header.stamp.nanosec = 100 + i // 2, 0  # both stamp the same scan
            pubs[i % 2].publish(msg)
            graph.executor.spin_once(timeout_sec=0.01)
        graph.wait_for(lambda: False, timeout_s=1.0)
    finally:
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=20)
    (finding,) = [f for f in check_bag(tmp_path / "bag") if f.kind == "foreign publisher"]
    assert finding.topic == "/skypilot/pose"
    assert "2 publishers seen while recording (/radar_localizer_0, /radar_localizer_1)" in finding.detail, finding
    assert "sequence numbers step back" in finding.detail and "header stamps appear twice" in finding.detail
    assert main(["bag", "info", str(tmp_path / "bag")]) == 0
    assert "bag finding: foreign publisher: /skypilot/pose" in capsys.readouterr().out
