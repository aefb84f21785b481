"""Training settings as one dataclass.

Defaults are the paper's stage 2 (Sec. III-C): full-parameter SFT with AdamW at lr 1e-5, a
cosine schedule with 10 % warm-up, bf16 mixed precision where the device has it, and an
effective batch of 2 by gradient accumulation (micro 1 x accumulation 2 per device; with data
parallelism the global batch is micro x accumulation x world, so 8 on the paper's 4 GPUs: the
paper's "effective batch 2" can only be the per-device figure). Epochs are not stated in the
paper; 3 is LLaMA-Factory's default. ``--config tiny`` (config/train/tiny.yaml) holds the
from-scratch settings for the small model trained on this CPU.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml

from skypilot import resources
from skypilot.errors import RefusedInputError
from skypilot.validation import check_int, check_number

CONFIG_DIR = resources.path("config/train")
PRESETS = ("paper", "tiny", "tiny-ego")


@dataclass
class LoraSettings:
    r: int = 16
    alpha: int = 32
    dropout: float = 0.05
    target_modules: tuple[str, ...] = ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj")
    layers_to_transform: tuple[int, ...] | None = None  # None = every layer; the top few train faster on a CPU
    init_from: str | None = None  # a peft adapter directory to continue training (its r / layers replace these)


@dataclass
class TrainConfig:
    # optimiser and schedule (paper)
    lr: float = 1e-5
    weight_decay: float = 0.0
    betas: tuple[float, float] = (0.9, 0.999)
    adam_eps: float = 1e-8
    scheduler: str = "cosine"  # cosine | linear | constant (after warm-up)
    warmup_ratio: float = 0.1
    min_lr_ratio: float = 0.0  # cosine ends at lr * min_lr_ratio
    max_grad_norm: float = 1.0
    # batch: global = micro_batch x grad_accum x world
    micro_batch: int = 1
    grad_accum: int = 2
    epochs: float = 3.0
    max_steps: int | None = None  # optimiser steps; overrides epochs
    # numerics and memory
    precision: str = "auto"  # auto (bf16 where the device has it, else fp32) | bf16 | fp32
    gradient_checkpointing: bool = True
    shard: str = "auto"  # auto (FSDP full sharding when world > 1) | fsdp | none
    memory_headroom: float = 0.92  # refuse when the estimate exceeds this share of a device
    device_memory_gb: float | None = None  # override the detected memory per device
    # data
    max_seq_len: int | None = None  # default: the model's context (max_position_embeddings)
    group_by_length: bool = False  # batch samples of similar length (less padding)
    curriculum: float = 0.0  # > 0: first epoch from short to long samples, lengths jittered by this share
    seed: int = 0
    # what the model reads and writes: "moves" (the paper's prompt and bare move answer) or an
    # explicit-state format for models trained here (skypilot.llm.ego: "ego", "ego-diag")
    answer_format: str = "moves"
    # bookkeeping
    log_every: int = 10
    save_every: int = 200
    lora: bool = False
    lora_settings: LoraSettings = field(default_factory=LoraSettings)
    # model built from scratch (``--config tiny``): Qwen3Config fields; None = load --model
    model_shape: dict[str, Any] | None = None
    preset: str = "paper"

    @property
    def per_device_batch(self) -> int:
        return self.micro_batch * self.grad_accum

    def global_batch(self, world: int) -> int:
        return self.micro_batch * self.grad_accum * world

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["betas"] = list(self.betas)
        d["lora_settings"]["target_modules"] = list(self.lora_settings.target_modules)
        return d

    def check(self) -> None:
        """Refuse settings that cannot train (ValueError naming the field, the range and the
        value): every number finite and in range, before any model or data is touched. Values
        are stored as checked (a YAML ``1e-5`` string becomes a float)."""

        self.lr = check_number("lr", self.lr, 0.0, 1.0, lo_open=True)
        self.weight_decay = check_number("weight_decay", self.weight_decay, 0.0, 10.0)
        if not isinstance(self.betas, (list, tuple)) or len(self.betas) != 2:
            raise RefusedInputError(f"betas must be two numbers, got {self.betas!r}")
        self.betas = (check_number("betas[0]", self.betas[0], 0.0, 1.0, hi_open=True),
                      check_number("betas[1]", self.betas[1], 0.0, 1.0, hi_open=True))
        self.adam_eps = check_number("adam_eps", self.adam_eps, 0.0, 1.0, lo_open=True)
        self.warmup_ratio = check_number("warmup_ratio", self.warmup_ratio, 0.0, 1.0, hi_open=True)
        self.min_lr_ratio = check_number("min_lr_ratio", self.min_lr_ratio, 0.0, 1.0)
        self.max_grad_norm = check_number("max_grad_norm", self.max_grad_norm, 0.0, 1e6, lo_open=True)
        self.micro_batch = check_int("micro_batch", self.micro_batch, 1, 4096)
        self.grad_accum = check_int("grad_accum", self.grad_accum, 1, 65536)
        if self.max_steps is not None:
            self.max_steps = check_int("max_steps", self.max_steps, 1, 10**9)
        self.epochs = check_number("epochs", self.epochs, 0.0, 10_000.0, lo_open=True)
        self.memory_headroom = check_number("memory_headroom", self.memory_headroom, 0.0, 1.0, lo_open=True)
        if self.device_memory_gb is not None:
            self.device_memory_gb = check_number("device_memory_gb", self.device_memory_gb, 0.0, 1e5, lo_open=True)
        if self.max_seq_len is not None:
            self.max_seq_len = check_int("max_seq_len", self.max_seq_len, 1, 10**7)
        self.curriculum = check_number("curriculum", self.curriculum, 0.0, 1.0, hi_open=True)
        self.seed = check_int("seed", self.seed, 0, 2**32 - 1)
        self.save_every = check_int("save_every", self.save_every, 1, 10**9)
        self.log_every = check_int("log_every", self.log_every, 1, 10**9)
        lora = self.lora_settings
        lora.r = check_int("lora_settings.r", lora.r, 1, 4096)
        lora.alpha = check_int("lora_settings.alpha", lora.alpha, 1, 10**6)
        lora.dropout = check_number("lora_settings.dropout", lora.dropout, 0.0, 1.0, hi_open=True)
        for name in ("gradient_checkpointing", "group_by_length", "lora"):
            if not isinstance(getattr(self, name), bool):
                raise RefusedInputError(f"{name} must be true or false, got {getattr(self, name)!r}")
        self._check_choices()

    def _check_choices(self) -> None:
        if self.scheduler not in ("cosine", "linear", "constant"):
            raise RefusedInputError(f"scheduler must be cosine, linear or constant, got {self.scheduler!r}")
        if self.precision not in ("auto", "bf16", "fp32"):
            raise RefusedInputError(f"precision must be auto, bf16 or fp32, got {self.precision!r}")
        if self.shard not in ("auto", "fsdp", "none"):
            raise RefusedInputError(f"shard must be auto, fsdp or none, got {self.shard!r}")
        if self.answer_format not in ("moves", "ego", "ego-diag"):
            raise RefusedInputError(f"answer_format must be moves, ego or ego-diag, got {self.answer_format!r}")
        if self.model_shape is not None and not isinstance(self.model_shape, dict):
            raise RefusedInputError(f"model_shape must be a mapping of Qwen3Config fields, got {self.model_shape!r}")


def _apply(cfg: TrainConfig, doc: dict[str, Any], source: str) -> TrainConfig:
    names = {f.name for f in fields(TrainConfig)}
    for key, value in doc.items():
        if key not in names:
            raise RefusedInputError(f"{source}: unknown training setting {key!r}")
        if key == "lora_settings":
            if not isinstance(value or {}, dict) or set(value or {}) - {f.name for f in fields(LoraSettings)}:
                raise RefusedInputError(f"{source}: lora_settings must be a mapping of r, alpha, dropout, target_modules")
            lora = LoraSettings(**{**asdict(cfg.lora_settings), **(value or {})})
            lora.target_modules = tuple(lora.target_modules)
            if lora.layers_to_transform is not None:
                lora.layers_to_transform = tuple(int(i) for i in lora.layers_to_transform)
            cfg.lora_settings = lora
        elif key == "betas":
            cfg.betas = tuple(value) if isinstance(value, (list, tuple)) else value  # checked in check()
        else:
            setattr(cfg, key, value)
    return cfg


def load_config(name_or_path: str | None = None, **overrides: Any) -> TrainConfig:
    """The paper's defaults, then a preset (``paper``, ``tiny``) or YAML file, then overrides
    (None values are ignored, so argparse defaults can be passed straight through)."""
    cfg = TrainConfig()
    if name_or_path:
        path = Path(name_or_path)
        if name_or_path in PRESETS:
            path = CONFIG_DIR / f"{name_or_path}.yaml"
        if not path.exists():
            raise FileNotFoundError(f"training config not found: {name_or_path} (presets: {', '.join(PRESETS)})")
        try:
            doc = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
        except (yaml.YAMLError, UnicodeDecodeError) as exc:
            mark = getattr(exc, "problem_mark", None)
            at = f" at line {mark.line + 1}" if mark is not None else ""
            raise RefusedInputError(f"{path}: not valid YAML{at} ({getattr(exc, 'problem', None) or type(exc).__name__})") from None
        if not isinstance(doc, dict):
            raise RefusedInputError(f"{path}: expected a mapping of training settings")
        cfg = _apply(cfg, doc, str(path))
    cfg = _apply(cfg, {k: v for k, v in overrides.items() if v is not None}, "overrides")
    cfg.check()
    return cfg
