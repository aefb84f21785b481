"""``skypilot bench <study>``: every study runs from the CLI at a tiny, fixed effort, writes the
command that reproduces it into its JSON, and refuses bad arguments in one line."""

from __future__ import annotations

import argparse
import importlib
import json
import shlex
import shutil
from pathlib import Path

import pytest

from skypilot import cli
from skypilot.commands.bench_studies import STUDIES, command_line

REPO = Path(__file__).resolve().parents[1]
DR_BUDGET = REPO / "bench" / "results" / "table1-dr-budget"


@pytest.fixture
def at_repo(monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(REPO)  # the studies' defaults name committed results relative to the repository root
    return REPO


def _bench_parser() -> argparse.ArgumentParser:
    parser = cli.build_parser()
    bench = parser._subparsers._group_actions[0].choices["bench"]  # type: ignore[union-attr]
    return bench._subparsers._group_actions[0].choices  # type: ignore[union-attr,return-value]


def test_every_study_is_a_bench_verb_with_a_runner(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        cli.main(["bench", "--help"])
    listed = capsys.readouterr().out
    for verb, (module, _help, _args) in STUDIES.items():
        assert verb in listed
        assert callable(importlib.import_module(f"skypilot.bench.studies.{module}").run_cli)
    assert len(STUDIES) == 9


def test_the_recorded_command_parses_back_to_the_same_run() -> None:
    parser = cli.build_parser()
    argv = ["bench", "operating-points", "--episodes", "3", "--cells", "blocks/sparse", "scattered/dense",
            "--c2", "1", "2.5", "--size", "8", "6", "--param", "x=1", "--json", "out dir/op.json"]
    args = parser.parse_args(argv)
    sub = _bench_parser()["operating-points"]
    command = command_line("skypilot bench operating-points", sub, args)
    assert command.startswith("skypilot bench operating-points --episodes 3 ")
    again = parser.parse_args(shlex.split(command)[1:])
    assert {k: v for k, v in vars(again).items() if k != "func"} == {k: v for k, v in vars(args).items() if k != "func"}
    flags = parser.parse_args(["bench", "dr-budget-rh", "--families", "blocks", "--search-nodes", "2000"])
    text = command_line("skypilot bench dr-budget-rh", _bench_parser()["dr-budget-rh"], flags)
    assert text == "skypilot bench dr-budget-rh --families blocks --search-nodes 2000"  # defaults are left out


def test_walk_quality_on_the_committed_table1_run(at_repo: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["bench", "walk-quality", "--episodes", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = [line.split() for line in lines if line.split()[:1] in (["blocks"], ["scattered"])]
    assert len(rows) == 6  # two families x three densities
    assert all(float(r[2]) >= 0.0 for r in rows)  # never shorter than the proved minimum
    assert lines[-1].startswith("worst DR difference:")


def test_dr_budget_rh_keeps_the_budget_over_a_flown_mission(capsys: pytest.CaptureFixture[str]) -> None:
    rc = cli.main(["bench", "dr-budget-rh", "--episodes", "1", "--families", "blocks", "--densities", "sparse",
                   "--search-nodes", "2000"])
    out = capsys.readouterr().out
    assert rc == 0 and "within the budget on every mission" in out
    assert out.count("budget 1.35 %") == 1


def test_operating_points_writes_its_records_and_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "op.json"
    assert cli.main(["bench", "operating-points", "--episodes", "2", "--cells", "blocks/sparse", "--c2", "3",
                     "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["command"] == f"skypilot bench operating-points --episodes 2 --cells blocks/sparse --c2 3.0 --json {out}"
    assert doc["date_utc"].endswith("Z") and doc["machine"]["cpus"] >= 1 and len(doc["machine"]["load_avg"]) == 3
    (rec,) = doc["records"]
    assert rec["invalid"] == 0 and rec["episodes"] == 2 and 0.9 < rec["cr"] / 100 <= 1.0
    assert "blocks    sparse c2=3" in capsys.readouterr().out


def test_revisit_front_proves_the_k_le_1_optimum_of_one_map(tmp_path: Path) -> None:
    out = tmp_path / "rf_{seed}.json"
    assert cli.main(["bench", "revisit-front", "--family", "blocks", "--density", "dense", "--episodes", "1",
                     "--kmax", "1", "--no-planner", "--json", str(out)]) == 0
    doc = json.loads((tmp_path / "rf_0.json").read_text())
    (rec,) = doc["maps"]
    assert rec["proved"] == [True, True] and rec["exact"][0] <= rec["exact"][1] <= rec["cells"]
    assert rec["search"][0] <= rec["exact"][0]  # the planner's search never beats the proved optimum
    assert doc["command"].startswith("skypilot bench revisit-front --family blocks --episodes 1 --kmax 1 --no-planner --json")


def test_dr_bound_reproduces_the_committed_seed0_bound_from_its_cache(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for name in ("revisit_front_scattered_dense_seed0.json", "dr_bound_cache_scattered_dense_seed0.json"):
        shutil.copy(DR_BUDGET / name, tmp_path / name)
    # no new ILP solve (budget 0 s): the bound from the committed solves, valid at any stop
    assert cli.main(["bench", "dr-bound", "--results", str(tmp_path), "--budget-s", "0"]) == 0
    doc = json.loads((tmp_path / "dr_bound_scattered_dense_seed0.json").read_text())
    committed = json.loads((DR_BUDGET / "dr_bound_scattered_dense_seed0.json").read_text())
    assert doc["bound"] == pytest.approx(committed["bound"], abs=1e-9) and doc["decided"] == "impossible"
    assert doc["command"] == f"skypilot bench dr-bound --budget-s 0.0 --results {tmp_path}"
    assert "| 0 | 71.35 |" in (tmp_path / "dr_bound_scattered_dense.md").read_text()
    assert "bound 71.35 %" in capsys.readouterr().out


def test_dr_bound_without_the_fronts_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["bench", "dr-bound", "--results", str(tmp_path), "--budget-s", "0"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "revisit_front_scattered_dense_seed0.json: missing" in err


def test_perception_speed_without_the_node_burst(tmp_path: Path) -> None:
    out = tmp_path / "p.json"
    assert cli.main(["bench", "perception-speed", "--scans", "5", "--no-burst", "--real-data", str(tmp_path),
                     "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    cost = doc["integrate_360_beams"]
    assert cost["n"] == 5 and cost["pixels"] > 0 and 0 < cost["p50_ms"] <= cost["max_ms"]
    assert "intel_lab" not in doc and "burst_200hz" not in doc  # no log there; burst left out


def test_llm_backends_counts_prompt_tokens_and_times_calls(tmp_path: Path) -> None:
    pytest.importorskip("torch")
    out = tmp_path / "l.json"
    assert cli.main(["bench", "llm-backends", "--calls", "1", "--sizes", "6", "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    row = doc["prompts"]["6x6"]
    assert row["domain_A2_prompt_tokens"] > row["domain_A1_prompt_tokens"]  # A2 carries the validator's feedback
    assert {"transformers_direct_1_threads", "openai_over_loopback_1_thread"} <= set(doc["latency"])
    assert doc["latency"]["openai_over_loopback_1_thread"]["server"]["completions"] == 1


@pytest.mark.parametrize("argv, words", [
    (["bench", "operating-points", "--cells", "blocks-dense"], "expected FAMILY/DENSITY"),
    (["bench", "dr-budget-rh", "--families", "mountains"], "expected a comma list of"),
    (["bench", "llm-backends", "--sizes", "ten"], "expected a comma list of integers"),
    (["bench", "revisit-front", "--density", "thick"], "unknown density"),
])
def test_bad_arguments_are_refused_in_one_line(argv: list[str], words: str, capsys: pytest.CaptureFixture[str]) -> None:
    try:
        rc = cli.main(argv)
    except SystemExit as exc:  # argparse's own refusal
        rc = int(exc.code or 0)
    err = capsys.readouterr().err.strip()
    assert rc == 2 and words in err and "Traceback" not in err and len(err.splitlines()) == 1


@pytest.mark.ros
def test_plan_flood_latency_runs_the_planner_over_dds(tmp_path: Path) -> None:
    pytest.importorskip("rclpy")
    out = tmp_path / "f.json"
    cli.main(["bench", "plan-flood-latency", "--calls", "3", "--flood-hz", "100", "--json", str(out)])
    doc = json.loads(out.read_text())
    assert len(doc["quiet_s"]) == len(doc["flood_s"]) == 3 and doc["instructions_sent"] > 0
    assert doc["command"] == f"skypilot bench plan-flood-latency --calls 3 --flood-hz 100.0 --json {out}"


@pytest.mark.ros
def test_perception_speed_burst_through_the_mapper_node(tmp_path: Path) -> None:
    pytest.importorskip("rclpy")
    out = tmp_path / "p.json"
    assert cli.main(["bench", "perception-speed", "--scans", "2", "--real-data", str(tmp_path), "--json", str(out)]) == 0
    burst = json.loads(out.read_text())["burst_200hz"]
    assert burst["sent"] == 400 and 0 < burst["integrated"] <= 400 and burst["scan_callback"]["n"] > 0


@pytest.mark.ros
@pytest.mark.slow  # one whole simulated mission in a child process (about a minute)
def test_unmapped_missions_one_mission(tmp_path: Path) -> None:
    pytest.importorskip("rclpy")
    assert cli.main(["bench", "unmapped-missions", "--missions", "1", "--out", str(tmp_path)]) == 0
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["summary"]["missions"] == 1 and doc["summary"]["collisions"] == 0
    assert doc["command"] == f"skypilot bench unmapped-missions --missions 1 --out {tmp_path}"
    assert f"Reproduce: `{doc['command']}`" in (tmp_path / "table.md").read_text()


def test_a_verb_that_writes_a_folder_leaves_its_provenance(tmp_path: Path) -> None:
    out = tmp_path / "scale"
    argv = ["bench", "scale", "--sizes", "4", "--episodes", "1", "--no-lkh", "--warm-steps", "0", "--no-plots",
            "--fractions", "0.15", "--families", "blocks", "--out", str(out)]
    assert cli.main(argv) == 0
    record = json.loads((out / "provenance.json").read_text())
    assert record["command"] == ("skypilot bench scale --out " + str(out) + " --sizes 4 --families blocks --fractions 0.15"
                                 " --episodes 1 --no-lkh --warm-steps 0 --no-plots")
    assert cli.build_parser().parse_args(shlex.split(record["command"])[1:]).sizes == "4"  # it parses back
    assert json.loads((out / "results.json").read_text())["config"]["sizes"] == [4]
