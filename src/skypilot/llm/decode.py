"""A lean decode loop for small causal LMs, constrained by the map or free.

``model.generate`` spends most of its time per step outside the model for a 4 M-parameter
network (stopping criteria, logits-processor lists, cache bookkeeping, re-checks), so a
100-move plan decodes far slower than the model could. This loop does one forward per token
with the KV cache and nothing else: the constraint is a :class:`~skypilot.llm.constrained.
WalkTracker` (a [batch, K] bool matrix per step over K <= 10 candidate ids, no Python
re-validation of the walk), and under the constraint the model's output head is evaluated
only on those K rows (the hidden state times K embedding rows instead of the whole
vocabulary: 151,936 rows for Qwen). Masking every other token and taking the arg-max or a
sample is the same distribution as ``generate`` with :class:`~skypilot.llm.constrained.
MapLogitsProcessor`; a test checks both give the same greedy plan.

Entry points: :func:`prompt_ids` (the A1 prompt as token ids, byte for byte the training
prompt), :func:`decode` (this loop), :func:`generate_hf` (``model.generate`` + the processor).
"""

from __future__ import annotations

import contextlib
import inspect
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from skypilot.errors import RefusedInputError
from skypilot.grid import Cell
from skypilot.llm.constrained import MoveTokens, WalkTracker, logits_processor_list
from skypilot.llm.prompts import MOVE_LETTERS
from skypilot.llm.tokenizer import encode_chat

MOVE_INDEX = {m: i for i, m in enumerate(MOVE_LETTERS)}

# model types whose logits are exactly lm_head(final hidden state): no soft-capping or scale,
# so the K-row head gives the same numbers as the full one
_PLAIN_HEAD_TYPES = frozenset({"qwen3", "qwen2", "llama", "mistral", "qwen3_moe", "qwen2_moe"})


@dataclass
class DecodeResult:
    """One generation. ``token_ids`` are the new tokens (the end token included when emitted)."""

    token_ids: list[int]
    text: str
    prompt_tokens: int
    prefill_s: float
    decode_s: float
    constraint_s: float = 0.0  # time spent in the tracker (allowed + advance), inside decode_s
    moves: list[str] = field(default_factory=list)  # constrained: the tracker's moves
    cells: list[Cell] = field(default_factory=list)  # constrained: the cells flown (start excluded)
    complete: bool | None = None  # constrained: every required cell covered
    finish_reason: str = "stop"  # "stop" (end token) | "length" (max_new_tokens)

    @property
    def new_tokens(self) -> int:
        return len(self.token_ids)

    @property
    def total_s(self) -> float:
        return self.prefill_s + self.decode_s

    @property
    def tokens_per_s(self) -> float:
        """Decode rate (new tokens over decode time; the prompt's prefill is counted apart)."""
        return self.new_tokens / self.decode_s if self.decode_s > 0 else float("inf")


def prompt_ids(tokenizer: Any, messages: Sequence[Any]) -> list[int]:
    """The generation prompt of ``messages`` (ChatMessage or dicts) as token ids, rendered by
    the tokenizer's chat template in non-thinking mode: the same text the training set holds
    before its answer."""

    dicts = [m.as_dict() if hasattr(m, "as_dict") else dict(m) for m in messages]
    text = encode_chat(tokenizer, dicts, add_generation_prompt=True)
    return list(tokenizer.encode(text, add_special_tokens=False))


@contextlib.contextmanager
def torch_threads(n: int) -> Iterator[None]:
    """Run with ``n`` torch intra-op threads (0 = leave torch's setting), then restore it. A
    small model gains nothing from more than one; on a shared CPU more threads spin-wait
    against each other (measured here: 20x slower per token under load)."""
    import torch

    before = torch.get_num_threads()
    if n > 0 and n != before:
        torch.set_num_threads(n)
    try:
        yield
    finally:
        if torch.get_num_threads() != before:
            torch.set_num_threads(before)


