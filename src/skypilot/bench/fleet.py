"""``skypilot bench fleet``: the fleet planner's makespan against its lower bound and a baseline.

Maps: the Table I maps (10 x 10, every family and density, ``episodes`` each) and the scale
bench's 32 x 32 and 64 x 64 fields (blocks and scattered, 15 % and 30 % obstacles). Drones:
N = 1..4; drone 1 starts at the episode's start, drones 2-4 at free cells drawn once per map
(seeded), so the N-drone fleets nest. Per map and N: the fleet plan (``FleetPlanner``) and the
baseline (``strip_baseline``: N equal strips by the start's coordinate, the same planner and
effort, no balancing), each with makespan (moves and seconds at 5 m/s on 2 m cells), the bound,
plan time, conflicts found / resolved / left and validity (every walk valid by the validator,
every cell to cover on a walk, no conflict left). The machine's load average is recorded with
the timings (plan time on a shared machine stretches with the load; the plans do not change).
"""

from __future__ import annotations

import os
import platform
import statistics
import zlib
from collections.abc import Callable
from dataclasses import asdict
from typing import Any

import numpy as np

from skypilot.bench.config import FleetBenchConfig
from skypilot.bench.episode import episode_map
from skypilot.bench.scale_maps import scale_episode
from skypilot.fleet import Drone, FleetPlan, FleetPlanner, FleetTask, strip_baseline
from skypilot.grid import DENSITIES, Cell, GridMap

MAX_DRONES = 4


def fleet_starts(grid: GridMap, start: Cell, key: str) -> list[Cell]:
    """Drone 1 at ``start``, the others at distinct free cells drawn from the map's key."""
    free = [c for c in grid.free_cells() if c != start]
    rng = np.random.default_rng(zlib.crc32(f"fleet/{key}".encode()))
    pick = rng.choice(len(free), MAX_DRONES - 1, replace=False)
    return [start] + [free[int(k)] for k in pick]


def bench_maps(cfg: FleetBenchConfig) -> list[tuple[str, str, GridMap, Cell]]:
    """(group, key, map, start) of every map the run plans on."""
    out = []
    for fam in cfg.families:
        for dens in DENSITIES:
            for ep in range(cfg.table1_episodes):
                grid, start = episode_map(fam, dens, ep, cfg.seed, (10, 10))
                out.append((f"table1 {fam} {dens}", f"t1-{fam}-{dens}-{cfg.seed}-{ep}", grid, start))
    for size in cfg.sizes:
        for fam in cfg.families:
            for frac in cfg.fractions:
                for ep in range(cfg.episodes):
                    grid, start, key = scale_episode(fam, frac, size, ep, cfg.seed)
                    out.append((f"{size}x{size} {fam} {round(100 * frac)}%", key, grid, start))
    return out


def _record(plan: FleetPlan) -> dict[str, Any]:
    s = plan.summary()
    return {k: s[k] for k in ("makespan_s", "makespan_moves", "bound_s", "over_bound", "plan_s", "plan_cpu_s", "valid", "uncovered",
                              "conflicts_found", "conflicts_resolved", "conflicts_left", "hold_s", "moves")}


def run_one(grid: GridMap, starts: list[Cell], n: int, planner: FleetPlanner) -> dict[str, Any]:
    drones = [Drone(f"uav{i + 1}", s) for i, s in enumerate(starts[:n])]
    fleet = planner.plan(grid, None, drones)
    base = strip_baseline(FleetTask.build(grid, None, None, drones), planner)
    bound_moves = fleet.bound.seconds * drones[0].speed_m_s / grid.resolution
    return {"n": n, "fleet": _record(fleet), "baseline": _record(base), "bound_moves": bound_moves}


def run_fleet_bench(cfg: FleetBenchConfig, log: Callable[[str], None] = lambda s: None) -> dict[str, Any]:
    planner = FleetPlanner()
    load_before = list(os.getloadavg())
    rows: list[dict[str, Any]] = []
    for group, key, grid, start in bench_maps(cfg):
        starts = fleet_starts(grid, start, key)
        for n in cfg.drones:
            rec = {"group": group, "key": key, **run_one(grid, starts, n, planner)}
            rows.append(rec)
            f, b = rec["fleet"], rec["baseline"]
            log(f"{key} N={n}: {f['makespan_moves']} moves (bound {rec['bound_moves']:.0f}, baseline {b['makespan_moves']}), "
                f"{f['plan_s']:.2f} s ({f['plan_cpu_s']:.2f} s CPU), conflicts {f['conflicts_found']}/{f['conflicts_left']} left")
    return {
        "config": asdict(cfg), "planner": _planner_doc(planner), "rows": rows, "summary": summarise(rows),
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "load_avg_before": load_before,
                    "load_avg_after": list(os.getloadavg())},
    }


