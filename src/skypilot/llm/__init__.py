"""Model I/O for Skypilot: one backend interface (:mod:`skypilot.llm.backend`), model loading
(:mod:`skypilot.llm.loading`), tokenizers, the answer formats (:mod:`skypilot.llm.prompts`,
:mod:`skypilot.llm.ego`), decoding and the map-constrained decoder, and the model backends:

* ``transformers``: a local model directory (:class:`skypilot.llm.hf_backend.TransformersBackend`);
* ``openai``: any OpenAI-compatible server (:class:`skypilot.llm.openai_backend.OpenAIBackend`).

This package imports no planner, trainer or instruction code (test/test_import_cycles.py): the
model-free ``proposer`` backend lives with the planners (:mod:`skypilot.planners.proposer`,
built by :func:`skypilot.planners.mcts.default_backend`), the instruction reader with the
instruction parser (:mod:`skypilot.instruction.llm_parser`).

Importing this package imports neither torch nor transformers nor httpx: a backend module is
imported when :func:`make_backend` builds one.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from skypilot.llm.backend import (
    CachedBackend,
    ChatMessage,
    Completion,
    GenerationParams,
    LLMBackend,
    LLMError,
    PlanningContext,
)

BACKENDS = ("transformers", "openai")


def make_backend(name: str, *, cache_dir: str | Path | None = None, **params: Any) -> LLMBackend:
    """A backend by name with its own parameters (``model_dir=`` for transformers;
    ``base_url=, model=, api_key_env=, timeout_s=, retries=, ...`` for openai), wrapped in an
    on-disk :class:`CachedBackend` when ``cache_dir`` is given. Unknown names and unknown
    parameters are an :class:`LLMError` that lists the known ones."""
    cls: type[LLMBackend]
    if name == "transformers":
        from skypilot.llm.hf_backend import TransformersBackend as cls
    elif name == "openai":
        from skypilot.llm.openai_backend import OpenAIBackend as cls
    else:
        raise LLMError(f"unknown LLM backend {name!r} (one of {', '.join(BACKENDS)})")
    try:
        backend = cls(**params)
    except TypeError as exc:  # a misspelt parameter: say which ones exist
        import inspect

        known = [p for p in inspect.signature(cls.__init__).parameters if p != "self"]
        raise LLMError(f"{name} backend: {exc}; parameters: {', '.join(known)}") from None
    return CachedBackend(backend, cache_dir) if cache_dir else backend


__all__ = ["BACKENDS", "CachedBackend", "ChatMessage", "Completion", "GenerationParams", "LLMBackend", "LLMError",
           "PlanningContext", "make_backend"]