class _Stepper:
    """Forward passes with the KV cache, through whichever keyword this transformers calls it."""

    def __init__(self, model: Any, head_ids: np.ndarray | None):
        import torch

        self.model = model
        sig = inspect.signature(model.forward).parameters
        self.cache_kw = "cache" if "cache" in sig else "past_key_values"
        self.cache: Any = None
        self.head = None
        self.base: Any = None
        mtype = getattr(getattr(model, "config", None), "model_type", "")
        out_emb = model.get_output_embeddings() if hasattr(model, "get_output_embeddings") else None
        base = getattr(model, getattr(model, "base_model_prefix", "model"), None)
        if head_ids is not None and mtype in _PLAIN_HEAD_TYPES and out_emb is not None and base is not None:
            idx = torch.as_tensor(head_ids, device=out_emb.weight.device)
            self.head = out_emb.weight.index_select(0, idx).detach()  # [K, hidden]
            bias = getattr(out_emb, "bias", None)
            self.head_bias = None if bias is None else bias.index_select(0, idx).detach()
            self.base = base
            bsig = inspect.signature(base.forward).parameters
            self.base_cache_kw = "cache" if "cache" in bsig else "past_key_values"

    def __call__(self, ids: Any) -> Any:
        """Logits of the last position: [batch, K] on the K-row head, else [batch, vocab]."""
        if self.head is not None:
            out = self.base(input_ids=ids, use_cache=True, **{self.base_cache_kw: self.cache})
            self.cache = cache_of(out)
            h = out.last_hidden_state[:, -1]
            logits = h @ self.head.T
            return logits if self.head_bias is None else logits + self.head_bias
        out = self.model(input_ids=ids, use_cache=True, logits_to_keep=1, **{self.cache_kw: self.cache})
        self.cache = cache_of(out)
        return out.logits[:, -1]


def cache_of(out: Any) -> Any:
    """A forward output's KV cache, by its transformers 5 name or the older one."""
    cache = getattr(out, "cache", None)
    return cache if cache is not None else getattr(out, "past_key_values", None)


def _pick(logits: Any, allowed: Any, temperature: float, top_k: int, top_p: float, gen: Any) -> Any:
    """Arg-max (temperature 0) or a top-k / top-p sample among the allowed entries; [batch]."""
    import torch

    if allowed is not None:
        logits = logits.masked_fill(~allowed, float("-inf"))
    if temperature <= 0:
        return logits.argmax(dim=-1)
    logits = logits / temperature
    if 0 < top_k < logits.shape[-1]:
        kth = torch.topk(logits, top_k, dim=-1).values[:, -1:]
        logits = logits.masked_fill(logits < kth, float("-inf"))
    if 0 < top_p < 1:
        sorted_l, order = torch.sort(logits, descending=True, dim=-1)
        probs = sorted_l.softmax(-1)
        drop = probs.cumsum(-1) - probs > top_p  # keep the smallest set reaching top_p
        sorted_l = sorted_l.masked_fill(drop, float("-inf"))
        logits = torch.full_like(logits, float("-inf")).scatter(-1, order, sorted_l)
    probs = logits.softmax(-1)
    return torch.multinomial(probs, 1, generator=gen).squeeze(-1)


def decode(
    model: Any,
    prompt: Sequence[int],
    tokens: MoveTokens,
    tracker: WalkTracker | None = None,
    *,
    max_new_tokens: int = 512,
    temperature: float = 0.0,
    top_k: int = 20,
    top_p: float = 0.8,
    seed: int = 0,
    tokenizer: Any = None,
    k_row_head: bool = True,
    revisit_penalty: float = 0.0,
) -> DecodeResult:
    """Decode one answer to ``prompt`` (batch 1). With ``tracker`` every step is masked to the
    constraint (and stops when the tracker's row ends, at the latest after its move limit + 1);
    without it the model runs free until an end token or ``max_new_tokens``. Deterministic
    for a seed (greedy when ``temperature`` is 0). ``tokenizer`` only decodes the text."""
    import torch

    if tracker is not None and tracker.batch != 1:
        raise RefusedInputError("decode() runs one walk; use generate_hf for batches")
    cand = tracker.candidates if tracker is not None else None
    step = _Stepper(model, cand if (tracker is not None and k_row_head) else None)
    device = next(model.parameters()).device
    gen = torch.Generator(device="cpu").manual_seed(int(seed))
    end = set(tokens.end)
    cand_t = torch.as_tensor(cand, device=device) if cand is not None else None
    limit = max_new_tokens if tracker is None else min(max_new_tokens, tracker.constraint.max_moves + 1)
    out_ids: list[int] = []
    constraint_s = 0.0
    finish = "length"
    with torch.inference_mode():
        t0 = time.perf_counter()
        logits = step(torch.as_tensor([list(prompt)], dtype=torch.long, device=device))
        t1 = time.perf_counter()
        for _ in range(limit):
            if tracker is not None:
                c0 = time.perf_counter()
                allowed = torch.from_numpy(tracker.allowed())
                bias = torch.from_numpy(tracker.revisit_bias(revisit_penalty)) if revisit_penalty else None
                constraint_s += time.perf_counter() - c0
                if step.head is None:  # full-vocabulary logits: keep the candidates' columns
                    logits = logits.index_select(1, cand_t)
                if bias is not None:
                    logits = logits.float().cpu() + bias
                j = _pick(logits.float().cpu(), allowed, temperature, top_k, top_p, gen)
                tok = int(cand[int(j[0])])  # type: ignore[index]  # cand is set whenever tracker is
                c0 = time.perf_counter()
                tracker.advance([tok])
                constraint_s += time.perf_counter() - c0
            else:
                tok = int(_pick(logits.float().cpu(), None, temperature, top_k, top_p, gen)[0])
            out_ids.append(tok)
            if tok in end:
                finish = "stop"
                break
            logits = step(torch.tensor([[tok]], dtype=torch.long, device=device))
        t2 = time.perf_counter()
    text = tokenizer.decode(out_ids, skip_special_tokens=True) if tokenizer is not None else ""
    res = DecodeResult(out_ids, text, len(prompt), t1 - t0, t2 - t1, constraint_s, finish_reason=finish)
    if tracker is not None:
        res.moves, res.cells, res.complete = tracker.letters(0), tracker.cells(0), tracker.complete(0)
    return res


