"""What a bag says about itself before a replay (issue 24 item 5), and a regression that never
deletes its input (issue 23 item 6). The damaged and mixed bags are made at test time from the
golden bag, as the rosbags library's tests make theirs."""

from __future__ import annotations

import json
import re
import shutil
import struct
from pathlib import Path

import pytest

from skypilot.bags import BagWriter, read_bag, read_bag_config, skypilot_typestore
from skypilot.bags.health import check_bag
from skypilot.cli import main
from skypilot.regress import compare_streams, load_streams

GOLDEN = Path(__file__).resolve().parent / "bags" / "demo_mission"
T0 = 1_700_000_000_000_000_000


def _restamp(raw: bytes, ns: int) -> bytes:
    b = bytearray(raw)
    struct.pack_into("<iI", b, 4, *divmod(ns, 1_000_000_000))
    return bytes(b)


def _header_ns(raw: bytes) -> int:
    sec, nsec = struct.unpack_from("<iI", raw, 4)
    return sec * 1_000_000_000 + nsec


@pytest.fixture(scope="module")
def reversed_window(tmp_path_factory) -> Path:
    """The golden bag with log times reversed over 3 s (4 s to 7 s after its start), as a
    recorder whose clock ran backwards there would have written it."""
    dst = tmp_path_factory.mktemp("rev") / "bag"
    ms = list(read_bag(GOLDEN))
    a, b = ms[0].timestamp_ns + 4_000_000_000, ms[0].timestamp_ns + 7_000_000_000
    with BagWriter(dst, config=read_bag_config(GOLDEN)) as w:
        for m in ms:
            w.write(m.topic, m.msgtype, a + b - m.timestamp_ns if a <= m.timestamp_ns <= b else m.timestamp_ns, m.raw)
    return dst


@pytest.fixture(scope="module")
def two_graphs(tmp_path_factory) -> Path:
    """The golden bag and a second graph's streams on the same topics: the same mission 4 s
    further on (another place on the field), re-timed to interleave with the first, each
    message's header stamp moved with it, as a second graph on the domain would publish."""
    dst = tmp_path_factory.mktemp("two") / "bag"
    store = skypilot_typestore()
    ms = list(read_bag(GOLDEN))
    shift = 4_000_000_000 - 7_000_000
    stamped = {t for t in {m.msgtype for m in ms} if store.fielddefs[t][1][0][1][1] == "std_msgs/msg/Header"}
    other = [(m.timestamp_ns - shift, m.topic, m.msgtype,
              _restamp(m.raw, _header_ns(m.raw) - shift) if m.msgtype in stamped else m.raw)
             for m in ms if m.timestamp_ns - ms[0].timestamp_ns >= 4_000_000_000 and not m.topic.endswith("/map")]
    with BagWriter(dst, config=read_bag_config(GOLDEN)) as w:
        for t, topic, msgtype, raw in sorted([(m.timestamp_ns, m.topic, m.msgtype, m.raw) for m in ms] + other,
                                             key=lambda x: x[0]):
            w.write(topic, msgtype, t, raw)
    return dst


def test_the_golden_bag_has_no_findings():
    assert check_bag(GOLDEN) == []


def test_a_reversed_time_window_is_reported_as_out_of_order_log_times(reversed_window, capsys):
    kinds = {f.kind: f for f in check_bag(reversed_window)}
    late = kinds["out-of-order"]
    # the window is 3 s long; the bag's own skew between stamps and log times moves it a little
    before = float(re.search(r"up to ([0-9.]+) s before", late.detail).group(1))
    assert 2.9 <= before <= 3.0 and "log times 4.0" in late.detail, late
    assert "clock jump" in kinds and "foreign publisher" not in kinds
    assert main(["bag", "info", str(reversed_window)]) == 0
    assert "bag finding: out-of-order:" in capsys.readouterr().out


def test_a_bag_with_a_second_graph_is_reported_as_a_foreign_publisher(two_graphs):
    foreign = {f.topic: f.detail for f in check_bag(two_graphs) if f.kind == "foreign publisher"}
    assert {"/skypilot/pose", "/skypilot/vehicle_pose"} <= set(foreign), foreign
    assert "two streams interleaved" in foreign["/skypilot/pose"]


