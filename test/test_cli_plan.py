"""``skypilot plan``: JSON output, instruction no-fly, and user errors (exit 2)."""

from __future__ import annotations

import json

import pytest

from skypilot import cli
from skypilot.coverage import validate_plan
from skypilot.grid import load_map


def _run(capsys, *argv):
    rc = cli.main(list(argv))
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_plan_json_prints_cells_and_metrics(capsys, sample_map):
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", "--json")
    assert rc == 0
    doc = json.loads(out)
    cells = [tuple(c) for c in doc["cells"]]
    assert doc["planner"] == "grounded" and doc["valid"] and doc["problems"] == []
    assert doc["metrics"]["coverage_rate"] == 1.0 and doc["metrics"]["success"]
    assert validate_plan(load_map(sample_map), (0, 0), cells) == []
    assert doc["map"]["free_cells"] == 86


@pytest.mark.parametrize("planner", ["lawnmower", "greedy"])
def test_plan_other_planners_and_horizon(capsys, sample_map, planner):
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "9,9", "--planner", planner, "--horizon", "3", "--json")
    doc = json.loads(out)
    assert rc == 0 and doc["planner"] == planner and len(doc["cells"]) == 3


def test_plan_no_fly_and_instruction(capsys, sample_map):
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", "--no-fly", "1,0;0,2", "--json")
    doc = json.loads(out)
    assert rc == 0 and not {(1, 0), (0, 2)} & {tuple(c) for c in doc["cells"]}
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", "--instruction", "avoid quadrant I", "--json")
    doc = json.loads(out)
    assert rc == 0
    assert not any(x >= 5 and y >= 5 for x, y in doc["cells"])


def test_plan_text_output_draws_the_map(capsys, sample_map):
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", "--c2", "0")
    assert rc == 0 and "CR 100.0%" in out and "valid: yes" in out
    assert out.splitlines()[3 + 9].startswith("S")  # the start is drawn on the bottom row


@pytest.mark.parametrize(
    "args, message",
    [
        (["--start", "2,7"], "start (2, 7) is on an obstacle"),
        (["--start", "12,0"], "outside"),
        (["--start", "a,b"], "--start: expected X,Y"),
        (["--start", "0,0", "--no-fly", "1;2"], "--no-fly: expected X,Y"),
        (["--start", "0,0", "--planner", "greedy", "--c2", "3"], "apply to the grounded and mcts planners only"),
    ],
)
def test_plan_user_errors_exit_2_with_a_message(capsys, sample_map, args, message):
    rc, _, err = _run(capsys, "plan", "--map", str(sample_map), *args)
    assert rc == 2 and message in err


def test_plan_missing_map_exits_2(capsys, tmp_path):
    rc, _, err = _run(capsys, "plan", "--map", str(tmp_path / "nope.yaml"), "--start", "0,0")
    assert rc == 2 and "not found" in err
