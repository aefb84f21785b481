"""The local instruction reader: SmolLM2-135M-Instruct with the trained LoRA adapter, decoding
constrained to the region language (:mod:`skypilot.instruction.reader_dsl`).

Decoding is greedy under a grammar mask, as :mod:`skypilot.llm.constrained` masks moves by the
map: at each step the best-scoring token whose text keeps the answer a prefix of the grammar is
taken, and the end of the turn is allowed only once the answer is complete, so every answer
parses. The answer then becomes a schema object and goes through
:func:`skypilot.instruction.llm_parser.spec_from_json` (the checks, and later the no-fly merge
and hard limits, of any LLM answer).

:func:`load_reader` verifies the base model (:func:`skypilot.llm.reader_model.check_model_dir`)
and merges the adapter; a missing piece is a one-line :class:`ReaderModelError` naming the make
target that builds it.
"""

from __future__ import annotations

import inspect
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from skypilot.instruction.reader_corpus import generate, reader_messages
from skypilot.instruction.reader_dsl import ALPHABET, CORNERS, KINDS, SIDES, is_complete, is_prefix
from skypilot.llm.decode import cache_of, torch_threads
from skypilot.llm.loading import load_model, load_tokenizer
from skypilot.llm.reader_model import BASE_DIR, ROOT, ReaderModelError, check_model_dir

ADAPTER_DIR = ROOT / "models" / "instruction-reader" / "adapter"
MAX_ANSWER_TOKENS = 64
_TOP = 48  # candidates tried in score order before scanning the whole allowed vocabulary


