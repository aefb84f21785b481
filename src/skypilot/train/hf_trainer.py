"""The paper's exact engine: DeepSpeed ZeRO-3 through ``transformers.Trainer``, on the same
data, loss mask and settings as ``skypilot train`` (``config/train/paper.yaml`` +
``config/train/zero3.json``). For multi-GPU users of the paper's setup; DeepSpeed is not
installed on the development machine, so only the Trainer path without ``--deepspeed`` runs
here (a test trains two steps with it on CPU).

    deepspeed --num_gpus 4 -m skypilot.train.hf_trainer --data DIR --model DIR --out DIR \\
        --deepspeed config/train/zero3.json
    # or: torchrun --nproc_per_node 4 -m skypilot.train.hf_trainer ... --deepspeed config/train/zero3.json

The Trainer builds AdamW and the cosine schedule with warm-up itself (zero3.json leaves them
to it, with "auto" batch sizes filled from these arguments), so the numbers are the paper's
whichever engine runs them.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from skypilot import resources
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.llm.loading import load_model, load_tokenizer
from skypilot.train.config import TrainConfig, load_config
from skypilot.train.data import IGNORE_INDEX, check_lengths, check_move_alphabet, encode_samples, read_samples

ZERO3 = resources.path("config/train/zero3.json")


def training_arguments(cfg: TrainConfig, out: str | Path, deepspeed: str | None, bf16: bool) -> Any:
    from transformers import TrainingArguments  # noqa: PLC0415

    return TrainingArguments(
        output_dir=str(out),
        per_device_train_batch_size=cfg.micro_batch,
        gradient_accumulation_steps=cfg.grad_accum,
        learning_rate=cfg.lr,
        weight_decay=cfg.weight_decay,
        adam_beta1=cfg.betas[0],
        adam_beta2=cfg.betas[1],
        adam_epsilon=cfg.adam_eps,
        lr_scheduler_type=cfg.scheduler if cfg.scheduler != "constant" else "constant_with_warmup",
        warmup_steps=cfg.warmup_ratio,  # transformers 5: a float below 1 is a share of the steps
        num_train_epochs=cfg.epochs,
        max_steps=cfg.max_steps or -1,
        max_grad_norm=cfg.max_grad_norm,
        bf16=bf16,
        activation_checkpointing=cfg.gradient_checkpointing,  # transformers 5.27: gradient_checkpointing warns
        deepspeed=deepspeed,
        logging_steps=cfg.log_every,
        save_steps=cfg.save_every,
        save_total_limit=2,
        seed=cfg.seed,
        remove_unused_columns=False,
        report_to="none",
        use_cpu=not bf16 and not _has_cuda(),
        optim="adamw_torch",
    )


def _has_cuda() -> bool:
    import torch  # noqa: PLC0415

    return torch.cuda.is_available()


class EncodedDataset:
    """``torch.utils.data.Dataset`` protocol over encoded samples."""

    def __init__(self, encoded: list):
        self.encoded = encoded

    def __len__(self) -> int:
        return len(self.encoded)

    def __getitem__(self, i: int) -> dict[str, list[int]]:
        e = self.encoded[i]
        return {"input_ids": e.input_ids, "labels": e.labels}


def collator(pad_id: int) -> Any:
    def collate(rows: list[dict[str, list[int]]]) -> dict[str, Any]:
        import torch  # noqa: PLC0415

        width = max(len(r["input_ids"]) for r in rows)
        ids = torch.full((len(rows), width), pad_id, dtype=torch.long)
        labels = torch.full((len(rows), width), IGNORE_INDEX, dtype=torch.long)
        mask = torch.zeros((len(rows), width), dtype=torch.long)
        for k, r in enumerate(rows):
            n = len(r["input_ids"])
            ids[k, :n] = torch.tensor(r["input_ids"])
            labels[k, :n] = torch.tensor(r["labels"])
            mask[k, :n] = 1
        return {"input_ids": ids, "labels": labels, "attention_mask": mask}

    return collate


def run(data: str, model_dir: str, out: str, deepspeed: str | None, cfg: TrainConfig) -> Path:
    from transformers import Trainer  # noqa: PLC0415

    if deepspeed is not None:
        try:
            import deepspeed as _ds  # noqa: F401, PLC0415
        except ImportError:
            raise RefusedInputError("--deepspeed needs DeepSpeed (pip install deepspeed) on a CUDA machine") from None
        if not Path(deepspeed).is_file():
            raise FileNotFoundError(f"DeepSpeed config not found: {deepspeed}")
    tok = load_tokenizer(model_dir)
    check_move_alphabet(tok)
    report = read_samples(data)
    report.say(lambda line: print(line, file=sys.stderr, flush=True))
    encoded = encode_samples(tok, report.samples)
    bf16 = cfg.precision == "bf16" or (cfg.precision == "auto" and _has_cuda())
    # Under ZeRO-3 the Trainer must exist before the weights load (they are partitioned as
    # they load); TrainingArguments with deepspeed set does that via HfDeepSpeedConfig.
    args = training_arguments(cfg, out, deepspeed, bf16)
    model = load_model(model_dir)  # after the TrainingArguments (ZeRO-3, above)
    check_lengths(encoded, int(model.config.max_position_embeddings))
    model.config.use_cache = False
    pad = tok.pad_token_id if tok.pad_token_id is not None else tok.eos_token_id
    trainer = Trainer(model=model, args=args, train_dataset=EncodedDataset(encoded), data_collator=collator(pad))
    trainer.train()
    trainer.save_model(out)
    tok.save_pretrained(out)
    return Path(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.train.hf_trainer", description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--model", required=True, help="local model directory (Qwen3-4B weights)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--deepspeed", default=None, metavar="JSON", help=f"DeepSpeed config, e.g. {ZERO3}")
    ap.add_argument("--config", default="paper", help="training settings (default: the paper's)")
    ap.add_argument("--max-steps", type=int, default=None)
    ap.add_argument("--local_rank", "--local-rank", type=int, default=None, help=argparse.SUPPRESS)  # deepspeed launcher
    a = ap.parse_args(argv)
    try:
        cfg = load_config(a.config, max_steps=a.max_steps)
        run(a.data, a.model, a.out, a.deepspeed, cfg)
    except (SkypilotError, FileNotFoundError) as exc:  # ModelLoadError is one
        print(f"skypilot.train.hf_trainer: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
