"""bench table1's plan digests: two runs made the same plans iff their digests are equal."""

from __future__ import annotations

from skypilot.bench.config import Table1Config
from skypilot.bench.episode import digest_of, episode_map, plan_digest, run_one
from skypilot.bench.table1 import run_table1


def _tiny() -> Table1Config:
    cfg = Table1Config.load(None, episodes=2, seed=11)
    cfg.families, cfg.densities = ("blocks",), ("dense",)
    cfg.planners = {"grounded": {}, "greedy": {}}
    cfg.tradeoff_c2 = (2.0,)
    cfg.operating_points, cfg.hub_bound, cfg.dr_budget = {}, {}, {}
    cfg.rh_episodes, cfg.growth_sizes, cfg.growth_episodes = 1, (10,), 1
    return cfg


def test_a_plan_digest_names_its_start_and_cells():
    d = plan_digest((0, 0), [(1, 0), (1, 1)])
    assert d == plan_digest((0, 0), [(1, 0), (1, 1)]) and len(d) == 16
    assert d != plan_digest((0, 0), [(1, 0)]) and d != plan_digest((1, 0), [(1, 0), (1, 1)])
    assert digest_of(["a", "b"]) != digest_of(["b", "a"])
    grid, start = episode_map("scattered", "medium", 0, 11, (10, 10))
    rec = run_one("grounded", {}, grid, start)
    assert rec["plan_sha"] == run_one("grounded", {}, grid, start)["plan_sha"] and "capped" not in rec


def test_two_runs_of_the_default_planners_have_one_digest_per_section():
    a = run_table1(_tiny(), progress=False, log=lambda s: None)
    b = run_table1(_tiny(), progress=False, log=lambda s: None)
    assert set(a["plans_sha"]) == {"table", "tradeoff", "receding_horizon", "latency_growth", "all"}
    assert a["plans_sha"] == b["plans_sha"]
    row = a["summary"]["blocks"]["dense"]["grounded"]
    assert row["capped_plans"] == 0 and row["plans_sha"] != a["summary"]["blocks"]["dense"]["greedy"]["plans_sha"]
    assert a["tradeoff"]["blocks"]["dense"][0]["plans_sha"]
    other = _tiny()
    other.seed = 12  # other maps, other plans
    assert run_table1(other, progress=False, log=lambda s: None)["plans_sha"]["table"] != a["plans_sha"]["table"]
