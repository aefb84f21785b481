"""Children that a test stops with Ctrl-C start with the signal state a shell gives a command."""

from __future__ import annotations

import signal


def default_sigint() -> None:
    """``preexec_fn``, in the child before exec: SIGINT at its default and unblocked. Twice in
    clean clones a child ran on 30 s after its SIGINT; the xdist worker's own signal state (a
    child inherits an ignored or blocked SIGINT) is the suspect, not root-caused; the parent's
    state at the spawn goes into the failure message."""
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def parent_signal_state() -> str:
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, set())
    return f"parent SIGINT {signal.getsignal(signal.SIGINT)!r}, blocked {blocked}"
