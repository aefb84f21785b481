"""``skypilot bench scale``: covering walks on large fields, against lower bounds and LKH-3.

Seeded fields (``scale_maps``: blocks or scattered obstacles at 15 % and 30 %, 10 x 10 to
200 x 200, a random free start). Per field: one cold ``grounded`` plan (caches dropped first:
closure and grid window tables), its moves against the lower bound and, where ``elkai`` is
installed, against LKH-3 on the same map (``scale_lkh``, cached by map: its set-up takes
minutes at 100 x 100); time and peak memory per plan; then warm receding-horizon replans (fly
one cell, replan) with their latency and whether each walk is no longer than the previous
plan's remainder. Every plan is checked with the validator and for complete coverage.

Lower bound: a covering walk from s visits every free cell, so >= free - 1 moves; tighter:
parity (grid cells alternate colours along a walk, so L + 1 positions hold at least as many of
each colour as there are cells of it: L >= 2 B_s - 2 and L >= 2 B_o - 1, B_s cells of the
start's colour, B_o of the other) and leaves (a dead-end cell that is neither the start nor the
end is entered and left through its one neighbour, which is then visited once more per such
leaf: L >= free - 1 + leaves - 1, the start not counted) and, tighter than leaves, pendant
trees (``pendant_bound``) and bridges (``bridge_bound``). The bound is the largest of them.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bench import scale_lkh
from skypilot.bench.config import ScaleConfig
from skypilot.bench.scale_maps import scale_episode
from skypilot.coverage import CoverageState, validate_plan
from skypilot.grid import Cell, GridMap
from skypilot.planners import make_planner
from skypilot.planners.closure import clear_cache
from skypilot.planners.grid_tour import clear_handles
from skypilot.planners.pendant import peel


def lower_bound(grid: GridMap, start: Cell) -> dict[str, int]:
    """Lower bounds on a covering walk's moves from ``start`` (see the module doc)."""
    free = ~grid.obstacles
    n = int(free.sum())
    ys, xs = np.nonzero(free)
    colour = (xs + ys) & 1
    s_col = (start[0] + start[1]) & 1
    b_s = int((colour == s_col).sum())
    b_o = n - b_s
    parity = max(2 * b_s - 2, 2 * b_o - 1)
    pad = np.pad(free, 1)
    deg = pad[2:, 1:-1].astype(int) + pad[:-2, 1:-1] + pad[1:-1, 2:] + pad[1:-1, :-2]
    leaves = int((free & (deg == 1)).sum()) - int(deg[start[1], start[0]] == 1)
    leaf = n - 1 + max(0, leaves - 1)
    pendant = pendant_bound(free, start)
    bridges = bridge_bound(free, start)
    return {"free_minus_1": n - 1, "parity": parity, "leaf": leaf, "pendant": pendant, "bridges": bridges,
            "best": max(n - 1, parity, leaf, pendant, bridges)}


def pendant_bound(free: np.ndarray, start: Cell) -> int:
    """Dead-end corridors and other trees hanging off the field: L >= C - 1 + 2 p - d(s) - D.

    Peel cells of degree 1 until none is left: the p peeled cells form trees hanging off the
    C-cell core by one edge each. The walk reaches each core cell but the first over a core
    edge (>= C - 1 moves), and flies every edge of a hanging tree twice (in and out) except
    the edges between the core and the walk's two ends, at most d(s) (the start's depth in its
    tree, 0 in the core) + D (the deepest peeled cell). A field that is one tree (the peeling
    leaves one cell) is exact: 2 (free - 1) - the start's eccentricity."""
    H, W = free.shape
    n = int(free.sum())
    if n <= 1:
        return 0
    flat = free.ravel()
    peeled = peel(free)
    order, parent = peeled.order, peeled.parent

    def nbrs(c: int) -> list[int]:
        x, y = c % W, c // W
        return [v for v, ok in ((c - 1, x > 0), (c + 1, x + 1 < W), (c - W, y > 0), (c + W, y + 1 < H)) if ok and flat[v]]

    s = start[1] * W + start[0]
    if len(order) == n - 1:  # a tree: the walk ends at the cell farthest from the start
        dist = {s: 0}
        queue = [s]
        for c in queue:
            for u in nbrs(c):
                if u not in dist:
                    dist[u] = dist[c] + 1
                    queue.append(u)
        return 2 * (n - 1) - max(dist.values())
    depth = np.zeros(H * W, dtype=np.int64)
    for v in reversed(order):  # a parent is peeled after its children (or is in the core)
        depth[v] = depth[parent[v]] + 1
    p = len(order)
    return (n - p) - 1 + 2 * p - int(depth[s]) - int(depth.max())


