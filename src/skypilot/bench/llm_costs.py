"""What map-aware decoding costs per token (``skypilot bench llm --costs-only``): the model's
forward, the constraint's share in the lean loop and inside ``model.generate``, and the
processor on a Qwen-sized score vector. Part of ``skypilot bench llm``."""

from __future__ import annotations

import json
import statistics
import time
from typing import Any

from skypilot.bench.config import LLMBenchConfig
from skypilot.coverage import CoverageState
from skypilot.llm.backend import PlanningContext


def decode_costs(cfg: LLMBenchConfig, model_dir: str | None = None, log: Any = print) -> dict[str, Any]:
    """Per-token model and constraint time on a fresh model of ``costs.shape`` (and on
    ``model_dir`` when given) for ``costs.maps`` whole 10 x 10 plans of ``costs.moves`` moves."""
    from skypilot.llm.decode import torch_threads

    c = {"maps": 20, "moves": 90, "shape": {}, **(cfg.costs or {})}
    out: dict[str, Any] = {"threads": cfg.threads, "moves": c["moves"], "maps": c["maps"]}
    with torch_threads(cfg.threads):
        for label, model, tk in _cost_models(c["shape"], model_dir):
            row = _model_costs(label, model, tk, int(c["maps"]), int(c["moves"]))
            out[label] = row
            log(f"costs {label}: {json.dumps({k: round(v, 4) if isinstance(v, float) else v for k, v in row.items()})}")
        out.update(_qwen_processor_cost(int(c["moves"])))
    return out


def _cost_models(shape: dict[str, Any], model_dir: str | None) -> list[tuple[str, Any, Any]]:
    """(label, model, tokenizer): a fresh model of ``shape`` (seed 0), and the trained one at ``model_dir``."""
    import torch
    from transformers import Qwen3ForCausalLM

    from skypilot.llm.tiny import TinyModelConfig, qwen3_config
    from skypilot.llm.tokenizer import build_domain_tokenizer

    tok = build_domain_tokenizer()
    tiny = TinyModelConfig(**{**TinyModelConfig().__dict__, **shape})
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(0)
        fresh = Qwen3ForCausalLM(qwen3_config(tok, tiny)).eval()
    models: list[tuple[str, Any, Any]] = [("fresh", fresh, tok)]
    if model_dir:
        from skypilot.planners.llm import load_planner_model

        lm = load_planner_model(model_dir)
        models.append(("trained", lm.model, lm.tokenizer))
    return models


