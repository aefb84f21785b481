"""What stage 1 costs in model calls and tokens per episode, measured at a chat-completions server.

The collector's MCTS talks to the loopback server (:mod:`skypilot.llm.loopback_server`) through
the real ``openai`` backend over HTTP, exactly as it would talk to GPT-4o or vLLM; the server
counts requests and tokens (Qwen3's tokenizer, built offline, or the tokenizer-free estimate;
GPT-4o's o200k vocabulary is not available offline, its counts on this text are of the same
order). The answers come from the proposer: it reads the planning context, not the words, so a
relay hands the server the context (and seed) of the call in flight; every answer is what the
proposer backend gives in-process. Prices per million tokens are parameters (GPT-4o list price
at the time of writing: 2.50 USD in, 10.00 USD out).

    python -m skypilot.data.cost --episodes 20 [--rollouts 8] [--tokenizer qwen|estimate]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from typing import Any

from skypilot.errors import RefusedInputError
from skypilot.llm.backend import ChatMessage, GenerationParams, PlanningContext


class _Relay:
    """Wraps the HTTP backend; remembers the context and parameters of the call in flight."""

    def __init__(self, inner: Any):
        self.inner = inner
        self.name, self.model = inner.name, inner.model
        self.context: PlanningContext | None = None
        self.params = GenerationParams()

    def chat(self, messages: list[ChatMessage], params: GenerationParams = GenerationParams(), context: PlanningContext | None = None):
        self.context, self.params = context, params
        return self.inner.chat(messages, params, context)


def measure(episodes: int = 20, seed: int = 0, rollouts: int | None = None, tokenizer: str = "qwen",
            price_in: float = 2.5, price_out: float = 10.0) -> dict[str, Any]:
    from skypilot.data.collect import CollectConfig
    from skypilot.data.episodes import make_episode
    from skypilot.llm.loopback_server import LoopbackServer
    from skypilot.llm.openai_backend import OpenAIBackend
    from skypilot.planners.mcts import MCTS, MCTSConfig, default_backend

    cfg = CollectConfig.load(None, seed=seed)
    mcfg = MCTSConfig.load(cfg.mcts_config, **{**cfg.mcts, **({"rollouts": rollouts} if rollouts else {})})
    proposer = default_backend("proposer", mcfg)
    counter = None
    if tokenizer == "qwen":
        from skypilot.llm.tokenizer import qwen_tokenizer

        tok = qwen_tokenizer()

        def counter(text: str) -> int:
            return len(tok.encode(text, add_special_tokens=False))
    elif tokenizer != "estimate":
        raise RefusedInputError(f"--tokenizer must be qwen or estimate, got {tokenizer!r}")
    relay: _Relay | None = None

    def answer(messages: list[dict[str, str]]) -> str:
        assert relay is not None
        msgs = [ChatMessage(m["role"], m["content"]) for m in messages]
        return proposer.chat(msgs, relay.params, relay.context).text

    per_episode: list[dict[str, int]] = []
    with LoopbackServer(answer, token_counter=counter) as srv:
        relay = _Relay(OpenAIBackend(srv.base_url, model="loopback", api_key_env="", retries=0, timeout_s=30.0))
        eng = MCTS(mcfg, relay)
        for i in range(episodes):
            before = srv.stats.as_dict()
            ep = make_episode(cfg.episodes, i)
            eng.search(ep.grid, ep.coverage, ep.start, ep.spec, frozenset(), seed=ep.seed)
            after = srv.stats.as_dict()
            per_episode.append({k: after[k] - before[k] for k in ("requests", "prompt_tokens", "completion_tokens")})
    calls = [e["requests"] for e in per_episode]
    pt = [e["prompt_tokens"] for e in per_episode]
    ct = [e["completion_tokens"] for e in per_episode]
    usd = [(p * price_in + c * price_out) / 1e6 for p, c in zip(pt, ct)]
    return {
        "episodes": episodes, "rollouts": mcfg.rollouts, "tokenizer": tokenizer,
        "calls_per_episode": statistics.fmean(calls), "calls_max": max(calls),
        "prompt_tokens_per_episode": statistics.fmean(pt), "completion_tokens_per_episode": statistics.fmean(ct),
        "prompt_tokens_per_call": sum(pt) / max(sum(calls), 1), "completion_tokens_per_call": sum(ct) / max(sum(calls), 1),
        "usd_per_episode": statistics.fmean(usd), "usd_for_23000": 23000 * statistics.fmean(usd),
        "price_per_million": {"in": price_in, "out": price_out},
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m skypilot.data.cost", description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rollouts", type=int, default=None)
    ap.add_argument("--tokenizer", default="qwen", choices=("qwen", "estimate"))
    ap.add_argument("--price-in", type=float, default=2.5, help="USD per million prompt tokens (GPT-4o: 2.50)")
    ap.add_argument("--price-out", type=float, default=10.0, help="USD per million completion tokens (GPT-4o: 10.00)")
    a = ap.parse_args(argv)
    if a.episodes < 1:
        print("cost: --episodes must be at least 1", file=sys.stderr)
        return 2
    r = measure(a.episodes, a.seed, a.rollouts, a.tokenizer, a.price_in, a.price_out)
    print(json.dumps(r, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