@pytest.mark.parametrize("bag_name", ["reversed_window", "two_graphs"])
def test_regress_reports_a_mixed_bag_as_such_before_any_replay_not_as_node_regressions(bag_name, request, tmp_path,
                                                                                    capsys):
    bag = request.getfixturevalue(bag_name)
    rc = main(["regress", str(bag), "--out", str(tmp_path / "r")])
    captured = capsys.readouterr()
    assert rc == 2, captured
    kind = "out-of-order" if bag_name == "reversed_window" else "foreign publisher on /skypilot/pose"
    (err,) = captured.err.strip().splitlines()
    assert "the bag itself is inconsistent" in err and kind in err and "nothing replayed" in err, err
    assert "bag finding:" in captured.out and "REGRESSED" not in captured.out
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["verdict"] == "refused" and summary["regressions"] == [] and summary["bag_findings"]
    assert not (tmp_path / "r" / "replayed").exists()


def test_regress_never_deletes_its_input_bag(tmp_path, capsys):
    out = tmp_path / "out"
    shutil.copytree(GOLDEN, out / "replayed")  # a previous replay's output, given back as the input
    before = {p.name: p.read_bytes() for p in (out / "replayed").iterdir()}
    rc = main(["regress", str(out / "replayed"), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and "contains the input bag" in err and "nothing was deleted" in err, err
    assert {p.name: p.read_bytes() for p in (out / "replayed").iterdir()} == before
    for bad_out in (out / "replayed", out / "replayed" / "sub"):
        assert main(["regress", str(out / "replayed"), "--out", str(bad_out)]) == 2
        capsys.readouterr()
    assert {p.name: p.read_bytes() for p in (out / "replayed").iterdir()} == before
    # a replayed/ that this command did not write (no marker) is never replaced
    other = tmp_path / "other"
    shutil.copytree(GOLDEN, other / "replayed")
    assert main(["regress", str(GOLDEN), "--out", str(other)]) == 2
    assert "was not written by skypilot regress" in capsys.readouterr().err
    assert (other / "replayed" / "metadata.yaml").is_file()


def _bag(path: Path, scans: int, posed: set[int]) -> Path:
    """``scans`` scans 50 ms apart and a pose (stamped as its scan) for those in ``posed``."""
    st = skypilot_typestore()
    T = st.types
    with BagWriter(path) as w:
        for i in range(scans):
            ns = T0 + i * 50_000_000
            header = T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9),
                                              frame_id="map")
            scan = T["sensor_msgs/msg/LaserScan"](header=header, angle_min=0.0, angle_max=1.0, angle_increment=0.5,
                                                  time_increment=0.0, scan_time=0.0, range_min=0.1, range_max=20.0,
                                                  ranges=__import__("numpy").array([1.0, 1.0, 1.0], dtype="float32"),
                                                  intensities=__import__("numpy").array([], dtype="float32"))
            w.write("/skypilot/scan", "sensor_msgs/msg/LaserScan", ns, scan)
            if i in posed:
                pose = T["geometry_msgs/msg/PoseWithCovarianceStamped"](
                    header=header, pose=T["geometry_msgs/msg/PoseWithCovariance"](
                        pose=T["geometry_msgs/msg/Pose"](position=T["geometry_msgs/msg/Point"](x=1.0 + 0.1 * i, y=1.0, z=0.8),
                                                         orientation=T["geometry_msgs/msg/Quaternion"](x=0, y=0, z=0, w=1)),
                        covariance=__import__("numpy").eye(6).ravel() * 0.0004))
                w.write("/skypilot/pose", "geometry_msgs/msg/PoseWithCovarianceStamped", ns + 3_000_000, pose)
    return path


