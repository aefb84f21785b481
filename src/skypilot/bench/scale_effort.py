"""The grid kernel at a fixed search effort (kicks, not seconds) on ``bench scale``'s fields.

Wall-clock budgets on a shared machine measure the load as much as the search; a fixed number
of kicks does not. Per size and family: mean moves over fields x seeds, against the cached
LKH-3 moves (``scale_lkh``) and the lower bound, and the CPU and wall seconds per plan.
``--threads N`` runs each plan as N searches at once (``covering_walk(threads=N)``: seeds
``N s`` .. ``N s + N - 1`` for the s-th seed, so plans never share a seed, and the shortest walk
kept); its CPU is up to N x its wall time. ``--lib`` loads
another build of the kernels (e.g. an older grid_tour.c) to compare at the same effort, or at
the same CPU (a kick of the kernel since 768d1e2 costs about 4 x one before it)::

    scripts/run.sh python -m skypilot.bench.scale_effort --sizes 64 --kicks 7500 --seeds 4
    scripts/run.sh python -m skypilot.bench.scale_effort --sizes 64 --kicks 7500 --seeds 4 --threads 2
    git show 768d1e2~1:src/skypilot/native/grid_tour.c > /tmp/old.c
    cc -O2 -std=c11 -fPIC -shared -Isrc/skypilot/native -o /tmp/old.so /tmp/old.c -lm
    scripts/run.sh python -m skypilot.bench.scale_effort --sizes 64 --kicks 30000 --seeds 4 --lib /tmp/old.so
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from skypilot import native
from skypilot.bench import scale_lkh
from skypilot.bench.scale import lower_bound
from skypilot.bench.scale_maps import scale_episode
from skypilot.coverage import validate_plan
from skypilot.errors import SkypilotError
from skypilot.planners import grid_tour  # loads the library at its first call: after --lib

LKH_CACHE = Path(__file__).resolve().parents[3] / "bench" / "results" / "scale" / "lkh_cache.json"  # the committed one


def run(sizes: list[int], families: list[tuple[str, float]], episodes: int, seeds: int, kicks: int, cache: str,
        threads: int = 1) -> list[dict]:
    lkh = scale_lkh.LkhCache(cache)
    rows = []
    for size in sizes:
        for fam, frac in families:
            ours, ref, bound, cpu, wall = [], [], [], [], []
            for ep in range(episodes):
                grid, start, key = scale_episode(fam, frac, size, ep)
                handle = grid_tour.grid_handle(grid)
                if handle is None:
                    raise SystemExit("native grid kernel not built (scripts/build_native.sh)")
                for seed in range(seeds):
                    c0, t0 = time.process_time(), time.perf_counter()
                    w = grid_tour.covering_walk(handle, ~grid.obstacles, start, budget_s=1e6, kicks=kicks, seed=seed * threads, threads=threads)
                    cpu.append(time.process_time() - c0)
                    wall.append(time.perf_counter() - t0)
                    if validate_plan(grid, start, w.cells()):
                        raise SystemExit(f"{key}: invalid walk")
                    ours.append(w.moves)
                hit = lkh.get(key)
                ref += [hit.moves] * seeds if hit else []
                bound += [lower_bound(grid, start)["best"]] * seeds
            m = statistics.fmean(ours)
            rows.append({"size": size, "family": fam, "fraction": frac, "moves": m, "bound": statistics.fmean(bound),
                         "lkh": statistics.fmean(ref) if len(ref) == len(ours) else None, "cpu_s": statistics.fmean(cpu),
                         "wall_s": statistics.fmean(wall), "threads": threads})
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.bench.scale_effort", description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="64", help="comma list of field sides (default 64)")
    ap.add_argument("--families", default="scattered-0.3,blocks-0.3,scattered-0.15,blocks-0.15", help="family-fraction list")
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--kicks", type=int, default=30_000)
    ap.add_argument("--threads", type=int, default=1, help="searches per plan run at once, the shortest kept (default 1)")
    ap.add_argument("--lkh-cache", default=str(LKH_CACHE))
    ap.add_argument("--lib", default=None, help="another build of libskypilot_native.so")
    a = ap.parse_args(argv)
    try:
        sizes = [int(x) for x in a.sizes.split(",")]
        fams = [(f, float(fr)) for f, fr in (x.rsplit("-", 1) for x in a.families.split(","))]
    except ValueError:
        ap.error("--sizes takes integers, --families family-fraction pairs (scattered-0.3)")
    try:
        grid_tour.check_threads(a.threads, "--threads")
    except SkypilotError as exc:
        ap.error(str(exc))
    if a.lib:
        native.LIB_PATH = Path(a.lib)
    print("| field | obstacles | kicks | moves | vs bound | vs LKH-3 | CPU s / plan | wall s / plan | threads |\n"
          "|---|---|---|---|---|---|---|---|---|")
    for r in run(sizes, fams, a.episodes, a.seeds, a.kicks, a.lkh_cache, a.threads):
        lk = f"{100 * (r['moves'] / r['lkh'] - 1):+.2f} %" if r["lkh"] else "no cache"
        print(f"| {r['size']} x {r['size']} | {r['family']} {100 * r['fraction']:.0f} % | {a.kicks} | {r['moves']:.1f} | "
              f"{100 * (r['moves'] / r['bound'] - 1):+.2f} % | {lk} | {r['cpu_s']:.3f} | {r['wall_s']:.3f} | {r['threads']} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
