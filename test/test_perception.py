"""Radar perception: log-odds occupancy from scans, coverage-cell promotion, bad scans, the real
Intel-lab log, and the truth-map pieces of the simulation."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from skypilot.coverage import reachable_coverage_rate
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap, load_map
from skypilot.localization import Scan
from skypilot.localization.carmen import read_flaser
from skypilot.perception import (
    LogOddsGrid,
    ObstacleMapper,
    OccupancyConfig,
    PromotionConfig,
    ScanRejected,
    scan_from_fields,
)
from skypilot.perception.evaluation import adjacent, unmapped_outcomes
from skypilot.perception.world import flat_cells, parse_cells, seed_unmapped, with_obstacles
from skypilot.session import reachable_grid
from skypilot.sim.radar import RadarModel, simulate_scan


@pytest.fixture(scope="module")
def prior() -> GridMap:
    return load_map(Path(__file__).resolve().parents[1] / "config" / "maps" / "sample_field.yaml")


def _one_beam(r: float, range_max: float = 10.0) -> Scan:
    return Scan(ranges=np.array([r]), angle_min=0.0, angle_increment=0.1, range_min=0.1, range_max=range_max)


def test_a_beam_clears_what_it_crosses_and_marks_where_it_ends():
    grid = LogOddsGrid.covering(0.0, 0.0, 10.0, 2.0, OccupancyConfig(resolution_m=0.5))
    grid.integrate(_one_beam(6.2), 0.25, 1.25, 0.0)  # east along row 2, hit at x = 6.45
    row = grid.values[2]
    hit_col = int((6.45 + 0.25) // 0.5)  # binned half a pixel past the endpoint
    assert row[hit_col] == pytest.approx(math.log(0.7 / 0.3), rel=1e-5)
    assert np.all(row[:hit_col - 1] == pytest.approx(math.log(0.4 / 0.6), rel=1e-5))
    assert np.all(row[hit_col + 1:] == 0.0)  # behind the hit: unknown
    assert np.all(grid.values[[0, 1, 3]] == 0.0)  # other rows untouched
    assert grid.occupied()[2, hit_col] and not grid.free()[2, 0]  # one miss: P 0.4, not yet confidently free
    grid.integrate(_one_beam(6.2), 0.25, 1.25, 0.0)
    assert grid.free()[2, :hit_col - 1].all()


def test_each_pixel_moves_once_per_scan_and_values_clamp():
    cfg = OccupancyConfig(resolution_m=0.5)
    grid = LogOddsGrid.covering(0.0, 0.0, 10.0, 2.0, cfg)
    many = Scan(ranges=np.full(50, 6.2), angle_min=0.0, angle_increment=0.0, range_min=0.1, range_max=10.0)
    grid.integrate(many, 0.25, 1.25, 0.0)  # 50 identical beams: one update, as one beam
    assert grid.values[2].max() == pytest.approx(math.log(0.7 / 0.3), rel=1e-5)
    for _ in range(100):
        grid.integrate(_one_beam(6.2), 0.25, 1.25, 0.0)
    assert grid.values.max() == pytest.approx(math.log(0.97 / 0.03), rel=1e-5)
    assert grid.values.min() == pytest.approx(math.log(0.12 / 0.88), rel=1e-5)


def test_rep117_beams():
    cfg = OccupancyConfig(resolution_m=0.5)
    for r, expect_hit, expect_clear in ((np.nan, False, False), (-np.inf, False, False), (0.05, False, False),
                                        (np.inf, False, True), (10.0, False, True), (50.0, False, True)):
        grid = LogOddsGrid.covering(0.0, 0.0, 12.0, 2.0, cfg)
        info = grid.integrate(_one_beam(r), 0.25, 1.25, 0.0)
        assert (grid.values > 0).any() == expect_hit, r
        assert (grid.values < 0).any() == expect_clear, r
        assert info.hits == 0
    grid = LogOddsGrid.covering(0.0, 0.0, 12.0, 2.0, cfg)
    grid.integrate(_one_beam(np.inf), 0.25, 1.25, 0.0)
    assert (grid.values[2, :20] < 0).all() and not grid.values[2, 21:].any()  # cleared to range_max 10 m only
    quiet = LogOddsGrid.covering(0.0, 0.0, 12.0, 2.0, OccupancyConfig(resolution_m=0.5, no_return_clears=False))
    quiet.integrate(_one_beam(np.inf), 0.25, 1.25, 0.0)
    assert not quiet.values.any()


def test_bad_configs_and_poses_are_refused():
    with pytest.raises(RefusedInputError, match="p_miss < 0.5 < p_hit"):
        OccupancyConfig(p_hit=0.4).validate()
    with pytest.raises(RefusedInputError, match="occupied_thresh"):
        OccupancyConfig(occupied_thresh=0.3).validate()
    with pytest.raises(RefusedInputError, match="must divide"):
        ObstacleMapper(GridMap(np.zeros((3, 3), bool)), OccupancyConfig(resolution_m=0.3))
    grid = LogOddsGrid.covering(0.0, 0.0, 4.0, 4.0)
    with pytest.raises(RefusedInputError, match="finite"):
        grid.integrate(_one_beam(1.0), float("nan"), 1.0, 0.0)


def test_scan_fields_are_checked():
    ok = scan_from_fields([1.0, 2.0, 3.0], -0.1, 0.1, 0.1, 0.1, 10.0)
    assert ok.ranges.size == 3
    cases = [
        (([1.0, 2.0, 3.0], -0.1, 0.5, 0.1, 0.1, 10.0), "angles", "disagree"),
        (([1.0, 2.0, 3.0], -0.1, 0.1, 0.0, 0.1, 10.0), "angles", "increment is 0"),
        (([1.0, -2.0, 3.0], -0.1, 0.1, 0.1, 0.1, 10.0), "negative", "negative range"),
        (([1.0, 2.0, 3.0], float("nan"), 0.1, 0.1, 0.1, 10.0), "malformed", "not finite"),
        (([1.0] * 400, 0.0, 399 * 0.02, 0.02, 0.1, 10.0), "angles", "more than one turn"),
        (([], 0.0, 0.0, 0.1, 0.1, 10.0), "malformed", "1-D array"),
    ]
    for args, reason, text in cases:
        with pytest.raises(ScanRejected, match=text) as info:
            scan_from_fields(*args)
        assert info.value.reason == reason
    assert scan_from_fields([1.0, -np.inf, np.nan], -0.1, 0.1, 0.1, 0.1, 10.0).ranges.size == 3  # REP-117 values are fine


def _fly(truth: GridMap, mapper: ObstacleMapper, rng: np.random.Generator, scans: int, pose_sigma: float = 0.03) -> None:
    model = RadarModel(noise_std_m=0.02, dropout=0.02)
    cells = truth.free_cells()
    for _ in range(scans):
        c = cells[rng.integers(len(cells))]
        x, y = np.add(truth.cell_center(c), rng.uniform(-0.9, 0.9, 2))
        yaw = rng.uniform(-math.pi, math.pi)
        scan = simulate_scan(truth, x, y, yaw, model, rng)
        e = rng.normal(0.0, pose_sigma, 2)
        mapper.integrate(scan, x + e[0], y + e[1], yaw + rng.normal(0.0, 0.005))


def test_unmapped_cells_are_promoted_and_nothing_else(prior):
    # 8 worlds, 3 unmapped cells each, noisy radar and 3 cm pose noise: exactly the unmapped cells
    rng = np.random.default_rng(0)
    for _ in range(8):
        unmapped = seed_unmapped(prior, 3, rng, start=(0, 0))
        truth = with_obstacles(prior, unmapped)
        mapper = ObstacleMapper(prior)
        _fly(truth, mapper, rng, 150)
        assert mapper.detected == set(unmapped)
        assert np.array_equal(mapper.grid.obstacles, truth.obstacles)
        assert {d.cell for d in mapper.detections if not d.cleared} == set(unmapped)
        assert all(0 < d.distance_m < 30 for d in mapper.detections)


def test_prior_obstacles_stay_unless_clearing_is_allowed(prior):
    # The world lacks a prior obstacle (3, 7): kept by default, lifted with allow_clearing_prior.
    obstacles = prior.obstacles.copy()
    obstacles[7, 3] = False
    world = GridMap(obstacles=obstacles, resolution=2.0)
    rng = np.random.default_rng(1)
    keep = ObstacleMapper(prior)
    _fly(world, keep, rng, 200)
    assert not keep.grid.is_free((3, 7)) and keep.detected == set()
    lift = ObstacleMapper(prior, promotion=PromotionConfig(allow_clearing_prior=True))
    _fly(world, lift, rng, 200)
    assert lift.grid.is_free((3, 7))
    assert np.array_equal(lift.grid.obstacles, world.obstacles)
    assert any(d.cleared and d.cell == (3, 7) for d in lift.detections)


def test_bad_scans_change_nothing_and_are_counted(prior):
    mapper = ObstacleMapper(prior)
    before = mapper.occupancy.values.copy()
    scan = simulate_scan(prior, 5.0, 5.0, 0.0)
    for bad in (Scan(ranges=np.full(72, np.nan), angle_min=-math.pi, angle_increment=0.087),
                Scan(ranges=np.full(72, -np.inf), angle_min=-math.pi, angle_increment=0.087)):
        with pytest.raises(ScanRejected, match="none of the scan's 72 beams"):
            mapper.integrate(bad, 5.0, 5.0, 0.0)
    for x, y, yaw, text in ((float("nan"), 5.0, 0.0, "not finite"), (5.0, 5.0, float("inf"), "not finite"),
                            (500.0, 5.0, 0.0, "outside the map")):
        with pytest.raises(ScanRejected, match=text):
            mapper.integrate(scan, x, y, yaw)
    assert np.array_equal(mapper.occupancy.values, before)
    assert mapper.scans == 0
    assert dict(mapper.rejected) == {"empty": 2, "poses": 3}


def test_the_vehicles_own_cell_is_never_promoted(prior):
    # Returns all round at 0.5 m from the centre of free cell (3, 2): whatever a bad pose says,
    # the vehicle is in that cell, so it is not solid. At 1.5 m they fall in the neighbours.
    mapper = ObstacleMapper(prior, promotion=PromotionConfig(min_occupied_pixels=1))
    ring = lambda r: Scan(ranges=np.full(360, r), angle_min=-math.pi, angle_increment=2 * math.pi / 360)  # noqa: E731
    mapper.integrate(ring(0.5), 7.0, 5.0, 0.0)
    assert mapper.detected == set()
    mapper.integrate(ring(1.5), 7.0, 5.0, 0.0)
    assert {(4, 2), (2, 2), (3, 3), (3, 1)} <= mapper.detected and (3, 2) not in mapper.detected


INTEL_CONFIG = OccupancyConfig(resolution_m=0.1, p_miss=0.45, hit_splat=True)  # the lidar's settings (docs/perception.md)


def test_intel_lab_odd_scans_against_even_scans_at_10cm(real_data):
    """Occupancy from the odd scans of the real Intel-lab log, cell by cell against the same
    mapping of the even scans (the reference), at 10 cm pixels with the SLAM-corrected poses."""
    carmen = real_data / "carmen" / "intel-corrected.log.gz"
    if not carmen.is_file():
        pytest.skip(f"real lidar log not found at {carmen}")
    scans = list(read_flaser(carmen))
    figures = {}
    for name, cfg in (("splat", INTEL_CONFIG), ("binned", OccupancyConfig(resolution_m=0.1))):
        maps = []
        for part in (scans[1::2], scans[0::2]):
            grid = LogOddsGrid.covering(-30.0, -40.0, 30.0, 20.0, cfg)
            for s in part:
                grid.integrate(s.scan, s.x, s.y, s.theta)
            maps.append(grid.occupied())
        pred, ref = maps
        tp = int((pred & ref).sum())
        figures[name] = (tp / pred.sum(), tp / ref.sum(), int(pred.sum()))
    # Measured 2026-12-16: splat precision 0.911, recall 0.912 (8,087 / 8,083 occupied pixels);
    # binned (the whole hit in one pixel, p_miss 0.4) 0.835 / 0.832: a wall on a pixel border
    # goes to either side at the noise's whim, differently in the two halves.
    precision, recall, n = figures["splat"]
    assert precision >= 0.9 and recall >= 0.8, figures
    assert 6000 < n < 10000
    assert figures["binned"][0] < precision


def test_a_splatted_hit_is_shared_and_capped():
    cfg = OccupancyConfig(resolution_m=1.0, hit_splat=True, hit_depth_m=0.0)
    grid = LogOddsGrid.covering(0.0, 0.0, 10.0, 4.0, cfg)
    # a return at (5.0, 2.0): the corner of four pixels, a quarter of a hit each
    grid.integrate(Scan(ranges=np.array([4.5]), angle_min=0.0, angle_increment=0.1, range_min=0.1, range_max=9.0),
                   0.5, 2.0, 0.0)
    l_hit = math.log(0.7 / 0.3)
    assert grid.values[1:3, 4:6] == pytest.approx(np.full((2, 2), 0.25 * l_hit), rel=1e-4)
    # eight returns on one pixel centre in one scan: one full hit, not eight
    grid = LogOddsGrid.covering(0.0, 0.0, 10.0, 4.0, cfg)
    grid.integrate(Scan(ranges=np.full(8, 5.0), angle_min=0.0, angle_increment=0.0, range_min=0.1, range_max=9.0),
                   0.5, 2.5, 0.0)
    assert grid.values[2, 5] == pytest.approx(l_hit, rel=1e-4)


def test_world_helpers(prior):
    assert parse_cells("3,4;6,7") == [(3, 4), (6, 7)] and parse_cells("") == []
    with pytest.raises(RefusedInputError, match="X,Y integers"):
        parse_cells("3;4")
    assert flat_cells([-1, -1]) == [] and flat_cells([1, 2, 3, 4]) == [(1, 2), (3, 4)]
    with pytest.raises(RefusedInputError, match="pairs"):
        flat_cells([1, 2, 3])
    with pytest.raises(RefusedInputError, match="outside|unmapped"):
        with_obstacles(prior, [(10, 0)])
    cells = seed_unmapped(prior, 3, np.random.default_rng(5), start=(0, 0))
    assert len(set(cells)) == 3 and all(prior.is_free(c) and max(c) > 1 for c in cells)
    assert seed_unmapped(prior, 3, np.random.default_rng(5), start=(0, 0)) == cells  # seeded


def test_walled_in_cells_leave_the_plan_and_the_coverage_rate():
    grid = GridMap.from_text("""
        ..#..
        .##..
        .....
    """)
    # (0, 2) and (1, 2) are walled in once (0, 1) is an obstacle too
    walled = with_obstacles(grid, [(0, 1)])
    assert reachable_grid(walled, (4, 0)).free_count == walled.free_count - 2
    assert reachable_grid(walled, (4, 0)).obstacles[2, :2].all()
    assert reachable_grid(grid, (4, 0)) is grid
    flown = [c for c in walled.free_cells() if c not in ((0, 2), (1, 2))]
    assert reachable_coverage_rate(walled, flown, (4, 0)) == 1.0
    assert reachable_coverage_rate(walled, flown[:5], (4, 0)) == pytest.approx(5 / len(flown))


def test_outcomes_say_whether_detection_came_before_adjacency():
    trajectory = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (4, 1)]
    log = [{"cell": [5, 2], "distance_m": 6.0, "trajectory_len": 2},
           {"cell": [3, 2], "distance_m": 2.0, "trajectory_len": 6}]
    out = {o.cell: o for o in unmapped_outcomes([(5, 2), (3, 2), (9, 9)], log, trajectory)}
    assert out[(5, 2)].detected_before_adjacent and out[(5, 2)].first_adjacent_step == 5
    assert not out[(3, 2)].detected_before_adjacent  # (4, 1), next to it, was entered at step 5: too late
    assert out[(3, 2)].first_adjacent_step == 5 and not out[(3, 2)].entered
    assert not out[(9, 9)].detected and not out[(9, 9)].detected_before_adjacent
    assert adjacent((0, 0), (1, 1)) and not adjacent((0, 0), (2, 1)) and not adjacent((1, 1), (1, 1))


def test_the_simulated_vehicle_collides_with_the_truth_map_not_the_prior(prior):
    from skypilot.sim.vehicle import SimConfig, SimVehicle

    truth = with_obstacles(prior, [(5, 5)])
    sim = SimVehicle(SimConfig(url="udpin:127.0.0.1:0", truth_map=truth, truth_home_enu=(1.0, 1.0)))
    sim.landed = False
    for t, ned in enumerate(([10.0, 10.0, -0.8], [10.5, 10.0, -0.8], [0.0, 0.0, -0.8], [10.0, 10.0, -0.8])):
        sim.pos = ned  # north 10, east 10 from home (1, 1) ENU: (11, 11) m, cell (5, 5)
        sim._check_collision(float(t))
    assert sim.collisions == 2 and sim.collision_cells == ((5, 5), (5, 5))  # two entries, not four samples
    assert any("Collision" in text for text in sim.statustexts)
    sim.landed, sim.pos = True, [0.0, 0.0, 0.0]
    sim._check_collision(5.0)
    assert sim.collisions == 2
    with pytest.raises(RefusedInputError, match="truth_map must be a GridMap"):
        SimVehicle(SimConfig(truth_map="field.yaml"))


def test_the_localizer_leaves_returns_from_unmapped_obstacles_out(prior):
    # The vehicle in (4, 5), an unmapped obstacle east and north of it, the SDF of the prior map
    # only (before perception merges them): a large share of its returns fit nothing.
    from skypilot.localization import LocalizationError, MatcherConfig, SignedDistanceField, localize

    truth = with_obstacles(prior, [(5, 5), (4, 6)])
    sdf = SignedDistanceField.from_grid(prior)
    rng = np.random.default_rng(0)
    tolerant = MatcherConfig(min_inlier_ratio=0.8, search_radius_m=0.5)
    strict = MatcherConfig(min_inlier_ratio=0.8, search_radius_m=0.5, unmapped_m=1e9, max_unmapped_ratio=1.0)
    results: dict[str, list[float]] = {"tolerant": [], "strict": []}
    unmapped_seen = []
    for _ in range(20):
        x, y = 9.0 + rng.uniform(-0.7, 0.7), 11.0 + rng.uniform(-0.7, 0.7)
        yaw = rng.uniform(-math.pi, math.pi)
        scan = simulate_scan(truth, x, y, yaw, RadarModel(noise_std_m=0.02), rng)
        for name, cfg in (("tolerant", tolerant), ("strict", strict)):
            try:
                fix = localize(sdf, scan, yaw, (x + 0.2, y - 0.2), cfg)
            except LocalizationError:
                continue
            results[name].append(math.hypot(fix.x - x, fix.y - y))
            if name == "tolerant":
                unmapped_seen.append(fix.unmapped)
    # Measured (seeded): tolerant 14 of 20 fixed, median 6.6 cm, the rest refused; strict 0 of 20
    assert len(results["tolerant"]) >= 12 and np.median(results["tolerant"]) < 0.1
    assert len(results["strict"]) <= 3
    assert min(unmapped_seen) > 0
