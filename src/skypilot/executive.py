"""The coverage mission executive's logic, without ROS: one CoverageSearch goal, start to end.

A goal is checked into a :class:`MissionGoal`; :func:`fly_mission` then drives one explicit
state machine (:class:`MissionMachine`, ``skypilot.executive_state``)::

    IDLE -> TAKING_OFF -> COVERING -> LANDING -> DONE
      |          |            |          |
      +----------+------------+----------+--> FAILED        (an error: a named ErrorCode)
      +----------+------------+--> CANCELING -> DONE | FAILED  (a cancel: hold, then on_cancel)

IDLE is the pre-flight part (the map, the link, the planner options, the instruction and a
first plan); nothing has been commanded to the vehicle there, so a failure or a cancel in IDLE
commands nothing. Once airborne, every way out ends on the ground or holding: a timeout lands
(code TIMEOUT), a lost link fails at once (the autopilot's own failsafe owns the vehicle), a
flight the bridge or the autopilot ended by itself fails with FLIGHT_ENDED and their reason
(landed first unless another owns the end: a return, PX4's own mode, a hold), a cancel holds
and then lands, returns or keeps holding as the goal says.

Everything the mission does to the world goes through a :class:`MissionLink` (the ROS node
implements it with service clients and subscriptions; the tests with a scripted fake), and time
through ``now`` / ``sleep``, so the whole sequence runs here without ROS and without waiting.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from skypilot.errors import RefusedInputError
from skypilot.executive_goal import CancelAction, ErrorCode, MissionGoal
from skypilot.executive_progress import (
    BRIDGE_FLYING_STATES,
    BRIDGE_OWNED_ENDS,
    BRIDGE_PRESTART_HOLDS,
    CoverageSnapshot,
    Progress,
    VehicleSnapshot,
    bridge_ended,
    parse_spec,
    progress,
    required_cells,
    required_mask,
)
from skypilot.executive_state import AIRBORNE, ExecState, MissionMachine, S
from skypilot.grid import Cell
from skypilot.mission import MissionSpec

log = logging.getLogger("skypilot.executive")


# --- the world, as the mission sees it ----------------------------------------------------------
@dataclass(frozen=True)
class CallResult:
    ok: bool
    message: str = ""


@dataclass(frozen=True)
class PlanAnswer:
    ok: bool
    message: str
    spec_json: str = ""
    plan_id: int = 0


class MissionLink(Protocol):
    """What the executive needs from the graph (the node: topics and service clients)."""

    def coverage(self) -> CoverageSnapshot | None: ...
    def cell_entries(self) -> list[tuple[int, Cell]]:
        """(trajectory_length, current_cell) of every coverage map since the last call, oldest
        first: the flown path, even when several maps arrive between two polls."""
        ...
    def vehicle(self) -> VehicleSnapshot | None: ...
    def latest_plan_id(self) -> int: ...
    def set_planner(self, values: dict[str, str | int | float]) -> CallResult: ...
    def instruction_in_force(self) -> str | None:
        """The planner's instruction as its latest mission spec says (None: not known)."""
        ...
    def request_plan(self, instruction: str, adopt: bool = True) -> PlanAnswer:
        """A plan for ``instruction``: adopted and published by the planner, or (``adopt``
        false) only computed, as a query."""
        ...
    def vehicle_command(self, name: str, altitude_m: float = 0.0) -> CallResult: ...
    def publish_feedback(self, state: ExecState, progress: Progress | None, plan_id: int,
                         vehicle: VehicleSnapshot | None, elapsed_s: float) -> None: ...
    def cancel_requested(self) -> bool: ...


