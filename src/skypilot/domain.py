"""A DDS domain of its own for each run on this host: demos, replays and test runs never meet.

Two graphs on one DDS domain with the same node and topic names are one graph to DDS: each
node takes the other's scans, poses and maps. A run therefore claims a domain id no other
Skypilot run on this host holds, by an exclusive ``flock`` on a lock file per id in the temp
directory (held while the process lives: a killed run frees its ids), and keeps discovery on
this host (``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``). A user who set ``ROS_DOMAIN_ID`` gets
that domain (said so), e.g. to watch a demo from a second shell; the discovery range likewise.

Ids 1-101 only: DDS's port of domain d is 7400 + 250 d, and past 101 the ports run into
Linux's ephemeral range (32768 and up). Test runs claim blocks of ids (one per pytest-xdist
worker); a demo or a replay claims one. The claim must come before ``rclpy.init``.

Never a domain whose DDS ports (7400 + 250 d to 249 above it) hold a UDP port of PX4 SITL's
(``PX4_SITL_PORTS``, instances 0-9): with LOCALHOST discovery each participant sends its announcement
to 127.0.0.1 at the unicast port of participant ids 0-31 (7410 + 250 d + 2 i: measured here), and a
PX4 UDP link streams to the first sender it hears from, for good (mavlink_receiver.cpp 3136-3151,
"partner IP"). PX4 SIH, s19 s4: the demo's planner step ran in domain 48, whose participant 20's port
is 19450, SIH's truth link; PX4 sent the truth to that participant from then on, the flight process's
sih_truth (UDP 19410, also domain 48's participant 0) heard nothing, and the demo never armed.
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
import os
import random
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from skypilot.errors import RefusedInputError

LOWEST, HIGHEST = 1, 101
DDS_PORT_BASE, DDS_DOMAIN_GAIN, DDS_PORTS_PER_DOMAIN = 7400, 250, 250
# PX4 SITL's UDP ports for instances 0-9 (ROMFS px4-rc.mavlink): its links' own ports (a datagram to
# one takes the link) and where they send (a participant bound there gets PX4's stream)
PX4_SITL_PORTS = tuple(p + n for n in range(10) for p in (
    18570, 14550, 14580, 14540, 14280, 14030, 13030, 13280, 19450, 19410))


def px4_domain(domain_id: int) -> bool:
    """Whether DDS domain ``domain_id``'s ports hold one of PX4 SITL's (48: 19410 and 19450, SIH's truth)."""
    low = DDS_PORT_BASE + DDS_DOMAIN_GAIN * domain_id
    return any(low <= p < low + DDS_PORTS_PER_DOMAIN for p in PX4_SITL_PORTS)


PX4_DOMAINS = tuple(d for d in range(LOWEST, HIGHEST + 1) if px4_domain(d))
_HELD: list[IO[bytes]] = []  # the claims of this process, held open while it lives


@dataclass(frozen=True)
class DomainClaim:
    domain_id: int
    count: int  # ids domain_id .. domain_id + count - 1 are this run's
    source: str  # "claimed", "ROS_DOMAIN_ID", or "shared" (every id held: cross-talk possible)
    discovery: str  # ROS_AUTOMATIC_DISCOVERY_RANGE in force

    def describe(self, who: str) -> str:
        ids = str(self.domain_id) if self.count == 1 else f"{self.domain_id}-{self.domain_id + self.count - 1}"
        why = {"claimed": "claimed for this run, no other Skypilot run on this host has it",
               "ROS_DOMAIN_ID": "from ROS_DOMAIN_ID as set by the user",
               "shared": "no domain free (said above): this one may meet another graph"}[self.source]
        return f"{who}: ROS domain {ids} ({why}), discovery {self.discovery}"


def lock_path(domain_id: int) -> Path:
    return Path(tempfile.gettempdir()) / f"skypilot-domain-{domain_id}.lock"


def _open_lock(path: Path) -> IO[bytes] | None:
    """The lock file of one id, opened for ``flock``; None where this user cannot open it (a
    file another user made and keeps from us): that id counts as held. An existing file is
    opened read-only without O_CREAT (flock needs no write access, and O_CREAT on another
    user's file in a sticky temp dir is refused under ``fs.protected_regular``); an absent
    one is made with mode 0o666 so every user of the host can lock it after us."""
    flags = os.O_RDONLY | os.O_CLOEXEC | os.O_NOFOLLOW | os.O_NONBLOCK  # a planted link or FIFO: held
    for _ in range(3):  # absent, then made by another run between our two opens: open again
        try:
            return os.fdopen(os.open(path, flags), "rb")
        except FileNotFoundError:
            pass
        except OSError:
            return None
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o666)
        except FileExistsError:
            continue
        except OSError:
            return None
        with contextlib.suppress(OSError):
            os.fchmod(fd, 0o666)  # past this process's umask
        return os.fdopen(fd, "rb")
    return None


