"""skypilot.regress without ROS: comparing two bags' outputs, the report, the CLI's errors."""

from __future__ import annotations

import functools
import json
from pathlib import Path

import pytest
from skypilot.bags import BagWriter, read_bag_config, skypilot_typestore
from skypilot.cli import main
from skypilot.errors import RefusedInputError
from skypilot.grid import load_map
from skypilot.planners import make_planner
from skypilot.regress import Tolerances, compare_streams, load_streams

SAMPLE = Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml"
T0 = 1_700_000_000_000_000_000


EFFORT = {"grounded": {"search_nodes": 20_000}, "greedy": {}}  # fixed effort: the same walk on a loaded machine


@functools.lru_cache(maxsize=None)
def _flown() -> tuple:
    """The flown cells, computed once for every bag: with a time budget a loaded machine gave
    the greedy bag another walk, so its poses and plans did not pair with the reference's."""
    return ((0, 0), *make_planner("grounded", **EFFORT["grounded"]).plan(load_map(SAMPLE), None, (0, 0)).cells[:8])


@functools.lru_cache(maxsize=None)
def _plans(planner: str) -> tuple[tuple, dict]:
    """The flown cells and each cell's plan, computed once: every bag of a test module shares
    them (a native kernel rebuilt mid-run must not make two 'equal' bags differ)."""
    grid, cells = load_map(SAMPLE), _flown()
    return cells, {c: tuple(make_planner(planner, **EFFORT[planner]).plan(grid, None, c).cells) for c in cells}


