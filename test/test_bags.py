"""rosbag2 bags through rosbags: real bags written by rosbag2, and golden flight bags."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from skypilot.bags import BagError, BagWriter, bag_topics, read_bag, skypilot_typestore
from skypilot.grid import load_map
from skypilot.localization import SignedDistanceField, localize
from skypilot.localization.scan import Scan
from skypilot.planners import make_planner
from skypilot.sim.flight_log import write_flight_bag



@pytest.mark.parametrize("bag", ["sqlite3_talker", "mcap_talker"])
def test_real_rosbag2_talker_bags_read_in_order(bag, real_data):
    bags = real_data / "rosbag2"
    if not (bags / bag).is_dir():
        pytest.skip(f"{bags / bag} not present")
    assert bag_topics(bags / bag)["/topic"] == ("std_msgs/msg/String", 10)
    messages = list(read_bag(bags / bag, ["/topic"]))
    assert [m.decode().data for m in messages] == [f"Hello, world! {i}" for i in range(10)]
    stamps = [m.timestamp_ns for m in messages]
    assert stamps == sorted(stamps) and len(set(stamps)) == 10


def test_unknown_types_read_raw_but_do_not_decode(real_data):
    bag = real_data / "rosbag2" / "mcap_cdr_test"
    if not bag.is_dir():
        pytest.skip("cdr_test bag not present")
    messages = list(read_bag(bag))
    assert len(messages) == 7 and {m.msgtype for m in messages} == {"test_msgs/msg/Arrays", "test_msgs/msg/BasicTypes"}
    with pytest.raises(KeyError):
        messages[0].decode()  # test_msgs is not part of our typestore


def test_not_a_bag_and_missing_storage_are_clear_errors(tmp_path):
    with pytest.raises(BagError, match="not a rosbag2 bag"):
        list(read_bag(tmp_path))
    (tmp_path / "metadata.yaml").write_text(
        "rosbag2_bagfile_information:\n  relative_file_paths: [gone.mcap]\n")
    with pytest.raises(BagError, match="storage files missing"):
        list(read_bag(tmp_path))
    (tmp_path / "metadata.yaml").write_text(": not yaml : [")
    with pytest.raises(BagError, match="not rosbag2 metadata"):
        bag_topics(tmp_path)


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_skypilot_messages_round_trip(tmp_path, storage):
    store = skypilot_typestore()
    Cell, PathPlan = store.types["skypilot_msgs/msg/Cell"], store.types["skypilot_msgs/msg/PathPlan"]
    Header, Time = store.types["std_msgs/msg/Header"], store.types["builtin_interfaces/msg/Time"]
    plan = PathPlan(header=Header(stamp=Time(sec=1, nanosec=2), frame_id="map"), plan_id=3,
                    start=Cell(x=0, y=0), cells=[Cell(x=0, y=1), Cell(x=1, y=1)], waypoints=[],
                    instruction="search quadrant II carefully", mission_spec_json="{}", backend="grounded",
                    predicted_coverage_rate=0.5, predicted_duplicate_rate=0.0, compliance=1.0,
                    planning_latency_s=0.004, explanation="test")
    with BagWriter(tmp_path / "bag", storage) as bag:
        bag.write("/skypilot/path_plan", "skypilot_msgs/msg/PathPlan", 5, plan)
    (got,) = read_bag(tmp_path / "bag")
    back = got.decode()
    assert [(c.x, c.y) for c in back.cells] == [(0, 1), (1, 1)]
    assert back.instruction == "search quadrant II carefully" and back.plan_id == 3
    with pytest.raises(BagError, match="never overwritten"):
        BagWriter(tmp_path / "bag")


@pytest.fixture(scope="module")
def golden_bag(tmp_path_factory):
    grid = load_map(Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml")
    # a fixed effort: a time-budgeted search at load may pick another 87-move walk, and the fix is looser
    # along the open west column (CI-like load: RMS 0.07 m on one such walk against 0.005 m on this one)
    plan = make_planner("grounded", search_nodes=20_000).plan(grid, None, (0, 0))
    path = tmp_path_factory.mktemp("golden") / "flight"
    cells = [(0, 0), *plan.cells[:30]]
    samples = write_flight_bag(path, grid, cells, speed_m_s=2.0, rate_hz=10.0)
    return grid, cells, samples, path


def test_golden_bag_replays_through_the_localizer_to_centimetres(golden_bag):
    grid, _cells, samples, path = golden_bag
    sdf = SignedDistanceField.from_grid(grid)
    yaw = None
    prior = (samples[0].x, samples[0].y)
    errors, surprises = [], []
    truth = iter(samples)
    for m in read_bag(path, ["/skypilot/attitude", "/skypilot/scan"]):
        msg = m.decode()
        if m.topic == "/skypilot/attitude":
            q = msg.quaternion
            yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y**2 + q.z**2))
            continue
        scan = Scan(ranges=np.asarray(msg.ranges, dtype=float), angle_min=msg.angle_min,
                    angle_increment=msg.angle_increment, range_min=msg.range_min, range_max=msg.range_max)
        fix = localize(sdf, scan, yaw, prior)
        prior = fix.position
        s = next(truth)
        err = np.array([fix.x - s.x, fix.y - s.y])
        errors.append(float(np.hypot(*err)))
        surprises.append(float(err @ np.linalg.inv(fix.covariance) @ err))
    errors = np.array(errors)
    assert len(errors) == len(samples)
    # Where the open field edge leaves one axis unseen the fix is looser (up to ~0.2 m along
    # the west column) and its covariance says so: RMS and p95 small, nothing beyond 4 sigma.
    assert np.sqrt(np.mean(errors**2)) <= 0.03
    assert np.percentile(errors, 95) <= 0.06
    assert max(surprises) < 16.0


def test_cli_bag_info_and_flight(tmp_path, capsys):
    from skypilot.cli import main

    sample = Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml"
    assert main(["bag", "flight", "--map", str(sample), "--cells", "3", "--out", str(tmp_path / "b")]) == 0
    assert main(["bag", "info", str(tmp_path / "b")]) == 0
    out = capsys.readouterr().out
    assert "/skypilot/scan" in out and "sensor_msgs/msg/LaserScan" in out
    assert main(["bag", "info", str(tmp_path / "missing")]) == 2
    assert "not a rosbag2 bag" in capsys.readouterr().err
