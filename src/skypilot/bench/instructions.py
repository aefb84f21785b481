"""Instruction following as a benchmark: what obedience costs, in E, CR and DR.

One episode = one Table I map (same seeds as ``skypilot bench table1``) and one seeded
operator instruction (``skypilot.instruction.instruction_set``: complete coverage, careful
search of a quadrant, rapid traversal, no-fly cells, quadrant-by-quadrant sub-tasks). The
same instruction list is used for every family and density, so rows differ by the maps only.
Each planner makes one full plan from the episode's start (moved to the nearest cell outside
the no-fly zone if it lies inside one); the flown points are ``Plan.extras["waypoints"]``
when the planner gives them (the mission planner's sub-cell sweeps), else the cell centres.

Measured per episode: E(s, I) overall and per directive kind (``compliance``), the order term,
CR and DR of the cell walk (``evaluate_trajectory``), the paper's score
``Q = c1 CR - c2 DR + c3 E``, flight length (polyline length of the points, in cells), latency,
validity (``validate_plan`` with the spec's no-fly cells). ``mission/rh`` flies the mission
planner in the receding-horizon loop (one cell per plan; latency = replans).

Note on CR: CR counts every free cell, but ``rapid`` / ``skip`` cells need not be covered, so
an obedient plan can have CR < 100 %; that gap is part of what the table shows.
"""

from __future__ import annotations

import json
import math
import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bench.config import InstructionBenchConfig
from skypilot.bench.episode import episode_map
from skypilot.compliance import compliance
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.instruction import instruction_set, parse_instruction
from skypilot.mission import DirectiveKind, MissionSpec
from skypilot.planners import Planner, make_planner, run_receding_horizon
from skypilot.planners.closure import clear_cache
from skypilot.progress import progress as progress_bar

KINDS = ("cover", "focus", "rapid", "skip", "avoid")
RH = "mission/rh"
LABELS = {
    "mission": "mission (spec-aware)",
    RH: "mission, receding horizon",
    "grounded": "grounded (ignores all but avoid)",
    "lawnmower": "lawnmower",
    "greedy": "greedy",
}


def make_bench_planner(name: str, params: dict[str, Any]) -> Planner:
    """The planner a bench row names, built where every planner is (``make_planner``)."""
    return make_planner(name, **params)


def safe_start(grid: GridMap, start: Cell, avoid: frozenset[Cell]) -> Cell:
    """``start``, or the nearest free cell outside ``avoid`` (the drone cannot start in a
    no-fly cell; BFS order, so deterministic)."""
    if start not in avoid:
        return start
    seen = {start}
    queue = [start]
    for c in queue:
        for n in grid.neighbours(c):
            if n not in seen:
                if n not in avoid:
                    return n
                seen.add(n)
                queue.append(n)
    raise RefusedInputError("every reachable cell is a no-fly cell")


def instruction_form(spec: MissionSpec) -> str:
    """A short label of what was asked: kinds in flying order, '>' where order was given."""
    tasks = spec.directives_in_order()
    ordered = any(d.order is not None for d in tasks)
    parts = [d.kind.value for d in tasks] + [d.kind.value for d in spec.of_kind(DirectiveKind.AVOID)]
    parts += [d.kind.value for d in spec.of_kind(DirectiveKind.SKIP)]
    return (">" if ordered else "+").join(parts) or "cover"


def flight_length(points: Sequence[Sequence[float]]) -> float:
    return float(sum(math.dist(a, b) for a, b in zip(points, points[1:])))


def _score_episode(spec: MissionSpec, grid: GridMap, start: Cell, cells: list[Cell], points: list, latency: float,
                   cfg: InstructionBenchConfig) -> dict[str, Any]:
    rep = compliance(spec, points, grid)
    m = evaluate_trajectory(grid, [start, *cells])
    return {
        "e": rep.overall,
        "by_kind": rep.by_kind(),
        "order": rep.order,
        "violations": list(rep.violations),
        "cr": m.coverage_rate,
        "dr": m.duplicate_rate,
        "q": cfg.c1 * m.coverage_rate - cfg.c2 * m.duplicate_rate + cfg.c3 * rep.overall,
        "moves": m.path_length,
        "flight_length": flight_length(points),
        "latency_s": latency,
        "valid": not validate_plan(grid, start, cells, spec.avoid_cells()),
    }


def run_episode(name: str, params: dict[str, Any], spec: MissionSpec, grid: GridMap, start: Cell,
                cfg: InstructionBenchConfig) -> dict[str, Any]:
    """One planner on one episode: a full plan, cold caches (honest latency)."""
    clear_cache()
    planner = make_bench_planner(name, params)
    t0 = time.perf_counter()
    plan = planner.plan(grid, None, start, spec=spec)
    wall = time.perf_counter() - t0
    pts = plan.extras.get("waypoints") or [(float(c[0]), float(c[1])) for c in [start, *plan.cells]]
    return _score_episode(spec, grid, start, list(plan.cells), list(pts), wall, cfg)


