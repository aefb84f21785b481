"""Parameters the ROS 2 way, over real Fast DDS: the planner's in-flight parameters change the
next plan through the parameter services (what `ros2 param set` calls), bad values are refused
with the reason, read-only ones are refused by rclpy, and `ros2 param describe` shows the
descriptor (description, range, read-only)."""

from __future__ import annotations

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rcl_interfaces.msg import ParameterType
from rcl_interfaces.srv import DescribeParameters, GetParameters, SetParameters
from rclpy.parameter import Parameter, parameter_value_to_python
from skypilot.coverage import validate_plan
from skypilot.grid import load_map
from skypilot_msgs.msg import PathPlan
from skypilot_msgs.srv import PlanPath
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_common.qos import LATCHED, RELIABLE

pytestmark = pytest.mark.ros


class LivePlanner:
    """A mapper (sample field) and a planner with a pose, a probe that records the plans and
    calls the planner's parameter services."""

    def __init__(self, graph, sample_map, overrides=()) -> None:
        self.graph = graph
        self.grid = load_map(sample_map)
        graph.add(CoverageMapperNode(context=graph.context,
                                     parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
        # search_nodes: a fixed search effort, so each plan here is the same on a loaded machine
        self.planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
            Parameter("replan_on_cell_change", value=False), Parameter("search_nodes", value=1000), *overrides]))
        self.probe = graph.node("param_probe")
        self.plans: list[PathPlan] = []
        self.probe.create_subscription(PathPlan, "/skypilot/path_plan", self.plans.append, LATCHED)
        self.start = self.grid.free_cells()[0]
        pose_pub = self.probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
        assert graph.wait_for(lambda: self.planner.session.grid is not None and self.planner.session.pose == self.start,
                              step=lambda: pose_pub.publish(cell_pose_msg(self.grid, self.start)))
        self.set_client = self.probe.create_client(SetParameters, "/skypilot/planner/set_parameters")
        self.get_client = self.probe.create_client(GetParameters, "/skypilot/planner/get_parameters")
        self.plan_client = self.probe.create_client(PlanPath, "/skypilot/plan")

    def set(self, name: str, value):
        """One parameter through the node's set_parameters service; the SetParametersResult."""
        request = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
        return self.graph.call(self.set_client, request).results[0]

    def get(self, name: str):
        response = self.graph.call(self.get_client, GetParameters.Request(names=[name]))
        return parameter_value_to_python(response.values[0])

    def plan(self) -> PathPlan:
        response = self.graph.call(self.plan_client, PlanPath.Request())
        assert response.success, response.message
        return response.plan

    def next_published(self, after_id: int) -> PathPlan:
        assert self.graph.wait_for(lambda: self.plans and self.plans[-1].plan_id > after_id), "no new plan published"
        return self.plans[-1]


@pytest.fixture
def live(graph, sample_map) -> LivePlanner:
    return LivePlanner(graph, sample_map)


def test_a_weight_set_in_flight_is_used_by_the_next_plan(live):
    before = live.plan()
    assert before.predicted_coverage_rate == pytest.approx(1.0) and before.predicted_duplicate_rate > 0
    result = live.set("c2", 2.0)
    assert result.successful, result.reason
    # the set replans at once (the vehicle flies the new trade-off), and the service agrees
    published = live.next_published(before.plan_id)
    # c2 = 2 on the sample field: the walk stops before back-tracking (82 moves, CR 96.5 %, DR 0)
    assert published.predicted_duplicate_rate == 0.0 and published.predicted_coverage_rate < 0.99
    after = live.plan()
    assert after.predicted_duplicate_rate == 0.0 and len(after.cells) < len(before.cells)
    assert live.get("c2") == 2.0 and live.planner.session.planner.c2 == 2.0
    assert validate_plan(live.grid, live.start, [(c.x, c.y) for c in after.cells]) == []


def test_horizon_and_backend_set_in_flight_shape_the_next_plan(live):
    before = live.plan()
    assert len(before.cells) > 10 and before.backend == "mission"
    assert live.set("horizon", 4).successful
    assert len(live.next_published(before.plan_id).cells) == 4
    assert live.set("planner", "lawnmower").successful
    plan = live.plan()
    assert plan.backend == "lawnmower" and len(plan.cells) == 4
    assert live.planner.health.values["planner"] == "lawnmower"