def _model_costs(label: str, model: Any, tk: Any, maps: int, moves: int) -> dict[str, Any]:
    """One model's row: lean-loop plans on ``maps`` maps, and (fresh model only) ``model.generate``
    with and without the processor on the first quarter of them (at least 3)."""
    from skypilot.bench.episode import episode_map as emap
    from skypilot.llm.constrained import MapConstraint, MoveTokens, WalkTracker
    from skypilot.llm.decode import decode, prompt_ids
    from skypilot.llm.prompts import build_messages

    mt = MoveTokens.from_tokenizer(tk)
    lean: list[Any] = []
    hf: list[tuple[float, int, float]] = []
    hf_free: list[tuple[float, int]] = []
    for e in range(maps):
        grid, start = emap("blocks", "medium", e, 7, (10, 10))
        ids = prompt_ids(tk, build_messages(PlanningContext(grid, CoverageState.empty(grid), start)))
        con = MapConstraint.build(grid, None, start, max_moves=moves)
        lean.append(decode(model, ids, mt, WalkTracker(con, mt)))
        if label == "fresh" and e < max(3, maps // 4):
            with_proc, without = _generate_timings(model, tk, ids, con, mt, moves)
            hf.append(with_proc)
            hf_free.append(without)
    return _cost_row(model, lean, hf, hf_free)


def _generate_timings(model: Any, tok: Any, ids: list[int], con: Any, mt: Any, moves: int) -> tuple[tuple[float, int, float], tuple[float, int]]:
    """``model.generate`` with the map processor ((seconds, new tokens, seconds inside the
    processor), timing its calls from inside), then as many tokens without it ((seconds, new tokens))."""
    import torch

    from skypilot.llm.constrained import logits_processor_list

    procs = logits_processor_list(con, mt)
    inner = procs[0]
    spent = [0.0]

    def timed(i: Any, s: Any, _p: Any = inner, _t: list[float] = spent) -> Any:
        t0 = time.perf_counter()
        o = _p.__class__.__call__(_p, i, s)
        _t[0] += time.perf_counter() - t0
        return o

    procs[0] = timed
    pid = torch.as_tensor([ids])
    t0 = time.perf_counter()
    with torch.inference_mode():
        seq = model.generate(pid, attention_mask=torch.ones_like(pid), logits_processor=procs,
                             do_sample=False, max_new_tokens=moves + 1,
                             eos_token_id=list(mt.end), pad_token_id=tok.pad_token_id)
    n = seq.shape[1] - len(ids)
    with_proc = ((time.perf_counter() - t0), n, spent[0])
    t0 = time.perf_counter()
    with torch.inference_mode():
        seq = model.generate(pid, attention_mask=torch.ones_like(pid), do_sample=False,
                             min_new_tokens=n, max_new_tokens=n, pad_token_id=tok.pad_token_id)
    return with_proc, (time.perf_counter() - t0, seq.shape[1] - len(ids))


def _cost_row(model: Any, lean: list[Any], hf: list[tuple[float, int, float]], hf_free: list[tuple[float, int]]) -> dict[str, Any]:
    """Medians of the lean-loop decodes and (when timed) of the ``model.generate`` runs."""
    per_tok = [(r.decode_s - r.constraint_s) / r.new_tokens for r in lean]
    cons = [r.constraint_s / r.new_tokens for r in lean]
    tot = sorted(r.total_s for r in lean)
    row = {
        "parameters": sum(p.numel() for p in model.parameters()),
        "prompt_tokens_mean": statistics.fmean(r.prompt_tokens for r in lean),
        "new_tokens_mean": statistics.fmean(r.new_tokens for r in lean),
        "prefill_ms_p50": 1e3 * statistics.median(r.prefill_s for r in lean),
        "model_ms_per_token_p50": 1e3 * statistics.median(per_tok),
        "constraint_us_per_token_p50": 1e6 * statistics.median(cons),
        "constraint_share_of_token": statistics.median(cons) / statistics.median(per_tok),
        "plan_s_p50": tot[len(tot) // 2],
        "plan_s_p95": tot[min(len(tot) - 1, int(0.95 * len(tot)))],
        "tokens_per_s_p50": statistics.median(r.tokens_per_s for r in lean),
    }
    if hf:
        row["generate_ms_per_token_p50"] = 1e3 * statistics.median(t / n for t, n, _ in hf)
        row["generate_processor_us_per_token_p50"] = 1e6 * statistics.median(s / n for _, n, s in hf)
        row["generate_plan_s_p50"] = statistics.median(t for t, _, _ in hf)
        row["generate_no_processor_ms_per_token_p50"] = 1e3 * statistics.median(t / n for t, n in hf_free)
    return row


def _qwen_processor_cost(moves: int) -> dict[str, Any]:
    """The processor on Qwen's vocabulary: the same masks over a 151,936-entry score vector
    (None and the reason where Qwen's tokenizer is not available)."""
    import torch

    from skypilot.bench.episode import episode_map as emap
    from skypilot.llm.constrained import MapConstraint, MapLogitsProcessor, MoveTokens
    from skypilot.llm.tokenizer import TokenizerError

    try:
        from skypilot.llm.tokenizer import qwen_tokenizer

        qmt = MoveTokens.from_tokenizer(qwen_tokenizer())
        grid, start = emap("blocks", "medium", 0, 7, (10, 10))
        proc = MapLogitsProcessor(MapConstraint.build(grid, None, start, max_moves=moves), qmt)
        seq = torch.zeros(1, 300, dtype=torch.long)
        scores = torch.randn(1, 151_936)
        proc(seq, scores)
        t0 = time.perf_counter()
        n = 0
        for _ in range(moves):
            s = proc(seq, scores)
            nxt = s.argmax(-1, keepdim=True)
            if int(nxt) in qmt.end:
                break
            seq = torch.cat([seq, nxt], dim=1)
            n += 1
        return {"qwen_processor_us_per_token": 1e6 * (time.perf_counter() - t0) / max(n, 1)}
    except (ImportError, TokenizerError) as exc:
        return {"qwen_processor_us_per_token": None, "qwen_note": str(exc)}


# --- outputs ---------------------------------------------------------------------------------
