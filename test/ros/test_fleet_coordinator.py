"""fleet_coordinator over two namespaced drones, real rclpy / Fast DDS: it merges what each drone
reports, gives each drone's planner a coverage map with the other's part marked covered, so
uav1's real planner node plans only its own part; a cell uav2 covers leaves uav1's map at once;
uav2's link lost hands every remaining cell to uav1; every plan set is reported valid with no
conflict left."""

from __future__ import annotations

import json

import numpy as np
import pytest
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.parameter import Parameter
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from skypilot_planner.conversions import cell_pose_msg, coverage_map_msg
from std_msgs.msg import Header, String

from skypilot.coverage import CoverageState
from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap, load_map

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip("rclpy")
coordinator_node = pytest.importorskip("skypilot_fleet.coordinator_node", reason="skypilot_fleet not built: make setup")

STARTS = {"uav1": (0, 0), "uav2": (7, 8)}


def _unvisited(msg: CoverageMap) -> set[tuple[int, int]]:
    return {(i % msg.width, i // msg.width) for i, (v, o) in enumerate(zip(msg.visit_counts, msg.obstacles)) if not v and not o}


def test_coordinator_splits_shares_and_hands_over(graph, sample_map):
    from skypilot_planner.planner_node import PlannerNode  # noqa: PLC0415

    grid = load_map(sample_map)
    coord = graph.add(coordinator_node.FleetCoordinatorNode(context=graph.context, parameter_overrides=[
        Parameter("drones", value=["uav1", "uav2"])]))
    planner = graph.add(PlannerNode(namespace="uav1", context=graph.context,
                                    cli_args=["--ros-args", "-r", "coverage_map:=fleet_coverage_map"],
                                    parameter_overrides=[Parameter("coverage_map_sources", value=["/fleet_coordinator"]),
                                                         Parameter("pose_sources", value=["/fleet_test_probe"]),
                                                         Parameter("operator_nodes", value=["/fleet_test_probe"]),
                                                         Parameter("replan_on_cell_change", value=False)]))
    probe = graph.node("fleet_test_probe")
    views: dict[str, list[CoverageMap]] = {"uav1": [], "uav2": []}
    plan_sets: list[dict] = []
    plans: list[PathPlan] = []
    for n in views:
        probe.create_subscription(CoverageMap, f"/{n}/fleet_coverage_map", views[n].append, LATCHED)
    probe.create_subscription(String, "/fleet/plan_set", lambda m: plan_sets.append(json.loads(m.data)), LATCHED)
    probe.create_subscription(PathPlan, "/uav1/path_plan", plans.append, LATCHED)
    maps = {n: probe.create_publisher(CoverageMap, f"/{n}/coverage_map", LATCHED) for n in STARTS}
    state2 = probe.create_publisher(VehicleState, "/uav2/vehicle_state", RELIABLE)
    pose1 = probe.create_publisher(PoseWithCovarianceStamped, "/uav1/pose", RELIABLE)
    instruction1 = probe.create_publisher(String, "/uav1/instruction", RELIABLE)
    header = Header(frame_id="map")

    def report(name: str, visited: list[tuple[int, int]]) -> None:
        maps[name].publish(coverage_map_msg(grid, CoverageState.from_trajectory(grid, visited), visited, header))

    assert graph.wait_for(lambda: probe.count_subscribers("/uav1/coverage_map") > 0 and
                          probe.count_subscribers("/uav2/coverage_map") > 0, 10)
    for n, c in STARTS.items():
        report(n, [c])
    assert graph.wait_for(lambda: views["uav1"] and views["uav2"] and plan_sets, 20)
    first = plan_sets[-1]
    assert first["valid"] and first["conflicts_left"] == 0 and first["drones"] == ["uav1", "uav2"]
    part1 = {tuple(c) for c in first["parts"]["uav1"]}
    part2 = {tuple(c) for c in first["parts"]["uav2"]}
    assert _unvisited(views["uav1"][-1]) == part1 and _unvisited(views["uav2"][-1]) == part2
    assert part1 and part2 and not part1 & part2
    assert part1 | part2 | set(STARTS.values()) == set(grid.free_cells())

    # uav1's own planner node plans from its fleet map: its walk covers its part, not the field
    graph.wait_for(lambda: planner.count_publishers("/uav1/fleet_coverage_map") > 0, 15)
    graph.wait_for(lambda: planner.count_publishers("/uav1/pose") > 0 and planner.count_publishers("/uav1/instruction") > 0, 15)
    pose1.publish(cell_pose_msg(grid, STARTS["uav1"]))
    instruction1.publish(String(data="cover the whole field"))
    assert graph.wait_for(lambda: bool(plans), 30), "uav1's planner published no plan"
    walk = [(c.x, c.y) for c in plans[-1].cells]
    assert set(walk) >= part1 and len(walk) < grid.free_count - 1

    # uav2 flies over a cell of uav1's part: uav1's map has it covered at once
    c = sorted(part1)[-1]
    n_views = len(views["uav1"])
    report("uav2", [STARTS["uav2"], c])
    assert graph.wait_for(lambda: len(views["uav1"]) > n_views and c not in _unvisited(views["uav1"][-1]), 10)

    # uav2's link is lost: every cell still to cover is uav1's now
    n_sets = len(plan_sets)
    state2.publish(VehicleState(link_lost=True))
    assert graph.wait_for(lambda: len(plan_sets) > n_sets, 10)
    last = plan_sets[-1]
    assert last["drones"] == ["uav1"] and last["lost"] == ["uav2"] and last["valid"]
    assert graph.wait_for(lambda: _unvisited(views["uav1"][-1]) == (part1 | part2) - {c}, 10)
    del coord


def test_fleet_demo_refuses_bad_arguments_in_one_line(capsys, tmp_path, sample_map):
    """Each refused before a node starts (an instruction the rules refuse, or more drones than the
    field has free cells, flew the whole fleet first before: the report's reading then raised)."""
    from skypilot.grid import save_map  # noqa: PLC0415

    fleet_demo = pytest.importorskip("skypilot_fleet.fleet_demo")
    tiny = tmp_path / "tiny.yaml"
    save_map(GridMap(np.array([[False, True, False]]), 2.0), tiny)
    out = ["--out", str(tmp_path / "out")]
    for argv, words in ((["--drones", "7"], "--drones must be 1-4, got 7"),
                        (["--drones", "0"], "--drones must be 1-4, got 0"),
                        (["--drones", "-2"], "--drones must be 1-4, got -2"),
                        (["--drones", "99999999999999999999"], "--drones must be 1-4, got 99999999999999999999"),
                        (["--drones", "three"], "argument --drones: invalid int value: 'three'"),
                        (["--drones", "2", "--cut", "uav3"], "--cut names no drone of the fleet (uav1..uav2)"),
                        (["--port-base", "80"], "--port-base must be 0 or a port"),
                        (["--map", str(sample_map), "--instruction", "x" * 3000, *out],
                         "--instruction: instruction too long (3000 characters; at most 2000)"),
                        (["--map", str(sample_map), "--instruction", "avoid (40, 3)", *out],
                         "--instruction: cell (40, 3) is outside the 10 x 10 field"),
                        (["--map", str(tiny), "--drones", "3", *out],
                         f"--drones 3: {tiny} has 2 free cell(s), one start each is needed"),
                        (["--map", str(tmp_path / "none.yaml"), *out], "none.yaml")):
        with pytest.raises(SystemExit) as exc:
            fleet_demo.main(argv)
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert words in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()  # nothing written for a refused run


def test_coordinator_refuses_repeated_drone_names(graph):
    with pytest.raises(RefusedInputError, match="drones must be distinct namespace names"):
        coordinator_node.FleetCoordinatorNode(context=graph.context, parameter_overrides=[
            Parameter("drones", value=["uav1", "uav1"])])


@pytest.mark.parametrize("overrides, words", [
    ([Parameter("drones", value=["uav 1", "uav2"])], "drones must be namespace names (a letter, then letters, "
                                                      "digits or _: uav1), got 'uav 1'"),
    ([Parameter("drones", value=["uav1", "/uav2"])], "got '/uav2'"),
    ([Parameter("drones", value=[f"uav{i}" for i in range(1, 18)])], "drones must name 1-16 drones, got 17"),
    ([Parameter("speed_m_s", value=float("nan"))], "speed_m_s"),
    ([Parameter("speed_m_s", value=float("inf"))], "speed_m_s"),
    ([Parameter("speed_m_s", value=0.0)], "speed_m_s"),
    ([Parameter("speed_m_s", value=-5.0)], "speed_m_s"),
    ([Parameter("speed_m_s", value=1e30)], "speed_m_s"),
    ([Parameter("speed_m_s", value="fast")], "speed_m_s must be a double"),
])
def test_coordinator_refuses_a_bad_setting_in_one_line(graph, overrides, words):
    # before: a NaN, 0 or negative speed started a coordinator that divided by it at the first
    # plan; a name with a space failed inside rclpy's topic checks with its traceback
    with pytest.raises(RefusedInputError) as exc:
        coordinator_node.FleetCoordinatorNode(context=graph.context, parameter_overrides=overrides)
    assert words in str(exc.value) and "\n" not in str(exc.value)


class FleetProbe:
    """A coordinator for uav1, uav2 and a probe node that plays both drones: their coverage maps,
    vehicle states, poses and planned paths; the plan sets it hears in ``plan_sets``."""

    def __init__(self, graph, name: str) -> None:
        from geometry_msgs.msg import PoseStamped  # noqa: PLC0415
        from skypilot_common.qos import SENSOR  # noqa: PLC0415

        self.graph = graph
        self.coord = graph.add(coordinator_node.FleetCoordinatorNode(context=graph.context, parameter_overrides=[
            Parameter("drones", value=["uav1", "uav2"])]))
        probe = graph.node(name)
        self.plan_sets: list[dict] = []
        probe.create_subscription(String, "/fleet/plan_set", lambda m: self.plan_sets.append(json.loads(m.data)), LATCHED)
        self.maps = {n: probe.create_publisher(CoverageMap, f"/{n}/coverage_map", LATCHED) for n in STARTS}
        self.states = {n: probe.create_publisher(VehicleState, f"/{n}/vehicle_state", RELIABLE) for n in STARTS}
        self.poses = {n: probe.create_publisher(PoseStamped, f"/{n}/vehicle_pose", SENSOR) for n in STARTS}
        self.plans = {n: probe.create_publisher(PathPlan, f"/{n}/planned_path", RELIABLE) for n in STARTS}
        assert graph.wait_for(lambda: all(probe.count_subscribers(f"/{n}/{t}") for n in STARTS for t in (
            "coverage_map", "vehicle_state", "vehicle_pose", "planned_path")), 10)

    def settle(self) -> None:
        """Let every message sent so far be taken (a refused one too)."""
        self.graph.wait_for(lambda: False, 0.5)


def test_hostile_messages_are_refused_and_the_coordinator_goes_on(graph, sample_map):
    """Poses not finite or off the field, maps of another size or with the drone off the field,
    plans that are not walks or leave the field, every drone lost: each a one-line warning (or
    nothing, a pose off the field), nothing changed; then the fleet is split as ever. Before,
    each raised in its callback and stopped the coordinator's executor."""
    from geometry_msgs.msg import PoseStamped  # noqa: PLC0415
    from skypilot_msgs.msg import Cell  # noqa: PLC0415

    grid = load_map(sample_map)
    fleet = FleetProbe(graph, "fleet_hostile_probe")
    coord, plan_sets, maps, states, settle = fleet.coord, fleet.plan_sets, fleet.maps, fleet.states, fleet.settle
    poses, plans = fleet.poses["uav1"], fleet.plans["uav1"]
    header = Header(frame_id="map")

    # a map whose current cell is off the field; one of another size
    off = coverage_map_msg(grid, CoverageState.from_trajectory(grid, [(0, 0)]), [(0, 0)], header)
    off.current_cell.x = 2**31 - 1
    maps["uav1"].publish(off)
    maps["uav2"].publish(CoverageMap(width=3, height=3, resolution=float("nan"), obstacles=[False],
                                     visit_counts=[1, 2], has_current_cell=True))  # malformed
    settle()
    assert "uav2" not in coord.cells
    # before the split too, a map of another size than the other drone's is refused
    small = GridMap(np.zeros((3, 3), dtype=bool), grid.resolution)
    maps["uav2"].publish(coverage_map_msg(grid, CoverageState.from_trajectory(grid, [(7, 8)]), [(7, 8)], header))
    assert graph.wait_for(lambda: "uav2" in coord.cells, 10)
    maps["uav1"].publish(coverage_map_msg(small, CoverageState.from_trajectory(small, [(0, 0)]), [(0, 0)], header))
    settle()
    assert "uav1" not in coord.cells and coord.coord is None
    assert "uav1" not in coord.cells and coord.coord is None
    # good maps: the fleet is split as ever
    for n, c in STARTS.items():
        maps[n].publish(coverage_map_msg(grid, CoverageState.from_trajectory(grid, [c]), [c], header))
    assert graph.wait_for(lambda: bool(plan_sets), 20)
    # plans that are not walks, or leave the field
    for start, cells in (((0, 0), [(2, 0)]), ((0, 0), [(-1, 0)]), ((0, 0), [(0, 0), (0, 1)]),
                         ((2**31 - 1, -(2**31)), [])):
        plans.publish(PathPlan(start=Cell(x=start[0], y=start[1]), cells=[Cell(x=x, y=y) for x, y in cells]))
    settle()
    assert coord.gate.drones["uav1"].steps == [] and "uav1" not in coord.plans
    # after the split: a map of another size; poses not finite and off the field
    maps["uav2"].publish(coverage_map_msg(small, CoverageState.from_trajectory(small, [(0, 0)]), [(0, 0)], header))
    for x, y in ((float("nan"), 1.0), (1.0, float("inf")), (-1e6, 1e6)):
        pose = PoseStamped(header=header)
        pose.pose.position.x, pose.pose.position.y = x, y
        poses.publish(pose)
    settle()
    assert coord.coord.positions["uav2"] == STARTS["uav2"] and coord.gate.drones["uav1"].cell is None
    # every drone lost: nothing is left to split, the last plan set stands
    n_sets = len(plan_sets)
    states["uav1"].publish(VehicleState(link_lost=True))
    assert graph.wait_for(lambda: len(plan_sets) > n_sets, 10) and plan_sets[-1]["lost"] == ["uav1"]
    states["uav2"].publish(VehicleState(link_lost=True))
    assert graph.wait_for(lambda: coord.coord.lost == set(STARTS), 10)
    settle()
    assert len(plan_sets) == n_sets + 1  # uav2's loss: no plan set can be made
    assert coord.faults.total == 0


def test_the_docs_parameter_table_is_the_nodes(repo):
    from skypilot_common.parameters import render_docs  # noqa: PLC0415

    text = (repo / "docs" / "fleet.md").read_text()
    assert "<!-- parameters: skypilot_fleet.coordinator_node:PARAMETERS -->" in text
    assert render_docs(text) == text, "stale: python -m skypilot_common.parameters docs/fleet.md"


def test_a_drone_whose_bridge_ended_its_flight_hands_its_cells_over_and_keeps_its_cell(graph, sample_map):
    """uav2's bridge stalls (after flying): its cells go to uav1 at once, and the gate keeps uav2's
    cell held (it hovers or comes down there) while sending it nothing more. A stall reported
    before it ever flew, or a hold (an operator's, the fleet's cancel), is no end. Before, only a
    lost link handed a drone's cells over: the others waited for the goal's timeout."""
    from geometry_msgs.msg import PoseStamped  # noqa: PLC0415
    from skypilot_msgs.msg import Cell  # noqa: PLC0415

    grid = load_map(sample_map)
    fleet = FleetProbe(graph, "fleet_ended_probe")
    coord, plan_sets, maps = fleet.coord, fleet.plan_sets, fleet.maps
    state2, pose2, plan2 = fleet.states["uav2"], fleet.poses["uav2"], fleet.plans["uav2"]
    header = Header(frame_id="map")
    for n, c in STARTS.items():
        maps[n].publish(coverage_map_msg(grid, CoverageState.from_trajectory(grid, [c]), [c], header))
    assert graph.wait_for(lambda: bool(plan_sets), 20)
    pose = PoseStamped(header=header)
    pose.pose.position.x, pose.pose.position.y = grid.cell_center(STARTS["uav2"])
    assert graph.wait_for(lambda: coord.gate.drones["uav2"].cell == STARTS["uav2"], 10, step=lambda: pose2.publish(pose))
    n_sets = len(plan_sets)
    # no end: a stall before it ever flew (a state from before the start), a hold
    for bridge in ("stalled", "flying", "holding"):
        # sent until heard: the first may go out before the state topic is matched (session 17,
        # load 12-18: the coordinator had no uav2 state 10 s later, KeyError)
        said = VehicleState(armed=True, bridge_state=bridge)
        assert graph.wait_for(lambda b=bridge: getattr(coord.states.get("uav2"), "bridge_state", "") == b, 20,
                              step=lambda m=said: state2.publish(m))
    assert "uav2" not in coord.coord.lost and len(plan_sets) == n_sets
    # its bridge stalls in flight: a new split without it
    state2.publish(VehicleState(armed=True, bridge_state="stalled", health_message="flight stalled: no progress for 8 s"))
    assert graph.wait_for(lambda: len(plan_sets) > n_sets, 10)
    assert plan_sets[-1]["lost"] == ["uav2"] and plan_sets[-1]["drones"] == ["uav1"]
    assert coord.ended == {"uav2": "its bridge is stalled: flight stalled: no progress for 8 s"}
    assert coord.gate.drones["uav2"].held() == {STARTS["uav2"]}  # its cell, nothing ahead of it
    # nothing is sent to it any more, a plan of its planner's notwithstanding
    x, y = STARTS["uav2"]
    plan2.publish(PathPlan(start=Cell(x=x, y=y), cells=[Cell(x=x - 1, y=y)]))
    graph.wait_for(lambda: False, 0.5)
    assert coord.gate.drones["uav2"].steps == [] and "uav2" not in coord.plans
    # on the ground: its cell is free (a lost drone holds nothing for the gate)
    state2.publish(VehicleState(armed=False, bridge_state="idle"))
    assert graph.wait_for(lambda: "uav2" in coord.gate.lost, 10)
