"""``skypilot collect``: the sample format stage 2 trains on, answers that pass the validator,
resume after SIGKILL with no lost or duplicated episode, and the same bytes from a process pool
(and from Ray, slow tier) as from one process."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from skypilot import cli
from skypilot.coverage import evaluate_trajectory, validate_plan
from skypilot.data.collect import SAMPLES, CollectConfig, collect
from skypilot.data.episodes import ALL_KINDS, EpisodeConfig, episode_id, make_episode
from skypilot.errors import RefusedInputError
from skypilot.llm.backend import PlanningContext
from skypilot.llm.prompts import build_messages, parse_plan


def fast_config(**kw) -> CollectConfig:
    cfg = CollectConfig.load(None)
    cfg.mcts = {**cfg.mcts, "rollouts": 2}
    for k, v in kw.items():
        setattr(cfg, k, v)
    return cfg


def test_episodes_are_seeded_and_varied():
    cfg = EpisodeConfig()
    a, b = make_episode(cfg, 5), make_episode(cfg, 5)
    assert (a.grid, a.start, a.instruction, a.id) == (b.grid, b.start, b.instruction, b.id)
    assert (a.coverage.visits == b.coverage.visits).all()
    eps = [make_episode(cfg, i) for i in range(40)]
    assert {e.family for e in eps} == {"blocks", "scattered"} and {e.density for e in eps} == {"sparse", "medium", "dense"}
    mid = [e for e in eps if e.mid_mission]
    assert 10 <= len(mid) <= 30 and any(e.instruction is None for e in eps)
    for e in mid:  # mid-mission: cells visited, the drone on one of them, cells left to cover
        assert e.coverage.visited(e.start) and 1 < (e.coverage.visits > 0).sum() < e.grid.free_count
    with pytest.raises(RefusedInputError):
        make_episode(cfg, -1)


def test_samples_are_the_a1_prompt_and_a_valid_answer(tmp_path):
    s = collect(fast_config(), 10, tmp_path, progress=False, log=lambda m: None)
    lines = (tmp_path / SAMPLES).read_text().splitlines()
    assert len(lines) == s["samples"] == 10 and s["all_valid"]
    for i, line in enumerate(lines):
        rec = json.loads(line)
        assert set(rec) == {"id", "seed", "messages", "metrics", "meta"} and rec["id"] == episode_id(0, i)
        ep = make_episode(EpisodeConfig(), i)
        assert rec["seed"] == ep.seed
        sys_m, user_m, ans = rec["messages"]
        assert [m["role"] for m in rec["messages"]] == ["system", "user", "assistant"]
        # exactly what the llm planner sends at run time for this state
        expect = [m.as_dict() for m in build_messages(PlanningContext(ep.grid, ep.coverage, ep.start, spec=ep.spec))]
        assert [sys_m, user_m] == expect
        parsed = parse_plan(ans["content"], ep.start)
        assert parsed.ok
        avoid = ep.spec.avoid_cells() if ep.spec is not None else frozenset()
        assert validate_plan(ep.grid, ep.start, parsed.cells, avoid) == []
        m = evaluate_trajectory(ep.grid, [ep.start, *parsed.cells], ep.coverage)
        assert rec["metrics"]["cr"] == pytest.approx(m.coverage_rate) and rec["metrics"]["dr"] == pytest.approx(m.duplicate_rate)
        assert rec["metrics"]["reward"] >= rec["metrics"]["best_a1_reward"] - 1e-12
        assert rec["meta"]["kinds"] == ep.kinds and rec["meta"]["mid_mission"] == ep.mid_mission
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["samples"] == 10 and summary["calls_per_episode"] > 0 and summary["prompt_tokens_per_episode"] > 0


def test_kill_mid_run_and_resume_loses_and_duplicates_nothing(tmp_path):
    n = 40
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "skypilot.cli", "collect", "--episodes", str(n), "--out", str(out),
                             "--rollouts", "2", "--no-progress"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = out / SAMPLES
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if path.exists() and path.read_bytes().count(b"\n") >= 5:
            break
        time.sleep(0.02)
    assert proc.poll() is None, "the collection finished before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    got = path.read_bytes().count(b"\n")
    assert 5 <= got < n
    with path.open("ab") as f:  # as if the kill tore the line being written
        f.write(b'{"id": "s0-e0000')
    logs: list[str] = []
    s = collect(fast_config(), n, out, progress=False, log=logs.append)
    assert any("resuming" in m for m in logs)
    ids = [json.loads(l)["id"] for l in path.read_text().splitlines()]
    assert ids == [episode_id(0, i) for i in range(n)]  # each episode once, in order
    assert s["samples"] == n and s["rejected"] == 0 and s["all_valid"]
    assert all(s["per_kind"][k] > 0 for k in ALL_KINDS), s["per_kind"]  # every directive kind, order, plain
    # and the same bytes as a run that was never killed
    clean = tmp_path / "clean"
    collect(fast_config(), n, clean, progress=False, log=lambda m: None)
    assert (clean / SAMPLES).read_bytes() == path.read_bytes()
    # a second resume has nothing to do
    s2 = collect(fast_config(), n, out, progress=False, log=logs.append)
    assert s2["samples"] == n and "resuming: 40 of 40" in logs[-1]


def test_process_pool_gives_the_same_bytes(tmp_path):
    collect(fast_config(), 6, tmp_path / "one", progress=False, log=lambda m: None)
    collect(fast_config(), 6, tmp_path / "pool", workers=2, progress=False, log=lambda m: None)
    assert (tmp_path / "one" / SAMPLES).read_bytes() == (tmp_path / "pool" / SAMPLES).read_bytes()


@pytest.mark.slow
def test_ray_gives_the_same_bytes_as_the_pool(tmp_path):
    pytest.importorskip("ray")
    collect(fast_config(), 6, tmp_path / "pool", workers=2, progress=False, log=lambda m: None)
    collect(fast_config(), 6, tmp_path / "ray", ray_address="local", progress=False, log=lambda m: None)
    assert (tmp_path / "pool" / SAMPLES).read_bytes() == (tmp_path / "ray" / SAMPLES).read_bytes()


def test_cli_errors_are_one_line_and_exit_2(tmp_path, capsys):
    assert cli.main(["collect", "--episodes", "0", "--out", str(tmp_path / "a"), "--no-progress"]) == 2
    assert "--episodes must be an integer in [1, 10000000], got 0" in capsys.readouterr().err
    assert cli.main(["collect", "--episodes", "1", "--out", str(tmp_path / "b"), "--rollouts", "1", "--no-progress"]) == 0
    assert "samples 1" in capsys.readouterr().out
    # resuming into a directory made with other settings would mix two collections
    assert cli.main(["collect", "--episodes", "1", "--out", str(tmp_path / "b"), "--rollouts", "2", "--no-progress"]) == 2
    assert "another config" in capsys.readouterr().err
    assert cli.main(["collect", "--episodes", "1", "--out", str(tmp_path / "c"), "--backend", "nope", "--no-progress"]) == 2
    assert "unknown LLM backend 'nope'" in capsys.readouterr().err
    assert Path(tmp_path / "b" / "summary.json").exists()


def test_calls_measured_at_the_loopback_server_match_the_search():
    """The same search over real HTTP (openai backend -> loopback server): the server counts as
    many requests as the in-process search makes calls."""
    from skypilot.data.cost import measure
    from skypilot.planners.mcts import MCTS, MCTSConfig

    r = measure(episodes=2, rollouts=2, tokenizer="estimate")
    cfg = fast_config()
    eng = MCTS(MCTSConfig.load(cfg.mcts_config, **cfg.mcts))
    calls = []
    for i in range(2):
        ep = make_episode(cfg.episodes, i)
        calls.append(eng.search(ep.grid, ep.coverage, ep.start, ep.spec, frozenset(), seed=ep.seed).stats.calls)
    assert r["calls_per_episode"] == pytest.approx(sum(calls) / 2)
    assert r["prompt_tokens_per_call"] > 100 and r["completion_tokens_per_call"] > 1 and r["usd_per_episode"] > 0


def _first_free_move(messages):
    """A stand-in model over HTTP: reads the map text, answers one move onto a free cell (A1-A3)
    or a score (A4). Enough to drive the whole openai path of the collector."""
    user = messages[-1]["content"]
    if "SCORE <number>" in user:
        return "SCORE 0.5 STOP"
    rows = [line.split(" ", 1) for line in user.splitlines() if line[:1].isdigit() and " " in line and set(line.split(" ", 1)[1]) <= set("@.#XoFRK")]
    grid = {int(y): r for y, r in rows}
    for y, r in grid.items():
        if "@" in r:
            x = r.index("@")
            for m, (dx, dy) in (("N", (0, 1)), ("E", (1, 0)), ("S", (0, -1)), ("W", (-1, 0))):
                nr = grid.get(y + dy)
                if nr is not None and 0 <= x + dx < len(nr) and nr[x + dx] in ".oFRK":
                    return f"Moves: {m}"
    return "I cannot find a move"


def test_collect_over_the_openai_backend_and_the_loopback_server(tmp_path, capsys):
    from skypilot.llm.loopback_server import LoopbackServer

    with LoopbackServer(_first_free_move) as srv:
        rc = cli.main(["collect", "--episodes", "3", "--out", str(tmp_path), "--backend", "openai", "--base-url", srv.base_url,
                       "--model", "loopback", "--rollouts", "2", "--no-progress"])
        assert rc == 0, capsys.readouterr().err
        first = srv.stats.requests
        assert first > 0
        # a rerun of the same collection makes no new model calls: done episodes are skipped
        assert cli.main(["collect", "--episodes", "3", "--out", str(tmp_path), "--backend", "openai", "--base-url", srv.base_url,
                         "--model", "loopback", "--rollouts", "2", "--no-progress"]) == 0
        assert srv.stats.requests == first
    recs = [json.loads(l) for l in (tmp_path / SAMPLES).read_text().splitlines()]
    assert len(recs) == 3 and all(r["meta"]["backend"] == "openai" and r["meta"]["model"] == "loopback" for r in recs)
    for r in recs:
        ep = make_episode(EpisodeConfig(), int(r["id"].rsplit("e", 1)[1]))
        cells = parse_plan(r["messages"][2]["content"], ep.start).cells
        assert len(cells) == 1 and validate_plan(ep.grid, ep.start, cells, ep.spec.avoid_cells() if ep.spec else ()) == []
    assert any((tmp_path / "cache").rglob("*.json"))  # answers cached on disk


def test_episodes_without_a_valid_node_are_rejected_not_sampled(tmp_path):
    from skypilot.llm.loopback_server import LoopbackServer

    cfg = fast_config(backend="openai", cache=False)
    with LoopbackServer(lambda msgs: "no idea, sorry") as srv:
        cfg.backend_options = {"base_url": srv.base_url, "model": "loopback", "api_key_env": "", "retries": 0}
        s = collect(cfg, 2, tmp_path, progress=False, log=lambda m: None)
        n = srv.stats.requests
        s2 = collect(cfg, 2, tmp_path, progress=False, log=lambda m: None)  # resume: rejected ids are done too
        assert srv.stats.requests == n
    assert s["samples"] == 0 and s["rejected"] == 2 and s2["rejected"] == 2
    assert (tmp_path / SAMPLES).read_text() == ""
    rej = [json.loads(l) for l in (tmp_path / "rejected.jsonl").read_text().splitlines()]
    assert [r["id"] for r in rej] == [episode_id(0, 0), episode_id(0, 1)]
    assert all("no valid trajectory" in r["why"] and any("could not read" in f for f in r["feedback"]) for r in rej)
