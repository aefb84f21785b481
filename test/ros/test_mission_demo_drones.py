"""mission_demo --drones N: 1 is the single-drone demo; 2-4 fly the fleet demo (skypilot_fleet)."""

from __future__ import annotations

from pathlib import Path

import pytest

pytestmark = pytest.mark.ros
fleet_demo = pytest.importorskip("skypilot_fleet.fleet_demo", reason="skypilot_fleet is built by make setup")
from skypilot_bringup import mission_demo  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
SAMPLE = str(REPO / "config" / "maps" / "sample_field.yaml")


@pytest.mark.parametrize("extra, message", [
    (["--drones", "0"], "--drones must be 1 (this demo) or 2-4 (the fleet demo), got 0"),
    (["--drones", "2", "--autopilot", "udpin:0.0.0.0:14540"], "--autopilot: for one drone only"),
    (["--drones", "3", "--unmapped", "5,5", "--start", "1,0"], "--unmapped, --start: for one drone only"),
])
def test_a_fleet_with_a_single_drone_option_is_refused_in_one_line(extra, message, capsys):
    with pytest.raises(SystemExit) as exit_:
        mission_demo.main(["mission_demo", "--map", SAMPLE, *extra])
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and message in err and "Traceback" not in err, err


def test_drones_2_hands_the_fleet_demo_its_arguments(monkeypatch, capsys, tmp_path):
    seen: list[list[str]] = []
    monkeypatch.setattr(fleet_demo, "main", lambda argv: seen.append(argv) or 0)
    out = str(tmp_path / "fleet")
    assert mission_demo.main(["mission_demo", "--map", SAMPLE, "--drones", "2", "--out", out,
                              "--instruction", "cover the whole field", "--view", "--time-scale", "2"]) == 0
    assert seen == [["--drones", "2", "--map", SAMPLE, "--out", out, "--instruction", "cover the whole field",
                     "--port-base", "0"]]
    assert "--time-scale, --view not used by the fleet demo" in capsys.readouterr().out


@pytest.mark.slow  # two simulated drones over the sample field: about 60-90 s on the loaded 2-core machine
def test_drones_2_flies_the_fleet_and_covers_the_field(tmp_path, capsys):
    out = tmp_path / "fleet"
    assert mission_demo.main(["mission_demo", "--map", SAMPLE, "--drones", "2", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "uav1:" in text and "uav2:" in text, text[-2000:]
    assert (out / "bag").is_dir()
