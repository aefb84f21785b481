"""The relock search (``skypilot.localization.relock``): heading over the whole window and position over
a radius growing with the time lost, one vectorised distance-field evaluation per heading (s21 m7)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from skypilot.grid import load_map
from skypilot.localization import MatcherConfig, Scan, SignedDistanceField, localize
from skypilot.localization.relock import RELOCK_MAX_RADIUS_M, relock_radius, relock_search
from skypilot.localization.scan_matcher import LocalizationError
from skypilot.sim.radar import RadarModel, simulate_scan

WHOLE = [math.radians(d) for d in range(-16, 17, 2)]


def _scan(grid, x: float, y: float, yaw: float) -> Scan:
    s = simulate_scan(grid, x, y, yaw, RadarModel(noise_std_m=0.02), np.random.default_rng(4))
    return Scan(ranges=np.asarray(s.ranges), angle_min=s.angle_min, angle_increment=s.angle_increment,
                range_min=s.range_min, range_max=s.range_max)


@pytest.mark.parametrize("x, y, yaw_deg", [(13.1, 19.0, 95.0), (12.05, 19.24, 94.0), (10.1, 19.87, 72.0)])
def test_a_heading_13_8_deg_off_and_a_seed_1_2_m_off_relock_to_the_truth(sample_map, x, y, yaw_deg) -> None:
    grid = load_map(sample_map)
    sdf = SignedDistanceField.from_grid(grid)
    scan, yaw = _scan(grid, x, y, math.radians(yaw_deg)), math.radians(yaw_deg + 13.8)  # m7's north row
    seed = (x + 0.4, y - 1.1)
    cfg = MatcherConfig(search_radius_m=0.5, min_inlier_ratio=0.8)
    with pytest.raises(LocalizationError):  # the ordinary fit at the autopilot's heading: lost
        localize(sdf, scan, yaw, seed, cfg)
    off, at = relock_search(sdf, scan, yaw, seed, WHOLE, relock_radius(0.5, 3.0), cfg.inlier_m)
    assert abs(math.degrees(off) + 13.8) <= 1.5
    fix = localize(sdf, scan, yaw + off, at, cfg)
    assert math.dist(fix.position, (x, y)) < 0.15


def test_the_radius_grows_with_the_time_lost_and_is_bounded() -> None:
    assert relock_radius(0.5, 0.0) == 0.5
    assert relock_radius(0.5, 1.0) == pytest.approx(1.0)
    assert relock_radius(0.5, 60.0) == RELOCK_MAX_RADIUS_M
