"""The transformers backend on a tiny Qwen3-architecture model built here (offline)."""

from __future__ import annotations

import json
import shutil

import pytest

torch = pytest.importorskip("torch")

from skypilot.llm import make_backend  # noqa: E402
from skypilot.llm.backend import CachedBackend, ChatMessage, GenerationParams, LLMError  # noqa: E402
from skypilot.llm.hf_backend import TransformersBackend  # noqa: E402
from skypilot.llm.loading import pick_device_dtype  # noqa: E402
from skypilot.llm.tiny import TinyModelConfig, build_tiny_model  # noqa: E402
from skypilot.llm.tokenizer import EMPTY_THINK  # noqa: E402

MSGS = [ChatMessage("system", "You are Skypilot."), ChatMessage("user", "Map 3 x 3. Plan the path.")]
SAMPLED = GenerationParams(max_new_tokens=24, temperature=1.0, top_p=1.0, top_k=0, seed=7)


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    # One intra-op thread: on a busy 2-core machine two spinning OpenMP threads make the tiny
    # model's calls 10x slower (bench/llm_backends.py). Restored for the tests after these.
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    return build_tiny_model(tmp_path_factory.mktemp("tiny") / "m", seed=0)


@pytest.fixture(scope="module")
def backend(model_dir):
    return TransformersBackend(model_dir)


def test_tiny_model_is_qwen3_shaped_and_seeded(model_dir, tmp_path):
    cfg = json.loads((model_dir / "config.json").read_text())
    shape = TinyModelConfig.from_yaml()
    assert cfg["model_type"] == "qwen3" and cfg["architectures"] == ["Qwen3ForCausalLM"]
    assert (cfg["hidden_size"], cfg["num_hidden_layers"], cfg["num_attention_heads"], cfg["num_key_value_heads"],
            cfg["head_dim"]) == (shape.hidden_size, shape.num_hidden_layers, 4, 2, 16)
    assert cfg["vocab_size"] == 107
    again = build_tiny_model(tmp_path / "again", seed=0)
    assert (again / "model.safetensors").read_bytes() == (model_dir / "model.safetensors").read_bytes()
    other = build_tiny_model(tmp_path / "other", seed=1)
    assert (other / "model.safetensors").read_bytes() != (model_dir / "model.safetensors").read_bytes()


def test_cpu_picks_fp32_and_the_prompt_ends_with_the_empty_think_block(backend):
    assert pick_device_dtype("cpu") == ("cpu", torch.float32)
    assert pick_device_dtype("cpu", "bf16") == ("cpu", torch.bfloat16)
    assert backend.device == "cpu" and backend.dtype == torch.float32
    assert backend.render(MSGS).endswith("<|im_start|>assistant\n" + EMPTY_THINK)
    with pytest.raises(LLMError, match="unknown dtype"):
        pick_device_dtype("cpu", "int3")


def test_greedy_is_deterministic_and_counts_tokens(backend):
    p = GenerationParams(max_new_tokens=16, temperature=0.0)
    a, b = backend.chat(MSGS, p), backend.chat(MSGS, p)
    assert a.text == b.text and a.completion_tokens == b.completion_tokens
    assert a.prompt_tokens == len(backend.tokenizer.encode(backend.render(MSGS), add_special_tokens=False))
    assert 1 <= a.completion_tokens <= 16
    assert a.finish_reason in ("stop", "length")
    if a.finish_reason == "length":
        assert a.completion_tokens == 16
    assert a.backend == "transformers" and a.latency_s > 0


def test_seeded_sampling_reproduces_and_leaves_the_global_rng_alone(backend):
    torch.manual_seed(123)
    before = torch.rand(1).item()
    torch.manual_seed(123)
    a = backend.chat(MSGS, SAMPLED)
    after = torch.rand(1).item()
    assert after == before  # the backend sampled in a forked RNG
    b = backend.chat(MSGS, SAMPLED)
    assert a.text == b.text and a.completion_tokens == b.completion_tokens
    others = {backend.chat(MSGS, GenerationParams(24, 1.0, 1.0, 0, seed=s)).text for s in range(1, 5)}
    assert len(others | {a.text}) >= 3  # the seed matters (random weights: near-uniform output)


def test_finish_reason_length_and_stop(backend):
    # Force the stop token at step 3 with a logits processor (the constrained decoder's hook).
    class StopAt:
        def __init__(self, n, stop):
            self.n, self.stop, self.start = n, stop, None

        def __call__(self, input_ids, scores):
            self.start = self.start or input_ids.shape[1]
            if input_ids.shape[1] - self.start >= self.n:
                scores[:] = -float("inf")
                scores[:, self.stop] = 0.0
            else:
                scores[:, self.stop] = -float("inf")
            return scores

    out = backend.chat(MSGS, GenerationParams(max_new_tokens=10, temperature=0.0),
                       logits_processor=[StopAt(3, backend.tokenizer.eos_token_id)])
    assert out.finish_reason == "stop" and out.completion_tokens == 4
    out = backend.chat(MSGS, GenerationParams(max_new_tokens=5, temperature=0.0),
                       logits_processor=[StopAt(99, backend.tokenizer.eos_token_id)])
    assert out.finish_reason == "length" and out.completion_tokens == 5


