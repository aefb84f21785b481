"""SeedPolicy: where a scan's fit starts and what weighs its aliases, before and after a gap."""

from __future__ import annotations

import pytest

from skypilot.localization.motion import MotionPrior
from skypilot.localization.scan_matcher import LocalizationError
from skypilot.localization.seeding import DRIFT_M_S, DRIFT_SIGMA_M, GAP_S, SeedPolicy


def _policy(after_gap_s: float = 0.5, wait_s: float = 0.5) -> SeedPolicy:
    motion = MotionPrior(max_speed_m_s=2.0, max_jump_m=1.5)
    policy = SeedPolicy(motion, after_gap_s, wait_s=wait_s, with_track=True)
    motion.update(10.0, 5.0, 5.0)  # the last fix, at t = 10 s
    return policy


def test_while_fixes_flow_the_last_fix_seeds_and_the_estimate_is_ignored():
    seed = _policy().seed(10.1, (0.0, 0.0), (9.0, 9.0))
    assert seed.xy == (5.0, 5.0) and not seed.after_gap and not seed.from_autopilot


def test_after_a_gap_the_estimate_seeds_and_its_sigma_grows_with_the_gap():
    seed = _policy().seed(12.0, (0.0, 0.0), (6.0, 8.0))
    assert seed.xy == seed.reference == (6.0, 8.0) and seed.after_gap and not seed.from_autopilot
    assert seed.sigma_m == pytest.approx(DRIFT_SIGMA_M + DRIFT_M_S * 2.0)


def test_after_a_gap_a_scan_with_no_estimate_at_its_stamp_waits_then_the_last_fix_seeds_it():
    # s18 s7 / s8: after a stall the scans came before the bridge's next estimate; the old policy
    # seeded them from the last fix at once and they locked 2 m and 8 m off
    policy = _policy(wait_s=0.5)
    for t in (12.0, 12.1, 12.4):
        with pytest.raises(LocalizationError, match="no autopilot estimate at the scan's stamp yet"):
            policy.seed(t, (0.0, 0.0), None)
    seed = policy.seed(12.5, (0.0, 0.0), None)
    assert seed.xy == (5.0, 5.0) and seed.after_gap
    assert seed.sigma_m == pytest.approx(DRIFT_SIGMA_M + 2.0 * 2.5)  # uncertain at the top speed


def test_an_estimate_arriving_while_waiting_seeds_and_a_fix_ends_the_wait():
    policy = _policy()
    with pytest.raises(LocalizationError):
        policy.seed(12.0, (0.0, 0.0), None)
    assert policy.seed(12.1, (0.0, 0.0), (7.0, 5.0)).xy == (7.0, 5.0)
    policy.fixed()
    policy.motion.update(12.1, 7.0, 5.0)
    with pytest.raises(LocalizationError):  # a new gap waits afresh
        policy.seed(13.0, (0.0, 0.0), None)


def test_after_a_gap_an_estimate_where_the_vehicle_cannot_be_seeds_nothing():
    # s17 s10: PX4's estimate 20 m off at the landing; every true fix refused as far from it
    seed = _policy().seed(11.0, (0.0, 0.0), (25.0, 17.0))
    assert seed.xy == (5.0, 5.0) and seed.after_gap


def test_with_the_estimate_seeding_every_scan_it_is_judged_against():
    motion = MotionPrior()
    policy = SeedPolicy(motion, 0.0, with_track=True)
    seed = policy.seed(1.0, (1.0, 1.0), (2.0, 3.0))
    assert seed.xy == (2.0, 3.0) and seed.from_autopilot and not seed.after_gap
    assert policy.seed(1.0, (1.0, 1.0), None).xy == (1.0, 1.0)  # none: the initial pose


def test_without_a_track_a_gap_probes_the_scan_and_the_last_fix_weighs_it_at_the_top_speed():
    # the localizer's YAML defaults (no prior_topic): the first fix after a gap was seeded and judged
    # as if fixes flowed, no alias probe, and the bridge's after-gap reset forced it on PX4 (V1 item 6)
    motion = MotionPrior()
    policy = SeedPolicy(motion, 0.0, with_track=False)
    motion.update(0.0, 3.0, 4.0)
    assert not policy.seed(GAP_S - 0.1, (0.0, 0.0), None).after_gap
    seed = policy.seed(9.0, (0.0, 0.0), None)
    assert seed.xy == (3.0, 4.0) and seed.after_gap
    assert seed.sigma_m == pytest.approx(DRIFT_SIGMA_M + motion.max_speed_m_s * 9.0)


def test_with_the_estimate_seeding_every_scan_a_gap_weighs_the_aliases_by_it():
    motion = MotionPrior()
    policy = SeedPolicy(motion, 0.0, with_track=True)
    motion.update(0.0, 3.0, 4.0)
    seed = policy.seed(2.0, (0.0, 0.0), (3.5, 4.0))
    assert seed.from_autopilot and seed.after_gap and seed.sigma_m == pytest.approx(DRIFT_SIGMA_M + DRIFT_M_S * 2.0)
