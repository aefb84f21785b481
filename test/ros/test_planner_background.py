"""A slow planner (an LLM generating for seconds) does not freeze the planner node: with
``background_planning`` the replans run on a worker thread, inputs keep being taken, requests
coalesce, and the plan that is finally published answers the latest instruction."""

from __future__ import annotations

import json
import threading
import time

import pytest
from rclpy.parameter import Parameter
from skypilot.grid import load_map
from skypilot_msgs.msg import PathPlan
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String
from geometry_msgs.msg import PoseWithCovarianceStamped
from skypilot_common.qos import LATCHED, RELIABLE

pytestmark = pytest.mark.ros


class SlowPlanner:
    """Delegates to the real planner after a fixed delay; records how many plans overlap."""

    def __init__(self, inner, delay_s: float) -> None:
        self.inner, self.delay_s = inner, delay_s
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
            time.sleep(self.delay_s)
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
        Parameter("replan_on_cell_change", value=False), Parameter("instruction_min_interval_s", value=0.0)]))


def test_inputs_flow_while_a_slow_plan_is_computed_and_the_latest_instruction_wins(graph, sample_map):
    planner = _planner(graph, "on")
    assert planner.worker is not None
    slow = SlowPlanner(planner.session.planner, delay_s=1.5)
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
    assert graph.wait_for(lambda: slow.active == 1, timeout_s=5.0)
    started = time.monotonic()
    # While the first plan is being computed: a second instruction is adopted at once (its spec
    # is published well before the slow plan ends) and the pose keeps being taken.
    instruction.publish(String(data="cover the whole field, never enter the no-fly zone at (3, 4)"))
    assert graph.wait_for(lambda: len(specs) >= 2 and _avoids(specs[-1], (3, 4)), timeout_s=1.0), specs
    assert graph.wait_for(lambda: planner.session.pose == (1, 0), timeout_s=1.0,
                          step=lambda: pose.publish(cell_pose_msg(grid, (1, 0))))
    assert time.monotonic() - started < 1.2, "inputs waited for the slow plan"
    assert slow.active == 1  # still computing the first plan

    # The first plan answers a replaced instruction: dropped; the pending replan answers the latest.
    assert graph.wait_for(lambda: planner.worker is not None and not planner.worker.busy and plans, timeout_s=10.0)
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
    with pytest.raises(ValueError, match="background_planning must be auto, on or off"):
        _planner(graph, "sometimes")
