"""Three simulated drones fly the sample field together over real rclpy / Fast DDS
(``skypilot_fleet.fleet_graph``): each its own vehicle on its own UDP port, bridge, coverage
mapper and planner under /uav1../uav3, the fleet_coordinator giving each planner its part.
Every free cell is covered, every flown track is valid, every drone lands, and no two drones
are ever in one cell at once in what the vehicles flew (their true positions, sampled
together): the coordinator sends each drone its plan in segments, so a drone waits in its cell
until the other has passed (whether plans sent whole meet depends on the drones' start times:
5 conflicts flown at load 14, none at load 3; test_fleet_gate.py holds that case fixed). With
uav2's link closed mid-mission the other two cover its cells."""

from __future__ import annotations

import pytest

from skypilot.coverage import validate_plan
from skypilot.grid import load_map

pytestmark = [pytest.mark.ros, pytest.mark.slow]
rclpy = pytest.importorskip("rclpy")
fleet_graph = pytest.importorskip("skypilot_fleet.fleet_graph", reason="skypilot_fleet not built: make setup")

STARTS = [(0, 0), (1, 0), (2, 0)]


@pytest.fixture
def fleet(sample_map):
    context = rclpy.Context()
    rclpy.init(context=context)
    graph = fleet_graph.FleetGraph(context, load_map(sample_map), str(sample_map), STARTS, port_base=0)
    try:
        yield graph
    finally:
        graph.close()
        rclpy.shutdown(context=context)
        context.destroy()


def test_three_drones_cover_the_sample_field_and_land(fleet):
    flight = fleet.fly()
    grid = fleet.grid
    assert flight.covered >= set(grid.free_cells())
    assert flight.plan_sets and all(p["valid"] and p["conflicts_left"] == 0 for p in flight.plan_sets)
    for name, track in flight.tracks.items():
        assert validate_plan(grid, track[0], track[1:]) == [], name  # no collision, no jump
        assert len(set(track)) > 10, name  # every drone did a share
    assert set(flight.modes.values()) == {"AUTO.LAND"}, flight.modes
    assert len(flight.samples) > 100 and any(len(c) == 3 for _, c in flight.samples)
    assert [c.describe() for c in flight.flown_conflicts()] == []
    assert sum(d["waits"] for d in flight.gate.values()) >= 1  # some drone was stopped short of a cell


def test_a_drone_cut_off_the_others_cover_its_cells(fleet):
    flight = fleet.fly(cut="uav2")
    assert flight.covered >= set(fleet.grid.free_cells())
    assert any(p["lost"] == ["uav2"] and p["drones"] == ["uav1", "uav3"] for p in flight.plan_sets)
    assert flight.modes["uav1"] == flight.modes["uav3"] == "AUTO.LAND"
    assert [c.describe() for c in flight.flown_conflicts()] == []
    assert flight.gate["uav2"]["lost"]
