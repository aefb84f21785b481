"""The lock-on rule: which sender on a MAVLink link is taken for the autopilot (link.py).

A HEARTBEAT alone proves nothing (anyone can send one). A sender becomes the autopilot when,
from one source address and sysid/compid, it has sent a HEARTBEAT of an autopilot (not
MAV_AUTOPILOT_INVALID, and from ``target_system`` / ``target_component`` when those are
configured) and at least ``lock_telemetry_messages`` of the telemetry an autopilot streams
(ATTITUDE, LOCAL_POSITION_NED, SYS_STATUS, HOME_POSITION, ...), of at least two kinds, within
``lock_window_s``; PX4 streams those at 1-100 Hz on every link. That rule is easy to forge, so
the link uses it once: for the first lock (after a loss only the address it had is taken back,
link.py). Only frames whose MAVLink sequence number advances (by 1, or a few more after losses)
count: replayed or pre-recorded frames, the usual flood, repeat or jump back.

This module keeps the senders heard before lock-on and says which one passes; the link does
the locking (its target ids, address and peer), the refusals and the logging."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from .codec import MAVLinkMessage
from .px4 import MAV_AUTOPILOT_INVALID

# what an autopilot streams on its own (PX4: every MAVLink instance, 1-100 Hz); one of these
# together with a HEARTBEAT is what a lone spoofed HEARTBEAT lacks
AUTOPILOT_TELEMETRY = frozenset({
    "ATTITUDE", "ATTITUDE_QUATERNION", "LOCAL_POSITION_NED", "GLOBAL_POSITION_INT",
    "SYS_STATUS", "HOME_POSITION", "EXTENDED_SYS_STATE", "ALTITUDE", "VFR_HUD", "GPS_RAW_INT",
    "BATTERY_STATUS", "ESTIMATOR_STATUS", "HIGHRES_IMU", "SCALED_IMU", "ODOMETRY"})

MAX_CANDIDATES = 64  # a flood of made-up senders: the oldest is forgotten past this many


@dataclass
class Candidate:
    """A sender heard before lock-on: one source address and sysid/compid."""

    source: tuple[str, int] | None
    sysid: int
    compid: int
    heartbeat_at: float | None = None
    autopilot: int = -1
    heartbeat: object = None
    telemetry: deque = field(default_factory=lambda: deque(maxlen=256))  # (time, type)
    last_seq: int | None = None

    def in_sequence(self, seq: int) -> bool | None:
        """True: ``seq`` follows the last one (up to 31 frames lost); None: a duplicate or a
        slightly late (reordered) frame, neither here nor there; False: a jump, the run restarts."""
        if self.last_seq is None:
            self.last_seq = seq
            return True
        delta = (seq - self.last_seq) % 256
        if 1 <= delta <= 32:
            self.last_seq = seq
            return True
        if delta == 0 or delta >= 224:
            return None
        self.last_seq = seq
        return False

    def describe(self) -> str:
        where = f" at {self.source[0]}:{self.source[1]}" if self.source else ""
        hb = "HEARTBEAT" if self.heartbeat_at is not None else "no HEARTBEAT"
        if self.heartbeat_at is not None and self.autopilot == MAV_AUTOPILOT_INVALID:
            hb = "HEARTBEAT of a non-autopilot"
        return f"sysid {self.sysid} compid {self.compid}{where} ({hb}, {len(self.telemetry)} telemetry)"


class LockOnRule:
    """The senders heard while the link is not connected, and the rule one must pass. Called
    on the link's thread only; ``heard()`` may be asked from others."""

    def __init__(self, telemetry_messages: int, window_s: float) -> None:
        self.telemetry_messages = telemetry_messages
        self.window_s = window_s
        self.candidates: dict[tuple, Candidate] = {}

    def judge(self, msg: MAVLinkMessage, source: tuple[str, int] | None,
              want: tuple[int, int], now: float) -> Candidate | None:
        """Book one frame; the sender when it now passes the rule, else None. ``want``: the
        sysid / compid a sender must have (0: any)."""
        src_sys, src_comp = msg.get_srcSystem(), msg.get_srcComponent()
        want_sys, want_comp = want
        if (want_sys and src_sys != want_sys) or (want_comp and src_comp != want_comp):
            return None
        key = (source, src_sys, src_comp)
        cand = self.candidates.get(key)
        if cand is None:
            if len(self.candidates) >= MAX_CANDIDATES:
                self.candidates.pop(next(iter(self.candidates)))
            cand = self.candidates[key] = Candidate(source, src_sys, src_comp)
        mtype = msg.get_type()
        order = cand.in_sequence(msg.get_seq())
        if order is False:  # not a stream: start counting again
            cand.telemetry.clear()
        if mtype == "HEARTBEAT":
            if order is not None:
                cand.heartbeat_at, cand.autopilot, cand.heartbeat = now, msg.autopilot, msg
        elif mtype in AUTOPILOT_TELEMETRY and order:
            cand.telemetry.append((now, mtype))
        return cand if self._passes(cand, now) else None

    def _passes(self, cand: Candidate, now: float) -> bool:
        window = self.window_s
        while cand.telemetry and now - cand.telemetry[0][0] > window:
            cand.telemetry.popleft()
        need = self.telemetry_messages
        return not (cand.heartbeat_at is None or now - cand.heartbeat_at > window
                    or cand.autopilot == MAV_AUTOPILOT_INVALID or len(cand.telemetry) < need
                    or (need > 1 and len({t for _, t in cand.telemetry}) < 2))

    def others(self, cand: Candidate) -> list[str]:
        """Everyone heard but ``cand``, described (the lock's log line names them)."""
        return [c.describe() for c in self.candidates.values() if c is not cand]

    def heard(self) -> list[str]:
        """Who was heard and not (yet) taken as the autopilot: for "no autopilot" messages."""
        try:
            return [c.describe() for c in list(self.candidates.values())]
        except RuntimeError:  # changed under us by the link thread: ask again
            return [c.describe() for c in list(self.candidates.values())]

    def clear(self) -> None:
        self.candidates.clear()
