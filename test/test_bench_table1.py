"""Smoke tier of ``skypilot bench table1`` (the 50-episode run is the slow tier)."""

from __future__ import annotations

import json

import pytest

from skypilot import cli
from skypilot.bench import paper
from skypilot.bench.report import render_table
from skypilot.bench.config import Table1Config
from skypilot.bench.episode import episode_map
from skypilot.bench.table1 import run_table1, write_outputs
from skypilot.errors import RefusedInputError


def _tiny(**kw) -> Table1Config:
    cfg = Table1Config.load(None, episodes=2, seed=7)
    cfg.families = ("blocks",)
    cfg.densities = ("sparse", "dense")
    cfg.planners = {"grounded": {}, "greedy": {}, "reference": {"time_limit_s": 20}}
    cfg.tradeoff_c2 = (1.0, 100.0)
    cfg.operating_points = {"sparse": {"c1": 1.0, "c2": 8.0}, "dense": {"c1": 1.0, "c2": 8.0}}
    cfg.hub_bound = {"cells": [["blocks", "dense"]], "max_hubs": 1, "time_limit_s": 5}  # no cache: nothing written to the repo
    cfg.rh_episodes = 1
    cfg.growth_sizes = (10, 12)
    cfg.growth_episodes = 1
    for k, v in kw.items():
        setattr(cfg, k, v)
    return cfg


def test_episodes_are_seeded():
    a = episode_map("blocks", "medium", 3, 0, (10, 10))
    assert a == episode_map("blocks", "medium", 3, 0, (10, 10))
    assert a != episode_map("blocks", "medium", 4, 0, (10, 10))
    assert a[0].is_free(a[1])


def test_config_file_has_the_papers_protocol():
    cfg = Table1Config.load()
    assert cfg.episodes == 50 and cfg.size == (10, 10)
    assert set(cfg.densities) == set(paper.DENSITY_ORDER) and set(cfg.families) == {"blocks", "scattered"}
    from skypilot.bench.config import operating_point

    assert all(operating_point(cfg.operating_points, f, d) for f in cfg.families for d in paper.DENSITY_ORDER)
    assert operating_point({"dense": {"c2": 2.0}}, "blocks", "dense") == {"c2": 2.0}  # one point for all families
    with pytest.raises(RefusedInputError, match="episodes"):
        Table1Config.load(None, episodes=0)


def test_tiny_run_writes_results_table_and_plots(tmp_path):
    doc = run_table1(_tiny(), progress=False, log=lambda s: None)
    files = write_outputs(doc, tmp_path)
    names = {f.name for f in files}
    assert {"results.json", "table.md", "bars_blocks.png", "tradeoff.png", "latency_growth.png"} <= names
    for f in files:
        if f.suffix == ".png":
            assert f.read_bytes()[:4] == b"\x89PNG"
    res = json.loads((tmp_path / "results.json").read_text())
    s = res["summary"]["blocks"]
    for d in ("sparse", "dense"):
        g = s[d]["grounded"]
        assert g["cr_mean"] == 1.0 and g["csi"] == 1.0 and g["invalid_plans"] == 0 and g["complete_every_episode"]
        assert s[d]["reference"]["proved_optimal"] == 2
        assert g["path_length_mean"] >= s[d]["reference"]["path_length_mean"]
        assert s[d]["greedy"]["path_length_mean"] >= s[d]["reference"]["path_length_mean"]
        assert {"cr_std", "dr_mean", "dr_std", "latency_p50_s", "latency_p95_s", "path_length_std"} <= set(g)
        w = res["walk_vs_reference"]["blocks"][d]["grounded"]
        assert w["excess_mean"] >= 0 and w["reference_proved"] == 2
        pts = res["tradeoff"]["blocks"][d]
        assert [p["c2"] for p in pts] == [1.0, 100.0]
        assert pts[1]["dr"] <= pts[0]["dr"]  # a higher c2 never buys more duplicates
    assert res["operating_points"]["blocks"]["sparse"]["c2"] == 8.0
    assert res["operating_points"]["blocks"]["sparse"]["dr"] <= s["sparse"]["grounded"]["dr_mean"]
    assert [r["size"] for r in res["latency_growth"]] == [10, 12]
    hb = res["hub_bound"]["blocks"]["dense"]
    assert hb["episodes"] == 2 and 0 < hb["mean_bound_cr"][0] <= hb["mean_bound_cr"][1] <= 1.0
    rh = res["receding_horizon"]["blocks"]["sparse"]
    assert rh["cr_mean"] == 1.0 and rh["replans"] > 50
    table = (tmp_path / "table.md").read_text()
    assert "Skypilot (paper) | 91.98 ± 13.51" in table and "## Ours: `blocks` maps" in table
    assert "grounded (complete coverage) | 100.00 ± 0.00" in table
    assert "proved minimum" in table


