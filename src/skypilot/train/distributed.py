"""Data-parallel training with torch's own engines: ``torchrun`` sets the process group up,
FSDP2 (``torch.distributed.fsdp.fully_shard``) shards parameters, gradients and optimiser
states over the processes (full sharding = DeepSpeed ZeRO-3's partitioning), and
``torch.distributed.checkpoint.state_dict`` gathers full state dicts for checkpoints.

    torchrun --nproc_per_node 4 -m skypilot.train --data DIR --model DIR --out DIR

NCCL on GPUs, gloo on CPU (the test runs two CPU processes). A single process runs without a
process group and without wrapping.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

from skypilot.errors import RefusedInputError


@dataclass(frozen=True)
class DistEnv:
    rank: int = 0
    world: int = 1
    local_rank: int = 0
    local_world: int = 1
    device: str = "cpu"

    @property
    def is_main(self) -> bool:
        return self.rank == 0

    @property
    def distributed(self) -> bool:
        return self.world > 1


def init_distributed(device: str | None = None) -> DistEnv:
    """Join torchrun's process group when ``WORLD_SIZE`` > 1 (its environment variables),
    else a one-process environment. ``device``: 'cpu', 'cuda' or None (cuda when present)."""
    import torch  # noqa: PLC0415
    import torch.distributed as dist  # noqa: PLC0415

    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    local_rank = int(os.environ.get("LOCAL_RANK", "0"))
    local_world = int(os.environ.get("LOCAL_WORLD_SIZE", str(world)))
    use_cuda = torch.cuda.is_available() if device is None else device.startswith("cuda")
    if use_cuda and not torch.cuda.is_available():
        raise RefusedInputError("--device cuda: no CUDA device on this machine")
    dev = f"cuda:{local_rank}" if use_cuda else "cpu"
    if use_cuda:
        torch.cuda.set_device(local_rank)
    if world > 1 and not dist.is_initialized():
        dist.init_process_group("nccl" if use_cuda else "gloo")
    return DistEnv(rank, world, local_rank, local_world, dev)


def shard_model(model: Any, bf16: bool) -> Any:
    """FSDP2 full sharding: each decoder layer is one unit (gathered for its forward and
    backward, resharded after), then the root (embeddings, norm, head). With ``bf16`` the
    gathered parameters and the compute are bf16, gradients are reduced in fp32 and the
    sharded master weights stay fp32, as ZeRO-3's bf16 mode does."""
    import torch  # noqa: PLC0415
    from torch.distributed.fsdp import MixedPrecisionPolicy, fully_shard  # noqa: PLC0415

    mp = MixedPrecisionPolicy(param_dtype=torch.bfloat16, reduce_dtype=torch.float32) if bf16 else MixedPrecisionPolicy()
    for layer in decoder_layers(model):
        fully_shard(layer, mp_policy=mp)
    fully_shard(model, mp_policy=mp)
    return model


def decoder_layers(model: Any) -> list[Any]:
    """The transformer blocks of a causal LM (``model.model.layers`` for Qwen3/Llama; found
    through a peft wrapper too)."""
    base = model
    for attr in ("base_model", "model"):  # peft: PeftModel.base_model.model
        while hasattr(base, attr) and not hasattr(base, "layers"):
            nxt = getattr(base, attr)
            if nxt is base:
                break
            base = nxt
    layers = getattr(base, "layers", None)
    if layers is None:
        raise RefusedInputError(f"cannot find the decoder layers of {type(model).__name__} to shard")
    return list(layers)


def all_reduce_sum(values: list[float], env: DistEnv) -> list[float]:
    if not env.distributed:
        return list(values)
    import torch  # noqa: PLC0415
    import torch.distributed as dist  # noqa: PLC0415

    t = torch.tensor(values, dtype=torch.float64, device=env.device)
    dist.all_reduce(t)
    return [float(v) for v in t.tolist()]


def barrier(env: DistEnv) -> None:
    if env.distributed:
        import torch.distributed as dist  # noqa: PLC0415

        dist.barrier()


def shutdown(env: DistEnv) -> None:
    if env.distributed:
        import torch.distributed as dist  # noqa: PLC0415

        if dist.is_initialized():
            dist.destroy_process_group()


def full_state(model: Any, optimizer: Any) -> tuple[dict[str, Any], dict[str, Any]]:
    """Full (unsharded) model and optimiser state dicts on the CPU; a collective: every rank
    calls it."""
    from torch.distributed.checkpoint.state_dict import StateDictOptions, get_state_dict  # noqa: PLC0415

    return get_state_dict(model, optimizer, options=StateDictOptions(full_state_dict=True, cpu_offload=True))


def load_full_state(model: Any, optimizer: Any, model_sd: dict[str, Any], optim_sd: dict[str, Any]) -> None:
    """Inverse of :func:`full_state` (every rank passes the full dicts; each keeps its shard)."""
    from torch.distributed.checkpoint.state_dict import StateDictOptions, set_state_dict  # noqa: PLC0415

    set_state_dict(model, optimizer, model_state_dict=model_sd, optim_state_dict=optim_sd,
                   options=StateDictOptions(full_state_dict=True, strict=False))
