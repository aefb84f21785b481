"""The model and tokenizer a run trains: a local model directory (``--model DIR``, e.g. the
downloaded Qwen3-4B weights) or a small Qwen3-architecture model built from scratch
(``--config tiny``) with the domain tokenizer, optionally wrapped with LoRA adapters.

The from-scratch tokenizer is :func:`skypilot.llm.tokenizer.build_domain_tokenizer` (character
level, one token per move) plus one added token for each fixed phrase of the prompt (the system
prompt, the legend, the answer rule, ...). Those phrases are the same in every sample, and
spelled out character by character they were about two thirds of a 10 x 10 sample (860 tokens
-> about 280), i.e. two thirds of the training time on a CPU. The map, the numbers and the
instruction stay character level, so the model still reads the map cell by cell.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from skypilot.errors import RefusedInputError

# the from-scratch tokenizer lives with the other tokenizers (re-exported for the trainer)
from skypilot.llm.loading import load_model, load_tokenizer
from skypilot.llm.tiny import TinyModelConfig, qwen3_config
from skypilot.llm.tokenizer import PROMPT_PHRASES, tiny_tokenizer  # noqa: F401


def training_tokenizer(model_dir: str | Path) -> Any:
    """The tokenizer of a local model directory (:func:`skypilot.llm.loading.load_tokenizer`);
    FileNotFoundError when there is no such directory."""
    p = Path(model_dir)
    if not p.is_dir():
        raise FileNotFoundError(f"model directory not found: {p}")
    return load_tokenizer(p)


def training_model(model_dir: str | Path) -> Any:
    """A causal LM from a local directory (:func:`skypilot.llm.loading.load_model`), fp32 master
    weights (mixed precision is autocast's or FSDP's job); nothing is downloaded."""
    import torch  # noqa: PLC0415

    p = Path(model_dir)
    if not (p / "config.json").is_file():
        raise FileNotFoundError(f"no model in {p} (config.json missing): pass a downloaded weights directory")
    return load_model(p, dtype=torch.float32)


def build_model(shape: dict[str, Any], tokenizer: Any, seed: int = 0) -> Any:
    """A randomly initialised Qwen3ForCausalLM of ``shape`` (Qwen3Config fields) for
    ``tokenizer`` (vocabulary, eos and pad ids from it), seeded."""
    import torch  # noqa: PLC0415
    from transformers import GenerationConfig, Qwen3ForCausalLM  # noqa: PLC0415

    try:
        cfg = qwen3_config(tokenizer, TinyModelConfig(**shape))
    except TypeError as exc:
        raise RefusedInputError(f"model_shape: {exc}") from None
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        model = Qwen3ForCausalLM(cfg)
    model.generation_config = GenerationConfig(
        eos_token_id=[tokenizer.eos_token_id], pad_token_id=tokenizer.pad_token_id, bos_token_id=None,
        do_sample=False, max_new_tokens=512,
    )
    return model


def context_length(model: Any, tokenizer: Any) -> int:
    n: Any = getattr(model.config, "max_position_embeddings", None) or getattr(tokenizer, "model_max_length", 0)
    return int(n)


def apply_lora(model: Any, settings: Any) -> Any:
    """LoRA adapters (peft) on the attention and MLP projections; only they train. With
    ``settings.init_from`` the adapter saved there is loaded, trainable, instead of a fresh one."""
    from peft import LoraConfig, PeftModel, get_peft_model  # noqa: PLC0415

    init = getattr(settings, "init_from", None)
    if init:
        if not (Path(init) / "adapter_config.json").is_file():
            raise RefusedInputError(f"lora_settings.init_from: no peft adapter at {init} (adapter_config.json missing)")
        return PeftModel.from_pretrained(model, str(init), is_trainable=True)
    cfg = LoraConfig(r=settings.r, lora_alpha=settings.alpha, lora_dropout=settings.dropout,
                     target_modules=list(settings.target_modules), task_type="CAUSAL_LM",
                     layers_to_transform=(None if getattr(settings, "layers_to_transform", None) is None
                                          else list(settings.layers_to_transform)))
    return get_peft_model(model, cfg)


def trainable_parameters(model: Any) -> int:
    return sum(p.numel() for p in model.parameters() if p.requires_grad)
