"""mission_demo --vision: a report counted by the truth says so (collisions and no-fly entries from
the truth track, not from the flown cells), and the simulated PX4 flies the demo on the radar
localizer alone (GNSS off) with no entry by its truth."""

from __future__ import annotations

import json

import pytest
from skypilot_bringup.mission_report import FlownField, MissionReport, judged_by_truth, print_summary, write_outputs

from skypilot.grid import load_map

pytestmark = pytest.mark.ros
MS = 1_000_000


def _report(sample_map, track, fixes):
    grid = load_map(str(sample_map))
    entries, truth = judged_by_truth(track, fixes, fixes, grid, frozenset({(6, 1)}))
    trajectory = [(0, 0), (1, 0)]
    return grid, MissionReport(
        covered=True, coverage_rate=1.0, duplicate_rate=0.0, trajectory=trajectory, collisions=entries.obstacle,
        plans=1, elapsed_s=1.0, max_localization_error_m=0.0, vehicle_mode="AUTO.LAND",
        no_fly_entries=entries.no_fly, counted_by="SIH's truth", outside_entries=entries.outside, truth=truth)


def test_a_truth_entry_fails_the_mission_and_the_summary_says_it_was_counted_by_the_truth(sample_map, tmp_path,
                                                                                            capsys):
    grid = load_map(str(sample_map))
    no_fly_centre = grid.cell_center((6, 1))
    track = [(t * 40 * MS, 1.0 + 0.01 * t, 1.0, 0.8) for t in range(50)]
    track.append((50 * 40 * MS, no_fly_centre[0], no_fly_centre[1], 0.8))  # one sample in the no-fly cell
    fixes = [(t * 40 * MS + 60 * MS, t * 40 * MS, 1.0 + 0.01 * t, 1.0) for t in range(40)]
    grid, report = _report(sample_map, track, fixes)
    assert (report.collisions, report.no_fly_entries, report.outside_entries) == (0, 1, 0)
    assert report.truth["localizer"]["latency_s"]["p50"] == pytest.approx(0.06)
    assert print_summary(report, grid, str(tmp_path), False, 1.0, False) is False
    out = capsys.readouterr().out
    assert "no-fly entries 1, outside the field 0 (by SIH's truth)" in out
    assert "radar localizer (PX4's vision input) vs SIH's truth" in out and "latency p50 60.000" in out
    assert "MISSION INCOMPLETE" in out
    write_outputs(tmp_path, report, FlownField(grid, grid, frozenset({(6, 1)}), [], [], track=[], spec=None),
                  str(sample_map), (0, 0), "")
    written = json.loads((tmp_path / "mission.json").read_text())
    assert written["counted_by"] == "SIH's truth" and written["truth"]["entries"]["no_fly"] == 1


def test_a_clean_truth_passes_and_a_report_without_truth_says_by_the_estimate(sample_map, tmp_path, capsys):
    track = [(t * 40 * MS, 1.0 + 0.01 * t, 1.0, 0.8) for t in range(50)]
    grid, report = _report(sample_map, track, [])
    assert print_summary(report, grid, str(tmp_path), False, 1.0, False) is True
    assert "(by SIH's truth)" in capsys.readouterr().out
    plain = MissionReport(covered=True, coverage_rate=1.0, duplicate_rate=0.0, trajectory=[(0, 0), (1, 0)],
                          collisions=0, plans=1, elapsed_s=1.0, max_localization_error_m=0.0, vehicle_mode="x")
    assert print_summary(plain, grid, str(tmp_path), False, 1.0, False) is True
    assert "(by the estimate)" in capsys.readouterr().out


