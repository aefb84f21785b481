"""Bags over DDS: real rosbag2 bags replayed to a subscriber, a golden flight bag replayed
through radar_localizer and coverage_mapper, and the planner's output recorded to a bag."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot.bags import BagWriter, read_bag
from skypilot.errors import RefusedInputError
from skypilot.grid import load_map
from skypilot.planners import make_planner
from skypilot.sim.flight_log import write_flight_bag
from skypilot_bringup.bag_tools import BagPlayer, BagRecorder
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from skypilot_msgs.msg import CoverageMap
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String

pytestmark = pytest.mark.ros

START_NS = 1_700_000_000_000_000_000


def spin_for(graph, seconds: float) -> None:
    graph.wait_for(lambda: False, timeout_s=seconds)


@pytest.mark.parametrize("bag", ["sqlite3_talker", "mcap_talker"])
def test_real_bag_replays_to_a_subscriber(graph, bag, real_data):
    bags = real_data / "rosbag2"
    if not (bags / bag).is_dir():
        pytest.skip(f"{bags / bag} not present")
    node = graph.node("bag_play_test")
    got: list[String] = []
    graph.node("listener").create_subscription(String, "/topic", got.append, RELIABLE)
    player = BagPlayer(node, list(read_bag(bags / bag, ["/topic"])), rate=20.0)
    assert graph.wait_for(lambda: node.count_subscribers("/topic") > 0)
    spin_for(graph, 0.3)  # let the reliable match settle before the first message
    assert player.play(lambda s: graph.executor.spin_once(timeout_sec=s)) == 10
    assert graph.wait_for(lambda: len(got) == 10)
    assert [m.data for m in got] == [f"Hello, world! {i}" for i in range(10)]


def test_golden_flight_bag_drives_localizer_and_mapper(graph, sample_map, tmp_path):
    grid = load_map(sample_map)
    plan = make_planner("grounded", search_nodes=20_000).plan(grid, None, (0, 0))  # fixed effort: the same flight at any load
    cells = [(0, 0), *plan.cells[:8]]
    samples = write_flight_bag(tmp_path / "flight", grid, cells, speed_m_s=2.0, rate_hz=10.0, start_ns=START_NS)
    localizer = graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[
        Parameter("initial_x", value=samples[0].x), Parameter("initial_y", value=samples[0].y)]))
    mapper = graph.add(CoverageMapperNode(context=graph.context,
                                          parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    probe = graph.node("replay_probe")
    poses: list[PoseWithCovarianceStamped] = []
    maps: list[CoverageMap] = []
    probe.create_subscription(PoseWithCovarianceStamped, "/skypilot/pose", poses.append, RELIABLE)
    probe.create_subscription(CoverageMap, "/skypilot/coverage_map", maps.append, LATCHED)
    player = BagPlayer(probe, list(read_bag(tmp_path / "flight", ["/skypilot/scan", "/skypilot/attitude"])), rate=1.5)
    assert graph.wait_for(lambda: probe.count_subscribers("/skypilot/scan") > 0 and localizer.sdf is not None)
    spin_for(graph, 0.5)
    # In lockstep, not at the bag's pace: each scan once the localizer has answered the last one
    # (a fix or a rejection). At the bag's pace this one thread, on a loaded machine, fell
    # behind, the subscription queue overflowed and 18 of 81 scans were never seen (load 15).
    scans = 0
    for m in player.messages:
        player.publishers[m.topic].publish(m.raw)
        if m.topic == "/skypilot/scan":
            scans += 1
            graph.wait_for(lambda n=scans: localizer.fixes + localizer.rejections >= n, timeout_s=2.0)
    graph.wait_for(lambda: maps and maps[-1].trajectory_length >= len(cells), timeout_s=15.0)
    # The mapper saw exactly the cells flown, in order, from radar fixes alone.
    assert mapper.tracker.trajectory == cells, (mapper.tracker.trajectory, len(poses), len(samples))
    # Each pose carries its scan's stamp: pair it with the truth of that instant.
    truth = {int(round(s.t_s * 1e9)) + START_NS: s for s in samples}
    errors = []
    for p in poses:
        s = truth[p.header.stamp.sec * 1_000_000_000 + p.header.stamp.nanosec]
        errors.append(math.hypot(p.pose.pose.position.x - s.x, p.pose.pose.position.y - s.y))
    assert len(poses) >= 0.8 * len(samples)  # best-effort sensor QoS may drop a few
    assert sorted(errors)[len(errors) // 2] < 0.03 and max(errors) < 0.3


def test_planner_output_records_to_a_bag(graph, sample_map, tmp_path):
    graph.add(CoverageMapperNode(context=graph.context,
                                 parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    planner = graph.add(PlannerNode(context=graph.context))
    probe = graph.node("record_probe")
    grid = load_map(sample_map)
    pose = PoseWithCovarianceStamped()
    pose.pose.pose.position.x, pose.pose.pose.position.y = grid.cell_center((0, 0))
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    with BagWriter(tmp_path / "recorded", "mcap") as writer:
        recorder = BagRecorder(graph.node("bag_record_test"), writer, {
            "/skypilot/path_plan": "skypilot_msgs/msg/PathPlan",
            "/skypilot/mission_spec": "std_msgs/msg/String"})
        graph.wait_for(lambda: planner.session.grid is not None)
        probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
        assert graph.wait_for(lambda: recorder.count >= 1, timeout_s=15.0,
                              step=lambda: pose_pub.publish(pose))
    plans = [m.decode() for m in read_bag(tmp_path / "recorded", ["/skypilot/path_plan"])]
    assert plans and plans[-1].backend == "mission"
    assert (plans[-1].start.x, plans[-1].start.y) == (0, 0)
    assert len(plans[-1].cells) >= grid.free_count - 1


def test_record_all_discovers_topics_and_stores_the_configuration(graph, sample_map, tmp_path, repo):
    from rclpy.qos import qos_profile_sensor_data
    from skypilot.bags import read_bag_config
    from skypilot_bringup.bag_tools import _recorded_config

    talker = graph.node("talker")
    best_effort = talker.create_publisher(String, "/new_sensor", qos_profile_sensor_data)
    reliable = talker.create_publisher(String, "/skypilot/instruction", RELIABLE)
    config = _recorded_config(str(sample_map), [str(repo / "skypilot_planner" / "config" / "planner.yaml")])
    with BagWriter(tmp_path / "all", "mcap", config=config) as writer:
        recorder = BagRecorder(graph.node("bag_record_all"), writer, {})
        assert graph.wait_for(lambda: (recorder.discover(), {"/new_sensor", "/skypilot/instruction"} <= set(recorder.topics))[1])
        spin_for(graph, 0.5)  # let both subscriptions match (the sensor one best effort, as offered)
        assert graph.wait_for(lambda: recorder.count >= 2, timeout_s=5.0,
                              step=lambda: (best_effort.publish(String(data="b")), reliable.publish(String(data="r"))))
    got = {m.topic for m in read_bag(tmp_path / "all")}
    assert {"/new_sensor", "/skypilot/instruction"} <= got and "/rosout" not in got
    stored = read_bag_config(tmp_path / "all")
    assert stored["nodes"]["planner"]["planner"] == "mission" and stored["map"]["width"] == 10
    assert stored["map"]["rows"][-1] == ".........."  # the south row, as the map file has it


def test_mission_recorder_records_the_nodes_topics_and_their_configuration(graph, sample_map, tmp_path):
    from concurrent.futures import ThreadPoolExecutor

    from skypilot.bags import bag_topics, read_bag_config
    from skypilot_bringup.mission_recorder import MissionRecorder

    mapper = graph.add(CoverageMapperNode(context=graph.context,
                                          parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[Parameter("c2", value=0.5)]))
    path = tmp_path / "bag"
    for attempt in range(2):  # the second mission replaces the first one's bag
        # opened in another thread than the one that spins it, as in mission_demo's executor
        # (a sqlite3 connection used from a second thread raised in every callback)
        with ThreadPoolExecutor(1) as pool:
            recorder = pool.submit(MissionRecorder, path, [mapper, planner], "sqlite3", context=graph.context).result()
        graph.add(recorder.node)
        # what the nodes publish and take, read from them: the mapper's outputs, the planner's inputs
        assert {"/skypilot/coverage_map", "/skypilot/pose", "/skypilot/instruction", "/skypilot/path_plan"} <= set(recorder.topics)
        assert graph.wait_for(lambda: recorder.recorder.counts.get("/skypilot/coverage_map", 0) >= 1,
                              step=mapper.publish_coverage)
        recorder.close(load_map(sample_map), str(sample_map), {"attempt": attempt})
    config = read_bag_config(path)
    assert config["mission"] == {"attempt": 1} and config["nodes"]["planner"]["c2"] == 0.5
    assert config["nodes"]["coverage_mapper"]["map_yaml"] == str(sample_map)
    assert config["map"]["rows"][0] == ".........."  # the north row first
    assert bag_topics(path)["/skypilot/coverage_map"][1] >= 1 and list(path.glob("*.db3"))
    foreign = tmp_path / "someone_elses"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep me")
    with pytest.raises(RefusedInputError, match="not a mission recording; not overwritten"):
        MissionRecorder(foreign, [mapper], context=graph.context)
    assert (foreign / "notes.txt").read_text() == "keep me"
