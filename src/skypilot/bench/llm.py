"""``skypilot bench llm``: the paper's ablation (Fig. 6) in our terms, and what decoding costs.

Rows over the Table I maps (same seeds, same starts): the model's own single answer, untrained
and trained, with and without the map-aware decoder (:mod:`skypilot.llm.constrained`; an
invalid answer is a failed mission); trained with a revisit penalty; the ``llm`` planner as
the node flies it (validator, repair, grounded completion); trained + MCTS at test time; a
LoRA model when configured; ``grounded`` and ``greedy``. Per row: CR, DR, SR, CSI, moves
against the proved minimum (the ``reference`` walks ``bench table1`` caches), the share of
episodes with fewer moves than greedy, latency p50 / p95, tokens and tokens/s.

``costs``: the decoder's per-token price on a fresh model of about 4 M parameters for whole
10 x 10 plans: the forward pass, the constraint's share in the lean loop and as a
``LogitsProcessor`` in ``model.generate``, and the processor on a Qwen-sized vocabulary.
Rows and figures: docs/llm_planner.md.
"""

from __future__ import annotations

import json
import statistics
import time
from pathlib import Path
from typing import Any

# the ablation's pieces, re-exported: rows and the paper's figures, decode costs, the report
from skypilot.bench.config import REPO, LLMBenchConfig
from skypilot.bench.llm_costs import decode_costs
from skypilot.bench.llm_report import render_table, summary_lines, write_outputs
from skypilot.bench.llm_rows import PAPER_DENSE, ROWS

# light imports only: `skypilot` registers this module's arguments at every start
from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.llm.backend import Action, Completion, GenerationParams, PlanningContext
from skypilot.llm.loading import load_tokenizer


def _resolve(path: str | None) -> str | None:
    if not path:
        return None
    p = Path(path)
    return str(p if p.is_absolute() or p.exists() else REPO / p)


# --- one episode -----------------------------------------------------------------------------
def _record(grid: GridMap, start: Cell, cells: list[Cell], valid: bool, latency_s: float,
            new_tokens: int = 0, tokens_per_s: float = 0.0, **extra: Any) -> dict[str, Any]:
    m = evaluate_trajectory(grid, [start, *cells])
    ok = valid and m.success
    return {"cr": m.coverage_rate, "dr": m.duplicate_rate, "success": ok, "csi": m.coverage_rate if ok else 0.0,
            "path_length": m.path_length, "latency_s": latency_s, "new_tokens": new_tokens,
            "tokens_per_s": tokens_per_s, **extra}


def _raw(planner: Any, grid: GridMap, start: Cell) -> dict[str, Any]:
    """The model's own answer: one A1 generation, nothing repaired or completed."""
    from skypilot.llm.constrained import MapConstraint

    t0 = time.perf_counter()
    c = MapConstraint.build(grid, None, start, moves_per_cell=planner.moves_per_cell)
    ctx = PlanningContext(grid, CoverageState.empty(grid), start)
    a = planner._generate(planner.lm, ctx, c)
    wall = time.perf_counter() - t0
    return _record(grid, start, a.cells, not a.problems, wall, a.new_tokens, a.tokens_per_s,
                   problems=a.problems[:2], model_moves=len(a.cells))


def _planned(planner: Any, grid: GridMap, start: Cell) -> dict[str, Any]:
    t0 = time.perf_counter()
    plan = planner.plan(grid, None, start)
    wall = time.perf_counter() - t0
    ex = plan.extras or {}
    return _record(grid, start, list(plan.cells), not validate_plan(grid, start, plan.cells), wall,
                   int(ex.get("new_tokens", 0)), float(ex.get("tokens_per_s", 0.0)), path=ex.get("path", plan.planner))


