"""os_priority: the kernel's rate limit on /proc/self/autogroup (EAGAIN) is retried, then said.

Without CAP_SYS_ADMIN the kernel lets a process set an autogroup's nice once per 100 ms machine-wide
(proc_sched_autogroup_set_nice: -EAGAIN), so a flight process given only CAP_SYS_NICE can meet EAGAIN
when any other process wrote an autogroup just before. The write is made to fail here (monkeypatch);
the session calls are stubbed so the test process keeps its own session."""

from __future__ import annotations

import errno
import os
import time
from pathlib import Path

import pytest
from skypilot_bringup import os_priority

SELF = Path("/proc/self/autogroup")


@pytest.fixture
def autogroup(monkeypatch, tmp_path):
    """Autogroups on, this process already its session's leader; returns the writes seen and
    sets how many of them fail with ``fail_errno``."""
    enabled = tmp_path / "sched_autogroup_enabled"
    enabled.write_text("1\n")
    monkeypatch.setattr(os_priority, "AUTOGROUP_ENABLED", enabled)
    monkeypatch.setattr(os_priority.os, "getsid", lambda _pid: os.getpid())
    waits: list[float] = []
    monkeypatch.setattr(time, "sleep", waits.append)
    state = {"fail": 0, "errno": errno.EAGAIN, "writes": [], "waits": waits}
    real = Path.write_text

    def write_text(self, data, *args, **kwargs):
        if self != SELF:
            return real(self, data, *args, **kwargs)
        state["writes"].append(data)
        if len(state["writes"]) <= state["fail"]:
            raise OSError(state["errno"], os.strerror(state["errno"]))
        return len(data)

    monkeypatch.setattr(Path, "write_text", write_text)
    return state


def test_a_rate_limited_write_is_retried_and_keeps_the_group(autogroup):
    autogroup["fail"] = 2
    said = os_priority._own_autogroup(-10)
    assert autogroup["writes"] == ["-10\n"] * 3
    assert all(0.1 <= w <= 0.2 for w in autogroup["waits"]) and len(autogroup["waits"]) == 2
    assert said.startswith(", its own session's CPU group at nice -10") and "2 retries" in said, said


def test_a_write_rate_limited_every_time_is_said_with_the_tries(autogroup):
    autogroup["fail"] = 100
    said = os_priority._own_autogroup(-10)
    assert 3 <= len(autogroup["writes"]) <= 10
    assert "no CPU group of its own" in said and os.strerror(errno.EAGAIN) in said
    assert f"{len(autogroup['writes'])} tries" in said, said


def test_other_errors_are_not_retried(autogroup):
    autogroup["fail"], autogroup["errno"] = 100, errno.EACCES
    said = os_priority._own_autogroup(-10)
    assert len(autogroup["writes"]) == 1 and not autogroup["waits"]
    assert "no CPU group of its own" in said and os.strerror(errno.EACCES) in said
