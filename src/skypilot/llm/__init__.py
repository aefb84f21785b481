"""Language models for Skypilot: one backend interface (:mod:`skypilot.llm.backend`), the
prompts of the paper's four MCTS actions (:mod:`skypilot.llm.prompts`), instruction parsing
under a schema (:mod:`skypilot.llm.instruction_parser`) and the backends:

* ``transformers``: a local model directory (:class:`skypilot.llm.hf_backend.TransformersBackend`);
* ``openai``: any OpenAI-compatible server (:class:`skypilot.llm.openai_backend.OpenAIBackend`);
* ``proposer``: no model, operators over the planners (:class:`skypilot.llm.proposer.ProposerBackend`).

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

BACKENDS = ("transformers", "openai", "proposer")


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
    elif name == "proposer":
        try:
            from skypilot.llm.proposer import ProposerBackend as cls
        except ImportError as exc:
            raise LLMError(f"proposer backend unavailable: {exc}") from None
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