def test_thinking_is_stripped(backend):
    tok = backend.tokenizer
    forced = tok.encode("<think>\nhmm\n</think>\n\nN E", add_special_tokens=False) + [tok.eos_token_id]

    class Force:
        start = None

        def __call__(self, input_ids, scores):
            self.start = self.start or input_ids.shape[1]
            i = input_ids.shape[1] - self.start
            scores[:] = -float("inf")
            scores[:, forced[min(i, len(forced) - 1)]] = 0.0
            return scores

    out = backend.chat(MSGS, GenerationParams(max_new_tokens=40, temperature=0.0), logits_processor=[Force()])
    assert out.text == "N E" and out.extras["thinking"] == "hmm"
    assert out.completion_tokens == len(forced) and out.finish_reason == "stop"


def test_context_overflow_is_an_llm_error(backend):
    with pytest.raises(LLMError, match="exceeds the model's context of 4096"):
        backend.chat([ChatMessage("user", "x" * 5000)], GenerationParams(max_new_tokens=4, temperature=0))


def test_missing_dir_no_weights_no_template_are_clear_errors(model_dir, tmp_path):
    with pytest.raises(LLMError, match="does not exist"):
        TransformersBackend(tmp_path / "nope")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(LLMError, match="no config.json"):
        TransformersBackend(empty)
    noweights = tmp_path / "noweights"
    shutil.copytree(model_dir, noweights)
    (noweights / "model.safetensors").unlink()
    with pytest.raises(LLMError, match="has no weights"):
        TransformersBackend(noweights)
    notemplate = tmp_path / "notemplate"
    shutil.copytree(model_dir, notemplate)
    (notemplate / "chat_template.jinja").unlink(missing_ok=True)
    cfg = json.loads((notemplate / "tokenizer_config.json").read_text())
    cfg.pop("chat_template", None)
    (notemplate / "tokenizer_config.json").write_text(json.dumps(cfg))
    with pytest.raises(LLMError, match="no chat template"):
        TransformersBackend(notemplate)


def test_make_backend_and_cache(model_dir, tmp_path):
    b = make_backend("transformers", model_dir=str(model_dir), cache_dir=tmp_path / "cache")
    assert isinstance(b, CachedBackend)
    p = GenerationParams(max_new_tokens=8, temperature=0.0)
    first = b.chat(MSGS, p)
    again = b.chat(MSGS, p)
    assert (b.misses, b.hits) == (1, 1) and again.cached and again.text == first.text
    with pytest.raises(LLMError, match="unknown LLM backend"):
        make_backend("gpt5")
    with pytest.raises(LLMError, match="parameters: model_dir"):
        make_backend("transformers", model_path="x")


def test_a_template_without_the_thinking_switch_still_renders(model_dir, tmp_path):
    # A plain ChatML template (no enable_thinking branch), as Qwen3-Instruct-2507 or llama ship.
    plain = tmp_path / "plain"
    shutil.copytree(model_dir, plain)
    (plain / "chat_template.jinja").write_text(
        "{% for m in messages %}{{ '<|im_start|>' + m.role + '\\n' + m.content + '<|im_end|>\\n' }}{% endfor %}"
        "{% if add_generation_prompt %}{{ '<|im_start|>assistant\\n' }}{% endif %}")
    b = TransformersBackend(plain)
    assert b.render(MSGS).endswith("Plan the path.<|im_end|>\n<|im_start|>assistant\n")
    out = b.chat(MSGS, GenerationParams(max_new_tokens=4, temperature=0.0))
    assert out.prompt_tokens == len(b.tokenizer.encode(b.render(MSGS), add_special_tokens=False))


def test_make_backend_builds_model_backends_only():
    # The model-free proposer lives with the planners (skypilot.planners.mcts.default_backend):
    # the llm package builds no planner.
    with pytest.raises(LLMError, match=r"unknown LLM backend 'proposer' \(one of transformers, openai\)"):
        make_backend("proposer")


def test_concurrent_sampled_calls_stay_reproducible(backend):
    from concurrent.futures import ThreadPoolExecutor

    seeds = [11, 12, 13, 14] * 2
    alone = {s: backend.chat(MSGS, GenerationParams(16, 1.0, 1.0, 0, seed=s)).text for s in set(seeds)}
    with ThreadPoolExecutor(4) as pool:
        texts = list(pool.map(lambda s: backend.chat(MSGS, GenerationParams(16, 1.0, 1.0, 0, seed=s)).text, seeds))
    assert texts == [alone[s] for s in seeds]
