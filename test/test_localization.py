"""Radar SDF localization: synthetic scans on the coverage grid, and real lidar (carmen Intel lab)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from skypilot.grid import GridMap, load_map
from skypilot.localization import (
    LocalizationError,
    MatcherConfig,
    Scan,
    ScanError,
    SignedDistanceField,
    localize,
)
from skypilot.localization.carmen import read_flaser
from skypilot.sim.radar import RadarModel, cast_ray, simulate_scan



@pytest.fixture(scope="module")
def field() -> tuple[GridMap, SignedDistanceField]:
    grid = load_map(Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml")
    return grid, SignedDistanceField.from_grid(grid)


def test_sdf_is_zero_on_faces_and_signed(field):
    grid, sdf = field
    # (2, 7) and (3, 7) are obstacle cells of the sample field; its west face is x = 4 m.
    assert not grid.is_free((2, 7))
    y = grid.cell_center((2, 7))[1]
    values = sdf(np.array([[4.0, y], [5.0, y], [3.0, y]]))
    assert values[0] == pytest.approx(0.0, abs=0.06)
    assert values[1] == pytest.approx(-1.0, abs=0.06)  # 1 m inside the 2 x 2 block
    assert values[2] == pytest.approx(1.0, abs=0.06)  # 1 m outside, nearest face is x = 4


def test_ray_cast_hits_the_first_face_exactly():
    obstacles = np.zeros((5, 5), dtype=bool)
    obstacles[2, 4] = True  # cell (4, 2): its west face is x = 8 m with 2 m cells
    grid = GridMap(obstacles=obstacles, resolution=2.0)
    assert cast_ray(grid, 1.0, 5.0, 0.0, 20.0) == pytest.approx(7.0)
    assert cast_ray(grid, 1.0, 5.0, math.pi, 20.0) == math.inf  # leaves the field: no return
    assert cast_ray(grid, 1.0, 5.0, 0.0, 5.0) == math.inf  # beyond range_max


def test_synthetic_scans_localize_to_centimetres(field):
    grid, sdf = field
    rng = np.random.default_rng(7)
    errors, surprises = [], []
    for _ in range(40):
        cell = grid.free_cells()[rng.integers(grid.free_count)]
        x, y = np.add(grid.cell_center(cell), rng.uniform(-0.8, 0.8, 2))
        yaw = rng.uniform(-math.pi, math.pi)
        scan = simulate_scan(grid, x, y, yaw, RadarModel(noise_std_m=0.02), rng)
        fix = localize(sdf, scan, yaw, (x + rng.uniform(-0.5, 0.5), y + rng.uniform(-0.5, 0.5)))
        err = np.array([fix.x - x, fix.y - y])
        errors.append(float(np.hypot(*err)))
        assert fix.covariance.shape == (2, 2) and np.all(np.linalg.eigvalsh(fix.covariance) > 0)
        surprises.append(float(err @ np.linalg.inv(fix.covariance) @ err))  # squared Mahalanobis
    errors = np.array(errors)
    # Where the beams see little (a corridor at the field edge) the fix is looser, and the
    # covariance says so: no error beyond 4 sigma, and nearly all fixes within 5 cm.
    assert np.mean(errors < 0.05) >= 0.9, f"errors: {np.round(errors, 3)}"
    assert max(surprises) < 16.0


def test_nan_and_inf_beams_are_dropped_not_fatal(field):
    grid, sdf = field
    x, y, yaw = 9.3, 10.6, 0.4
    scan = simulate_scan(grid, x, y, yaw, RadarModel(beams=90))
    ranges = scan.ranges.copy()
    ranges[::3] = np.nan
    ranges[1::7] = -np.inf
    ranges[2::11] = 1e6  # beyond range_max
    damaged = Scan(ranges=ranges, angle_min=scan.angle_min, angle_increment=scan.angle_increment,
                   range_min=scan.range_min, range_max=scan.range_max)
    fix = localize(sdf, damaged, yaw, (x + 0.3, y - 0.3))
    assert math.hypot(fix.x - x, fix.y - y) < 0.05
    assert fix.beams < int(damaged.valid_mask().size)


def test_a_scan_of_nothing_is_refused_with_the_reason(field):
    _grid, sdf = field
    empty = Scan(ranges=np.full(72, np.nan), angle_min=-math.pi, angle_increment=2 * math.pi / 72)
    with pytest.raises(LocalizationError, match="only 0 of 72 beams are valid"):
        localize(sdf, empty, 0.0, (5.0, 5.0))
    with pytest.raises(LocalizationError, match="prior pose must be finite"):
        localize(sdf, empty, float("nan"), (5.0, 5.0))


def test_malformed_scans_raise_scan_error():
    with pytest.raises(ScanError, match="1-D array"):
        Scan(ranges=np.zeros((3, 3)), angle_min=0.0, angle_increment=0.1)
    with pytest.raises(ScanError, match="angle_increment is not finite"):
        Scan(ranges=np.ones(3), angle_min=0.0, angle_increment=float("inf"))


def test_a_scan_from_elsewhere_is_rejected_not_trusted(field):
    grid, sdf = field
    other = GridMap(obstacles=np.eye(10, dtype=bool)[::-1], resolution=2.0)
    scan = simulate_scan(other, 11.0, 5.0, 0.0)
    with pytest.raises(LocalizationError, match="does not fit the map|fits the map poorly"):
        localize(sdf, scan, 0.0, (11.0, 5.0), MatcherConfig(max_rmse_m=0.05))


def test_covariance_is_large_along_a_corridor():
    # One long wall to the north: the scan fixes y, not x.
    obstacles = np.zeros((6, 30), dtype=bool)
    obstacles[5, :] = True
    grid = GridMap(obstacles=obstacles, resolution=1.0)
    sdf = SignedDistanceField.from_grid(grid, margin_m=1.0)
    scan = simulate_scan(grid, 15.0, 2.0, math.pi / 2, RadarModel(beams=60, fov_rad=math.pi / 2, range_max=6.0))
    fix = localize(sdf, scan, math.pi / 2, (15.2, 2.2))
    assert fix.y == pytest.approx(2.0, abs=0.02)
    assert fix.covariance[0, 0] > 1e3 * fix.covariance[1, 1]


@pytest.fixture(scope="module")
def intel_lab(real_data):
    carmen = real_data / "carmen" / "intel-corrected.log.gz"
    if not carmen.is_file():
        pytest.skip(f"real lidar log not found at {carmen}")
    scans = list(read_flaser(carmen))
    res, origin = 0.05, (-30.0, -40.0)
    occupied = np.zeros((1200, 1200), dtype=bool)
    for s in scans[::2]:  # the map from even scans, the test on odd ones
        pts = s.scan.endpoints(s.theta) + (s.x, s.y)
        idx = np.floor((pts - origin) / res).astype(int)
        occupied[idx[:, 1], idx[:, 0]] = True
    grid = GridMap(obstacles=occupied, resolution=res, origin=origin)
    return scans, SignedDistanceField.from_grid(grid, upsample=1, margin_m=1.0, surface="centres")


def test_real_lidar_scans_relocalize_within_centimetres(intel_lab):
    scans, sdf = intel_lab
    assert len(scans) == 910
    rng = np.random.default_rng(3)
    errors = []
    for s in scans[1::2][:120]:
        prior = (s.x + rng.uniform(-0.3, 0.3), s.y + rng.uniform(-0.3, 0.3))
        fix = localize(sdf, s.scan, s.theta, prior)
        errors.append(math.hypot(fix.x - s.x, fix.y - s.y))
    errors = np.array(errors)
    # Measured 2026-12-12: median 1.7 cm, p95 4.2 cm against the SLAM-corrected poses.
    assert np.median(errors) < 0.03
    assert np.percentile(errors, 95) < 0.07


def test_motion_prior_predicts_and_gates_by_elapsed_time():
    from skypilot.localization.motion import MotionPrior

    m = MotionPrior(max_speed_m_s=4.0, max_jump_m=1.0)
    m.reset(0.0, 0.0, t=0.0)
    m.update(0.1, 0.4, 0.0)                      # 4 m/s east
    assert m.predict(0.2) == pytest.approx((0.8, 0.0))
    assert m.accepts(0.2, 0.9, 0.0)
    assert not m.accepts(0.2, 3.0, 0.0)          # 2.6 m in 0.1 s: implausible
    assert m.accepts(2.1, 3.0, 0.0)              # but after 2 s of rejections it is not: no lock-out
    assert m.predict(5.0) == pytest.approx((0.4, 0.0))  # stale velocity does not extrapolate
    m.update(0.15, 10.0, 0.0)                    # a wild pair caps the speed, keeps the direction
    assert m.predict(0.2)[0] == pytest.approx(10.0 + 4.0 * 0.05)


def test_a_fix_inside_a_mapped_obstacle_is_refused():
    # A drone cannot be inside a wall: a fit that lands there matched the beams to the wrong faces.
    import numpy as np

    from skypilot.grid import GridMap
    from skypilot.localization import SignedDistanceField
    from skypilot.localization.scan_matcher import MatcherConfig, inside_obstacle_m

    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True  # the e2e field's bar: cells (1..3, 2), 2 m cells
    sdf = SignedDistanceField.from_grid(GridMap(obstacles=obstacles, resolution=2.0))
    assert inside_obstacle_m(sdf, (5.0, 5.0)) > 0.5  # centre of cell (2, 2)
    assert inside_obstacle_m(sdf, (1.0, 1.0)) == 0.0  # a free cell
    assert MatcherConfig().max_inside_obstacle_m == 0.25


def test_prior_track_gives_the_estimate_of_the_scans_own_instant():
    from skypilot.localization.motion import PriorTrack

    track = PriorTrack(horizon_s=1.0, max_extrapolate_s=0.3)
    assert track.at(0.0) is None and track.newest is None
    for t in (0.0, 0.1, 0.3, 0.2):  # out of order, as best-effort DDS may deliver
        track.add(t, 10.0 * t, 1.0)
    assert track.at(0.1) == (1.0, 1.0)                       # exact stamp
    assert track.at(0.25) == pytest.approx((2.5, 1.0))       # between two: interpolated
    assert track.at(0.5) == (3.0, 1.0)                       # a little past the newest: held
    assert track.at(0.7) is None                             # long past it: stale, no seed
    assert track.at(-0.1) == (0.0, 1.0)                      # a little before it: the oldest
    assert track.at(-0.4) is None                            # long before it: no seed
    track.add(0.3, 5.0, 5.0)                                 # a repeated stamp replaces
    assert track.at(0.3) == (5.0, 5.0) and track.newest == 0.3
    track.add(1.25, 0.0, 0.0)                                # the horizon drops what is older than 1 s
    assert track.at(-0.2) is None and track.at(0.2) == (5.0, 5.0) and track.at(0.3) == (5.0, 5.0)


def test_a_scan_that_waited_is_seeded_where_it_was_cast():
    # The flaky-mission defect: the localizer seeded a scan that waited 0.3 s in its queue with
    # the autopilot's newest estimate, 1.2 m ahead at 4 m/s, and on the e2e test's 6 x 5 field
    # of 2 m cells the fit snapped one cell along (28 of 100 cell/heading cases here).
    # Seeded with the estimate of the scan's own stamp it fixes to centimetres.
    from skypilot.localization.motion import PriorTrack

    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True
    obstacles[0, 4] = obstacles[4, 0] = True
    grid = GridMap(obstacles=obstacles, resolution=2.0)
    sdf = SignedDistanceField.from_grid(grid)
    x, y, yaw = 5.0, 1.0, 0.0  # centre of cell (2, 0), flying east
    scan = simulate_scan(grid, x, y, yaw, RadarModel(beams=72), np.random.default_rng(0))
    track = PriorTrack()
    for k in range(7):  # 4 m/s east, 20 Hz, from the scan's instant on
        track.add(k * 0.05, x + 0.2 * k, y)
    cfg = MatcherConfig(search_radius_m=0.5, min_inlier_ratio=0.8)  # the node's defaults
    fix = localize(sdf, scan, yaw, track.at(0.0), cfg)
    assert math.hypot(fix.x - x, fix.y - y) < 0.05
    stale = localize(sdf, scan, yaw, track.at(track.newest), cfg)  # what the node used to do
    assert math.hypot(stale.x - x, stale.y - y) > 1.0