def test_an_external_autopilot_implies_the_vision_wiring_in_auto_and_hardware_can_turn_it_off():
    # make demo DEMO_AUTOPILOT=...: the radar from SIH's truth, the poses sent only if PX4 fuses them
    from skypilot_bringup.mission_demo import _checked, _parser

    def vision(*argv: str) -> str:
        parser = _parser()
        return _checked(parser, parser.parse_args(["--map", "m.yaml", *argv])).vision
    assert vision("--autopilot", "udpin:0.0.0.0:14540") == "auto"
    assert vision("--autopilot", "udpin:0.0.0.0:14540", "--vision", "off") == "off"  # DEMO_VISION=0
    assert vision("--autopilot", "udpin:0.0.0.0:14540", "--vision") == "on"  # DEMO_VISION=1, as before
    assert vision() == "off" and vision("--vision") == "on"  # the simulated vehicle: as before


def test_the_report_says_which_position_the_autopilot_flew_on(sample_map, tmp_path, capsys):
    from skypilot_bringup.mission_demo import _flew_on

    on_gnss = _flew_on({"wanted": False, "sent": 0, "refused": 0,
                        "reason": "vision auto: EKF2_EV_CTRL 0 fuses no horizontal position: not sent"})
    assert on_gnss == ("its own position estimate, no external vision (vision auto: EKF2_EV_CTRL 0 fuses no "
                       "horizontal position: not sent)")
    on_vision = _flew_on({"wanted": True, "sent": 2900, "refused": 3,
                          "reason": "vision auto: EKF2_EV_CTRL 1 fuses horizontal position: sent"})
    assert on_vision.startswith("the radar localizer's pose as external vision (2900 poses sent, 3 refused")
    assert _flew_on({}) == ""
    grid, report = _report(sample_map, [(t * 40 * MS, 1.0 + 0.01 * t, 1.0, 0.8) for t in range(50)], [])
    report.flew_on = on_vision
    print_summary(report, grid, str(tmp_path), False, 1.0, False)
    assert "the autopilot flew on the radar localizer's pose as external vision (2900" in capsys.readouterr().out
    write_outputs(tmp_path, report, FlownField(grid, grid, frozenset(), [], [], track=[], spec=None),
                  str(sample_map), (0, 0), "")
    assert json.loads((tmp_path / "mission.json").read_text())["flew_on"] == on_vision


@pytest.mark.slow  # about 45 s: a 25-cell mission at time scale 2
def test_the_simulated_px4_flies_the_demo_on_the_radar_localizer_alone_with_no_entry_by_its_truth(tmp_path):
    # GNSS off: PX4 has no position until the bridge streams the localizer's pose, and the
    # localizer sees the world from the vehicle's truth. A bridge that waits for PX4's position
    # before it streams, or a localizer seeded from PX4's estimate, never takes off here.
    import numpy as np
    from skypilot_bringup.mission_demo import run_mission

    from skypilot.grid import GridMap, save_map

    obstacles = np.zeros((5, 6), dtype=bool)
    obstacles[2, 1:4] = True  # structure for the radar to fix on (test_mission_e2e's field)
    obstacles[0, 4] = obstacles[4, 0] = True
    save_map(GridMap(obstacles=obstacles, resolution=2.0), tmp_path / "field.yaml")
    report = run_mission(str(tmp_path / "field.yaml"), (0, 0), "cover everything, never enter (5, 4)",
                         time_scale=2.0, speed=2.0, timeout_s=120.0, out_dir=tmp_path / "out", quiet=True,
                         record="", vision="auto")  # the simulated PX4 fuses vision (EKF2_EV_CTRL 1)
    assert report.covered, report
    assert report.flew_on.startswith("the radar localizer's pose as external vision"), report.flew_on
    assert report.counted_by == "the simulated PX4's truth"
    assert (report.collisions, report.no_fly_entries, report.outside_entries) == (0, 0, 0), report.truth
    loc = report.truth["localizer"]
    assert loc["at_stamp_m"]["n"] > 50 and loc["at_stamp_m"]["p50"] < 0.05  # fixes of the world, not of PX4
    assert report.truth["entries"]["airborne_samples"] > 100
