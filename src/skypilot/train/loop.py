"""The SFT loop: full-parameter (or LoRA) training of a causal LM on the answer tokens.

One optimiser step = ``grad_accum`` micro-steps on every process. The loss of a step is the
mean cross-entropy over all answer tokens of the global batch: each process sums its tokens'
losses and divides by the step's global answer-token count (known from the batch plan before
the step), times the world size because FSDP averages gradients over processes. So one
process and N sharded processes compute the same loss and the same update for the same
samples. Checkpoints hold the full model, the tokenizer, optimiser, scheduler and step;
``resume`` continues after a kill with the same batches it would have seen.
"""

from __future__ import annotations

import json
import math
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from skypilot.errors import RefusedInputError
from skypilot.llm.ego import ego_tokenizer, write_format
from skypilot.progress import progress as tqdm
from skypilot.train import batches as B
from skypilot.train.config import TrainConfig
from skypilot.train.data import (
    IGNORE_INDEX,
    DataError,
    check_lengths,
    check_move_alphabet,
    encode_samples,
    read_samples,
)
from skypilot.train.distributed import (
    DistEnv,
    all_reduce_sum,
    barrier,
    full_state,
    init_distributed,
    load_full_state,
    shard_model,
    shutdown,
)
from skypilot.train.log import TrainLog
from skypilot.train.memory import GB, ModelDims, check_fit, device_memory_bytes, estimate_memory
from skypilot.train.model import (
    apply_lora,
    build_model,
    context_length,
    tiny_tokenizer,
    trainable_parameters,
    training_model,
    training_tokenizer,
)

CHECKPOINT = "checkpoint"


@dataclass
class RunResult:
    out_dir: Path
    steps: int
    final_loss: float
    tokens_per_s: float
    samples_per_s: float
    global_batch: int
    memory: dict[str, Any] = field(default_factory=dict)


def lr_factor(step: int, total: int, warmup: int, kind: str, min_ratio: float) -> float:
    """Multiplier of the base lr after ``step`` optimiser steps: linear warm-up from 0, then
    cosine (or linear) decay to ``min_ratio`` at ``total``, or constant."""
    if warmup > 0 and step < warmup:
        return (step + 1) / warmup
    if kind == "constant":
        return 1.0
    progress = min(1.0, (step - warmup) / max(1, total - warmup))
    if kind == "linear":
        return min_ratio + (1.0 - min_ratio) * (1.0 - progress)
    return min_ratio + (1.0 - min_ratio) * 0.5 * (1.0 + math.cos(math.pi * progress))


def resolve_precision(cfg: TrainConfig, device: str) -> str:
    import torch  # noqa: PLC0415

    has_bf16 = device.startswith("cuda") and torch.cuda.is_bf16_supported()
    if cfg.precision == "bf16" and not has_bf16:
        raise RefusedInputError(f"precision bf16: the device {device} has no bf16 support (use fp32 or auto)")
    return "bf16" if cfg.precision == "bf16" or (cfg.precision == "auto" and has_bf16) else "fp32"


def _say(env: DistEnv, text: str) -> None:
    if env.is_main:
        print(text, file=sys.stderr, flush=True)


def _collate(encoded: list, idx: list[int], pad_id: int, device: str) -> tuple[Any, Any, Any]:
    import torch  # noqa: PLC0415

    width = max(len(encoded[i]) for i in idx)
    ids = torch.full((len(idx), width), pad_id, dtype=torch.long)
    labels = torch.full((len(idx), width), IGNORE_INDEX, dtype=torch.long)
    mask = torch.zeros((len(idx), width), dtype=torch.long)
    for row, i in enumerate(idx):
        e = encoded[i]
        n = len(e)
        ids[row, :n] = torch.tensor(e.input_ids)
        labels[row, :n] = torch.tensor(e.labels)
        mask[row, :n] = 1
    return ids.to(device), labels.to(device), mask.to(device)


