"""``skypilot bench llm``: the ablation's rows on one Table I episode with a tiny model, and the
CLI's checks. (Figures come from the real run; this checks the harness computes them.)"""

from __future__ import annotations

import json

import pytest

pytest.importorskip("torch")

from skypilot import cli  # noqa: E402
from skypilot.bench.config import LLMBenchConfig  # noqa: E402
from skypilot.bench.llm import render_table, run_llm_bench, summarise  # noqa: E402
from skypilot.errors import RefusedInputError


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    from skypilot.llm.tiny import build_tiny_model

    return str(build_tiny_model(tmp_path_factory.mktemp("bench_tiny"), seed=1))


def test_rows_on_one_episode(model_dir, tmp_path):
    cfg = LLMBenchConfig(episodes=1, families=("blocks",), densities=("dense",), model=model_dir,
                         rows=("untrained, no mask", "untrained", "llm planner", "trained + MCTS", "grounded", "greedy"),
                         mcts_episodes=1, mcts_rollouts=2, moves_per_cell=1.0,
                         grounded_search_nodes=40_000)  # a fixed effort: the minimum on any machine (a budget missed it at load)
    doc = run_llm_bench(cfg, tmp_path, progress=False)
    s = doc["summary"]["blocks"]["dense"]
    assert set(s) == {"untrained, no mask", "untrained", "llm planner", "trained + MCTS", "grounded", "greedy"}
    assert s["untrained"]["sr"] == 1.0  # the mask: always a valid walk
    assert s["untrained, no mask"]["csi"] == 0.0  # random text is no plan: a failed mission
    assert s["llm planner"]["cr_mean"] == 1.0 and s["llm planner"]["sr"] == 1.0
    assert s["grounded"]["moves_vs_min_mean"] == pytest.approx(1.0)  # the cached proved minimum, met
    assert s["greedy"]["moves_vs_min_mean"] > 1.0
    assert s["trained + MCTS"]["sr"] == 1.0 and doc["episodes"]["blocks"]["dense"]["trained + MCTS"][0]["calls"] > 0
    ep = doc["episodes"]["blocks"]["dense"]["untrained"][0]
    assert ep["new_tokens"] == ep["model_moves"] + 1 and ep["tokens_per_s"] > 0
    table = render_table(doc)
    assert "| llm planner | 100.00 |" in table and "Skypilot (paper)" in table


def test_summary_counts_fewer_moves_than_greedy_on_complete_episodes():
    g = [{"episode": 0, "path_length": 12}, {"episode": 1, "path_length": 10}]
    recs = [{"episode": 0, "cr": 1.0, "dr": 0.1, "success": True, "csi": 1.0, "path_length": 11, "latency_s": 0.2,
             "reference_moves": 10},
            {"episode": 1, "cr": 0.5, "dr": 0.0, "success": True, "csi": 0.5, "path_length": 4, "latency_s": 0.4}]
    s = summarise(recs, g)
    assert s["complete_share"] == 0.5 and s["moves_vs_min_mean"] == pytest.approx(1.1)
    assert s["fewer_than_greedy_share"] == 0.5 and s["csi"] == 0.75


@pytest.mark.parametrize("argv, message", [
    (["--rows", "trained,bogus"], "--rows: unknown row 'bogus'"),
    (["--model", "/nonexistent/model", "--episodes", "1", "--no-costs"], "trained model /nonexistent/model not found"),
    (["--episodes", "0"], "--episodes"),
])
def test_cli_refuses_bad_input_in_one_line(capsys, tmp_path, argv, message):
    rc = cli.main(["bench", "llm", "--out", str(tmp_path), *argv])
    err = capsys.readouterr().err
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1


def test_cli_grounded_rows_only_write_the_files(capsys, tmp_path):
    rc = cli.main(["bench", "llm", "--out", str(tmp_path), "--rows", "grounded,greedy", "--episodes", "2",
                   "--families", "scattered", "--densities", "sparse", "--no-costs", "--no-progress"])
    out = capsys.readouterr().out
    assert rc == 0 and "scattered sparse grounded" in out
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["summary"]["scattered"]["sparse"]["grounded"]["episodes"] == 2
    assert (tmp_path / "table.md").is_file() and (tmp_path / "ablation.png").is_file()


