"""The domain tokenizer and the Qwen vocabulary: moves are one token each, the chat template
renders as Qwen3's non-thinking mode, real prompts round-trip."""

from __future__ import annotations

import json

import numpy as np
import pytest

from skypilot.coverage import CoverageState
from skypilot.grid import GridMap
from skypilot.instruction import instruction_set, parse_instruction
from skypilot.llm.backend import Action, PlanningContext
from skypilot.llm.prompts import build_messages, training_sample
from skypilot.llm.tokenizer import (
    CHARSET,
    EMPTY_THINK,
    TokenizerError,
    build_domain_tokenizer,
    check_chat_template,
    domain_vocab,
    encode_chat,
    move_token_ids,
    qwen_tokenizer,
    save_tokenizer,
)


@pytest.fixture(scope="module")
def tok():
    return build_domain_tokenizer()


@pytest.fixture(scope="module")
def qwen():
    return qwen_tokenizer()


def _context(seed: int = 3) -> PlanningContext:
    rng = np.random.default_rng(seed)
    obstacles = rng.random((10, 12)) < 0.15
    obstacles[0, 0] = False
    grid = GridMap(obstacles)
    cov = CoverageState.empty(grid)
    cov.visits[0, 0:3] = np.where(obstacles[0, 0:3], 0, 1)
    spec = parse_instruction(instruction_set(seed, 1, 12, 10)[0], 12, 10)
    return PlanningContext(grid, cov, (0, 0), Action.GENERATE, spec)


def test_vocabulary_is_small_fixed_and_covers_printable_ascii(tok):
    assert len(tok) == len(domain_vocab()) == 107 < 256
    assert build_domain_tokenizer().get_vocab() == tok.get_vocab()  # deterministic
    for ch in CHARSET:
        assert tok.convert_tokens_to_ids(ch) != tok.unk_token_id
    assert tok.eos_token == "<|im_end|>" and tok.pad_token == "<|endoftext|>"
    ids = tok.encode("<|im_start|><think></think><|im_end|>", add_special_tokens=False)
    assert len(ids) == 4 and tok.unk_token_id not in ids


def test_each_move_is_one_token_and_plans_use_those_ids(tok):
    ids = move_token_ids(tok)
    assert set(ids) == {"N", "E", "S", "W"}
    for m, (spaced, bare) in ids.items():
        assert tok.encode(" " + m, add_special_tokens=False) == [spaced]
        assert tok.encode(m, add_special_tokens=False) == [bare]
        assert spaced != bare
    plan = tok.encode("N E E S W", add_special_tokens=False)
    assert plan == [ids["N"][1], ids["E"][0], ids["E"][0], ids["S"][0], ids["W"][0]]
    assert tok.decode(plan) == "N E E S W"


def test_generation_prompt_ends_with_the_empty_think_block_and_training_text_extends_it(tok):
    ctx = _context()
    msgs = [m.as_dict() for m in build_messages(ctx)]
    prompt = encode_chat(tok, msgs, add_generation_prompt=True)
    assert prompt.endswith("<|im_start|>assistant\n" + EMPTY_THINK)
    # Without enable_thinking=False the block is absent, as in Qwen3's template.
    plain = tok.apply_chat_template(msgs, tokenize=False, add_generation_prompt=True)
    assert plain.endswith("<|im_start|>assistant\n")
    sample = training_sample(ctx, [(0, 1), (1, 1), (1, 0)])
    full = encode_chat(tok, sample, add_generation_prompt=False)
    assert full == prompt + "N E S<|im_end|>\n"  # the inference prompt is the training prefix, byte for byte
    # Token level: the training ids begin with the prompt ids, the answer uses the move ids.
    p_ids, f_ids = tok.encode(prompt), tok.encode(full)
    assert f_ids[: len(p_ids)] == p_ids
    mv = move_token_ids(tok)
    assert f_ids[len(p_ids):] == [mv["N"][1], mv["E"][0], mv["S"][0], tok.eos_token_id, tok.encode("\n")[0]]


