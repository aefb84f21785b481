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
restart checks every line (:mod:`skypilot.data.records`), skips every episode id already
written and runs the rest, so a kill loses at most the episodes in flight and duplicates none.
A last line cut short by the kill is dropped (the file is replaced by a copy without it, never
edited in place) and that episode redone; any other bad line (not UTF-8, not JSON, a foreign
record, a NaN metric, a second line for an id) stops the run before anything is written, with
the bad lines by number and a repaired copy beside the file. Model backends are checked before
the first episode (a server that is not there fails at once) and every failed call is reported
as it happens; ``max_failed_calls_in_a_row`` failures in a row stop the run. Workers: a process pool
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
from collections.abc import Callable, Iterable, Iterator
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

from skypilot import resources
from skypilot.data.episodes import ALL_KINDS, Episode, EpisodeConfig, make_episode
from skypilot.data.records import Scan, check_rejected, check_sample, scan
from skypilot.errors import RefusedInputError, UnavailableError
from skypilot.llm.backend import ChatMessage, Completion, GenerationParams, LLMError, PlanningContext
from skypilot.validation import ValidationError, check_int, check_number

REPO = Path(__file__).resolve().parents[3]
DEFAULT_CONFIG = resources.path("config/collect.yaml")
SAMPLES = "samples.jsonl"
REJECTED = "rejected.jsonl"
TIMING = "timing.jsonl"
SUMMARY = "summary.json"
FORMAT_VERSION = 1
MAX_EPISODES = 10_000_000  # the paper's set is 23,000
MAX_INDEX = 10**9
MAX_WORKERS = 256
MAX_SEED = 2**31 - 1
REPORT_EVERY_S = 5.0  # failed-call lines after the first, per process
_KEYS = ("seed", "size", "families", "densities", "plain_share", "mid_mission_share", "mid_mission_flown",
         "mcts_config", "mcts", "backend", "backend_options", "cache", "max_failed_calls_in_a_row")


class CollectError(RefusedInputError):
    """Input the collector refuses (a setting, a damaged output file, an unreachable server);
    the message is one line that names the file or setting."""


class CollectAborted(UnavailableError):
    """Too many model calls in a row failed. Not an LLMError, so the search does not take it
    for one failed call: it ends the episode and the run."""


@dataclass
class CollectConfig:
    episodes: EpisodeConfig = field(default_factory=EpisodeConfig)
    mcts_config: str | None = None
    mcts: dict[str, Any] = field(default_factory=dict)
    backend: str = "proposer"
    backend_options: dict[str, Any] = field(default_factory=dict)
    cache: bool = True
    max_failed_calls_in_a_row: int = 8  # 0: never stop; not part of the collection's identity

    @classmethod
    def load(cls, path: str | Path | None = None, **overrides: Any) -> CollectConfig:
        """The YAML at ``path`` (default config/collect.yaml), every field checked
        (CollectError naming the file and the field), then ``overrides`` (None ignored)."""
        p = Path(path) if path else DEFAULT_CONFIG
        doc = _read_yaml(p) if path or p.exists() else {}
        where = str(p)
        try:
            ep = _episode_config(doc)
            mc = doc.get("mcts_config")
            if mc is not None and not isinstance(mc, str):
                raise ValidationError(f"mcts_config must be a file name, got {mc!r}")
            if mc and not Path(mc).is_absolute():
                mc = str(resources.resolve(mc, REPO))
            for key in ("mcts", "backend_options"):
                if not isinstance(doc.get(key) or {}, dict):
                    raise ValidationError(f"{key} must be a mapping, got {doc[key]!r}")
            if not isinstance(doc.get("backend", "proposer"), str) or not isinstance(doc.get("cache", True), bool):
                raise ValidationError("backend must be a name and cache true or false")
            limit = check_int("max_failed_calls_in_a_row", doc.get("max_failed_calls_in_a_row", 8), 0, 10**6)
        except ValidationError as exc:
            raise CollectError(f"{where}: {exc}") from None
        cfg = cls(ep, mc, dict(doc.get("mcts") or {}), str(doc.get("backend", "proposer")),
                  dict(doc.get("backend_options") or {}), bool(doc.get("cache", True)), limit)
        if overrides.get("seed") is not None:
            cfg.episodes = replace(cfg.episodes, seed=check_int("--seed", overrides["seed"], 0, MAX_SEED))
        overrides.pop("seed", None)
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        return cfg

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _read_yaml(p: Path) -> dict[str, Any]:
    import yaml

    if not p.is_file():
        raise CollectError(f"collect config not found: {p}" if not p.exists() else f"collect config {p} is not a file")
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or type(exc).__name__
        raise CollectError(f"{p}: not valid YAML{at} ({problem})") from None
    except UnicodeDecodeError:
        raise CollectError(f"{p}: not a UTF-8 text file") from None
    doc = doc or {}
    if not isinstance(doc, dict):
        raise CollectError(f"{p}: expected a mapping of collect settings, got a {type(doc).__name__}")
    unknown = sorted(str(k) for k in doc if k not in _KEYS)
    if unknown:
        raise CollectError(f"{p}: unknown collect setting {unknown[0]!r} (known: {', '.join(_KEYS)})")
    return doc


