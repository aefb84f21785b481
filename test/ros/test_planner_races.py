"""The planner node's plan path under concurrency: a PathPlan is of the snapshot it was
planned on, a replaced planner's plan is not adopted, the plan service as a query, a slow
plan abandoned, the PlanPath error codes, and the CLI's plan equal to the node's.

The slow plans are held by ``SlowPlanner`` until the test releases them, so every
interleaving below happens at any machine load (no timing assumptions)."""

from __future__ import annotations

import json
import threading

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_msgs.msg import PathPlan
from skypilot_msgs.srv import PlanPath
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.planner_node import PlannerNode

from skypilot import cli
from skypilot.grid import load_map
from skypilot.session import PlanCode

pytestmark = pytest.mark.ros


class SlowPlanner:
    """Delegates to the real planner once ``release`` is set; counts the plans in progress."""

    def __init__(self, inner, max_wait_s: float = 30.0) -> None:
        self.inner, self.max_wait_s = inner, max_wait_s
        self.name = getattr(inner, "name", "slow")
        self.release = threading.Event()
        self.active = 0

    def plan(self, *args, **kwargs):
        self.active += 1
        try:
            self.release.wait(self.max_wait_s)  # bounded: a plan made in a callback fails, not hangs
            return self.inner.plan(*args, **kwargs)
        finally:
            self.active -= 1


def _node(graph, background: str = "on") -> PlannerNode:
    return graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("planner", value="mission"), Parameter("background_planning", value=background),
        Parameter("replan_on_cell_change", value=False)]))


def _held(graph, sample_map, background: str = "on"):
    """A planner node on the sample map at (0, 0) whose plans wait for ``slow.release``."""
    node = _node(graph, background)
    slow = SlowPlanner(node.session.planner)
    node.session.planner = slow
    grid = load_map(sample_map)
    node.session.set_map(grid)
    node.session.set_pose((0, 0))
    probe = graph.node("race_probe")
    plans: list[PathPlan] = []
    probe.create_subscription(PathPlan, "/skypilot/path_plan", plans.append, LATCHED)
    return node, slow, grid, probe, plans


def test_a_worker_plan_starts_where_it_was_planned_from_while_the_pose_moves(graph, sample_map):
    # Fails on the old node: PathPlan.start and the first waypoint came from the live pose.
    node, slow, grid, probe, plans = _held(graph, sample_map)
    pose = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    node.replan("test")
    assert graph.wait_for(lambda: slow.active == 1)
    # The vehicle moves on while the plan from (0, 0) is computed.
    assert graph.wait_for(lambda: node.session.pose == (1, 0), step=lambda: pose.publish(cell_pose_msg(grid, (1, 0))))
    slow.release.set()
    assert graph.wait_for(lambda: bool(plans), timeout_s=20.0)
    msg = plans[-1]
    assert (msg.start.x, msg.start.y) == (0, 0)
    assert (msg.waypoints[0].x, msg.waypoints[0].y) == pytest.approx(grid.cell_center((0, 0)))
    first = (msg.cells[0].x, msg.cells[0].y)
    assert abs(first[0]) + abs(first[1]) == 1  # the plan's first move is from (0, 0)


def test_a_plan_of_a_planner_replaced_mid_compute_is_not_adopted(graph, sample_map):
    # Fails on the old node: the set swapped in a new session, which adopted and published the
    # old planner's plan as plan 1 (then the new planner's as plan 2).
    node, slow, grid, probe, plans = _held(graph, sample_map)
    node.replan("test")
    assert graph.wait_for(lambda: slow.active == 1)
    assert node.set_parameters([Parameter("planner", value="lawnmower")])[0].successful
    slow.release.set()
    assert graph.wait_for(lambda: bool(plans) and not node.worker.busy, timeout_s=20.0)
    assert graph.wait_for(lambda: bool(plans) and plans[-1].backend == "lawnmower", timeout_s=10.0)
    assert [p.backend for p in plans] == ["lawnmower"] and plans[-1].plan_id == 1
    assert node.session.plans_made == 1


