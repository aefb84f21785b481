"""The demo's operator: the ground station's side of ``mission_demo``.

``Operator`` says the instruction, sends the CoverageSearch goal and records what the graph
says; ``GoalWatch`` follows the goal's feedback, ``GoalRun`` is the goal on its way. The vehicle's
position helpers read the simulator's truth or, for an external autopilot, its own estimate.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import rclpy
from rclpy.action import ActionClient
from rclpy.node import Node
from skypilot_common.names import node_kwargs
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_msgs.action import CoverageSearch
from skypilot_msgs.msg import CoverageMap, PathPlan, VehicleState
from std_msgs.msg import String

from skypilot.errors import RefusedInputError
from skypilot.executive_goal import ErrorCode
from skypilot.executive_state import ExecState
from skypilot.grid import Cell, GridMap
from skypilot.mavlink.estimate import SettleConfig
from skypilot.mavlink.still_window import StillWindow, WindowConfig
from skypilot.sim.vehicle import SimVehicle

# A goal that ends so flew nothing worth a report: the demo says why in one line (exit 1)
NOT_FLOWN = frozenset({ErrorCode.INVALID_GOAL, ErrorCode.NO_MAP, ErrorCode.NO_LINK, ErrorCode.NO_PLAN,
                       ErrorCode.TAKEOFF_FAILED, ErrorCode.START_FAILED})
# An external vehicle's estimate outside the start cell: refused once it holds still as the bridge
# judges a settled estimate (2 s within 0.25 m), or after this long (PX4 SIH: its estimator
# fused a position 30-35 s after boot)
START_CELL_WAIT_S = 90.0
START_CELL_SETTLE = SettleConfig().window()


class Operator(Node):
    """Plays the ground station: says the instruction, sends the CoverageSearch goal, and
    records what the graph says."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("demo_operator", **node_kwargs(kwargs))  # namespace "skypilot" unless given
        self.coverage: CoverageMap | None = None
        self.state: VehicleState | None = None
        self.plans = 0
        self.spec_json = ""
        self.create_subscription(CoverageMap, "coverage_map", self._on_coverage, LATCHED)
        self.create_subscription(VehicleState, "vehicle_state", self._on_state, RELIABLE)
        self.create_subscription(PathPlan, "path_plan", self._on_plan, LATCHED)
        self.create_subscription(String, "mission_spec", self._on_spec, LATCHED)
        self.instruction_pub = self.create_publisher(String, "instruction", RELIABLE)
        self.action = ActionClient(self, CoverageSearch, "coverage_search")  # destroyed by run_mission

    def _on_coverage(self, msg: CoverageMap) -> None:
        self.coverage = msg

    def _on_state(self, msg: VehicleState) -> None:
        self.state = msg

    def _on_plan(self, _msg: PathPlan) -> None:
        self.plans += 1

    def _on_spec(self, msg: String) -> None:
        self.spec_json = msg.data


@dataclass
class GoalWatch:
    """What the demo sees of its CoverageSearch goal's feedback: the executive's states in
    order, the cells covered of those required, and when covering began and was complete."""

    states: list[str] = field(default_factory=list)
    covered: int = 0
    required: int = 0
    covering_since: float | None = None
    covered_at: float | None = None

    def on_feedback(self, msg: Any) -> None:
        fb = msg.feedback
        if not self.states or self.states[-1] != fb.state:
            self.states.append(fb.state)
        self.covered, self.required = int(fb.cells_covered), int(fb.cells_covered + fb.cells_remaining)
        now = time.monotonic()
        if fb.state == ExecState.COVERING.value and self.covering_since is None:
            self.covering_since = now
        if self.covering_since is not None and self.covered_at is None and self.required and not fb.cells_remaining:
            self.covered_at = now

    def covering(self) -> bool:
        """Covering the field now (the required cells not all covered yet)."""
        return bool(self.states) and self.states[-1] == ExecState.COVERING.value and self.covered_at is None

    def flight_s(self) -> float:
        """From the accepted start to the last required cell covered (0: it never was)."""
        if self.covering_since is None or self.covered_at is None:
            return 0.0
        return self.covered_at - self.covering_since


