"""Stage 1's data collection: episodes -> MCTS -> one JSONL training sample per episode.

Output directory:

* ``samples.jsonl``: one line per episode whose search found a valid trajectory,
  ``{"id", "seed", "messages": [system, user, assistant], "metrics": {...}, "meta": {...}}``;
  ``messages`` is ``prompts.training_sample``: the exact A1 prompt the ``llm`` planner sends at
  run time and the best trajectory as moves. Sorted by episode when the collection completes.
* ``rejected.jsonl``: episodes whose search found no valid trajectory (id and why);
* ``timing.jsonl``: seconds per episode and worker (the plot-able log; kept out of the samples
  so that samples are byte-identical on every run);
* ``summary.json``: counts per family, density and directive kind, mean CR / DR / E, the share
  where the search beat its best A1 proposal, calls and tokens per episode, rate.

Resumable: one writer (this process) appends a line per finished episode and flushes it; a
restart truncates a torn last line, skips every episode id already written and runs the rest,
so a kill loses at most the episodes in flight and duplicates none. Workers: a process pool
(``workers``), or Ray (``ray_address``; ``"local"`` starts Ray here) running the same function,
so both give the same samples for the same seed.
"""

from __future__ import annotations

import json
import os
import statistics
import sys
import time
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from skypilot.data.episodes import ALL_KINDS, Episode, EpisodeConfig, make_episode

REPO = Path(__file__).resolve().parents[3]
DEFAULT_CONFIG = REPO / "config" / "collect.yaml"
SAMPLES = "samples.jsonl"
REJECTED = "rejected.jsonl"
TIMING = "timing.jsonl"
SUMMARY = "summary.json"
FORMAT_VERSION = 1


@dataclass
class CollectConfig:
    episodes: EpisodeConfig = field(default_factory=EpisodeConfig)
    mcts_config: str | None = None
    mcts: dict[str, Any] = field(default_factory=dict)
    backend: str = "proposer"
    backend_options: dict[str, Any] = field(default_factory=dict)
    cache: bool = True

    @classmethod
    def load(cls, path: str | Path | None = None, **overrides: Any) -> CollectConfig:
        p = Path(path) if path else DEFAULT_CONFIG
        doc: dict[str, Any] = {}
        if path or p.exists():
            if not p.exists():
                raise FileNotFoundError(f"collect config not found: {p}")
            doc = yaml.safe_load(p.read_text()) or {}
        ep = EpisodeConfig(
            seed=int(doc.get("seed", 0)),
            size=tuple(int(v) for v in doc.get("size", (10, 10))),  # type: ignore[arg-type]
            families=tuple(doc.get("families", ("blocks", "scattered"))),
            densities=tuple(doc.get("densities", ("sparse", "medium", "dense"))),
            plain_share=float(doc.get("plain_share", 0.2)),
            mid_mission_share=float(doc.get("mid_mission_share", 0.5)),
            mid_mission_flown=tuple(float(v) for v in doc.get("mid_mission_flown", (0.1, 0.7))),  # type: ignore[arg-type]
        )
        mc = doc.get("mcts_config")
        if mc and not Path(mc).is_absolute():
            mc = str(REPO / mc)
        cfg = cls(ep, mc, dict(doc.get("mcts") or {}), str(doc.get("backend", "proposer")),
                  dict(doc.get("backend_options") or {}), bool(doc.get("cache", True)))
        if overrides.get("seed") is not None:
            cfg.episodes = replace(cfg.episodes, seed=int(overrides.pop("seed")))
        overrides.pop("seed", None)
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        return cfg

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


# --- one episode (runs in a worker) ------------------------------------------------------------
_ENGINES: dict[str, Any] = {}


def _engine(cfg: CollectConfig, cache_dir: str | None):
    from skypilot.planners.mcts import MCTS, MCTSConfig, default_backend

    key = json.dumps([cfg.mcts_config, cfg.mcts, cfg.backend, cfg.backend_options, cache_dir], sort_keys=True, default=str)
    eng = _ENGINES.get(key)
    if eng is None:
        mcfg = MCTSConfig.load(cfg.mcts_config, **cfg.mcts)
        backend = default_backend(cfg.backend, mcfg, **cfg.backend_options)
        if cache_dir and cfg.backend != "proposer":
            from skypilot.llm.backend import CachedBackend

            backend = CachedBackend(backend, cache_dir)
        eng = _ENGINES[key] = MCTS(mcfg, backend)
    return eng