def decode_ego(
    model: Any,
    prefix: Sequence[int],
    tokens: MoveTokens,
    tracker: WalkTracker,
    codec: Any,
    *,
    constrained: bool = True,
    max_new_tokens: int = 512,
    temperature: float = 0.0,
    top_k: int = 20,
    top_p: float = 0.8,
    seed: int = 0,
    tokenizer: Any = None,
) -> DecodeResult:
    """The lean loop for the egocentric format (:mod:`skypilot.llm.ego`): after every move the
    observation tokens of ``codec`` (what the drone sees from its new cell) are fed with the
    move in one forward; the model only chooses moves and the end. ``tracker`` follows the walk
    either way; with ``constrained`` it masks the choice, without it the model picks from the
    whole vocabulary and the walk stops at the first token that is not a legal move (the text
    then ends with it, so the validator names the fault). ``text`` is the move string."""
    import torch

    if tracker.batch != 1:
        raise RefusedInputError("decode_ego() runs one walk")
    cand = tracker.candidates
    step = _Stepper(model, cand if constrained else None)
    device = next(model.parameters()).device
    gen = torch.Generator(device="cpu").manual_seed(int(seed))
    end = set(tokens.end)
    c = tracker.constraint
    limit = min(max_new_tokens, c.max_moves + 1)
    out_ids: list[int] = []
    words: list[str] = []
    constraint_s = 0.0
    finish = "length"
    with torch.inference_mode():
        t0 = time.perf_counter()
        first = codec.observe(tracker.todo[0], int(tracker.pos[0]))
        logits = step(torch.as_tensor([[*prefix, *first]], dtype=torch.long, device=device))
        t1 = time.perf_counter()
        for _ in range(limit):
            c0 = time.perf_counter()
            if constrained:
                allowed = torch.from_numpy(tracker.allowed())
                constraint_s += time.perf_counter() - c0
                tok = int(cand[int(_pick(logits.float().cpu(), allowed, temperature, top_k, top_p, gen)[0])])
            else:
                tok = int(_pick(logits.float().cpu(), None, temperature, top_k, top_p, gen)[0])
                letter = tokens.letter(tok)
                legal = tok in end or (letter is not None and int(tracker.steps[0]) < c.max_moves
                                       and c.step_to[int(tracker.pos[0]), MOVE_INDEX[letter]] >= 0)
                if not legal:  # off the map, into an obstacle, or not a move at all: the walk ends here
                    out_ids.append(tok)
                    words.append(letter if letter is not None else (tokenizer.decode([tok]) if tokenizer else f"<{tok}>"))
                    finish = "invalid"
                    break
            c0 = time.perf_counter()
            tracker.advance([tok])
            out_ids.append(tok)
            if tok in end:
                constraint_s += time.perf_counter() - c0
                finish = "stop"
                break
            words.append(tokens.letter(tok) or "?")
            obs = codec.observe(tracker.todo[0], int(tracker.pos[0]))
            out_ids.extend(obs)
            constraint_s += time.perf_counter() - c0
            logits = step(torch.tensor([[tok, *obs]], dtype=torch.long, device=device))
        t2 = time.perf_counter()
    res = DecodeResult(out_ids, " ".join(words), len(prefix) + len(first), t1 - t0, t2 - t1, constraint_s,
                       finish_reason=finish)
    res.moves, res.cells, res.complete = tracker.letters(0), tracker.cells(0), tracker.complete(0)
    return res