class ConstrainedLLMBackend:
    """An :class:`~skypilot.llm.backend.LLMBackend` over a local model with the map-aware
    decoder, for MCTS at test time: A1-A3 are constrained (sampled under the call's seed) on
    the context's map; A4 is not asked of the model (it was trained on A1 answers only): the
    answer says CONTINUE and the search computes E itself (``compliance_from: computed``)."""

    name = "constrained"

    def __init__(self, model_dir: str, moves_per_cell: float = 3.0, threads: int = 1):
        from skypilot.planners.llm import LLMPlanner

        self.model = model_dir
        self.planner = LLMPlanner(model=model_dir, moves_per_cell=moves_per_cell, threads=threads)

    def chat(self, messages: Any, params: GenerationParams = GenerationParams(),
             context: PlanningContext | None = None) -> Completion:
        from skypilot.llm.constrained import MapConstraint, WalkTracker
        from skypilot.llm.decode import decode, prompt_ids, torch_threads

        t0 = time.perf_counter()
        if context is None or context.action is Action.EVALUATE:
            return Completion("CONTINUE", 0, 1, time.perf_counter() - t0, self.name, self.model)
        lm = self.planner.lm
        c = MapConstraint.build(context.grid, context.coverage, context.start, context.spec, context.no_fly,
                                horizon=context.horizon, moves_per_cell=self.planner.moves_per_cell)
        if lm.answer_format != "moves":  # the egocentric format reads observations, not the A1-A3 text
            from dataclasses import replace

            sampler = replace(self.planner, temperature=params.temperature, top_k=params.top_k, top_p=params.top_p,
                              seed=params.seed, model="")
            r = sampler._generate_ego(lm, context, c)
            return Completion(r.text, r.prompt_tokens, r.new_tokens, time.perf_counter() - t0, self.name, self.model)
        ids = prompt_ids(lm.tokenizer, messages)
        with lm.lock, torch_threads(self.planner.threads):
            r = decode(lm.model, ids, lm.tokens, WalkTracker(c, lm.tokens), temperature=params.temperature,
                       top_k=params.top_k, top_p=params.top_p, seed=params.seed, tokenizer=lm.tokenizer)
        return Completion(r.text, r.prompt_tokens, r.new_tokens, time.perf_counter() - t0, self.name, self.model)


def _mcts(backend: ConstrainedLLMBackend, cfg: LLMBenchConfig) -> Any:
    from skypilot.planners.mcts import MCTS, MCTSConfig

    mc = MCTSConfig.load(None, rollouts=cfg.mcts_rollouts)
    mc.compliance_from = "computed"
    mc.generation = {**mc.generation, "temperature": cfg.mcts_temperature}
    return MCTS(mc, backend)


def _mcts_one(engine: Any, grid: GridMap, start: Cell, seed: int) -> dict[str, Any]:
    t0 = time.perf_counter()
    res = engine.search(grid, CoverageState.empty(grid), start, None, frozenset(), seed)
    wall = time.perf_counter() - t0
    cells = list(res.best_cells)
    return _record(grid, start, cells, res.best is not None and not validate_plan(grid, start, cells), wall,
                   int(res.stats.completion_tokens) if hasattr(res.stats, "completion_tokens") else 0, 0.0,
                   nodes=len(res.nodes) - 1, calls=int(res.stats.calls))


# --- the run ---------------------------------------------------------------------------------
def _untrained_dir(trained: str, seed: int, out: Path) -> str:
    """The trained model's architecture and tokenizer with random weights (seeded)."""
    import torch
    from transformers import AutoConfig, AutoModelForCausalLM

    d = out / f"untrained-seed{seed}"
    if (d / "config.json").is_file():
        return str(d)
    cfg = AutoConfig.from_pretrained(trained, local_files_only=True)
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        model = AutoModelForCausalLM.from_config(cfg)
    d.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(str(d))
    load_tokenizer(trained).save_pretrained(str(d))
    from skypilot.llm.ego import read_format, write_format

    write_format(d, read_format(trained))  # the untrained row speaks the trained model's format
    return str(d)


def _reference(cfg: LLMBenchConfig) -> dict[str, Any]:
    path = _resolve(cfg.reference_cache)
    if not path or not Path(path).is_file():
        return {}
    return json.loads(Path(path).read_text())


def _ref_key(f: str, d: str, e: int, cfg: LLMBenchConfig) -> str:
    return f'{f}/{d}/{e}/seed{cfg.seed}/{cfg.size[0]}x{cfg.size[1]}/{{"time_limit_s": 60}}'


