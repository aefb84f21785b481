"""Table I's operating points by a DR budget, on any seed: ``grounded`` with ``dr_budget`` = the
paper's DR, beside the paper's row, the ILP bound and the tuned ``c2`` rows.

Two ways to hold the paper's DR (a mean over 50 episodes):

* ``grounded@dr``: every mission on its own within the budget (DR_i <= B for every episode i):
  the stricter guarantee, and the one a single drone's operator sets.
* ``grounded@dr-shared``: the 50 missions, flown one after another, share one budget: mission
  i may use what the earlier ones left and what up to ``borrow`` later ones would get,
  ``B (i + 1 + borrow) - sum_{j < i} DR_j`` (at most ``shared_cap`` x B, never beyond the run's
  B n), so the mean DR over the run is within B by construction: a later mission can always fly
  a revisit-free walk (DR 0). Causal: a mission never sees the maps still to come. This is the figure the paper's mean DR and the
  ILP bound's mean-DR linear programme speak of. Spending a carried budget on a poor trade
  (one more cell for one more revisited cell) would starve the next map, so each mission also
  prices DR (``c2``) and the price paces the spending (budget pacing, online dual ascent):
  after each mission ``c2 *= exp(price_step (DR_i - B) / B)``, from ``price_start``. The price
  only decides where the budget goes; the limit alone guarantees the mean.

Both use a fixed search effort (``search_nodes`` kernel nodes per plan), so the rows are
reproducible on any machine; plans the wall-clock cap cut are counted (``capped``).
``run_seeds`` runs only these rows (and the ``c2`` rows) for several seeds and reports each
seed and the worst; ``render_seeds`` is its table.md.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bench import paper
from skypilot.bench.config import REPO, BudgetSettings, Table1Config, operating_point
from skypilot.bench.episode import episode_map, run_one, summarise
from skypilot.bench.hub_bounds import bound_lp

ROWS = ("grounded@op", "grounded@dr", "grounded@dr-shared")


def timed_run(name: str, params: dict[str, Any], grid: Any, start: Any) -> dict[str, Any]:
    """``run_one`` plus its CPU seconds (``cpu_s``: plan and scoring, this process): on the
    shared 2-core machine the wall-clock latency grows with the load, the CPU time much less."""
    t = time.process_time()
    r = run_one(name, params, grid, start)
    r["cpu_s"] = time.process_time() - t
    return r


def budget_records(maps: Sequence[tuple[Any, Any]], budget: float, st: BudgetSettings) -> dict[str, list[dict[str, Any]]]:
    """Per-mission and shared-budget records for one family and density (maps in episode order)."""
    own = []
    shared = []
    spent = 0.0
    price = st.price_start
    for i, (grid, start) in enumerate(maps):
        r = timed_run("grounded", {"dr_budget": budget, "search_nodes": st.search_nodes}, grid, start)
        r["budget"] = budget
        own.append(r)
        ahead = min(st.borrow, len(maps) - i - 1)  # never beyond the run: its mean stays within the budget
        allowance = min(st.shared_cap * budget, max(0.0, budget * (i + 1 + ahead) - spent))
        r = timed_run("grounded", {"dr_budget": allowance, "c2": price, "search_nodes": st.search_nodes}, grid, start)
        r["budget"], r["price"] = allowance, price
        spent += r["dr"]
        if budget > 0:
            price = min(max(price * math.exp(st.price_step * (r["dr"] - budget) / budget), 1e-3), 1e3)
        shared.append(r)
    return {"grounded@dr": own, "grounded@dr-shared": shared}


def point(s: dict[str, Any], recs: list[dict[str, Any]], density: str) -> dict[str, Any]:
    """One operating point against the paper's row (CR above and DR at most the paper's)."""
    p = paper.TABLE1[paper.SKYPILOT][density]
    within = all(r["dr"] <= r.get("budget", 1.0) + 1e-12 for r in recs)
    return {
        "cr": s["cr_mean"], "dr": s["dr_mean"], "latency_p50_s": s["latency_p50_s"], "latency_p95_s": s["latency_p95_s"],
        "cpu_p50_s": float(np.percentile([r["cpu_s"] for r in recs], 50)) if all("cpu_s" in r for r in recs) else None,
        "invalid_plans": s["invalid_plans"], "capped": sum(1 for r in recs if r.get("capped")),
        "every_plan_within_its_budget": within,
        "paper_cr": p[0] / 100, "paper_dr": p[2] / 100,
        "beats_paper": bool(s["cr_mean"] * 100 > p[0] and s["dr_mean"] * 100 <= p[2] + 1e-9),
    }


def run_seed(cfg: Table1Config, seed: int, log: Callable[[str], None] = print, bounds: dict[str, Any] | None = None) -> dict[str, Any]:
    """The operating-point rows of one seed: c2 (config), DR budget per mission, shared."""
    st = BudgetSettings.of(cfg)
    out: dict[str, Any] = {}
    for f in cfg.families:
        for d in cfg.densities:
            maps = [episode_map(f, d, e, seed, cfg.size) for e in range(cfg.episodes)]
            budget = paper.TABLE1[paper.SKYPILOT][d][2] / 100
            recs = budget_records(maps, budget, st)
            op = operating_point(cfg.operating_points, f, d)
            if op:
                recs["grounded@op"] = [timed_run("grounded", {"c1": float(op.get("c1", 1.0)), "c2": float(op["c2"])}, g, s) for g, s in maps]
            cell: dict[str, Any] = {}
            for name in ROWS:
                if name in recs:
                    cell[name] = point(summarise(recs[name]), recs[name], d)
            if op:
                cell["grounded@op"]["c2"] = float(op["c2"])
            hb = (bounds or {}).get(f, {}).get(d)
            if hb:
                cell["hub_bound"] = hb
            out.setdefault(f, {})[d] = cell
            msg = "  ".join(f"{n} {100 * c['cr']:.2f} / {100 * c['dr']:.2f}" for n, c in cell.items() if n in ROWS)
            log(f"seed {seed} {f:9s} {d:6s} {msg}")
    return out


def cached_bounds(cfg: Table1Config, seed: int, caches: Sequence[str | Path]) -> dict[str, Any]:
    """The ILP bound at the paper's DR per family and density, from cached per-map results
    only (the ILPs take ~10 s a map: ``hub_bounds`` computes and caches them)."""
    hb = cfg.hub_bound or {}
    kmax = int(hb.get("max_hubs", 2))
    loose = not bool(hb.get("strict_start", True))
    cache: dict[str, Any] = {}
    for c in caches:
        p = Path(c)
        if not p.is_absolute():
            p = REPO / p
        if p.exists():
            cache.update(json.loads(p.read_text()))
    out: dict[str, Any] = {}
    for f in cfg.families:
        for d in cfg.densities:
            keys = [f"{f}/{d}/{e}/seed{seed}/{cfg.size[0]}x{cfg.size[1]}/k{kmax}" + ("/loose" if loose else "") for e in range(cfg.episodes)]
            if all(k in cache for k in keys):
                out.setdefault(f, {})[d] = bound_lp([cache[k] for k in keys], d, kmax)
    return out


def run_seeds(cfg: Table1Config, seeds: Sequence[int], log: Callable[[str], None] = print) -> dict[str, Any]:
    """``run_seed`` for every seed, with the cached ILP bounds, and the worst seed per row."""
    caches = list((cfg.dr_budget or {}).get("bound_caches", []))
    if cfg.hub_bound.get("cache"):
        caches.append(cfg.hub_bound["cache"])
    per_seed = {str(s): run_seed(cfg, s, log, cached_bounds(cfg, s, caches)) for s in seeds}
    worst: dict[str, Any] = {}
    for f in cfg.families:
        for d in cfg.densities:
            for name in ROWS:
                pts = [(s, per_seed[str(s)][f][d][name]) for s in seeds if name in per_seed[str(s)][f][d]]
                if not pts:
                    continue
                # the worst seed: the one that misses the paper, else the thinnest CR margin
                s, w = min(pts, key=lambda sp: (sp[1]["beats_paper"], sp[1]["cr"] - sp[1]["paper_cr"]))
                worst.setdefault(f, {}).setdefault(d, {})[name] = {"seed": s, "cr": w["cr"], "dr": w["dr"], "beats_paper": w["beats_paper"],
                                                                   "beats_on_every_seed": all(p["beats_paper"] for _, p in pts),
                                                                   "max_dr": max(p["dr"] for _, p in pts), "min_cr": min(p["cr"] for _, p in pts),
                                                                   "latency_p50_max_s": max(p["latency_p50_s"] for _, p in pts),
                                                                   "cpu_p50_max_s": max((p.get("cpu_p50_s") or 0.0) for _, p in pts),
                                                                   "invalid_plans": sum(p["invalid_plans"] for _, p in pts)}
    return {"config": {"episodes": cfg.episodes, "size": list(cfg.size), "families": list(cfg.families), "densities": list(cfg.densities),
                       "seeds": list(seeds), **asdict(BudgetSettings.of(cfg)), "operating_points": cfg.operating_points},
            "seeds": per_seed, "worst": worst}


LABELS = {
    "grounded@op": "grounded, c2 (tuned on seeds 1000 + 2000)",
    "grounded@dr": "grounded @ DR <= paper's DR, every mission",
    "grounded@dr-shared": "grounded @ mean DR <= paper's DR (budget shared by the run's missions)",
}


def _cell(c: dict[str, Any]) -> str:
    txt = f"{100 * c['cr']:.2f} / {100 * c['dr']:.2f}"
    return f"**{txt}**" if c["beats_paper"] else txt


def render_seeds(doc: dict[str, Any]) -> str:
    """table.md of a multi-seed run: per family, a row per (planner row, seed) and the worst."""
    cfg = doc["config"]
    dens = [d for d in paper.DENSITY_ORDER if d in cfg["densities"]]
    seeds = [str(s) for s in cfg["seeds"]]
    sky = paper.TABLE1[paper.SKYPILOT]
    out = ["# Table I operating points by a DR budget, per seed", "",
           f"{cfg['episodes']} episodes per family and density and seed, {cfg['size'][0]} x {cfg['size'][1]} cells; CR / DR in %, "
           "mean over episodes. **Bold**: CR above and DR at most the paper's Skypilot row. DR budget = the paper's DR "
           f"({', '.join(f'{d} {sky[d][2]:.2f}' for d in dens)} %). Fixed search effort: {cfg['search_nodes']:,} kernel nodes per plan "
           f"(reproducible); shared budget: a mission may use what earlier ones left and up to {cfg['borrow']} later missions' budgets, "
           f"at most {cfg['shared_cap']:g} x B per mission (the run's mean DR within B by construction), "
           f"DR priced by pacing (c2 from {cfg['price_start']:g}, gain {cfg['price_step']:g}).", "",
           "| row | seed | " + " | ".join(dens) + " |", "|---|---|" + "---|" * len(dens),
           "| paper, Skypilot (fine-tuned Qwen3-4B) | - | " + " | ".join(f"{sky[d][0]:.2f} / {sky[d][2]:.2f}" for d in dens) + " |"]
    for fam in cfg["families"]:
        out += ["", f"## `{fam}` maps", "", "| row | seed | " + " | ".join(dens) + " | p50 plan time, wall (CPU) |", "|---|---|" + "---|" * (len(dens) + 1)]
        for name in ROWS:
            for s in seeds:
                by_d = doc["seeds"][s][fam]
                if not any(name in by_d[d] for d in dens):
                    continue
                cells = [_cell(by_d[d][name]) if name in by_d[d] else "-" for d in dens]
                lat = " / ".join(f"{1e3 * by_d[d][name]['latency_p50_s']:.0f}" for d in dens if name in by_d[d])
                cpu = [by_d[d][name].get("cpu_p50_s") for d in dens if name in by_d[d]]
                if all(c is not None for c in cpu):
                    lat += " (CPU " + " / ".join(f"{1e3 * c:.0f}" for c in cpu) + ")"
                out.append(f"| {LABELS[name]} | {s} | " + " | ".join(cells) + f" | {lat} ms |")
            w = doc["worst"].get(fam, {})
            if any(name in w.get(d, {}) for d in dens):
                cells = [(_cell(w[d][name]) + f" (seed {w[d][name]['seed']})") if name in w.get(d, {}) else "-" for d in dens]
                out.append(f"| {LABELS[name]}: **worst seed** | all | " + " | ".join(cells) + " | |")
        bounds = [(s, doc["seeds"][s][fam][d]["hub_bound"], d) for s in seeds for d in dens if "hub_bound" in doc["seeds"][s][fam][d]]
        if bounds:
            out += ["", f"ILP upper bound on the mean CR any walk reaches at mean DR <= the paper's DR (`{fam}`; cached per-map ILPs, "
                    "see `skypilot.bench.hub_bounds.hub_bounds`):", "", "| seed | density | mean bound CR, k = 0 / 1 / 2 | max mean CR at DR <= paper | "
                    "shared-budget row | share of the gap from the c2 row to the bound closed |", "|---|---|---|---|---|---|"]
            for s, h, d in bounds:
                cell = doc["seeds"][s][fam][d]
                sh = cell.get("grounded@dr-shared")
                op = cell.get("grounded@op")
                gap = "-"
                if sh and op and h["max_cr_at_paper_dr"] > op["cr"]:
                    gap = f"{100 * (sh['cr'] - op['cr']) / (h['max_cr_at_paper_dr'] - op['cr']):.0f} %"
                out.append(f"| {s} | {d} | " + " / ".join(f"{100 * b:.1f}" for b in h["mean_bound_cr"]) + f" | {100 * h['max_cr_at_paper_dr']:.2f} | "
                           + (f"{100 * sh['cr']:.2f} / {100 * sh['dr']:.2f}" if sh else "-") + f" | {gap} |")
    out += ["", "## Checks", "", "| family | density | row | beats the paper on every seed | max DR | min CR | p50 plan time (worst seed) | p50 CPU time (worst seed) | invalid plans |",
            "|---|---|---|---|---|---|---|---|---|"]
    for fam, by_d in doc["worst"].items():
        for d in dens:
            for name, w in by_d.get(d, {}).items():
                out.append(f"| {fam} | {d} | {name} | {'yes' if w['beats_on_every_seed'] else 'no'} | {100 * w['max_dr']:.2f} | {100 * w['min_cr']:.2f} | "
                           f"{1e3 * w['latency_p50_max_s']:.0f} ms | {1e3 * w.get('cpu_p50_max_s', 0.0):.0f} ms | {w['invalid_plans']} |")
    out.append("")
    return "\n".join(out)


def write_seeds(doc: dict[str, Any], out: str | Path) -> list[Path]:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    p = out / "results.json"
    p.write_text(json.dumps(doc, indent=1, default=lambda o: o.item() if isinstance(o, np.generic) else str(o)) + "\n")
    t = out / "table.md"
    t.write_text(render_seeds(doc))
    return [p, t]


__all__ = ["ROWS", "BudgetSettings", "budget_records", "cached_bounds", "render_seeds", "run_seed", "run_seeds", "write_seeds"]