def test_a_dry_run_plan_request_is_a_query(graph, sample_map):
    node, slow, grid, probe, plans = _held(graph, sample_map)
    slow.release.set()
    client = probe.create_client(PlanPath, "/skypilot/plan")
    response = graph.call(client, PlanPath.Request(instruction="avoid quadrant I", dry_run=True), timeout_s=20.0)
    assert response.success and response.error_code == PlanPath.Response.NONE, response.message
    cells = [(c.x, c.y) for c in response.plan.cells]
    assert cells and not any(x >= 5 and y >= 5 for x, y in cells)
    assert "avoid" in response.plan.mission_spec_json
    # Nothing adopted or published: the instruction, the plan in force and the topic are as before.
    assert node.session.spec is None and node.session.plans_made == 0 and node.session.active == []
    assert node.last_plan_msg is None and plans == []


def test_a_slow_plan_request_is_abandoned_at_its_timeout(graph, sample_map):
    node, slow, grid, probe, plans = _held(graph, sample_map)
    client = probe.create_client(PlanPath, "/skypilot/plan")
    response = graph.call(client, PlanPath.Request(timeout_s=0.3), timeout_s=20.0)
    assert not response.success and response.error_code == PlanPath.Response.TIMEOUT
    assert "abandoned" in response.message
    slow.release.set()
    assert graph.wait_for(lambda: not node.worker.busy, timeout_s=20.0)
    assert node.session.plans_made == 0 and node.last_plan_msg is None  # the late plan was dropped


def test_plan_requests_name_why_there_is_no_plan(graph, sample_map):
    node = _node(graph, "off")
    probe = graph.node("codes_probe")
    client = probe.create_client(PlanPath, "/skypilot/plan")
    assert graph.call(client, PlanPath.Request()).error_code == PlanPath.Response.NO_MAP
    node.session.set_map(load_map(sample_map))
    assert graph.call(client, PlanPath.Request()).error_code == PlanPath.Response.NO_POSE
    node.session.set_pose((0, 0))
    refused = graph.call(client, PlanPath.Request(instruction="fly to the moon and back"))
    assert not refused.success and refused.error_code == PlanPath.Response.INVALID_REQUEST
    ok = graph.call(client, PlanPath.Request())
    assert ok.success and ok.error_code == PlanPath.Response.NONE and ok.plan.plan_id == 1


def test_a_planner_fault_is_logged_and_counted_not_reported_as_a_refusal(graph, sample_map):
    node = _node(graph, "off")
    node.session.set_map(load_map(sample_map))
    node.session.set_pose((0, 0))

    class Broken:
        name = "broken"

        def plan(self, *args, **kwargs):
            raise KeyError("a bug in a planner")

    node.session.planner = Broken()
    probe = graph.node("fault_probe")
    response = graph.call(probe.create_client(PlanPath, "/skypilot/plan"), PlanPath.Request())
    assert not response.success and response.error_code == PlanPath.Response.UNKNOWN
    assert "refused" not in response.message and "KeyError" in response.message
    assert node.faults.total == 1 and not node.rejected.counts.get("plan_requests")


def test_planpath_error_codes_are_the_sessions():
    for code in PlanCode:
        assert getattr(PlanPath.Response, code.name) == code.value, code


def test_skypilot_plan_makes_the_nodes_plan_for_the_readme_example(graph, sample_map, capsys):
    # README: `skypilot plan --map config/maps/sample_field.yaml --start 0,0 --instruction
    # "search quadrant II carefully" --json` is the plan the node makes for the same request.
    text = "search quadrant II carefully"
    assert cli.main(["plan", "--map", str(sample_map), "--start", "0,0", "--instruction", text, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    node = _node(graph, "off")
    node.session.set_map(load_map(sample_map))
    node.session.set_pose((0, 0))
    probe = graph.node("parity_probe")
    response = graph.call(probe.create_client(PlanPath, "/skypilot/plan"), PlanPath.Request(instruction=text))
    assert response.success, response.message
    assert [[c.x, c.y] for c in response.plan.cells] == doc["cells"]
    assert response.plan.compliance == pytest.approx(doc["compliance"]) and doc["compliance"] == pytest.approx(1.0)
    assert response.plan.backend == doc["planner"] == "mission"
    assert json.loads(response.plan.mission_spec_json) == doc["mission_spec"]  # read and said back alike
    assert [v for p in response.plan.waypoints for v in (p.x, p.y)] == pytest.approx(
        [v for p in doc["waypoints"] for v in p], abs=1e-9)