def prepare(cfg: TrainConfig, data: str | Path, model_dir: str | Path | None, env: DistEnv) -> tuple[Any, Any, list]:
    """Tokenizer, model and encoded data, with every refusal before any training starts."""
    if model_dir is None and cfg.model_shape is None:
        raise RefusedInputError("pass --model DIR (a local weights directory) or --config tiny (build one from scratch)")
    shape = dict(cfg.model_shape or {})
    ctx_len = int(shape.get("max_position_embeddings", 2048))
    if model_dir:
        tokenizer = training_tokenizer(model_dir)
    elif cfg.answer_format != "moves":
        tokenizer = ego_tokenizer(cfg.answer_format, ctx_len)
    else:
        tokenizer = tiny_tokenizer(ctx_len)
    try:
        check_move_alphabet(tokenizer)
    except DataError:
        raise
    except Exception as exc:  # e.g. TokenizerError from skypilot.llm.tokenizer
        raise DataError(f"the tokenizer cannot encode the move alphabet: {exc}") from None
    report = read_samples(data)
    report.say(lambda line: _say(env, line))
    encoded = encode_samples(tokenizer, report.samples, cfg.answer_format)
    model = training_model(model_dir) if model_dir else build_model(shape, tokenizer, seed=cfg.seed)
    max_len = min(cfg.max_seq_len or 10**9, context_length(model, tokenizer))
    check_lengths(encoded, max_len)
    return tokenizer, model, encoded


def memory_check(cfg: TrainConfig, model: Any, encoded: list, env: DistEnv, precision: str) -> dict[str, Any]:
    trainable = trainable_parameters(model) if cfg.lora else None
    dims = ModelDims.of_model(model, trainable)
    sharded = env.world > 1 and cfg.shard != "none"
    est = estimate_memory(dims, world=env.world, sharded=sharded, precision=precision, micro_batch=cfg.micro_batch,
                          seq_len=max(len(e) for e in encoded), gradient_checkpointing=cfg.gradient_checkpointing,
                          flash_attention=env.device.startswith("cuda"))
    if cfg.device_memory_gb is not None:
        device_bytes = cfg.device_memory_gb * GB
    else:
        device_bytes = device_memory_bytes(env.device)
        if not env.device.startswith("cuda"):
            device_bytes /= max(1, env.local_world)  # the local processes share the RAM
    _say(env, f"train: {dims.n_params:,} parameters ({dims.trainable or dims.n_params:,} trainable); {est.describe()}; "
              f"device {device_bytes / GB:.2f} GB")
    check_fit(est, device_bytes, cfg.memory_headroom)
    return {**est.as_dict(), "device_bytes": device_bytes, "n_params": dims.n_params}


def _save_checkpoint(out: Path, model: Any, optimizer: Any, scheduler: Any, tokenizer: Any, state: dict[str, Any],
                     env: DistEnv) -> None:
    """Write out/checkpoint atomically (a kill mid-write leaves the previous one)."""
    import torch  # noqa: PLC0415

    model_sd, optim_sd = full_state(model, optimizer)  # collective
    if env.is_main:
        tmp, final, old = out / f"{CHECKPOINT}.tmp", out / CHECKPOINT, out / f"{CHECKPOINT}.old"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        torch.save(model_sd, tmp / "model_state.pt")
        torch.save(optim_sd, tmp / "optimizer.pt")
        torch.save(scheduler.state_dict(), tmp / "scheduler.pt")
        tokenizer.save_pretrained(str(tmp / "tokenizer"))
        (tmp / "state.json").write_text(json.dumps(state, indent=2, default=str) + "\n")
        shutil.rmtree(old, ignore_errors=True)
        if final.exists():
            final.rename(old)
        tmp.rename(final)
        shutil.rmtree(old, ignore_errors=True)
    barrier(env)


def find_checkpoint(out: Path) -> Path | None:
    for name in (CHECKPOINT, f"{CHECKPOINT}.old"):  # .old survives a kill between the renames
        p = out / name
        if (p / "state.json").is_file():
            return p
    return None


def _export(out: Path, model: Any, optimizer: Any, tokenizer: Any, cfg: TrainConfig, env: DistEnv) -> None:
    """The trained model as a plain transformers directory (what AutoModelForCausalLM loads)."""
    model_sd, _ = full_state(model, optimizer)
    if not env.is_main:
        return
    target = model
    if cfg.lora:
        model.save_pretrained(str(out / "adapter"))
        target = model.merge_and_unload()
        model_sd = None  # type: ignore[assignment]  # dropped to free the memory
    if model_sd is not None:
        if getattr(target.config, "tie_word_embeddings", False):
            model_sd.pop("lm_head.weight", None)  # the embedding's alias, as save_pretrained writes it
        target.save_pretrained(str(out), state_dict=model_sd)
    else:
        target.save_pretrained(str(out))
    tokenizer.save_pretrained(str(out))

    write_format(out, cfg.answer_format)  # which format the model speaks, for skypilot.planners.llm


