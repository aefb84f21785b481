"""A slow planner (an LLM generating for seconds) does not freeze the planner node: with
``background_planning`` the replans run on a worker thread, inputs keep being taken, requests
coalesce, and the plan that is finally published answers the latest instruction."""

from __future__ import annotations

import json
import threading

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_msgs.msg import PathPlan
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String

from skypilot.errors import SkypilotError
from skypilot.grid import load_map

pytestmark = pytest.mark.ros


class SlowPlanner:
    """Delegates to the real planner once ``release`` is set (a plan that is provably still
    running until the test lets it end, at any machine load); records how many plans overlap."""

    def __init__(self, inner, max_wait_s: float = 30.0) -> None:
        self.inner, self.max_wait_s = inner, max_wait_s
        self.release = threading.Event()
        self.active = 0
        self.max_active = 0
        self.calls = 0
        self._lock = threading.Lock()

    def plan(self, *args, **kwargs):
        with self._lock:
            self.active += 1
            self.calls += 1
            self.max_active = max(self.max_active, self.active)
        try:
            self.release.wait(self.max_wait_s)  # bounded: a node that plans in its callback fails, not hangs
            return self.inner.plan(*args, **kwargs)
        finally:
            with self._lock:
                self.active -= 1


def _avoids(spec_json: str, cell: tuple[int, int]) -> bool:
    directives = json.loads(spec_json)["directives"]
    return any(d["kind"] == "avoid" and list(cell) in d["cells"] for d in directives)


def _planner(graph, mode: str) -> PlannerNode:
    return graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("planner", value="mission"), Parameter("background_planning", value=mode),
        Parameter("replan_on_cell_change", value=False), Parameter("instruction_min_interval_s", value=0.0),
        Parameter("operator_nodes", value=["/background_probe"])]))  # the probe plays the operator


def test_inputs_flow_while_a_slow_plan_is_computed_and_the_latest_instruction_wins(graph, sample_map):
    planner = _planner(graph, "on")
    assert planner.worker is not None
    slow = SlowPlanner(planner.session.planner)
    planner.session.planner = slow
    grid = load_map(sample_map)
    planner.session.set_map(grid)
    probe = graph.node("background_probe")
    plans: list[PathPlan] = []
    specs: list[str] = []
    probe.create_subscription(PathPlan, "/skypilot/path_plan", plans.append, LATCHED)
    probe.create_subscription(String, "/skypilot/mission_spec", lambda m: specs.append(m.data), LATCHED)
    instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    pose = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    assert graph.wait_for(lambda: planner.session.pose == (0, 0), step=lambda: pose.publish(cell_pose_msg(grid, (0, 0))))

    instruction.publish(String(data="cover the whole field"))
    assert graph.wait_for(lambda: slow.active == 1, timeout_s=10.0)
    # While the first plan is being computed (it cannot end before ``release`` is set below): a
    # second instruction is adopted and its spec published, and the pose keeps being taken. A
    # node whose inputs waited for the plan would time out here. No wall-clock bound: the held
    # plan proves the inputs did not wait for it, whatever the machine's load.
    instruction.publish(String(data="cover the whole field, never enter the no-fly zone at (3, 4)"))
    assert graph.wait_for(lambda: len(specs) >= 2 and _avoids(specs[-1], (3, 4)), timeout_s=10.0), specs
    assert graph.wait_for(lambda: planner.session.pose == (1, 0), timeout_s=10.0,
                          step=lambda: pose.publish(cell_pose_msg(grid, (1, 0))))
    assert slow.active == 1 and slow.calls == 1  # still computing the first plan
    slow.release.set()

    # The first plan answers a replaced instruction: dropped; the pending replan answers the latest.
    assert graph.wait_for(lambda: planner.worker is not None and not planner.worker.busy and plans, timeout_s=20.0)
    assert slow.max_active == 1  # never two computations at once
    assert slow.calls == 2
    final = plans[-1]
    assert (3, 4) not in [(c.x, c.y) for c in final.cells]
    assert "no-fly zone at (3, 4)" in final.instruction
    assert final.plan_id == 1  # the dropped plan was never adopted nor published
    assert len(plans) == 1


def test_plan_requests_still_answer_with_the_worker_running(graph, sample_map):
    from skypilot_msgs.srv import PlanPath

    planner = _planner(graph, "on")
    planner.session.set_map(load_map(sample_map))
    planner.session.set_pose((0, 0))
    probe = graph.node("background_client")
    client = probe.create_client(PlanPath, "/skypilot/plan")
    response = graph.call(client, PlanPath.Request(horizon=0), timeout_s=20.0)
    assert response.success, response.message
    assert response.plan.plan_id == 1 and len(response.plan.cells) > 0


def test_background_planning_auto_is_on_for_slow_planners_only(graph):
    assert _planner(graph, "auto").worker is None  # mission: 8 ms plans, planned in the callback
    assert _planner(graph, "off").worker is None
    with pytest.raises(SkypilotError, match="background_planning must be auto, on or off"):
        _planner(graph, "sometimes")
