"""The planner node reads instructions with an LLM behind a real chat-completions server on
loopback (instruction_parser: rules_then_llm); hostile answers change nothing."""

from __future__ import annotations

import json

import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot.grid import load_map
from skypilot.llm.loopback_server import LoopbackServer
from skypilot_msgs.srv import PlanPath
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_common.qos import RELIABLE
from skypilot_planner.conversions import cell_pose_msg  # noqa: E402

pytestmark = pytest.mark.ros

NO_FLY = (3, 4)


pose_at = cell_pose_msg  # a pose at a cell centre


@pytest.fixture
def server():
    reply = json.dumps({"directives": [{"kind": "focus", "region": {"cells": [list(NO_FLY), [3, 5]]}}]})
    with LoopbackServer(lambda msgs: reply, model="reader") as s:
        yield s


def start(graph, sample_map, extra):
    graph.add(CoverageMapperNode(context=graph.context, parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("replan_on_cell_change", value=False), Parameter("no_fly_cells", value=list(NO_FLY)), *extra]))
    probe = graph.node("probe")
    assert graph.wait_for(lambda: planner.session.grid is not None)
    grid = load_map(sample_map)
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    assert graph.wait_for(lambda: planner.session.pose == (0, 0), step=lambda: pose_pub.publish(pose_at(grid, (0, 0))))
    return planner, probe.create_client(PlanPath, "/skypilot/plan")


def test_node_asks_the_model_only_for_what_the_rules_cannot_read(graph, sample_map, server):
    planner, client = start(graph, sample_map, [
        Parameter("instruction_parser", value="rules_then_llm"), Parameter("llm_backend", value="openai"),
        Parameter("llm_base_url", value=server.base_url),
        Parameter("llm_model", value="reader"), Parameter("llm_retries", value=0)])
    ok = graph.call(client, PlanPath.Request(instruction="cover the bottom half"))
    assert ok.success, ok.message
    assert server.stats.requests == 0  # the rules read it all
    ok = graph.call(client, PlanPath.Request(instruction="check the shed"))
    assert ok.success, ok.message
    assert server.stats.requests == 1
    spec = planner.session.spec
    # The model asked for the no-fly cell; the configured limit trimmed it off.
    assert NO_FLY in spec.avoid_cells() and [sorted(d.cells) for d in spec.directives if d.kind.value == "focus"] == [[(3, 5)]]
    assert NO_FLY not in [(c.x, c.y) for c in ok.plan.cells]
    server.push("not json at all")
    refused = graph.call(client, PlanPath.Request(instruction="check the barn"))
    assert not refused.success and refused.message.startswith("instruction refused:")
    assert planner.session.instruction == "check the shed"  # the previous instruction stays in force


def test_a_backend_that_cannot_load_leaves_the_rule_parser(graph, sample_map, tmp_path):
    planner, client = start(graph, sample_map, [
        Parameter("instruction_parser", value="llm"), Parameter("llm_backend", value="transformers"),
        Parameter("llm_model", value=str(tmp_path / "missing"))])
    assert planner.session.instruction_reader is None
    assert graph.call(client, PlanPath.Request(instruction="cover the bottom half")).success
