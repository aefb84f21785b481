"""FleetCoverageSearch, served by fleet_coordinator on /fleet/coverage_search, over real rclpy /
Fast DDS: a bad goal is aborted with INVALID_GOAL; two simulated drones fly the sample field
for one goal (it succeeds, CR 1.0, with per-drone feedback: each drone's state, cells covered
and cells of its part still to cover); a cancel holds and lands every drone (CANCELED)."""

from __future__ import annotations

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
from skypilot_msgs.msg import CoverageMap, VehicleState  # noqa: E402
from skypilot_msgs.srv import PlanPath, Takeoff  # noqa: E402
from spinning import Spinner  # noqa: E402
from skypilot_planner.conversions import coverage_map_msg  # noqa: E402
from std_msgs.msg import Header  # noqa: E402
from skypilot_common.qos import LATCHED, RELIABLE  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from skypilot.coverage import CoverageState  # noqa: E402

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


def _result(handle, timeout_s=10.0):
    result = handle.get_result_async()
    assert _wait(result.done, timeout_s), "no result"
    return result.result()


BAD_GOALS = [
    ({"on_cancel": "explode"}, "on_cancel must be 'land', 'rtl' or 'hold', got 'explode'"),
    ({"altitude_m": float("nan")}, "altitude_m must be >= 0 (0 = the bridge's altitude), got nan"),
    ({"altitude_m": float("inf")}, "altitude_m must be >= 0 (0 = the bridge's altitude), got inf"),
    ({"altitude_m": -1.0}, "altitude_m must be >= 0 (0 = the bridge's altitude), got -1.0"),
    ({"timeout_s": float("nan")}, "timeout_s must be >= 0 (0 = the executive's default), got nan"),
    ({"timeout_s": float("-inf")}, "timeout_s must be >= 0 (0 = the executive's default), got -inf"),
]


def test_a_bad_goal_is_aborted_with_invalid_goal_naming_the_field(served):
    _coord, probe, _drones = served
    for fields, words in BAD_GOALS:  # one after another: each frees the server for the next
        res = _result(_send(probe, FleetCoverageSearch.Goal(**fields), [])).result
        assert (res.error_code, res.error_msg) == (R.INVALID_GOAL, words)
        assert list(res.drones) == ["uav1", "uav2"]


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


class Drones:
    """Two drones' bridge and planner services, coverage maps and vehicle states, served from a
    probe node: the action server's collaborators, answering as ``takeoff`` / ``plan`` say.
    Every service call is kept in ``calls`` as (drone, service)."""

    def __init__(self, node, grid, takeoff, plan):
        self.calls: list[tuple[str, str]] = []
        self.takeoff, self.plan = takeoff, plan
        for n, cell in (("uav1", (0, 0)), ("uav2", (1, 0))):
            for c in ("start", "hold", "land", "rtl"):
                node.create_service(Trigger, f"/{n}/mavlink_bridge/{c}", lambda q, r, n=n, c=c: self._answer(n, c, r))
            node.create_service(Takeoff, f"/{n}/mavlink_bridge/takeoff", lambda q, r, n=n: self._answer(n, "takeoff", r))
            node.create_service(PlanPath, f"/{n}/plan", lambda q, r, n=n: self._answer(n, "plan", r))
            maps = node.create_publisher(CoverageMap, f"/{n}/coverage_map", LATCHED)
            maps.publish(coverage_map_msg(grid, CoverageState.from_trajectory(grid, [cell]), [cell], Header(frame_id="map")))
        states = {n: node.create_publisher(VehicleState, f"/{n}/vehicle_state", RELIABLE) for n in ("uav1", "uav2")}
        node.create_timer(0.1, lambda: [p.publish(VehicleState(connected=True)) for p in states.values()])

    def _answer(self, name, service, response):
        self.calls.append((name, service))
        if service == "takeoff":
            response.success, response.message = self.takeoff(name)
        elif service == "plan":
            response.success, response.error_code, response.message = self.plan(name)
        else:
            response.success, response.message = True, f"{service} ok"
        return response