def train(cfg: TrainConfig, data: str | Path, out: str | Path, model_dir: str | Path | None = None,
          resume: bool = False, progress: bool = True, device: str | None = None) -> RunResult:
    import torch  # noqa: PLC0415

    cfg.check()
    env = init_distributed(device)
    try:
        return _train(cfg, data, Path(out), model_dir, resume, progress, env, torch, tqdm)
    finally:
        shutdown(env)


@dataclass
class _Run:
    """One training run's fixed parts, set up before its first step."""

    cfg: TrainConfig
    env: DistEnv
    torch: Any
    out: Path
    tokenizer: Any
    model: Any
    optimizer: Any
    scheduler: Any
    encoded: list
    lengths: list[int]
    global_micro: int  # samples per micro-step over all processes
    total: int  # optimiser steps of the run
    per_epoch: int
    gb: int  # global batch
    precision: str
    sharded: bool
    memory: dict[str, Any]


@dataclass
class _Progress:
    """Where the run stands (restored from a checkpoint on resume)."""

    step: int = 0
    elapsed_before: float = 0.0  # seconds spent before this process's start (resume)
    tokens: int = 0
    samples: int = 0
    loss: float = float("nan")  # a finished run resumed only re-exports: the checkpoint's loss


def _train(cfg, data, out: Path, model_dir, resume, progress, env: DistEnv, torch, tqdm) -> RunResult:  # noqa: ANN001
    ckpt = find_checkpoint(out)
    if ckpt is not None and not resume:
        raise RefusedInputError(f"{out} already holds a checkpoint (step {json.loads((ckpt / 'state.json').read_text())['step']}); "
                                "pass --resume to continue it or choose a new --out")
    if resume and ckpt is None:
        _say(env, f"train: no checkpoint in {out}; starting from step 0")
    if cfg.lora and env.world > 1:
        raise RefusedInputError("--lora runs on one process here (LoRA of a 4B model fits one 24 GB GPU); drop torchrun")
    torch.manual_seed(cfg.seed)
    run = _setup(cfg, data, out, model_dir, env, torch)
    log = TrainLog(out)
    if env.is_main:
        out.mkdir(parents=True, exist_ok=True)
    barrier(env)
    prog = _Progress()
    if ckpt is not None and resume:
        prog = _restore(run, ckpt, log)
    elif env.is_main:
        log.truncate_after(-1)
    t0 = time.perf_counter()
    _run_steps(run, prog, log, t0, progress, tqdm)
    _export(out, run.model, run.optimizer, run.tokenizer, cfg, env)
    return _finish(run, prog, log, t0, data, model_dir)


def _setup(cfg: TrainConfig, data: str | Path, out: Path, model_dir: str | Path | None, env: DistEnv, torch: Any) -> _Run:
    """Data, model (LoRA, checkpointing, placement, sharding), optimiser and schedule; refusals first."""
    tokenizer, model, encoded = prepare(cfg, data, model_dir, env)
    precision = resolve_precision(cfg, env.device)
    if cfg.lora:
        model = apply_lora(model, cfg.lora_settings)
    memory = memory_check(cfg, model, encoded, env, precision)
    model, sharded = _place_model(cfg, model, env, precision)
    decay = [p for p in model.parameters() if p.requires_grad and p.ndim >= 2]
    no_decay = [p for p in model.parameters() if p.requires_grad and p.ndim < 2]
    optimizer = torch.optim.AdamW([{"params": decay, "weight_decay": cfg.weight_decay},
                                   {"params": no_decay, "weight_decay": 0.0}],
                                  lr=cfg.lr, betas=cfg.betas, eps=cfg.adam_eps)
    lengths = [len(e) for e in encoded]
    global_micro = cfg.micro_batch * env.world
    total = B.total_steps(len(encoded), global_micro, cfg.grad_accum, cfg.epochs, cfg.max_steps)
    per_epoch = B.steps_per_epoch(len(encoded), global_micro, cfg.grad_accum)
    warmup = int(round(cfg.warmup_ratio * total))
    scheduler = torch.optim.lr_scheduler.LambdaLR(
        optimizer, lambda s: lr_factor(s, total, warmup, cfg.scheduler, cfg.min_lr_ratio))
    gb = cfg.global_batch(env.world)
    _say(env, f"train: {len(encoded)} samples, global batch {gb} = micro {cfg.micro_batch} x accumulation "
              f"{cfg.grad_accum} x world {env.world}; {total} steps ({per_epoch} per epoch), {warmup} warm-up; "
              f"lr {cfg.lr:g} {cfg.scheduler}; {precision}; {'FSDP full sharding' if sharded else 'one process'}"
              f"{'; LoRA' if cfg.lora else ''}; device {env.device}")
    return _Run(cfg, env, torch, out, tokenizer, model, optimizer, scheduler, encoded, lengths, global_micro, total,
                per_epoch, gb, precision, sharded, memory)


