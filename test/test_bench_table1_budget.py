"""Smoke tier of the DR-budget operating points (``skypilot bench table1 --dr-budget / --seeds``);
the 50-episode multi-seed run is the acceptance evidence (bench/results/table1-dr-budget/)."""

from __future__ import annotations

import json

import pytest

from skypilot import cli
from skypilot.bench import paper
from skypilot.bench.config import BudgetSettings, Table1Config
from skypilot.bench.episode import episode_map
from skypilot.bench.table1_budget import budget_records, render_seeds, run_seeds
from skypilot.errors import RefusedInputError

SMALL = {"search_nodes": 5_000}


def _cfg(**kw) -> Table1Config:
    cfg = Table1Config.load(None, episodes=3)
    cfg.families, cfg.densities = ("blocks",), ("dense",)
    cfg.dr_budget = {**cfg.dr_budget, **SMALL}
    for k, v in kw.items():
        setattr(cfg, k, v)
    return cfg


def test_shared_budget_holds_the_mean_and_each_mission_its_own() -> None:
    maps = [episode_map("scattered", "dense", e, 5, (10, 10)) for e in range(6)]
    budget = 0.015
    recs = budget_records(maps, budget, BudgetSettings(search_nodes=5_000))
    own, shared = recs["grounded@dr"], recs["grounded@dr-shared"]
    assert all(r["dr"] <= budget + 1e-12 and r["valid"] for r in own)
    # shared: each mission within its allowance, the running mean within the budget at every step
    spent = 0.0
    for i, r in enumerate(shared):
        assert r["valid"] and r["dr"] <= r["budget"] + 1e-12 <= 8 * budget + 1e-12
        spent += r["dr"]
        assert spent <= budget * min(i + 1 + 8, len(maps)) + 1e-12  # borrowing never beyond the run
    assert spent <= budget * len(maps) + 1e-12
    assert shared[0]["price"] == 2.0 and shared[1]["price"] != 2.0  # the price is paced
    assert sum(r["cr"] for r in shared) >= sum(r["cr"] for r in own) - 1e-9  # more budget, priced: no worse here


def test_settings_are_checked() -> None:
    cfg = _cfg()
    cfg.dr_budget = {"search_nodes": 0}
    with pytest.raises(RefusedInputError, match="search_nodes must be at least 1"):
        BudgetSettings.of(cfg)
    cfg.dr_budget = {"shared_cap": 0.5}
    with pytest.raises(RefusedInputError, match="shared_cap must be at least 1"):
        BudgetSettings.of(cfg)


def test_run_seeds_reports_each_seed_and_the_worst() -> None:
    doc = run_seeds(_cfg(), [0, 11], log=lambda s: None)
    assert set(doc["seeds"]) == {"0", "11"}
    cell = doc["seeds"]["0"]["blocks"]["dense"]
    assert {"grounded@op", "grounded@dr", "grounded@dr-shared"} <= set(cell)
    assert cell["grounded@dr"]["every_plan_within_its_budget"] and cell["grounded@dr"]["invalid_plans"] == 0
    assert cell["grounded@dr"]["dr"] <= paper.TABLE1[paper.SKYPILOT]["dense"][2] / 100 + 1e-12
    assert "hub_bound" in cell  # seed 0's cached ILP bounds (first 3 maps of the cache)
    w = doc["worst"]["blocks"]["dense"]["grounded@dr"]
    assert w["seed"] in (0, 11) and w["min_cr"] == min(doc["seeds"][s]["blocks"]["dense"]["grounded@dr"]["cr"] for s in ("0", "11"))
    md = render_seeds(doc)
    assert "| paper, Skypilot (fine-tuned Qwen3-4B) | - | 84.76 / 1.50 |" in md
    assert "grounded @ DR <= paper's DR, every mission: **worst seed** | all |" in md


def test_cli_multi_seed(tmp_path, capsys) -> None:
    rc = cli.main(["bench", "table1", "--seeds", "2,3", "--episodes", "1", "--families", "scattered", "--densities", "sparse",
                   "--out", str(tmp_path), "--no-progress"])
    out = capsys.readouterr().out
    assert rc == 0 and "scattered sparse grounded@dr-shared worst seed" in out
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["config"]["seeds"] == [2, 3] and (tmp_path / "table.md").exists()


@pytest.mark.parametrize("seeds,msg", [("0,x", "expected a comma list of seeds"), ("1,1", "seed 1 is given twice"), ("", "expected a comma list")])
def test_cli_bad_seeds(tmp_path, capsys, seeds: str, msg: str) -> None:
    assert cli.main(["bench", "table1", "--seeds", seeds, "--out", str(tmp_path)]) == 2
    assert msg in capsys.readouterr().err


def test_full_run_has_the_budget_rows_beside_the_paper_and_the_bound() -> None:
    from skypilot.bench.report import render_table
    from skypilot.bench.table1 import run_table1

    cfg = _cfg(episodes=2, seed=7, planners={"grounded": {}}, tradeoff_c2=(2.0,), rh_episodes=1, growth_sizes=(10,), growth_episodes=1,
               hub_bound={"cells": [["blocks", "dense"]], "max_hubs": 1, "time_limit_s": 2})
    doc = run_table1(cfg, progress=False, log=lambda s: None)
    pts = doc["dr_budget_points"]["blocks"]["dense"]
    assert set(pts) == {"grounded@dr", "grounded@dr-shared"} and pts["grounded@dr"]["every_plan_within_its_budget"]
    assert "grounded@dr" not in doc["walk_vs_reference"].get("blocks", {}).get("dense", {})  # not a complete-coverage variant
    md = render_table(doc)
    row = next(line for line in md.splitlines() if line.startswith("| blocks | dense | ") and "84.76 / 1.50" in line)
    assert f"{100 * doc['hub_bound']['blocks']['dense']['max_cr_at_paper_dr']:.2f}" in row
    assert "| grounded @ DR <= paper's DR (every mission) |" in md


@pytest.mark.slow
def test_seed0_operating_points_meet_the_acceptance() -> None:
    """50 episodes per family and density on seed 0 (~5 min): the shared-budget row beats the
    paper's row (CR above, mean DR at most the paper's) in every blocks cell and in scattered
    sparse and medium; every plan valid and within its budget (timings: the benchmark prints them)."""
    cfg = Table1Config.load(None)
    doc = run_seeds(cfg, [0], log=lambda s: None)
    for fam, by_d in doc["seeds"]["0"].items():
        for d, cell in by_d.items():
            for name in ("grounded@dr", "grounded@dr-shared"):
                c = cell[name]
                assert c["invalid_plans"] == 0 and c["every_plan_within_its_budget"], (fam, d, name)
                assert c["dr"] <= c["paper_dr"] + 1e-12
            assert cell["grounded@dr-shared"]["beats_paper"] == ((fam, d) != ("scattered", "dense")), (fam, d, cell["grounded@dr-shared"])