@dataclass
class GoalRun:
    """One CoverageSearch goal sent by the operator, accepted, and its result on the way."""

    handle: Any  # rclpy.action.client.ClientGoalHandle
    answer: Any  # rclpy.task.Future of the goal's result

    @classmethod
    def send(cls, operator: Operator, goal: CoverageSearch.Goal, watch: GoalWatch, timeout_s: float) -> GoalRun:
        if not operator.action.wait_for_server(timeout_sec=timeout_s):
            raise TimeoutError(f"no coverage_search action server within {timeout_s:.0f} s")
        sent = operator.action.send_goal_async(goal, feedback_callback=watch.on_feedback)
        wait_for(sent.done, timeout_s, "coverage_search to take the goal")
        handle = sent.result()
        if not handle.accepted:
            raise RuntimeError("coverage_search rejected the goal (a mission is already active)")
        return cls(handle, handle.get_result_async())

    def done(self) -> bool:
        return bool(self.answer.done())

    def result(self) -> CoverageSearch.Result:
        return self.answer.result().result

    def cancel_unless_done(self, timeout_s: float) -> None:
        """Cancel a goal still running (the executive holds, then lands) and wait for its end."""
        if self.answer.done():
            return
        self.handle.cancel_goal_async()
        deadline = time.monotonic() + timeout_s
        while not self.answer.done() and time.monotonic() < deadline and rclpy.ok():
            time.sleep(0.05)


def wait_for(condition: Callable[[], bool], timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"timed out after {timeout_s:.0f} s waiting for {what}")
        time.sleep(0.02)


def vehicle_enu(sim: SimVehicle | None, operator: Operator, sx: float,
                sy: float) -> tuple[float, float] | None:
    """Where the vehicle is while armed, field ENU: the simulator's truth, or (an external
    autopilot) its own estimate as the bridge reports it."""
    if sim is not None:
        snap = sim.snapshot()
        n, e, _ = snap["pos_ned"]
        return (sx + e, sy + n) if snap["armed"] else None
    st = operator.state
    if st is None or not st.armed or not math.isfinite(st.position_enu.x):
        return None
    return st.position_enu.x, st.position_enu.y


def check_vehicle_in_start_cell(operator: Operator, grid: GridMap, start: Cell, wait_s: float = START_CELL_WAIT_S,
                                settle: WindowConfig | None = START_CELL_SETTLE) -> None:
    """An external vehicle cannot be placed: it must stand in the start cell (PX4's home there).
    The bridge publishes no position until PX4's estimator fuses one, and the estimate then still
    converges by metres over 5-8 s (``skypilot.mavlink.estimate``). So the vehicle passes as soon
    as its estimate is in the start cell, and is refused once the estimate has held still
    elsewhere (``settle``: the bridge's own settle window) or after ``wait_s`` at most. ``settle``
    None: only after ``wait_s`` (PX4 on external vision: its estimate holds still wherever it was
    until it fuses the first pose, then jumps to it; SIH s17 s4 was refused at (2.07, 2.12))."""
    def position() -> Any:
        p = operator.state.position_enu if operator.state is not None else None
        return p if p is not None and math.isfinite(p.x) else None

    def cell_of(p: Any) -> Cell | None:
        if p is None:
            return None
        return (math.floor((p.x - grid.origin[0]) / grid.resolution),
                math.floor((p.y - grid.origin[1]) / grid.resolution))

    still, seen, heard = StillWindow(settle or START_CELL_SETTLE), None, -math.inf
    deadline = time.monotonic() + wait_s
    while cell_of(position()) != tuple(start) and time.monotonic() < deadline:
        state, now = operator.state, time.monotonic()
        if state is not seen and state is not None and math.isfinite(state.position_enu.x):
            seen, heard = state, now  # one sample a message, and the stream must still flow:
            still.add(now, state.position_enu.y, state.position_enu.x)  # a stalled one looks still
        if settle is not None and now - heard < 0.5 and still.still(now):
            break
        time.sleep(0.05)
    p = position()  # one reading for the cell and the message
    cell = cell_of(p)
    if cell is None:
        raise TimeoutError(f"no position from the autopilot within {wait_s:.0f} s")
    if cell != tuple(start):
        raise RefusedInputError(f"the autopilot's vehicle is at ({p.x:.2f}, {p.y:.2f}) m, in cell {cell}, not in the "
                                f"start cell {tuple(start)}: put PX4's home at the start cell's centre "
                                f"(scripts/px4_sitl.sh does for cell (0, 0)) or pass --start {cell[0]},{cell[1]}")
