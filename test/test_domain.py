"""skypilot.domain: each run on a host claims a DDS domain no other run holds, or takes the user's."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from log_capture import logged
from os_caps import CAP_SETUID, has_capability

from skypilot import domain
from skypilot.errors import RefusedInputError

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


# --- a second user on the host: lock files another user made, or cannot be opened ---

NOBODY = 65534
_AS_NOBODY = ("import os, sys; from skypilot import domain; os.setuid({uid}); "
              "print(*domain.claim_free({count}, seed=1), flush=True)")
needs_setuid = pytest.mark.skipif(not (os.geteuid() == 0 and has_capability(CAP_SETUID)),
                                  reason="needs root with CAP_SETUID to run a child as a second user (nobody)")


@pytest.fixture
def shared_tmp():
    """A sticky, world-writable temp dir like /tmp (tmp_path's parents are private to its user)."""
    where = Path(tempfile.mkdtemp(prefix="skypilot-f2-domain-", dir="/tmp"))
    where.chmod(0o1777)
    yield where
    shutil.rmtree(where, ignore_errors=True)


def _claim_as_nobody(where: Path, count: int = 4) -> subprocess.CompletedProcess:
    env = {**os.environ, "TMPDIR": str(where)}
    return subprocess.run([sys.executable, "-c", _AS_NOBODY.format(uid=NOBODY, count=count)],
                          env=env, capture_output=True, text=True, timeout=60)


@needs_setuid
def test_a_second_user_claims_through_lock_files_another_user_made(shared_tmp):
    for i in range(domain.LOWEST, domain.HIGHEST + 1):  # as a first user's runs leave them: 0o644, theirs
        (shared_tmp / f"skypilot-domain-{i}.lock").touch(mode=0o644)
    done = _claim_as_nobody(shared_tmp)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    base, free = done.stdout.split()
    assert free == "True" and domain.LOWEST <= int(base) <= domain.HIGHEST


@needs_setuid
def test_lock_files_a_run_makes_are_lockable_by_every_user(shared_tmp):
    done = _claim_as_nobody(shared_tmp, count=1)
    assert done.returncode == 0, done.stderr
    made = shared_tmp / f"skypilot-domain-{done.stdout.split()[0]}.lock"
    assert made.stat().st_uid == NOBODY and made.stat().st_mode & 0o777 == 0o666


@needs_setuid
def test_ids_whose_files_a_second_user_cannot_open_are_held_and_said_in_one_line(shared_tmp):
    for i in range(domain.LOWEST, domain.HIGHEST + 1):
        (shared_tmp / f"skypilot-domain-{i}.lock").touch(mode=0o600)
        (shared_tmp / f"skypilot-domain-{i}.lock").chmod(0o000)
    done = _claim_as_nobody(shared_tmp)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert done.stdout.split()[1] == "False"
    said = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(said) == 1 and str(shared_tmp) in said[0] and "ROS_DOMAIN_ID" in said[0], said


def test_an_id_whose_lock_file_cannot_be_opened_counts_as_held(monkeypatch, tmp_path):
    """The same without a second user: every open of a lock file refused (EACCES)."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))

    def refused(path, *args, **kwargs):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(domain.os, "open", refused)
    monkeypatch.setattr("builtins.open", refused)
    with logged("skypilot.domain") as messages:
        assert domain.claim_free(1, seed=3)[1] is False
    (line,) = messages
    assert str(tmp_path) in line and "ROS_DOMAIN_ID" in line
    claim = domain.isolate(seed=3, environ={})
    assert claim.source == "shared" and "may meet another graph" in claim.describe("demo")


# --- PX4 SITL's UDP ports (s19 s4: the demo in domain 48 took SIH's truth link) ---

def test_domain_48s_discovery_reaches_sih_truth_link_and_no_claimable_domains_does():
    # LOCALHOST discovery sends to participant ids 0-31's unicast ports, 7410 + 250 d + 2 i (measured:
    # a participant's announcements reached ids 19, 20, 21 and 31's ports, not 32's or 40's)
    assert 7410 + 250 * 48 + 2 * 20 == 19450 and 7410 + 250 * 48 == 19410  # SIH truth: PX4's port, sih_truth's
    assert 48 in domain.PX4_DOMAINS and domain.px4_domain(48) and not domain.px4_domain(47)
    px4 = set(domain.PX4_SITL_PORTS)
    for d in range(domain.LOWEST, domain.HIGHEST + 1):
        if d in domain.PX4_DOMAINS:
            continue
        probed = {7410 + 250 * d + k for k in range(0, 64)} | {7400 + 250 * d, 7401 + 250 * d}
        assert not probed & px4, d


@pytest.mark.parametrize("count", [1, 4])
def test_no_claim_ever_falls_on_a_domain_of_px4s_ports(monkeypatch, count):
    monkeypatch.setattr(domain, "_lock_block", lambda base, n: [])  # every block free
    for seed in range(300):
        base, free = domain.claim_free(count, seed=seed)
        assert free and not any(map(domain.px4_domain, range(base, base + count))), (seed, base)


def test_a_users_domain_on_px4s_ports_is_taken_with_a_warning():
    env = {"ROS_DOMAIN_ID": "48"}
    with logged("skypilot.domain") as messages:
        claim = domain.isolate(environ=env)
    assert claim.domain_id == 48 and claim.source == "ROS_DOMAIN_ID"
    (line,) = messages
    assert "PX4 SITL's UDP ports" in line and "19400-19649" in line
