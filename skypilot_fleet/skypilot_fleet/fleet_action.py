"""The FleetCoverageSearch action of fleet_coordinator (/fleet/coverage_search).

One goal flies one fleet mission: the instruction to every drone's planner (its ``plan``
service, as coverage_executive gives it to one drone's: no second instruction publisher beside
the operator's), every drone takes
off and starts (a drone whose first cells another drone holds is started once the coordinator
has released it a segment), the fleet covers the field, every drone lands. Feedback twice a
second per drone: its bridge's state (or what the gate makes it wait for, "landing", "lost"),
the cells it covered, the cells of its part still to cover. Error codes are CoverageSearch's.
A cancel holds every drone, then lands it (``on_cancel``: land, rtl or hold); a cancel before
any take-off commands nothing. One goal at a time: a goal while one is accepted is rejected.
Any failure once a drone was told to take off lands every drone told to (the result's message
says the first error, then what the landing did); an unexpected error is UNKNOWN, logged with
its traceback and counted on /diagnostics.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from functools import partial
from typing import Any

import numpy as np
from builtin_interfaces.msg import Duration
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from skypilot_msgs.action import FleetCoverageSearch
from skypilot_msgs.srv import PlanPath, Takeoff
from std_srvs.srv import Trigger

from skypilot.errors import SkypilotError
from skypilot.executive_goal import MissionGoal
from skypilot.executive_progress import BRIDGE_OWNED_ENDS
from skypilot.instruction import parse_instruction

R = FleetCoverageSearch.Result
DEFAULT_TIMEOUT_S = 600.0
WAIT_S = 30.0  # for maps, links and each service answer
MODE_WAIT_S = 10.0  # for the drones' vehicle_state to show an accepted land / RTL
LANDING_MODES = {"land": "AUTO.LAND", "rtl": "AUTO.RTL"}


class MissionFailed(Exception):
    def __init__(self, code: int, message: str) -> None:
        super().__init__(message)
        self.code = code


def duration(seconds: float) -> Duration:
    return Duration(sec=int(seconds), nanosec=int((seconds % 1.0) * 1e9))


class FleetMissionServer:
    """Serves FleetCoverageSearch on ``node`` (a FleetCoordinatorNode: its ``coord``, ``gate``,
    ``states``, ``landing``), one goal at a time."""

    def __init__(self, node: Any) -> None:
        self.node = node
        group = ReentrantCallbackGroup()
        names = node.names
        self.triggers = {(n, c): node.create_client(Trigger, f"/{n}/mavlink_bridge/{c}", callback_group=group)
                         for n in names for c in ("start", "hold", "land", "rtl")}
        self.takeoffs = {n: node.create_client(Takeoff, f"/{n}/mavlink_bridge/takeoff", callback_group=group) for n in names}
        self.planners = {n: node.create_client(PlanPath, f"/{n}/plan", callback_group=group) for n in names}
        self._lock = threading.Lock()
        self._busy = False  # a goal is accepted and not finished: taken at acceptance, not at execute
        self._up: list[str] = []  # the drones told to take off in this goal (landed on any failure)
        self._on_cancel = "land"  # this goal's on_cancel, once checked
        self.server = ActionServer(node, FleetCoverageSearch, "/fleet/coverage_search", execute_callback=self._execute,
                                   goal_callback=self._on_goal, cancel_callback=lambda _h: CancelResponse.ACCEPT,
                                   callback_group=group)

    def _on_goal(self, goal: FleetCoverageSearch.Goal) -> GoalResponse:
        with self._lock:
            if self._busy:
                self.node.get_logger().warning(f"fleet goal {goal.instruction[:80]!r} rejected: a fleet mission "
                                               "is active; cancel it first")
                return GoalResponse.REJECT
            self._busy = True  # a second goal arriving before this one's execute starts is refused too
        return GoalResponse.ACCEPT

    # --- calls ---
    def _call(self, client: Any, request: Any, what: str) -> Any:
        if not client.wait_for_service(timeout_sec=WAIT_S):
            raise TimeoutError(f"{what}: service not available")
        done = threading.Event()
        future = client.call_async(request)
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(WAIT_S):
            raise TimeoutError(f"{what}: no answer within {WAIT_S:.0f} s")
        return future.result()

    def _trigger(self, name: str, command: str) -> Any:
        return self._call(self.triggers[(name, command)], Trigger.Request(), f"{name} {command}")

    # --- the mission ---
    def _execute(self, handle: Any) -> FleetCoverageSearch.Result:
        t0 = time.monotonic()
        self._up = []
        try:
            result = self._fly(handle, t0)
        except MissionFailed as exc:
            result = R(error_code=exc.code, error_msg=self._land_after(exc.code, str(exc)))
        except TimeoutError as exc:
            result = R(error_code=R.UNKNOWN, error_msg=self._land_after(R.UNKNOWN, str(exc)))
        except Exception as exc:  # noqa: BLE001 - a goal always gets a result, the drones a safe end
            why = self.node.faults.report(self.node, self.node.health, "fleet_mission", exc)
            result = R(error_code=R.UNKNOWN, error_msg=self._land_after(R.UNKNOWN, why))
        finally:
            with self._lock:
                self._busy = False
        self._fill(result, t0)
        if result.error_code == R.NONE:
            handle.succeed()
        elif result.error_code == R.CANCELED and handle.is_cancel_requested:
            handle.canceled()
        else:
            handle.abort()
        self.node.get_logger().info(f"fleet mission: error_code {result.error_code} {result.error_msg!r}, "
                                    f"CR {result.coverage_rate:.1%}")
        return result

    def _land_after(self, code: int, message: str) -> str:
        """After a failure with drones told to take off: land them (those the failure's own end
        did not see down: a cancel, a timeout and a refused landing have ended them already)."""
        if not self._up or code in (R.CANCELED, R.TIMEOUT, R.LAND_FAILED, R.NONE):
            return message
        try:
            self._end("land", drones=self._up)
        except (MissionFailed, TimeoutError) as exc:
            return f"{message}; then {exc}"
        return f"{message}; every drone told to take off was landed"

    def _fly(self, handle: Any, t0: float) -> FleetCoverageSearch.Result:
        goal = handle.request
        try:  # the single drone's checks and words: NaN, inf, negative, an unknown on_cancel
            checked = MissionGoal.checked(goal.instruction, altitude_m=float(goal.altitude_m), on_cancel=goal.on_cancel,
                                          timeout_s=float(goal.timeout_s), default_timeout_s=DEFAULT_TIMEOUT_S)
        except SkypilotError as exc:
            raise MissionFailed(R.INVALID_GOAL, str(exc)) from None
        self._on_cancel, timeout_s = checked.on_cancel.value, checked.timeout_s
        node = self.node
        if not self._until(handle, lambda: node.coord is not None, WAIT_S):
            missing = [n for n in node.names if n not in node.cells]
            raise MissionFailed(R.NO_MAP, f"no coverage map with a cell from {', '.join(missing)}")
        for n in node.names:
            if not self._until(handle, partial(self._connected, n), WAIT_S):
                raise MissionFailed(R.NO_LINK, f"{n}: its bridge reports no autopilot link")
        self._adopt(goal.instruction)
        if self._covered():  # as CoverageSearch: nothing to fly is no reason to take off
            return R(error_code=R.NONE, error_msg="every required cell is covered already: nothing was commanded")
        for n in node.names:
            self._instruct(handle, n, checked.instruction)
        self._feedback(handle, "TAKING_OFF", t0)
        for n in node.names:
            self._check_cancel(handle)
            self._up.append(n)
            res = self._call(self.takeoffs[n], Takeoff.Request(altitude_m=checked.altitude_m), f"{n} takeoff")
            if not res.success:
                raise MissionFailed(R.TAKEOFF_FAILED, f"{n}: takeoff refused: {res.message}")
        self._start_all(handle)
        while not self._covered():
            self._check_cancel(handle)
            if all(n in node.coord.lost for n in node.names):
                why = "; ".join(f"{n} {node.ended.get(n, 'landed' if n in node.landing else 'link lost')}"
                                for n in node.names)
                raise MissionFailed(R.LINK_LOST, f"no drone is left to fly: {why}")
            if time.monotonic() - t0 > timeout_s:
                self._end("land")
                raise MissionFailed(R.TIMEOUT, f"not every cell covered within {timeout_s:.0f} s; landed")
            self._feedback(handle, "COVERING", t0)
            time.sleep(0.5)
        self._feedback(handle, "LANDING", t0)
        self._end("land")
        return R(error_code=R.NONE)

    def _connected(self, name: str) -> bool:
        state = self.node.states.get(name)
        return state is not None and bool(state.connected)

    def _check_cancel(self, handle: Any) -> None:
        """A cancel: before any take-off it ends the goal with nothing commanded; after, every
        drone told to take off holds, then does what ``on_cancel`` says."""
        if not handle.is_cancel_requested:
            return
        if not self._up:
            raise MissionFailed(R.CANCELED, "canceled before takeoff: nothing was commanded")
        self._end(self._on_cancel, hold_first=True, drones=self._up)
        raise MissionFailed(R.CANCELED, f"canceled: every drone held, then {self._on_cancel}")

    def _until(self, handle: Any, condition: Callable[[], bool], timeout_s: float) -> bool:
        """Wait for ``condition`` (True) or ``timeout_s`` (False); a cancel ends the wait."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self._check_cancel(handle)
            if condition():
                return True
            time.sleep(0.05)
        return bool(condition())

    def _adopt(self, text: str) -> None:
        """The fleet's own reading of the instruction (the rules reader, the planners' default):
        the split keeps avoid regions out of every part, and the cells to cover are its
        required cells."""
        node = self.node
        try:
            spec = parse_instruction(text, node.coord.grid.width, node.coord.grid.height) if text else None
        except SkypilotError as exc:
            raise MissionFailed(R.INVALID_GOAL, f"instruction refused: {exc}") from None
        node.coord.spec = spec
        node._resplit("new instruction")

    def _instruct(self, handle: Any, name: str, text: str) -> None:
        """Drone ``name``'s planner adopts ``text`` and plans (asked again while it has no map or
        pose yet: its fleet view follows the split)."""
        deadline = time.monotonic() + WAIT_S
        while True:
            self._check_cancel(handle)
            res = self._call(self.planners[name], PlanPath.Request(instruction=text), f"{name} plan")
            if res.success:
                return
            if res.error_code not in (PlanPath.Response.NO_MAP, PlanPath.Response.NO_POSE) or time.monotonic() > deadline:
                code = R.INVALID_GOAL if res.error_code == PlanPath.Response.INVALID_REQUEST else R.NO_PLAN
                raise MissionFailed(code, f"{name}: the planner answered {res.message}")
            time.sleep(0.2)

    def _start_all(self, handle: Any) -> None:
        """Start each drone once its bridge holds a first segment; all are asked in turn (one's
        first cells may wait on another's flying on)."""
        pending = list(self.node.names)
        deadline = time.monotonic() + 2 * WAIT_S
        while pending:
            self._check_cancel(handle)
            for n in list(pending):
                res = self._trigger(n, "start")
                if res.success:
                    pending.remove(n)
                elif time.monotonic() > deadline:
                    raise MissionFailed(R.NO_PLAN if "no accepted plan" in res.message else R.START_FAILED,
                                        f"{n}: start refused: {res.message}")
                elif "no accepted plan" not in res.message:
                    raise MissionFailed(R.START_FAILED, f"{n}: start refused: {res.message}")
            time.sleep(0.2)

    def _end(self, command: str, hold_first: bool = False, drones: list[str] | None = None) -> None:
        """Every drone still flying (not lost, not landed by the coordinator; of ``drones`` if
        given) holds, then lands / returns / keeps holding; each is asked whatever another
        answered (a bridge that does not answer is named with the refusals)."""
        node = self.node
        # a drone whose bridge ended its flight is still brought down, unless its end is another's
        ended = {n for n in node.ended if node.states[n].bridge_state not in BRIDGE_OWNED_ENDS}
        lost = (node.coord.lost if node.coord is not None else set()) - ended
        flying = [n for n in (drones if drones is not None else node.names) if n not in lost]
        refused = []
        for n in flying:
            try:
                if hold_first:
                    self._trigger(n, "hold")
                if command != "hold":
                    node.landing.add(n)  # told to come down: its bridge's landing is no end of its own
                    res = self._trigger(n, command)
                    if not res.success:
                        refused.append(f"{n}: {res.message}")
            except TimeoutError as exc:
                refused.append(str(exc))
        if refused:
            raise MissionFailed(R.LAND_FAILED, f"{command} refused: {'; '.join(refused)}")
        # the drones the coordinator landed on their own (their part flown) are coming down too
        self._await_mode(flying + sorted(node.landing - set(flying)), LANDING_MODES.get(command, ""))

    def _await_mode(self, names: list[str], mode: str) -> None:
        """Until every drone of ``names`` reports ``mode`` (or is disarmed), at most MODE_WAIT_S:
        the result's modes are the drones' once the command took, not the state before it."""
        states = self.node.states
        deadline = time.monotonic() + MODE_WAIT_S
        while mode and time.monotonic() < deadline and not all(
                n in states and (states[n].flight_mode == mode or not states[n].armed) for n in names):
            time.sleep(0.05)

    # --- progress ---
    def _required(self) -> np.ndarray:
        """The mission's required flyable cells (every free cell without an instruction)."""
        coord = self.node.coord
        if coord.plan is None:
            return ~coord.field().obstacles
        return coord.plan.task.want

    def _covered(self) -> bool:
        visited = self.node.coord.coverage().visits > 0
        return bool((visited | ~self._required()).all())

    def _per_drone(self) -> tuple[list[str], list[int], list[int]]:
        node = self.node
        coord = node.coord
        visited = coord.coverage().visits > 0
        states, covered, remaining = [], [], []
        plan = coord.plan
        for n in node.names:
            mine = coord.visits.get(n)
            covered.append(int((mine > 0).sum()) if mine is not None else 0)
            left = 0
            if plan is not None and n in plan.names:
                left = sum(1 for x, y in plan.part(plan.names.index(n)) if not visited[y, x])
            remaining.append(left)
            gate = node.gate.drones[n]
            if n in node.landing:
                states.append("landing")
            elif n in node.ended:
                states.append(f"ended: {node.ended[n]}")
            elif n in coord.lost:
                states.append("lost")
            elif gate.waiting_on and gate.at == gate.released:
                states.append(f"waiting: {gate.waiting_on}")
            else:
                st = node.states.get(n)
                states.append(st.bridge_state if st is not None else "unknown")
        return states, covered, remaining

    def _feedback(self, handle: Any, state: str, t0: float) -> None:
        required = self._required()
        visited = self.node.coord.coverage().visits > 0
        n_req = int(required.sum())
        done = int((visited & required).sum())
        states, covered, remaining = self._per_drone()
        handle.publish_feedback(FleetCoverageSearch.Feedback(
            state=state, coverage_rate=done / max(n_req, 1), cells_covered=done, cells_remaining=n_req - done,
            drones=list(self.node.names), drone_states=states, drone_cells_covered=covered,
            drone_cells_remaining=remaining, elapsed=duration(time.monotonic() - t0)))

    def _fill(self, result: FleetCoverageSearch.Result, t0: float) -> None:
        node = self.node
        result.drones = list(node.names)
        result.elapsed = duration(time.monotonic() - t0)
        result.gate_waits = sum(d.waits for d in node.gate.drones.values())
        result.vehicle_modes = [node.states[n].flight_mode if n in node.states else "" for n in node.names]
        if node.coord is None:
            return
        required = self._required()
        visited = node.coord.coverage().visits > 0
        result.cells_required = int(required.sum())
        result.cells_covered = int((visited & required).sum())
        result.coverage_rate = result.cells_covered / max(result.cells_required, 1)
        _, covered, _ = self._per_drone()
        result.drone_cells_covered = covered
        result.lost = sorted((node.coord.lost - node.landing) | set(node.ended))
