"""The bridge's own hold-and-resume in mission mode, as commanded and as PX4 reports it.

The leg guard and the short-stop resume (``bridge_watch``) hold the vehicle (AUTO.LOITER) and
then hand PX4 AUTO.MISSION again. During that hold the mission item is still the target the
progress watchdog measures against: a hold that brings the vehicle no closer is no progress.
PX4 reports its mode in its HEARTBEAT at 1 Hz only (PX4 9ececfd), so the hold shows up to 1 s
after PX4 accepted the resume (the PX4 tier at 39cf21c). Whether a reported AUTO.LOITER is the
bridge's own hold is therefore a state of what the bridge asked for and what PX4 has reported
since, not a time:

* ``NONE``: no hold of the bridge's own; a reported AUTO.LOITER is PX4's (or an operator's);
* ``HOLDING``: the bridge asked for AUTO.LOITER and has not (yet, or successfully) resumed:
  a reported AUTO.LOITER is its own hold, however long it lasts (a resume PX4 refused leaves
  the vehicle in the bridge's hold: the watchdog then sees the stall);
* ``RESUMING``: PX4 accepted AUTO.MISSION, or its answer was lost (NO_ACK: it may have taken
  it); until a HEARTBEAT reports AUTO.MISSION the AUTO.LOITER it still reports is the bridge's
  hold (or PX4 never took the resume: still no progress, still a stall at the watchdog's time);
* a reported AUTO.MISSION after the resume, or after the hold was reported (PX4 left the hold for
  the mission, whoever asked), or any mode but AUTO.LOITER / AUTO.MISSION (PX4 landing,
  returning, a pilot's mode), ends it: ``NONE``. Before the hold is reported, AUTO.MISSION is a
  report from before it.

Pure logic; thread-safe (the link thread reports modes, the bridge's pool commands them, the
watchdog reads).
"""

from __future__ import annotations

import threading
from enum import Enum

from .px4 import mode_name

HOLD_MODE, RESUME_MODE = "AUTO.LOITER", "AUTO.MISSION"


class OwnHoldPhase(Enum):
    NONE = "none"
    HOLDING = "holding"
    RESUMING = "resuming"


class OwnHold:
    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._phase = OwnHoldPhase.NONE
        self._hold_seen = False  # AUTO.LOITER reported since hold_asked

    @property
    def phase(self) -> OwnHoldPhase:
        return self._phase

    def hold_asked(self) -> None:
        """The bridge is about to command its own hold (AUTO.LOITER)."""
        with self._lock:
            self._phase, self._hold_seen = OwnHoldPhase.HOLDING, False

    def resume_accepted(self) -> None:
        """PX4 accepted the bridge's AUTO.MISSION after its hold (or no answer came: it may have)."""
        with self._lock:
            if self._phase is OwnHoldPhase.HOLDING:
                self._phase = OwnHoldPhase.RESUMING

    def reset(self) -> None:
        """The hold is no longer the bridge's to resume (a stop came, the flight ended)."""
        with self._lock:
            self._phase = OwnHoldPhase.NONE

    def reported(self, mode: str) -> None:
        """PX4's HEARTBEAT reports ``mode`` (its name, ``px4.mode_name``)."""
        with self._lock:
            if self._phase is OwnHoldPhase.NONE:
                return
            if mode not in (HOLD_MODE, RESUME_MODE):
                self._phase = OwnHoldPhase.NONE  # PX4 (or someone) chose a mode of its own
            elif mode == HOLD_MODE:
                self._hold_seen = True
            elif self._phase is OwnHoldPhase.RESUMING or self._hold_seen:
                self._phase = OwnHoldPhase.NONE  # the resume confirmed, or the hold left for the mission
            # AUTO.MISSION while HOLDING and the hold not yet reported: a report from before it

    def on_message(self, msg) -> None:
        """A link handler (the link thread): every HEARTBEAT's mode is a report."""
        if msg.get_type() == "HEARTBEAT":
            self.reported(mode_name(msg.custom_mode))

    def holds(self, mode: str) -> bool:
        """Is the vehicle, reported in ``mode``, in the bridge's own hold (its item still the
        target)?"""
        return mode == HOLD_MODE and self._phase is not OwnHoldPhase.NONE
