"""The localizer's covariance where the radar sees little, on real scans: the NE corner of the
sample field flown on PX4 SIH (test/fixtures/px4/corner_scans.json, s15 v14). There the fix, made
with the heading the flight used (3-6 deg off), settled 0.3-0.7 m off SIH's truth at an rmse of
0.08-0.12 m (five times the range noise) and reported a sigma of 0.04-0.06 m: PX4 fused it as
a good fix. The covariance must say that such a fix cannot be trusted; fixes of the same flight
that are right must stay tight."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from skypilot.grid import load_map
from skypilot.localization import MatcherConfig, Scan, SignedDistanceField, localize

FIXTURE = Path(__file__).parent / "fixtures" / "px4" / "corner_scans.json"
NODE_MATCH = MatcherConfig(min_inlier_ratio=0.8, search_radius_m=0.5)  # radar_localizer's defaults
UNTRUSTED_SIGMA_M = 0.15  # a fix this loose is no fix to fly a 2 m cell on (the s15 corner fixes)


@pytest.fixture(scope="module")
def flight():
    data = json.loads(FIXTURE.read_text())
    return SignedDistanceField.from_grid(load_map(data["map"])), data


def _scan(d: dict) -> Scan:
    r = np.array([np.nan if v is None else v for v in d["ranges"]], dtype=float)
    return Scan(ranges=r, angle_min=d["angle_min"], angle_increment=d["angle_increment"],
                range_min=d["range_min"], range_max=d["range_max"])


def _sigma(cov: np.ndarray) -> float:
    return math.sqrt(float(np.max(np.linalg.eigvalsh(cov))))


def _refit(sdf, row):
    fix = localize(sdf, _scan(row["scan"]), row["yaw"], tuple(row["fix"]), NODE_MATCH)
    tx, ty, _tyaw = row["truth"]
    return fix, math.hypot(fix.x - tx, fix.y - ty)


def test_the_flight_reported_its_bad_corner_fixes_as_tight(flight):
    _sdf, data = flight
    assert len(data["bad"]) >= 15
    assert all(row["error_m"] > 0.3 and _sigma(np.array(row["covariance"])) < 0.1 for row in data["bad"])


def test_a_bad_corner_fix_reports_a_covariance_it_cannot_be_trusted_with(flight):
    sdf, data = flight
    for row in data["bad"]:
        fix, error = _refit(sdf, row)
        assert error > 0.25, "the refit is the flight's fix"  # same scan, heading and seed
        assert fix.rmse_m > 0.06
        assert _sigma(fix.covariance) > UNTRUSTED_SIGMA_M, (row["truth"], error, fix.covariance)
        # and the covariance is not a blanket: it covers the error it has (within 3 sigma)
        assert error < 3.0 * _sigma(fix.covariance) + 0.1


def test_good_fixes_of_the_same_flight_stay_tight(flight):
    sdf, data = flight
    assert len(data["good"]) >= 8
    for row in data["good"]:
        fix, error = _refit(sdf, row)
        assert error < 0.06
        assert _sigma(fix.covariance) < 0.06, (row["truth"], fix.covariance)