def _locked(handle: IO[bytes] | None) -> bool:
    """Whether the exclusive lock on ``handle`` was taken; closes it where not."""
    if handle is None:
        return False
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        return False
    return True


def _lock_block(base: int, count: int) -> list[IO[bytes]] | None:
    handles: list[IO[bytes]] = []
    for domain_id in range(base, base + count):
        handle = _open_lock(lock_path(domain_id))  # kept open: the lock is the claim
        if not _locked(handle):
            for h in handles:
                h.close()
            return None
        assert handle is not None
        handles.append(handle)
    return handles


def no_free_domain_line(count: int) -> str:
    """The one line said when no block of ``count`` ids can be claimed."""
    where = lock_path(0).parent
    what = "ROS domain id" if count == 1 else f"block of {count} ROS domain ids"
    return (f"skypilot.domain: no free {what} in {LOWEST}-{HIGHEST}: each lock file skypilot-domain-N.lock"
            f" in {where} is held by another run or not this user's to open; this run may meet another"
            " graph: set ROS_DOMAIN_ID to choose one")


def claim_free(count: int = 1, seed: int | None = None) -> tuple[int, bool]:
    """(first id, True) of ``count`` consecutive ids no other run holds, locked for this
    process's life; (an id, False) when every block is held or cannot be opened by this user,
    said in one logged warning (:func:`no_free_domain_line`). Never raises for the lock files."""
    if not 1 <= count <= HIGHEST - LOWEST + 1:
        raise RefusedInputError(f"count must be in [1, {HIGHEST - LOWEST + 1}], got {count}")
    bases = [b for b in range(LOWEST, HIGHEST - count + 2, count) if not any(map(px4_domain, range(b, b + count)))]
    if not bases:
        raise RefusedInputError(f"no block of {count} ROS domain ids in {LOWEST}-{HIGHEST} misses PX4 SITL's ports "
                                f"(domains {', '.join(map(str, PX4_DOMAINS))})")
    random.Random(os.getpid() if seed is None else seed).shuffle(bases)
    for base in bases:
        handles = _lock_block(base, count)
        if handles is not None:
            _HELD.extend(handles)
            return base, True
    logging.getLogger(__name__).warning(no_free_domain_line(count))
    return bases[0], False


_OWN: list[int] = []


def own_domain() -> int:
    """One free domain id for this process, claimed at the first call and the same after
    (a process that builds several graphs in turn, one closed before the next, as the replays
    of ``skypilot regress`` and its tests do, does not use up the pool)."""
    if not _OWN:
        _OWN.append(claim_free(1)[0])
    return _OWN[0]


def isolate(count: int = 1, honour_env: bool = True, seed: int | None = None,
            environ: dict[str, str] | None = None) -> DomainClaim:
    """Set ``ROS_DOMAIN_ID`` (and ``ROS_AUTOMATIC_DISCOVERY_RANGE`` LOCALHOST unless set) in
    ``environ`` (os.environ) for this run, claiming a free domain unless the user set one and
    ``honour_env``. A set ``ROS_DOMAIN_ID`` that is not a number is refused (RefusedInputError)."""
    env = os.environ if environ is None else environ
    given = env.get("ROS_DOMAIN_ID", "").strip()
    if given and honour_env:
        if not given.isdigit() or int(given) > 232:
            raise RefusedInputError(f"ROS_DOMAIN_ID must be a number in [0, 232], got {given!r}")
        base, source = int(given), "ROS_DOMAIN_ID"
        if px4_domain(base):
            logging.getLogger(__name__).warning(
                "ROS_DOMAIN_ID %d: its DDS ports (%d-%d) hold PX4 SITL's UDP ports; its discovery can take a PX4 "
                "link (SIH's truth: domain 48)", base, DDS_PORT_BASE + DDS_DOMAIN_GAIN * base,
                DDS_PORT_BASE + DDS_DOMAIN_GAIN * base + DDS_PORTS_PER_DOMAIN - 1)
    else:
        base, free = claim_free(count, seed)
        source = "claimed" if free else "shared"
        env["ROS_DOMAIN_ID"] = str(base)
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return DomainClaim(base, count, source, env["ROS_AUTOMATIC_DISCOVERY_RANGE"])
