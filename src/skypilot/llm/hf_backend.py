"""The ``transformers`` backend: a local model directory (Qwen3-4B, the tiny model built here,
or any causal LM with a chat template), loaded once, never downloaded.

Device and dtype come from the machine unless given: CUDA in bf16 where the GPU has it (fp16
on older GPUs), else CPU in fp32. The chat template is applied with ``enable_thinking=False``
(Qwen3's generation prompt then ends ``<|im_start|>assistant\\n<think>\\n\\n</think>\\n\\n``);
templates that know no such switch ignore it. Greedy at temperature 0, else sampled under the
request's seed in a forked RNG (the caller's global torch RNG does not move). A thinking block
in the answer is stripped (kept in ``extras["thinking"]``).
"""

from __future__ import annotations

import copy
import threading
import time
from pathlib import Path
from typing import Any

from skypilot.llm.backend import ChatMessage, Completion, GenerationParams, LLMError, PlanningContext
from skypilot.llm.loading import ModelLoadError, load_model, load_tokenizer, pick_device_dtype
from skypilot.llm.prompts import strip_thinking

WEIGHT_FILES = ("model.safetensors", "model.safetensors.index.json", "pytorch_model.bin",
                "pytorch_model.bin.index.json")


def check_model_dir(model_dir: str | Path) -> Path:
    """The directory, or an LLMError that says what is missing (nothing is downloaded)."""
    d = Path(model_dir).expanduser()
    if not d.is_dir():
        raise LLMError(f"transformers: model directory {d} does not exist (models are never downloaded: "
                       "put the weights there, e.g. `huggingface-cli download Qwen/Qwen3-4B --local-dir DIR`)")
    if not (d / "config.json").is_file():
        raise LLMError(f"transformers: {d} has no config.json: not a model directory")
    if not any((d / f).is_file() for f in WEIGHT_FILES) and not any(d.glob("*.safetensors")):
        raise LLMError(f"transformers: {d} has no weights ({' / '.join(WEIGHT_FILES)})")
    if not any((d / f).is_file() for f in ("tokenizer.json", "tokenizer_config.json", "tokenizer.model")):
        raise LLMError(f"transformers: {d} has no tokenizer (tokenizer.json / tokenizer_config.json)")
    return d


