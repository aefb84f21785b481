"""A stop's mode (hold, land, RTL) asked for until PX4 answers or shows it has taken it.

``CommandClient.command_long`` re-sends a command whose COMMAND_ACK does not come (4 attempts,
1.5 s each) and then gives up with NO_ACK. For a stop that is not the end: an ACK lost on the way
(a lossy radio, a companion too busy to read its socket) leaves PX4 landing while the bridge says
"land: NO_ACK"; a command lost on the way leaves PX4 where it was. PX4 reports its mode in every
HEARTBEAT (1 Hz), so after a NO_ACK the bridge looks (one HEARTBEAT period and a bit): the mode
reported is the one asked for (for a land also: PX4 says it is landing or down) -> the stop is
confirmed; not -> it asks again, a bounded number of rounds. An answer (ACCEPTED or a refusal)
ends it at once, and so does a command never sent (the link closed: attempts 0) or a link lost.

Pure logic on the caller's clock and callbacks.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from .commands import CommandResult

NO_ACK = -1
CONFIRM_S = 1.3   # PX4's HEARTBEAT period (1 s) and some slack: the mode taken shows by then
ROUNDS = 2        # set_mode calls at most (each one 1 + retries attempts)


@dataclass(frozen=True)
class ModeAnswer:
    result: CommandResult  # the last command's answer
    confirmed: bool        # no ACK, but PX4 reports the mode asked for
    rounds: int            # set_mode calls made

    @property
    def ok(self) -> bool:
        return self.result.ok or self.confirmed

    def describe(self, mode: str, reported: str) -> str:
        """The outcome in words (``reported``: the mode PX4 reports now)."""
        r = self.result
        if r.ok:
            return "ACCEPTED" if self.rounds == 1 else f"ACCEPTED (round {self.rounds})"
        if self.confirmed:
            return f"no ACK, but PX4 reports {reported}: taken (round {self.rounds})"
        if r.result == NO_ACK and r.attempts == 0:
            return "NO_ACK: not sent (the link is closed)"
        if r.result == NO_ACK:
            return (f"NO_ACK after {self.rounds} round(s) of {r.attempts} attempt(s); PX4 still "
                    f"reports {reported or 'no mode'}, not {mode}")
        return r.result_name


def set_mode_confirmed(send: Callable[[], CommandResult], taken: Callable[[], bool],
                       link_up: Callable[[], bool], rounds: int = ROUNDS,
                       confirm_s: float = CONFIRM_S, clock: Callable[[], float] = time.monotonic,
                       sleep: Callable[[float], None] = time.sleep) -> ModeAnswer:
    """``send()`` the mode command until it is answered, or ``taken()`` says PX4 reports it
    after a NO_ACK (polled ``confirm_s``), at most ``rounds`` times; see the module docstring."""
    if rounds < 1:
        raise ValueError(f"rounds must be at least 1, got {rounds}")
    n = 0
    while True:
        res = send()
        n += 1
        if res.result != NO_ACK or res.attempts == 0 or not link_up():
            return ModeAnswer(res, False, n)
        if _shows(taken, link_up, confirm_s, clock, sleep):
            return ModeAnswer(res, True, n)
        if n >= rounds:
            return ModeAnswer(res, False, n)


def _shows(taken: Callable[[], bool], link_up: Callable[[], bool], confirm_s: float,
           clock: Callable[[], float], sleep: Callable[[float], None]) -> bool:
    """Does ``taken()`` come true within ``confirm_s`` (while the link is up)?"""
    deadline = clock() + confirm_s
    while not taken():
        if clock() >= deadline or not link_up():
            return False
        sleep(0.05)
    return True
