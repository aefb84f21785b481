"""The planner node serving ``planner: llm`` over /skypilot/plan (real rclpy, Fast DDS), with
a tiny Qwen3 model directory: the model is loaded at node start, plans are valid and complete
and say which path produced them (PathPlan.backend, explanation)."""

from __future__ import annotations

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot.coverage import evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import load_map
from skypilot_msgs.msg import PathPlan
from skypilot_msgs.srv import PlanPath
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_planner.conversions import cell_pose_msg  # noqa: E402

pytestmark = pytest.mark.ros
pytest.importorskip("torch")


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    from skypilot.llm.tiny import build_tiny_model

    return str(build_tiny_model(tmp_path_factory.mktemp("tiny_node"), seed=0))


pose_at = cell_pose_msg  # a pose at a cell centre


def test_planner_node_serves_llm_plans(graph, sample_map, model_dir):
    mapper = graph.add(CoverageMapperNode(
        context=graph.context, parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("planner", value="llm"), Parameter("model_dir", value=model_dir),
        Parameter("replan_on_cell_change", value=False)]))
    # loaded at node start, not on the first request
    assert planner.session.planner.lm.path == model_dir
    assert planner.session.planner.samples == 8  # llm_samples: best of 8 by default
    assert planner.worker is not None  # background_planning auto: llm plans on the worker thread
    probe = graph.node("llm_probe")
    plans: list[PathPlan] = []
    probe.create_subscription(PathPlan, "/skypilot/path_plan", plans.append, LATCHED)
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    grid = load_map(sample_map)
    start = (0, 0)
    assert graph.wait_for(lambda: planner.session.grid is not None)
    assert graph.wait_for(lambda: planner.session.pose == start, step=lambda: pose_pub.publish(pose_at(grid, start)))

    client = probe.create_client(PlanPath, "/skypilot/plan")
    response = graph.call(client, PlanPath.Request(horizon=0), timeout_s=60.0)
    assert response.success, response.message
    cells = [(c.x, c.y) for c in response.plan.cells]
    assert validate_plan(grid, start, cells) == []
    assert evaluate_trajectory(grid, [start, *cells]).coverage_rate == pytest.approx(1.0)
    # the untrained model wanders until its move limit; grounded completes the walk, and says so
    assert response.plan.backend == "llm+grounded"
    assert "moves from the model" in response.plan.explanation and "tokens/s" in response.plan.explanation
    assert graph.wait_for(lambda: plans and plans[-1].plan_id == response.plan.plan_id)

    # a horizon is the model's alone; an instruction's avoid cells are never entered
    short = graph.call(client, PlanPath.Request(horizon=4, instruction="avoid the top row"), timeout_s=60.0)
    assert short.success, short.message
    got = [(c.x, c.y) for c in short.plan.cells]
    assert len(got) == 4 and short.plan.backend == "llm"
    assert all(y != grid.height - 1 for _x, y in got)
    assert mapper is not None


def test_llm_samples_out_of_range_stops_the_node_at_start(graph, model_dir):
    with pytest.raises(RefusedInputError, match="llm_samples must be an integer in"):
        PlannerNode(context=graph.context, parameter_overrides=[
            Parameter("planner", value="llm"), Parameter("model_dir", value=model_dir), Parameter("llm_samples", value=0)])


def test_a_missing_model_dir_stops_the_node_at_start_with_the_reason(graph, tmp_path):
    with pytest.raises(RefusedInputError, match="does not exist"):
        PlannerNode(context=graph.context, parameter_overrides=[
            Parameter("planner", value="llm"), Parameter("model_dir", value=str(tmp_path / "missing"))])


def test_no_model_dir_answers_each_request_with_the_reason(graph, sample_map):
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[Parameter("planner", value="llm")]))
    grid = load_map(sample_map)
    planner.session.set_map(grid)
    planner.session.set_pose((0, 0))
    result = planner.session.plan()
    assert not result.success and "needs a model directory" in result.message


def test_the_node_flies_the_committed_trained_model_own_plans(graph, sample_map):
    """The trained model (models/skypilot-tiny, make model) served by the node: its own walk
    covers the field (backend "llm": nothing completed by grounded), best of 8 by default."""
    from pathlib import Path

    model = Path(__file__).resolve().parents[2] / "models" / "skypilot-tiny"
    if not (model / "config.json").is_file():
        pytest.skip("models/skypilot-tiny is not there (make model)")
    graph.add(CoverageMapperNode(context=graph.context, parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("planner", value="llm"), Parameter("model_dir", value=str(model)),
        Parameter("replan_on_cell_change", value=False)]))
    probe = graph.node("trained_probe")
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    grid = load_map(sample_map)
    assert graph.wait_for(lambda: planner.session.grid is not None)
    assert graph.wait_for(lambda: planner.session.pose == (0, 0), step=lambda: pose_pub.publish(pose_at(grid, (0, 0))))
    client = probe.create_client(PlanPath, "/skypilot/plan")
    response = graph.call(client, PlanPath.Request(horizon=0), timeout_s=60.0)
    assert response.success, response.message
    cells = [(c.x, c.y) for c in response.plan.cells]
    assert validate_plan(grid, (0, 0), cells) == []
    assert evaluate_trajectory(grid, [(0, 0), *cells]).coverage_rate == pytest.approx(1.0)
    assert response.plan.backend == "llm"  # the model's own walk, not completed by grounded
    free = grid.free_count
    assert len(cells) <= 1.25 * (free - 1)  # near the lower bound (free cells - 1), not a wander