def run_llm_bench(cfg: LLMBenchConfig, out: Path, progress: bool = True, log: Any = print) -> dict[str, Any]:
    out.mkdir(parents=True, exist_ok=True)
    rows = [r for r in cfg.rows if r in ROWS]
    needs_model = any(r not in ("grounded", "greedy") for r in rows)
    trained = _resolve(cfg.model) if needs_model else None
    if trained and not (Path(trained) / "config.json").is_file():
        raise RefusedInputError(f"trained model {trained} not found (make model, or --model DIR)")
    lora = _resolve(cfg.lora_model)
    rows = _rows_for(rows, trained, lora, log)
    makers = _makers(cfg, rows, trained, lora, out)
    records = _run_rows(cfg, rows, makers, progress)
    summary = {f: {d: {r: summarise(records[f][d][r], records[f][d].get("greedy")) for r in records[f][d]}
                   for d in cfg.densities} for f in cfg.families}
    doc = {
        "config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.__dict__.items()},
        "models": {"trained": trained, "untrained": makers["untrained"][0].model if "untrained" in makers else None,
                   "parameters": makers["trained"][0].lm.parameters if "trained" in makers else None},
        "summary": summary,
        "paper_dense": PAPER_DENSE,
        "episodes": records,
    }
    return doc


def _rows_for(rows: list[str], trained: str | None, lora: str | None, log: Any) -> list[str]:
    """The rows this run can make: the baselines only without a trained model; no revisit
    penalty for an egocentric model, no best-of-8 for a moves-format one; no lora row without one."""
    if not trained:
        rows = [r for r in rows if r in ("grounded", "greedy")]
    if trained:
        from skypilot.llm.ego import read_format

        if read_format(trained) != "moves" and "trained, revisit penalty" in rows:
            rows.remove("trained, revisit penalty")  # the penalty biases the paper format's decoder only
            log("bench llm: the model speaks the egocentric format: no revisit-penalty row")
        if read_format(trained) == "moves" and "trained, best of 8" in rows:
            rows.remove("trained, best of 8")  # batched best-of-N is the egocentric decoder's
    if not lora:
        rows = [r for r in rows if r != "lora"]
    return rows


def _makers(cfg: LLMBenchConfig, rows: list[str], trained: str | None, lora: str | None, out: Path) -> dict[str, Any]:
    """Row name -> (planner or MCTS engine, how one plan is run); drops "trained + MCTS" from
    ``rows`` when its backend cannot be built here."""
    from skypilot.planners import make_planner
    from skypilot.planners.llm import LLMPlanner

    makers: dict[str, Any] = {}
    if trained:
        untrained = _untrained_dir(trained, cfg.untrained_seed, out)
        kw: dict[str, Any] = {"moves_per_cell": cfg.moves_per_cell, "threads": cfg.threads}
        makers = {
            "untrained": (LLMPlanner(model=untrained, **kw), _raw),
            "untrained, no mask": (LLMPlanner(model=untrained, constrained=False, **kw), _raw),
            "trained": (LLMPlanner(model=trained, **kw), _raw),
            "trained, no mask": (LLMPlanner(model=trained, constrained=False, **kw), _raw),
            "trained, best of 8": (LLMPlanner(model=trained, samples=8, **kw), _raw),
            "trained, revisit penalty": (LLMPlanner(model=trained, revisit_penalty=cfg.revisit_penalty, **kw), _raw),
            "llm planner": (LLMPlanner(model=trained, **kw), _planned),
        }
        if lora:
            makers["lora"] = (LLMPlanner(model=lora, **kw), _raw)
        if "trained + MCTS" in rows:
            try:
                makers["trained + MCTS"] = (_mcts(ConstrainedLLMBackend(trained, cfg.moves_per_cell, cfg.threads), cfg), None)
            except ImportError:
                rows.remove("trained + MCTS")
    grounded = {} if cfg.grounded_search_nodes is None else {"search_nodes": cfg.grounded_search_nodes}
    makers["grounded"] = (make_planner("grounded", **grounded), _planned)
    makers["greedy"] = (make_planner("greedy"), _planned)
    for unc in ("untrained, no mask", "trained, no mask", "lora"):
        if unc in makers:  # an unconstrained answer may babble: stop a little past the move limit
            makers[unc][0].max_new_tokens = int(cfg.moves_per_cell * cfg.size[0] * cfg.size[1]) + 8
    return makers