def test_scans_the_replay_fixed_and_the_live_run_did_not_are_a_separate_finding_not_a_regression(tmp_path):
    # the live run fixed 30 of 40 scans (a loaded machine); the replay fixes all 40
    live = _bag(tmp_path / "live", 40, set(range(40)) - set(range(5, 40, 4)))
    replay = _bag(tmp_path / "replay", 40, set(range(40)))
    rec = load_streams(live, ["/skypilot/pose", "/skypilot/scan"])
    c = compare_streams(rec, load_streams(replay, ["/skypilot/pose"]), topics=["/skypilot/pose"], pose_pairing="stamp")
    assert c.passed, [f.line() for f in c.regressions]
    extra = next(f for f in c.findings if f.figure.startswith("scans fixed in the replay only"))
    assert extra.replayed == 9 and extra.ok
    count = next(f for f in c.findings if f.figure == "messages")
    assert (count.recorded, count.replayed) == (31, 31)
    # a replayed pose of a stamp no recorded scan had is no such fix: it still counts
    odd = _bag(tmp_path / "odd", 48, set(range(48)))
    c = compare_streams(rec, load_streams(odd, ["/skypilot/pose"]), topics=["/skypilot/pose"], pose_pairing="stamp")
    assert not c.passed and next(f for f in c.findings if f.figure == "messages").replayed == 39


def test_where_sequence_numbers_show_one_writer_repeated_stamps_are_no_second_source(tmp_path):
    # the demo's simulator, starved on a loaded machine, stamps a scan like the one before (111
    # of 1 080 at load 10): with the publisher's sequence numbers recorded, one writer is one source
    def copy(dst: Path, numbered: bool) -> Path:
        last: dict[str, bytes] = {}
        with BagWriter(dst, config=read_bag_config(GOLDEN)) as w:
            for i, m in enumerate(read_bag(GOLDEN)):
                raw = m.raw
                if m.topic == "/skypilot/scan" and i % 3 == 0 and m.topic in last:  # a third repeat a stamp
                    raw = _restamp(raw, _header_ns(last[m.topic]))
                last[m.topic] = raw
                w.write(m.topic, m.msgtype, m.timestamp_ns, raw, i + 1 if numbered else 0)
        return dst

    assert check_bag(copy(tmp_path / "numbered", True)) == []
    (found,) = check_bag(copy(tmp_path / "plain", False))
    assert (found.kind, found.topic) == ("foreign publisher", "/skypilot/scan") and "appear twice" in found.detail


def _retimed(dst: Path, retime) -> Path:
    """The golden bag with each message's log time ``retime(seconds since start, ns)`` (None: dropped)."""
    ms = list(read_bag(GOLDEN))
    with BagWriter(dst, config=read_bag_config(GOLDEN)) as w:
        for m in ms:
            t = retime((m.timestamp_ns - ms[0].timestamp_ns) * 1e-9, m.timestamp_ns)
            if t is not None:
                w.write(m.topic, m.msgtype, t, m.raw)
    return dst


def test_a_gap_and_a_clock_jump_are_told_apart_by_the_header_stamps(tmp_path):
    # nothing recorded from 5 s to 7 s: a gap on the steady topics, the stamps have the hole too
    gap = _retimed(tmp_path / "gap", lambda s, ns: None if 5.0 <= s < 7.0 else ns)
    found = check_bag(gap)
    gaps = {f.topic for f in found if f.kind == "gap"}
    assert {"/skypilot/scan", "/skypilot/pose", "/skypilot/attitude"} <= gaps, found
    assert not any(f.blocks_replay or f.kind == "clock jump" for f in found), found
    # the recorder's clock leaps 5 s at 6 s: the log times have a hole the stamps do not
    jump = _retimed(tmp_path / "jump", lambda s, ns: ns + 5_000_000_000 if s >= 6.0 else ns)
    found = check_bag(jump)
    (clock,) = [f for f in found if f.kind == "clock jump"]
    leap = float(re.search(r"up to \+([0-9.]+) s", clock.detail).group(1))
    # 5 s, plus at most the bag's own latency between a stamp and its log time (0.3-0.4 s here)
    assert 5.0 <= leap <= 5.5 and not any(f.kind in ("gap", "out-of-order") for f in found), found
