"""Ctrl-C (or a launcher's SIGTERM), to the demo's whole process group, in the middle of a
mission: mission_demo cancels the goal, the executive holds and lands the vehicle through the
flight process (which outlives the signal), and the demo exits 130. Before, rclpy's own SIGINT
handler shut the context down first: no cancel got through, "landing after an error failed
too", and the demo kept running with a dead graph (still running 170 s after the signal)."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.ros
REPO = Path(__file__).resolve().parents[2]


def _demo_until_covering(out: Path, priority: str) -> tuple[subprocess.Popen, list[str]]:
    proc = subprocess.Popen(
        ["install/skypilot_bringup/lib/skypilot_bringup/mission_demo", "--map", "config/maps/sample_field.yaml",
         "--start", "0,0", "--instruction", "cover the whole field", "--time-scale", "1", "--out", str(out),
         "--record", "none", "--flight-priority", priority],
        cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    lines: list[str] = []
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline and proc.poll() is None:
        line = proc.stdout.readline()
        lines.append(line)
        if re.search(r"state \w+ -> COVERING", line):
            return proc, lines
    proc.kill()
    raise AssertionError("the mission never started covering:\n" + "".join(lines[-30:]))


@pytest.mark.parametrize(("signum", "priority"), [
    (signal.SIGINT, "nice:0"),
    pytest.param(signal.SIGTERM, "nice:0", marks=pytest.mark.slow),
    # the flight process in the demo's process group (no session of its own): it ignores the SIGTERM
    pytest.param(signal.SIGTERM, "off", marks=pytest.mark.slow)])
def test_a_signal_to_the_group_mid_mission_lands_the_vehicle_and_the_demo_exits_130(tmp_path, signum, priority):
    """As a terminal's Ctrl-C or a launcher's SIGTERM reaches the whole process group: the flight
    process (radar, localizer, bridge) must outlive the landing the demo asks of it."""
    proc, lines = _demo_until_covering(tmp_path / "out", priority)
    try:
        os.killpg(proc.pid, signum)
        out, _ = proc.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        raise AssertionError("mission_demo still running 120 s after the signal:\n" + out[-3000:]) from None
    log = "".join(lines) + out
    assert proc.returncode == 130, log[-3000:]
    assert re.search(r"CANCELED canceled: held, then landed", log), log[-3000:]
    assert "landing after an error failed" not in log and "interrupted (Ctrl-C)" in log