def run_episode(cfg: CollectConfig, index: int, cache_dir: str | None = None) -> dict[str, Any]:
    """Search one episode; returns {"index", "id", "line" (the JSONL sample or None),
    "rejected" (why, or None), "seconds"}. Pure function of (cfg, index) apart from seconds."""
    from skypilot.llm.backend import PlanningContext
    from skypilot.llm.prompts import training_sample
    from skypilot.planners import GroundedPlanner

    t0 = time.perf_counter()
    ep: Episode = make_episode(cfg.episodes, index)
    eng = _engine(cfg, cache_dir)
    res = eng.search(ep.grid, ep.coverage, ep.start, ep.spec, frozenset(), seed=ep.seed)
    out: dict[str, Any] = {"index": index, "id": ep.id, "line": None, "rejected": None}
    if res.best is None:
        out["rejected"] = {"id": ep.id, "seed": ep.seed, "why": "no valid trajectory in the tree",
                           "feedback": [f for n in res.nodes[1:] for f in n.feedback][:6]}
    else:
        best = res.nodes[res.best]
        grounded = GroundedPlanner(kicks=50, restarts=4, fast_restarts=4, time_budget_s=5.0, seed=0,
                                   allow_unreachable=True).plan(ep.grid, ep.coverage, ep.start, no_fly=_avoid(ep))
        ctx = PlanningContext(ep.grid, ep.coverage, ep.start, spec=ep.spec)
        metrics = {
            "cr": best.cr, "dr": best.dr, "e": best.e, "valid": best.valid, "reward": best.reward,
            "length": len(best.cells or []), "grounded_length": len(grounded.cells),
            "length_vs_grounded": len(best.cells or []) / max(len(grounded.cells), 1),
            "best_a1_reward": res.best_a1_reward, "improved_over_a1": res.best_reward > res.best_a1_reward + 1e-12,
            "best_action": best.action, "nodes": len(res.nodes) - 1, "rollouts": res.rollouts,
            "calls": res.stats.calls, "calls_by_action": res.stats.by_action,
            "prompt_tokens": res.stats.prompt_tokens, "completion_tokens": res.stats.completion_tokens,
        }
        meta = {**ep.meta(), "backend": eng.backend.name, "model": eng.backend.model, "format": FORMAT_VERSION}
        sample = {"id": ep.id, "seed": ep.seed, "messages": training_sample(ctx, best.cells or []), "metrics": metrics, "meta": meta}
        out["line"] = json.dumps(sample, ensure_ascii=False, sort_keys=False)
    out["seconds"] = time.perf_counter() - t0
    out["pid"] = os.getpid()
    return out


def _avoid(ep: Episode) -> frozenset:
    return ep.spec.avoid_cells() if ep.spec is not None else frozenset()


# --- resume -------------------------------------------------------------------------------------
def _read_done(path: Path) -> dict[str, str]:
    """Episode id -> line of a JSONL file; a torn last line (killed mid-write) is cut off."""
    done: dict[str, str] = {}
    if not path.exists():
        return done
    raw = path.read_bytes()
    good = raw.rfind(b"\n") + 1
    if good < len(raw):
        with path.open("r+b") as f:
            f.truncate(good)
    for line in raw[:good].decode("utf-8").splitlines():
        if not line.strip():
            continue
        try:
            done.setdefault(json.loads(line)["id"], line)
        except (ValueError, KeyError, TypeError):
            continue  # a foreign or broken line: that episode is redone
    return done


class _Writer:
    def __init__(self, path: Path):
        self.f = path.open("a", encoding="utf-8")

    def write(self, line: str) -> None:
        self.f.write(line + "\n")
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()


# --- the run --------------------------------------------------------------------------------------
def _pool_results(cfg: CollectConfig, todo: list[int], workers: int, cache_dir: str | None) -> Iterator[dict[str, Any]]:
    if workers <= 1:
        for i in todo:
            yield run_episode(cfg, i, cache_dir)
        return
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as pool:
        it = iter(todo)
        pending = set()
        for i in it:
            pending.add(pool.submit(run_episode, cfg, i, cache_dir))
            if len(pending) >= 4 * workers:
                break
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                yield fut.result()
                nxt = next(it, None)
                if nxt is not None:
                    pending.add(pool.submit(run_episode, cfg, nxt, cache_dir))


