"""skypilot regress over real rclpy: the shipped demo bag replays clean, planted regressions
fail naming topic, figure and tolerance, --rate does not change the verdict, bags that cannot
be replayed say why."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from skypilot_bringup import regress_runner
from skypilot_localization.radar_localizer_node import RadarLocalizerNode

from skypilot.bags import slice_bag
from skypilot.cli import main

pytestmark = pytest.mark.ros

DEMO_BAG = Path(__file__).resolve().parents[1] / "bags" / "demo_mission"


class OffsetLocalizer(RadarLocalizerNode):
    """A localizer with a planted 10 cm bias east."""

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        publish = self.pose_pub.publish

        def shifted(msg) -> None:
            msg.pose.pose.position.x += 0.10
            publish(msg)

        self.pose_pub.publish = shifted


@pytest.fixture(scope="module")
def short_bag() -> Path:
    """The shipped demo bag: the first 12 s of a `make demo` mission (takeoff, the first cells)."""
    if not DEMO_BAG.is_dir():
        pytest.skip(f"{DEMO_BAG} not present")
    return DEMO_BAG


# Timings are wall clock on a shared machine: the tests judge every other figure.
NO_TIMINGS = ["--tolerance", "latency_slack_s=60"]


@pytest.fixture(scope="module")
def first_6_s(short_bag, tmp_path_factory) -> Path:
    """The bag's first 6 s (takeoff, the first cells): rate 1 takes the bag's own duration."""
    path = tmp_path_factory.mktemp("slice") / "bag"
    slice_bag(short_bag, path, end_s=6.0)
    return path


def _regress(argv: list[str], capsys) -> tuple[int, str, str]:
    rc = main(["regress", *argv, *NO_TIMINGS])
    captured = capsys.readouterr()
    return rc, captured.out, captured.err


def _figures(out: Path) -> list[dict]:
    return [f for f in json.loads((out / "summary.json").read_text())["findings"] if not f["timing"]]


def test_a_localizer_offset_of_10_cm_exits_1_naming_topic_figure_tolerance(first_6_s, tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(regress_runner.NODE_CLASSES, "localizer", OffsetLocalizer)
    rc, out, _ = _regress([str(first_6_s), "--nodes", "localizer", "--rate", "50", "--out", str(tmp_path)], capsys)
    assert rc == 1, out
    line = next(ln for ln in out.splitlines() if "position difference p95" in ln)
    assert "REGRESSED /skypilot/pose position difference p95 (m)" in line and "(tolerance <= 0.05 m)" in line
    p95 = next(f for f in _figures(tmp_path) if f["figure"] == "position difference p95 (m)")["replayed"]
    assert p95 == pytest.approx(0.10, abs=0.005)
    assert "**FAIL" in (tmp_path / "report.md").read_text()
    assert (tmp_path / "trajectory.png").stat().st_size > 0 and (tmp_path / "coverage_diff.png").stat().st_size > 0


def test_a_planner_that_revisits_more_exits_1_on_dr(short_bag, tmp_path, capsys):
    rc, out, _ = _regress([str(short_bag), "--nodes", "planner", "--rate", "50", "--set", "planner.planner=greedy",
                           "--out", str(tmp_path)], capsys)
    assert rc == 1, out
    assert "REGRESSED /skypilot/path_plan DR (mean over paired plans)" in out and "(tolerance rise <= 0.01)" in out


def test_rate_4_gives_the_verdict_and_figures_of_rate_1(first_6_s, tmp_path, capsys):
    results = {}
    for rate in ("1", "4"):
        rc, out, _ = _regress([str(first_6_s), "--rate", rate, "--out", str(tmp_path / rate)], capsys)
        results[rate] = (rc, _figures(tmp_path / rate))
    assert results["1"][0] == 0, (tmp_path / "1" / "report.md").read_text()
    assert results["1"] == results["4"]  # sim time: the same figures, not just the same verdict
    # the player stands in for every recorded publisher: no replayed node calls it an unexpected source
    from skypilot.bags import read_bag

    keys = {kv.key for m in read_bag(tmp_path / "1" / "replayed", ["/diagnostics"]) for st in m.decode().status
            for kv in st.values}
    assert "source_warning" not in keys and "source_conflict" not in keys, keys


def test_a_bag_without_the_inputs_names_the_missing_topics(short_bag, tmp_path, capsys, real_data):
    no_attitude = tmp_path / "no_attitude"
    slice_bag(short_bag, no_attitude, drop=["/skypilot/attitude"])
    rc, _, err = _regress([str(no_attitude), "--nodes", "localizer", "--out", str(tmp_path / "r")], capsys)
    assert rc == 2 and "missing topics /skypilot/attitude (radar_localizer)" in err, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    # The real rosbag2 bags (a talker's /topic, test_msgs types): none carries the graph's inputs,
    # each is refused with the list of what it lacks and what it has.
    for name in ("mcap_talker", "sqlite3_talker", "mcap_cdr_test"):
        real = real_data / "rosbag2" / name
        if not real.is_dir():
            continue
        rc, _, err = _regress([str(real), "--out", str(tmp_path / name)], capsys)
        assert rc == 2 and "missing topics" in err and "/skypilot/scan (radar_localizer" in err, err
        assert "the bag has" in err and len(err.strip().splitlines()) == 1


def _replayed(bag: Path) -> list[tuple]:
    """A replayed bag's messages as (topic, stamp, content): everything but the planner's own
    wall-clock figure (planning_latency_s), and of /diagnostics (which carries it too) who spoke."""
    from skypilot.bags import read_bag, skypilot_typestore

    store = skypilot_typestore()
    out = []
    for m in read_bag(bag):
        raw = m.raw
        if m.topic == "/diagnostics":
            raw = ",".join(s.name for s in m.decode(store).status).encode()
        elif m.msgtype == "skypilot_msgs/msg/PathPlan":
            msg = m.decode(store)
            msg.planning_latency_s = 0.0
            raw = store.serialize_cdr(msg, m.msgtype)
        out.append((m.topic, m.timestamp_ns, bytes(raw)))
    return out


def test_replay_is_counted_lock_step_the_same_bag_twice_even_with_no_quiet_period(first_6_s, tmp_path):
    # lock-step counts deliveries instead of waiting for a quiet moment: with no quiet period
    # at all (a timed drain would publish the next scan before DDS delivered the pose) the
    # replay writes the same messages, stamps and order as with one; the nodes' 1 s timers
    # (diagnostics, occupancy) run in the same order too
    from skypilot.bags import read_bag_config
    from skypilot.regress.streams import OUTPUT_TIMES_KEY

    runs = []
    for i, quiet in enumerate((0.0, 0.002)):
        result = regress_runner.replay(first_6_s, tmp_path / f"r{i}", ["localizer", "mapper", "planner"],
                                       rate=50.0, quiet_s=quiet)
        assert result.lost_deliveries == 0
        runs.append(_replayed(tmp_path / f"r{i}"))
    assert runs[0] == runs[1]
    poses = [r for r in runs[0] if r[0] == "/skypilot/pose"]
    # the bag's first 6 s: a scan for each vehicle pose (15-20 Hz), every one fixed
    assert len(poses) >= 60 and {r[0] for r in runs[0]} >= {"/skypilot/coverage_map", "/skypilot/path_plan",
                                                             "/skypilot/occupancy", "/diagnostics"}
    # the wall-clock output times (latencies) are kept beside the deterministic stamps
    times = read_bag_config(tmp_path / "r0")[OUTPUT_TIMES_KEY]
    assert len(times["/skypilot/pose"]) == len(poses)


def test_regress_namespace_replays_and_compares_another_drones_bag(first_6_s, tmp_path, capsys):
    # the demo bag's first 6 s as /uav2 recorded it: `--namespace uav2` runs the nodes there and
    # judges /uav2's topics; without it the default drone's nodes find none of their inputs
    from skypilot.bags import BagWriter, read_bag, read_bag_config

    config = json.loads(json.dumps(read_bag_config(first_6_s)).replace('"/skypilot/', '"/uav2/'))
    uav2 = tmp_path / "uav2"
    with BagWriter(uav2, "mcap", config) as writer:
        for m in read_bag(first_6_s):
            writer.write(m.topic.replace("/skypilot/", "/uav2/", 1), m.msgtype, m.timestamp_ns, m.raw)
    rc, out, _ = _regress([str(uav2), "--namespace", "uav2", "--rate", "50", "--out", str(tmp_path / "r")], capsys)
    assert rc == 0, out
    figures = {(f["topic"], f["figure"]): f for f in _figures(tmp_path / "r")}
    assert figures[("/uav2/pose", "position difference p95 (m)")]["replayed"] <= 0.05
    assert figures[("/uav2/coverage_map", "cells covered in one map only")]["replayed"] == 0
    assert ("/uav2/path_plan", "plans answered from the same cell (within 2 s)") in figures
    assert not any(topic.startswith("/skypilot/") for topic, _ in figures)
    assert "- namespace: uav2" in (tmp_path / "r" / "report.md").read_text()
    rc, _, err = _regress([str(uav2), "--out", str(tmp_path / "d")], capsys)
    assert rc == 2 and "missing topics /skypilot/attitude" in err, err


@pytest.mark.slow
def test_a_demo_mission_records_itself_and_replays_clean(tmp_path, sample_map, capsys):
    # make demo's mission, as `make demo` flies it: its bag, replayed through today's nodes, passes
    from skypilot_bringup.mission_demo import run_mission

    report = run_mission(str(sample_map), (0, 0), "cover the whole field, never enter the no-fly zone at (6, 1)",
                         time_scale=2.0, speed=2.0, timeout_s=120.0, out_dir=tmp_path / "demo", quiet=True)
    assert report.covered
    rc, out, _ = _regress([str(tmp_path / "demo" / "bag"), "--rate", "4", "--out", str(tmp_path / "r")], capsys)
    assert rc == 0, out
    figures = {f["figure"]: f for f in _figures(tmp_path / "r")}
    assert figures["position difference p95 (m)"]["replayed"] <= 0.05
    assert figures["cells covered in one map only"]["replayed"] == 0


def test_a_bag_recorded_elsewhere_replays_with_defaults_seeded_from_its_first_pose(first_6_s, tmp_path, capsys):
    # `ros2 bag record` stores no configuration: the nodes' defaults, the localizer started at
    # the recording's first pose (it would otherwise wait for /initialpose and publish nothing)
    from skypilot.bags import BagWriter, read_bag, read_bag_config

    plain = tmp_path / "plain"
    with BagWriter(plain) as bag:
        for m in read_bag(first_6_s):
            bag.write(m.topic, m.msgtype, m.timestamp_ns, m.raw)
    assert read_bag_config(plain) is None
    rc, out, _ = _regress([str(plain), "--nodes", "localizer", "--rate", "50", "--out", str(tmp_path / "r")], capsys)
    assert rc == 0, out
    paired = next(f for f in _figures(tmp_path / "r") if f["figure"] == "paired poses")
    assert paired["replayed"] >= 0.95


@pytest.mark.parametrize("cut", ["last_200_bytes", "half"])
def test_a_truncated_mcap_replays_up_to_its_last_whole_record_with_a_warning(first_6_s, tmp_path, capsys, cut):
    # before: "File end magic is invalid", exit 2, nothing replayed
    import shutil

    bag = tmp_path / "cut"
    shutil.copytree(first_6_s, bag)
    (storage,) = bag.glob("*.mcap")
    data = storage.read_bytes()
    storage.write_bytes(data[:-200] if cut == "last_200_bytes" else data[: len(data) // 2])
    rc, out, err = _regress([str(bag), "--rate", "50", "--out", str(tmp_path / "r")], capsys)
    assert rc == 0, (out, err)  # the recording and its replay end at the same place
    assert "bag finding: damaged: bag.mcap: truncated MCAP (no footer)" in out, out
    report = (tmp_path / "r" / "report.md").read_text()
    assert "## Bag findings" in report and "truncated MCAP" in report
    assert storage.read_bytes() == (data[:-200] if cut == "last_200_bytes" else data[: len(data) // 2])