def _place_model(cfg: TrainConfig, model: Any, env: DistEnv, precision: str) -> tuple[Any, bool]:
    """The model ready to train on its device (checkpointed, FSDP-sharded over several processes); (model, sharded)."""
    model.config.use_cache = False
    if cfg.gradient_checkpointing and hasattr(model, "activation_checkpointing_enable"):  # transformers 5.27's name
        model.activation_checkpointing_enable(activation_checkpointing_kwargs={"use_reentrant": False})
        if cfg.lora and hasattr(model, "enable_input_require_grads"):
            model.enable_input_require_grads()
    model.to(env.device)
    sharded = env.world > 1 and cfg.shard != "none"
    if env.world > 1 and not sharded:
        raise RefusedInputError("several processes need shard: fsdp (or auto); plain replication is not implemented")
    if sharded:
        model = shard_model(model, bf16=precision == "bf16")
    model.train()
    return model, sharded


def _restore(run: _Run, ckpt: Path, log: TrainLog) -> _Progress:
    """Model, optimiser, schedule and progress from ``ckpt``, refused when it was another run's."""
    torch, out = run.torch, run.out
    st = json.loads((ckpt / "state.json").read_text())
    if st.get("total_steps") != run.total or st.get("global_batch") != run.gb or st.get("n_samples") != len(run.encoded):
        raise RefusedInputError(f"checkpoint in {out} was for {st.get('n_samples')} samples, global batch "
                                f"{st.get('global_batch')}, {st.get('total_steps')} steps; this run has {len(run.encoded)}, "
                                f"{run.gb}, {run.total}: resume with the same data and settings")
    model_sd = torch.load(ckpt / "model_state.pt", map_location="cpu", weights_only=True)
    optim_sd = torch.load(ckpt / "optimizer.pt", map_location="cpu", weights_only=False)
    load_full_state(run.model, run.optimizer, model_sd, optim_sd)
    run.scheduler.load_state_dict(torch.load(ckpt / "scheduler.pt", weights_only=False))
    prog = _Progress(int(st["step"]), float(st["elapsed_s"]), int(st["tokens"]), int(st["samples"]),
                     float(st.get("loss", float("nan"))))
    if run.env.is_main:
        log.truncate_after(prog.step)
    _say(run.env, f"train: resumed from {ckpt} at step {prog.step}")
    return prog


def _run_steps(run: _Run, prog: _Progress, log: TrainLog, t0: float, progress: bool, tqdm: Any) -> None:
    """Optimiser steps until the run's total, logging and checkpointing as configured."""
    cfg, env = run.cfg, run.env
    tokenizer = run.tokenizer
    pad_id = tokenizer.pad_token_id if tokenizer.pad_token_id is not None else tokenizer.eos_token_id
    autocast = run.precision == "bf16" and not run.sharded
    cache: dict = {}
    window_t, window_tok = t0, 0
    bar = tqdm(total=run.total, initial=prog.step, disable=not (progress and env.is_main), desc="train", unit="step")
    base_state = {"total_steps": run.total, "global_batch": run.gb, "n_samples": len(run.encoded), "world": env.world,
                  "config": cfg.as_dict()}
    try:
        while prog.step < run.total:
            plan = B.step_at(prog.step, run.lengths, run.global_micro, cfg.grad_accum, cfg.seed, cfg.group_by_length, cache,
                             cfg.curriculum)
            n_answer = sum(run.encoded[i].answer_tokens for micro in plan for i in micro)
            n_tokens = sum(run.lengths[i] for micro in plan for i in micro)
            prog.loss, grad_norm = _optimiser_step(run, plan, n_answer, pad_id, autocast)
            if not math.isfinite(prog.loss):
                raise FloatingPointError(f"loss became {prog.loss} at step {prog.step + 1}; lower the lr")
            prog.step += 1
            prog.tokens += n_tokens
            prog.samples += sum(len(m) for m in plan)
            window_tok += n_tokens
            now = time.perf_counter()
            elapsed = prog.elapsed_before + now - t0
            tok_s = prog.tokens / max(elapsed, 1e-9)
            bar.set_postfix(loss=f"{prog.loss:.4f}", tok_s=f"{window_tok / max(now - window_t, 1e-9):,.0f}")
            bar.update(1)
            step = prog.step
            if env.is_main and (step % cfg.log_every == 0 or step == run.total or step == 1):
                log.append({"step": step, "epoch": step / run.per_epoch, "loss": prog.loss,
                            "lr": run.scheduler.get_last_lr()[0], "grad_norm": grad_norm, "tokens": prog.tokens,
                            "answer_tokens": n_answer, "samples": prog.samples, "elapsed_s": round(elapsed, 3),
                            "tokens_per_s": round(tok_s, 1), "samples_per_s": round(prog.samples / max(elapsed, 1e-9), 3)})
                window_t, window_tok = now, 0
            if step % cfg.save_every == 0 or step == run.total:
                _save_checkpoint(run.out, run.model, run.optimizer, run.scheduler, tokenizer,
                                 {**base_state, "step": step, "elapsed_s": elapsed, "tokens": prog.tokens,
                                  "samples": prog.samples, "loss": prog.loss}, env)
    finally:
        bar.close()


