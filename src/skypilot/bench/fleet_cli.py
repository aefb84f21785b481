"""The ``skypilot bench fleet`` verb: arguments, checks, outputs (the run itself: ``skypilot.bench.fleet``)."""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from pathlib import Path

from skypilot.errors import RefusedInputError
from skypilot.validation import check_int


def register(sub: argparse._SubParsersAction) -> None:
    f = sub.add_parser("fleet", help="several drones: makespan vs lower bound and a strip baseline, N = 1..4, Table I maps and 32/64 fields")
    f.add_argument("--out", required=True, help="output directory (results.json, table.md, command.txt)")
    f.add_argument("--drones", default="1,2,3,4", help="comma list of fleet sizes, 1-4 (default 1,2,3,4)")
    f.add_argument("--table1-episodes", type=int, default=5, help="Table I maps per family and density (default 5; 0: none)")
    f.add_argument("--sizes", default="32,64", help="comma list of large field sides (default 32,64; empty: none)")
    f.add_argument("--episodes", type=int, default=3, help="large fields per size, family and fraction (default 3)")
    f.add_argument("--seed", type=int, default=0)
    f.set_defaults(func=run)


def _ints(flag: str, text: str, lo: int, hi: int) -> tuple[int, ...]:
    try:
        vals = tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise RefusedInputError(f"{flag}: expected a comma list of integers, got {text[:40]!r}") from None
    return tuple(check_int(flag, v, lo, hi) for v in vals)


def run(args: argparse.Namespace) -> int:
    from skypilot.bench.config import FleetBenchConfig  # noqa: PLC0415
    from skypilot.bench.fleet import MAX_DRONES, run_fleet_bench, table_md  # noqa: PLC0415

    drones = _ints("--drones", args.drones, 1, MAX_DRONES)
    if not drones:
        raise RefusedInputError("--drones: expected a comma list of fleet sizes 1-4, got nothing")
    cfg = FleetBenchConfig(drones=drones, table1_episodes=check_int("--table1-episodes", args.table1_episodes, 0, 1000),
                           sizes=_ints("--sizes", args.sizes, 4, 256), episodes=check_int("--episodes", args.episodes, 0, 1000),
                           seed=check_int("--seed", args.seed, 0, 2**31 - 1))
    out = Path(args.out)
    t0 = time.perf_counter()
    doc = run_fleet_bench(cfg, log=lambda s: print(s, file=sys.stderr, flush=True))
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(doc, indent=1) + "\n")
    table = table_md(doc)
    (out / "table.md").write_text(table)
    argv = ["--out", args.out, "--drones", args.drones, "--table1-episodes", str(args.table1_episodes), "--sizes", args.sizes,
            "--episodes", str(args.episodes), "--seed", str(args.seed)]
    (out / "command.txt").write_text("skypilot bench fleet " + " ".join(shlex.quote(a) for a in argv) + "\n")
    print(table, end="")
    print(f"wrote {out / 'results.json'}, {out / 'table.md'} in {time.perf_counter() - t0:.0f} s")
    return 0
