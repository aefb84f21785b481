"""Fault injection on the simulated vehicle's link: drop, duplicate, reorder, delay, cut.

It wraps a transport and works per datagram (one MAVLink frame each from the sim), so "20 %
drop in each direction" means what it says. Protocol-level faults (NACKs) live in
``FaultConfig`` too and are applied by the vehicle. All randomness comes from one seeded RNG.
"""

from __future__ import annotations

import heapq
import random
import threading
import time
from dataclasses import dataclass, field

from skypilot.mavlink.transport import Transport
from skypilot.validation import check_number


@dataclass
class FaultConfig:
    drop_in: float = 0.0        # probability a datagram to the vehicle is lost
    drop_out: float = 0.0       # probability a datagram from the vehicle is lost
    duplicate: float = 0.0      # probability an outgoing datagram is sent twice
    reorder: float = 0.0        # probability an outgoing datagram is held and sent after the next
    delay_s: float = 0.0        # latency added to every outgoing datagram
    link_cut: bool = False      # nothing in, nothing out
    mission_nack: int | None = None   # answer the next upload's MISSION_COUNT with this result
    command_nack: dict[int, int] = field(default_factory=dict)          # command -> MAV_RESULT
    command_in_progress_s: dict[int, float] = field(default_factory=dict)  # command -> seconds
    # a mode change asked for (DO_SET_MODE) answered with this MAV_RESULT, per PX4 mode name
    # ("AUTO.MISSION": PX4 refusing a resume), the mode unchanged
    mode_nack: dict[str, int] = field(default_factory=dict)
    # command -> how many of its next COMMAND_ACKs are lost on the way (the command is carried
    # out): a lossy link, or PX4 too busy to answer (the bridge must confirm by what PX4 reports)
    ack_drop: dict[int, int] = field(default_factory=dict)
    # command -> how many of its next COMMAND_LONGs are lost on the way in (neither carried out
    # nor answered: the sender's retries meet silence)
    command_drop: dict[int, int] = field(default_factory=dict)
    preflight_fail: str = ""    # non-empty: arming denied with this reason
    # OFFBOARD and AUTO.MISSION: the vehicle stops this far short of the setpoint or item it
    # approaches, as PX4 did with its velocity estimate biased after a hard stop (0.4-0.9 m
    # short for > 8 s on SIH; in a mission it then never accepts the item)
    hold_short_m: float = 0.0
    seed: int = 0

    def validate(self) -> None:
        for name in ("drop_in", "drop_out", "duplicate", "reorder"):
            check_number(name, getattr(self, name), 0.0, 1.0)  # a probability
        check_number("delay_s", self.delay_s, 0.0, 60.0)
        check_number("hold_short_m", self.hold_short_m, 0.0, 100.0)


@dataclass
class FaultCounters:
    dropped_in: int = 0
    dropped_out: int = 0
    duplicated: int = 0
    reordered: int = 0
    cut_in: int = 0
    cut_out: int = 0


class FaultyTransport:
    """A transport with faults applied; call ``poll()`` often to release delayed datagrams."""

    def __init__(self, inner: Transport, faults: FaultConfig) -> None:
        self.inner = inner
        self.faults = faults
        self.counters = FaultCounters()
        self._rng = random.Random(faults.seed)
        self._held: tuple[bytes, object] | None = None
        self._delayed: list[tuple[float, int, bytes, object]] = []
        self._n = 0
        self._lock = threading.Lock()

    @property
    def local_address(self) -> tuple[str, int]:
        return self.inner.local_address

    @property
    def last_source(self):
        return getattr(self.inner, "last_source", None)

    @property
    def last_arrival(self) -> float:
        return self.inner.last_arrival

    def set_peer(self, addr) -> None:
        self.inner.set_peer(addr)

    def recv(self, timeout_s: float) -> bytes | None:
        data = self.inner.recv(timeout_s)
        if data is None:
            return None
        if self.faults.link_cut:
            self.counters.cut_in += 1
            return None
        if self.faults.drop_in and self._rng.random() < self.faults.drop_in:
            self.counters.dropped_in += 1
            return None
        return data

    def send(self, data: bytes, to: object = None) -> None:
        """Send to the link's peers, or (``to``, a UDP address) to that peer only."""
        with self._lock:
            f = self.faults
            if f.link_cut:
                self.counters.cut_out += 1
                return
            if f.drop_out and self._rng.random() < f.drop_out:
                self.counters.dropped_out += 1
                return
            out: list[tuple[bytes, object]] = [(data, to)]
            if f.duplicate and self._rng.random() < f.duplicate:
                out.append((data, to))
                self.counters.duplicated += 1
            if self._held is not None:  # a held datagram goes after this one: reordered
                out.append(self._held)
                self._held = None
            elif f.reorder and self._rng.random() < f.reorder:
                self._held = out.pop(0)
                self.counters.reordered += 1
            for d, dest in out:
                if f.delay_s > 0:
                    self._n += 1
                    heapq.heappush(self._delayed, (time.monotonic() + f.delay_s, self._n, d, dest))
                else:
                    self._out(d, dest)

    def _out(self, data: bytes, to: object) -> None:
        send_to = getattr(self.inner, "send_to", None)
        if to is not None and send_to is not None:
            send_to(data, to)
        else:
            self.inner.send(data)

    def poll(self) -> None:
        now = time.monotonic()
        with self._lock:
            while self._delayed and self._delayed[0][0] <= now:
                _, _, d, to = heapq.heappop(self._delayed)
                self._out(d, to)

    def close(self) -> None:
        self.inner.close()