def _grid_nbrs(free: np.ndarray) -> list[list[int]]:
    """4-neighbour lists of the free cells (index y * W + x; empty for obstacles)."""
    H, W = free.shape
    flat = free.ravel()
    out: list[list[int]] = [[] for _ in range(H * W)]
    for c in np.flatnonzero(flat).tolist():
        x, y = c % W, c // W
        out[c] = [v for v, ok in ((c - 1, x > 0), (c + 1, x + 1 < W), (c - W, y > 0), (c + W, y + 1 < H)) if ok and flat[v]]
    return out


def bridge_bound(free: np.ndarray, start: Cell) -> int:
    """Bridges: L >= free - 2 + k - e (k two-edge-connected parts, e the start's part's
    eccentricity in the tree the bridges make of them).

    Each part is entered once over a bridge (or holds the start) and needs >= size - 1 moves
    inside it to reach its other cells; every bridge is flown twice (the far side must be
    left again) except those between the start's part and the end's, at most e of them. So
    L >= sum (size - 1) + 2 (k - 1) - e. The pendant bound is the case where every part but
    one is a single cell; on a tree (every edge a bridge) both are exact."""
    H, W = free.shape
    nb = _grid_nbrs(free)
    s = start[1] * W + start[0]
    disc = np.full(H * W, -1, dtype=np.int64)
    low = np.zeros(H * W, dtype=np.int64)
    bridge: set[tuple[int, int]] = set()
    t = 0
    disc[s] = low[s] = t
    stack = [(s, -1, 0)]  # iterative Tarjan (a 200 x 200 field is far deeper than Python's recursion)
    while stack:
        v, par, i = stack.pop()
        if i < len(nb[v]):
            stack.append((v, par, i + 1))
            u = nb[v][i]
            if u == par:
                continue
            if disc[u] < 0:
                t += 1
                disc[u] = low[u] = t
                stack.append((u, v, 0))
            else:
                low[v] = min(low[v], disc[u])
        elif par >= 0:
            low[par] = min(low[par], low[v])
            if low[v] > disc[par]:
                bridge.add((min(v, par), max(v, par)))
    part = np.full(H * W, -1, dtype=np.int64)
    k = 0
    for c in np.flatnonzero(disc >= 0).tolist():  # parts: flood fill without crossing a bridge
        if part[c] >= 0:
            continue
        part[c] = k
        todo = [c]
        while todo:
            v = todo.pop()
            for u in nb[v]:
                if part[u] < 0 and (min(u, v), max(u, v)) not in bridge:
                    part[u] = k
                    todo.append(u)
        k += 1
    tree: list[list[int]] = [[] for _ in range(k)]
    for a, b in bridge:
        tree[part[a]].append(int(part[b]))
        tree[part[b]].append(int(part[a]))
    depth = {int(part[s]): 0}
    queue = [int(part[s])]
    for q in queue:
        for r in tree[q]:
            if r not in depth:
                depth[r] = depth[q] + 1
                queue.append(r)
    n = int((disc >= 0).sum())
    return max(0, n - 2 + k - max(depth.values())) if n > 1 else 0


def _rss_mb(field_name: str) -> float:
    """VmRSS / VmHWM of this process in MB (0 where /proc is missing)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(field_name + ":"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


def _reset_peak() -> bool:
    """Reset VmHWM to the current RSS (Linux >= 4.0), so the next read is this plan's peak."""
    try:
        Path("/proc/self/clear_refs").write_text("5")
        return True
    except OSError:
        return False