def decode_ego_best(
    model: Any,
    prefix: Sequence[int],
    tokens: MoveTokens,
    tracker: WalkTracker,
    codec: Any,
    *,
    temperature: float = 0.7,
    top_k: int = 20,
    top_p: float = 0.95,
    seed: int = 0,
) -> DecodeResult:
    """Best of ``tracker.batch`` constrained walks in the egocentric format, decoded together
    (one batched forward per step: on a CPU a batch of 8 rows costs little more than one).
    Row 0 is the greedy walk, the others are sampled at ``temperature``; the result is the
    complete walk with the fewest moves (ties: the lowest row, so greedy wins a tie), else the
    walk that covered most. ``token_ids`` / ``new_tokens`` count every row's tokens."""
    import torch

    n = tracker.batch
    cand = tracker.candidates
    step = _Stepper(model, cand)
    device = next(model.parameters()).device
    gen = torch.Generator(device="cpu").manual_seed(int(seed))
    limit = tracker.constraint.max_moves + 1
    end0 = int(tokens.end[0])
    first = codec.observe(tracker.todo[0], int(tracker.pos[0]))
    width = 1 + len(first)  # a move and its observations
    total = 0
    constraint_s = 0.0
    with torch.inference_mode():
        t0 = time.perf_counter()
        logits = step(torch.as_tensor([[*prefix, *first]] * n, dtype=torch.long, device=device))
        t1 = time.perf_counter()
        for _ in range(limit):
            c0 = time.perf_counter()
            allowed = torch.from_numpy(tracker.allowed())
            constraint_s += time.perf_counter() - c0
            lg = logits.float().cpu()
            j = _pick(lg, allowed, temperature, top_k, top_p, gen)
            j[0] = lg[0].masked_fill(~allowed[0], float("-inf")).argmax()
            toks = cand[j.numpy()]
            c0 = time.perf_counter()
            active = ~tracker.done
            tracker.advance(toks)
            total += int(active.sum())
            if tracker.done.all():
                constraint_s += time.perf_counter() - c0
                break
            feed = [[int(toks[b]), *codec.observe(tracker.todo[b], int(tracker.pos[b]))] if not tracker.done[b]
                    else [end0] * width for b in range(n)]  # an ended row's input is never read
            constraint_s += time.perf_counter() - c0
            logits = step(torch.tensor(feed, dtype=torch.long, device=device))
        t2 = time.perf_counter()
    complete = [bool(tracker.complete(b)) for b in range(n)]
    best = min(range(n), key=lambda b: (not complete[b], int(tracker.left[b]), int(tracker.steps[b]), b))
    moves = tracker.letters(best)
    res = DecodeResult([], " ".join(moves), len(prefix) + len(first), t1 - t0, t2 - t1, constraint_s)
    res.token_ids = [0] * (total * width)  # every row's tokens (the count is what callers read)
    res.moves, res.cells, res.complete = moves, tracker.cells(best), complete[best]
    return res


def generate_hf(
    model: Any,
    prompt: Sequence[int],
    tokens: MoveTokens,
    tracker: WalkTracker | None = None,
    *,
    max_new_tokens: int = 512,
    temperature: float = 0.0,
    top_k: int = 20,
    top_p: float = 0.8,
    seed: int = 0,
    tokenizer: Any = None,
    revisit_penalty: float = 0.0,
) -> DecodeResult:
    """The same generation through ``model.generate`` (with :class:`MapLogitsProcessor` when
    ``tracker`` is given; its tracker is replaced by the processor's own, same constraint)."""
    import torch

    device = next(model.parameters()).device
    kwargs: dict[str, Any] = {
        "max_new_tokens": max_new_tokens if tracker is None else min(max_new_tokens, tracker.constraint.max_moves + 1),
        "eos_token_id": list(tokens.end),
        "pad_token_id": getattr(model.generation_config, "pad_token_id", None) or tokens.end[0],
    }
    if temperature > 0:
        kwargs.update(do_sample=True, temperature=temperature, top_k=top_k, top_p=top_p)
    else:
        kwargs.update(do_sample=False, temperature=None, top_k=None, top_p=None)
    procs = None
    if tracker is not None:
        procs = logits_processor_list(tracker.constraint, tokens, batch=1, revisit_penalty=revisit_penalty)
        kwargs["logits_processor"] = procs
    ids = torch.as_tensor([list(prompt)], dtype=torch.long, device=device)
    torch.manual_seed(int(seed))
    with torch.inference_mode():
        t0 = time.perf_counter()
        seq = model.generate(ids, attention_mask=torch.ones_like(ids), **kwargs)
        t1 = time.perf_counter()
    new = seq[0, len(prompt):].tolist()
    end = set(tokens.end)
    if end & set(new):
        new = new[: next(i for i, t in enumerate(new) if t in end) + 1]
        finish = "stop"
    else:
        finish = "length"
    text = tokenizer.decode(new, skip_special_tokens=True) if tokenizer is not None else ""
    res = DecodeResult(new, text, len(prompt), 0.0, t1 - t0, finish_reason=finish)
    if procs is not None:
        procs[0].consume(seq)
        tr = procs[0].tracker
        res.moves, res.cells, res.complete = tr.letters(0), tr.cells(0), tr.complete(0)
    return res


__all__ = ["DecodeResult", "decode", "decode_ego", "decode_ego_best", "generate_hf", "prompt_ids", "torch_threads"]
