"""``skypilot bench``: the benchmarks (Table I, instruction following, the LLM ablation, large
fields, the fleet) and the studies (``skypilot.commands.bench_studies``).

``table1`` writes ``results.json`` (per family, density and planner: CR, DR, CSI, path length,
latency, walk length against the proved minimum, operating points, the CR-DR trade-off,
receding-horizon replans, latency growth), ``table.md`` (the paper's rows beside ours) and
plots. Every verb that writes a folder leaves ``provenance.json`` in it after a successful run
(the command that reproduces it, date, commit, machine load); the studies put the same fields
in their JSON.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable
from pathlib import Path

from skypilot.commands.bench_studies import STUDIES, provenance
from skypilot.commands.bench_studies import register as register_studies
from skypilot.errors import RefusedInputError
from skypilot.validation import SizeLimits, check_int, check_map_size, check_number, check_plannable


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("bench", help="benchmarks: the paper's Table I, instruction following, large fields, fleet, studies")
    sub = p.add_subparsers(dest="bench_command", metavar="BENCH")
    sub.required = True
    t = sub.add_parser("table1", help="CR / DR / CSI / latency per obstacle density (paper Table I)")
    t.add_argument("--episodes", type=int, default=None, help="episodes per family and density (default: config, 50)")
    t.add_argument("--seed", type=int, default=None, help="benchmark seed (default: config, 0)")
    t.add_argument("--out", required=True, help="output directory")
    t.add_argument("--config", default=None, help="bench YAML (default config/bench/table1.yaml)")
    t.add_argument("--families", default=None, help="comma list, e.g. blocks,scattered")
    t.add_argument("--densities", default=None, help="comma list of sparse,medium,dense")
    t.add_argument("--size", default=None, help="map size WxH (default 10x10)")
    t.add_argument("--no-reference", action="store_true", help="skip the exact solver (fast run)")
    t.add_argument("--reference-time-limit", type=float, default=None, help="seconds per reference solve (default 60)")
    t.add_argument("--jobs", type=int, default=1, help="worker processes for the reference solver")
    t.add_argument("--reference-cache", default=None, metavar="JSON", help="reuse / store reference results per episode")
    t.add_argument("--quick", action="store_true", help="smoke run: no latency growth beyond 16 x 16, 2 RH episodes, short c2 sweep")
    t.add_argument("--no-plots", action="store_true")
    t.add_argument("--dr-budget", action="store_true",
                   help="only the operating points: grounded @ DR <= the paper's DR (every mission, and shared by the run's missions) beside the c2 rows")
    t.add_argument("--seeds", default=None, metavar="LIST",
                   help="operating points (as --dr-budget) on each of these seeds, e.g. 0,11,12,13,14; reports each seed and the worst")
    t.add_argument("--no-progress", action="store_true", help="no progress bar")
    t.set_defaults(func=_table1)
    i = sub.add_parser("instructions", help="instruction following: mean E per directive kind, CR, DR (mission vs grounded)")
    i.add_argument("--episodes", type=int, default=20, help="instructions per family and density (default 20)")
    i.add_argument("--seed", type=int, default=0, help="seed of the maps and the instruction set (default 0)")
    i.add_argument("--out", required=True, help="output directory (results.json, table.md)")
    i.add_argument("--families", default=None, help="comma list, e.g. blocks,scattered")
    i.add_argument("--densities", default=None, help="comma list of sparse,medium,dense")
    i.add_argument("--no-rh", action="store_true", help="leave out the receding-horizon row")
    i.add_argument("--planner", default="mission,grounded",
                   help="comma list of planners (default mission,grounded; e.g. mission,llm)")
    i.add_argument("--model", default="", help="planner llm: the model directory")
    i.add_argument("--no-progress", action="store_true", help="no progress bar")
    i.add_argument("--reader", default="", help="instead: score instruction readers (comma list of rules, llm, "
                   "rules_then_llm) on the held-out set (skypilot.bench.reading)")
    i.add_argument("--heldout", default="", help="--reader: the held-out YAML (default config/instructions/heldout.yaml)")
    i.set_defaults(func=_instructions)
    m = sub.add_parser("llm", help="the ablation: untrained / trained model with / without the map-aware decoder, + MCTS, grounded")
    from skypilot.bench.llm import add_arguments as llm_arguments  # noqa: PLC0415 (no torch import at parse time)

    llm_arguments(m)
    m.set_defaults(func=_llm)
    _register_scale(sub)
    from skypilot.bench.fleet_cli import register as register_fleet  # noqa: PLC0415

    register_fleet(sub)
    register_studies(sub)
    _record_runs(sub)


def _record_runs(sub: argparse._SubParsersAction) -> None:
    """Every verb that writes a folder (``--out``) and is not a study (which records itself in
    its JSON) leaves ``provenance.json`` there after a successful run: the command that
    reproduces it, the date, the commit and the machine's load."""
    for verb, parser in sub.choices.items():
        if verb not in STUDIES:
            parser.set_defaults(func=_recorded(verb, parser, parser.get_default("func")))


