"""`skypilot sim vehicle` stopped by Ctrl-C (SIGINT: a terminal, or launch stopping its graph)
exits 0, as its docstring says; launch reports any other status as a process that died."""

from __future__ import annotations

import signal
import subprocess
import sys

import pytest
from child_signals import default_sigint, parent_signal_state


def test_ctrl_c_stops_the_sim_vehicle_with_status_0():
    cmd = [sys.executable, "-m", "skypilot.cli", "sim", "vehicle", "--url", "udpin:127.0.0.1:0", "--startup", "0"]
    state = parent_signal_state()
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          preexec_fn=default_sigint) as p:
        assert p.stdout is not None
        seen = []
        for line in p.stdout:  # "sim vehicle 1/1 on ..." is printed once the vehicle runs
            seen.append(line)
            if line.startswith("sim vehicle 1/1 on udpin:127.0.0.1:0"):
                break
        else:
            pytest.fail(f"the vehicle never ran (exit {p.wait()}): {''.join(seen)}{p.stderr.read()}")
        p.send_signal(signal.SIGINT)
        try:
            _, err = p.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            p.kill()
            pytest.fail(f"SIGINT not acted on in 30 s ({state})")
    assert p.returncode == 0, err
    assert "Traceback" not in err
