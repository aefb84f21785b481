"""The vehicle bridge's state machine: one ``BridgeState`` at a time, a table of the allowed
transitions, and one method (``BridgeStateMachine.to``) that changes state.

The states answer two questions at once, so no flag can contradict another: does the bridge
hold the vehicle (``HOLDS``: the status reports ``holding``), and does the next accepted plan
fly at once (``FLIES_NEXT_PLAN``: ``start()`` was called and nothing has stopped it since).
``LINK_LOST`` answers neither by itself: it remembers the state the bridge resumes when the
link returns (``resume``), and a command given while the link is down (hold, clear, ...)
changes that state instead of leaving ``LINK_LOST``, so the return of the link is always
seen as one (the vehicle is told to hold again if the resumed state holds).
"""

from __future__ import annotations

import logging
import threading
from dataclasses import dataclass
from enum import Enum

log = logging.getLogger("skypilot.mavlink.bridge")


class BridgeState(Enum):
    STARTING = "starting"            # the link has never been up
    IDLE = "idle"                    # connected; nothing flying, nothing held by us
    FLYING = "flying"                # flying accepted plans; the next plan flies as it arrives
    AWAITING_PLAN = "awaiting_plan"  # offboard plan complete: holding, the next plan flies
    REPLAN_HOLD = "replan_hold"      # a plan was refused at the vehicle's cell: holding, replan
    HOLDING = "holding"              # held by an operator's hold or a refused start
    LANDING = "landing"              # told to land
    RETURNING = "returning"          # told to return to launch
    BREACH = "breach"                # geofence breach: held (then landed if it lasts)
    FAILSAFE = "failsafe"            # PX4 left OFFBOARD on its own while we flew: held
    STALLED = "stalled"              # the progress watchdog fired: held (then its policy)
    LINK_LOST = "link_lost"          # no link; ``resume`` is where the bridge goes back to


S = BridgeState
HOLDS = frozenset({S.AWAITING_PLAN, S.REPLAN_HOLD, S.HOLDING, S.LANDING, S.RETURNING, S.BREACH,
                   S.FAILSAFE, S.STALLED})
FLIES_NEXT_PLAN = frozenset({S.FLYING, S.AWAITING_PLAN, S.REPLAN_HOLD})
# the operator's stop commands, a breach and a lost link end anything that flies or holds
_STOPS = frozenset({S.HOLDING, S.LANDING, S.RETURNING, S.BREACH, S.LINK_LOST})
_AIRBORNE = frozenset({S.IDLE, S.FLYING, S.AWAITING_PLAN, S.REPLAN_HOLD, S.HOLDING, S.LANDING,
                       S.RETURNING, S.BREACH, S.FAILSAFE, S.STALLED})

# state -> the states it may go to (a transition to the state itself is always allowed: a
# second hold, a breach that turns from hold into land)
TRANSITIONS: dict[BridgeState, frozenset[BridgeState]] = {
    S.STARTING: frozenset({S.IDLE, S.HOLDING, S.LANDING, S.RETURNING, S.LINK_LOST}),
    S.IDLE: _STOPS | {S.FLYING, S.REPLAN_HOLD, S.FAILSAFE},
    S.FLYING: _STOPS | {S.IDLE, S.AWAITING_PLAN, S.REPLAN_HOLD, S.FAILSAFE, S.STALLED},
    S.AWAITING_PLAN: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD, S.FAILSAFE, S.STALLED},
    S.REPLAN_HOLD: _STOPS | {S.IDLE, S.FLYING, S.AWAITING_PLAN, S.FAILSAFE, S.STALLED},
    S.HOLDING: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD, S.FAILSAFE},
    S.LANDING: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD, S.FAILSAFE},
    S.RETURNING: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD, S.FAILSAFE},
    # a breach is left only by a command (start, hold, land, RTL) or a lost link; PX4 leaving
    # OFFBOARD then is the breach's own mode change
    S.BREACH: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD},
    S.FAILSAFE: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD},
    # a stall is left by its policy (land, RTL, a replan from where it is) or a command
    S.STALLED: _STOPS | {S.IDLE, S.FLYING, S.REPLAN_HOLD},
    # back to where it was (or to what a command while it was down asked for)
    S.LINK_LOST: _AIRBORNE,
}


