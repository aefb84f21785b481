"""The ``llm`` planner: A1 prompt, constrained generation, validator, repair, fallback; the
model is loaded once; ``skypilot plan --planner llm``. The model here is the untrained tiny
Qwen3 (random weights): what it plans is noise, so the tests check the pipeline's guarantees
(valid, complete, labelled), not plan quality."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from skypilot import cli  # noqa: E402
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan  # noqa: E402
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap, generate_map, load_map  # noqa: E402
from skypilot.llm.backend import Action  # noqa: E402
from skypilot.planners import make_planner  # noqa: E402
from skypilot.planners.llm import Attempt, LLMPlanner, load_planner_model  # noqa: E402


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    from skypilot.llm.tiny import build_tiny_model

    return str(build_tiny_model(tmp_path_factory.mktemp("tiny"), seed=0))


def _map(seed: int = 0, family: str = "blocks", density: str = "dense"):
    grid = generate_map(family, density, 10, 10, seed=seed)
    return grid, grid.free_cells()[seed % 7]


@pytest.mark.parametrize("family", ["blocks", "scattered"])
def test_plans_are_valid_and_complete_and_say_who_made_them(model_dir, family):
    grid, start = _map(1, family)
    plan = make_planner("llm", model=model_dir, max_moves=40).plan(grid, None, start)
    assert validate_plan(grid, start, plan.cells) == []
    assert evaluate_trajectory(grid, [start, *plan.cells]).coverage_rate == 1.0
    # 40 random moves never cover a 10 x 10 field: grounded finished the walk, and says so
    assert plan.planner == "llm+grounded" and "grounded completed it" in plan.explanation
    ex = plan.extras
    assert ex["path"] == "llm+grounded" and ex["model_moves"] + ex.get("trimmed_moves", 0) == 40 and ex["model_valid"]
    assert ex["model_moves"] + ex["grounded_moves"] == len(plan.cells)
    assert ex["new_tokens"] == 41 and ex["prompt_tokens"] > 300 and ex["tokens_per_s"] > 0
    assert plan.predicted_coverage_rate == 1.0


def test_moves_after_the_last_new_cell_are_dropped_before_grounded_completes(model_dir):
    grid, start = _map(6)
    # grounded completes both at a fixed effort: the comparison of lengths holds at any load
    kept = make_planner("llm", model=model_dir, max_moves=60, search_nodes=20_000).plan(grid, None, start)
    raw = make_planner("llm", model=model_dir, max_moves=60, trim_wander=False, search_nodes=20_000).plan(grid, None, start)
    trimmed = kept.extras.get("trimmed_moves", 0)
    assert trimmed > 0 and "covered nothing new" in kept.explanation  # a random walk wanders
    assert kept.cells[: kept.extras["model_moves"]] == raw.cells[: kept.extras["model_moves"]]
    assert raw.extras["model_moves"] == 60 and kept.extras["model_moves"] == 60 - trimmed
    assert validate_plan(grid, start, kept.cells) == [] and len(kept.cells) < len(raw.cells)
    assert evaluate_trajectory(grid, [start, *kept.cells]).coverage_rate == 1.0


def test_a_horizon_is_the_models_alone(model_dir):
    grid, start = _map(2)
    plan = make_planner("llm", model=model_dir).plan(grid, None, start, horizon=5)
    assert len(plan.cells) == 5 and plan.planner == "llm" and plan.extras["model_moves"] == 5 and "grounded_moves" not in plan.extras
    assert validate_plan(grid, start, plan.cells) == []


def test_nothing_left_to_cover_is_an_empty_plan(model_dir):
    grid = GridMap(np.zeros((2, 2), dtype=bool))
    cov = CoverageState.from_trajectory(grid, [(0, 0), (1, 0), (1, 1), (0, 1)])
    plan = make_planner("llm", model=model_dir).plan(grid, cov, (0, 1))
    assert plan.cells == [] and "nothing left" in plan.explanation


def test_avoid_cells_of_an_instruction_are_never_entered(model_dir):
    from skypilot.instruction import parse_instruction

    grid, start = _map(3, "scattered", "sparse")
    spec = parse_instruction("cover the field but avoid the top two rows", 10, 10)
    avoid = spec.avoid_cells()
    assert avoid
    start = next(c for c in grid.free_cells() if c not in avoid)
    plan = make_planner("llm", model=model_dir, max_moves=60).plan(grid, None, start, spec=spec)
    assert not set(plan.cells) & avoid
    assert validate_plan(grid, start, plan.cells, no_fly=avoid) == []


def test_unconstrained_noise_is_retried_then_replaced_by_grounded(model_dir):
    grid, start = _map(4)
    plan = make_planner("llm", model=model_dir, constrained=False, max_new_tokens=30).plan(grid, None, start)
    assert plan.planner == "grounded (llm fallback)"
    assert "rejected by the validator" in plan.explanation
    assert plan.extras["attempts"] == 2 and not plan.extras["model_valid"]  # A1, then one A2 retry
    assert validate_plan(grid, start, plan.cells) == []
    assert evaluate_trajectory(grid, [start, *plan.cells]).coverage_rate == 1.0


def test_an_invalid_first_answer_gets_an_a2_retry_with_the_feedback(model_dir, monkeypatch):
    """The repair branch, driven by scripted attempts (a random model never repairs itself)."""
    grid = GridMap(np.array([[False, False, False], [False, True, False], [False, False, False]]))
    seen = []
    bad = Attempt([(1, 0), (1, 1)], ["path hits an obstacle at (1, 1) (step 2)"], None, 300, 4, 0.01, 400.0, "E N")
    good = Attempt([(1, 0), (2, 0), (2, 1), (2, 2), (1, 2), (0, 2), (0, 1)], [], None, 320, 14, 0.02, 700.0,
                   "E E N N W W S")

    def scripted(self, lm, ctx, constraint):
        seen.append(ctx)
        return bad if len(seen) == 1 else good

    monkeypatch.setattr(LLMPlanner, "_generate", scripted)
    plan = make_planner("llm", model=model_dir, constrained=False).plan(grid, None, (0, 0))
    assert plan.planner == "llm+repair" and plan.cells == good.cells
    assert seen[1].action is Action.REGENERATE and seen[1].plan == bad.cells
    assert seen[1].feedback == ("path hits an obstacle at (1, 1) (step 2)",)
    assert "A2 retry valid" in plan.explanation and plan.extras["new_tokens"] == 18


def test_the_generate_decoder_plans_the_same_as_the_lean_loop(model_dir):
    # grounded completes the walk at a fixed effort: with its time budget, a loaded machine
    # completed the same model walk differently (the comparison is of the decoders)
    grid, start = _map(5)
    a = make_planner("llm", model=model_dir, max_moves=25, search_nodes=4000).plan(grid, None, start)
    b = make_planner("llm", model=model_dir, max_moves=25, decoder="generate", search_nodes=4000).plan(grid, None, start)
    assert a.cells == b.cells and a.extras["model_moves"] + a.extras.get("trimmed_moves", 0) == 25
    assert a.extras["grounded_moves"] > 0  # the completion ran


@pytest.mark.parametrize("bad", [0, -1, float("nan"), float("inf"), True, 1.5, "100"])
def test_search_nodes_is_checked_when_the_planner_is_made(model_dir, bad):
    with pytest.raises(RefusedInputError, match="search_nodes must be a positive integer"):
        make_planner("llm", model=model_dir, search_nodes=bad)


def test_the_model_is_loaded_once_per_directory(model_dir):
    a, b = make_planner("llm", model=model_dir), make_planner("llm", model=model_dir, temperature=0.5)
    assert a.lm is b.lm is load_planner_model(model_dir)
    assert a.lm.parameters > 10_000 and a.lm.device == "cpu"


def test_bad_model_settings_are_clear_errors(model_dir, tmp_path):
    grid, start = _map(0)
    with pytest.raises(RefusedInputError, match="needs a model directory"):
        make_planner("llm").plan(grid, None, start)
    with pytest.raises(RefusedInputError, match="does not exist"):
        make_planner("llm", model=str(tmp_path / "nope"))
    with pytest.raises(RefusedInputError, match="not a model directory"):
        make_planner("llm", model=str(tmp_path))
    with pytest.raises(RefusedInputError, match="decoder must be one of"):
        make_planner("llm", model=model_dir, decoder="beam")


def _run(capsys, *argv):
    rc = cli.main(list(argv))
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_plan_cli_with_the_llm_planner(capsys, sample_map, model_dir):
    rc, out, _ = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", "--planner", "llm",
                      "--model", model_dir, "--json")
    assert rc == 0
    doc = json.loads(out)
    cells = [tuple(c) for c in doc["cells"]]
    assert doc["planner"].startswith("llm") and doc["valid"] and doc["metrics"]["coverage_rate"] == 1.0
    assert validate_plan(load_map(sample_map), (0, 0), cells) == []
    assert doc["extras"]["model_dir"] == model_dir and doc["extras"]["constrained"] is True


@pytest.mark.parametrize("argv, message", [
    (["--planner", "llm"], "--planner llm needs --model DIR"),
    (["--planner", "llm", "--model", "/nonexistent/model"], "does not exist"),
    (["--planner", "grounded", "--model", "/tmp"], "--model applies to the llm planner only"),
])
def test_plan_cli_llm_errors_are_one_line_exit_2(capsys, sample_map, argv, message):
    rc, out, err = _run(capsys, "plan", "--map", str(sample_map), "--start", "0,0", *argv)
    assert rc == 2 and out == ""
    assert message in err and len(err.strip().splitlines()) == 1