def run_episode_rh(params: dict[str, Any], spec: MissionSpec, grid: GridMap, start: Cell,
                   cfg: InstructionBenchConfig) -> dict[str, Any]:
    """The mission planner flown one cell per plan; the flown points are the start's points of
    the first plan, then each plan's points for its first cell."""
    clear_cache()
    planner = make_planner("mission", **params)
    pts: list = []
    lat: list[float] = []

    def on_plan(p: Any) -> None:
        wp, idx = p.extras["waypoints"], p.extras["waypoint_index"]
        if not pts:
            pts.extend(wp[: idx[1]] if len(idx) > 1 else wp)
        if len(idx) > 1:
            pts.extend(wp[idx[1]: idx[2]] if len(idx) > 2 else wp[idx[1]:])
        lat.append(p.latency_s)

    traj = run_receding_horizon(planner, grid, start, coverage=CoverageState.empty(grid), spec=spec, horizon=1, on_plan=on_plan)
    rec = _score_episode(spec, grid, start, traj[1:], pts, float(np.percentile(lat[1:] or lat, 50)), cfg)
    rec["first_plan_s"] = lat[0]
    rec["replans"] = len(lat) - 1
    return rec


def _mean(v: list[float]) -> float | None:
    return statistics.fmean(v) if v else None


def summarise(recs: list[dict[str, Any]]) -> dict[str, Any]:
    """Means over episodes; a kind's E is over the episodes that asked for it (n alongside)."""
    lat = np.array([r["latency_s"] for r in recs])
    kinds = {}
    for k in KINDS:
        v = [r["by_kind"][k] for r in recs if k in r["by_kind"]]
        kinds[k] = {"mean": _mean(v), "n": len(v)}
    orders = [r["order"] for r in recs if r["order"] is not None]
    return {
        "episodes": len(recs),
        "e_mean": statistics.fmean(r["e"] for r in recs),
        "e_min": min(r["e"] for r in recs),
        "e_by_kind": kinds,
        "e_order": {"mean": _mean(orders), "n": len(orders)},
        "cr_mean": statistics.fmean(r["cr"] for r in recs),
        "dr_mean": statistics.fmean(r["dr"] for r in recs),
        "q_mean": statistics.fmean(r["q"] for r in recs),
        "moves_mean": statistics.fmean(r["moves"] for r in recs),
        "flight_length_mean": statistics.fmean(r["flight_length"] for r in recs),
        "latency_p50_s": float(np.percentile(lat, 50)),
        "latency_p95_s": float(np.percentile(lat, 95)),
        "invalid_plans": sum(0 if r["valid"] else 1 for r in recs),
        "avoid_violations": sum(1 for r in recs if r["violations"]),
    }