def _ray_results(cfg: CollectConfig, todo: list[int], address: str, cache_dir: str | None) -> Iterator[dict[str, Any]]:
    import ray

    started = False
    if not ray.is_initialized():
        src = str(REPO / "src")
        env = {"env_vars": {"PYTHONPATH": os.pathsep.join([src, os.environ.get("PYTHONPATH", "")]).strip(os.pathsep)}}
        if address == "local":
            ray.init(include_dashboard=False, log_to_driver=False, runtime_env=env)
        else:
            ray.init(address=address, log_to_driver=False)
        started = True
    try:
        remote = ray.remote(run_episode)
        width = max(2, 4 * int(ray.cluster_resources().get("CPU", 1)))
        it = iter(todo)
        pending = [remote.remote(cfg, i, cache_dir) for i, _ in zip(it, range(width))]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                yield ray.get(ref)
                nxt = next(it, None)
                if nxt is not None:
                    pending.append(remote.remote(cfg, nxt, cache_dir))
    finally:
        if started:
            ray.shutdown()


def collect(cfg: CollectConfig, episodes: int, out: str | Path, workers: int = 1, ray_address: str | None = None,
            progress: bool = True, log: Callable[[str], None] = print, start_index: int = 0) -> dict[str, Any]:
    """Collect episodes ``start_index .. start_index + episodes - 1`` into ``out`` (resumes
    what is there); returns the summary."""
    from skypilot.progress import progress as progress_bar

    if episodes < 1:
        raise ValueError(f"--episodes must be at least 1, got {episodes}")
    if workers < 1:
        raise ValueError(f"--workers must be at least 1, got {workers}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    cache_dir = str(out / "cache") if cfg.cache and cfg.backend != "proposer" else None
    _check_run(out, cfg, start_index)
    samples, rejected = _read_done(out / SAMPLES), _read_done(out / REJECTED)
    from skypilot.data.episodes import episode_id

    wanted = list(range(start_index, start_index + episodes))
    todo = [i for i in wanted if episode_id(cfg.episodes.seed, i) not in samples and episode_id(cfg.episodes.seed, i) not in rejected]
    if len(todo) < len(wanted):
        log(f"resuming: {len(wanted) - len(todo)} of {len(wanted)} episodes already done")
    t0 = time.perf_counter()
    sw, rw, tw = _Writer(out / SAMPLES), _Writer(out / REJECTED), _Writer(out / TIMING)
    bar = progress_bar(total=len(wanted), initial=len(wanted) - len(todo), desc="collect", unit="ep", disable=not progress)
    try:
        results = _ray_results(cfg, todo, ray_address, cache_dir) if ray_address else _pool_results(cfg, todo, workers, cache_dir)
        for r in results:
            if r["line"] is not None:
                sw.write(r["line"])
                samples[r["id"]] = r["line"]
            else:
                line = json.dumps(r["rejected"])
                rw.write(line)
                rejected[r["id"]] = line
            tw.write(json.dumps({"id": r["id"], "index": r["index"], "seconds": round(r["seconds"], 6), "pid": r["pid"], "t": round(time.perf_counter() - t0, 3)}))
            bar.update(1)
    finally:
        bar.close()
        sw.close()
        rw.close()
        tw.close()
    elapsed = time.perf_counter() - t0
    _sort_file(out / SAMPLES)
    _sort_file(out / REJECTED)
    summary = summarize(out, elapsed=elapsed, new_episodes=len(todo), workers=workers, ray=ray_address)
    (out / SUMMARY).write_text(json.dumps(summary, indent=1) + "\n")
    return summary


def _check_run(out: Path, cfg: CollectConfig, start_index: int) -> None:
    """A resume must continue the same collection (same settings and the same MCTS config file
    content), not mix two."""
    import hashlib

    p = out / "collect_config.json"
    mc = Path(cfg.mcts_config) if cfg.mcts_config else None
    mcts_sha = hashlib.sha256(mc.read_bytes()).hexdigest() if mc is not None and mc.is_file() else None
    doc = {"config": cfg.to_dict(), "mcts_config_sha256": mcts_sha, "format": FORMAT_VERSION}
    text = json.dumps(doc, sort_keys=True, default=str)
    if p.exists():
        if p.read_text().strip() != text:
            raise ValueError(f"{out} holds a collection with another config ({p}); use a new --out or the same settings")
    else:
        p.write_text(text + "\n")


def _sort_file(path: Path) -> None:
    """Rewrite a JSONL file in episode order without duplicates (atomic replace)."""
    if not path.exists():
        return
    lines = _read_done(path)
    tmp = path.with_suffix(".tmp")
    with tmp.open("w", encoding="utf-8") as f:
        for _, line in sorted(lines.items()):
            f.write(line + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def summarize(out: str | Path, elapsed: float | None = None, **extra: Any) -> dict[str, Any]:
    out = Path(out)
    recs = [json.loads(v) for v in _read_done(out / SAMPLES).values()]
    n_rej = len(_read_done(out / REJECTED))
    fam: Counter[str] = Counter()
    den: Counter[str] = Counter()
    act: Counter[str] = Counter()
    kinds = Counter(dict.fromkeys(ALL_KINDS, 0))
    for r in recs:
        fam[r["meta"]["family"]] += 1
        den[r["meta"]["density"]] += 1
        act[r["metrics"]["best_action"]] += 1
        for k in r["meta"]["kinds"]:
            kinds[k] += 1

    def mean(key: str) -> float:
        return statistics.fmean(float(r["metrics"][key]) for r in recs) if recs else 0.0

    s: dict[str, Any] = {
        "samples": len(recs),
        "rejected": n_rej,
        "per_family": dict(sorted(fam.items())),
        "per_density": dict(sorted(den.items())),
        "per_kind": dict(sorted(kinds.items())),
        "mid_mission": sum(1 for r in recs if r["meta"]["mid_mission"]),
        "best_action": dict(sorted(act.items())),
        "mean_cr": mean("cr"), "mean_dr": mean("dr"), "mean_e": mean("e"), "mean_reward": mean("reward"),
        "mean_best_a1_reward": mean("best_a1_reward"),
        "improved_over_a1": sum(1 for r in recs if r["metrics"]["improved_over_a1"]),
        "all_valid": all(r["metrics"]["valid"] for r in recs),
        "mean_length_vs_grounded": mean("length_vs_grounded"),
        "calls_per_episode": mean("calls"), "nodes_per_episode": mean("nodes"),
        "calls_by_action_per_episode": {a: sum(r["metrics"]["calls_by_action"].get(a, 0) for r in recs) / max(len(recs), 1)
                                        for a in ("A1", "A2", "A3", "A4")},
        "prompt_tokens_per_episode": mean("prompt_tokens"), "completion_tokens_per_episode": mean("completion_tokens"),
    }
    if elapsed is not None:
        s["elapsed_s"] = elapsed
        new = int(extra.get("new_episodes") or 0)
        s["episodes_per_s"] = new / elapsed if elapsed > 0 and new else None
        if s["episodes_per_s"]:
            s["projected_23000_s"] = 23000 / s["episodes_per_s"]
    s.update({k: v for k, v in extra.items() if k != "new_episodes"})
    return s


def print_summary(s: dict[str, Any], file=None) -> None:
    file = file or sys.stdout
    print(f"samples {s['samples']}  rejected {s['rejected']}  mid-mission {s['mid_mission']}  all valid: {s['all_valid']}", file=file)
    print("per family:  " + ", ".join(f"{k} {v}" for k, v in s["per_family"].items()), file=file)
    print("per density: " + ", ".join(f"{k} {v}" for k, v in s["per_density"].items()), file=file)
    print("per kind:    " + ", ".join(f"{k} {v}" for k, v in s["per_kind"].items()), file=file)
    print(f"mean CR {100 * s['mean_cr']:.2f} %  DR {100 * s['mean_dr']:.2f} %  E {s['mean_e']:.3f}  Q {s['mean_reward']:.4f} "
          f"(best A1 {s['mean_best_a1_reward']:.4f}); search beat its best A1 in {s['improved_over_a1']} of {s['samples']}", file=file)
    by = s.get("calls_by_action_per_episode", {})
    print(f"per episode: {s['nodes_per_episode']:.1f} nodes, {s['calls_per_episode']:.1f} backend calls "
          f"({', '.join(f'{a} {v:.1f}' for a, v in by.items())}), "
          f"{s['prompt_tokens_per_episode']:.0f} prompt + {s['completion_tokens_per_episode']:.0f} completion tokens", file=file)
    if s.get("episodes_per_s"):
        print(f"rate {s['episodes_per_s']:.2f} samples/s in {s['elapsed_s']:.1f} s; 23,000 samples would take "
              f"{s['projected_23000_s'] / 60:.1f} min", file=file)


__all__ = ["CollectConfig", "collect", "print_summary", "run_episode", "summarize"]
