"""`lora_settings.init_from`: a LoRA run continues a saved adapter (the instruction reader's second
stage, config/train/reader-gold.yaml) instead of starting from a fresh one."""

from __future__ import annotations

from pathlib import Path

import pytest

from skypilot.errors import RefusedInputError
from skypilot.llm.tokenizer import tiny_tokenizer
from skypilot.train.config import LoraSettings
from skypilot.train.model import apply_lora, build_model, trainable_parameters

SHAPE = {"hidden_size": 32, "intermediate_size": 64, "num_hidden_layers": 2, "num_attention_heads": 2,
         "num_key_value_heads": 1, "head_dim": 16}


def _lora_state(model) -> dict:
    return {k.replace(".default", ""): v.detach().clone() for k, v in model.state_dict().items() if "lora_" in k}


def test_init_from_loads_the_saved_adapter_trainable(tmp_path: Path) -> None:
    import torch

    tok = tiny_tokenizer()
    first = apply_lora(build_model(SHAPE, tok), LoraSettings(r=4, alpha=8, dropout=0.0))
    with torch.no_grad():
        for name, p in first.named_parameters():
            if "lora_B" in name:
                p.fill_(0.25)  # a fresh adapter's B is zero: make the saved one tell apart
    first.save_pretrained(str(tmp_path / "adapter"))
    fresh = apply_lora(build_model(SHAPE, tok), LoraSettings(r=4, alpha=8, dropout=0.0))
    cont = apply_lora(build_model(SHAPE, tok), LoraSettings(r=4, alpha=8, dropout=0.0, init_from=str(tmp_path / "adapter")))
    saved, fresh_s, cont_s = _lora_state(first), _lora_state(fresh), _lora_state(cont)
    assert saved.keys() == cont_s.keys()
    assert all(torch.equal(saved[k], cont_s[k]) for k in saved)
    assert not all(torch.equal(saved[k], fresh_s[k]) for k in saved)
    assert trainable_parameters(cont) == trainable_parameters(first) > 0


def test_init_from_a_directory_without_an_adapter_is_refused(tmp_path: Path) -> None:
    tok = tiny_tokenizer()
    with pytest.raises(RefusedInputError, match="init_from: no peft adapter"):
        apply_lora(build_model(SHAPE, tok), LoraSettings(init_from=str(tmp_path)))