def _recorded(verb: str, parser: argparse.ArgumentParser, func: Callable[[argparse.Namespace], int]
              ) -> Callable[[argparse.Namespace], int]:
    def run(args: argparse.Namespace) -> int:
        record = provenance(f"skypilot bench {verb}", parser, args)
        rc = int(func(args) or 0)
        out = Path(str(getattr(args, "out", "") or ""))
        if rc == 0 and str(out) not in ("", ".") and out.is_dir():
            (out / "provenance.json").write_text(json.dumps(record, indent=2) + "\n")
        return rc

    return run


MAX_EPISODES = 100_000
MAX_JOBS = 256


def _check_common(args: argparse.Namespace) -> None:
    """Numbers and names every bench takes, refused before any work starts."""
    from skypilot.grid import DENSITIES, FAMILIES  # noqa: PLC0415

    if args.episodes is not None:
        check_int("--episodes", args.episodes, 1, MAX_EPISODES)
    if args.seed is not None:
        check_int("--seed", args.seed, 0, 2**63 - 1)
    for flag, value, known in (("--families", args.families, FAMILIES), ("--densities", args.densities, DENSITIES)):
        if value is None:
            continue
        names = tuple(v.strip() for v in value.split(",") if v.strip())
        if not names:
            raise RefusedInputError(f"{flag}: expected a comma list of {', '.join(known)}, got {value!r}")
        bad = [n for n in names if n not in known]
        if bad:
            raise RefusedInputError(f"{flag}: unknown {'map family' if flag == '--families' else 'density'} "
                                    f"{bad[0][:40]!r}; known: {', '.join(known)}")


def _llm(args: argparse.Namespace) -> int:
    from skypilot.bench.llm import run_cli  # noqa: PLC0415

    _check_common(args)
    return run_cli(args)


def _instructions(args: argparse.Namespace) -> int:
    from skypilot.bench.instructions import run_cli  # lazy: keep `skypilot --help` light

    if args.reader:  # reading, not flying: the held-out set (skypilot.bench.reading)
        from skypilot.bench.reading import run_cli as run_reading  # noqa: PLC0415

        return run_reading(args)
    _check_common(args)
    return run_cli(args)


def _seeds_arg(text: str) -> list[int]:
    try:
        seeds = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise RefusedInputError(f"--seeds: expected a comma list of seeds like 0,11,12, got {text[:40]!r}") from None
    if not seeds:
        raise RefusedInputError(f"--seeds: expected a comma list of seeds like 0,11,12, got {text[:40]!r}")
    for s in seeds:
        check_int("--seeds", s, 0, 2**63 - 1)
    if len(set(seeds)) != len(seeds):
        raise RefusedInputError(f"--seeds: seed {next(s for s in seeds if seeds.count(s) > 1)} is given twice")
    return seeds


def _budget_points(cfg, seeds: list[int], out: Path, progress: bool) -> int:
    """--dr-budget / --seeds: the operating-point rows only, per seed, and the worst seed."""
    from skypilot.bench.table1_budget import run_seeds, write_seeds  # noqa: PLC0415

    t0 = time.perf_counter()
    doc = run_seeds(cfg, seeds, log=lambda s: print(s, file=sys.stderr) if progress else None)
    files = write_seeds(doc, out)
    for fam, by_d in doc["worst"].items():
        for d, rows in by_d.items():
            for name, w in rows.items():
                print(f"{fam:9s} {d:6s} {name:18s} worst seed {w['seed']}: CR {100 * w['cr']:6.2f}  DR {100 * w['dr']:5.2f}  "
                      f"beats the paper on every seed: {'yes' if w['beats_on_every_seed'] else 'no'}")
    print(f"wrote {', '.join(str(f) for f in files)} in {time.perf_counter() - t0:.0f} s")
    return 0