def _covered_all(grid: GridMap, start: Cell, cells: list[Cell]) -> bool:
    seen = np.zeros(grid.obstacles.shape, dtype=bool)
    seen[start[1], start[0]] = True
    if cells:
        arr = np.asarray(cells)
        seen[arr[:, 1], arr[:, 0]] = True
    return bool((seen | grid.obstacles).all())


def run_episode(cfg: ScaleConfig, family: str, fraction: float, size: int, episode: int, cache: scale_lkh.LkhCache) -> dict[str, Any]:
    grid, start, key = scale_episode(family, fraction, size, episode, cfg.seed)
    lb = lower_bound(grid, start)
    clear_cache()
    clear_handles()
    planner = make_planner("grounded", **cfg.planner)
    rss0 = _rss_mb("VmRSS")
    peak_ok = _reset_peak()
    t0, c0 = time.perf_counter(), time.process_time()
    plan = planner.plan(grid, None, start)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    peak = _rss_mb("VmHWM") if peak_ok else float("nan")
    rec: dict[str, Any] = {
        "key": key, "family": family, "fraction": fraction, "size": size, "episode": episode, "start": list(start),
        "free": grid.free_count, "lower_bound": lb, "moves": len(plan.cells), "time_s": wall,
        "cpu_s": cpu,  # the process CPU: about threads x time_s; less, and the plan waited for the CPU (a loaded machine) and searched less
        "threads": int(plan.extras.get("grid_threads", 1)),  # searches run at once (a cold large-field plan: 2 on 2 cores)
        "peak_rss_mb": peak, "rss_before_mb": rss0, "peak_above_mb": peak - rss0,
        "valid": not validate_plan(grid, start, plan.cells), "complete": _covered_all(grid, start, plan.cells),
        "search": plan.extras.get("search", "closure"),
    }
    rec["gap_lb"] = rec["moves"] / max(1, lb["best"]) - 1.0
    rec["warm"] = _warm_replans(planner, grid, start, plan, cfg.warm_steps) if size >= cfg.warm_min_size and cfg.warm_steps > 0 else None
    rec["lkh"] = _lkh(cfg, grid, start, key, cache)
    if rec["lkh"] is not None:
        rec["gap_lkh"] = rec["moves"] / rec["lkh"]["moves"] - 1.0
    return rec


def _warm_replans(planner: Any, grid: GridMap, start: Cell, plan: Any, steps: int) -> dict[str, Any]:
    """Fly the first cell, replan, ``steps`` times: latency, and walks never longer than the
    previous plan's remainder (and every one valid)."""
    cov = CoverageState.empty(grid)
    cov.visit(start)
    lat: list[float] = []
    longer = invalid = warm = 0
    prev = plan
    for _ in range(steps):
        if not prev.cells:
            break
        pos = prev.cells[0]
        cov.visit(pos)
        t = time.perf_counter()
        nxt = planner.plan(grid, cov, pos)
        lat.append(time.perf_counter() - t)
        longer += len(nxt.cells) > len(prev.cells) - 1
        invalid += bool(validate_plan(grid, pos, nxt.cells))
        warm += bool(nxt.extras.get("warm"))
        prev = nxt
    return {"steps": len(lat), "p50_s": statistics.median(lat) if lat else None, "max_s": max(lat) if lat else None,
            "longer_than_remainder": longer, "invalid": invalid, "warm_started": warm}


def _lkh(cfg: ScaleConfig, grid: GridMap, start: Cell, key: str, cache: scale_lkh.LkhCache) -> dict[str, Any] | None:
    if not cfg.lkh or grid.free_count > cfg.lkh_max_cells:
        return None
    hit = cache.get(key)
    if hit is not None and hit.time_limit_s == cfg.lkh_time_limit_s:
        return {**asdict(hit), "cached": True}
    if cfg.lkh_cache_only or not scale_lkh.available():
        return None
    res = scale_lkh.lkh_walk_moves(grid, start, cfg.lkh_time_limit_s)
    cache.put(key, res)
    return {**asdict(res), "cached": False}


