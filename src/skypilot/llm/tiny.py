"""A tiny Qwen3-architecture model with the domain tokenizer, built here from ``Qwen3Config``.

The tests run the ``transformers`` backend on it (offline, in well under a second per call on
CPU) and ``skypilot train --config tiny`` starts from it. Weights are random under the seed:
what it says is noise, but it is the real code path of Qwen3-4B (same classes, same chat
template rendering, same generate loop), only smaller. The shape lives in
``config/llm/tiny.yaml``; the defaults below are the same numbers.

    python -m skypilot.llm.tiny OUT_DIR [--seed 0] [--config config/llm/tiny.yaml]
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

from skypilot import resources
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.llm.loading import load_model
from skypilot.llm.tokenizer import build_domain_tokenizer, save_tokenizer

DEFAULT_CONFIG = resources.path("config/llm/tiny.yaml")


@dataclass(frozen=True)
class TinyModelConfig:
    hidden_size: int = 64
    intermediate_size: int = 128
    num_hidden_layers: int = 2
    num_attention_heads: int = 4
    num_key_value_heads: int = 2
    head_dim: int = 16
    max_position_embeddings: int = 4096  # a 20 x 20 prompt is about 1,000 domain tokens
    rope_theta: float = 1_000_000.0  # Qwen3's
    rms_norm_eps: float = 1e-6
    tie_word_embeddings: bool = True

    @classmethod
    def from_yaml(cls, path: str | Path | None = None) -> TinyModelConfig:
        """The ``model`` mapping of the YAML file (unknown keys are an error: a typo would
        otherwise build a different model silently)."""
        import yaml

        p = Path(path) if path is not None else DEFAULT_CONFIG
        if not p.is_file():
            if path is None:
                return cls()
            raise FileNotFoundError(f"tiny model config {p} does not exist")
        data = yaml.safe_load(p.read_text(encoding="utf-8")) or {}
        model = data.get("model", data)
        known = {f.name for f in fields(cls)}
        bad = set(model) - known
        if bad:
            raise RefusedInputError(f"{p}: unknown model keys {sorted(bad)} (known: {sorted(known)})")
        return cls(**model)


def qwen3_config(tokenizer: Any, shape: TinyModelConfig = TinyModelConfig()) -> Any:
    from transformers import Qwen3Config

    return Qwen3Config(
        vocab_size=len(tokenizer),
        eos_token_id=tokenizer.eos_token_id,
        pad_token_id=tokenizer.pad_token_id,
        bos_token_id=None,
        attention_bias=False,
        **asdict(shape),
    )


def build_tiny_model(out_dir: str | Path, seed: int = 0, shape: TinyModelConfig | None = None) -> Path:
    """Write a seeded tiny Qwen3 model, its tokenizer and a generation config to ``out_dir``
    (created). The same seed gives the same weights. Returns the directory."""
    import torch
    from transformers import GenerationConfig, Qwen3ForCausalLM

    shape = shape or TinyModelConfig.from_yaml()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    tok = build_domain_tokenizer(model_max_length=shape.max_position_embeddings)
    cfg = qwen3_config(tok, shape)
    # fork_rng: building a model in a test must not move the caller's global RNG.
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        model = Qwen3ForCausalLM(cfg).eval()
    model.generation_config = GenerationConfig(
        eos_token_id=[tok.eos_token_id], pad_token_id=tok.pad_token_id, bos_token_id=None,
        do_sample=False, max_new_tokens=256,
    )
    model.save_pretrained(str(out))
    save_tokenizer(tok, out)
    return out


def parameter_count(model_dir: str | Path) -> int:
    model = load_model(model_dir)
    return sum(p.numel() for p in model.parameters())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.llm.tiny", description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--config", default=None, help=f"model shape YAML (default {DEFAULT_CONFIG})")
    a = ap.parse_args(argv)
    try:
        shape = TinyModelConfig.from_yaml(a.config)
    except (OSError, SkypilotError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = build_tiny_model(a.out_dir, a.seed, shape)
    print(f"tiny Qwen3 model ({parameter_count(out):,} parameters) written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
