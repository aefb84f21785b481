"""End to end: a whole simulated mission through the real graph over DDS and MAVLink/UDP."""

from __future__ import annotations

import json

import numpy as np
import pytest
from skypilot.coverage import validate_plan
from skypilot.grid import GridMap, save_map
from skypilot_bringup.mission_demo import run_mission

pytestmark = pytest.mark.ros


def test_small_field_is_covered_without_collision_or_no_fly(tmp_path):
    # Enough structure that the radar sees at least 14 returns from every free cell: an open
    # field gives it nothing to fix a position on (the localizer refuses, it does not guess).
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True  # a bar in the middle
    obstacles[0, 4] = obstacles[4, 0] = True
    save_map(GridMap(obstacles=obstacles, resolution=2.0), tmp_path / "field.yaml")
    report = run_mission(str(tmp_path / "field.yaml"), (0, 0), "cover everything, never enter (5, 4)",
                         time_scale=2.0, speed=2.0, timeout_s=90.0, out_dir=tmp_path / "out", quiet=True)
    assert report.covered, report
    assert report.collisions == 0 and report.no_fly_entries == 0
    assert (5, 4) not in report.trajectory
    free = 30 - 5 - 1  # 6 x 5 cells, 5 obstacle cells, one no-fly cell
    assert len(set(report.trajectory)) == free
    assert validate_plan(GridMap(obstacles=obstacles), report.trajectory[0], report.trajectory[1:],
                         no_fly=[(5, 4)]) == []
    saved = json.loads((tmp_path / "out" / "mission.json").read_text())
    assert saved["entered_no_fly"] == [] and saved["collisions"] == 0
    assert (tmp_path / "out" / "mission.png").stat().st_size > 10_000
