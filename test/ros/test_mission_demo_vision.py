"""mission_demo --vision: refused without an autopilot, and a report counted by SIH's truth says so
(collisions and no-fly entries from the truth track, not from the flown cells)."""

from __future__ import annotations

import json

import pytest
from skypilot.grid import load_map
from skypilot_bringup import mission_demo
from skypilot_bringup.mission_report import FlownField, MissionReport, judged_by_truth, print_summary, write_outputs

pytestmark = pytest.mark.ros
MS = 1_000_000


def test_vision_without_an_autopilot_is_refused_in_one_line(sample_map, capsys):
    with pytest.raises(SystemExit) as exc:
        mission_demo.main(["mission_demo", "--map", str(sample_map), "--vision"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "--vision flies PX4 SIH on the radar localizer: it needs --autopilot URL" in err
    assert "Traceback" not in err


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
