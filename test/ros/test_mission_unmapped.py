"""End to end with a world that differs from the map: unmapped obstacles are detected from the
radar, mapped and flown round, through the real graph over DDS and MAVLink/UDP."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from skypilot.grid import GridMap, load_map, save_map
from skypilot_bringup.mission_demo import run_mission

pytestmark = pytest.mark.ros

REPO = Path(__file__).resolve().parents[2]


def _check(report, unmapped):
    assert report.collisions == 0, report  # against the truth map, by the simulated vehicle
    assert report.covered and report.reachable_coverage_rate >= 0.99, report
    assert not set(unmapped) & set(report.trajectory)
    assert [tuple(d["cell"]) for d in report.detections] == sorted(unmapped)
    for d in report.detections:
        assert d["detected"] and d["detected_before_adjacent"], d
        assert d["distance_m"] > 2.0


def test_an_unmapped_obstacle_is_seen_and_flown_round(tmp_path):
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True  # the field of test_mission_e2e: a bar, two corner cells
    obstacles[0, 4] = obstacles[4, 0] = True
    save_map(GridMap(obstacles=obstacles, resolution=2.0), tmp_path / "field.yaml")
    unmapped = [(4, 3)]  # north-east of the bar; the prior map has it free
    # timeout_s only bounds a failing run (at a load of 33 the real-time graph ran out of 90 s at CR 0.92)
    report = run_mission(str(tmp_path / "field.yaml"), (0, 0), "", time_scale=2.0, speed=2.0, timeout_s=300.0,
                         out_dir=tmp_path / "out", quiet=True, unmapped=unmapped, record="")
    _check(report, unmapped)
    saved = json.loads((tmp_path / "out" / "mission.json").read_text())
    assert saved["unmapped"] == [[4, 3]] and saved["collisions"] == 0
    assert saved["detection_log"][0]["cell"] == [4, 3]
    truth_free = {(x, y) for x in range(6) for y in range(5) if not obstacles[y, x]} - set(unmapped)
    # every free cell of the truth map was covered; the trajectory is the mapper's, from radar
    # fixes: under heavy load a lagging fix once put 2 extra (obstacle) cells in it, with no
    # collision by the vehicle (noted for the localization work)
    assert truth_free <= set(map(tuple, saved["trajectory"]))
    assert (tmp_path / "out" / "mission.png").stat().st_size > 10_000


@pytest.mark.slow
def test_seeded_missions_on_the_sample_field(tmp_path):
    # The first missions of skypilot bench unmapped-missions (1, 2 and 3 unmapped cells), in this process.
    from skypilot.bench.studies.unmapped_missions import mission_cells

    sample = str(REPO / "config" / "maps" / "sample_field.yaml")
    grid = load_map(sample)
    for i in range(3):
        cells = mission_cells(grid, i, 0)
        report = run_mission(sample, (0, 0), "", time_scale=2.0, speed=2.0, timeout_s=180.0, out_dir=None,
                             quiet=True, unmapped=cells)
        _check(report, cells)
