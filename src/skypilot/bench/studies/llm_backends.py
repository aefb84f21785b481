"""What one LLM call costs: prompt and answer tokens of the A1-A4 prompts (domain tokenizer and
Qwen's), and the latency of the tiny Qwen3 model through the transformers backend, directly and
over HTTP (openai backend -> loopback chat-completions server).

    skypilot bench llm-backends [--calls 10] [--sizes 10,20] [--out bench/results/llm_backends.json]

The tiny model is random: its latency is the code path's overhead, not Qwen3-4B's speed.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

OUT = "bench/results/llm_backends.json"  # default --out, from the repository root


def contexts(size: int, seed: int):
    from skypilot.coverage import CoverageState
    from skypilot.grid import GridMap
    from skypilot.instruction import instruction_set, parse_instruction
    from skypilot.llm.backend import Action, PlanningContext
    from skypilot.planners.grounded import GroundedPlanner

    rng = np.random.default_rng(seed)
    obstacles = rng.random((size, size)) < 0.15
    obstacles[0, 0] = False
    grid = GridMap(obstacles)
    cov = CoverageState.empty(grid)
    spec = parse_instruction(instruction_set(seed, 1, size, size)[0], size, size)
    plan = GroundedPlanner(allow_unreachable=True).plan(grid, cov, (0, 0)).cells
    out = {}
    for action in Action:
        ctx = PlanningContext(grid, cov, (0, 0), action, spec, plan=list(plan),
                              feedback=("path enters no-fly zone at (3, 4) (step 3)",), goal="pass quadrant I quickly")
        out[action.value] = ctx
    return out, plan


def run_cli(a: argparse.Namespace) -> int:
    """``skypilot bench llm-backends``: the prompt sizes and the call latencies, printed and written to ``--out``."""
    from skypilot.llm.backend import GenerationParams
    from skypilot.llm.hf_backend import TransformersBackend
    from skypilot.llm.loopback_server import LoopbackServer
    from skypilot.llm.openai_backend import OpenAIBackend
    from skypilot.llm.prompts import build_messages, encode_moves
    from skypilot.llm.tiny import build_tiny_model
    from skypilot.llm.tokenizer import build_domain_tokenizer, encode_chat, qwen_tokenizer

    toks = {"domain": build_domain_tokenizer(), "qwen": qwen_tokenizer()}
    result: dict = {**a.provenance, "prompts": {}, "latency": {}}
    for size in a.sizes:
        ctxs, plan = contexts(size, seed=1)
        answer = encode_moves((0, 0), plan)
        row = {"plan_moves": len(plan)}
        for tname, tok in toks.items():
            for act, ctx in ctxs.items():
                text = encode_chat(tok, [m.as_dict() for m in build_messages(ctx)], add_generation_prompt=True)
                row[f"{tname}_{act}_prompt_tokens"] = len(tok.encode(text, add_special_tokens=False))
            row[f"{tname}_answer_tokens"] = len(tok.encode(answer, add_special_tokens=False)) + 1  # + <|im_end|>
        result["prompts"][f"{size}x{size}"] = row

    with tempfile.TemporaryDirectory() as tmp:
        local = TransformersBackend(build_tiny_model(Path(tmp) / "tiny"))
        msgs = build_messages(contexts(10, 1)[0]["A1"])
        p = GenerationParams(max_new_tokens=64, temperature=1.0, top_p=1.0, top_k=0)

        def run(backend) -> dict:
            lat, ntok = [], []
            for s in range(a.calls):
                t0 = time.perf_counter()
                out = backend.chat(msgs, GenerationParams(p.max_new_tokens, p.temperature, p.top_p, p.top_k, seed=s))
                lat.append(time.perf_counter() - t0)
                ntok.append(out.completion_tokens)
            return {"calls": a.calls, "p50_s": statistics.median(lat), "mean_completion_tokens": statistics.mean(ntok),
                    "tokens_per_s": sum(ntok) / sum(lat), "prompt_tokens": out.prompt_tokens}

        import torch

        threads0 = torch.get_num_threads()
        run(local)  # warm-up
        # Intra-op threads: on a busy 2-core machine OpenMP's spinning threads fight the other
        # jobs and a 2-thread call of the tiny model can take 10-30x longer than a 1-thread call.
        for n in sorted({1, threads0}):
            torch.set_num_threads(n)
            result["latency"][f"transformers_direct_{n}_threads"] = run(local)
        torch.set_num_threads(1)
        with LoopbackServer(local, model="tiny") as srv:
            remote = OpenAIBackend(srv.base_url, model="tiny", api_key_env="")
            result["latency"]["openai_over_loopback_1_thread"] = run(remote)
            result["latency"]["openai_over_loopback_1_thread"]["server"] = srv.stats.as_dict()
    torch.set_num_threads(threads0)
    result["machine"] = {"torch_threads_default": threads0, "device": local.device, "dtype": str(local.dtype),
                         "note": "shared 2-core machine, other jobs running"}
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(result, indent=2))
    for k, row in result["prompts"].items():
        print(k, json.dumps(row))
    for k, row in result["latency"].items():
        print(k, json.dumps({kk: (round(v, 4) if isinstance(v, float) else v) for kk, v in row.items()}))
    return 0

