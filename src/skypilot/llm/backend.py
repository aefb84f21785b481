"""One interface for every language model Skypilot talks to.

Chat messages in; text, token counts and latency out; seeded. Implementations:

* ``transformers`` (:mod:`skypilot.llm.hf_backend`): a local model directory;
* ``openai`` (:mod:`skypilot.llm.openai_backend`): any OpenAI-compatible chat-completions server;
* ``proposer`` (:mod:`skypilot.llm.proposer`): no model, programmatic operators over the planners,
  so stage 1 runs on a machine without one.

A request may carry a :class:`PlanningContext`: the structured task the messages describe (map,
coverage, start, spec, the current plan and feedback). Model backends ignore it (they read the
messages); the proposer needs it. Every backend can be wrapped in :class:`CachedBackend`, which
stores each answer on disk under a key of (backend, model, messages, parameters, seed).
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
from dataclasses import asdict, dataclass, field
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

if TYPE_CHECKING:  # the core types only; nothing here imports torch
    from skypilot.coverage import CoverageState
    from skypilot.grid import Cell, GridMap
    from skypilot.mission import MissionSpec


class LLMError(RuntimeError):
    """A backend could not produce an answer (server down, junk reply, model missing). The
    message says which backend and why; callers turn it into a Q = 0 node or a fallback."""


class Action(str, Enum):
    """The paper's four MCTS actions (Sec. III-B)."""

    GENERATE = "A1"  # generate a path from x = (M_t, I_t, p_t)
    REGENERATE = "A2"  # regenerate the whole path with the validator's feedback f
    FINETUNE = "A3"  # local edits toward a qualitative goal of the instruction
    EVALUATE = "A4"  # judge compliance and whether to keep exploring


Role = str  # "system" | "user" | "assistant"


@dataclass(frozen=True)
class ChatMessage:
    role: Role
    content: str

    def as_dict(self) -> dict[str, str]:
        return {"role": self.role, "content": self.content}


@dataclass(frozen=True)
class GenerationParams:
    """Decoding settings. ``temperature == 0`` means greedy. Defaults are Qwen3's non-thinking
    recommendation (T 0.7, top-p 0.8, top-k 20) with a budget that fits a 10 x 10 plan."""

    max_new_tokens: int = 512
    temperature: float = 0.7
    top_p: float = 0.8
    top_k: int = 20
    seed: int = 0

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class PlanningContext:
    """The structured task behind a prompt (what the messages say, as objects)."""

    grid: GridMap
    coverage: CoverageState
    start: Cell
    action: Action = Action.GENERATE
    spec: MissionSpec | None = None
    no_fly: frozenset[Cell] = frozenset()
    plan: list[Cell] | None = None  # the current node's path (start excluded), for A2-A4
    feedback: tuple[str, ...] = ()  # the validator's messages for A2
    goal: str = ""  # A3's qualitative goal, in words
    horizon: int | None = None


@dataclass
class Completion:
    text: str
    prompt_tokens: int
    completion_tokens: int
    latency_s: float
    backend: str
    model: str
    cached: bool = False
    finish_reason: str = "stop"  # "stop" | "length" | "error"
    extras: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Completion:
        return cls(**{k: d[k] for k in cls.__dataclass_fields__ if k in d})


@runtime_checkable
class LLMBackend(Protocol):
    name: str  # "transformers" | "openai" | "proposer" | ...
    model: str  # a model directory, a served model name, or the proposer's version

    def chat(
        self,
        messages: list[ChatMessage],
        params: GenerationParams = GenerationParams(),
        context: PlanningContext | None = None,
    ) -> Completion: ...


def cache_key(backend: str, model: str, messages: list[ChatMessage], params: GenerationParams) -> str:
    """Stable key of one call: the same backend, model, messages, parameters and seed give the
    same answer (greedy or seeded sampling), so a rerun may reuse it."""
    blob = json.dumps(
        {"backend": backend, "model": model, "messages": [m.as_dict() for m in messages], "params": params.as_dict()},
        sort_keys=True,
        ensure_ascii=False,
    )
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()


class CachedBackend:
    """Wraps a backend with an on-disk answer cache (one JSON file per call, written atomically,
    sharded by the key's first two hex digits). A hit makes no model call and returns the stored
    completion with ``cached=True``. Errors are not cached."""

    def __init__(self, inner: LLMBackend, cache_dir: str | Path):
        self.inner = inner
        self.name = inner.name
        self.model = inner.model
        self.dir = Path(cache_dir)
        self.hits = 0
        self.misses = 0

    def _path(self, key: str) -> Path:
        return self.dir / key[:2] / f"{key}.json"

    def chat(
        self,
        messages: list[ChatMessage],
        params: GenerationParams = GenerationParams(),
        context: PlanningContext | None = None,
    ) -> Completion:
        key = cache_key(self.name, self.model, messages, params)
        path = self._path(key)
        if path.is_file():
            try:
                data = json.loads(path.read_text(encoding="utf-8"))
                out = Completion.from_dict(data)
                out.cached = True
                self.hits += 1
                return out
            except (OSError, ValueError, TypeError):
                pass  # a torn or foreign file: recompute and overwrite it
        t0 = time.perf_counter()
        out = self.inner.chat(messages, params, context)
        if not out.latency_s:
            out.latency_s = time.perf_counter() - t0
        self.misses += 1
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(out.as_dict(), f, ensure_ascii=False)
        os.replace(tmp, path)
        return out
