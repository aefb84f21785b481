"""``skypilot collect --episodes N --out DIR [--backend ...] [--workers K] [--ray ADDRESS]``: stage 1.

Runs the MCTS of ``config/mcts.yaml`` on seeded episodes (``config/collect.yaml``) and writes one
JSONL training sample per episode (see ``skypilot.data.collect``). Resumable: run the same
command again after a kill.
"""

from __future__ import annotations

import argparse
import json
import sys


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("collect", help="stage 1: MCTS episodes -> JSONL training set")
    p.add_argument("--episodes", type=int, required=True, help="episodes to collect (ids start..start+N-1)")
    p.add_argument("--out", required=True, help="output directory (samples.jsonl, summary.json, ...)")
    p.add_argument("--config", default=None, help="collect YAML (default config/collect.yaml)")
    p.add_argument("--seed", type=int, default=None, help="collection seed (default: config, 0)")
    p.add_argument("--start", type=int, default=0, help="first episode index (split a collection over machines)")
    p.add_argument("--backend", default=None, help="proposer | openai | transformers (default: config, proposer)")
    p.add_argument("--model", default=None, help="openai: the served model name (gpt-4o); transformers: the model directory")
    p.add_argument("--base-url", default=None, help="openai backend: server URL, e.g. http://localhost:8000/v1")
    p.add_argument("--rollouts", type=int, default=None, help="MCTS rollouts per episode (default: config)")
    p.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    p.add_argument("--ray", default=None, metavar="ADDRESS", help="spread episodes over Ray ('local' starts Ray here)")
    p.add_argument("--no-cache", action="store_true", help="model backends: no on-disk answer cache")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=_collect)


def _collect(args: argparse.Namespace) -> int:
    from skypilot.data.collect import (
        MAX_EPISODES,
        MAX_INDEX,
        MAX_SEED,
        MAX_WORKERS,
        CollectConfig,
        collect,
        print_summary,
    )
    from skypilot.validation import check_int

    # every number first, each against its range (20-digit counts used to overflow deep inside)
    check_int("--episodes", args.episodes, 1, MAX_EPISODES)
    check_int("--start", args.start, 0, MAX_INDEX)
    check_int("--workers", args.workers, 1, MAX_WORKERS)
    if args.seed is not None:
        check_int("--seed", args.seed, 0, MAX_SEED)
    if args.rollouts is not None:
        check_int("--rollouts", args.rollouts, 1, 100_000)

    over: dict = {"seed": args.seed}
    if args.backend:
        over["backend"] = args.backend
    cfg = CollectConfig.load(args.config, **over)
    opts = dict(cfg.backend_options)
    if args.model:
        opts["model_dir" if cfg.backend == "transformers" else "model"] = args.model
    if args.base_url:
        opts["base_url"] = args.base_url
    cfg.backend_options = opts
    if args.rollouts is not None:
        cfg.mcts = {**cfg.mcts, "rollouts": args.rollouts}
    if args.no_cache:
        cfg.cache = False
    s = collect(cfg, args.episodes, args.out, workers=args.workers, ray_address=args.ray, progress=not args.no_progress,
                log=lambda m: print(m, file=sys.stderr), start_index=args.start)
    if args.json:
        print(json.dumps(s))
    else:
        print_summary(s)
    return 0
