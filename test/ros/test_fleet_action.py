"""FleetCoverageSearch, served by fleet_coordinator on /fleet/coverage_search, over real rclpy /
Fast DDS: a bad goal is aborted with INVALID_GOAL; two simulated drones fly the sample field
for one goal (it succeeds, CR 1.0, with per-drone feedback: each drone's state, cells covered
and cells of its part still to cover); a cancel holds and lands every drone (CANCELED)."""

from __future__ import annotations

import threading
import time

import pytest
from rclpy.parameter import Parameter

from skypilot.grid import load_map

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip("rclpy")
fleet_graph = pytest.importorskip("skypilot_fleet.fleet_graph", reason="skypilot_fleet not built: make setup")
from rclpy.action import ActionClient  # noqa: E402
from rclpy.executors import MultiThreadedExecutor  # noqa: E402
from skypilot_fleet.coordinator_node import FleetCoordinatorNode  # noqa: E402
from skypilot_msgs.action import FleetCoverageSearch  # noqa: E402

R = FleetCoverageSearch.Result


def _wait(condition, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and not condition():
        time.sleep(0.05)
    return condition()


@pytest.fixture
def context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)
    ctx.destroy()


@pytest.fixture
def fleet(context, sample_map):
    graph = fleet_graph.FleetGraph(context, load_map(sample_map), str(sample_map), [(0, 0), (1, 0)], port_base=0)
    yield graph
    graph.close()


def _send(node, goal, feedback):
    client = ActionClient(node, FleetCoverageSearch, "/fleet/coverage_search")
    assert client.wait_for_server(timeout_sec=30.0)
    sent = client.send_goal_async(goal, feedback_callback=lambda f: feedback.append(f.feedback))
    assert _wait(sent.done, 30.0) and sent.result().accepted
    return sent.result()


def test_a_bad_goal_is_aborted_with_invalid_goal(context):
    coord = FleetCoordinatorNode(context=context, parameter_overrides=[Parameter("drones", value=["uav1", "uav2"])])
    probe = rclpy.create_node("fleet_action_probe", context=context)
    executor = MultiThreadedExecutor(num_threads=4, context=context)
    for n in (coord, probe):
        executor.add_node(n)
    spin = threading.Thread(target=executor.spin, daemon=True)
    spin.start()
    try:
        handle = _send(probe, FleetCoverageSearch.Goal(on_cancel="explode"), [])
        result = handle.get_result_async()
        assert _wait(result.done, 10.0)
        res = result.result().result
        assert res.error_code == R.INVALID_GOAL and "on_cancel" in res.error_msg
        assert list(res.drones) == ["uav1", "uav2"]
    finally:
        executor.shutdown(timeout_sec=2.0)
        spin.join(timeout=2.0)
        coord.destroy_node()
        probe.destroy_node()


@pytest.mark.slow
def test_one_goal_flies_the_fleet_mission_with_per_drone_feedback(fleet):
    flight = fleet.fly()
    res = flight.result
    assert res.error_code == R.NONE and res.coverage_rate == pytest.approx(1.0)
    assert res.cells_covered == res.cells_required == len(fleet.grid.free_cells())
    assert list(res.drones) == ["uav1", "uav2"] and all(c > 10 for c in res.drone_cells_covered)
    assert list(res.lost) == [] and set(res.vehicle_modes) == {"AUTO.LAND"}
    covering = [f for f in fleet.feedback if f.state == "COVERING"]
    assert covering and all(list(f.drones) == ["uav1", "uav2"] and len(f.drone_states) == 2
                            and len(f.drone_cells_remaining) == 2 for f in covering)
    first, last = covering[0], covering[-1]
    assert all(r > 5 for r in first.drone_cells_remaining)  # each drone has its part to fly
    assert sum(last.drone_cells_remaining) < sum(first.drone_cells_remaining)
    assert last.cells_covered > first.cells_covered
    assert flight.flown_conflicts() == []


@pytest.mark.slow
def test_a_cancel_holds_then_lands_every_drone(fleet):
    feedback: list = []
    assert _wait(lambda: all(d.states and d.states[-1].connected for d in fleet.drones), 30.0)
    handle = _send(fleet.ground, FleetCoverageSearch.Goal(), feedback)
    assert _wait(lambda: any(f.state == "COVERING" and f.cells_covered >= 10 for f in feedback), 120.0)
    cancel = handle.cancel_goal_async()
    assert _wait(cancel.done, 10.0)
    result = handle.get_result_async()
    assert _wait(result.done, 60.0)
    res = result.result().result
    assert res.error_code == R.CANCELED and "held, then land" in res.error_msg
    assert result.result().status == 5  # GoalStatus.STATUS_CANCELED
    assert res.cells_covered < res.cells_required
    assert _wait(lambda: all(d.states[-1].flight_mode == "AUTO.LAND" for d in fleet.drones), 15.0), \
        [d.states[-1].flight_mode for d in fleet.drones]
