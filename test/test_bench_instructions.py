"""Smoke test of the instruction-following table: few episodes, numbers in range, and the
mission planner obeys better (higher mean E) than plain grounded."""

from __future__ import annotations

import json

import numpy as np
import pytest

from skypilot.bench.config import InstructionBenchConfig
from skypilot.bench.instructions import (
    KINDS,
    flight_length,
    instruction_form,
    render_instruction_table,
    run_instruction_bench,
    safe_start,
    write_outputs,
)
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap
from skypilot.instruction import parse_instruction


@pytest.fixture(scope="module")
def doc() -> dict:
    cfg = InstructionBenchConfig(episodes=3, seed=0, families=("blocks", "scattered"), densities=("sparse", "dense"))
    return run_instruction_bench(cfg, progress=False)


def test_numbers_are_in_range(doc: dict) -> None:
    assert set(doc["summary"]) == {"all", "blocks/sparse", "blocks/dense", "scattered/sparse", "scattered/dense"}
    for by_p in [*doc["summary"].values(), *doc["by_form"].values()]:
        assert set(by_p) == {"mission", "grounded", "mission/rh"}
        for s in by_p.values():
            assert 0.0 <= s["e_min"] <= s["e_mean"] <= 1.0
            for k in KINDS:
                v = s["e_by_kind"][k]
                assert (v["mean"] is None) == (v["n"] == 0)
                assert v["mean"] is None or 0.0 <= v["mean"] <= 1.0
            assert 0.0 <= s["cr_mean"] <= 1.0 and 0.0 <= s["dr_mean"] <= 1.0
            assert s["invalid_plans"] == 0 and s["avoid_violations"] == 0
            assert s["latency_p50_s"] > 0 and s["flight_length_mean"] >= s["moves_mean"] - 1e-9
    assert doc["summary"]["all"]["mission"]["episodes"] == 12
    for recs in doc["records"].values():
        for r in recs:
            assert r["q"] == pytest.approx(r["cr"] - r["dr"] + r["e"])


def test_the_mission_planner_obeys_better_than_grounded(doc: dict) -> None:
    s = doc["summary"]["all"]
    assert s["mission"]["e_mean"] > s["grounded"]["e_mean"] + 0.2
    assert s["mission"]["e_by_kind"]["focus"]["mean"] == 1.0 > s["grounded"]["e_by_kind"]["focus"]["mean"]
    assert s["mission/rh"]["e_mean"] > s["grounded"]["e_mean"]
    assert s["grounded"]["cr_mean"] >= s["mission"]["cr_mean"]  # obedience costs coverage of rapid cells


def test_outputs_are_written(doc: dict, tmp_path) -> None:
    files = write_outputs(doc, tmp_path / "out")
    assert [f.name for f in files] == ["results.json", "table.md"]
    back = json.loads(files[0].read_text())
    assert back["summary"]["all"]["mission"]["e_mean"] == pytest.approx(doc["summary"]["all"]["mission"]["e_mean"])
    md = files[1].read_text()
    assert md == render_instruction_table(doc)
    rows = [line for line in md.splitlines() if line.startswith("| all |")]
    assert len(rows) == 3 and all(line.count("|") == 16 for line in rows)
    assert "E focus" in md and "mission (spec-aware)" in md


def test_helpers() -> None:
    grid = GridMap(np.zeros((4, 4), dtype=bool))
    assert safe_start(grid, (0, 0), frozenset()) == (0, 0)
    assert safe_start(grid, (0, 0), frozenset({(0, 0)})) in {(1, 0), (0, 1)}
    spec = parse_instruction("First cover quadrant I, then search quadrant II carefully", 10, 10)
    assert instruction_form(spec) == "cover>focus"
    assert instruction_form(parse_instruction("avoid (1, 1) and cover the rest", 10, 10)) == "cover+avoid"
    assert flight_length([(0.0, 0.0), (0.0, 1.0), (0.5, 1.0)]) == pytest.approx(1.5)
    with pytest.raises(RefusedInputError, match="episodes"):
        InstructionBenchConfig(episodes=0)


def test_summary_lines_for_the_cli(doc: dict) -> None:
    from skypilot.bench.instructions import summary_lines

    lines = summary_lines(doc)
    assert len(lines) == 15 and lines[0].startswith("all") and "E " in lines[0] and "focus" in lines[0]


def test_cli_sub_command(tmp_path, capsys) -> None:
    from skypilot.cli import main

    assert main(["bench", "instructions", "--episodes", "1", "--seed", "2", "--out", str(tmp_path),
                 "--families", "blocks", "--densities", "sparse", "--no-rh", "--no-progress"]) == 0
    assert (tmp_path / "table.md").exists() and "mission" in capsys.readouterr().out
    assert main(["bench", "instructions", "--out", str(tmp_path), "--densities", "thick"]) == 2
    assert "unknown density 'thick'" in capsys.readouterr().err


def test_cli_runs_the_llm_planner_and_it_never_enters_an_avoid_cell(tmp_path, capsys) -> None:
    from pathlib import Path

    from skypilot.cli import main

    model = Path(__file__).resolve().parents[1] / "models" / "skypilot-tiny"
    assert main(["bench", "instructions", "--out", str(tmp_path), "--planner", "mission,llm"]) == 2
    assert "--planner llm needs --model DIR" in capsys.readouterr().err
    assert main(["bench", "instructions", "--episodes", "2", "--seed", "0", "--out", str(tmp_path),
                 "--families", "blocks", "--densities", "sparse", "--no-rh", "--no-progress",
                 "--planner", "llm", "--model", str(model)]) == 0
    doc = json.loads((tmp_path / "results.json").read_text())
    recs = doc["records"]["llm"]
    assert len(recs) == 2 and all(r["valid"] for r in recs)
    assert doc["summary"]["all"]["llm"]["avoid_violations"] == 0 and doc["summary"]["all"]["llm"]["invalid_plans"] == 0
