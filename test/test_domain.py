"""skypilot.domain: each run on a host claims a DDS domain no other run holds, or takes the user's."""

from __future__ import annotations

import subprocess
import sys

import pytest

from skypilot.errors import RefusedInputError
from skypilot import domain

HOLDER = ("import sys; from skypilot.domain import isolate; env = {}; c = isolate(environ=env); "
          "print(c.domain_id, c.source, env['ROS_AUTOMATIC_DISCOVERY_RANGE'], flush=True); sys.stdin.read()")


def _holders(n: int) -> list[subprocess.Popen]:
    return [subprocess.Popen([sys.executable, "-c", HOLDER], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
            for _ in range(n)]


def test_runs_alive_at_once_never_get_the_same_domain():
    procs = _holders(6)
    try:
        lines = [p.stdout.readline().split() for p in procs]
        ids = [int(line[0]) for line in lines]
        assert len(set(ids)) == 6, ids
        assert all(line[1:] == ["claimed", "LOCALHOST"] for line in lines), lines
        assert all(domain.LOWEST <= i <= domain.HIGHEST for i in ids)
        # this process cannot take any of theirs while they live
        held = set(ids)
        for _ in range(20):
            got, free = domain.claim_free(1, seed=len(held))
            assert free and got not in held
            held.add(got)
    finally:
        for p in procs:
            p.stdin.close()
            p.wait(timeout=10)


def test_a_finished_run_frees_its_domain():
    (p,) = _holders(1)
    first = int(p.stdout.readline().split()[0])
    p.stdin.close()
    p.wait(timeout=10)
    # the lock went with the process: the same id can be claimed again
    handles = domain._lock_block(first, 1)
    assert handles is not None
    for h in handles:
        h.close()


def test_the_users_domain_and_discovery_range_are_kept_and_said():
    env = {"ROS_DOMAIN_ID": "42", "ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"}
    claim = domain.isolate(environ=env)
    assert (claim.domain_id, claim.source, claim.discovery) == (42, "ROS_DOMAIN_ID", "SUBNET")
    assert env["ROS_DOMAIN_ID"] == "42"
    assert "ROS domain 42 (from ROS_DOMAIN_ID as set by the user), discovery SUBNET" in claim.describe("demo")


def test_without_a_users_domain_one_is_claimed_and_discovery_kept_on_the_host():
    env: dict[str, str] = {}
    claim = domain.isolate(environ=env)
    assert claim.source == "claimed" and env["ROS_DOMAIN_ID"] == str(claim.domain_id)
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST"
    assert "claimed for this run" in claim.describe("mission_demo")


@pytest.mark.parametrize("bad", ["abc", "-1", "300"])
def test_a_bad_users_domain_is_refused_with_one_line(bad):
    with pytest.raises(RefusedInputError, match="ROS_DOMAIN_ID must be a number in"):
        domain.isolate(environ={"ROS_DOMAIN_ID": bad})


def test_blocks_for_test_runs_hold_every_id_of_the_block():
    base, free = domain.claim_free(4, seed=12345)
    assert free
    for i in range(base, base + 4):  # each id of the block is held: a demo cannot take one
        assert domain._lock_block(i, 1) is None
