"""The benchmarks' configuration, in one place: Table I's run (:class:`Table1Config`, read from
config/bench/table1.yaml), its c2 operating points (:func:`operating_point`) and the DR-budget
rows' settings (:class:`BudgetSettings`), and the LLM ablation's run (:class:`LLMBenchConfig`,
config/bench/llm.yaml), and the instruction, fleet and large-field benches' settings. The
harnesses, the bound and the reports read them here, so none of them imports another for its
configuration.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from skypilot import resources
from skypilot.bench.llm_rows import ROWS
from skypilot.errors import RefusedInputError
from skypilot.grid import DENSITIES, FAMILIES

DEFAULT_CONFIG = resources.path("config/bench/table1.yaml")  # package data: a wheel install has it too
LLM_BENCH_CONFIG = resources.path("config/bench/llm.yaml")  # skypilot bench llm
REPO = Path(__file__).resolve().parents[3]  # a checkout's root: the configs' relative cache paths resolve here
DEFAULT_NODES = 40_000  # kernel nodes per plan: about 0.1-0.15 s on 10 x 10 here


@dataclass
class Table1Config:
    episodes: int = 50
    seed: int = 0
    size: tuple[int, int] = (10, 10)
    families: tuple[str, ...] = ("blocks", "scattered")
    densities: tuple[str, ...] = ("sparse", "medium", "dense")
    planners: dict[str, dict[str, Any]] = field(default_factory=lambda: {"grounded": {}, "lawnmower": {}, "greedy": {}, "reference": {"time_limit_s": 60}})
    operating_points: dict[str, dict[str, float]] = field(default_factory=dict)
    tradeoff_c2: tuple[float, ...] = (0.5, 1, 2, 4, 8, 16, 100)
    rh_episodes: int = 10
    rh_horizon: int = 1
    growth_sizes: tuple[int, ...] = (10, 16, 24, 32, 48, 64)
    growth_episodes: int = 3
    growth_family: str = "blocks"
    growth_density: str = "medium"
    jobs: int = 1  # worker processes for the reference solver only (latency is timed serially)
    reference_cache: str | None = None  # JSON file of reference results by episode (reruns skip solved maps)
    hub_bound: dict[str, Any] = field(default_factory=dict)  # ILP bound on CR at few revisited cells (see hub_bounds)
    dr_budget: dict[str, Any] = field(default_factory=dict)  # DR-budget operating points (table1_budget); {} = off

    @classmethod
    def load(cls, path: str | Path | None = None, **overrides: Any) -> Table1Config:
        doc: dict[str, Any] = {}
        p = Path(path) if path else DEFAULT_CONFIG
        if path or p.exists():
            if not p.exists():
                raise FileNotFoundError(f"bench config not found: {p}")
            doc = yaml.safe_load(p.read_text()) or {}
        rh = doc.pop("receding_horizon", {}) or {}
        growth = doc.pop("latency_growth", {}) or {}
        cfg = cls(
            episodes=int(doc.get("episodes", 50)),
            seed=int(doc.get("seed", 0)),
            size=tuple(doc.get("size", (10, 10))),
            families=tuple(doc.get("families", ("blocks", "scattered"))),
            densities=tuple(doc.get("densities", ("sparse", "medium", "dense"))),
            planners=dict(doc.get("planners") or {"grounded": {}, "lawnmower": {}, "greedy": {}, "reference": {}}),
            operating_points=dict(doc.get("operating_points") or {}),
            hub_bound=dict(doc.get("hub_bound") or {}),
            dr_budget=dict(doc.get("dr_budget") or {}),
            tradeoff_c2=tuple(float(c) for c in doc.get("tradeoff_c2", (0.5, 1, 2, 4, 8, 16, 100))),
            rh_episodes=int(rh.get("episodes", 10)),
            rh_horizon=int(rh.get("horizon", 1)),
            growth_sizes=tuple(int(s) for s in growth.get("sizes", (10, 16, 24, 32, 48, 64))),
            growth_episodes=int(growth.get("episodes", 3)),
            growth_family=str(growth.get("family", "blocks")),
            growth_density=str(growth.get("density", "medium")),
        )
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        if cfg.episodes < 1:
            raise RefusedInputError(f"--episodes must be at least 1, got {cfg.episodes}")
        return cfg


def operating_point(ops: dict[str, Any], family: str, density: str) -> dict[str, float] | None:
    """The (c1, c2) of one family and density: ``ops`` is {density: point} (all families) or
    {family: {density: point}} (per family)."""
    fam = ops.get(family)
    if isinstance(fam, dict) and density in fam:
        return fam[density]
    p = ops.get(density)
    return p if isinstance(p, dict) and "c2" in p else None


@dataclass(frozen=True)
class BudgetSettings:
    search_nodes: int = DEFAULT_NODES  # fixed search effort per plan (kernel nodes)
    shared_cap: float = 8.0  # shared budget: one mission may use at most this x B
    price_start: float = 2.0  # shared budget: the first mission's c2
    price_step: float = 0.3  # shared budget: pacing gain (0 = a fixed price)
    borrow: int = 8  # shared budget: missions' budgets a mission may draw on ahead (later ones can fly DR 0)

    @classmethod
    def of(cls, cfg: Table1Config) -> BudgetSettings:
        """From the config's ``dr_budget`` section, checked."""
        sec = cfg.dr_budget or {}
        out = cls(int(sec.get("search_nodes", DEFAULT_NODES)), float(sec.get("shared_cap", 8.0)),
                  float(sec.get("price_start", 2.0)), float(sec.get("price_step", 0.3)), int(sec.get("borrow", 8)))
        if out.search_nodes < 1:
            raise RefusedInputError(f"dr_budget.search_nodes must be at least 1, got {out.search_nodes}")
        if not out.shared_cap >= 1.0:
            raise RefusedInputError(f"dr_budget.shared_cap must be at least 1 (x the budget), got {out.shared_cap}")
        if out.borrow < 0:
            raise RefusedInputError(f"dr_budget.borrow must be at least 0 missions, got {out.borrow}")
        if not (0.0 <= out.price_start < 1e6 and 0.0 <= out.price_step <= 10.0):
            raise RefusedInputError(f"dr_budget.price_start / price_step out of range: {out.price_start}, {out.price_step}")
        return out