@dataclass
class ConstrainedReader:
    """``reader(text) -> answer`` in the region language. Thread-safe (one read at a time);
    ``cancel()`` stops a read in progress between two tokens (it then raises ReaderCancelled)."""

    model: Any
    tokenizer: Any
    max_tokens: int = MAX_ANSWER_TOKENS
    threads: int = 1  # one torch thread: on a shared CPU more spin-wait (10x slower per token here, loaded)
    _pieces: dict[int, str] = field(default_factory=dict, repr=False)
    _allowed: Any = field(default=None, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _cancel: threading.Event = field(default_factory=threading.Event, repr=False)

    def __post_init__(self) -> None:
        import torch  # noqa: PLC0415

        for tid in grammar_token_ids(self.tokenizer):
            piece = self.tokenizer.decode([tid])
            if piece and set(piece) <= ALPHABET:
                self._pieces[tid] = piece
        self._allowed = torch.tensor(sorted(self._pieces), dtype=torch.long)
        self._end = int(self.tokenizer.convert_tokens_to_ids("<|im_end|>"))
        # transformers 5 renamed the KV-cache keyword; the old one is a FutureWarning
        self._cache_kw = "cache" if "cache" in inspect.signature(self.model.forward).parameters else "past_key_values"

    def prompt_ids(self, text: str) -> list[int]:
        prompt = self.tokenizer.apply_chat_template(reader_messages(text), tokenize=False, add_generation_prompt=True)
        return list(self.tokenizer(prompt, add_special_tokens=False)["input_ids"])

    def cancel(self) -> None:
        self._cancel.set()

    def _choose(self, logits: Any, answer: str) -> int | None:
        """The best token that keeps ``answer`` in the grammar; the end token when it is best
        among those and the answer is complete; None when nothing fits."""
        import torch  # noqa: PLC0415

        done = is_complete(answer)
        order = torch.topk(logits, _TOP).indices.tolist()
        for tid in order:
            if tid == self._end and done:
                return tid
            piece = self._pieces.get(tid)
            if piece is not None and is_prefix(answer + piece):
                return tid
        sub = logits[self._allowed]
        for j in torch.argsort(sub, descending=True).tolist():
            tid = int(self._allowed[j])
            if is_prefix(answer + self._pieces[tid]):
                return tid
        return self._end if done else None

    def __call__(self, text: str) -> str:
        import torch  # noqa: PLC0415

        with self._lock, torch_threads(self.threads), torch.inference_mode():
            self._cancel.clear()
            ids = torch.tensor([self.prompt_ids(text)])
            out = self.model(input_ids=ids, use_cache=True)
            answer = ""
            for _ in range(self.max_tokens):
                if self._cancel.is_set():
                    raise ReaderCancelled("instruction read cancelled")
                tid = self._choose(out.logits[0, -1].float(), answer)
                if tid is None or tid == self._end:
                    break
                answer += self._pieces[tid]
                out = self.model(input_ids=torch.tensor([[tid]]), use_cache=True, **{self._cache_kw: cache_of(out)})
            if not is_complete(answer):
                return "none"  # cut off mid-item: nothing half-read is used
            return answer


def grammar_token_ids(tokenizer: Any) -> set[int]:
    """The tokens an answer can be made of: those of the language's words, numbers and
    separators as the tokenizer splits them (with and without a leading space), those of a
    sample of corpus answers (the tokenization the model was trained on), and every
    single-character token of the alphabet (so any answer of the grammar can be spelled). A
    few hundred, so that masking a step costs little."""
    words = [*KINDS, *SIDES, *CORNERS, "none", "only", "except", "all", "centre", "q", "half", "rows", "cols",
             "rect", "cells", "edge", "corner", *(a + o for a in "xy" for o in (">", "<", ">=", "<=")),
             *(str(n) for n in range(100)), ";", " ;", "; ", " ; "]
    texts = [*words, *(" " + w for w in words), *(a for _, a, _, _ in generate(400, seed=12345))]
    ids: set[int] = set()
    for row in tokenizer(texts, add_special_tokens=False)["input_ids"]:
        ids.update(int(t) for t in row)
    for ch in ALPHABET:
        one = tokenizer.convert_tokens_to_ids(tokenizer.tokenize(ch))
        if len(one) == 1:
            ids.add(int(one[0]))
    return ids


class ReaderCancelled(RuntimeError):
    """A read stopped by :meth:`ConstrainedReader.cancel` (shutdown)."""


_CACHE: dict[tuple[str, str], ConstrainedReader] = {}
_CACHE_LOCK = threading.Lock()


def load_reader(base_dir: str | Path = BASE_DIR, adapter_dir: str | Path | None = ADAPTER_DIR) -> ConstrainedReader:
    """The base model with the adapter merged (``adapter_dir=None``: the base model alone, e.g.
    to measure what training adds). Cached per directory pair for the process."""
    key = (str(base_dir), str(adapter_dir))
    with _CACHE_LOCK:
        if key not in _CACHE:
            _CACHE[key] = _load(Path(base_dir), None if adapter_dir is None else Path(adapter_dir))
        return _CACHE[key]


def check_reader_files(base_dir: Path, adapter_dir: Path | None) -> None:
    """The base model's weights (their recorded hash) and the adapter are there: a one-line
    ReaderModelError naming the make target otherwise. Cheap once the weights are stamped."""
    check_model_dir(base_dir)
    if adapter_dir is not None and not (adapter_dir / "adapter_config.json").is_file():
        raise ReaderModelError(f"reader adapter not found at {adapter_dir}; run `make reader-model`")


class LazyReader:
    """The built-in reader, its files checked now and the model loaded on the first read
    (:func:`load_reader`, cached per process). The load is seconds of CPU and 0.6-1 GB of memory
    (docs/instruction_reader.md, session 20), and in ``rules_then_llm`` most instructions never
    reach the model: a node or a CLI that is only ever given texts the rules read pays nothing.
    ``cancel()`` during the load makes the read that waits for it stop before it starts."""

    def __init__(self, base_dir: str | Path = BASE_DIR, adapter_dir: str | Path | None = ADAPTER_DIR) -> None:
        self.base_dir, self.adapter_dir = Path(base_dir), None if adapter_dir is None else Path(adapter_dir)
        check_reader_files(self.base_dir, self.adapter_dir)  # a missing / corrupt model is said at start
        self._reader: ConstrainedReader | None = None
        self._cancelled = threading.Event()

    @property
    def loaded(self) -> bool:
        return self._reader is not None

    def __call__(self, text: str) -> str:
        self._cancelled.clear()
        if self._reader is None:
            self._reader = load_reader(self.base_dir, self.adapter_dir)
        if self._cancelled.is_set():
            raise ReaderCancelled("instruction read cancelled")
        return self._reader(text)

    def cancel(self) -> None:
        self._cancelled.set()
        if self._reader is not None:
            self._reader.cancel()


def _load(base_dir: Path, adapter_dir: Path | None) -> ConstrainedReader:
    check_reader_files(base_dir, adapter_dir)
    import torch  # noqa: PLC0415

    tok = load_tokenizer(base_dir)
    model = load_model(base_dir, dtype=torch.float32)
    if adapter_dir is not None:
        from peft import PeftModel  # noqa: PLC0415

        model = PeftModel.from_pretrained(model, str(adapter_dir)).merge_and_unload()
    model.eval()
    return ConstrainedReader(model, tok)


__all__ = ["ADAPTER_DIR", "ConstrainedReader", "LazyReader", "ReaderCancelled", "check_reader_files", "load_reader"]
