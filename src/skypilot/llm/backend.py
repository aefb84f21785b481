"""One interface for every language model Skypilot talks to.

Chat messages in; text, token counts and latency out; seeded. Implementations:

* ``transformers`` (:mod:`skypilot.llm.hf_backend`): a local model directory;
* ``openai`` (:mod:`skypilot.llm.openai_backend`): any OpenAI-compatible chat-completions server;
* ``proposer`` (:mod:`skypilot.planners.proposer`, with the planners): no model, programmatic
  operators over the planners, so stage 1 runs on a machine without one.

A request may carry a :class:`PlanningContext`: the structured task the messages describe (map,
coverage, start, spec, the current plan and feedback). Model backends ignore it (they read the
messages); the proposer needs it. Every backend can be wrapped in :class:`CachedBackend`, which
stores each answer on disk under a key of (backend, model, messages, parameters, seed).

A caller that must not wait past a moment, or must be able to walk away, passes a
:class:`CallBudget` (an absolute deadline and a cancel event) through :func:`chat_within`: a
backend that declares ``takes_budget = True`` (openai, the cache over it) enforces it in every
phase of the call; any other backend runs in a helper thread that the caller stops waiting for.
Either way the call ends by the deadline with :class:`LLMTimeout`, or soon after the event is
set with :class:`LLMCancelled` (docs/llm_backends.md, "Deadline and cancel").
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import threading
import time
from dataclasses import asdict, dataclass, field
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from skypilot.errors import UnavailableError

if TYPE_CHECKING:  # the core types only; nothing here imports torch
    from skypilot.coverage import CoverageState
    from skypilot.grid import Cell, GridMap
    from skypilot.mission import MissionSpec


class LLMError(UnavailableError):
    """A backend could not produce an answer (server down, junk reply, model missing). The
    message says which backend and why; callers turn it into a Q = 0 node or a fallback."""


class LLMTimeout(LLMError):
    """The call's deadline passed before a complete answer arrived (retries included)."""


class LLMCancelled(LLMError):
    """The caller set the call's cancel event; the answer, if one comes later, is dropped."""


POLL_S = 0.05  # how often a waiting caller looks at its cancel event


@dataclass(frozen=True)
class CallBudget:
    """What one call may spend: ``deadline``, a ``time.monotonic()`` instant by which the call
    ends whatever the server does (None: the backend's own timeout only), and ``cancel``, an
    event another thread sets to abandon the call (None: not cancellable)."""

    deadline: float | None = None
    cancel: threading.Event | None = None

    @classmethod
    def within(cls, seconds: float | None, cancel: threading.Event | None = None) -> CallBudget:
        """A budget ending ``seconds`` from now (None: no deadline)."""
        return cls(None if seconds is None else time.monotonic() + float(seconds), cancel)

    def remaining(self) -> float:
        """Seconds left (``inf`` without a deadline, <= 0 once it passed)."""
        return float("inf") if self.deadline is None else self.deadline - time.monotonic()

    @property
    def cancelled(self) -> bool:
        return self.cancel is not None and self.cancel.is_set()

    def tightened(self, seconds: float | None) -> CallBudget:
        """The same budget, ending no later than ``seconds`` from now."""
        if seconds is None:
            return self
        end = time.monotonic() + float(seconds)
        return CallBudget(end if self.deadline is None else min(end, self.deadline), self.cancel)

    def wait(self, seconds: float) -> bool:
        """Sleep ``seconds`` (cut at the deadline); True when cancelled meanwhile."""
        t = max(0.0, min(seconds, self.remaining()))
        if self.cancel is None:
            time.sleep(t)
            return False
        return self.cancel.wait(t)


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


def chat_within(backend: LLMBackend, messages: list[ChatMessage], params: GenerationParams = GenerationParams(),
                context: PlanningContext | None = None, budget: CallBudget | None = None) -> Completion:
    """``backend.chat`` that ends by ``budget.deadline`` (:class:`LLMTimeout`) or within
    :data:`POLL_S` of ``budget.cancel`` being set (:class:`LLMCancelled`). A backend with
    ``takes_budget = True`` gets the budget and enforces it itself; another one runs in a daemon
    thread whose late answer is dropped (an in-process model keeps computing until it ends)."""
    if budget is None or (budget.deadline is None and budget.cancel is None):
        return backend.chat(messages, params, context)
    if getattr(backend, "takes_budget", False):
        return backend.chat(messages, params, context, budget=budget)  # type: ignore[call-arg]  # declared by takes_budget
    done = threading.Event()
    box: dict[str, Any] = {}

    def run() -> None:
        try:
            box["out"] = backend.chat(messages, params, context)
        except BaseException as exc:  # handed to the caller's thread
            box["error"] = exc
        finally:
            done.set()

    threading.Thread(target=run, name=f"llm-{backend.name}", daemon=True).start()
    while not done.wait(max(0.0, min(POLL_S, budget.remaining()))):
        if budget.cancelled:
            raise LLMCancelled(f"{backend.name}: call cancelled")
        if budget.remaining() <= 0:
            raise LLMTimeout(f"{backend.name}: no answer by the call's deadline")
    if "error" in box:
        raise box["error"]
    return box["out"]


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
    completion with ``cached=True``. Errors are not cached. A budget passed to ``chat`` reaches
    the inner backend through :func:`chat_within`."""

    takes_budget = True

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
        budget: CallBudget | None = None,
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
        out = chat_within(self.inner, messages, params, context, budget)
        if not out.latency_s:
            out.latency_s = time.perf_counter() - t0
        self.misses += 1
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(out.as_dict(), f, ensure_ascii=False)
        os.replace(tmp, path)
        return out
