"""Which samples go into which optimiser step: one seeded plan shared by every process.

A step is ``grad_accum`` micro-steps; a micro-step takes ``micro_batch * world`` samples, of
which process r trains on its slice ``[r * micro_batch, (r + 1) * micro_batch)``. The plan
depends only on the seed, the sample lengths and the global micro-batch, so one process with
micro batch 4 and two with micro batch 2 train on the same samples in the same steps (the
sharded-equals-single test), and a resumed run continues exactly where the killed one was.

Each epoch is a fresh permutation; with ``group_by_length`` samples are sorted by length
inside windows of 50 micro-batches and the micro-batches shuffled again, so padding stays
small (HF Trainer's ``group_by_length``). With ``curriculum`` > 0 the first epoch runs from
short samples (small maps, short replans) to long ones, lengths jittered by that share. The last
incomplete step of an epoch is dropped.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from skypilot.errors import RefusedInputError

Step = list[list[int]]  # micro-steps, each the global list of sample indices


def steps_per_epoch(n_samples: int, global_micro: int, grad_accum: int) -> int:
    return n_samples // (global_micro * grad_accum)


def total_steps(n_samples: int, global_micro: int, grad_accum: int, epochs: float, max_steps: int | None) -> int:
    per = steps_per_epoch(n_samples, global_micro, grad_accum)
    if per < 1:
        raise RefusedInputError(
            f"{n_samples} samples do not fill one optimiser step of {global_micro * grad_accum} "
            f"(micro batch x world x accumulation); use more data or a smaller batch"
        )
    return int(max_steps) if max_steps is not None else max(1, math.ceil(epochs * per))


def epoch_steps(lengths: Sequence[int], global_micro: int, grad_accum: int, seed: int, epoch: int,
                group_by_length: bool = False, curriculum: float = 0.0) -> list[Step]:
    n = len(lengths)
    rng = np.random.default_rng([seed & 0xFFFFFFFF, epoch])
    order = rng.permutation(n)
    per = steps_per_epoch(n, global_micro, grad_accum)
    order = order[: per * global_micro * grad_accum]
    micros = [order[i : i + global_micro] for i in range(0, len(order), global_micro)]
    if curriculum > 0 and epoch == 0:
        # short samples first, with multiplicative noise so neighbouring lengths mix
        lens = np.asarray(lengths, dtype=float)[order]
        keys = lens * rng.uniform(1.0 - curriculum, 1.0 + curriculum, size=len(order))
        order = order[np.argsort(keys, kind="stable")]
        micros = [order[i : i + global_micro] for i in range(0, len(order), global_micro)]
    elif group_by_length:
        window = 50 * global_micro
        lens = np.asarray(lengths)
        grouped: list[np.ndarray] = []
        for w0 in range(0, len(order), window):
            chunk = order[w0 : w0 + window]
            chunk = chunk[np.argsort(-lens[chunk], kind="stable")]
            grouped.extend(chunk[i : i + global_micro] for i in range(0, len(chunk), global_micro))
        micros = [grouped[i] for i in rng.permutation(len(grouped))]
    return [[[int(i) for i in m] for m in micros[s * grad_accum : (s + 1) * grad_accum]] for s in range(per)]


def step_at(step: int, lengths: Sequence[int], global_micro: int, grad_accum: int, seed: int,
            group_by_length: bool, _cache: dict | None = None, curriculum: float = 0.0) -> Step:
    """The samples of optimiser step ``step`` (0-based, counting over epochs)."""
    per = steps_per_epoch(len(lengths), global_micro, grad_accum)
    epoch, k = divmod(step, per)
    cache = _cache if _cache is not None else {}
    if cache.get("epoch") != epoch:
        cache["epoch"] = epoch
        cache["steps"] = epoch_steps(lengths, global_micro, grad_accum, seed, epoch, group_by_length, curriculum)
    return cache["steps"][k]


def rank_slice(indices: Sequence[int], rank: int, micro_batch: int) -> list[int]:
    return list(indices[rank * micro_batch : (rank + 1) * micro_batch])