@dataclass(frozen=True)
class Transition:
    old: BridgeState
    new: BridgeState
    reason: str
    resume: BridgeState | None = None  # with new == LINK_LOST: where the link's return leads


class BridgeStateMachine:
    """The bridge's state, thread-safe (the link thread, the fly thread and commands all
    change it); ``history`` keeps the last transitions for tests and diagnostics."""

    def __init__(self, history: int = 64) -> None:
        self._lock = threading.Lock()
        self._state = S.STARTING
        self._resume: BridgeState | None = None
        self.reason = ""
        self.history: list[Transition] = []
        self._keep = history

    @property
    def state(self) -> BridgeState:
        return self._state

    @property
    def resume(self) -> BridgeState | None:
        """While ``LINK_LOST``: the state the return of the link leads to."""
        return self._resume

    @property
    def effective(self) -> BridgeState:
        """The state that decides what the bridge does: ``resume`` while the link is lost."""
        with self._lock:
            return self._effective()

    def _effective(self) -> BridgeState:
        if self._state is S.LINK_LOST and self._resume is not None:
            return self._resume
        return self._state

    @property
    def holding(self) -> bool:
        return self.effective in HOLDS

    @property
    def flies_next_plan(self) -> bool:
        return self.effective in FLIES_NEXT_PLAN

    @staticmethod
    def allowed(old: BridgeState, new: BridgeState) -> bool:
        return new is old or new in TRANSITIONS[old]

    def to(self, new: BridgeState, reason: str, *, link_up: bool = False,
           resume: BridgeState | None = None) -> bool:
        """The one place the state changes. Logs "state A -> B (reason)" and returns True, or
        logs the refusal and returns False (the state stays) for a transition not in the table.

        While ``LINK_LOST``, a command's ``new`` state becomes the state to resume (checked
        against the table from the old one) and the bridge stays ``LINK_LOST``; ``link_up``
        says this is the return of the link, which leaves it. Entering ``LINK_LOST`` takes
        ``resume`` (default: the state it leaves)."""
        with self._lock:
            old = self._state
            if old is S.LINK_LOST and new is not S.LINK_LOST and not link_up:
                was = self._effective()
                if not self.allowed(was, new):
                    return self._refuse(old, new, reason, f"resume {was.value}")
                self._resume = new
                self._record(Transition(old, old, reason, new))
                log.info("state %s -> %s (%s; resumes %s)", old.value, old.value, reason, new.value)
                return True
            if not self.allowed(old, new):
                return self._refuse(old, new, reason, "")
            if new is S.LINK_LOST:
                if old is not S.LINK_LOST:
                    self._resume = resume if resume is not None else old
                elif resume is not None:
                    self._resume = resume
            else:
                self._resume = None
            self._state, self.reason = new, reason
            self._record(Transition(old, new, reason, self._resume))
        if new is not old:
            log.info("state %s -> %s (%s)", old.value, new.value, reason)
        return True

    def _refuse(self, old: BridgeState, new: BridgeState, reason: str, note: str) -> bool:
        log.warning("state %s -> %s refused: not an allowed transition%s (%s)", old.value,
                    new.value, f" ({note})" if note else "", reason)
        return False

    def _record(self, t: Transition) -> None:
        self.history.append(t)
        del self.history[:-self._keep]


def settle(holding: bool, flies_next_plan: bool) -> BridgeState:
    """The plain state for a pair of answers (a stop command's own states aside)."""
    if flies_next_plan:
        return S.AWAITING_PLAN if holding else S.FLYING
    return S.HOLDING if holding else S.IDLE