@pytest.fixture
def served(context, sample_map):
    """A fleet_coordinator for uav1, uav2 and a probe serving their drones (``Drones``)."""
    coord = FleetCoordinatorNode(context=context, parameter_overrides=[Parameter("drones", value=["uav1", "uav2"])])
    probe = rclpy.create_node("fleet_drones_probe", context=context)
    executor = MultiThreadedExecutor(num_threads=6, context=context)
    for n in (coord, probe):
        executor.add_node(n)
    spinner = Spinner(executor).start()

    def drones(takeoff=lambda n: (True, "ok"), plan=lambda n: (True, 0, "ok")):
        return Drones(probe, load_map(sample_map), takeoff, plan)
    try:
        yield coord, probe, drones
        spinner.assert_alive()  # nothing the test did ended the coordinator's executor
    finally:
        spinner.stop()
        executor.shutdown(timeout_sec=2.0)
        coord.destroy_node()
        probe.destroy_node()


def test_a_refused_instruction_and_a_refused_takeoff_leave_no_drone_in_the_air(served):
    """An instruction too long is INVALID_GOAL with nothing commanded, one whose cells are covered
    already is NONE with nothing commanded (before: every drone took off and landed); a take-off refused for
    uav2 (an altitude of 1e30 m) is TAKEOFF_FAILED and uav1, already told to climb, is landed
    (before: it was left flying, its goal aborted)."""
    coord, probe, make = served
    drones = make(takeoff=lambda n: (n == "uav1", "ok" if n == "uav1" else "altitude 1e+30 m is above max_altitude_m 3 m"))
    res = _result(_send(probe, FleetCoverageSearch.Goal(instruction="search quadrant II carefully " * 100), []), 60.0).result
    assert res.error_code == R.INVALID_GOAL
    assert res.error_msg.startswith("instruction refused: instruction too long (2900 characters; at most 2000)")
    assert not [c for c in drones.calls if c[1] != "plan"]
    # every cell the instruction asks for is covered already (the drones are in them): nothing to fly
    res = _result(_send(probe, FleetCoverageSearch.Goal(instruction="only cover (0, 0) and (1, 0)"), []), 60.0).result
    assert (res.error_code, res.error_msg) == (R.NONE, "every required cell is covered already: nothing was commanded")
    assert not [c for c in drones.calls if c[1] != "plan"] and res.coverage_rate == 1.0
    res = _result(_send(probe, FleetCoverageSearch.Goal(altitude_m=1e30), []), 60.0).result
    assert res.error_code == R.TAKEOFF_FAILED
    assert res.error_msg == ("uav2: takeoff refused: altitude 1e+30 m is above max_altitude_m 3 m; "
                             "every drone told to take off was landed")
    assert [c for c in drones.calls if c[1] != "plan"] == [("uav1", "takeoff"), ("uav2", "takeoff"),
                                                           ("uav1", "land"), ("uav2", "land")]


def test_a_cancel_while_the_planners_plan_commands_nothing_and_a_second_goal_is_refused(served):
    """A cancel before any take-off ends the goal CANCELED with no drone commanded (before: it was
    not looked at until the drones were in the air, here NO_PLAN 30 s later); a goal while one is
    accepted is rejected, from its acceptance on (before: two goals sent together were both accepted)."""
    coord, probe, make = served
    drones = make(plan=lambda n: (False, PlanPath.Response.NO_POSE, "no pose received yet"))
    handle = _send(probe, FleetCoverageSearch.Goal(), [])
    assert _wait(lambda: ("uav1", "plan") in drones.calls, 30.0)
    client = ActionClient(probe, FleetCoverageSearch, "/fleet/coverage_search")
    second = client.send_goal_async(FleetCoverageSearch.Goal())
    assert _wait(second.done, 10.0) and not second.result().accepted
    assert _wait(handle.cancel_goal_async().done, 10.0)
    answer = _result(handle)
    assert answer.status == 5  # GoalStatus.STATUS_CANCELED
    assert (answer.result.error_code, answer.result.error_msg) == (R.CANCELED, "canceled before takeoff: nothing was commanded")
    assert {c[1] for c in drones.calls} == {"plan"}
    # the slot is taken at acceptance, so two goals that arrive together cannot both be accepted
    from rclpy.action import GoalResponse  # noqa: PLC0415
    assert coord.mission._on_goal(FleetCoverageSearch.Goal()) == GoalResponse.ACCEPT
    assert coord.mission._on_goal(FleetCoverageSearch.Goal()) == GoalResponse.REJECT
