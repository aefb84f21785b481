"""Progress bars: tqdm on a terminal; in a log a bounded number of plain lines."""

from __future__ import annotations

import io
import re

from tqdm import tqdm

from skypilot import cli, progress
from skypilot.progress import LineProgress


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_terminal_gets_tqdm_and_a_log_gets_lines():
    assert isinstance(progress.progress(total=3, stream=_Terminal()), tqdm)
    assert isinstance(progress.progress(total=3, stream=io.StringIO()), LineProgress)
    assert isinstance(progress.progress(total=3, stream=_Terminal(), disable=True), LineProgress)


def test_a_long_run_writes_one_line_per_interval_and_a_last_one():
    out = io.StringIO()
    now = [0.0]
    bar = LineProgress(total=10_000, desc="bench", unit="plan", stream=out, interval_s=5.0, clock=lambda: now[0])
    for _ in range(10_000):  # 100 s of updates, one every 10 ms
        now[0] += 0.01
        bar.update(1)
    bar.set_postfix(loss="0.5")
    bar.close()
    lines = out.getvalue().splitlines()
    assert 20 <= len(lines) <= 100 / 5 + 2 and bar.lines == len(lines)
    assert lines[0] == "bench: 1/10000 plan (0 %), 0:00 elapsed"  # no rate yet
    assert re.fullmatch(r"bench: 50\d/10000 plan \(5 %\), 0:05 elapsed, ~1:35 left", lines[1])
    assert lines[-1] == "bench: 10000/10000 plan (100 %), 1:40 elapsed, loss=0.5"
    bar.update(5)  # nothing after close
    assert out.getvalue().splitlines() == lines


def test_a_disabled_bar_writes_nothing_and_works_as_a_context_manager():
    out = io.StringIO()
    with LineProgress(total=4, stream=out, disable=True) as bar:
        bar.update(4)
        bar.set_postfix_str("x")
    assert out.getvalue() == ""
    with LineProgress(stream=out, desc="teacher") as bar:  # no total: counts only
        bar.n = 7
        bar.refresh()
    assert out.getvalue().splitlines() == ["teacher: 7 it, 0:00 elapsed"]


def test_a_bench_run_into_a_log_writes_a_bounded_number_of_progress_lines(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(progress, "INTERVAL_S", 3600.0)  # the run is shorter: the first line and the last
    rc = cli.main(["bench", "table1", "--episodes", "2", "--families", "blocks", "--densities", "sparse", "--no-reference",
                   "--quick", "--no-plots", "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 0
    bar_lines = [s for s in re.split(r"[\r\n]+", err) if s.startswith("table1")]
    assert len(bar_lines) == 2, bar_lines
    assert re.match(r"table1: (\d+)/\1 plan \(100 %\)", bar_lines[-1])


def test_every_progress_bar_comes_from_the_helper():
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    files = [*root.glob("src/skypilot/**/*.py"), *root.glob("skypilot_*/skypilot_*/**/*.py"), *root.glob("bench/*.py")]
    direct = [str(f.relative_to(root)) for f in files if f.name != "progress.py"
              and re.search(r"^\s*(from tqdm\b|import tqdm\b)", f.read_text(encoding="utf-8"), re.M)]
    assert len(files) > 50 and direct == []
