"""The localizer's fix after a gap, on the sample field with the demo's scans: the two wrong locks of
PX4 SIH s18 (s7: one cell south along the east wall at sigma 0.06-0.09 m; s8: 8 m off at sigma 0.25
m), reproduced by seeding the scan with the last fix held over the gap, and what the fix now says
(``aliases``: where else the scan fits as well; ``resolve``: which one the reference believes)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skypilot.errors import RefusedInputError
from skypilot.grid import load_map
from skypilot.localization import MatcherConfig, SignedDistanceField, localize
from skypilot.localization.aliases import is_alias, probe_offsets, resolve
from skypilot.localization.seeding import DRIFT_M_S, DRIFT_SIGMA_M
from skypilot.sim.radar import RadarModel, simulate_scan

NODE = MatcherConfig(min_inlier_ratio=0.8, search_radius_m=0.5)  # radar_localizer's defaults
PROBED = MatcherConfig(min_inlier_ratio=0.8, search_radius_m=0.5, alias_step_m=2.0)  # after a gap
DEMO_RADAR = RadarModel(noise_std_m=0.02, dropout=0.02)  # radar_sim's defaults
MAX_SIGMA_M = 0.3  # radar_localizer's max_sigma_m in the demo (the bridge's vision_max_sigma_m)
TOP_SPEED = 2.0    # the demo's max_speed_m_s
S7_TRUTH, S7_LAST_FIX, S7_GAP = (19.2, 14.04), (19.2, 12.0), 1.4
S8_TRUTH, S8_LAST_FIX, S8_GAP = (7.32, 18.90), (12.58, 18.71), 2.9


@pytest.fixture(scope="module")
def field():
    grid = load_map("config/maps/sample_field.yaml")
    return grid, SignedDistanceField.from_grid(grid)


def _sigma(cov) -> float:
    return math.sqrt(float(np.max(np.linalg.eigvalsh(cov))))


def _scans(grid, truth, n=5):
    rng = np.random.default_rng(19)
    return [simulate_scan(grid, *truth, 0.0, DEMO_RADAR, rng) for _ in range(n)]


def test_s7_seeded_from_the_last_fix_the_scan_locks_a_cell_south_and_its_covariance_alone_is_tight(field):
    grid, sdf = field
    for scan in _scans(grid, S7_TRUTH):
        fix = localize(sdf, scan, 0.0, S7_LAST_FIX, NODE)
        assert math.dist(fix.position, S7_TRUTH) > 1.8  # the s7 lock: one cell south
        assert _sigma(fix.covariance) < 0.05  # and the fit's own covariance says it is sure


def test_s7_the_probe_finds_the_true_position_as_an_alias_of_the_wrong_lock(field):
    grid, sdf = field
    for scan in _scans(grid, S7_TRUTH):
        fix = localize(sdf, scan, 0.0, S7_LAST_FIX, PROBED)
        assert any(math.dist(a, S7_TRUTH) < 0.1 for a in fix.aliases), fix.aliases


def test_s7_seeded_from_the_last_fix_the_fix_cannot_be_trusted(field):
    # no estimate of the autopilot's: the reference is the last fix, uncertain at the top speed
    grid, sdf = field
    for scan in _scans(grid, S7_TRUTH):
        fix = localize(sdf, scan, 0.0, S7_LAST_FIX, PROBED)
        best = resolve(fix.position, fix.covariance, fix.aliases, S7_LAST_FIX, DRIFT_SIGMA_M + TOP_SPEED * S7_GAP)
        assert _sigma(best.covariance) > MAX_SIGMA_M  # not published, never reaches PX4


def test_s7_the_autopilots_dead_reckoning_picks_the_true_alias(field):
    grid, sdf = field
    estimate = (S7_TRUTH[0] + 0.2, S7_TRUTH[1] - 0.4)  # PX4 dead-reckoned 0.45 m off, towards the lock
    for scan in _scans(grid, S7_TRUTH):
        fix = localize(sdf, scan, 0.0, S7_LAST_FIX, PROBED)
        best = resolve(fix.position, fix.covariance, fix.aliases, estimate, DRIFT_SIGMA_M + DRIFT_M_S * S7_GAP)
        assert best.alias and math.dist(best.position, S7_TRUTH) < 0.1
        assert _sigma(best.covariance) < MAX_SIGMA_M


def test_s8_seeded_from_the_last_fix_the_scan_fixes_metres_off_and_says_it_cannot_tell(field):
    # s8's lock: until the valley probe (skypilot.localization.valley) its sigma was 0.25-0.27 m, under
    # the limit, so the node published it and the bridge sent it; the fit lies in a stretch the scan
    # leaves free, and now says so even without the alias probe
    grid, sdf = field
    for scan in _scans(grid, S8_TRUTH):
        fix = localize(sdf, scan, 0.0, S8_LAST_FIX, NODE)
        assert math.dist(fix.position, S8_TRUTH) > 5.0  # s8: 8.0 m off
        assert _sigma(fix.covariance) > MAX_SIGMA_M  # not published by the node


def test_s8_seeded_from_the_last_fix_with_the_probe_the_fix_cannot_be_trusted(field):
    grid, sdf = field
    for scan in _scans(grid, S8_TRUTH):
        fix = localize(sdf, scan, 0.0, S8_LAST_FIX, PROBED)
        best = resolve(fix.position, fix.covariance, fix.aliases, S8_LAST_FIX, DRIFT_SIGMA_M + TOP_SPEED * S8_GAP)
        assert _sigma(best.covariance) > MAX_SIGMA_M


@pytest.mark.parametrize("truth", [S7_TRUTH, S8_TRUTH, (19.2, 12.91)])
def test_seeded_within_a_metre_of_the_truth_a_fix_is_right_or_says_it_cannot_tell(field, truth):
    # a seed 1 m south at (19.2, 14.04) is midway between the truth and its alias: then the fix
    # must say so (the two weigh alike), never be the alias at a small sigma
    grid, sdf = field
    scan = _scans(grid, truth, 1)[0]
    right = 0
    for k in range(8):
        seed = (truth[0] + math.cos(k * math.pi / 4), truth[1] + math.sin(k * math.pi / 4))
        fix = localize(sdf, scan, 0.0, seed, PROBED)
        best = resolve(fix.position, fix.covariance, fix.aliases, seed, DRIFT_SIGMA_M + DRIFT_M_S * S8_GAP)
        ok = math.dist(best.position, truth) < 0.15
        right += ok
        assert ok or _sigma(best.covariance) > MAX_SIGMA_M, (seed, fix.position, fix.aliases)
    assert right >= 7


def test_true_fixes_have_no_alias_over_nearly_all_the_field(field):
    # the probe is a claim about the scan: it must not be a blanket (fixes flow on the whole field)
    grid, sdf = field
    rng = np.random.default_rng(3)
    positions = [(x + 0.5, y + 0.5) for x in range(0, 20, 2) for y in range(0, 20, 2)
                 if grid.is_free((x // 2, y // 2))]
    aliased = 0
    for xy in positions:
        fix = localize(sdf, simulate_scan(grid, *xy, 0.0, DEMO_RADAR, rng), 0.0, xy, PROBED)
        aliased += bool(fix.aliases)
    assert len(positions) == 86 and aliased <= 4


def test_resolve_without_aliases_is_the_fix_itself():
    cov = np.diag([0.01, 0.02])
    best = resolve((1.0, 2.0), cov, (), (5.0, 5.0), 0.1)
    assert best.position == (1.0, 2.0) and not best.alias and best.weight == 1.0
    assert np.array_equal(best.covariance, cov)


def test_resolve_weighs_by_the_reference_and_spreads_the_covariance_by_the_weights():
    cov = np.diag([1e-4, 1e-4])
    best = resolve((0.0, 0.0), cov, ((0.0, 2.0),), (0.0, 1.0), 0.5)  # the reference midway: a coin toss
    assert best.weight == pytest.approx(0.5)
    assert best.covariance[1, 1] == pytest.approx(1e-4 + 0.5 * 4.0)
    near = resolve((0.0, 0.0), cov, ((0.0, 2.0),), (0.0, 1.9), 0.3)
    assert near.alias and near.position == (0.0, 2.0) and near.weight > 0.999


def test_is_alias_and_the_probe_offsets():
    assert is_alias(20, 0.02, 20, 0.015) and is_alias(18, 0.02, 20, 0.015)
    assert not is_alias(15, 0.02, 20, 0.015) and not is_alias(20, 0.05, 20, 0.015)
    offsets = {tuple(o) for o in probe_offsets(2.0)}
    assert offsets == {(dx, dy) for dx in (-2.0, 0.0, 2.0) for dy in (-2.0, 0.0, 2.0)} - {(0.0, 0.0)}


@pytest.mark.parametrize("reference, sigma", [((math.nan, 1.0), 0.2), ((1.0, math.inf), 0.2), ((1e200, 1e200), 0.2),
                                              ((1.0, 1.0), math.nan), ((1.0, 1.0), math.inf), ((1.0, 1.0), -1.0)])
def test_resolve_refuses_a_reference_or_sigma_that_is_no_number_with_a_clear_error(reference, sigma):
    # V1 (session 19): a NaN or overflowing reference or sigma gave an all-NaN covariance, no error
    with pytest.raises(RefusedInputError, match="aliases.resolve: "):
        resolve((1.0, 1.0), np.eye(2) * 1e-4, ((3.0, 1.0),), reference, sigma)


def test_resolve_refuses_a_covariance_that_is_not_finite():
    with pytest.raises(RefusedInputError, match="finite 2 x 2"):
        resolve((1.0, 1.0), np.full((2, 2), math.nan), (), (1.0, 1.0), 0.2)
