"""The coverage mission executive's states and their transition table (:class:`MissionMachine`).

The diagram is ``skypilot.executive``'s docstring; no ROS.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum

from skypilot.executive_goal import ErrorCode

log = logging.getLogger("skypilot.executive")


class ExecState(str, Enum):
    IDLE = "IDLE"
    TAKING_OFF = "TAKING_OFF"
    COVERING = "COVERING"
    LANDING = "LANDING"
    CANCELING = "CANCELING"
    DONE = "DONE"
    FAILED = "FAILED"


S = ExecState
TRANSITIONS: dict[ExecState, frozenset[ExecState]] = {
    S.IDLE: frozenset({S.TAKING_OFF, S.CANCELING, S.DONE, S.FAILED}),  # DONE: nothing left to cover
    S.TAKING_OFF: frozenset({S.COVERING, S.CANCELING, S.LANDING, S.FAILED}),
    S.COVERING: frozenset({S.LANDING, S.CANCELING, S.FAILED}),
    S.LANDING: frozenset({S.DONE, S.FAILED}),
    S.CANCELING: frozenset({S.DONE, S.FAILED}),
    S.DONE: frozenset(),
    S.FAILED: frozenset(),
}
AIRBORNE = frozenset({S.TAKING_OFF, S.COVERING})  # states where the vehicle was commanded up


class TransitionError(RuntimeError):
    """A state change the table does not allow (a bug in the sequence, never the vehicle's)."""



@dataclass
class MissionMachine:
    """The executive's state, changed only by :meth:`to` (which logs and checks the table)."""

    state: ExecState = S.IDLE
    error_code: ErrorCode = ErrorCode.NONE
    error_msg: str = ""
    history: list[tuple[ExecState, ExecState, str]] = field(default_factory=list)
    # told of every change (the node logs it as its own: a process may run several executives)
    listener: Callable[[str], None] | None = None

    def to(self, new: ExecState, reason: str) -> None:
        if new not in TRANSITIONS[self.state]:
            raise TransitionError(f"state {self.state.value} -> {new.value} is not allowed ({reason})")
        line = f"state {self.state.value} -> {new.value} ({reason})"
        if self.listener is not None:
            self.listener(line)
        else:
            log.info(line)
        self.history.append((self.state, new, reason))
        self.state = new

    def fail(self, code: ErrorCode, message: str) -> None:
        """Record the outcome and go to FAILED."""
        self.error_code, self.error_msg = code, message
        self.to(S.FAILED, f"{code.name}: {message}")

    @property
    def finished(self) -> bool:
        return not TRANSITIONS[self.state]