def run_instruction_bench(cfg: InstructionBenchConfig, progress: bool = False,
                          log: Callable[[str], None] = print) -> dict[str, Any]:
    """Run every planner on every episode; returns the results document (``write_outputs``)."""

    texts = instruction_set(cfg.seed, cfg.episodes, cfg.size[0], cfg.size[1])
    names = list(cfg.planners) + ([RH] if cfg.receding_horizon else [])
    groups = [(f, d) for f in cfg.families for d in cfg.densities]
    bar = progress_bar(total=len(groups) * cfg.episodes * len(names), desc="instructions", unit="plan", disable=not progress)
    records: dict[str, list[dict[str, Any]]] = {n: [] for n in names}
    for f, d in groups:
        for e, text in enumerate(texts):
            grid, start = episode_map(f, d, e, cfg.seed, cfg.size)
            spec = parse_instruction(text, grid.width, grid.height)
            start = safe_start(grid, start, spec.avoid_cells())
            tag = {"family": f, "density": d, "episode": e, "text": text, "form": instruction_form(spec)}
            for n in names:
                if n == RH:
                    rec = run_episode_rh(cfg.planners.get("mission", {}), spec, grid, start, cfg)
                else:
                    rec = run_episode(n, cfg.planners[n], spec, grid, start, cfg)
                records[n].append({**tag, **rec})
                bar.update(1)
    bar.close()

    def group(pred: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
        return {n: summarise([r for r in records[n] if pred(r)]) for n in names}

    summary: dict[str, Any] = {"all": group(lambda r: True)}
    for f, d in groups:
        summary[f"{f}/{d}"] = group(lambda r, f=f, d=d: r["family"] == f and r["density"] == d)  # type: ignore[misc]  # a default-bound lambda
    forms = sorted({r["form"] for r in records[names[0]]})
    by_form = {form: group(lambda r, form=form: r["form"] == form) for form in forms}  # type: ignore[misc]  # a default-bound lambda
    return {
        "config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.__dict__.items()},
        "instructions": texts,
        "summary": summary,
        "by_form": by_form,
        "records": records,
    }


def _f(v: float | None, pct: bool = False) -> str:
    if v is None:
        return "-"
    return f"{100 * v:.1f}" if pct else f"{v:.3f}"


def render_instruction_table(doc: dict[str, Any]) -> str:
    """Markdown: mean E per directive kind, overall E, order, CR, DR, Q per planner."""
    cfg = doc["config"]
    out = [
        "# Instruction following: what obedience costs",
        "",
        f"{cfg['episodes']} seeded instructions (seed {cfg['seed']}) on each of "
        f"{', '.join(cfg['families'])} x {', '.join(cfg['densities'])} maps ({cfg['size'][0]} x {cfg['size'][1]}). "
        "E(s, I) in [0, 1] from `skypilot.compliance` on the flown points; per kind: mean over the episodes "
        "that asked for it (n). CR / DR in % of the cell walk (CR counts rapid / skip cells too, which need "
        f"not be covered). Q = {cfg['c1']:g} CR - {cfg['c2']:g} DR + {cfg['c3']:g} E. Flight: polyline length "
        "of the flown points in cells. Latency: one full plan, p50 (mission/rh: one replan).",
        "",
    ]
    head = ("| maps | planner | E | " + " | ".join(f"E {k}" for k in KINDS)
            + " | E order | CR % | DR % | Q | flight | p50 ms | invalid |")
    sep = "|---|---|" + "---|" * (len(KINDS) + 8)

    def row(label: str, name: str, s: dict[str, Any]) -> str:
        ks = [f"{_f(s['e_by_kind'][k]['mean'])} ({s['e_by_kind'][k]['n']})" if s["e_by_kind"][k]["n"] else "-" for k in KINDS]
        o = s["e_order"]
        return (f"| {label} | {LABELS.get(name, name)} | **{_f(s['e_mean'])}** | " + " | ".join(ks)
                + f" | {_f(o['mean'])} ({o['n']}) | {_f(s['cr_mean'], True)} | {_f(s['dr_mean'], True)} | {_f(s['q_mean'])}"
                + f" | {s['flight_length_mean']:.1f} | {1e3 * s['latency_p50_s']:.1f} | {s['invalid_plans']} |")

    out += ["## By map family and density", "", head, sep]
    for key, by_p in doc["summary"].items():
        for name, s in by_p.items():
            out.append(row(key, name, s))
    out += ["", "## By instruction form (all maps)", "", head.replace("| maps |", "| form |"), sep]
    for form, by_p in doc["by_form"].items():
        for name, s in by_p.items():
            out.append(row(f"`{form}`", name, s))
    out.append("")
    return "\n".join(out)


def summary_lines(doc: dict[str, Any]) -> list[str]:
    """One line per map group and planner, for the CLI to print after a run."""
    out = []
    for key, by_p in doc["summary"].items():
        for name, s in by_p.items():
            kinds = " ".join(f"{k} {s['e_by_kind'][k]['mean']:.3f}" for k in KINDS if s["e_by_kind"][k]["n"])
            out.append(f"{key:17s} {name:10s} E {s['e_mean']:.3f} ({kinds}; order {_f(s['e_order']['mean'])})  "
                       f"CR {100 * s['cr_mean']:6.2f}  DR {100 * s['dr_mean']:5.2f}  p50 {1e3 * s['latency_p50_s']:6.1f} ms  "
                       f"invalid {s['invalid_plans']}")
    return out


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, (tuple, set, frozenset)):
        return list(o)
    raise TypeError(type(o))


def write_outputs(doc: dict[str, Any], out: str | Path) -> list[Path]:
    """``results.json`` and ``table.md`` into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    p1 = out / "results.json"
    p1.write_text(json.dumps(doc, indent=1, default=_json_default) + "\n")
    p2 = out / "table.md"
    p2.write_text(render_instruction_table(doc))
    return [p1, p2]


# --- CLI: ``skypilot bench instructions`` (parser in skypilot.commands.bench) --------------------
def run_cli(args: Any) -> int:
    def split(v: str | None) -> tuple[str, ...] | None:
        return None if v is None else tuple(x.strip() for x in v.split(",") if x.strip())

    over: dict[str, Any] = {k: v for k, v in (("families", split(args.families)), ("densities", split(args.densities))) if v is not None}
    names = split(getattr(args, "planner", None)) or ("mission", "grounded")
    model = getattr(args, "model", "") or ""
    if "llm" in names and not model:
        raise RefusedInputError("--planner llm needs --model DIR")
    planners = {n: ({"model": model} if n == "llm" else {}) for n in names}
    cfg = InstructionBenchConfig(episodes=args.episodes, seed=args.seed, receding_horizon=not args.no_rh,
                                 planners=planners, **over)
    t0 = time.perf_counter()
    doc = run_instruction_bench(cfg, progress=not args.no_progress)
    files = write_outputs(doc, args.out)
    print("\n".join(summary_lines(doc)))
    print(f"wrote {', '.join(str(f) for f in files)} in {time.perf_counter() - t0:.0f} s")
    return 0


__all__ = ["InstructionBenchConfig", "flight_length", "instruction_form", "make_bench_planner",
           "render_instruction_table", "run_episode", "run_episode_rh", "run_instruction_bench",
           "run_cli", "safe_start", "summarise", "summary_lines", "write_outputs"]
