"""``skypilot train --data DIR|FILE (--model DIR | --config tiny) --out DIR [--lora] [--resume]``:
stage 2, full-parameter SFT on stage-1 samples (loss on the answer tokens only).

Several processes: ``torchrun --nproc_per_node N -m skypilot.train ...`` (same arguments),
FSDP full sharding. Exit 0 when trained, 2 for bad input (missing or empty data, a sample
longer than the context, a tokenizer without one token per move, a run that cannot fit).
"""

from __future__ import annotations

import argparse

from skypilot.errors import RefusedInputError


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", required=True, help="stage-1 JSONL file or a directory of them")
    p.add_argument("--model", default=None, metavar="DIR", help="local model directory (e.g. downloaded Qwen3-4B)")
    p.add_argument("--config", default=None,
                   help="settings: 'tiny' (build a small Qwen3 from scratch), 'paper', or a YAML file")
    p.add_argument("--out", required=True, help="output directory (model, tokenizer, checkpoint, logs)")
    p.add_argument("--lora", action="store_true", help="train LoRA adapters instead of all parameters")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoint in --out")
    p.add_argument("--epochs", type=float, default=None)
    p.add_argument("--max-steps", type=int, default=None, help="optimizer steps (overrides --epochs)")
    p.add_argument("--lr", type=float, default=None)
    p.add_argument("--micro-batch", type=int, default=None, help="samples per process per micro-step")
    p.add_argument("--grad-accum", type=int, default=None, help="micro-steps per optimizer step")
    p.add_argument("--precision", choices=("auto", "bf16", "fp32"), default=None)
    p.add_argument("--save-every", type=int, default=None, help="checkpoint every N optimizer steps")
    p.add_argument("--log-every", type=int, default=None)
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--device", choices=("cpu", "cuda"), default=None, help="default: cuda when present")
    p.add_argument("--device-memory-gb", type=float, default=None, help="memory per device for the fit check")
    p.add_argument("--no-progress", action="store_true")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("train", help="stage 2: full-parameter SFT on stage-1 samples")
    add_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from skypilot.train.config import load_config  # noqa: PLC0415
    from skypilot.train.loop import train  # noqa: PLC0415

    if args.model is None and args.config != "tiny":
        cfg_name = args.config
        if cfg_name is None or cfg_name == "paper":
            raise RefusedInputError("pass --model DIR (a local weights directory) or --config tiny")
    cfg = load_config(args.config, epochs=args.epochs, max_steps=args.max_steps, lr=args.lr,
                      micro_batch=args.micro_batch, grad_accum=args.grad_accum, precision=args.precision,
                      save_every=args.save_every, log_every=args.log_every, seed=args.seed,
                      device_memory_gb=args.device_memory_gb, lora=True if args.lora else None)
    if args.model is not None:
        cfg.model_shape = None  # a weights directory wins over a from-scratch shape
    train(cfg, args.data, args.out, model_dir=args.model, resume=args.resume, progress=not args.no_progress,
          device=args.device)
    return 0
