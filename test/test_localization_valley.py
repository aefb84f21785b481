"""The localizer's fixes where a face's end holds them only one way, on real scans: PX4 SIH s19 s11
(test/fixtures/px4/edge_scans_s11.json), flying west along the north face (y 16, x 4-8) of the
block at cells (2-3, 6-7). Four fixes were published 0.42-0.51 m east of SIH's truth at a sigma of
0.04-0.11 m; PX4 fused them, then gated the right ones for about a second, twice, and the vehicle
left the west edge by 0.87 m. Along x the scan could sit anywhere over about half a metre of the
face (``skypilot.localization.valley``): such a fix must be right or say that it cannot tell."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from skypilot.grid import GridMap, load_map
from skypilot.localization import MatcherConfig, Scan, SignedDistanceField, localize
from skypilot.localization.valley import VALLEY_STEP_M, probe

FIXTURE = Path(__file__).parent / "fixtures" / "px4" / "edge_scans_s11.json"
NODE_MATCH = MatcherConfig(min_inlier_ratio=0.8, search_radius_m=0.5)  # radar_localizer's defaults


@pytest.fixture(scope="module")
def flight():
    data = json.loads(FIXTURE.read_text())
    return SignedDistanceField.from_grid(load_map(data["map"])), data["rows"]


def _scan(d: dict) -> Scan:
    r = np.array([np.nan if v is None else v for v in d["ranges"]], dtype=float)
    return Scan(ranges=r, angle_min=d["angle_min"], angle_increment=d["angle_increment"],
                range_min=d["range_min"], range_max=d["range_max"])


def _sigma(cov) -> float:
    return math.sqrt(float(np.max(np.linalg.eigvalsh(np.asarray(cov)))))


def test_the_flight_published_its_fixes_east_of_the_truth_as_tight(flight):
    _sdf, rows = flight
    bad = [r for r in rows if r["error_m"] > 0.4]
    assert len(bad) == 3  # 0.42, 0.49, 0.51 m (the fourth, 0.26 m, came after them)
    assert all(_sigma(r["covariance"]) < 0.12 for r in bad)


@pytest.mark.parametrize("seed_dx", [0.0, 0.5, -0.5])
def test_each_fix_is_right_or_says_it_cannot_tell(flight, seed_dx):
    # seeded where the flight's fit ended, and half a metre either way along the face, with the
    # heading the flight fitted it with: an error over 0.2 m must lie within the 2-D normal's 95 %
    # radius, 2.45 sigma, so that PX4 weighs it as what it is. On 1814d74's matcher the three bad
    # fixes said 0.04-0.11 m seeded where they were published
    sdf, rows = flight
    for r in rows:
        x, y = r["fix"]
        fix = localize(sdf, _scan(r["scan"]), r["yaw"], (x + seed_dx, y), NODE_MATCH)
        error = math.hypot(fix.x - r["truth"][0], fix.y - r["truth"][1])
        assert error < 0.2 or _sigma(fix.covariance) >= error / 2.45, (r["stamp_ns"], error, _sigma(fix.covariance))


def test_the_fixes_the_scan_holds_both_ways_stay_tight(flight):
    sdf, rows = flight
    good = rows[:4] + rows[-1:]  # before the face's end came into play, and after
    for r in good:
        fix = localize(sdf, _scan(r["scan"]), r["yaw"], tuple(r["fix"]), NODE_MATCH)
        assert math.hypot(fix.x - r["truth"][0], fix.y - r["truth"][1]) < 0.05
        assert _sigma(fix.covariance) < 0.06


def _one_block() -> SignedDistanceField:
    obstacles = np.zeros((10, 10), dtype=bool)
    obstacles[6:8, 2:4] = True  # the sample field's block: x 4-8, y 12-16
    return SignedDistanceField.from_grid(GridMap(obstacles=obstacles, resolution=2.0, origin=(0.0, 0.0)))


def test_a_face_seen_over_part_of_its_length_leaves_the_fix_free_along_it():
    # endpoints on the north face from x 5 to 7 (the face runs 4-8): the scan fits anywhere within
    # 1 m either way along x, and exactly at y 16 across it
    sdf = _one_block()
    pts = np.column_stack((np.linspace(-1.0, 1.0, 21), np.full(21, -1.0)))  # seen from (6, 17)
    xy = np.array([6.0, 17.0])
    tight = np.diag([0.02**2, 0.005**2])  # what a smeared gradient at a face's end would claim
    valley = probe(sdf, pts, xy, tight, 0.02**2, 0.3)
    along_x = valley.widths_m[int(np.argmax(np.abs(np.linalg.eigh(tight)[1][0])))]
    assert along_x >= 1.9  # the whole probe: +-1 m, all on the face
    assert math.sqrt(valley.covariance[0, 0]) > 0.5
    assert math.sqrt(valley.covariance[1, 1]) < 0.05  # across the face nothing changes
    assert valley.better is None


def test_a_fix_held_at_a_faces_end_is_moved_where_another_beam_fits():
    # the face from x 4 to 8 seen over 4.5-7.5 from a fix 0.5 m east of the truth, the east-most
    # endpoint at the face's end; one beam on the far corner of the block that fits only at the truth
    sdf = _one_block()
    truth = np.array([5.5, 17.0])
    face = np.column_stack((np.linspace(-1.0, 2.0, 16), np.full(16, -1.0)))
    corner = np.array([[4.0 - 0.03 - truth[0], 13.0 - truth[1]]])  # 0.03 m west of the block's west face
    pts = np.vstack((face, corner))
    fix = truth + (0.5, 0.0)
    valley = probe(sdf, pts, fix, np.diag([0.02**2, 0.005**2]), 0.02**2, 0.3)
    assert valley.better is not None and abs(valley.better[0] - truth[0]) <= 2 * VALLEY_STEP_M
