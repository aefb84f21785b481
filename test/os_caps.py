"""What this process may ask of the OS, read from the kernel rather than guessed from the uid.

Root is not enough: a container's root (Docker's default capability set, a rootless runtime, a
CI sandbox) runs without CAP_SYS_NICE, and a test that raises a priority there fails on the
environment, not on the product."""

from __future__ import annotations

from pathlib import Path

CAP_SETUID, CAP_SYS_NICE = 7, 23  # linux/capability.h


def has_capability(bit: int) -> bool:
    """Whether ``bit`` is in this process's effective capability set (/proc/self/status CapEff);
    False where the kernel does not say."""
    try:
        lines = Path("/proc/self/status").read_text().splitlines()
    except OSError:
        return False
    for line in lines:
        if line.startswith("CapEff:"):
            return bool(int(line.split()[1], 16) >> bit & 1)
    return False


def can_raise_priority() -> bool:
    return has_capability(CAP_SYS_NICE)
