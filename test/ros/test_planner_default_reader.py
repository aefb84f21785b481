"""The planner node's default reader (issue 22 item 5): rules_then_llm with the built-in model,
loaded at its first read. A text the rules read is read in the callback and loads nothing; a
soft refusal goes to the reader thread, where the model reads while poses, /diagnostics and plan
requests flow, and a later text the rules decide is adopted at once (the older read then dropped); a missing model leaves the rules reading, an
ERROR on /diagnostics naming `make reader-base`."""

from __future__ import annotations

import json
import threading

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_msgs.srv import PlanPath
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import String

from skypilot.grid import load_map
from skypilot.instruction import InstructionError, parse_instruction
from skypilot.instruction.llm_parser import DEFAULT_READER, InstructionReader
from skypilot.instruction.reader import LazyReader
from skypilot.llm.reader_model import BASE_DIR

pytestmark = pytest.mark.ros

SOFT = "search the row by the pump at y = 2 carefully"  # the rules: "which row?", soft, no word that forbids
READ = "cover the bottom half"  # the rules read it whole


class SlowModel:
    """Stands in for the built-in model's ``text -> answer``: answers once ``release`` is set."""

    def __init__(self, answer: str) -> None:
        self.answer, self.release, self.asked = answer, threading.Event(), []

    def __call__(self, text: str) -> str:
        self.asked.append(text)
        self.release.wait(30.0)  # bounded: a node that reads in its callback fails, not hangs
        return self.answer


def _planner(graph, sample_map, *extra):
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("instruction_min_interval_s", value=0.0), Parameter("replan_on_cell_change", value=False),
        Parameter("operator_nodes", value=["/default_reader_probe"]), *extra]))
    planner.session.set_map(load_map(sample_map))
    probe = graph.node("default_reader_probe")
    specs: list[dict] = []
    diags: list[DiagnosticStatus] = []
    probe.create_subscription(String, "/skypilot/mission_spec", lambda m: specs.append(json.loads(m.data)), LATCHED)
    probe.create_subscription(DiagnosticArray, "/diagnostics",
                              lambda m: diags.extend(s for s in m.status if s.name.endswith(": planner")), 10)
    return planner, probe, specs, diags


def test_the_default_is_rules_then_llm_and_a_text_the_rules_read_loads_no_model(graph, sample_map):
    if not (BASE_DIR / "model.safetensors").is_file():
        pytest.skip("the reader's model comes with `make reader-base`")
    planner, probe, specs, diags = _planner(graph, sample_map)
    reader = planner.session.instruction_reader
    assert DEFAULT_READER == "rules_then_llm" and isinstance(reader, InstructionReader)
    assert reader.mode == "rules_then_llm" and isinstance(reader.local, LazyReader)
    instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    assert graph.wait_for(lambda: bool(specs), step=lambda: instruction.publish(String(data=READ)))
    assert planner.session.instruction == READ and reader.llm_calls == 0
    assert not reader.local.loaded  # read in the callback by the rules; the model never loaded
    assert planner.reading.reads == 0
    assert graph.wait_for(lambda: any(k.key == "instruction_reader" and k.value == "rules_then_llm"
                                      for s in diags for k in s.values))


def test_a_soft_refusal_is_read_by_the_model_off_the_callback_and_a_later_rules_text_is_adopted_at_once(
        graph, sample_map):
    """V1 session 20 item 4: the rules-decided text sent while the model reads (the first read also loads
    it: 225 s at load 10) was queued behind it; now it is adopted at once and the older model read, when it
    ends, is dropped (the latest instruction wins). Failed on ad1d51b (READ queued, nothing adopted)."""
    if not (BASE_DIR / "model.safetensors").is_file():
        pytest.skip("the reader's model comes with `make reader-base`")
    with pytest.raises(InstructionError):
        parse_instruction(SOFT, 10, 10)
    planner, probe, specs, diags = _planner(graph, sample_map)
    model = SlowModel("focus rows 2 2")
    planner.session.instruction_reader.local = model  # the default reader, its model slow at will
    grid = load_map(sample_map)
    instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    pose = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    client = probe.create_client(PlanPath, "/skypilot/plan")
    assert graph.wait_for(lambda: planner.session.pose == (0, 0), step=lambda: pose.publish(cell_pose_msg(grid, (0, 0))))
    # published once (RELIABLE, once matched): a text re-sent until read could arrive after READ below and
    # replace it in the queue (the topic coalesces), a flake seen 1 in 3 runs
    assert graph.wait_for(lambda: instruction.get_subscription_count() > 0)
    instruction.publish(String(data=SOFT))
    assert graph.wait_for(lambda: bool(model.asked), timeout_s=10.0)
    # the model is reading (it cannot end before `release`): the node keeps taking inputs
    n_diag = len(diags)
    assert graph.wait_for(lambda: planner.session.pose == (1, 0), timeout_s=10.0,
                          step=lambda: pose.publish(cell_pose_msg(grid, (1, 0))))
    assert graph.wait_for(lambda: len(diags) > n_diag, timeout_s=10.0)
    assert graph.call(client, PlanPath.Request(horizon=0), timeout_s=20.0).success
    # a text the rules read, sent now ("avoid row 3, fire there" may be urgent): adopted while the model reads
    instruction.publish(String(data=READ))
    assert graph.wait_for(lambda: planner.session.instruction == READ and len(specs) == 1, timeout_s=10.0)
    assert planner.reading.busy and planner.reading.reads == 0  # the model still reading SOFT
    assert specs[0]["said"].startswith("cover")
    model.release.set()
    assert graph.wait_for(lambda: planner.reading.reads == 1 and not planner.reading.busy, timeout_s=20.0)
    assert graph.wait_for(lambda: planner.reading.superseded == 1, timeout_s=5.0)
    assert planner.session.instruction == READ and len(specs) == 1  # the older model read dropped
    assert model.asked == [SOFT]


def test_a_missing_model_leaves_the_rules_reading_with_an_error_on_diagnostics(graph, sample_map, tmp_path):
    planner, probe, specs, diags = _planner(graph, sample_map, Parameter("llm_model", value=str(tmp_path / "none")))
    assert planner.session.instruction_reader is None and planner.reading is None
    assert graph.wait_for(lambda: any(s.level == DiagnosticStatus.ERROR for s in diags))
    error = next(s for s in diags if s.level == DiagnosticStatus.ERROR)
    assert "make reader-base" in error.message and "reading instructions with the rule parser" in error.message
    assert "\n" not in error.message
    assert {k.key: k.value for k in error.values}["instruction_reader"] == "rules (fallback)"
    instruction = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    assert graph.wait_for(lambda: bool(specs), step=lambda: instruction.publish(String(data=READ)))
    assert planner.session.instruction == READ