def _outputs(path: Path, offset_m: float = 0.0, planner: str = "grounded", poses: int = 40,
             config: dict | None = None) -> Path:
    """A small recording: poses along a plan, a coverage map per cell, a plan per cell."""
    st = skypilot_typestore()
    T = st.types
    grid = load_map(SAMPLE)
    cells, plans = _plans(planner)
    stamp = lambda ns: T["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9)  # noqa: E731
    header = lambda ns: T["std_msgs/msg/Header"](stamp=stamp(ns), frame_id="map")  # noqa: E731
    cell_msg = lambda c: T["skypilot_msgs/msg/Cell"](x=c[0], y=c[1])  # noqa: E731
    visits = [0] * (grid.width * grid.height)
    with BagWriter(path, config=config) as bag:
        for i in range(poses):
            ns = T0 + i * 50_000_000
            cell = cells[min(i // 5, len(cells) - 1)]
            x, y = grid.cell_center(cell)
            cov = [0.0] * 36
            cov[0] = cov[7] = 0.0004
            pose = T["geometry_msgs/msg/PoseWithCovarianceStamped"](
                header=header(ns), pose=T["geometry_msgs/msg/PoseWithCovariance"](
                    pose=T["geometry_msgs/msg/Pose"](position=T["geometry_msgs/msg/Point"](x=x + offset_m, y=y, z=0.8),
                                                     orientation=T["geometry_msgs/msg/Quaternion"](x=0, y=0, z=0, w=1)),
                    covariance=__import__("numpy").array(cov)))
            bag.write("/skypilot/pose", "geometry_msgs/msg/PoseWithCovarianceStamped", ns + 3_000_000, pose)
            if i % 5:
                continue
            visits[cell[1] * grid.width + cell[0]] += 1
            np = __import__("numpy")
            cov_map = T["skypilot_msgs/msg/CoverageMap"](
                header=header(ns), width=grid.width, height=grid.height, resolution=grid.resolution,
                origin=T["geometry_msgs/msg/Pose"](position=T["geometry_msgs/msg/Point"](x=0, y=0, z=0),
                                                   orientation=T["geometry_msgs/msg/Quaternion"](x=0, y=0, z=0, w=1)),
                obstacles=np.array(grid.obstacles.ravel(), dtype=bool), visit_counts=np.array(visits, dtype=np.uint16),
                current_cell=cell_msg(cell), has_current_cell=True, coverage_rate=0.0, duplicate_rate=0.0,
                trajectory_length=i // 5 + 1)
            bag.write("/skypilot/coverage_map", "skypilot_msgs/msg/CoverageMap", ns + 4_000_000, cov_map)
            plan_cells = plans[cell]
            msg = T["skypilot_msgs/msg/PathPlan"](
                header=header(ns), plan_id=i, start=cell_msg(cell), cells=[cell_msg(c) for c in plan_cells],
                waypoints=[], instruction="", mission_spec_json="", backend=planner, predicted_coverage_rate=0.0,
                predicted_duplicate_rate=0.0, compliance=1.0, planning_latency_s=0.004, explanation="")
            bag.write("/skypilot/path_plan", "skypilot_msgs/msg/PathPlan", ns + 5_000_000, msg)
    return path


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    d = tmp_path_factory.mktemp("regress")
    return {"ref": _outputs(d / "ref", config={"map": {"width": 10}, "nodes": {"planner": {"c2": 0.0}}}),
            "same": _outputs(d / "same"), "offset": _outputs(d / "offset", offset_m=0.10),
            "greedy": _outputs(d / "greedy", planner="greedy")}


def test_a_bag_compared_with_an_equal_one_passes(bags):
    c = compare_streams(load_streams(bags["ref"]), load_streams(bags["same"]))
    assert c.passed, [f.line() for f in c.regressions]
    figures = {(f.topic, f.figure) for f in c.findings}
    assert ("/skypilot/pose", "position difference p95 (m)") in figures
    assert ("/skypilot/coverage_map", "cells covered in one map only") in figures
    assert ("/skypilot/path_plan", "DR (mean over paired plans)") in figures


def test_a_10_cm_pose_offset_regresses_naming_topic_figure_tolerance(bags):
    c = compare_streams(load_streams(bags["ref"]), load_streams(bags["offset"]))
    (bad,) = c.regressions
    assert (bad.topic, bad.figure, bad.tolerance) == ("/skypilot/pose", "position difference p95 (m)", "<= 0.05 m")
    assert bad.replayed == pytest.approx(0.10, abs=1e-6)
    # a looser tolerance lets it pass: the figure, not the topic, decides
    assert compare_streams(load_streams(bags["ref"]), load_streams(bags["offset"]),
                           Tolerances.from_overrides(["pose_position_p95_m=0.11"])).passed


def test_a_planner_that_revisits_more_regresses_on_dr(bags):
    c = compare_streams(load_streams(bags["ref"]), load_streams(bags["greedy"]))
    lines = [f.line() for f in c.regressions]
    dr = [f for f in c.regressions if f.figure.startswith("DR")]
    assert dr and dr[0].topic == "/skypilot/path_plan" and dr[0].tolerance == "rise <= 0.01", lines
    assert dr[0].replayed > dr[0].recorded


def test_tolerance_overrides_are_checked():
    assert Tolerances.from_overrides(["plan_dr_rise=0.2"]).plan_dr_rise == 0.2
    with pytest.raises(RefusedInputError, match="unknown tolerance 'nope'"):
        Tolerances.from_overrides(["nope=1"])
    with pytest.raises(RefusedInputError, match="must be finite and >= 0"):
        Tolerances.from_overrides(["plan_dr_rise=-1"])
    with pytest.raises(RefusedInputError, match="NAME=VALUE"):
        Tolerances.from_overrides(["plan_dr_rise"])


def test_cli_bag_compare_exit_codes_report_and_determinism(bags, tmp_path, capsys):
    assert main(["bag", "compare", str(bags["ref"]), str(bags["same"]), "--pairing", "stamp"]) == 0
    assert main(["bag", "compare", str(bags["ref"]), str(bags["offset"]), "--pairing", "stamp",
                 "--out", str(tmp_path / "a")]) == 1
    out = capsys.readouterr().out
    assert "REGRESSED /skypilot/pose position difference p95 (m)" in out and "(tolerance <= 0.05 m)" in out
    main(["bag", "compare", str(bags["ref"]), str(bags["offset"]), "--pairing", "stamp", "--out", str(tmp_path / "b")])
    for name in ("report.md", "summary.json", "trajectory.png", "coverage_diff.png"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    summary = json.loads((tmp_path / "a" / "summary.json").read_text())
    assert summary["verdict"] == "fail" and len(summary["regressions"]) == 1
    assert "**FAIL: 1 regressed**" in (tmp_path / "a" / "report.md").read_text()


def test_truncated_and_foreign_bags_are_one_line_errors(bags, tmp_path, capsys):
    # an MCAP cut short is read up to its last whole record, with a warning naming the loss; one
    # cut inside its first records has nothing to read, and a foreign bag is refused: one line each
    import shutil

    cut = tmp_path / "cut"
    shutil.copytree(bags["ref"], cut)
    (storage,) = cut.glob("*.mcap")
    data = storage.read_bytes()
    storage.write_bytes(data[: len(data) // 2])
    assert main(["bag", "info", str(cut)]) == 0
    out = capsys.readouterr().out
    assert "warning: damaged: ref.mcap: truncated MCAP (no footer)" in out and "bytes (after byte" in out, out
    stub = tmp_path / "stub"
    shutil.copytree(bags["ref"], stub)
    (storage,) = stub.glob("*.mcap")
    storage.write_bytes(data[:200])
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "flight.bag").write_bytes(b"#ROSBAG V2.0\n" + b"\0" * 64)  # a ROS 1 bag
    for argv in (["bag", "compare", str(stub), str(bags["ref"])], ["bag", "info", str(stub)],
                 ["regress", str(stub), "--out", str(tmp_path / "r")],
                 ["regress", str(foreign), "--out", str(tmp_path / "r")]):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "Traceback" not in err, err
        assert ("cannot read" in err or "not a rosbag2 bag" in err), err


def test_bag_info_prints_the_stored_configuration(bags, capsys):
    assert read_bag_config(bags["ref"]) == {"map": {"width": 10}, "nodes": {"planner": {"c2": 0.0}}}
    assert read_bag_config(bags["same"]) is None
    assert main(["bag", "info", str(bags["ref"])]) == 0
    out = capsys.readouterr().out
    assert "configuration: map" in out and "node planner: c2=0.0" in out
    assert main(["bag", "info", str(bags["same"])]) == 0
    assert "no stored configuration" in capsys.readouterr().out


def test_cli_bag_slice_keeps_the_configuration(bags, tmp_path, capsys):
    assert main(["bag", "slice", str(bags["ref"]), str(tmp_path / "s"), "--end", "0.5", "--drop", "/skypilot/path_plan"]) == 0
    assert "wrote" in capsys.readouterr().out
    short = load_streams(tmp_path / "s")
    # poses every 50 ms from 3 ms, maps every 250 ms from 4 ms: 0.5 s after the first message
    assert short.counts == {"/skypilot/pose": 11, "/skypilot/coverage_map": 2}
    assert read_bag_config(tmp_path / "s") == read_bag_config(bags["ref"])
    assert main(["bag", "slice", str(bags["ref"]), str(tmp_path / "s2"), "--end", "-1"]) == 2
    assert "--end must be a positive" in capsys.readouterr().err


def _rehome(src: Path, dst: Path, namespace: str, config: dict | None = None) -> Path:
    """``src`` as if the drone /NAMESPACE had recorded it (topics moved from /skypilot/)."""
    from skypilot.bags import read_bag

    with BagWriter(dst, config=config) as bag:
        for m in read_bag(src):
            bag.write(m.topic.replace("/skypilot/", f"/{namespace}/", 1), m.msgtype, m.timestamp_ns, m.raw)
    return dst


def test_another_drones_bags_compare_on_its_own_topics(bags, tmp_path):
    ref, offset = _rehome(bags["ref"], tmp_path / "ref", "uav2"), _rehome(bags["offset"], tmp_path / "off", "uav2")
    rec = load_streams(ref, namespace="uav2")
    assert len(rec.poses) == 40 and rec.coverage and rec.plans and rec.names.pose == "/uav2/pose"
    assert not load_streams(ref).poses  # the default drone's names find nothing of /uav2's
    c = compare_streams(rec, load_streams(offset, namespace="/uav2/"))
    (bad,) = c.regressions
    assert (bad.topic, bad.figure) == ("/uav2/pose", "position difference p95 (m)")
    assert {"/uav2/coverage_map", "/uav2/path_plan"} <= {f.topic for f in c.findings}
    assert not any(f.topic.startswith("/skypilot/") for f in c.findings)


def test_cli_bag_compare_takes_another_drones_namespace(bags, tmp_path, capsys):
    ref, offset = _rehome(bags["ref"], tmp_path / "ref", "uav2"), _rehome(bags["offset"], tmp_path / "off", "uav2")
    same = _rehome(bags["same"], tmp_path / "same", "uav2")
    assert main(["bag", "compare", str(ref), str(same), "--pairing", "stamp", "--namespace", "uav2"]) == 0
    assert main(["bag", "compare", str(ref), str(offset), "--pairing", "stamp", "--namespace", "uav2"]) == 1
    out = capsys.readouterr().out
    assert "REGRESSED /uav2/pose position difference p95 (m)" in out
    assert main(["bag", "compare", str(ref), str(same), "--namespace", "uav 2"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "namespace must name a drone" in err, err


@pytest.mark.parametrize("bad", ["", "/", "uav 2", "2uav", "/x//y"])
def test_a_namespace_that_names_no_drone_is_refused(bad, bags, tmp_path, capsys):
    from skypilot.regress.streams import GraphTopics

    with pytest.raises(RefusedInputError, match="namespace must name a drone"):
        GraphTopics(bad)
    assert main(["regress", str(bags["ref"]), "--namespace", bad, "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "namespace must name a drone" in err, err


def test_a_replays_pose_latency_is_read_from_its_stored_output_times(tmp_path):
    # a replayed bag is stamped deterministically; the wall-clock output times sit beside it
    from skypilot.regress.streams import OUTPUT_TIMES_KEY

    plain = load_streams(_outputs(tmp_path / "plain", poses=20))
    assert plain.pose_latencies_s == pytest.approx([0.003] * 20)  # receive time - stamp, as written
    times = [p.stamp_ns + 7_000_000 * (i + 1) for i, p in enumerate(plain.poses)]
    replay = load_streams(_outputs(tmp_path / "replay", poses=20, config={OUTPUT_TIMES_KEY: {"/skypilot/pose": times}}))
    assert replay.pose_latencies_s == pytest.approx([0.007 * (i + 1) for i in range(20)])
    timing = next(f for f in compare_streams(plain, replay).findings if f.figure.startswith("latency p95"))
    assert timing.timing and timing.replayed == pytest.approx(0.1337, abs=1e-3)
    # a list that does not match the poses one for one is not trusted
    odd = load_streams(_outputs(tmp_path / "odd", poses=20, config={OUTPUT_TIMES_KEY: {"/skypilot/pose": times[:5]}}))
    assert odd.pose_latencies_s == pytest.approx([0.003] * 20)


def test_mission_specs_compare_by_spec_not_by_the_words_said_back():
    """A bag recorded before ``said`` existed (or with other wording) still matches the same spec;
    a different directive does not."""
    from skypilot.regress.compare import _canonical

    spec = {"directives": [{"kind": "avoid", "cells": [[6, 1]]}], "version": 1}
    old = json.dumps(spec)
    new = json.dumps({**spec, "said": "avoid cell (6, 1) (1 cell)"})
    other = json.dumps({**spec, "directives": [{"kind": "skip", "cells": [[6, 1]]}]})
    assert _canonical(old) == _canonical(new)
    assert _canonical(old) != _canonical(other)


def test_recorded_poses_whose_scan_the_bag_lacks_are_counted_apart_not_judged():
    """A recorder that matched the localizer before the radar keeps the first fixes without their
    scans: no replay can give those again. They are reported, and the pairing and the pose count
    are judged on the rest; a replayable pose the replay loses still regresses."""
    from skypilot.regress.streams import PoseSample, Streams

    def streams(stamps: list[int], scans: set[int]) -> Streams:
        s = Streams(poses=[PoseSample(t, t, 1.0, 1.0, 1e-4, 0.0, 1e-4) for t in stamps], scan_stamps=scans)
        s.counts[s.names.pose] = len(stamps)
        return s

    recorded = streams(list(range(100)), set(range(20, 100)))  # the first 20 fixes came before the scans
    topics = [recorded.names.pose]
    found = {f.figure: f for f in compare_streams(recorded, streams(list(range(20, 100)), set()), topics=topics).findings}
    assert found["recorded poses whose scan is not in the bag (not replayable)"].replayed == 20
    assert found["paired poses"].replayed == 1.0 and found["paired poses"].ok
    assert found["messages"].ok
    lost = compare_streams(recorded, streams(list(range(30, 100)), set()), topics=topics).findings
    assert not next(f for f in lost if f.figure == "paired poses").ok  # 70 of 80 replayable