def test_cli_merge_into_adds_rows_to_an_earlier_run_and_keeps_its_own(capsys, tmp_path):
    base, extra = tmp_path / "base", tmp_path / "extra"
    common = ["--episodes", "2", "--families", "scattered", "--densities", "sparse", "--no-costs", "--no-progress", "--no-plots"]
    assert cli.main(["bench", "llm", "--out", str(base), "--rows", "greedy", *common]) == 0
    before = json.loads((base / "results.json").read_text())
    assert cli.main(["bench", "llm", "--out", str(extra), "--rows", "grounded,greedy", "--merge-into", str(base), *common]) == 0
    merged = json.loads((base / "results.json").read_text())
    rows = merged["summary"]["scattered"]["sparse"]
    assert list(rows) == ["grounded", "greedy"]  # ROWS order
    assert rows["greedy"] == before["summary"]["scattered"]["sparse"]["greedy"]  # the earlier run's own row kept
    assert rows["grounded"]["episodes"] == 2 and rows["grounded"]["fewer_than_greedy_share"] is not None
    assert merged["merged"][0]["rows"] == ["grounded"]
    assert "| grounded |" in (base / "table.md").read_text()


def test_cli_merge_into_refuses_a_run_on_other_maps(capsys, tmp_path):
    base = tmp_path / "base"
    common = ["--families", "scattered", "--densities", "sparse", "--no-costs", "--no-progress", "--no-plots", "--rows", "greedy"]
    assert cli.main(["bench", "llm", "--out", str(base), "--episodes", "2", *common]) == 0
    capsys.readouterr()
    rc = cli.main(["bench", "llm", "--out", str(tmp_path / "x"), "--episodes", "1", "--merge-into", str(base), *common])
    err = capsys.readouterr().err
    assert rc == 2 and "not the same maps" in err and "episodes 2 vs 1" in err
    rc = cli.main(["bench", "llm", "--out", str(tmp_path / "y"), "--episodes", "1", "--merge-into", str(tmp_path / "none"), *common])
    assert rc == 2 and "results.json not found" in capsys.readouterr().err


@pytest.mark.parametrize("content", ["{not json", "[]", '{"config": {}}', "\xff\xfe"])
def test_cli_merge_into_refuses_a_file_that_is_no_results_json(capsys, tmp_path, content):
    base = tmp_path / "base"
    base.mkdir()
    (base / "results.json").write_bytes(content.encode("latin-1"))
    argv = ["--episodes", "1", "--families", "scattered", "--densities", "sparse", "--no-costs", "--no-progress",
            "--no-plots", "--rows", "greedy", "--merge-into", str(base)]
    rc = cli.main(["bench", "llm", "--out", str(tmp_path / "x"), *argv])
    err = capsys.readouterr().err
    assert rc == 2 and "is not a bench llm results.json" in err and len(err.strip().splitlines()) == 1
    assert (base / "results.json").read_bytes() == content.encode("latin-1")  # nothing lost


def test_merge_rows_takes_only_the_merged_rows_settings():
    from skypilot.bench.llm_report import merge_rows

    cfg = {"episodes": 1, "seed": 0, "size": [10, 10]}
    base = {"config": {**cfg, "mcts_episodes": 5, "lora_model": None}, "summary": {}, "episodes": {}}
    extra = {"config": {**cfg, "mcts_episodes": 0, "lora_model": "out/lora"}, "models": {},
             "summary": {"blocks": {"dense": {"lora": {"cr_mean": 1.0}}}}, "episodes": {"blocks": {"dense": {"lora": []}}}}
    merged = merge_rows(base, extra, ["lora"])
    assert merged["config"]["lora_model"] == "out/lora" and merged["config"]["mcts_episodes"] == 5
    assert merged["summary"]["blocks"]["dense"] == {"lora": {"cr_mean": 1.0}} and base["summary"] == {}


@pytest.mark.parametrize("bad", [0, -3, True, 1.5, float("nan"), float("inf"), 10**30 * 1.0, "many"])
def test_grounded_search_nodes_must_be_a_positive_integer(bad):
    with pytest.raises(RefusedInputError, match="grounded_search_nodes must be a positive integer or null"):
        LLMBenchConfig.load(None, grounded_search_nodes=bad)
