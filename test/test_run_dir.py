"""skypilot.run_dir: a second program running at once gets its own output folder."""

from __future__ import annotations

import subprocess
import sys

from skypilot import run_dir


def test_a_folder_held_by_a_live_run_is_not_shared_and_is_free_again_after(tmp_path):
    out = tmp_path / "demo"
    holder = subprocess.Popen([sys.executable, "-c", "import sys, pathlib; from skypilot import run_dir; "
                               f"print(run_dir.claim(pathlib.Path({str(out)!r})), flush=True); sys.stdin.read()"],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == str(out)
        assert run_dir.claim(out) == tmp_path / "demo-2"  # the live run keeps its folder
        assert run_dir.claim(out) == tmp_path / "demo-3"  # this process holds demo-2 now
    finally:
        holder.stdin.close()
        holder.wait(timeout=10)
    other = tmp_path / "other"
    proc = subprocess.run([sys.executable, "-c", "import pathlib; from skypilot import run_dir; "
                           f"print(run_dir.claim(pathlib.Path({str(other)!r})))"], capture_output=True, text=True)
    assert proc.stdout.strip() == str(other)
    assert run_dir.claim(other) == other  # the run that held it ended: its folder is free
