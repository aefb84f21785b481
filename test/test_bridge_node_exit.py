"""Ctrl-C while the mavlink_bridge node is still retrying configure (no autopilot answers) ends it
cleanly: exit 0, no Python traceback, no rcl complaint about a dead context (issue 21).

rclpy's SIGINT handler shuts the context down before ``destroy_node`` tells the autostart thread
to stop, so the configure in progress used to fail publishing its transition on the dead context
("Exception in thread bridge-autostart ... RCLError: ... publisher's context is invalid")."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from child_signals import default_sigint, parent_signal_state

pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")

pytestmark = pytest.mark.ros
REPO = Path(__file__).resolve().parents[1]
EXE = REPO / "install" / "skypilot_bridge" / "lib" / "skypilot_bridge" / "mavlink_bridge"


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_lines(path: Path, text: str, count: int, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if path.exists() and path.read_text(errors="replace").count(text) >= count:
            return True
        time.sleep(0.05)
    return False


@pytest.mark.parametrize("after", ["configure failed", "link open"])
def test_ctrl_c_during_configure_retries_exits_cleanly(tmp_path, after):
    """SIGINT right after a failed configure (the retry's 1 s pause) and right after a new link
    opened (inside the next configure's wait): both end quietly."""
    if not EXE.exists():
        pytest.skip(f"{EXE} is not built (make setup)")
    log = tmp_path / "bridge.log"
    with log.open("w") as out:
        state = parent_signal_state()
        proc = subprocess.Popen(
            [sys.executable, str(EXE), "--ros-args", "-p", f"url:=udpin:127.0.0.1:{_free_udp_port()}",
             "-p", "configure_timeout_s:=1.0"],
            env=dict(os.environ), stdout=out, stderr=subprocess.STDOUT, preexec_fn=default_sigint)
    try:
        # two configures have failed: the autostart thread is retrying
        assert _wait_for_lines(log, "configure failed", 2, 60.0), log.read_text()
        assert _wait_for_lines(log, after, 3 if after == "link open" else 2, 30.0), log.read_text()
        proc.send_signal(signal.SIGINT)
        try:
            rc = proc.wait(timeout=30.0)
        except subprocess.TimeoutExpired:
            pytest.fail(f"SIGINT not acted on in 30 s ({state}): {log.read_text(errors='replace')[-2000:]}")
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)
    text = log.read_text(errors="replace")
    assert rc == 0, text
    assert "Traceback" not in text and "RCLError" not in text, text
    assert "context is invalid" not in text, text