def _table1(args: argparse.Namespace) -> int:
    import yaml  # noqa: PLC0415

    from skypilot.bench.config import Table1Config
    from skypilot.bench.table1 import run_table1, write_outputs

    _check_common(args)
    check_int("--jobs", args.jobs, 1, MAX_JOBS)
    seeds = _seeds_arg(args.seeds) if args.seeds is not None else None
    if seeds is not None and args.seed is not None:
        raise RefusedInputError("--seed and --seeds: give one")
    if args.reference_time_limit is not None:
        check_number("--reference-time-limit", args.reference_time_limit, 0.0, 86_400.0, lo_open=True)
    over: dict = {"episodes": args.episodes, "seed": args.seed, "jobs": args.jobs, "reference_cache": args.reference_cache}
    if args.families:
        over["families"] = tuple(f.strip() for f in args.families.split(",") if f.strip())
    if args.densities:
        over["densities"] = tuple(d.strip() for d in args.densities.split(",") if d.strip())
    if args.size:
        try:
            w, h = (int(v) for v in args.size.lower().split("x"))
        except ValueError:
            raise RefusedInputError(f"--size: expected WxH like 10x10, got {args.size[:40]!r}") from None
        limits = SizeLimits.load()
        check_map_size(w, h, limits, what="--size")
        if w < 2 or h < 2:
            raise RefusedInputError(f"--size: maps are at least 2 x 2, got {w} x {h}")
        check_plannable(w * h, limits)
        over["size"] = (w, h)
    try:
        cfg = Table1Config.load(args.config, **over)
    except yaml.YAMLError as exc:
        raise RefusedInputError(f"--config {args.config}: not YAML ({' '.join(str(exc).split())[:120]})") from None
    except (KeyError, TypeError, AttributeError) as exc:  # a YAML of the wrong shape
        raise RefusedInputError(f"--config {args.config}: not a bench config ({type(exc).__name__}: {exc})") from None
    if args.no_reference:
        cfg.planners.pop("reference", None)
    elif args.reference_time_limit is not None and "reference" in cfg.planners:
        cfg.planners["reference"] = {**cfg.planners["reference"], "time_limit_s": args.reference_time_limit}
    if args.quick:
        cfg.growth_sizes = tuple(s for s in cfg.growth_sizes if s <= 16) or (10,)
        cfg.growth_episodes = 1
        cfg.rh_episodes = min(cfg.rh_episodes, 2)
        cfg.tradeoff_c2 = tuple(cfg.tradeoff_c2[:: max(1, len(cfg.tradeoff_c2) // 3)])
    if seeds is not None or args.dr_budget:
        return _budget_points(cfg, seeds or [cfg.seed], Path(args.out), progress=not args.no_progress)
    t0 = time.perf_counter()
    doc = run_table1(cfg, progress=not args.no_progress, log=lambda s: print(s, file=sys.stderr))
    files = write_outputs(doc, Path(args.out), plots=not args.no_plots)
    _print_summary(doc)
    print(f"wrote {', '.join(str(f) for f in files)} in {time.perf_counter() - t0:.0f} s")
    return 0


def _print_summary(doc: dict) -> None:
    for fam, by_d in doc["summary"].items():
        for d, by_p in by_d.items():
            for p, s in by_p.items():
                print(f"{fam:9s} {d:6s} {p:12s} CR {100 * s['cr_mean']:6.2f}  DR {100 * s['dr_mean']:5.2f}  CSI {100 * s['csi']:6.2f}  "
                      f"len {s['path_length_mean']:6.1f}  p50 {1e3 * s['latency_p50_s']:8.2f} ms  invalid {s['invalid_plans']}")
    for fam, by_d in doc.get("walk_vs_reference", {}).items():
        for d, by_p in by_d.items():
            for p, w in by_p.items():
                print(f"{fam:9s} {d:6s} {p} vs reference: +{100 * w['excess_mean']:.2f} % moves, DR {w['dr_minus_reference_pp']:+.2f} pp, proved {w['reference_proved']}/{w['episodes']}")
    for fam, by_d in doc.get("operating_points", {}).items():
        for d, o in by_d.items():
            print(f"{fam:9s} {d:6s} operating point c2={o['c2']:g}: CR {100 * o['cr']:.2f} DR {100 * o['dr']:.2f} "
                  f"vs paper {100 * o['paper_cr']:.2f} / {100 * o['paper_dr']:.2f}: {'beats' if o['beats_paper'] else 'does not beat'}")
    for fam, by_d in doc.get("dr_budget_points", {}).items():
        for d, rows in by_d.items():
            for name, o in rows.items():
                print(f"{fam:9s} {d:6s} {name}: CR {100 * o['cr']:.2f} DR {100 * o['dr']:.2f} "
                      f"vs paper {100 * o['paper_cr']:.2f} / {100 * o['paper_dr']:.2f}: {'beats' if o['beats_paper'] else 'does not beat'}")
    for fam, by_d in doc.get("receding_horizon", {}).items():
        for d, r in by_d.items():
            print(f"{fam:9s} {d:6s} receding horizon: replan p50 {1e3 * r['replan_p50_s']:.2f} ms p95 {1e3 * r['replan_p95_s']:.2f} ms, CR {100 * r['cr_mean']:.2f} DR {100 * r['dr_mean']:.2f}")
    if "plans_sha" in doc:  # equal digests: two runs made the same plans (compare an idle run with a loaded one)
        sha = doc["plans_sha"]
        capped = sum(s.get("capped_plans", 0) for by_d in doc["summary"].values() for by_p in by_d.values() for s in by_p.values())
        print(f"plans sha {sha['all']} (table {sha['table']}, trade-off {sha['tradeoff']}, receding horizon {sha['receding_horizon']}, "
              f"latency growth {sha['latency_growth']}); plans cut by the wall-clock cap: {capped}")


# --- scale: large fields (skypilot.bench.scale) -------------------------------------------------
def _register_scale(sub: argparse._SubParsersAction) -> None:
    c = sub.add_parser("scale", help="large fields 10 x 10 .. 200 x 200: moves vs lower bound and LKH-3, time, peak memory, warm replans")
    c.add_argument("--out", required=True, help="output directory (results.json, table.md, scale.png)")
    c.add_argument("--sizes", default="10,32,64,100,200", help="comma list of field sides (default 10,32,64,100,200)")
    c.add_argument("--families", default="blocks,scattered", help="comma list of blocks,scattered")
    c.add_argument("--fractions", default="0.15,0.30", help="comma list of obstacle fractions (default 0.15,0.30)")
    c.add_argument("--episodes", type=int, default=3, help="fields per size, family and fraction (default 3)")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--no-lkh", action="store_true", help="leave LKH-3 out (it runs only where elkai is installed)")
    c.add_argument("--lkh-time-limit", type=float, default=1.0, help="LKH-3 TIME_LIMIT in seconds (default 1)")
    c.add_argument("--lkh-cache", default=None, metavar="JSON", help="reuse / store LKH-3 results per field (its set-up takes minutes at 100 x 100)")
    c.add_argument("--lkh-cache-only", action="store_true", help="LKH-3 only where --lkh-cache has the field (no new LKH runs)")
    c.add_argument("--warm-steps", type=int, default=20, help="receding-horizon replans measured per field from 32 x 32 on (default 20)")
    c.add_argument("--no-plots", action="store_true")
    c.set_defaults(func=_scale)


def _scale(args: argparse.Namespace) -> int:
    from skypilot.bench.config import ScaleConfig  # noqa: PLC0415
    from skypilot.bench.scale import run_scale, table_md, write_outputs  # noqa: PLC0415
    from skypilot.grid import FAMILIES  # noqa: PLC0415

    def ints(flag: str, value: str, lo: int, hi: int) -> tuple[int, ...]:
        try:
            vals = tuple(int(v) for v in value.split(",") if v.strip())
        except ValueError:
            raise RefusedInputError(f"{flag}: expected a comma list of integers, got {value[:40]!r}") from None
        if not vals:
            raise RefusedInputError(f"{flag}: expected a comma list of integers, got {value[:40]!r}")
        return tuple(check_int(flag, v, lo, hi) for v in vals)

    sizes = ints("--sizes", args.sizes, 4, 512)
    fams = tuple(f.strip() for f in args.families.split(",") if f.strip())
    bad = [f for f in fams if f not in FAMILIES]
    if not fams or bad:
        raise RefusedInputError(f"--families: unknown map family {(bad or [args.families])[0][:40]!r}; known: {', '.join(FAMILIES)}")
    try:
        fracs = tuple(float(v) for v in args.fractions.split(",") if v.strip())
    except ValueError:
        raise RefusedInputError(f"--fractions: expected a comma list of numbers, got {args.fractions[:40]!r}") from None
    if not fracs:
        raise RefusedInputError(f"--fractions: expected a comma list of numbers, got {args.fractions[:40]!r}")
    for f in fracs:
        check_number("--fractions", f, 0.0, 0.5)
    check_int("--episodes", args.episodes, 1, MAX_EPISODES)
    check_int("--seed", args.seed, 0, 2**31 - 1)
    check_number("--lkh-time-limit", args.lkh_time_limit, 0.0, 3600.0, lo_open=True)
    check_int("--warm-steps", args.warm_steps, 0, 10_000)
    cfg = ScaleConfig(sizes=sizes, families=fams, fractions=fracs, episodes=args.episodes, seed=args.seed, lkh=not args.no_lkh,
                      lkh_time_limit_s=args.lkh_time_limit, lkh_cache=args.lkh_cache, lkh_cache_only=args.lkh_cache_only, warm_steps=args.warm_steps)
    t0 = time.perf_counter()
    doc = run_scale(cfg, log=lambda s: print(s, file=sys.stderr, flush=True))
    files = write_outputs(doc, Path(args.out), plots=not args.no_plots)
    print(table_md(doc), end="")
    if cfg.lkh and not doc["lkh_installed"]:
        print("LKH-3 column empty: elkai is not installed (pip install -r requirements/bench.txt)")
    print(f"wrote {', '.join(str(f) for f in files)} in {time.perf_counter() - t0:.0f} s")
    return 0
