"""mission_demo's start-cell check of an external vehicle, over real rclpy: the Operator hears
VehicleState from a publisher standing for the bridge, whose position follows a PX4-like estimate.
The check passes once the estimate is in the start cell, refuses once it has held still elsewhere,
and never takes a stalled stream for a settled estimate."""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterator

import numpy as np
import pytest

from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
from rclpy.executors import MultiThreadedExecutor  # noqa: E402
from skypilot_bringup.mission_operator import Operator, check_vehicle_in_start_cell  # noqa: E402
from skypilot_common.qos import RELIABLE  # noqa: E402
from skypilot_msgs.msg import VehicleState  # noqa: E402
from spinning import Spinner  # noqa: E402

pytestmark = pytest.mark.ros

GRID = GridMap(obstacles=np.zeros((5, 6), dtype=bool), resolution=2.0)  # origin (0, 0), 2 m cells


class Bridge:
    """Publishes VehicleState at 10 Hz with the position ``where(t)`` (t: seconds since start),
    and nothing after ``stall_after_s``, as a bridge that hangs would."""

    def __init__(self, context, where: Callable[[float], tuple[float, float]], stall_after_s: float) -> None:
        self.node = rclpy.create_node("bridge_stand_in", namespace="skypilot", context=context)
        self.pub = self.node.create_publisher(VehicleState, "vehicle_state", RELIABLE)
        self.where, self.t0, self.stall_after_s = where, time.monotonic(), stall_after_s
        self.node.create_timer(0.1, self._tick)

    def _tick(self) -> None:
        t = time.monotonic() - self.t0
        if t > self.stall_after_s:
            return
        msg = VehicleState(connected=True)
        msg.position_enu.x, msg.position_enu.y = self.where(t)
        self.pub.publish(msg)


@pytest.fixture
def graph() -> Iterator[Callable]:
    """``graph(where)``: an Operator and a Bridge on one context, spun on a thread (as
    mission_demo spins its operator), the first VehicleState already heard."""
    context = rclpy.Context()
    rclpy.init(context=context)
    executor = MultiThreadedExecutor(context=context)
    nodes: list = []
    spinners: list[Spinner] = []

    def build(where: Callable[[float], tuple[float, float]],
              stall_after_s: float = math.inf) -> tuple[Operator, Bridge, Spinner]:
        operator, bridge = Operator(context=context), Bridge(context, where, stall_after_s)
        nodes.extend([operator, bridge.node])
        executor.add_node(operator)
        executor.add_node(bridge.node)
        spinners.append(Spinner(executor).start())
        assert _until(lambda: operator.state is not None, 20.0), "no VehicleState reached the operator"
        return operator, bridge, spinners[-1]

    yield build
    for spinner in spinners:
        spinner.stop()
    executor.shutdown(timeout_sec=2.0)
    for node in nodes:
        if isinstance(node, Operator):
            node.action.destroy()  # destroy_node leaves an action client alive
        node.destroy_node()
    rclpy.shutdown(context=context)
    context.destroy()


def _until(condition: Callable[[], bool], timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.02)
    return condition()


def test_an_estimate_that_holds_still_outside_the_start_cell_is_refused_naming_its_cell(graph):
    operator, _, spinner = graph(lambda t: (5.0, 1.0))  # cell (2, 0), standing still
    with pytest.raises(RefusedInputError, match=r"at \(5.00, 1.00\) m, in cell \(2, 0\), not in the start cell \(0, 0\)"):
        check_vehicle_in_start_cell(operator, GRID, (0, 0))
    spinner.assert_alive()


def test_an_estimate_converging_into_the_start_cell_passes(graph):
    # as PX4 SIH once its estimator is aided: 3 m off to the north-east of the start cell's
    # centre (1, 1), converging to 5 % in 6 s; it stays outside the cell for the first 2 s
    def converging(t: float) -> tuple[float, float]:
        d = 3.0 * math.exp(-t / 2.0)
        return 1.0 + 0.9 * d, 1.0 + 0.44 * d

    operator, _, spinner = graph(converging)
    check_vehicle_in_start_cell(operator, GRID, (0, 0))  # returns: no refusal
    p = operator.state.position_enu
    assert (math.floor(p.x / 2.0), math.floor(p.y / 2.0)) == (0, 0)
    spinner.assert_alive()


def test_a_stalled_stream_is_not_taken_for_a_settled_estimate(graph):
    # still, outside the start cell, for 1.5 s (less than the 2 s settle window), then silent
    operator, _, spinner = graph(lambda t: (5.0, 1.0), stall_after_s=1.5)
    outcome: list[BaseException | None] = []

    def check() -> None:
        try:
            check_vehicle_in_start_cell(operator, GRID, (0, 0), wait_s=6.0)
            outcome.append(None)
        except BaseException as exc:  # noqa: BLE001 - handed to the test thread
            outcome.append(exc)

    worker = threading.Thread(target=check, daemon=True)
    worker.start()
    worker.join(timeout=4.0)  # a window in which nothing may happen: the samples it has span no window
    assert worker.is_alive() and not outcome, f"judged on a stalled stream: {outcome}"
    worker.join(timeout=20.0)
    assert outcome and isinstance(outcome[0], RefusedInputError)  # at wait_s, as before
    spinner.assert_alive()


def test_on_vision_an_estimate_still_elsewhere_before_the_first_fused_pose_then_jumping_in_passes(graph):
    # PX4 on external vision (GNSS off): the estimate holds still where EKF2 started (SIH s17 s4:
    # (2.07, 2.12), cell (1, 1)) until it fuses the localizer's first pose, then resets to it
    operator, _, spinner = graph(lambda t: (2.07, 2.12) if t < 4.0 else (1.0, 1.0))
    check_vehicle_in_start_cell(operator, GRID, (0, 0), wait_s=20.0, settle=None)  # no refusal at 2 s still
    p = operator.state.position_enu
    assert (math.floor(p.x / 2.0), math.floor(p.y / 2.0)) == (0, 0)
    spinner.assert_alive()