@dataclass(frozen=True)
class ExecutiveConfig:
    """The executive's own waits (node parameters of the same names)."""

    map_wait_s: float = 20.0         # for the first coverage_map (with a current cell: a pose)
    link_wait_s: float = 10.0        # for a VehicleState with connected = true
    land_wait_s: float = 60.0        # land / RTL accepted -> disarmed (on the ground)
    hold_wait_s: float = 10.0        # hold accepted -> VehicleState.holding
    plan_wait_s: float = 30.0        # take-off -> the bridge has accepted a plan (mission mode uploads it)
    feedback_period_s: float = 0.2
    poll_s: float = 0.05

    def validate(self) -> ExecutiveConfig:
        for name in ("map_wait_s", "link_wait_s", "land_wait_s", "hold_wait_s", "plan_wait_s",
                     "feedback_period_s", "poll_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise RefusedInputError(f"{name} must be > 0 s, got {value}")
        return self


@dataclass
class MissionOutcome:
    """What the result message carries."""

    error_code: ErrorCode
    error_msg: str
    progress: Progress | None
    flown_path: list[Cell]
    collision_free: bool
    collisions_known: bool
    vehicle_mode: str
    elapsed_s: float
    path_gaps: int  # cell entries whose coverage maps never arrived: the path skips them
    history: list[tuple[ExecState, ExecState, str]]


class _Canceled(Exception):
    """The goal's cancel was requested: unwinds whatever phase was waiting."""


class MissionRun:
    """One goal flown through :class:`MissionMachine`: :meth:`run` returns its outcome.

    Each phase is one method; every wait goes through :meth:`_wait`, which observes the map
    (progress, the flown path), publishes feedback, and raises on a cancel (in IDLE, TAKING_OFF
    and COVERING) or fails the mission on a lost link (once airborne)."""

    def __init__(self, goal: MissionGoal, link: MissionLink, config: ExecutiveConfig | None = None,
                 now: Callable[[], float] | None = None, sleep: Callable[[float], None] | None = None,
                 on_transition: Callable[[str], None] | None = None) -> None:
        import time  # the defaults only: tests pass a fake clock

        self.goal, self.link = goal, link
        self.config = (config or ExecutiveConfig()).validate()
        self.now = now or time.monotonic
        self.sleep = sleep or time.sleep
        self.machine = MissionMachine(listener=on_transition)
        self.t0 = self.now()
        self.path: list[Cell] = []
        self.path_gaps = 0  # cell entries whose maps never arrived (trajectory_length jumped)
        self.progress: Progress | None = None
        self.spec: MissionSpec | None = None
        self._start: Cell | None = None
        self._trajectory_length = 0
        self._required = np.zeros((0, 0), dtype=bool)  # mask of the cells to cover, from the latest map
        self._obstacles_key = b""
        self._last_feedback = -math.inf
        self._seen_armed = False
        self._ended_by_bridge = ""  # the bridge's reason, once it ended the flight by itself
        self._bridge_owned = False  # ... to an end another owns (its return, PX4's mode, a hold)
        self._seen_flying = False  # the bridge reported flying since COVERING began

    # --- the sequence -----------------------------------------------------------------------
    def run(self) -> MissionOutcome:
        try:
            if self._preflight() and self._take_off() and self._cover():
                self._land(S.DONE, "mission complete")
        except _Canceled:
            self._cancel()
        except Exception as exc:  # noqa: BLE001 - a goal always gets a result, the vehicle a safe end
            log.exception("mission failed unexpectedly")
            self._fail_safely(ErrorCode.UNKNOWN, f"{type(exc).__name__}: {exc}")
        self._feedback(force=True)
        return self._outcome()

    def _preflight(self) -> bool:
        """IDLE: the map, the link, the planner's options, the instruction and a first plan."""
        if not self._wait(lambda: self._snapshot_with_cell() is not None, self.config.map_wait_s):
            self.machine.fail(ErrorCode.NO_MAP, f"no coverage_map with the vehicle's cell within "
                                                f"{self.config.map_wait_s:g} s (coverage_mapper: map and pose?)")
            return False
        if not self._wait(lambda: (v := self.link.vehicle()) is not None and v.connected and v.fresh,
                          self.config.link_wait_s):
            v = self.link.vehicle()
            why = ("no vehicle_state from mavlink_bridge" if v is None
                   else "vehicle_state stopped (mavlink_bridge not active?)" if not v.fresh
                   else "mavlink_bridge reports no autopilot link")
            self.machine.fail(ErrorCode.NO_LINK, f"{why} within {self.config.link_wait_s:g} s")
            return False
        values = self.goal.planner_parameters()
        if values:
            out = self.link.set_planner(values)
            if not out.ok:
                self.machine.fail(ErrorCode.INVALID_GOAL, f"the planner refused {values}: {out.message}")
                return False
        self._check_cancel()
        # an instruction already in force (the operator said it on the topic) is not adopted
        # again: that would only re-plan and publish the same plan once more
        said = self.goal.instruction
        answer = self.link.request_plan(said, adopt=bool(said) and said != self.link.instruction_in_force())
        if not answer.ok:
            refused = answer.message.startswith("instruction refused")
            self.machine.fail(ErrorCode.INVALID_GOAL if refused else ErrorCode.NO_PLAN, answer.message)
            return False
        snap = self._snapshot_with_cell()
        if snap is None or snap.current_cell is None:  # the newest map is unreadable or lost the vehicle
            self.machine.fail(ErrorCode.NO_MAP, "the coverage map lost the vehicle's cell before takeoff")
            return False
        self.spec, self._start = parse_spec(answer.spec_json), snap.current_cell
        self.path, self._trajectory_length = [snap.current_cell], snap.trajectory_length
        self.link.cell_entries()  # what was flown before this goal is not its path
        self._observe()
        self._check_cancel()
        if self.progress is not None and self.progress.complete:
            self.machine.to(S.DONE, f"all {self.progress.cells_required} required cells already covered")
            return False
        return True

    def _take_off(self) -> bool:
        self.machine.to(S.TAKING_OFF, f"plan {self.link.latest_plan_id()} for {self.goal.instruction!r}")
        self._feedback(force=True)
        out = self.link.vehicle_command("takeoff", self.goal.altitude_m)
        if not out.ok:
            self.machine.fail(ErrorCode.TAKEOFF_FAILED, out.message)
            return False
        self._check_cancel()
        # the bridge flies an accepted plan only: in mission mode the plan's upload to PX4 may
        # still be under way after take-off (a start then is refused "no accepted plan")
        if not self._wait(self._plan_accepted, self.config.plan_wait_s):
            self._land(S.FAILED, f"start refused: the bridge accepted no plan within "
                                 f"{self.config.plan_wait_s:g} s", ErrorCode.START_FAILED)
            return False
        out = self.link.vehicle_command("start")
        if not out.ok:  # in the air (or arming): bring it down before failing
            self._land(S.FAILED, f"start refused: {out.message}", ErrorCode.START_FAILED)
            return False
        self._check_cancel()
        return True

    def _cover(self) -> bool:
        self.machine.to(S.COVERING, "flying the planner's plans")
        deadline = self.t0 + self.goal.timeout_s
        done = self._wait(lambda: self.progress is not None and self.progress.complete,
                          max(0.0, deadline - self.now()))
        if self._ended_by_bridge:
            if self._bridge_owned:  # its return, PX4's or a pilot's mode, a hold: no land over it
                self.machine.fail(ErrorCode.FLIGHT_ENDED, self._ended_by_bridge)
            else:  # stalled, breached or landing by itself: see it down (land is what it does anyway)
                self._land(S.FAILED, self._ended_by_bridge, ErrorCode.FLIGHT_ENDED)
            return False
        if self.machine.finished:  # the link dropped or the vehicle came down by itself
            return False
        if not done:
            p = self.progress
            left = f"{p.cells_remaining} of {p.cells_required} cells uncovered" if p else "no progress"
            self._land(S.FAILED, f"timeout after {self.goal.timeout_s:g} s: {left}", ErrorCode.TIMEOUT)
            return False
        return True

    def _land(self, end: ExecState, reason: str, code: ErrorCode = ErrorCode.NONE) -> None:
        """LANDING, then ``end``: DONE (success) or FAILED with ``code`` once on the ground."""
        self.machine.to(S.LANDING, reason)
        self._feedback(force=True)
        ok, message = self._command_and_wait("land", lambda v: not v.armed, self.config.land_wait_s,
                                             "on the ground (disarmed)")
        if not ok:
            self.machine.fail(ErrorCode.LAND_FAILED, f"{reason}; then {message}")
        elif end is S.DONE:
            self.machine.to(S.DONE, reason)
        else:
            self.machine.fail(code, reason)

    def _cancel(self) -> None:
        """CANCELING: hold (when airborne), then land / return / keep holding; CANCELED."""
        airborne = self.machine.state in AIRBORNE
        self.machine.to(S.CANCELING, f"cancel requested, then {self.goal.on_cancel.value}")
        self._feedback(force=True)
        if not airborne:
            self.machine.error_code, self.machine.error_msg = ErrorCode.CANCELED, "canceled before takeoff"
            self.machine.to(S.DONE, "canceled before takeoff")
            return
        steps = ["held"]
        ok, message = self._command_and_wait("hold", lambda v: v.holding, self.config.hold_wait_s, "holding")
        if not ok and self.goal.on_cancel is CancelAction.HOLD:
            self.machine.fail(ErrorCode.LAND_FAILED, f"canceled, but {message}")
            return
        if not ok:
            steps = [f"not held ({message})"]
        if self.goal.on_cancel is not CancelAction.HOLD:
            ok, message = self._command_and_wait(self.goal.on_cancel.value, lambda v: not v.armed,
                                                 self.config.land_wait_s, "on the ground (disarmed)")
            if not ok:
                self.machine.fail(ErrorCode.LAND_FAILED, f"canceled, {steps[0]}, but {message}")
                return
            steps.append("landed" if self.goal.on_cancel is CancelAction.LAND else "returned and landed")
        self.machine.error_code = ErrorCode.CANCELED
        self.machine.error_msg = "canceled: " + ", then ".join(steps)
        self.machine.to(S.DONE, self.machine.error_msg)

    def _fail_safely(self, code: ErrorCode, message: str) -> None:
        """An unexpected error: land if the vehicle was commanded up, then FAILED with ``code``."""
        if self.machine.finished:
            return
        if self.machine.state in AIRBORNE:
            try:
                self._land(S.FAILED, message, code)
                return
            except Exception:  # noqa: BLE001 - already failing: report the first error
                log.exception("landing after an error failed too")
        if not self.machine.finished:  # every state that is not final may go to FAILED
            self.machine.fail(code, message)

    # --- waiting and observing --------------------------------------------------------------
    def _command_and_wait(self, name: str, reached: Callable[[VehicleSnapshot], bool], wait_s: float,
                          what: str) -> tuple[bool, str]:
        """Call the bridge's ``name`` service and wait until the vehicle is ``what``."""
        out = self.link.vehicle_command(name)
        if not out.ok:
            return False, f"{name} refused: {out.message}"
        if not self._wait(lambda: (v := self.link.vehicle()) is not None and reached(v), wait_s,
                          cancelable=False):
            v = self.link.vehicle()
            return False, f"{name}: not {what} within {wait_s:g} s (mode {v.mode if v else '?'})"
        return True, out.message

    def _wait(self, condition: Callable[[], bool], timeout_s: float, cancelable: bool = True) -> bool:
        """Poll ``condition`` until true (True) or ``timeout_s`` (False). Observes and publishes
        feedback meanwhile; a cancel raises _Canceled, a lost link in the air fails the mission."""
        deadline = self.now() + timeout_s
        while True:
            self._observe()
            if cancelable:
                self._check_cancel()
            if self._vehicle_lost():
                return False
            if condition():
                return True
            if self.now() >= deadline:
                return False
            self._feedback()
            self.sleep(self.config.poll_s)

    def _check_cancel(self) -> None:
        if self.link.cancel_requested() and self.machine.state in (S.IDLE, *AIRBORNE):
            raise _Canceled

    def _vehicle_lost(self) -> bool:
        """Covering only: the link dropped (LINK_LOST), the vehicle disarmed by itself
        (FLIGHT_ENDED), or the bridge ended the flight (its reason kept for :meth:`_cover`)."""
        if self.machine.state is not S.COVERING:
            return False
        v = self.link.vehicle()
        if v is None:
            return False
        if not v.fresh:
            self.machine.fail(ErrorCode.LINK_LOST, "vehicle_state stopped in flight (the bridge deactivated "
                                                   "or exited; PX4's own failsafes own the vehicle)")
            return True
        if not v.connected:
            self.machine.fail(ErrorCode.LINK_LOST, f"the autopilot link dropped in flight (mode {v.mode})")
            return True
        self._seen_armed = self._seen_armed or v.armed
        if self._seen_armed and not v.armed:
            self.machine.fail(ErrorCode.FLIGHT_ENDED, f"the vehicle disarmed in flight (mode {v.mode}): "
                                                      f"{v.reason or 'an autopilot failsafe?'}")
            return True
        self._seen_flying = self._seen_flying or v.bridge_state in BRIDGE_FLYING_STATES
        if v.bridge_state in BRIDGE_PRESTART_HOLDS and not self._seen_flying:
            return False  # maybe the state from before the start: not yet an end
        self._ended_by_bridge, self._bridge_owned = bridge_ended(v), v.bridge_state in BRIDGE_OWNED_ENDS
        return bool(self._ended_by_bridge)

    def _plan_accepted(self) -> bool:
        """The bridge holds a plan to fly (or does not report it: then start says)."""
        v = self.link.vehicle()
        return v is not None and (v.plan_items is None or v.plan_items > 0)

    def _snapshot_with_cell(self) -> CoverageSnapshot | None:
        snap = self.link.coverage()
        return snap if snap is not None and snap.current_cell is not None else None

    def _observe(self) -> None:
        """Fold the newest coverage map in: the flown path, the required cells, the progress."""
        snap = self.link.coverage()
        if snap is None or self._start is None:
            return
        for length, cell in self.link.cell_entries():
            if length < self._trajectory_length:  # the mapper was reset: a new count
                self._trajectory_length = length
            elif length > self._trajectory_length:
                self.path_gaps += length - self._trajectory_length - 1
                self._trajectory_length = length
                self.path.append(cell)
        key = snap.grid.obstacles.tobytes()
        if key != self._obstacles_key:  # only a changed map changes what is reachable
            self._obstacles_key = key
            self._required = required_mask(snap.grid.obstacles.shape,
                                           required_cells(snap.grid, self._start, self.spec))
        self.progress = progress(snap, self._required)

    def _feedback(self, force: bool = False) -> None:
        now = self.now()
        if not force and now - self._last_feedback < self.config.feedback_period_s:
            return
        self._last_feedback = now
        self.link.publish_feedback(self.machine.state, self.progress, self.link.latest_plan_id(),
                                   self.link.vehicle(), now - self.t0)

    def _outcome(self) -> MissionOutcome:
        snap = self.link.coverage()
        known = snap is not None and bool(self.path)
        collision_free = snap is not None and known and not any(
            snap.grid.in_bounds(c) and not snap.grid.is_free(c) for c in self.path)
        vehicle = self.link.vehicle()
        return MissionOutcome(
            error_code=self.machine.error_code, error_msg=self.machine.error_msg, progress=self.progress,
            flown_path=list(self.path), collision_free=collision_free, collisions_known=known,
            vehicle_mode=vehicle.mode if vehicle else "", elapsed_s=self.now() - self.t0, path_gaps=self.path_gaps,
            history=list(self.machine.history))


def fly_mission(goal: MissionGoal, link: MissionLink, config: ExecutiveConfig | None = None,
                now: Callable[[], float] | None = None,
                sleep: Callable[[float], None] | None = None) -> MissionOutcome:
    """Fly one goal to its end (see the module docstring); never raises for the vehicle's sake."""
    return MissionRun(goal, link, config, now, sleep).run()

