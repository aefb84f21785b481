"""``skypilot collect`` against hostile input (issue 23, items 4, 9, 10, 11 and 14's collect part):
an endpoint that is not there or never finishes, a damaged samples file, foreign records and
NaN metrics, out-of-range numbers, broken YAML, ``--out`` naming a file. Each is one line (or a
report as it happens), never a traceback, and the user's files are left byte for byte."""

from __future__ import annotations

import json
import math
import random
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from skypilot import cli
from skypilot.data.collect import REJECTED, SAMPLES, SUMMARY, summarize
from skypilot.data.episodes import episode_id
from skypilot.llm.loopback_server import LoopbackServer, Reply

FAST = ["--rollouts", "2", "--no-progress"]


def run(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        rc = cli.main([str(a) for a in argv])
    except SystemExit as exc:  # argparse
        rc = exc.code if isinstance(exc.code, int) else 2
    out = capsys.readouterr()
    return rc, out.out, out.err


def refused(result: tuple[int, str, str], *needles: str) -> str:
    rc, out, err = result
    lines = err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and "Traceback" not in err, (rc, out[-300:], err[-2000:])
    for n in needles:
        assert n in err, err
    return err


def subprocess_collect(*argv: str, timeout_s: float = 90.0) -> subprocess.CompletedProcess:
    """The real CLI in its own process, bounded: before the fix these ran for minutes or forever."""
    return subprocess.run([sys.executable, "-m", "skypilot.cli", "collect", *map(str, argv)], capture_output=True,
                          text=True, timeout=timeout_s)


@pytest.fixture(scope="module")
def done_dir(tmp_path_factory) -> Path:
    """A finished 4-episode collection (proposer), copied by the tests that damage it."""
    out = tmp_path_factory.mktemp("collected")
    assert cli.main(["collect", "--episodes", "4", "--out", str(out), *FAST]) == 0
    return out


def copy_of(done_dir: Path, tmp_path: Path) -> Path:
    out = tmp_path / "c"
    out.mkdir()
    for name in (SAMPLES, REJECTED, "collect_config.json"):
        (out / name).write_bytes((done_dir / name).read_bytes())
    return out


# --- item 4: an endpoint that is not there, or never finishes ---------------------------------------
def test_item4_nothing_listening_fails_at_once_with_one_line(tmp_path):
    with socket.socket() as s:  # bound, not listening: refused
        s.bind(("127.0.0.1", 0))
        url = f"http://127.0.0.1:{s.getsockname()[1]}/v1"
        proc = subprocess_collect("--episodes", "2", "--out", tmp_path / "o", "--backend", "openai", "--base-url", url,
                                  "--model", "m", *FAST)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert lines[0].startswith(f"skypilot collect: error: --backend openai: openai: {url}: cannot reach the server")
    assert not (tmp_path / "o" / SAMPLES).exists()


@pytest.mark.parametrize("fault", [Reply.endless(every_s=0.5), Reply.slow(30.0, "N")], ids=["endless", "slow"])
def test_item4_a_server_that_never_finishes_is_reported_as_it_happens_and_stops_the_run(tmp_path, fault):
    with LoopbackServer(lambda msgs: "N", script=[fault] * 40) as srv:
        cfg = tmp_path / "collect.yaml"
        cfg.write_text("mcts: {rollouts: 2}\nbackend: openai\ncache: false\nmax_failed_calls_in_a_row: 3\n"
                       f"backend_options: {{base_url: '{srv.base_url}', model: m, api_key_env: '', timeout_s: 1, "
                       "retries: 0}\n")
        proc = subprocess_collect("--episodes", "3", "--out", tmp_path / "o", "--config", cfg, "--no-progress")
    err = proc.stderr
    assert proc.returncode == 2 and "Traceback" not in err, err[-2000:]
    first = [ln for ln in err.splitlines() if "model call failed (1 of 1 failed so far" in ln]
    assert first and "deadline" in first[0], err  # the first failure, with its cause, when it happened
    assert "collect stopped: 3 model calls in a row failed" in err.strip().splitlines()[-1]
    assert srv.stats.requests == 3  # one request per failed call: each one deadline, no retry after it


# --- item 9: a damaged samples file is never edited, bad lines are named -----------------------------
def test_item9_random_bytes_are_refused_by_line_and_the_file_is_left_as_it_is(done_dir, tmp_path, capsys):
    out = copy_of(done_dir, tmp_path)
    with (out / SAMPLES).open("ab") as f:
        f.write(random.Random(7).randbytes(5000))
    before = (out / SAMPLES).read_bytes()
    err = refused(run(capsys, "collect", "--episodes", "4", "--out", out, *FAST), f"{out / SAMPLES}: ", "line 5 (")
    assert (out / SAMPLES).read_bytes() == before  # not cut, not rewritten
    repaired = out / "samples.repaired.jsonl"
    assert "samples.repaired.jsonl" in err and repaired.read_bytes() == (done_dir / SAMPLES).read_bytes()


def test_item9_non_json_lines_in_the_middle_are_named_then_the_repaired_copy_resumes(done_dir, tmp_path, capsys):
    out = copy_of(done_dir, tmp_path)
    lines = (out / SAMPLES).read_text().splitlines()
    damaged = [lines[0], "garbage", lines[1], lines[2], "{not json", lines[3]]
    (out / SAMPLES).write_text("\n".join(damaged) + "\n")
    before = (out / SAMPLES).read_bytes()
    err = refused(run(capsys, "collect", "--episodes", "4", "--out", out, *FAST),
                  "2 line(s) are not records", "line 2 (not JSON), line 5 (not JSON)")
    assert (out / SAMPLES).read_bytes() == before and "4 good line(s)" in err
    (out / "samples.repaired.jsonl").replace(out / SAMPLES)  # what the line tells the user to do
    rc, _, err = run(capsys, "collect", "--episodes", "4", "--out", out, *FAST)
    assert rc == 0 and "resuming: 4 of 4" in err
    assert (out / SAMPLES).read_bytes() == (done_dir / SAMPLES).read_bytes()


def test_item9_a_line_cut_short_by_a_kill_is_dropped_said_and_redone(done_dir, tmp_path, capsys):
    out = copy_of(done_dir, tmp_path)
    lines = (out / SAMPLES).read_text().splitlines()
    (out / SAMPLES).write_text("\n".join(lines[:3]) + "\n" + lines[3][:57])  # killed mid-write
    rc, _, err = run(capsys, "collect", "--episodes", "4", "--out", out, *FAST)
    assert rc == 0 and "line 4 was cut short after 57 bytes" in err and "resuming: 3 of 4" in err
    assert (out / SAMPLES).read_bytes() == (done_dir / SAMPLES).read_bytes()


# --- item 10: a foreign record, NaN metrics ---------------------------------------------------------
def test_item10_a_foreign_record_and_nan_metrics_are_named_and_summary_is_written_once_repaired(done_dir, tmp_path,
                                                                                                capsys):
    out = copy_of(done_dir, tmp_path)
    recs = [json.loads(ln) for ln in (out / SAMPLES).read_text().splitlines()]
    foreign = {k: v for k, v in recs[1].items() if k != "meta"}
    nan_cr = json.loads(json.dumps(recs[2]))
    nan_cr["metrics"]["cr"] = math.nan
    nan_by = json.loads(json.dumps(recs[3]))
    nan_by["metrics"]["calls_by_action"] = math.nan
    (out / SAMPLES).write_text("\n".join([json.dumps(recs[0]), json.dumps(foreign), json.dumps(nan_cr),
                                          json.dumps(nan_by)]) + "\n")
    before = (out / SAMPLES).read_bytes()
    refused(run(capsys, "collect", "--episodes", "4", "--out", out, *FAST),
            "line 2 (no 'meta')", "line 3 (metrics.cr is not a finite number (nan))",
            "line 4 (metrics.calls_by_action is not a mapping of counts)")
    assert (out / SAMPLES).read_bytes() == before
    s = summarize(out)  # the summary of what is readable, the rest counted (no KeyError, no AttributeError)
    assert s["samples"] == 1 and s["unreadable_lines"] == 3
    (out / "samples.repaired.jsonl").replace(out / SAMPLES)
    assert run(capsys, "collect", "--episodes", "4", "--out", out, *FAST)[0] == 0
    summary = json.loads((out / SUMMARY).read_text())
    assert summary["samples"] == 4 and "unreadable_lines" not in summary
    assert [json.loads(ln)["id"] for ln in (out / SAMPLES).read_text().splitlines()] == [episode_id(0, i)
                                                                                        for i in range(4)]


def test_item10_a_record_of_another_collection_is_named(done_dir, tmp_path, capsys):
    out = copy_of(done_dir, tmp_path)
    rec = json.loads((out / SAMPLES).read_text().splitlines()[0])
    rec["id"] = "s5-e000000"
    with (out / SAMPLES).open("a") as f:
        f.write(json.dumps(rec) + "\n" + json.dumps({"id": episode_id(0, 9)}) + "\n")
    refused(run(capsys, "collect", "--episodes", "4", "--out", out, *FAST),
            "line 5 (id 's5-e000000' is not an episode of this collection (seed 0))", "line 6 (no 'seed')")


# --- item 11: numbers out of range, broken YAML ---------------------------------------------------------
@pytest.mark.parametrize("flag,value,needle", [
    ("--episodes", "99999999999999999999", "--episodes must be an integer in [1, 10000000]"),
    ("--start", "99999999999999999999", "--start must be an integer in [0, 1000000000]"),
    ("--workers", "100000", "--workers must be an integer in [1, 256]"),
    ("--seed", "-1", "--seed must be an integer in [0, 2147483647]"),
    ("--rollouts", "10000000000", "--rollouts must be an integer in [1, 100000]"),
])
def test_item11_numbers_out_of_range_are_one_line(tmp_path, capsys, flag, value, needle):
    argv = ["collect", "--episodes", "1", "--out", tmp_path / "o", *FAST]
    if flag == "--episodes":
        argv[2] = value
    else:
        argv += [flag, value]
    refused(run(capsys, *argv), needle)


@pytest.mark.parametrize("text,needle", [
    ("seed: 0\nsize: [10, 10\nfamilies: [blocks]\n", "not valid YAML at line 3"),
    ("- just\n- a list\n", "expected a mapping of collect settings, got a list"),
    ("sede: 3\n", "unknown collect setting 'sede'"),
    ("size: [ten, 10]\n", "size width must be a number, got 'ten'"),
    ("size: [100000, 10]\n", "size width must be an integer in [1, 1024]"),
    ("plain_share: .nan\n", "plain_share must be a finite number in [0, 1], got nan"),
    ("families: [blocks, hexagons]\n", "families must be a non-empty list of blocks, scattered"),
    ("mid_mission_flown: [0.8, 0.2]\n", "mid_mission_flown high must be a finite number in [0.8, 1]"),
    ("backend_options: [1, 2]\n", "backend_options must be a mapping"),
    ("max_failed_calls_in_a_row: -1\n", "max_failed_calls_in_a_row must be an integer in [0, 1000000]"),
])
def test_item11_a_broken_config_is_one_line_naming_the_file(tmp_path, capsys, text, needle):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(text)
    refused(run(capsys, "collect", "--episodes", "1", "--out", tmp_path / "o", "--config", cfg, *FAST), str(cfg), needle)


# --- item 14 (collect): --out names a file ---------------------------------------------------------------
def test_item14_out_naming_a_file_is_one_clear_line(tmp_path, capsys):
    f = tmp_path / "notes.txt"
    f.write_text("mine\n")
    err = refused(run(capsys, "collect", "--episodes", "1", "--out", f, *FAST), f"--out {f} is a file, not a directory")
    assert "Errno" not in err and f.read_text() == "mine\n"
    err = refused(run(capsys, "collect", "--episodes", "1", "--out", f / "sub", *FAST), f"--out {f / 'sub'}")
    assert "Errno" not in err