def _run_rows(cfg: LLMBenchConfig, rows: list[str], makers: dict[str, Any], progress: bool) -> dict[str, dict[str, dict[str, list[dict[str, Any]]]]]:
    """Every row's plans on every family x density's episode maps: family -> density -> row -> records."""
    from skypilot.bench.episode import episode_map
    from skypilot.progress import progress as progress_bar

    cells = [(f, d) for f in cfg.families for d in cfg.densities]
    n_mcts = min(cfg.mcts_episodes, cfg.episodes)
    total = sum(cfg.episodes if r != "trained + MCTS" else n_mcts for r in rows) * len(cells)
    bar = progress_bar(total=total, desc="bench llm", unit="plan", disable=not progress)
    ref = _reference(cfg)
    records: dict[str, dict[str, dict[str, list[dict[str, Any]]]]] = {f: {d: {} for d in cfg.densities} for f in cfg.families}
    for f, d in cells:
        maps = [episode_map(f, d, e, cfg.seed, cfg.size) for e in range(cfg.episodes)]
        for r in rows:
            obj, run = makers[r]
            recs = []
            for e, (grid, start) in enumerate(maps):
                if r == "trained + MCTS":
                    if e >= n_mcts:
                        break
                    rec = _mcts_one(obj, grid, start, cfg.seed * 1000 + e)
                else:
                    rec = run(obj, grid, start)
                rr = ref.get(_ref_key(f, d, e, cfg))
                if rr and rr.get("optimal"):
                    rec["reference_moves"] = int(rr["path_length"])
                rec["episode"] = e
                recs.append(rec)
                bar.update(1)
            records[f][d][r] = recs
            bar.set_postfix_str(f"{f}/{d} {r}")
    bar.close()
    return records


