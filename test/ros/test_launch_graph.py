"""The project's launch file, run as ``ros2 launch`` runs it (one launch.LaunchService, through
skypilot_launch): sim:=true with the packages' YAML brings up the whole graph, a CoverageSearch
goal sent to it succeeds, and a refused parameter in a YAML stops the launch with the node's own
error. The launched processes are on this pytest process's DDS domain (test/conftest.py)."""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from skypilot.grid import GridMap, save_map

pytest.importorskip("launch_ros", reason="launch_ros is installed by make setup (scripts/setup_launch.sh)")
pytest.importorskip("composition_interfaces", reason="composition_interfaces is built by make setup")
from action_msgs.msg import GoalStatus
from rclpy.action import ActionClient
from skypilot_msgs.action import CoverageSearch

pytestmark = pytest.mark.ros
REPO = Path(__file__).resolve().parents[2]
PLANNER_YAML = REPO / "skypilot_planner" / "config" / "planner.yaml"
STARTED = re.compile(r"\[INFO\] \[(\w+)-\d+\]: process started with pid \[(\d+)\]")


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def small_field(path: Path) -> None:
    """6 x 5 cells of 2 m, 25 free: a bar and two corners for the radar to fix on."""
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True
    obstacles[0, 4] = obstacles[4, 0] = True
    save_map(GridMap(obstacles=obstacles, resolution=2.0), path)


@dataclass
class Launch:
    process: subprocess.Popen
    log: Path

    def text(self) -> str:
        return self.log.read_text(errors="replace")

    def pids(self) -> dict[str, int]:
        return {m.group(1): int(m.group(2)) for m in STARTED.finditer(self.text())}

    def stop(self) -> int:
        if self.process.poll() is None:
            # Ctrl-C in a terminal signals the whole process group, and launch, stopped by a
            # SIGINT, leaves the SIGINT of its processes to that (else SIGTERM after 5 s)
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        return self.process.returncode


def start_launch(tmp_path: Path, *args: str) -> Launch:
    map_yaml = tmp_path / "field.yaml"
    small_field(map_yaml)
    port = free_udp_port()
    log = tmp_path / "launch.log"
    cmd = [sys.executable, "-m", "skypilot_bringup.launch_runner", "sim:=true", f"map_yaml:={map_yaml}",
           f"sim_port:={port}", f"url:=udpin:127.0.0.1:{port}", "sim_startup:=0", *args]
    with open(log, "w") as out:
        process = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    return Launch(process, log)


@pytest.fixture(params=["offboard", "mission"])
def launched(tmp_path, request) -> Iterator[Launch]:
    # offboard, as mission_demo and test_coverage_action fly the simulated mission, and the YAML's
    # mission mode, where the bridge uploads each plan to PX4 before it holds it as accepted (its
    # first goal was refused START_FAILED: no accepted plan when the start came during the upload)
    run = start_launch(tmp_path, f"link_mode:={request.param}")
    try:
        yield run
    finally:
        run.stop()


def environ_of(pid: int) -> dict[str, str]:
    raw = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    return dict(item.decode(errors="replace").partition("=")[::2] for item in raw if b"=" in item)


@pytest.mark.slow  # a real-time flight of 24 cells: about 65 s on this 2-core machine under load
def test_the_launched_graph_flies_a_coverage_goal(launched, graph):
    node = graph.node("launch_operator")
    action = ActionClient(node, CoverageSearch, "/skypilot/coverage_search")
    try:
        assert graph.wait_for(action.server_is_ready, 60.0), f"no action server:\n{launched.text()[-3000:]}"
        # every node of the graph and the sim vehicle run, on this test process's own domain
        pids = launched.pids()
        assert set(pids) >= {"coverage_mapper", "planner", "radar_localizer", "mavlink_bridge",
                             "coverage_executive", "radar_sim", "sim_vehicle"}, pids
        assert {environ_of(pid).get("ROS_DOMAIN_ID") for pid in pids.values()} == {os.environ["ROS_DOMAIN_ID"]}
        time.sleep(1.0)  # a goal sent the moment the server is discovered can go unanswered
        sent = action.send_goal_async(CoverageSearch.Goal(instruction="cover everything, never enter (5, 4)",
                                                          timeout_s=240.0))
        assert graph.wait_for(sent.done, 20.0), "the goal was neither accepted nor rejected"
        handle = sent.result()
        assert handle.accepted
        answer = handle.get_result_async()
        assert graph.wait_for(answer.done, 300.0), f"no result:\n{launched.text()[-3000:]}"
        r = answer.result().result
        assert answer.result().status == GoalStatus.STATUS_SUCCEEDED, (r.error_code, r.error_msg)
        assert r.coverage_rate == pytest.approx(1.0) and r.cells_required == r.cells_covered == 24
        path = [(c.x, c.y) for c in r.flown_path]
        assert path[0] == (0, 0) and (5, 4) not in path and len(set(path)) == 24
    finally:
        action.destroy()
    assert launched.process.poll() is None, "the launch ended before it was stopped"
    assert launched.stop() == 0
    assert "process has died" not in launched.text()


def test_a_refused_parameter_in_the_yaml_stops_the_launch_with_the_nodes_error(tmp_path):
    params = tmp_path / "planner.yaml"
    text = PLANNER_YAML.read_text()
    mapper = text.index("coverage_mapper:")
    bad = text[:mapper] + text[mapper:].replace("hysteresis_m: 0.2 ", "hysteresis_m: -0.5", 1)
    assert bad != text
    params.write_text(bad)
    run = start_launch(tmp_path, f"planner_params:={params}")
    try:
        run.process.wait(timeout=90)
    except subprocess.TimeoutExpired:
        run.stop()
        pytest.fail(f"the launch went on with a refused parameter:\n{run.text()[-3000:]}")
    out = run.text()
    assert "CoverageMapperNode: error: hysteresis_m must be a finite number in [0, 100], got -0.5" in out, out[-3000:]
    assert re.search(r"skypilot_launch: error: coverage_mapper-\d+ exited with an error", out)
    assert run.process.returncode == 1
    for name, pid in run.pids().items():  # the launch stopped the rest of the graph
        assert not Path(f"/proc/{pid}").exists() or "zombie" in Path(f"/proc/{pid}/status").read_text(), name
