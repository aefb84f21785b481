"""The flight process asks the OS to run it ahead of the machine's other work.

PX4 on external vision starts fusing the localizer's poses only when they come less than 200 ms
apart and stops after 400 ms without one (EKF2, ev_control.cpp 56-60); a companion computer
busy with other work delays the scan -> fix -> ODOMETRY chain past that, and PX4 loses its
position (docs/localization.md, "Priority"). So the flight process raises its own priority
before it starts a thread:

* ``nice:N``: N added to the nice value it was started at, as ``nice -n N`` does (the default
  ``nice:-10``, as px4_sitl.sh starts PX4). Where the kernel groups the CPU by session
  (autogroups, sched(7): Debian's and Ubuntu's default) a nice value counts only against the
  processes of its own session, and every other session gets an equal share whatever its
  processes' nice; so the process also starts a session of its own and gives that group the
  same nice value;
* ``rr:N``: SCHED_RR real-time priority 1..99, ahead of every normal process (PX4 SITL's too:
  for a companion whose autopilot runs on a board of its own);
* ``off``: not asked.

Linux keeps the priority per thread and a thread starts with its creator's: called first, it
covers every thread of the process (DDS's, the executors'). Raising it needs CAP_SYS_NICE (root
has it); without, the process runs as it was started and ``apply`` says so in one WARN line
with what to do, instead of failing the flight.
"""

from __future__ import annotations

import errno
import os
import time
from dataclasses import dataclass
from pathlib import Path

from skypilot.errors import RefusedInputError

DEFAULT_PRIORITY = "nice:-10"
AUTOGROUP_ENABLED = Path("/proc/sys/kernel/sched_autogroup_enabled")
# Without CAP_SYS_ADMIN the kernel takes one autogroup nice write per 100 ms machine-wide (EAGAIN else)
AUTOGROUP_TRIES, AUTOGROUP_RETRY_S = 5, 0.15
_HOW = ("needs CAP_SYS_NICE: run as root, give the interpreter the capability "
        "(sudo setcap cap_sys_nice+ep <python>), or start it from a systemd unit with "
        "AmbientCapabilities=CAP_SYS_NICE (or CPUWeight= / Nice=-10 / CPUSchedulingPolicy=rr)")


@dataclass(frozen=True)
class Priority:
    """What to ask for: ``policy`` off | nice | rr, ``level`` the nice step or RR priority."""

    policy: str
    level: int = 0

    @classmethod
    def parse(cls, text: str) -> Priority:
        """``off``, ``nice:N`` (-20..19) or ``rr:N`` (1..99); anything else is refused in one line."""
        policy, _, value = text.strip().partition(":")
        if policy == "off" and not value:
            return cls("off")
        bounds = {"nice": (-20, 19), "rr": (1, 99)}.get(policy)
        try:
            level: int | None = int(value)
        except ValueError:
            level = None
        if bounds is None or level is None or not bounds[0] <= level <= bounds[1]:
            raise RefusedInputError(f"flight priority {text!r}: expected off, nice:N (N -20..19) or rr:N (N 1..99)")
        return cls(policy, level)

    def describe(self) -> str:
        return {"off": "not raised", "nice": f"nice {self.level:+d}", "rr": f"SCHED_RR {self.level}"}[self.policy]


@dataclass(frozen=True)
class Outcome:
    """What the process runs at: ``granted`` False when the OS refused; ``line`` says it."""

    asked: Priority
    granted: bool
    line: str


def apply(priority: Priority) -> Outcome:
    """Set the calling thread's priority (and so that of the threads it starts after); with
    ``nice`` on a kernel with autogroups, in a session (and CPU group) of its own."""
    before = os.getpriority(os.PRIO_PROCESS, 0)
    group = ""
    try:
        if priority.policy == "nice":
            now = os.nice(priority.level)
            group = _own_autogroup(now)
        elif priority.policy == "rr":
            os.sched_setscheduler(0, os.SCHED_RR, os.sched_param(priority.level))
    except PermissionError:
        return Outcome(priority, False, f"WARN flight process: the OS refused {priority.describe()} ({_HOW}); "
                                        f"it runs at nice {before}, so on a busy machine its poses may reach PX4 "
                                        "late (--flight-priority off: not asked)")
    if priority.policy != "nice":
        return Outcome(priority, True, f"flight process: {priority.describe()}")
    return Outcome(priority, True, f"flight process: {priority.describe()} (nice {before} -> {now}{group})")


def _own_autogroup(nice: int) -> str:
    """A session of its own, whose CPU group runs at ``nice`` (autogroups on), else nothing."""
    try:
        enabled = AUTOGROUP_ENABLED.read_text().strip() == "1"
    except OSError:  # no such kernel feature: the thread's nice value is what counts
        enabled = False
    if not enabled:
        return ""
    if os.getsid(0) != os.getpid():
        os.setsid()
    for tries in range(1, AUTOGROUP_TRIES + 1):
        try:
            Path("/proc/self/autogroup").write_text(f"{nice}\n")
        except OSError as err:  # e.g. a container's kernel that shows no autogroup: the nice alone counts
            if err.errno == errno.EAGAIN and tries < AUTOGROUP_TRIES:
                time.sleep(AUTOGROUP_RETRY_S)  # another process set an autogroup's nice in the last 100 ms
                continue
            limit = f", {tries} tries {AUTOGROUP_RETRY_S} s apart" if err.errno == errno.EAGAIN else ""
            return f", no CPU group of its own ({err.strerror or err}{limit})"
        break
    retried = f" ({tries - 1} retries: the kernel's rate limit, EAGAIN)" if tries > 1 else ""
    return f", its own session's CPU group at nice {nice}{retried}"
