"""The installed node executables as separate OS processes, talking over Fast DDS."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from skypilot.coverage import validate_plan
from skypilot.grid import load_map
from skypilot_msgs.msg import PathPlan
from skypilot_msgs.srv import PlanPath
from skypilot_common.qos import LATCHED, RELIABLE

pytestmark = pytest.mark.ros

REPO = Path(__file__).resolve().parents[2]
LIB = REPO / "install" / "skypilot_planner" / "lib" / "skypilot_planner"


def start(executable: str, *ros_args: str) -> subprocess.Popen:
    path = LIB / executable
    assert path.is_file(), f"{path} missing: is the workspace built (make setup)?"
    return subprocess.Popen([sys.executable, str(path), "--ros-args", *ros_args],
                            env=dict(os.environ), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


@pytest.fixture
def processes(sample_map):
    procs = [
        start("coverage_mapper", "-p", f"map_yaml:={sample_map}"),
        start("planner", "-p", "replan_on_cell_change:=true"),
    ]
    yield procs
    for proc in procs:
        proc.terminate()
    for proc in procs:
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        proc.stdout.close()  # read only to explain a death; left open it was a ResourceWarning


def test_plan_service_and_path_plan_across_processes(graph, processes, sample_map):
    grid = load_map(sample_map)
    probe = graph.node("cross_process_probe")
    plans: list[PathPlan] = []
    probe.create_subscription(PathPlan, "/skypilot/path_plan", plans.append, LATCHED)
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    start_cell = grid.free_cells()[0]
    pose = PoseWithCovarianceStamped()
    pose.header.frame_id = "map"
    pose.pose.pose.position.x, pose.pose.pose.position.y = grid.cell_center(start_cell)

    # replan_on_cell_change: the planner process publishes a plan as soon as it knows the cell,
    # latched, so this late subscriber gets it too.
    # 60 s: two fresh processes import rclpy, start and discover this one (stress run 3 at a load
    # of 33: not within 30 s)
    got_plan = graph.wait_for(lambda: bool(plans), timeout_s=60.0, step=lambda: pose_pub.publish(pose))
    if not got_plan:
        outputs = [p.stdout.read() if p.poll() is not None else "(running)" for p in processes]
        pytest.fail(f"no PathPlan from the planner process; outputs: {outputs}")
    plan = plans[-1]
    assert (plan.start.x, plan.start.y) == start_cell
    assert validate_plan(grid, start_cell, [(c.x, c.y) for c in plan.cells]) == []

    response = graph.call(probe.create_client(PlanPath, "/skypilot/plan"), PlanPath.Request(horizon=5), 20.0)
    assert response.success, response.message
    assert len(response.plan.cells) == 5
    assert all(p.poll() is None for p in processes), "a node process died"