def test_report_renders_paper_rows_without_our_extras():
    doc = {"config": {"episodes": 1, "seed": 0, "size": [10, 10], "densities": ["dense"], "operating_points": {}}, "summary": {}}
    md = render_table(doc)
    assert "| Skypilot (paper) | 84.76 ± 19.70 | 1.50 ± 5.88 | 59.33 ± 13.79 | 4.37 s |" in md
    assert "93.82 | 0.31 | 92.00 | 20.26 s" in md


def test_cli_bench_smoke(tmp_path, capsys):
    rc = cli.main(["bench", "table1", "--episodes", "1", "--seed", "3", "--out", str(tmp_path), "--quick",
                   "--no-reference", "--families", "scattered", "--densities", "medium", "--no-progress"])
    out = capsys.readouterr().out
    assert rc == 0 and "scattered medium grounded" in out and "CR 100.00" in out
    assert (tmp_path / "results.json").exists() and (tmp_path / "table.md").exists()


def test_cli_bench_rejects_unknown_family(tmp_path, capsys):
    rc = cli.main(["bench", "table1", "--out", str(tmp_path), "--families", "caves"])
    assert rc == 2 and "unknown map family 'caves'" in capsys.readouterr().err


@pytest.mark.slow
def test_full_table1_meets_the_acceptance(tmp_path):
    """The 50-episode run (make test-slow, ~15 min): complete coverage on every episode, walks
    near the proved minimum with DR within 1 pp of the reference walk's at the default effort,
    warm replans fast; an operating point beats the paper's Skypilot row wherever the ILP bound
    does not rule that out (scattered dense: it does)."""
    cfg = Table1Config.load(None)
    doc = run_table1(cfg, progress=False, log=lambda s: None)
    write_outputs(doc, tmp_path)
    excess = []
    for fam, by_d in doc["summary"].items():
        for d, s in by_d.items():
            assert s["grounded"]["complete_every_episode"] and s["grounded"]["csi"] == 1.0
            assert s["grounded"]["invalid_plans"] == 0
            w = doc["walk_vs_reference"][fam][d]
            assert w["grounded"]["reference_proved"] == cfg.episodes
            assert w["grounded-x5"]["excess_mean"] < 0.03
            assert w["grounded"]["dr_minus_reference_pp"] < 1.0  # DR within 1 pp of the reference walk's
            assert w["grounded-x5"]["dr_minus_reference_pp"] < 1.0
            excess.append(w["grounded"]["excess_mean"])
            assert doc["receding_horizon"][fam][d]["replan_p50_s"] < 0.005
    assert sum(excess) / len(excess) < 0.03
    for fam, by_d in doc["operating_points"].items():
        for d, op in by_d.items():
            assert op["beats_paper"] == ((fam, d) != ("scattered", "dense")), (fam, d, op)
    hb = doc["hub_bound"]["scattered"]["dense"]
    assert not hb["paper_cr_possible"] and hb["max_cr_at_paper_dr"] < hb["paper_cr"]
