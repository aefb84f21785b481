"""End to end: a whole simulated mission through the real graph over DDS and MAVLink/UDP."""

from __future__ import annotations

import json

import numpy as np
import pytest
from skypilot.coverage import validate_plan
from skypilot.errors import RefusedInputError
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
    # a 30-40 s mission; its time limit only bounds a failing run (at a load of 33 on 2 cores the
    # real-time graph took over 90 s and the test failed on coverage, not on anything it checks)
    report = run_mission(str(tmp_path / "field.yaml"), (0, 0), "cover everything, never enter (5, 4)",
                         time_scale=2.0, speed=2.0, timeout_s=300.0, out_dir=tmp_path / "out", quiet=True)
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


def _field(tmp_path):
    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True
    obstacles[0, 4] = obstacles[4, 0] = True
    save_map(GridMap(obstacles=obstacles, resolution=2.0), tmp_path / "field.yaml")
    return obstacles, str(tmp_path / "field.yaml")


def _external_vehicle(cell, **kw):
    """A PX4-like vehicle the demo does not start: home at the centre of ``cell`` of the field
    (the field's origin is PX4 SITL's home, as scripts/px4_sitl.sh puts PX4's)."""
    from skypilot.mavlink.frames import FieldFrame, GeoPoint
    from skypilot.sim.vehicle import PX4_SITL_HOME, SimConfig, SimVehicle
    frame = FieldFrame(geo_origin=PX4_SITL_HOME, resolution=2.0, origin=(0.0, 0.0))
    lat, lon = frame.enu_to_geo(2.0 * cell[0] + 1.0, 2.0 * cell[1] + 1.0)
    return SimVehicle(SimConfig(url="udpin:127.0.0.1:0", home=GeoPoint(lat, lon, PX4_SITL_HOME.alt_m),
                                **kw)).start()


@pytest.mark.slow  # about 30 s: a 25-cell mission in real time
def test_the_demo_flies_an_external_autopilot_with_the_same_graph(tmp_path):
    obstacles, field = _field(tmp_path)
    # as PX4 right after boot: it refuses to arm until its estimator settles (3 s here)
    vehicle = _external_vehicle((0, 0), max_speed_m_s=4.0, estimator_startup_s=3.0,
                                params={"EKF2_HGT_REF": 2, "EKF2_RNG_CTRL": 2})
    url = vehicle.url_for_client
    try:
        report = run_mission(field, (0, 0), "", time_scale=1.0, speed=4.0, timeout_s=120.0,
                             out_dir=tmp_path / "out", quiet=True, record="", autopilot=url)
        assert vehicle.received["SET_POSITION_TARGET_LOCAL_NED"] > 0  # it flew that vehicle
        assert vehicle.sim_time >= 3.0 and vehicle.mode_changes
    finally:
        vehicle.stop()
    assert report.covered, report
    assert report.collisions == 0 and report.autopilot == url
    assert len(set(report.trajectory)) == 30 - 5
    assert validate_plan(GridMap(obstacles=obstacles), report.trajectory[0], report.trajectory[1:]) == []
    assert "landed and disarmed" in report.messages[-1]
    assert 0 < report.s_per_cell
    saved = json.loads((tmp_path / "out" / "mission.json").read_text())
    assert saved["autopilot"] == url and saved["s_per_cell"] == report.s_per_cell


def test_an_external_vehicle_outside_the_start_cell_is_refused_in_one_line(tmp_path):
    _, field = _field(tmp_path)
    # an exact estimate (no GNSS error): the refusal names the cell the vehicle stands in
    vehicle = _external_vehicle((2, 0), estimator_startup_s=0.0, gps_error_m=0.0, gps_error_swing_m=0.0)
    try:
        with pytest.raises(RefusedInputError, match=r"in cell \(2, 0\), not in the start cell \(0, 0\)"):
            run_mission(field, (0, 0), "", time_scale=1.0, speed=2.0, timeout_s=30.0, out_dir=None,
                        quiet=True, record="", autopilot=vehicle.url_for_client)
        assert vehicle.received["SET_POSITION_TARGET_LOCAL_NED"] == 0 and not vehicle.mode_changes
    finally:
        vehicle.stop()