def _names(doc: dict[str, Any], key: str, default: tuple[str, ...], known: tuple[str, ...]) -> tuple[str, ...]:
    value = doc.get(key, default)
    if not isinstance(value, (list, tuple)) or not value or not all(isinstance(v, str) and v in known for v in value):
        raise ValidationError(f"{key} must be a non-empty list of {', '.join(known)}; got {value!r}")
    return tuple(value)


def _episode_config(doc: dict[str, Any]) -> EpisodeConfig:
    from skypilot.grid import DENSITIES, FAMILIES
    from skypilot.validation import check_map_size

    size = doc.get("size", (10, 10))
    if not isinstance(size, (list, tuple)) or len(size) != 2:
        raise ValidationError(f"size must be [width, height], got {size!r}")
    w, h = check_map_size(size[0], size[1], what="size")
    if w * h < 4:
        raise ValidationError(f"size must have at least 4 cells, got {w} x {h}")
    flown = doc.get("mid_mission_flown", (0.1, 0.7))
    if not isinstance(flown, (list, tuple)) or len(flown) != 2:
        raise ValidationError(f"mid_mission_flown must be [low, high], got {flown!r}")
    lo = check_number("mid_mission_flown low", flown[0], 0.0, 1.0)
    hi = check_number("mid_mission_flown high", flown[1], lo, 1.0)
    return EpisodeConfig(
        seed=check_int("seed", doc.get("seed", 0), 0, MAX_SEED), size=(w, h),
        families=_names(doc, "families", ("blocks", "scattered"), FAMILIES),
        densities=_names(doc, "densities", ("sparse", "medium", "dense"), tuple(DENSITIES)),
        plain_share=check_number("plain_share", doc.get("plain_share", 0.2), 0.0, 1.0),
        mid_mission_share=check_number("mid_mission_share", doc.get("mid_mission_share", 0.5), 0.0, 1.0),
        mid_mission_flown=(lo, hi))


# --- one episode (runs in a worker) ------------------------------------------------------------
_ENGINES: dict[str, Any] = {}


def _engine(cfg: CollectConfig, cache_dir: str | None):
    from skypilot.planners.mcts import MCTS, MCTSConfig, default_backend

    key = json.dumps([cfg.mcts_config, cfg.mcts, cfg.backend, cfg.backend_options, cache_dir], sort_keys=True, default=str)
    eng = _ENGINES.get(key)
    if eng is None:
        mcfg = MCTSConfig.load(cfg.mcts_config, **cfg.mcts)
        backend = default_backend(cfg.backend, mcfg, **cfg.backend_options)
        if cfg.backend != "proposer":
            if cache_dir:
                from skypilot.llm.backend import CachedBackend

                backend = CachedBackend(backend, cache_dir)
            backend = CallWatch(backend, cfg.max_failed_calls_in_a_row)
        eng = _ENGINES[key] = MCTS(mcfg, backend)
    return eng


class CallWatch:
    """A backend seen from the collector: counts its calls and failures in this process, says
    so on stderr as they happen (the first failure, then a count at most every REPORT_EVERY_S),
    and raises CollectAborted after ``limit`` failures in a row (0: never)."""

    def __init__(self, inner: Any, limit: int, report: Callable[[str], None] | None = None):
        self.inner, self.limit = inner, int(limit)
        self.name, self.model = inner.name, inner.model
        self.report = report or (lambda m: print(m, file=sys.stderr, flush=True))
        self.calls = self.failed = self.in_row = 0
        self.first = ""
        self._reported = -float("inf")

    def chat(self, messages: list[ChatMessage], params: GenerationParams = GenerationParams(),
             context: PlanningContext | None = None) -> Completion:
        self.calls += 1
        try:
            out = self.inner.chat(messages, params, context)
        except LLMError as exc:
            self.failed += 1
            self.in_row += 1
            self.first = self.first or str(exc)
            now = time.monotonic()
            if self.failed == 1 or now - self._reported >= REPORT_EVERY_S:
                self._reported = now
                self.report(f"collect: model call failed ({self.failed} of {self.calls} failed so far, "
                            f"process {os.getpid()}): {exc}")
            if self.limit and self.in_row >= self.limit:
                seen = f"each: {exc}" if str(exc) == self.first else f"first: {self.first}; last: {exc}"
                raise CollectAborted(f"{self.in_row} model calls in a row failed ({seen})") from None
            raise
        self.in_row = 0
        return out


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
    out["failed_calls"] = res.stats.errors
    out["first_error"] = getattr(eng.backend, "first", "")
    return out