def _planner_doc(p: FleetPlanner) -> dict[str, Any]:
    return {"balance_effort": asdict(p.balance_effort), "final_effort": asdict(p.final_effort), "rounds": p.rounds,
            "dwell_steps": p.dwell_steps, "margin": p.margin}


def summarise(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per map group and N: mean over the bound (fleet, baseline), maps where the fleet beats the
    baseline, valid plans, plan time p50 / max, conflicts found / resolved / left."""
    groups: dict[tuple[str, int], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["group"], r["n"]), []).append(r)
    out = []
    for (group, n), rs in groups.items():
        f = [r["fleet"] for r in rs]
        b = [r["baseline"] for r in rs]
        times = sorted(x["plan_s"] for x in f)
        cpu = sorted(x["plan_cpu_s"] for x in f)
        out.append({
            "group": group, "n": n, "maps": len(rs),
            "over_bound_mean": statistics.fmean(x["over_bound"] for x in f),
            "baseline_over_bound_mean": statistics.fmean(x["over_bound"] for x in b),
            "makespan_moves_mean": statistics.fmean(x["makespan_moves"] for x in f),
            "baseline_makespan_moves_mean": statistics.fmean(x["makespan_moves"] for x in b),
            "below_baseline": sum(1 for x, y in zip(f, b) if x["makespan_s"] < y["makespan_s"] - 1e-9),
            "not_above_baseline": sum(1 for x, y in zip(f, b) if x["makespan_s"] <= y["makespan_s"] + 1e-9),
            "valid": sum(1 for x in f if x["valid"]), "baseline_valid": sum(1 for x in b if x["valid"]),
            "plan_s_p50": times[len(times) // 2], "plan_s_max": times[-1],
            "plan_cpu_s_p50": cpu[len(cpu) // 2], "plan_cpu_s_max": cpu[-1],
            "conflicts_found": sum(x["conflicts_found"] for x in f), "conflicts_resolved": sum(x["conflicts_resolved"] for x in f),
            "conflicts_left": sum(x["conflicts_left"] for x in f), "hold_s": sum(x["hold_s"] for x in f),
        })
    return out


def table_md(doc: dict[str, Any]) -> str:
    m = doc["machine"]
    lines = [
        "# skypilot bench fleet",
        "",
        f"Load average before / after: {' '.join(f'{v:.1f}' for v in m['load_avg_before'])} / "
        f"{' '.join(f'{v:.1f}' for v in m['load_avg_after'])} on {m['cpus']} CPUs.",
        "Makespan over the lower bound (mean), fleet planner and baseline (N equal strips); maps where the fleet's "
        "makespan is below the baseline's; valid plans; plan time p50 / max (s), wall clock and this process's CPU "
        "(a shared machine stretches the wall clock, not the CPU time: the walks run on one thread); conflicts found / resolved / left.",
        "",
        "| maps | N | n | fleet over bound | baseline over bound | fleet moves | baseline moves | below baseline | valid | plan s p50 / max | plan CPU s p50 / max | conflicts |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for s in doc["summary"]:
        lines.append(
            f"| {s['group']} | {s['n']} | {s['maps']} | {100 * s['over_bound_mean']:+.1f} % | {100 * s['baseline_over_bound_mean']:+.1f} % | "
            f"{s['makespan_moves_mean']:.1f} | {s['baseline_makespan_moves_mean']:.1f} | {s['below_baseline']} / {s['maps']} | "
            f"{s['valid']} / {s['maps']} | {s['plan_s_p50']:.2f} / {s['plan_s_max']:.2f} | {s['plan_cpu_s_p50']:.2f} / {s['plan_cpu_s_max']:.2f} | "
            f"{s['conflicts_found']} / {s['conflicts_resolved']} / {s['conflicts_left']} |")
    return "\n".join(lines) + "\n"