@pytest.mark.parametrize("name,value,reason", [
    ("horizon", -1, "Parameter horizon out of range"),  # rclpy, from the IntegerRange
    ("c1", 0.0, "c1 must be a finite number in (0, 1e+06], got 0"),  # the open end: the spec
    ("c2", float("nan"), "Parameter c2 out of range"),
    ("dr_budget", 1.5, "Parameter dr_budget out of range"),
    ("planner", "warp", "planner must be grounded, lawnmower, greedy, reference, mission, mcts or llm, not 'warp'"),
    ("planner", "llm", "planner llm needs model_dir, which is read-only"),  # the node: no model loaded
    ("c2", "lots", "Wrong parameter type"),
    ("altitude_m", 2.0, "Trying to set a read-only parameter: altitude_m."),
    ("no_fly_cells", [1, 1], "Trying to set a read-only parameter: no_fly_cells."),
    ("search_threads", 1, "Trying to set a read-only parameter: search_threads."),
])
def test_bad_and_read_only_sets_are_refused_with_the_reason_and_change_nothing(live, name, value, reason):
    before = live.get(name)
    plans = len(live.plans)
    result = live.set(name, value)
    assert not result.successful and reason in result.reason
    assert live.get(name) == before
    assert live.planner.session.planner_name == "mission" and live.planner.horizon is None
    assert len(live.plans) == plans  # nothing replanned for a refused set
    assert live.plan().backend == "mission"  # the node keeps planning as before


def test_describe_shows_description_range_and_read_only(live):
    client = live.probe.create_client(DescribeParameters, "/skypilot/planner/describe_parameters")
    response = live.graph.call(client, DescribeParameters.Request(names=["c1", "horizon", "altitude_m", "planner"]))
    c1, horizon, altitude, planner = response.descriptors
    assert c1.type == ParameterType.PARAMETER_DOUBLE and not c1.read_only
    assert "weight of CR" in c1.description and c1.additional_constraints == "greater than 0"
    assert (c1.floating_point_range[0].from_value, c1.floating_point_range[0].to_value) == (0.0, 1e6)
    assert (horizon.integer_range[0].from_value, horizon.integer_range[0].to_value) == (0, 1_000_000)
    assert altitude.read_only and altitude.description.startswith("z of path")
    assert planner.additional_constraints.startswith("one of: grounded, lawnmower")


def test_a_set_reaches_plans_made_on_the_worker_thread(graph, sample_map):
    """background_planning on: plans are computed on the worker; a weight set in flight is
    taken by the worker's next plan too (the set queues a replan, it does not plan itself)."""
    live = LivePlanner(graph, sample_map, overrides=[Parameter("background_planning", value="on")])
    assert live.planner.worker is not None
    before = live.plan()
    assert before.predicted_duplicate_rate > 0
    assert live.set("c2", 2.0).successful
    published = live.next_published(before.plan_id)
    assert published.predicted_duplicate_rate == 0.0 and published.predicted_coverage_rate < 0.99
    assert live.planner.worker.wait_idle(10.0) and live.planner.worker.runs >= 1


def test_other_nodes_parameters_are_read_only(graph, sample_map):
    mapper = graph.add(CoverageMapperNode(context=graph.context,
                                          parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    result = mapper.set_parameters([Parameter("hysteresis_m", value=0.5)])[0]
    assert not result.successful and "read-only" in result.reason
    assert mapper.get_parameter("hysteresis_m").value == 0.2


@pytest.mark.parametrize("value", [-1, 65, 10**9])
def test_search_threads_out_of_range_is_refused_at_start(graph, value):
    # threads of a cold large-field plan: 0 (the default of 2 on 2+ cores) to 64, read-only
    with pytest.raises(Exception, match="search_threads"):
        PlannerNode(context=graph.context, parameter_overrides=[Parameter("search_threads", value=value)])


def test_search_threads_reaches_the_session_planner(graph):
    node = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("planner", value="grounded"), Parameter("search_threads", value=1)]))
    assert node.session.planner.search_threads == 1  # (0, the default, leaves the planner's: 2 on 2+ cores)
