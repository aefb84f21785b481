"""Constrained decoding with Qwen's real vocabulary (151,643 BPE ranks from dashscope, offline):
prompts and the move alphabet encode, every move is one token, and the processor masks a
Qwen-sized score vector and drives a Qwen3-vocabulary model to a valid walk."""

from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("dashscope", reason="the Qwen vocabulary ships with dashscope (a test dependency)")

from skypilot.coverage import CoverageState, validate_plan  # noqa: E402
from skypilot.grid import generate_map  # noqa: E402
from skypilot.llm.backend import PlanningContext  # noqa: E402
from skypilot.llm.constrained import MapConstraint, MapLogitsProcessor, MoveTokens, WalkTracker  # noqa: E402
from skypilot.llm.decode import decode, generate_hf, prompt_ids  # noqa: E402
from skypilot.llm.prompts import build_messages, parse_plan, training_sample  # noqa: E402
from skypilot.llm.tokenizer import encode_chat, qwen_tokenizer  # noqa: E402

QWEN_VOCAB = 151_936  # Qwen3's embedding rows (the tokenizer has 151,669 tokens)


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)  # see test_llm_constrained.one_thread
    yield
    torch.set_num_threads(before)


@pytest.fixture(scope="module")
def qwen():
    return qwen_tokenizer()


@pytest.fixture(scope="module")
def moves(qwen):
    return MoveTokens.from_tokenizer(qwen)


def test_moves_are_single_qwen_tokens_and_end_is_im_end(qwen, moves):
    for i, m in enumerate("NESW"):
        assert qwen.encode(m, add_special_tokens=False) == [moves.first[i]]
        assert qwen.encode(" " + m, add_special_tokens=False) == [moves.after[i]]
    assert 151645 in moves.end  # <|im_end|>
    assert qwen.encode("N E E S W", add_special_tokens=False) == [moves.first[0], moves.after[1], moves.after[1],
                                                                   moves.after[2], moves.after[3]]


def test_a_training_sample_tokenizes_as_prompt_then_move_tokens(qwen, moves):
    grid = generate_map("scattered", "medium", 10, 10, seed=4)
    start = grid.free_cells()[0]
    ctx = PlanningContext(grid, CoverageState.empty(grid), start)
    tr = WalkTracker(MapConstraint.build(grid, None, start), moves)
    for _ in range(12):
        tr.advance([tr.allowed_ids()[0]])
    full = qwen.encode(encode_chat(qwen, training_sample(ctx, tr.cells()), add_generation_prompt=False),
                       add_special_tokens=False)
    prompt = prompt_ids(qwen, build_messages(ctx))
    assert full[: len(prompt)] == prompt  # the inference prompt is the training prefix, token for token
    assert qwen.decode(prompt).endswith("<|im_start|>assistant\n<think>\n\n</think>\n\n")
    letters = tr.letters()
    expect = [moves.first["NESW".index(letters[0])]] + [moves.after["NESW".index(m)] for m in letters[1:]]
    assert full[len(prompt): len(prompt) + len(expect) + 1] == [*expect, 151645]
    assert len(prompt) < 700  # a 10 x 10 A1 prompt in Qwen tokens


def test_processor_on_qwen_sized_scores_walks_validly(moves):
    """Random scores over the whole 151,936-entry vocabulary, arg-max after the mask, step by step."""
    grid = generate_map("blocks", "dense", 10, 10, seed=8)
    start = grid.free_cells()[3]
    c = MapConstraint.build(grid, None, start, max_moves=60)
    proc = MapLogitsProcessor(c, moves)
    gen = torch.Generator().manual_seed(0)
    ids = torch.zeros(1, 50, dtype=torch.long)
    for _ in range(c.max_moves + 1):
        scores = proc(ids, torch.randn(1, QWEN_VOCAB, generator=gen))
        assert int(torch.isfinite(scores).sum()) <= 5
        tok = scores.argmax(-1, keepdim=True)
        ids = torch.cat([ids, tok], dim=1)
        if int(tok) in moves.end:
            break
    proc.consume(ids)
    tr = proc.tracker
    assert tr.done[0] and validate_plan(grid, start, tr.cells()) == []
    assert tr.complete() or len(tr.cells()) == c.max_moves


@pytest.mark.slow
def test_a_qwen3_vocabulary_model_decodes_a_valid_walk(qwen, moves):
    """A randomly initialised Qwen3 with Qwen's full vocabulary (hidden 16: the embedding is
    the model), through both decoders."""
    from transformers import Qwen3Config, Qwen3ForCausalLM

    cfg = Qwen3Config(vocab_size=QWEN_VOCAB, hidden_size=16, intermediate_size=32, num_hidden_layers=1,
                      num_attention_heads=2, num_key_value_heads=1, head_dim=8, tie_word_embeddings=True,
                      eos_token_id=151645, pad_token_id=151643, bos_token_id=None)
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(0)
        model = Qwen3ForCausalLM(cfg).eval()
    grid = generate_map("blocks", "medium", 8, 8, seed=1)
    start = grid.free_cells()[0]
    ids = prompt_ids(qwen, build_messages(PlanningContext(grid, CoverageState.empty(grid), start)))
    c = MapConstraint.build(grid, None, start, max_moves=20)
    lean = decode(model, ids, moves, WalkTracker(c, moves), tokenizer=qwen)
    hf = generate_hf(model, ids, moves, WalkTracker(c, moves), tokenizer=qwen)
    assert lean.cells and lean.token_ids == hf.token_ids
    assert validate_plan(grid, start, lean.cells) == []
    assert parse_plan(lean.text, start).cells == lean.cells
