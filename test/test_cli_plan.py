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
    assert doc["planner"] == "mission" and doc["valid"] and doc["problems"] == []  # the default, as the node's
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
        (["--start", "0,0", "--planner", "greedy", "--c2", "3"], "planner greedy takes no parameter c2"),
        (["--start", "0,0", "--planner", "lawnmower", "--dr-budget", "1%"], "planner lawnmower takes no parameter dr_budget"),
    ],
)
def test_plan_user_errors_exit_2_with_a_message(capsys, sample_map, args, message):
    rc, _, err = _run(capsys, "plan", "--map", str(sample_map), *args)
    assert rc == 2 and message in err


def test_plan_missing_map_exits_2(capsys, tmp_path):
    rc, _, err = _run(capsys, "plan", "--map", str(tmp_path / "nope.yaml"), "--start", "0,0")
    assert rc == 2 and "not found" in err


def test_the_readme_example_sweeps_quadrant_ii_with_the_mission_planner(capsys, sample_map):
    # README: skypilot plan --map config/maps/sample_field.yaml --start 0,0 --instruction
    # "search quadrant II carefully" --json. The CLI planned with grounded (avoid cells only), so
    # "carefully" was silently ignored: no sweep, E not computed.
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0",
                      "--instruction", "search quadrant II carefully", "--json")
    assert rc == 0
    doc = json.loads(out)
    assert doc["planner"] == "mission" and doc["compliance"] == pytest.approx(1.0)
    grid = load_map(sample_map)
    r = grid.resolution
    # focus: quadrant II (top-left, x < 5, y >= 5) is swept at sub-cell spacing, the rest at cell centres
    off_centre = [(x, y) for x, y in doc["waypoints"] if abs((x / r - 0.5) % 1) > 1e-6 or abs((y / r - 0.5) % 1) > 1e-6]
    assert len(off_centre) > 20
    assert all(x < 5 * r and y >= 5 * r for x, y in off_centre)
    assert doc["waypoints"][0] == pytest.approx(list(grid.cell_center((0, 0))))
    assert doc["mission_spec"]["directives"][0]["kind"] == "focus"


def test_walled_in_cells_are_planned_as_obstacles_as_on_the_node(capsys, tmp_path):
    # One policy for unreachable cells: the session's (the CLI raised "unreachable" before).
    path = tmp_path / "walled.json"
    path.write_text(json.dumps({"rows": ["...#.", "...#.", "...#."], "resolution": 1.0}))
    rc, out, _ = _run(capsys, "plan", "--map", str(path), "--start", "0,0", "--json")
    assert rc == 0, out
    doc = json.loads(out)
    assert doc["unreachable_cells"] == 3 and doc["metrics"]["coverage_rate"] == 1.0
    assert all(x < 3 for x, _ in doc["cells"])


def test_the_text_output_says_how_the_instruction_was_understood(capsys, sample_map):
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", "--instruction", "avoid quadrant I")
    assert rc == 0 and "understood: " in out and "avoid" in out.split("understood: ")[1].splitlines()[0]