def test_a_real_prompt_round_trips_without_unknown_tokens(tok):
    for action in (Action.GENERATE, Action.REGENERATE, Action.FINETUNE, Action.EVALUATE):
        ctx = _context(5)
        ctx.action = action
        ctx.plan = [(0, 1), (0, 2)]
        ctx.feedback = ("path enters no-fly zone at (3, 4) (step 3)",)
        text = encode_chat(tok, [m.as_dict() for m in build_messages(ctx)], add_generation_prompt=True)
        ids = tok.encode(text)
        assert tok.unk_token_id not in ids
        assert tok.decode(ids) == text
        assert len(ids) < len(text)  # moves after spaces and the special tokens merge


def test_earlier_assistant_turns_render_without_think_block_as_qwen3(tok):
    msgs = [{"role": "system", "content": "s"}, {"role": "user", "content": "a"},
            {"role": "assistant", "content": "N"}, {"role": "user", "content": "b"},
            {"role": "assistant", "content": "<think>\nwhy\n</think>\n\nE"}]
    text = encode_chat(tok, msgs, add_generation_prompt=False)
    assert text == ("<|im_start|>system\ns<|im_end|>\n<|im_start|>user\na<|im_end|>\n"
                    "<|im_start|>assistant\nN<|im_end|>\n<|im_start|>user\nb<|im_end|>\n"
                    "<|im_start|>assistant\n<think>\nwhy\n</think>\n\nE<|im_end|>\n")


def test_save_and_reload_keeps_ids_and_template(tok, tmp_path):
    from transformers import AutoTokenizer

    save_tokenizer(tok, tmp_path)
    assert json.loads((tmp_path / "tokenizer_config.json").read_text())["tokenizer_class"] == "PreTrainedTokenizerFast"
    again = AutoTokenizer.from_pretrained(tmp_path, local_files_only=True)
    assert again.get_vocab() == tok.get_vocab()
    assert move_token_ids(again) == move_token_ids(tok)
    assert check_chat_template(again).endswith(EMPTY_THINK)


def test_tokenizer_without_moves_or_template_is_refused(tok):
    from tokenizers import Tokenizer
    from tokenizers.models import WordLevel
    from tokenizers.pre_tokenizers import Whitespace
    from transformers import PreTrainedTokenizerFast

    core = Tokenizer(WordLevel({"<unk>": 0, "NE": 1, "N": 2}, unk_token="<unk>"))
    core.pre_tokenizer = Whitespace()
    bad = PreTrainedTokenizerFast(tokenizer_object=core, unk_token="<unk>")
    with pytest.raises(TokenizerError, match="'E' is"):
        move_token_ids(bad)
    with pytest.raises(TokenizerError, match="no chat template"):
        check_chat_template(bad)


def test_qwen_vocabulary_offline_moves_are_single_tokens(qwen):
    assert len(qwen) == 151669
    assert qwen.convert_tokens_to_ids(["<|endoftext|>", "<|im_start|>", "<|im_end|>", "<think>", "</think>"]) == [
        151643, 151644, 151645, 151667, 151668]
    ids = move_token_ids(qwen)
    for m, found in ids.items():
        assert qwen.decode([found[0]]) == " " + m and qwen.decode([found[1]]) == m
        assert all(qwen.decode([i]).strip() == m for i in found)
    # The Qwen2 pre-tokenizer splits digits one by one: "[12, 7]" is 7 tokens, a move is 1.
    assert len(qwen.encode("[12, 7]", add_special_tokens=False)) == 7
    ctx = _context()
    sample = training_sample(ctx, [(0, 1), (1, 1), (1, 0)])
    full = encode_chat(qwen, sample, add_generation_prompt=False)
    tail = qwen.encode(full)[-12:]
    # ... "assistant" "\n" <think> "\n\n" </think> "\n\n" N " E" " S" <|im_end|> "\n"
    assert tail[-10:] == [198, 151667, 271, 151668, 271, ids["N"][1], ids["E"][0], ids["S"][0], 151645, 198]