def summarise(recs: list[dict[str, Any]], greedy: list[dict[str, Any]] | None) -> dict[str, Any]:
    if not recs:
        return {}
    lat = sorted(r["latency_s"] for r in recs)
    complete = [r for r in recs if r["success"] and r["cr"] >= 1.0 - 1e-9]
    ratios = [r["path_length"] / r["reference_moves"] for r in complete if r.get("reference_moves")]
    by_ep = {g["episode"]: g for g in (greedy or [])}
    fewer = [r["path_length"] < by_ep[r["episode"]]["path_length"] for r in complete if r["episode"] in by_ep]
    tps = [r["tokens_per_s"] for r in recs if r.get("tokens_per_s")]
    return {
        "episodes": len(recs),
        "cr_mean": statistics.fmean(r["cr"] for r in recs),
        "dr_mean": statistics.fmean(r["dr"] for r in recs),
        "sr": statistics.fmean(1.0 if r["success"] else 0.0 for r in recs),
        "csi": statistics.fmean(r["csi"] for r in recs),
        "complete_share": len(complete) / len(recs),
        "moves_vs_min_mean": statistics.fmean(ratios) if ratios else None,
        "moves_vs_min_n": len(ratios),
        "fewer_than_greedy_share": (sum(fewer) / len(recs)) if greedy and fewer is not None else None,
        "latency_p50_s": lat[len(lat) // 2],
        "latency_p95_s": lat[min(len(lat) - 1, int(0.95 * len(lat)))],
        "new_tokens_mean": statistics.fmean(r.get("new_tokens", 0) for r in recs),
        "tokens_per_s_mean": statistics.fmean(tps) if tps else None,
    }


# --- decode costs ----------------------------------------------------------------------------


def add_arguments(p: Any) -> None:
    p.add_argument("--model", default=None, metavar="DIR", help="trained model directory (default: config, models/skypilot-tiny)")
    p.add_argument("--lora-model", default=None, metavar="DIR", help="a LoRA-tuned model directory (merged) for the LoRA row")
    p.add_argument("--episodes", type=int, default=None, help="episodes per family and density (default: config, 50)")
    p.add_argument("--mcts-episodes", type=int, default=None, help="episodes per cell for the trained + MCTS row (default 5)")
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--families", default=None, help="comma list, e.g. blocks,scattered")
    p.add_argument("--densities", default=None, help="comma list of sparse,medium,dense")
    p.add_argument("--rows", default=None, help=f"comma list of rows (default all): {', '.join(ROWS)}")
    p.add_argument("--config", default=None, help="bench YAML (default config/bench/llm.yaml)")
    p.add_argument("--out", required=True, help="output directory (results.json, table.md, ablation.png)")
    p.add_argument("--costs-only", action="store_true", help="only the decoding-cost measurement")
    p.add_argument("--no-costs", action="store_true", help="skip the decoding-cost measurement")
    p.add_argument("--no-plots", action="store_true")
    p.add_argument("--merge-into", default=None, metavar="DIR",
                   help="put this run's rows (but greedy, their reference) into DIR's results.json, table.md and plot")
    p.add_argument("--no-progress", action="store_true")


def run_cli(args: Any) -> int:
    import sys

    def split(v: str | None) -> tuple[str, ...] | None:
        return None if v is None else tuple(x.strip() for x in v.split(",") if x.strip())

    rows = split(args.rows)
    if rows:
        bad = [r for r in rows if r not in ROWS]
        if bad:
            raise RefusedInputError(f"--rows: unknown row {bad[0][:40]!r}; known: {', '.join(ROWS)}")
    if args.mcts_episodes is not None and args.mcts_episodes < 0:
        raise RefusedInputError(f"--mcts-episodes must be at least 0, got {args.mcts_episodes}")
    cfg = LLMBenchConfig.load(args.config, episodes=args.episodes, seed=args.seed, model=args.model,
                              lora_model=args.lora_model, mcts_episodes=args.mcts_episodes,
                              families=split(args.families), densities=split(args.densities), rows=rows)
    out = Path(args.out)
    t0 = time.perf_counter()

    def log(s: str) -> None:
        print(s, file=sys.stderr)

    if args.costs_only:
        doc: dict[str, Any] = {"config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.__dict__.items()},
                               "models": {}, "summary": {}, "paper_dense": PAPER_DENSE}
    else:
        doc = run_llm_bench(cfg, out, progress=not args.no_progress, log=log)
    if not args.no_costs:
        trained = _resolve(cfg.model)
        doc["costs"] = decode_costs(cfg, trained if trained and Path(trained, "config.json").is_file() else None, log=log)
    files = write_outputs(doc, out, plots=not args.no_plots and not args.costs_only)
    if args.merge_into and not args.costs_only:
        files += _merge_into(Path(args.merge_into), doc, plots=not args.no_plots)
    print("\n".join(summary_lines(doc)))
    print(f"wrote {', '.join(str(f) for f in files)} in {time.perf_counter() - t0:.0f} s")
    return 0


def _merge_into(target: Path, doc: dict[str, Any], plots: bool) -> list[Path]:
    from skypilot.bench.llm_report import merge_rows

    base_file = target / "results.json"
    if not base_file.is_file():
        raise RefusedInputError(f"--merge-into: {base_file} not found")
    try:
        base = json.loads(base_file.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise RefusedInputError(f"--merge-into: {base_file} is not a bench llm results.json ({type(exc).__name__}: {exc})") from None
    missing = [k for k in ("config", "summary", "episodes") if not isinstance(base, dict) or not isinstance(base.get(k), dict)]
    if missing:
        raise RefusedInputError(f"--merge-into: {base_file} is not a bench llm results.json (no {', '.join(missing)})")
    rows = [r for r in doc["config"]["rows"] if r != "greedy"]
    return write_outputs(merge_rows(base, doc, rows), target, plots=plots)


__all__ = ["ConstrainedLLMBackend", "LLMBenchConfig", "ROWS", "add_arguments", "decode_costs", "render_table",
           "run_cli", "run_llm_bench", "summarise", "write_outputs"]