class TransformersBackend:
    """One local causal LM behind the :class:`~skypilot.llm.backend.LLMBackend` interface."""

    name = "transformers"

    def __init__(self, model_dir: str | Path, device: str | None = None, dtype: str | None = None, *,
                 enable_thinking: bool = False, threads: int | None = None):
        d = check_model_dir(model_dir)
        import torch

        if threads:
            torch.set_num_threads(int(threads))
        self.model = str(d)
        self.device, self.dtype = pick_device_dtype(device, dtype)
        self.enable_thinking = enable_thinking
        try:
            self.tokenizer = load_tokenizer(d)
        except ModelLoadError as exc:
            raise LLMError(f"transformers: {exc}") from None
        if not getattr(self.tokenizer, "chat_template", None):
            raise LLMError(f"transformers: the tokenizer of {d} has no chat template (chat_template in "
                           "tokenizer_config.json or chat_template.jinja)")
        try:
            self.hf_model = load_model(d, dtype=self.dtype, device=self.device).eval()
        except ModelLoadError as exc:
            raise LLMError(f"transformers: {exc}") from None
        self.context_length = int(getattr(self.hf_model.config, "max_position_embeddings", 0) or 0)
        # Stop on <|im_end|> (end of turn) and <|endoftext|> (end of document), whatever the
        # generation config of the checkpoint says.
        stops = {self.tokenizer.eos_token_id}
        gen_eos = self.hf_model.generation_config.eos_token_id
        stops |= set(gen_eos if isinstance(gen_eos, list) else [gen_eos])
        for t in ("<|im_end|>", "<|endoftext|>"):
            i = self.tokenizer.convert_tokens_to_ids(t)
            if isinstance(i, int) and i != self.tokenizer.unk_token_id:
                stops.add(i)
        self.stop_ids = sorted(i for i in stops if i is not None)
        end_think = self.tokenizer.convert_tokens_to_ids("</think>")
        self.end_think_id = end_think if isinstance(end_think, int) and end_think != self.tokenizer.unk_token_id else None
        self.pad_id = self.tokenizer.pad_token_id if self.tokenizer.pad_token_id is not None else self.stop_ids[0]
        # One generation at a time: seeding is process-global in torch, so two threads sampling
        # at once (the loopback server's handlers) would draw from each other's streams.
        self._lock = threading.Lock()

    # -- prompt ------------------------------------------------------------------------------
    def render(self, messages: list[ChatMessage]) -> str:
        """The prompt text the model reads: the chat template with the generation prompt."""
        msgs = [m.as_dict() if isinstance(m, ChatMessage) else dict(m) for m in messages]
        try:
            return self.tokenizer.apply_chat_template(msgs, tokenize=False, add_generation_prompt=True,
                                                      enable_thinking=self.enable_thinking)
        except TypeError:  # a tokenizer class whose apply_chat_template takes no extra kwargs
            return self.tokenizer.apply_chat_template(msgs, tokenize=False, add_generation_prompt=True)
        except Exception as exc:  # jinja2 errors: the template rejects these messages
            raise LLMError(f"transformers: chat template failed: {type(exc).__name__}: {exc}") from None

    def encode(self, messages: list[ChatMessage]) -> Any:
        """Prompt token ids, shape (1, n), on the model's device."""
        ids = self.tokenizer(self.render(messages), return_tensors="pt", add_special_tokens=False)["input_ids"]
        return ids.to(self.device)

    # -- generation --------------------------------------------------------------------------
    def generation_config(self, params: GenerationParams) -> Any:
        cfg = copy.deepcopy(self.hf_model.generation_config)
        greedy = params.temperature <= 0
        cfg.update(max_new_tokens=int(params.max_new_tokens), do_sample=not greedy,
                   eos_token_id=self.stop_ids, pad_token_id=self.pad_id, num_beams=1)
        if greedy:  # the checkpoint's sampling defaults would only draw warnings
            cfg.update(temperature=None, top_p=None, top_k=None, min_p=None)
        else:
            cfg.update(temperature=float(params.temperature), top_p=float(params.top_p), top_k=int(params.top_k))
        return cfg

    def generate_ids(self, prompt_ids: Any, params: GenerationParams, logits_processor: Any = None) -> Any:
        """New token ids (1-D tensor) for ``prompt_ids``; ``logits_processor`` (a transformers
        ``LogitsProcessorList`` or list) is how a constrained decoder plugs in."""
        import torch
        from transformers import LogitsProcessorList

        n = int(prompt_ids.shape[-1])
        if self.context_length and n + params.max_new_tokens > self.context_length:
            raise LLMError(f"transformers: prompt of {n} tokens + {params.max_new_tokens} new ones exceeds the "
                           f"model's context of {self.context_length}")
        procs = LogitsProcessorList(list(logits_processor or []))
        devices = [torch.device(self.device)] if str(self.device).startswith("cuda") else []
        with self._lock, torch.random.fork_rng(devices=devices), torch.inference_mode():
            torch.manual_seed(int(params.seed))
            out = self.hf_model.generate(input_ids=prompt_ids, attention_mask=torch.ones_like(prompt_ids),
                                         generation_config=self.generation_config(params),
                                         logits_processor=procs)
        return out[0, n:]

    def chat(self, messages: list[ChatMessage], params: GenerationParams = GenerationParams(),
             context: PlanningContext | None = None, logits_processor: Any = None) -> Completion:
        t0 = time.perf_counter()
        prompt_ids = self.encode(messages)
        new = self.generate_ids(prompt_ids, params, logits_processor).tolist()
        latency = time.perf_counter() - t0
        finish = "length"
        if new and new[-1] in self.stop_ids:
            finish = "stop"
            new = new[:-1]
        while new and new[-1] == self.pad_id:  # never after a stop with batch 1, but cheap to be sure
            new = new[:-1]
        completion_tokens = len(new) + (finish == "stop")
        thinking = ""
        if self.end_think_id is not None and self.end_think_id in new:
            cut = len(new) - 1 - new[::-1].index(self.end_think_id)
            thinking = self.tokenizer.decode(new[:cut], skip_special_tokens=True).strip()
            new = new[cut + 1:]
        text = strip_thinking(self.tokenizer.decode(new, skip_special_tokens=True)).strip()
        extras: dict[str, Any] = {"device": str(self.device), "dtype": str(self.dtype).replace("torch.", "")}
        if thinking:
            extras["thinking"] = thinking
        return Completion(text=text, prompt_tokens=int(prompt_ids.shape[-1]), completion_tokens=completion_tokens,
                          latency_s=latency, backend=self.name, model=self.model, finish_reason=finish,
                          extras=extras)


__all__ = ["TransformersBackend", "check_model_dir"]
