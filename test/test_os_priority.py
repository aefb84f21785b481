"""The flight process's priority (skypilot_bringup.os_priority): the option's forms, a raised
priority that covers every thread started after it (and, with autogroups, a CPU group of its
own), and one WARN naming CAP_SYS_NICE where the OS refuses."""

from __future__ import annotations

import multiprocessing
import os
import resource
import threading

import pytest
from os_caps import CAP_SETUID, can_raise_priority, has_capability
from skypilot_bringup.os_priority import AUTOGROUP_ENABLED, Outcome, Priority, apply

from skypilot.errors import RefusedInputError


@pytest.mark.parametrize(("text", "expected"), [
    ("off", Priority("off")), ("nice:-10", Priority("nice", -10)), ("nice:5", Priority("nice", 5)),
    ("rr:10", Priority("rr", 10)), (" rr:99 ", Priority("rr", 99))])
def test_the_forms_of_the_option(text, expected):
    assert Priority.parse(text) == expected


@pytest.mark.parametrize("text", ["", "nice", "nice:-21", "nice:x", "rr:0", "rr:100", "fifo:5", "off:3", "-10"])
def test_a_bad_form_is_refused_in_one_line_naming_it(text):
    with pytest.raises(RefusedInputError, match="flight priority .*expected off, nice:N") as err:
        Priority.parse(text)
    assert repr(text) in str(err.value) and "\n" not in str(err.value)


def _thread_nice(tid: int) -> int:
    with open(f"/proc/self/task/{tid}/stat") as f:
        return int(f.read().rsplit(")", 1)[1].split()[16])  # field 19: nice


def _raised(conn, text: str, uid: int | None) -> None:
    """In a child: (optionally) drop root, apply, start a thread, report what each thread runs at."""
    if uid is not None:
        os.setuid(uid)
    outcome = apply(Priority.parse(text))
    seen: list[int] = []
    t = threading.Thread(target=lambda: seen.append(_thread_nice(threading.get_native_id())))
    t.start()
    t.join()
    conn.send((outcome, _thread_nice(threading.get_native_id()), seen[0], os.getsid(0) == os.getpid(),
               _autogroup_nice()))


def _autogroup_nice() -> int | None:
    """The nice of this process's autogroup ("/autogroup-879 nice 0"); None where the kernel
    shows none (CI's kernel: the file reads empty)."""
    try:
        with open("/proc/self/autogroup") as f:
            words = f.read().split()
    except OSError:
        return None
    return int(words[-1]) if words and words[-1].lstrip("-").isdigit() else None


def _run(text: str, uid: int | None = None) -> tuple[Outcome, int, int, bool, int | None]:
    ctx = multiprocessing.get_context("spawn")
    ours, theirs = ctx.Pipe()
    child = ctx.Process(target=_raised, args=(theirs, text, uid))
    child.start()
    assert ours.poll(60.0), "the child did not answer"
    result = ours.recv()
    child.join(10.0)
    return result


needs_cap_sys_nice = pytest.mark.skipif(not can_raise_priority(), reason="raising a priority needs CAP_SYS_NICE, which this "
                                "process lacks (a container's root may: Docker's default capabilities)")


def _refused_uid() -> int | None:
    """A uid whose raise the OS refuses: nobody's where this process may raise one and drop to it,
    None (stay) where it already may not; skip where neither holds."""
    if not can_raise_priority():
        if resource.getrlimit(resource.RLIMIT_NICE)[0] or resource.getrlimit(resource.RLIMIT_RTPRIO)[0]:
            pytest.skip("RLIMIT_NICE / RLIMIT_RTPRIO let this user raise its priority without CAP_SYS_NICE")
        return None
    if not has_capability(CAP_SETUID):
        pytest.skip("cannot drop to an unprivileged uid (no CAP_SETUID) to be refused")
    return 65534  # nobody: no CAP_SYS_NICE


@needs_cap_sys_nice
def test_a_raised_nice_covers_the_threads_started_after_it_and_its_own_cpu_group():
    start = os.getpriority(os.PRIO_PROCESS, 0)
    outcome, main_nice, thread_nice, leader, group_nice = _run("nice:-10")
    want = max(-20, start - 10)
    assert outcome.granted and main_nice == want and thread_nice == want, outcome.line
    assert f"nice {start} -> {want}" in outcome.line
    if AUTOGROUP_ENABLED.exists() and AUTOGROUP_ENABLED.read_text().strip() == "1":
        # a nice value counts only inside its session's group: a session and group of its own
        assert leader and group_nice == want, outcome.line
        assert f"CPU group at nice {want}" in outcome.line


def test_off_asks_nothing():
    start = os.getpriority(os.PRIO_PROCESS, 0)
    outcome, main_nice, thread_nice, leader, _group = _run("off")
    assert outcome.granted and main_nice == thread_nice == start and not leader


def test_where_the_os_refuses_one_warn_names_cap_sys_nice_and_the_flight_goes_on():
    start = os.getpriority(os.PRIO_PROCESS, 0)
    uid = _refused_uid()
    outcome, main_nice, thread_nice, _leader, _group = _run("nice:-10", uid=uid)
    assert not outcome.granted and main_nice == thread_nice == start
    assert outcome.line.startswith("WARN flight process: the OS refused nice -10 (needs CAP_SYS_NICE")
    assert "Nice=-10" in outcome.line and "--flight-priority off" in outcome.line and "\n" not in outcome.line
    outcome, *_ = _run("rr:10", uid=uid)
    assert not outcome.granted and "refused SCHED_RR 10" in outcome.line
