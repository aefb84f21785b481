"""Memory per device of a training run, estimated before it starts.

Model states follow DeepSpeed's ZeRO-3 estimator (``estimate_zero3_model_states_mem_needs``):
``4 * largest_layer + 18 * P / N`` bytes per GPU for bf16 mixed precision with AdamW, where
the 18 bytes a parameter are its bf16 copy (2), an fp32 gradient partition (4) and the fp32
master weights with Adam's two moments (12), all sharded over N devices, and 4 bytes per
parameter of the largest layer hold it gathered (bf16, with the next one prefetched). Pure
fp32 training keeps 4 + 4 + 8 = 16 bytes a parameter. Without sharding nothing is divided.
With LoRA only the adapters carry gradients and optimiser states.

Activations (Korthikanti et al. 2022, per layer and sequence): ``s * b * h * 34`` bytes at
16 bits (``+ 5 * a * s^2 * b`` when attention scores are materialised), doubled at fp32; with
gradient checkpointing only each layer's input is kept plus one layer being recomputed. The
logits (fp32, with their gradient) are ``2 * 4 * s * b * V`` bytes and are often the largest
activation of a small-hidden, big-vocabulary model.

For Qwen3-4B on 4 GPUs with ZeRO-3 this gives 1.56 + 18.09 = 19.65 GB of model states per
GPU (the notes' 19.7 GB), leaving about 4 GB of a 24 GB RTX 4090 for activations.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from skypilot.errors import InfeasibleError, RefusedInputError

GB = 1e9  # decimal, as DeepSpeed and the notes count


class MemoryError_(InfeasibleError):  # noqa: N801 - not the builtin MemoryError
    """The run cannot fit the device (message carries the numbers)."""


@dataclass(frozen=True)
class ModelDims:
    n_params: int  # all parameters
    largest_layer: int  # parameters of the biggest single module (the embedding for Qwen3)
    hidden: int
    layers: int
    heads: int
    vocab: int
    trainable: int | None = None  # LoRA: parameters with gradients (None = all)

    @classmethod
    def of_model(cls, model: Any, trainable: int | None = None) -> ModelDims:
        cfg = model.config
        largest = max((sum(p.numel() for p in m.parameters(recurse=False)) for m in model.modules()), default=0)
        return cls(
            n_params=sum(p.numel() for p in model.parameters()),
            largest_layer=int(largest),
            hidden=int(cfg.hidden_size),
            layers=int(cfg.num_hidden_layers),
            heads=int(cfg.num_attention_heads),
            vocab=int(cfg.vocab_size),
            trainable=trainable,
        )

    @classmethod
    def qwen3_4b(cls) -> ModelDims:
        """The paper's model (notes section 1): 4.02 B parameters, 151,936 x 2560 embedding."""
        return cls(n_params=4_022_468_096, largest_layer=151_936 * 2560, hidden=2560, layers=36, heads=32,
                   vocab=151_936)


@dataclass(frozen=True)
class MemoryEstimate:
    parameters: float  # bytes per device
    gradients: float
    optimizer: float
    gathered: float  # ZeRO-3 / FSDP working copy of the largest layer
    activations: float
    world: int
    sharded: bool
    precision: str

    @property
    def model_states(self) -> float:
        return self.parameters + self.gradients + self.optimizer + self.gathered

    @property
    def total(self) -> float:
        return self.model_states + self.activations

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["model_states"] = self.model_states
        d["total"] = self.total
        return d

    def describe(self) -> str:
        how = f"sharded over {self.world}" if self.sharded else f"replicated x {self.world}"
        return (
            f"memory per device ({self.precision}, {how}): parameters {self.parameters / GB:.2f} GB + gradients "
            f"{self.gradients / GB:.2f} GB + optimizer {self.optimizer / GB:.2f} GB + gathered layer "
            f"{self.gathered / GB:.2f} GB = model states {self.model_states / GB:.2f} GB; activations "
            f"{self.activations / GB:.2f} GB; total {self.total / GB:.2f} GB"
        )


def estimate_memory(
    dims: ModelDims,
    world: int = 1,
    sharded: bool = False,
    precision: str = "bf16",
    micro_batch: int = 1,
    seq_len: int = 1024,
    gradient_checkpointing: bool = True,
    flash_attention: bool = True,
) -> MemoryEstimate:
    """Bytes per device. ``precision`` 'bf16' = mixed precision with fp32 master weights."""
    if world < 1:
        raise RefusedInputError(f"world must be >= 1, got {world}")
    n = world if sharded else 1
    p, t = float(dims.n_params), float(dims.n_params if dims.trainable is None else dims.trainable)
    if precision == "bf16":
        param_b, grad_b, opt_b, act_b = 2.0, 4.0, 12.0, 2.0
    elif precision == "fp32":
        param_b, grad_b, opt_b, act_b = 4.0, 4.0, 8.0, 4.0
    else:
        raise RefusedInputError(f"precision must be bf16 or fp32, got {precision!r}")
    if dims.trainable is not None and precision == "bf16":
        opt_b = 12.0  # fp32 master + moments of the adapters only
    gathered = 2.0 * param_b * dims.largest_layer if sharded and world > 1 else 0.0
    s, b, h, a = float(seq_len), float(micro_batch), float(dims.hidden), float(dims.heads)
    per_layer = s * b * h * 34.0 * act_b / 2.0 + (0.0 if flash_attention else 5.0 * a * s * s * b * act_b / 2.0)
    if gradient_checkpointing:
        layers = dims.layers * s * b * h * act_b + per_layer
    else:
        layers = dims.layers * per_layer
    logits = 2.0 * 4.0 * s * b * dims.vocab
    return MemoryEstimate(
        parameters=param_b * p / n,
        gradients=grad_b * t / n,
        optimizer=opt_b * t / n,
        gathered=gathered,
        activations=layers + logits,
        world=world,
        sharded=sharded and world > 1,
        precision=precision,
    )


def device_memory_bytes(device: str) -> float:
    """Memory of one device: the GPU's total, or on CPU the available RAM (shared by the
    local processes, so the caller divides by their number)."""
    if device.startswith("cuda"):
        import torch  # noqa: PLC0415

        idx = int(device.split(":")[1]) if ":" in device else torch.cuda.current_device()
        return float(torch.cuda.get_device_properties(idx).total_memory)
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    import os  # noqa: PLC0415

    return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))


def check_fit(estimate: MemoryEstimate, device_bytes: float, headroom: float = 0.92) -> None:
    """Raise MemoryError_ with the numbers when the estimate exceeds ``headroom`` of a device."""
    usable = device_bytes * headroom
    if estimate.total > usable:
        raise MemoryError_(
            f"run cannot fit: needs {estimate.total / GB:.2f} GB per device (model states "
            f"{estimate.model_states / GB:.2f} GB, activations {estimate.activations / GB:.2f} GB) but a device "
            f"has {device_bytes / GB:.2f} GB ({usable / GB:.2f} GB usable at {headroom:.0%}); shard over more "
            f"devices, enable gradient checkpointing, shorten the micro batch or use --lora"
        )
