"""`make setup` is stamp-driven: once it ran, it has nothing left to do."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.skipif(shutil.which("make") is None, reason="needs GNU make")
@pytest.mark.skipif(os.environ.get("SKYPILOT_MAKE_TEST") != "1",
                    reason="meaningful under `make test`, which runs setup first")
def test_setup_is_up_to_date_after_it_ran():
    # `make test` runs setup first, so here every stamp must be newer than its inputs:
    # `make -q` exits 0 when nothing would be rebuilt, 1 when something would.
    result = subprocess.run(["make", "-q", "setup"], cwd=REPO, capture_output=True, text=True, timeout=60)
    plan = subprocess.run(["make", "-n", "setup"], cwd=REPO, capture_output=True, text=True, timeout=60).stdout
    assert result.returncode == 0, f"make setup would redo work:\n{plan}"


def test_ci_runs_make_test_and_nothing_else():
    lines = [ln.strip() for ln in (REPO / ".ci" / "run").read_text().splitlines()]
    commands = [ln for ln in lines if ln and not ln.startswith("#") and not ln.startswith("set ") and not ln.startswith("cd ")]
    assert commands == ["make test"]