@dataclass
class LLMBenchConfig:
    episodes: int = 50
    seed: int = 0
    size: tuple[int, int] = (10, 10)
    families: tuple[str, ...] = ("blocks", "scattered")
    densities: tuple[str, ...] = ("sparse", "medium", "dense")
    model: str | None = "models/skypilot-tiny"
    lora_model: str | None = None
    untrained_seed: int = 0
    moves_per_cell: float = 3.0
    revisit_penalty: float = 2.0  # the "trained, revisit penalty" row's soft bias (logits)
    threads: int = 1
    mcts_episodes: int = 5
    mcts_rollouts: int = 8
    mcts_temperature: float = 0.7
    reference_cache: str | None = "bench/results/table1-seed0/reference_cache.json"
    # the grounded row's search: a fixed effort (kernel nodes per plan: same walks on any
    # machine), or None for the planner's own time budget (8 ms on 10 x 10), as in the committed runs
    grounded_search_nodes: int | None = None
    costs: dict[str, Any] = field(default_factory=dict)
    rows: tuple[str, ...] = ROWS

    @classmethod
    def load(cls, path: str | Path | None = None, **overrides: Any) -> LLMBenchConfig:
        p = Path(path) if path else LLM_BENCH_CONFIG
        if path and not p.exists():
            raise FileNotFoundError(f"bench config not found: {p}")
        doc = (yaml.safe_load(p.read_text()) or {}) if p.exists() else {}
        if not isinstance(doc, dict):
            raise RefusedInputError(f"{p}: not a bench config (a mapping)")
        known = set(cls.__dataclass_fields__)
        bad = set(doc) - known
        if bad:
            raise RefusedInputError(f"{p}: unknown keys {sorted(bad)}")
        for k in ("size", "families", "densities", "rows"):
            if k in doc:
                doc[k] = tuple(doc[k])
        cfg = cls(**doc)
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        if cfg.episodes < 1:
            raise RefusedInputError(f"--episodes must be at least 1, got {cfg.episodes}")
        n = cfg.grounded_search_nodes
        if n is not None and (isinstance(n, bool) or not isinstance(n, int) or n < 1):
            raise RefusedInputError(f"grounded_search_nodes must be a positive integer or null, got {n!r}")
        return cfg


@dataclass
class InstructionBenchConfig:
    episodes: int = 20  # per family and density (one instruction each)
    seed: int = 0
    size: tuple[int, int] = (10, 10)
    families: tuple[str, ...] = ("blocks", "scattered")
    densities: tuple[str, ...] = ("sparse", "medium", "dense")
    planners: dict[str, dict[str, Any]] = field(default_factory=lambda: {"mission": {}, "grounded": {}})
    receding_horizon: bool = True  # also fly the mission planner one cell per plan ("mission/rh")
    c1: float = 1.0
    c2: float = 1.0
    c3: float = 1.0

    def __post_init__(self) -> None:
        if self.episodes < 1:
            raise RefusedInputError(f"--episodes must be at least 1, got {self.episodes}")
        for label, got, known in (("map family", self.families, FAMILIES), ("density", self.densities, DENSITIES)):
            bad = [g for g in got if g not in known]
            if bad or not got:
                raise RefusedInputError(f"unknown {label} {bad[0] if bad else '(none given)'!r}; known: {', '.join(known)}")


@dataclass(frozen=True)
class FleetBenchConfig:
    drones: tuple[int, ...] = (1, 2, 3, 4)
    table1_episodes: int = 5  # Table I maps per family and density
    sizes: tuple[int, ...] = (32, 64)
    fractions: tuple[float, ...] = (0.15, 0.30)
    families: tuple[str, ...] = FAMILIES
    episodes: int = 3  # large fields per size, family and fraction
    seed: int = 0


@dataclass
class ScaleConfig:
    sizes: tuple[int, ...] = (10, 32, 64, 100, 200)
    families: tuple[str, ...] = ("blocks", "scattered")
    fractions: tuple[float, ...] = (0.15, 0.30)
    episodes: int = 3  # fields per size, family and fraction
    seed: int = 0
    lkh: bool = True  # LKH-3 beside ours where elkai is installed
    lkh_time_limit_s: float = 1.0
    lkh_max_cells: int = 9_000  # free cells beyond which LKH is not run (its closure is n^2)
    lkh_cache: str | None = None  # JSON of LKH results by map key
    lkh_cache_only: bool = False  # use cached LKH results only (no new LKH runs)
    warm_steps: int = 20  # receding-horizon replans measured per field (sizes >= warm_min_size)
    warm_min_size: int = 32
    planner: dict[str, Any] = field(default_factory=dict)  # GroundedPlanner fields


__all__ = ["DEFAULT_CONFIG", "DEFAULT_NODES", "LLM_BENCH_CONFIG", "REPO", "BudgetSettings", "FleetBenchConfig",
           "InstructionBenchConfig", "LLMBenchConfig", "ScaleConfig", "Table1Config", "operating_point"]
