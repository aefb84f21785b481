"""Instruction readers by name: the planner node's flat parameters (:data:`READER_PARAMETERS`)
or a mode and a backend become an :class:`~skypilot.instruction.llm_parser.InstructionReader`.

``rules`` builds no model; ``local`` loads the built-in reader (:mod:`skypilot.instruction.reader`,
torch imported only then); any other backend comes from :func:`skypilot.llm.make_backend`.
"""

from __future__ import annotations

import json
from dataclasses import replace
from typing import Any

from skypilot.instruction import InstructionError
from skypilot.instruction.llm_parser import (
    DEFAULT_READER,
    MODEL_REFUSALS,
    PARSER_MODES,
    READ_PARAMS,
    InstructionReader,
    complete_from_backend,
)
from skypilot.llm import make_backend
from skypilot.llm.reader_model import BASE_DIR


def make_instruction_reader(mode: str = DEFAULT_READER, backend: str = "local", *, cache_dir: str | None = None,
                            max_tokens: int = 512, **backend_params: Any) -> InstructionReader:
    """An :class:`InstructionReader` from flat parameters (the planner node's): ``mode``, the
    backend's name and its parameters (``make_backend``'s). ``rules`` builds no backend."""
    if mode not in PARSER_MODES:
        raise InstructionError(f"instruction_parser must be one of {', '.join(PARSER_MODES)}, got {mode!r}")
    if mode == "rules":
        return InstructionReader("rules")
    if backend == "local":
        from skypilot.instruction.reader import ADAPTER_DIR, LazyReader  # noqa: PLC0415

        base = backend_params.get("model_dir") or BASE_DIR
        adapter = backend_params.get("adapter_dir", ADAPTER_DIR)
        # the files are checked now (a missing model: ReaderModelError naming `make reader-base`), the
        # model loaded at its first read (torch then); it reads only the rules' "which row?" refusals
        # (model_on_unread, model_refusals: measured, docs/instruction_reader.md)
        return InstructionReader(mode, local=LazyReader(base, adapter), model_on_unread=False,
                                 model_refusals=MODEL_REFUSALS)
    llm = make_backend(backend, cache_dir=cache_dir or None, **backend_params)
    return InstructionReader(mode, complete_from_backend(llm, replace(READ_PARAMS, max_new_tokens=int(max_tokens))))


# The planner node's parameters for the reader, with their defaults (planner.yaml documents them).
READER_PARAMETERS: dict[str, Any] = {
    # rules_then_llm with the built-in model: the best measured (llm_parser.DEFAULT_READER)
    "instruction_parser": "rules_then_llm",  # rules | llm | rules_then_llm
    "llm_backend": "local",  # local (the built-in SmolLM2 reader) | openai (GPT-4o, vLLM, llama-server, Ollama) | transformers
    "llm_model": "",  # served model name (openai) or model directory (transformers)
    "llm_base_url": "http://127.0.0.1:8000/v1",
    "llm_api_key_env": "OPENAI_API_KEY",  # the variable holding the key; local servers need none
    "llm_timeout_s": 20.0,
    "llm_retries": 1,
    "llm_max_tokens": 512,
    "llm_extra_body": "",  # JSON object merged into each request, e.g. vLLM's chat_template_kwargs
    "llm_device": "",  # transformers: "" = from the machine (cuda if present), else cpu / cuda:0
    "llm_cache_dir": "",  # "" = no answer cache
}


def reader_from_parameters(values: dict[str, Any]) -> InstructionReader:
    """An :class:`InstructionReader` from :data:`READER_PARAMETERS`-named values. Bad values are
    an InstructionError (ValueError) naming the parameter; a backend that cannot be built (a
    missing model directory) is an LLMError."""
    v = {**READER_PARAMETERS, **values}
    unknown = set(values) - set(READER_PARAMETERS)
    if unknown:
        raise InstructionError(f"unknown instruction reader parameters {sorted(unknown)}")
    mode, backend = str(v["instruction_parser"]), str(v["llm_backend"])
    if mode == "rules":
        return make_instruction_reader("rules")
    extra: dict[str, Any] = {}
    if v["llm_extra_body"]:
        try:
            extra = json.loads(v["llm_extra_body"])
        except ValueError as exc:
            raise InstructionError(f"llm_extra_body is not JSON: {exc}") from None
        if not isinstance(extra, dict):
            raise InstructionError("llm_extra_body must be a JSON object")
    if backend == "openai":
        params: dict[str, Any] = {
            "base_url": str(v["llm_base_url"]), "model": str(v["llm_model"] or "default"),
            "api_key_env": str(v["llm_api_key_env"]), "timeout_s": float(v["llm_timeout_s"]),
            "retries": int(v["llm_retries"]), "extra_body": extra}
    elif backend == "local":
        params = {"model_dir": str(v["llm_model"]) or None}
    elif backend == "transformers":
        if not v["llm_model"]:
            raise InstructionError("llm_model must name the model directory for llm_backend transformers")
        params = {"model_dir": str(v["llm_model"]), "device": str(v["llm_device"]) or None}
    else:
        raise InstructionError(f"llm_backend for reading instructions must be openai or transformers (or local: the built-in reader), got {backend!r}")
    if not 16 <= int(v["llm_max_tokens"]) <= 8192:
        raise InstructionError(f"llm_max_tokens must be 16..8192, got {v['llm_max_tokens']}")
    return make_instruction_reader(mode, backend, cache_dir=str(v["llm_cache_dir"]) or None,
                                   max_tokens=int(v["llm_max_tokens"]), **params)


__all__ = ["READER_PARAMETERS", "make_instruction_reader", "reader_from_parameters"]
