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
"""

from __future__ import annotations

import fcntl
import os
import random
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from skypilot.errors import RefusedInputError

LOWEST, HIGHEST = 1, 101
_HELD: list[IO[str]] = []  # the claims of this process, held open while it lives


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
               "shared": "every domain is held by another run: this one may meet another graph"}[self.source]
        return f"{who}: ROS domain {ids} ({why}), discovery {self.discovery}"


def lock_path(domain_id: int) -> Path:
    return Path(tempfile.gettempdir()) / f"skypilot-domain-{domain_id}.lock"


def _lock_block(base: int, count: int) -> list[IO[str]] | None:
    handles: list[IO[str]] = []
    for domain_id in range(base, base + count):
        handle = open(lock_path(domain_id), "w")  # kept open: the lock is the claim
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            handle.close()
            for h in handles:
                h.close()
            return None
        handles.append(handle)
    return handles


def claim_free(count: int = 1, seed: int | None = None) -> tuple[int, bool]:
    """(first id, True) of ``count`` consecutive ids no other run holds, locked for this
    process's life; (an id, False) when every block is held."""
    if not 1 <= count <= HIGHEST - LOWEST + 1:
        raise RefusedInputError(f"count must be in [1, {HIGHEST - LOWEST + 1}], got {count}")
    bases = list(range(LOWEST, HIGHEST - count + 2, count))
    random.Random(os.getpid() if seed is None else seed).shuffle(bases)
    for base in bases:
        handles = _lock_block(base, count)
        if handles is not None:
            _HELD.extend(handles)
            return base, True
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
    else:
        base, free = claim_free(count, seed)
        source = "claimed" if free else "shared"
        env["ROS_DOMAIN_ID"] = str(base)
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return DomainClaim(base, count, source, env["ROS_AUTOMATIC_DISCOVERY_RANGE"])