def _optimiser_step(run: _Run, plan: list[list[int]], n_answer: int, pad_id: int, autocast: bool) -> tuple[float, float]:
    """One optimiser step over the step's micro-batches: (the global mean answer-token loss, the gradient norm)."""
    torch, model, env, cfg = run.torch, run.model, run.env, run.cfg
    local_sum = 0.0
    for k, micro in enumerate(plan):
        idx = B.rank_slice(micro, env.rank, cfg.micro_batch)
        ids, labels, mask = _collate(run.encoded, idx, pad_id, env.device)
        if run.sharded:
            model.set_requires_gradient_sync(k == len(plan) - 1)
        with torch.autocast("cuda", dtype=torch.bfloat16, enabled=autocast):
            logits = model(input_ids=ids, attention_mask=mask).logits
        loss_sum = torch.nn.functional.cross_entropy(
            logits[:, :-1].float().reshape(-1, logits.shape[-1]), labels[:, 1:].reshape(-1),
            ignore_index=IGNORE_INDEX, reduction="sum")
        (loss_sum * (env.world / n_answer)).backward()
        local_sum += float(loss_sum.detach())
    grad_norm = torch.nn.utils.clip_grad_norm_([p for p in model.parameters() if p.requires_grad],
                                               cfg.max_grad_norm)
    grad_norm = float(grad_norm.full_tensor() if hasattr(grad_norm, "full_tensor") else grad_norm)
    run.optimizer.step()
    run.scheduler.step()
    run.optimizer.zero_grad(set_to_none=True)
    (total_sum,) = all_reduce_sum([local_sum], env)
    return total_sum / n_answer, grad_norm


def _finish(run: _Run, prog: _Progress, log: TrainLog, t0: float, data: str | Path, model_dir: str | Path | None) -> RunResult:
    """The run's result, and (main process) its summary, loss plot and last line."""
    cfg, env, out = run.cfg, run.env, run.out
    elapsed = prog.elapsed_before + time.perf_counter() - t0
    result = RunResult(out, prog.step, prog.loss, prog.tokens / max(elapsed, 1e-9), prog.samples / max(elapsed, 1e-9), run.gb,
                       run.memory)
    if env.is_main:
        log.write_summary({"steps": prog.step, "final_loss": prog.loss, "elapsed_s": elapsed,
                           "tokens_per_s": result.tokens_per_s, "samples_per_s": result.samples_per_s,
                           "global_batch": run.gb, "micro_batch": cfg.micro_batch, "grad_accum": cfg.grad_accum,
                           "world": env.world, "precision": run.precision, "sharded": run.sharded, "device": env.device,
                           "n_samples": len(run.encoded), "memory": run.memory, "config": cfg.as_dict(),
                           "data": str(data), "base_model": str(model_dir) if model_dir else "from scratch"})
        log.plot(f"skypilot train: {out.name}")
        _say(env, f"train: done, {prog.step} steps, loss {prog.loss:.4f}, {result.tokens_per_s:,.0f} tokens/s, "
                  f"{result.samples_per_s:.2f} samples/s; model in {out}")
    return result
