"""Loading a local causal LM and its tokenizer: the one place that reads a model directory
with transformers (the ``llm`` planner, the ``transformers`` backend, training, the tiny
model's tools). Never downloads (``local_files_only``); torch and transformers are imported
on the first call, so importing this module is cheap.

Callers check their own preconditions first (a missing directory, no ``config.json``: each
says it in its own words) and turn :class:`ModelLoadError` into their own error where they
have one.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from skypilot.llm.backend import LLMError


class ModelLoadError(LLMError):
    """transformers could not read the directory's tokenizer or weights; the message names the
    directory and the cause."""


def pick_device_dtype(device: str | None = None, dtype: str | None = None) -> tuple[str, Any]:
    """(device, torch dtype): the given ones, else CUDA + bf16 (fp16 without bf16), else CPU +
    fp32 (CPU half precision is slower than fp32 for these matmuls and less exact)."""
    import torch

    if device is None:
        device = "cuda" if torch.cuda.is_available() else "cpu"
    if dtype is None or dtype == "auto":
        if str(device).startswith("cuda"):
            return device, torch.bfloat16 if torch.cuda.is_bf16_supported() else torch.float16
        return device, torch.float32
    names = {"bf16": torch.bfloat16, "bfloat16": torch.bfloat16, "fp16": torch.float16, "float16": torch.float16,
             "fp32": torch.float32, "float32": torch.float32}
    if dtype not in names:
        raise LLMError(f"transformers: unknown dtype {dtype!r} (one of {sorted(names)} or auto)")
    return device, names[dtype]


def load_tokenizer(model_dir: str | Path) -> Any:
    """The directory's tokenizer (``AutoTokenizer``), offline."""
    from transformers import AutoTokenizer

    try:
        return AutoTokenizer.from_pretrained(str(model_dir), local_files_only=True)
    except Exception as exc:  # transformers raises many kinds for a broken tokenizer
        raise ModelLoadError(f"cannot load the tokenizer of {model_dir}: {type(exc).__name__}: {exc}") from None


def load_model(model_dir: str | Path, *, dtype: Any = None, device: str | None = None) -> Any:
    """The directory's causal LM (``AutoModelForCausalLM``), offline, in ``dtype`` (a torch
    dtype; None: transformers' default) and moved to ``device`` when given. Left in the mode
    transformers returns it in: callers that only infer call ``.eval()``."""
    from transformers import AutoModelForCausalLM

    kwargs: dict[str, Any] = {"local_files_only": True}
    if dtype is not None:
        kwargs["dtype"] = dtype
    try:
        model = AutoModelForCausalLM.from_pretrained(str(model_dir), **kwargs)
    except Exception as exc:  # OSError, ValueError, KeyError, safetensors errors, ...
        raise ModelLoadError(f"cannot load the model in {model_dir}: {type(exc).__name__}: {exc}") from None
    return model if device is None else model.to(device)


__all__ = ["ModelLoadError", "load_model", "load_tokenizer", "pick_device_dtype"]