def _avoid(ep: Episode) -> frozenset:
    return ep.spec.avoid_cells() if ep.spec is not None else frozenset()


# --- resume -------------------------------------------------------------------------------------
def _write_lines(path: Path, lines: Iterable[str]) -> None:
    """``path`` replaced by ``lines`` (a new file renamed over it: never edited in place)."""
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("w", encoding="utf-8") as f:
        for line in lines:
            f.write(line + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _checks(seed: int) -> dict[str, Callable[[Any], str | None]]:
    return {SAMPLES: lambda d: check_sample(d, seed), REJECTED: lambda d: check_rejected(d, seed)}


def _read_done(path: Path, check: Callable[[Any], str | None], log: Callable[[str], None]) -> dict[str, str]:
    """Episode id -> line of one of the collection's files, every line checked. Bad lines:
    CollectError naming them, the file left as it is and a repaired copy written beside it. A
    last line cut short (a kill mid-write): the file is replaced by its good lines, said in
    ``log``."""
    found: Scan = scan(path, check)
    if found.bad:
        repaired = path.with_name(path.stem + ".repaired.jsonl")
        _write_lines(repaired, found.lines.values())
        raise CollectError(
            f"{path}: {len(found.bad)} line(s) are not records of this collection: {found.describe_bad()}; "
            f"the file is left as it is; {repaired.name} beside it holds its {len(found.lines)} good line(s): "
            f"check it and move it over {path.name} to resume")
    if found.torn is not None:
        _write_lines(path, found.lines.values())
        log(f"{path}: line {found.torn.number} was {found.torn.why} (an interrupted write): dropped, "
            f"that episode is redone")
    return found.lines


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
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    yield fut.result()
                    nxt = next(it, None)
                    if nxt is not None:
                        pending.add(pool.submit(run_episode, cfg, nxt, cache_dir))
        except BaseException:  # a stopped run (CollectAborted, Ctrl-C): queued episodes are not started
            pool.shutdown(wait=True, cancel_futures=True)
            raise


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

    check_int("--episodes", episodes, 1, MAX_EPISODES)
    check_int("--start", start_index, 0, MAX_INDEX)
    check_int("--workers", workers, 1, MAX_WORKERS)
    out = _out_dir(out)
    _preflight(cfg)
    cache_dir = str(out / "cache") if cfg.cache and cfg.backend != "proposer" else None
    checks = _checks(cfg.episodes.seed)
    _check_run(out, cfg, start_index)
    samples, rejected = (_read_done(out / name, checks[name], log) for name in (SAMPLES, REJECTED))
    from skypilot.data.episodes import episode_id

    wanted = range(start_index, start_index + episodes)
    todo = [i for i in wanted if episode_id(cfg.episodes.seed, i) not in samples and episode_id(cfg.episodes.seed, i) not in rejected]
    if len(todo) < len(wanted):
        log(f"resuming: {len(wanted) - len(todo)} of {len(wanted)} episodes already done")
    t0 = time.perf_counter()
    failed, first_error = 0, ""
    sw, rw, tw = _Writer(out / SAMPLES), _Writer(out / REJECTED), _Writer(out / TIMING)
    bar = progress_bar(total=len(wanted), initial=len(wanted) - len(todo), desc="collect", unit="ep", disable=not progress)
    try:
        results = _ray_results(cfg, todo, ray_address, cache_dir) if ray_address else _pool_results(cfg, todo, workers, cache_dir)
        for r in results:
            _write_result(r, cfg.episodes.seed, sw, rw, samples, rejected)
            tw.write(json.dumps({"id": r["id"], "index": r["index"], "seconds": round(r["seconds"], 6), "pid": r["pid"], "t": round(time.perf_counter() - t0, 3)}))
            failed += r["failed_calls"]
            first_error = first_error or r["first_error"]
            bar.update(1)
    except CollectAborted as exc:
        raise CollectError(f"collect stopped: {exc}; the {len(samples)} sample(s) so far are kept in {out}: "
                           f"rerun the same command to resume") from None
    finally:
        bar.close()
        sw.close()
        rw.close()
        tw.close()
    elapsed = time.perf_counter() - t0
    if failed:
        log(f"collect: {failed} model call(s) failed in this run (first: {first_error})")
    _sort_file(out / SAMPLES, checks[SAMPLES])
    _sort_file(out / REJECTED, checks[REJECTED])
    summary = summarize(out, elapsed=elapsed, seed=cfg.episodes.seed, new_episodes=len(todo), workers=workers,
                        ray=ray_address, failed_calls=failed)
    (out / SUMMARY).write_text(json.dumps(summary, indent=1) + "\n")
    return summary


def _out_dir(out: str | Path) -> Path:
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise CollectError(f"--out {path} is a file, not a directory: name a directory (it is made if missing)")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CollectError(f"--out {path}: cannot make the directory ({exc.strerror or exc})") from None
    return path


def _preflight(cfg: CollectConfig) -> None:
    """A model server that is not there fails the run before its first episode, in one line."""
    if cfg.backend != "openai":
        return
    from skypilot.llm import make_backend
    from skypilot.llm.openai_backend import PREFLIGHT_S

    try:
        backend: Any = make_backend("openai", **cfg.backend_options)
        backend.preflight(min(PREFLIGHT_S, float(backend.timeout_s)))
    except LLMError as exc:
        raise CollectError(f"--backend openai: {exc}") from None
    finally:
        if "backend" in locals():
            backend.close()


def _write_result(r: dict[str, Any], seed: int, sw: _Writer, rw: _Writer, samples: dict[str, str],
                  rejected: dict[str, str]) -> None:
    """One finished episode into samples or rejected; a sample that would not pass the resume
    check (a NaN metric) goes to rejected with the reason, so the file stays readable."""
    line = r["line"]
    why = check_sample(json.loads(line), seed) if line is not None else None
    if line is not None and why is None:
        sw.write(line)
        samples[r["id"]] = line
        return
    rec = r["rejected"] or {"id": r["id"], "seed": json.loads(line)["seed"], "why": f"invalid sample: {why}"}
    text = json.dumps(rec)
    rw.write(text)
    rejected[r["id"]] = text


def _check_run(out: Path, cfg: CollectConfig, start_index: int) -> None:
    """A resume must continue the same collection (same settings and the same MCTS config file
    content), not mix two."""
    import hashlib

    p = out / "collect_config.json"
    mc = Path(cfg.mcts_config) if cfg.mcts_config else None
    mcts_sha = hashlib.sha256(mc.read_bytes()).hexdigest() if mc is not None and mc.is_file() else None
    identity = cfg.to_dict()
    identity.pop("max_failed_calls_in_a_row")  # how long to try, not what is collected
    doc = {"config": identity, "mcts_config_sha256": mcts_sha, "format": FORMAT_VERSION}
    text = json.dumps(doc, sort_keys=True, default=str)
    if p.exists():
        if p.read_text().strip() != text:
            raise CollectError(f"{out} holds a collection with another config ({p}); use a new --out or the same settings")
    else:
        p.write_text(text + "\n")


def _sort_file(path: Path, check: Callable[[Any], str | None]) -> None:
    """Rewrite one of the collection's files in episode order (a new file renamed over it);
    left as it is if a line is bad (nothing written by this run is)."""
    if not path.exists():
        return
    found = scan(path, check)
    if not found.bad and found.torn is None:
        _write_lines(path, (line for _, line in sorted(found.lines.items())))


def summarize(out: str | Path, elapsed: float | None = None, seed: int | None = None, **extra: Any) -> dict[str, Any]:
    """Counts and means over the good lines of ``out``'s files (of collection ``seed``; None:
    the seed in ``collect_config.json``); lines that are not records are counted, not read."""
    out = Path(out)
    if seed is None:
        seed = _seed_of(out)
    checks = _checks(seed)
    found, found_rej = scan(out / SAMPLES, checks[SAMPLES]), scan(out / REJECTED, checks[REJECTED])
    recs = [json.loads(v) for v in found.lines.values()]
    n_rej = len(found_rej.lines)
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
    bad = len(found.bad) + len(found_rej.bad)
    if bad:
        s["unreadable_lines"] = bad
    s.update({k: v for k, v in extra.items() if k != "new_episodes"})
    return s


def _seed_of(out: Path) -> int:
    try:
        return int(json.loads((out / "collect_config.json").read_text())["config"]["episodes"]["seed"])
    except (OSError, ValueError, KeyError, TypeError):
        return 0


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
