"""fleet_demo (the entry point ``mission_demo --drones N`` calls) flies two simulated drones on
their own MAVLink ports and records the whole fleet in one bag: every drone's graph (state,
coverage, its planner's plans and the segments the coordinator sent its bridge) and the
coordinator's plan sets and gate, read back from the MCAP file."""

from __future__ import annotations

import pytest

from skypilot.bags.reader import bag_topics

pytestmark = [pytest.mark.ros, pytest.mark.slow]
pytest.importorskip("rclpy")
fleet_demo = pytest.importorskip("skypilot_fleet.fleet_demo", reason="skypilot_fleet not built: make setup")


def test_fleet_demo_records_the_whole_fleet(tmp_path, sample_map, capsys):
    out = tmp_path / "fleet"
    assert fleet_demo.main(["--drones", "2", "--map", str(sample_map), "--port-base", "0", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "CR 100.00%" in printed and "conflicts flown 0" in printed and "collisions 0" in printed
    topics = bag_topics(next(out.glob("**/bag")))
    for ns in ("/uav1", "/uav2"):
        for name in ("vehicle_state", "coverage_map", "fleet_coverage_map", "planned_path", "path_plan", "vehicle_pose"):
            assert topics.get(f"{ns}/{name}", ("", 0))[1] > 0, f"{ns}/{name} not recorded"
    assert topics["/fleet/plan_set"][1] >= 1 and topics["/fleet/gate"][1] >= 1


def test_fleet_demo_refuses_bad_arguments_with_one_line(capsys):
    with pytest.raises(SystemExit) as exc:
        fleet_demo.main(["--drones", "9"])
    assert exc.value.code == 2 and "--drones must be 1-4" in capsys.readouterr().err