def _q(xs: list[float], q: float) -> float:
    return float(np.quantile(np.asarray(xs, dtype=float), q)) if xs else float("nan")


def summarise(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per size, family and fraction."""
    rows = []
    groups: dict[tuple, list[dict]] = {}
    for r in records:
        groups.setdefault((r["size"], r["family"], r["fraction"]), []).append(r)
    for (size, fam, frac), rs in sorted(groups.items()):
        with_lkh = [r for r in rs if r.get("lkh")]
        warm = [r["warm"] for r in rs if r.get("warm")]
        rows.append({
            "size": size, "family": fam, "fraction": frac, "fields": len(rs),
            "free_mean": statistics.fmean(r["free"] for r in rs),
            "lb_mean": statistics.fmean(r["lower_bound"]["best"] for r in rs),
            "moves_mean": statistics.fmean(r["moves"] for r in rs),
            "gap_lb_mean": statistics.fmean(r["gap_lb"] for r in rs),
            "lkh_fields": len(with_lkh),
            "lkh_moves_mean": statistics.fmean(r["lkh"]["moves"] for r in with_lkh) if with_lkh else None,
            "ours_on_lkh_maps_mean": statistics.fmean(r["moves"] for r in with_lkh) if with_lkh else None,
            "lb_on_lkh_maps_mean": statistics.fmean(r["lower_bound"]["best"] for r in with_lkh) if with_lkh else None,
            "gap_lkh_of_means": (statistics.fmean(r["moves"] for r in with_lkh) / statistics.fmean(r["lkh"]["moves"] for r in with_lkh) - 1) if with_lkh else None,
            "lkh_total_s_mean": statistics.fmean(r["lkh"]["total_s"] for r in with_lkh) if with_lkh else None,
            "time_p50_s": _q([r["time_s"] for r in rs], 0.5), "time_max_s": max(r["time_s"] for r in rs),
            "cpu_p50_s": _q([r["cpu_s"] for r in rs], 0.5), "threads": sorted({int(r.get("threads", 1)) for r in rs}),
            "peak_rss_mb_max": max(r["peak_rss_mb"] for r in rs), "peak_above_mb_max": max(r["peak_above_mb"] for r in rs),
            "warm_p50_s": _q([w["p50_s"] for w in warm if w["p50_s"] is not None], 0.5) if warm else None,
            "warm_longer": sum(w["longer_than_remainder"] for w in warm) if warm else None,
            "invalid": sum(not r["valid"] for r in rs) + sum(w["invalid"] for w in warm),
            "incomplete": sum(not r["complete"] for r in rs),
            "search": sorted({r["search"] for r in rs}),
        })
    return rows


def run_scale(cfg: ScaleConfig, log: Callable[[str], None] = lambda s: None) -> dict[str, Any]:
    cache = scale_lkh.LkhCache(cfg.lkh_cache)
    records = []
    for size in cfg.sizes:
        for fam in cfg.families:
            for frac in cfg.fractions:
                for ep in range(cfg.episodes):
                    r = run_episode(cfg, fam, frac, size, ep, cache)
                    records.append(r)
                    lk = f" lkh {r['lkh']['moves']} ({100 * r['gap_lkh']:+.2f} %)" if r.get("lkh") else ""
                    log(f"{r['key']}: {r['moves']} moves (lb {r['lower_bound']['best']}, {100 * r['gap_lb']:+.2f} %){lk} "
                        f"{r['time_s']:.3f} s peak {r['peak_rss_mb']:.0f} MB valid {r['valid']} complete {r['complete']}")
    return {
        "config": asdict(cfg),
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "load_avg": list(os.getloadavg()) if hasattr(os, "getloadavg") else None},
        "lkh_installed": scale_lkh.available(),
        "records": records,
        "summary": summarise(records),
    }


def _pct(x: float | None) -> str:
    return "" if x is None else f"{100 * x:+.2f} %"


def table_md(doc: dict[str, Any]) -> str:
    lines = ["| field | obstacles | fields | free | lower bound | ours moves | ours vs bound | LKH-3 moves (fields) | ours vs LKH-3 | "
             "plan p50 / max | CPU p50 (threads) | peak RSS (above start) | warm replan p50 | warm longer | invalid / incomplete |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in doc["summary"]:
        lk = f"{r['lkh_moves_mean']:.1f} ({r['lkh_fields']})" if r["lkh_moves_mean"] is not None else "not run"
        warm = f"{1e3 * r['warm_p50_s']:.1f} ms" if r["warm_p50_s"] is not None else ""
        cpu = f"{r['cpu_p50_s']:.3f} s ({'/'.join(str(n) for n in r['threads'])})"
        lines.append(f"| {r['size']} x {r['size']} | {r['family']} {100 * r['fraction']:.0f} % | {r['fields']} | {r['free_mean']:.0f} | {r['lb_mean']:.1f} | "
                     f"{r['moves_mean']:.1f} | {_pct(r['gap_lb_mean'])} | {lk} | {_pct(r['gap_lkh_of_means'])} | "
                     f"{r['time_p50_s']:.3f} / {r['time_max_s']:.3f} s | {cpu} | {r['peak_rss_mb_max']:.0f} MB ({r['peak_above_mb_max']:.0f}) | {warm} | "
                     f"{'' if r['warm_longer'] is None else r['warm_longer']} | {r['invalid']} / {r['incomplete']} |")
    m = doc["machine"]
    lines += ["", f"Machine: {m['cpus']} CPUs, {m['platform']}; load average at the end {m['load_avg']}. "
              "LKH-3: elkai, all-pairs closure with a dummy node for the open path, "
              f"TIME_LIMIT {doc['config']['lkh_time_limit_s']:g} s (its set-up excluded: see lkh_total_s_mean in results.json). "
              "'ours vs LKH-3': ratio of mean moves on the fields LKH-3 ran on. "
              "CPU: the plan's process CPU time; a cold large-field plan runs that many searches at once (threads), "
              "so its CPU is up to threads x its wall time."]
    return "\n".join(lines) + "\n"


def write_outputs(doc: dict[str, Any], out: Path, plots: bool = True) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    files = [out / "results.json", out / "table.md"]
    files[0].write_text(json.dumps(doc, indent=1))
    files[1].write_text(table_md(doc))
    if plots:
        files.append(_plot(doc, out / "scale.png"))
    return files


def _plot(doc: dict[str, Any], path: Path) -> Path:
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    series: dict[tuple[str, float], list[dict]] = {}
    for r in doc["summary"]:
        series.setdefault((r["family"], r["fraction"]), []).append(r)
    for (fam, frac), rs in sorted(series.items()):
        rs.sort(key=lambda r: r["size"])
        label = f"{fam} {100 * frac:.0f} %"
        line = ax1.plot([r["size"] for r in rs], [100 * r["gap_lb_mean"] for r in rs], marker="o", label=f"ours vs bound, {label}")[0]
        lk = [r for r in rs if r["lkh_moves_mean"] is not None]
        if lk:
            ax1.plot([r["size"] for r in lk], [100 * (r["lkh_moves_mean"] / r["lb_on_lkh_maps_mean"] - 1) for r in lk], ls="--", marker="x",
                     color=line.get_color(), label=f"LKH-3 vs bound, {label}")
        ax2.plot([r["size"] for r in rs], [r["time_p50_s"] for r in rs], marker="o", color=line.get_color(), label=label)
    ax1.set_xlabel("field side (cells)")
    ax1.set_ylabel("moves above the lower bound (%)")
    ax1.set_title("walk length")
    ax1.legend(fontsize=6)
    ax2.set_xlabel("field side (cells)")
    ax2.set_ylabel("cold plan p50 (s)")
    ax2.set_yscale("log")
    ax2.set_title("planning time")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
