"""Starting an accepted plan in the vehicle bridge: the checks before a start (link, plan, field,
altitude, a stop that overtook it), then the mission-mode start (take-off, AUTO.MISSION, from the
vehicle's own cell on in flight) or the OFFBOARD one (anchored at the vehicle's cell, refused
there when the plan does not start at or next to it), and ending the OFFBOARD walk. Plan
acceptance is ``bridge_plans`` (which mixes this in); the walk itself ``bridge_offboard_walk``.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Sequence

from .bridge_offboard_walk import BridgeOffboardWalk
from .bridge_state import BridgeState, settle
from .bridge_types import Outcome
from .commands import CommandResult
from .px4 import MAV_RESULT_TEMPORARILY_REJECTED, mode_name
from .safety import Cell, reanchor_check, vehicle_cell
from .watchdog import MAV_LANDED_STATE_ON_GROUND

log = logging.getLogger("skypilot.mavlink.bridge")
S = BridgeState
UPLOAD_WAIT_S = 30.0  # a start waits this long at most for the first mission's upload


class BridgePlanStart(BridgeOffboardWalk):
    """Plan start, for ``BridgePlans`` (and so ``VehicleBridge``)."""

    # declared for the type checker (VehicleBridge.__init__ sets them); no class defaults
    _fly_thread: threading.Thread | None
    field_problem: str
    field_pending: str
    _uploading: threading.Lock  # held while a mission upload is in progress
    _item_reached: Callable[[int], None]  # VehicleBridge's
    _plan: list[tuple[float, float]]  # the accepted plan's points (ENU) and cells (BridgePlans')
    _plan_cells: list[Cell]

    def start(self) -> Outcome:
        """Fly the accepted plan (resume from the next unreached cell after a hold); later
        plans then fly as they arrive, until hold, land, RTL, clear, breach or link loss.
        In offboard the plan is flown from the centre of the vehicle's cell; one that does not
        start there or next to it is refused (``replan_needed``) and, while flying plans, the
        vehicle holds at that centre for the next one."""
        with self._command_lock:
            return self._start_checked(self._stops, arriving=False)

    def _start_checked(self, since: int, arriving: bool) -> Outcome:
        self._replan_needed = ""
        out = self._start(since, arriving)
        if out.ok:
            self._stalled = ""  # a new flight: the watchdog's error is history
        if (not out.ok and self.machine.effective is not S.REPLAN_HOLD
                and self._overtaken(since) is None):
            # refused: nothing flies on its own (a refusal at the vehicle's cell went to
            # REPLAN_HOLD or HOLDING itself; a stop that overtook the start has its own state)
            self._stop_wanting(f"start refused: {out.message}")
        return out

    def _start(self, since: int, arriving: bool) -> Outcome:
        """Success is FLYING, a plan refused at the vehicle's cell REPLAN_HOLD or HOLDING; any
        other refusal after the link and plan checks leaves nothing held by us (IDLE). Every
        step first checks that no stop came after ``since``; a plan that ``arriving`` (not the
        operator's start) never arms the vehicle."""
        if (bad := self._need_link()) is not None:
            return bad
        if not self._plan and self._uploading.locked():
            # the first plan is still going up (89 items took 2.7-2.9 s on a loaded machine, and
            # the executive's start came first: s16 m2): wait for it, bounded
            log.info("start: waiting for the mission upload in progress")
            if self._uploading.acquire(timeout=UPLOAD_WAIT_S):
                self._uploading.release()
        if not self._plan:
            return Outcome(False, "start refused: no accepted plan")
        if (why := self.field_problem or self.field_pending):
            return Outcome(False, f"start refused: {why}")
        if arriving and not self._armed:
            return Outcome(False, "plan not flown: the vehicle is disarmed (call start to arm and fly it)")
        self.height_checked.wait(timeout=5.0)  # the verdict comes with the link's first checks
        height = self._altitude_decision(self.config.altitude_m)
        if height.altitude_m is None:
            return self._fail(f"start refused: altitude {self.config.altitude_m:.2f} m {height.message}")
        if self.machine.holding:  # no longer held; between plans in flight it still flies on
            if not self._go_unless_stopped(since, settle(False, self.machine.flies_next_plan), "start"):
                return self._not_started(since)
        self.breach.breach_since = None
        if self.config.link_mode == "mission":
            return self._start_mission(since)
        if self._frame is None:
            return Outcome(False, "start refused: no HOME_POSITION yet")
        self._stop_flying()
        if (unsettled := self._wait_estimate(since)):
            return self._fail(f"start refused: {unsettled}")
        if (late := self._overtaken(since)) is not None:
            return late
        anchor = self._freeze_at_vehicle_cell()
        if anchor is None:
            pos = self.position_enu()
            where = "no position yet" if pos is None else f"at ({pos[0]:.2f}, {pos[1]:.2f}) m"
            return Outcome(False, f"start refused: vehicle {where}, not in a cell of the field")
        in_offboard = (self._armed and mode_name(self._custom_mode) == "OFFBOARD"
                       and self.offboard.streaming)
        reason = (reanchor_check(self._plan_cells[self._next_cell:], anchor)
                  if self._next_cell < len(self._plan) else None)
        if (late := self._overtaken(since)) is not None:
            return late
        if reason is not None:
            return self._refuse_at_cell(anchor, reason, hold=in_offboard)
        if not in_offboard:
            engaged = self.arm() if not self._armed else self._engage_offboard()
            if not engaged:
                return engaged
        with self._lock:  # atomic with _preempt: a stop after this point ends the thread it finds
            # the state before the thread: its plan may end at once
            if self._stops != since or not self._go(S.FLYING, "start: offboard"):
                return self._not_started(since)
            self._fly_stop.clear()
            self._fly_thread = threading.Thread(target=self._fly_offboard, args=(anchor,),
                                                name="offboard-plan", daemon=True)
            self._fly_thread.start()
        self._status = (f"flying {len(self._plan) - self._next_cell} cells in OFFBOARD "
                        f"from cell ({anchor[0]}, {anchor[1]})")
        return Outcome(True, self._status)

    def _start_mission(self, since: int) -> Outcome:
        """Mission mode's part of ``_start``: on the ground wait for the estimate, check the
        mission's first cell, take off; then AUTO.MISSION (retried while PX4 checks it)."""
        # arm first (in hold on the ground), then Mission: older PX4 releases only engage
        # Mission when armed, newer ones accept either order
        was_armed = self._armed
        if not was_armed or self._landed_state == MAV_LANDED_STATE_ON_GROUND:
            # PX4 does not climb into a mission that has no take-off item (seen on SITL:
            # item 0 "reached" on the ground until auto-disarm): take off first
            if (unsettled := self._wait_estimate(since)):
                return self._fail(f"start refused: {unsettled}")
            if (late := self._overtaken(since)) is not None:
                return late
            if (moved := self._mission_start_cell()) is not None:
                return moved
            up = self._takeoff(0.0)
            if not up or not self._climbed(since):
                if not was_armed and not self._overtaken(since):
                    self.commands.arm(False)  # do not leave it armed on the ground
                return up if not up else Outcome(False, "start refused: the take-off did not climb")
        if (late := self._overtaken(since)) is not None:
            return late
        mode = self._cmd(self._set_mode_retrying("mission"), "AUTO.MISSION")
        if not mode:
            if not was_armed:
                self.commands.arm(False)  # do not leave it armed on the ground
            return mode
        # an OFFBOARD take-off's setpoints (``mission_takeoff``) end once PX4 flies the mission,
        # not before: PX4 would take their end for an offboard loss while still in OFFBOARD
        self.offboard.stop()
        if not self._go_unless_stopped(since, S.FLYING, "start: mission"):
            return self._not_started(since)
        if was_armed and self._landed_state != MAV_LANDED_STATE_ON_GROUND:
            self._skip_own_cell()
        self._status = f"flying mission of {len(self._plan)} cells"
        return Outcome(True, self._status)

    def _skip_own_cell(self) -> None:
        """A mission uploaded in flight starts with the centre of the vehicle's own cell: PX4
        flew back to it at every replan, stopped there (its velocity estimate then biased), and
        the localizer's cell flipped back and forth (replan after replan on PX4 SIH). The vehicle
        is in that cell (it is covered), and a straight leg from anywhere in it to the centre of
        a 4-adjacent cell stays inside the two cells: the mission goes on from the next item."""
        if not self._in_first_cell(self._plan_cells):
            return
        cell = self._plan_cells[0]
        numbers = self.progress.numbers  # (mission_legs: waypoint 1 flies to cells[1])
        result = self.missions.set_current_item(numbers.seq(1))
        if result.ok:
            self._item_reached(numbers.seq(0))
        log.info("mission in flight: the vehicle is in its first cell (%d, %d); from item %d (%s)",
                 cell[0], cell[1], numbers.seq(1), result.message)

    def _in_first_cell(self, cells: Sequence[Cell]) -> bool:
        """The vehicle is in ``cells[0]`` (item 1's) and ``cells[1]`` is a 4-neighbour of it."""
        pos = self.position_enu()
        cell = vehicle_cell(self.config.limits, pos[0], pos[1]) if pos is not None else None
        return (cell is not None and len(cells) >= 2 and cells[0] == cell
                and abs(cells[1][0] - cell[0]) + abs(cells[1][1] - cell[1]) == 1)

    def _flies_on_at_once(self) -> bool:
        """A plan arriving now replaces the mission in flight (receding horizon, or auto_start)."""
        return (self._armed and self._landed_state != MAV_LANDED_STATE_ON_GROUND
                and (self.machine.flies_next_plan or self.config.auto_start))

    def _mission_start_cell(self) -> Outcome | None:
        """Mission mode on the ground, the estimate settled: the uploaded mission was anchored
        (or not) on a position that may still have been converging, so its first cell must be
        the vehicle's cell or a 4-neighbour of it (PX4 flies straight there), else the plan is
        refused at the vehicle's cell and a replan asked for. None: fly it."""
        pos = self.position_enu()
        if pos is None or not self._plan_cells:
            return None
        cell = vehicle_cell(self.config.limits, pos[0], pos[1])
        if cell is None:
            return self._fail(f"start refused: vehicle at ({pos[0]:.2f}, {pos[1]:.2f}) m, "
                              "not in a cell of the field")
        reason = reanchor_check(self._plan_cells, cell)
        return None if reason is None else self._refuse_at_cell(cell, reason, hold=False)

    def wait_climbed(self, timeout_s: float = 30.0) -> bool:
        """After ``takeoff``: True once every height the vehicle reports is within 0.3 m of the
        take-off's altitude (``_climbed``), False at ``timeout_s``, a stop or a link loss."""
        return self._climbed(self._stops, timeout_s, self.takeoff_altitude_m)

    def _climbed(self, since: int, timeout_s: float = 30.0, altitude_m: float | None = None) -> bool:
        """After a take-off: every height the vehicle reports (the estimate, and the range
        finder when heard) is within 0.3 m of ``altitude_m`` (default: the flight altitude),
        before ``timeout_s`` and before any stop. On PX4 SIH the estimate once rose to 0.72 m
        while the range finder read 0.20 m; the mission started on the estimate then flew at 0.2 m."""
        deadline = time.monotonic() + timeout_s
        alt = self.flight_altitude() if altitude_m is None else altitude_m
        while time.monotonic() < deadline and self._stops == since and self.link.connected:
            heights = [h for h in self.heights().values() if math.isfinite(h)]
            if self.position_enu() is not None and heights and min(heights) >= alt - 0.3:
                return True
            time.sleep(0.05)
        return False

    def _set_mode_retrying(self, mode: str, tries: int = 4) -> CommandResult:
        """PX4 answers TEMPORARILY_REJECTED to AUTO.MISSION right after an upload (its mission
        check has not run yet; accepted 0.5 s later on SITL): ask again a few times."""
        res = self.commands.set_mode(mode)
        for _ in range(tries - 1):
            if res.result != MAV_RESULT_TEMPORARILY_REJECTED or not self.link.connected:
                break
            time.sleep(0.5)
            res = self.commands.set_mode(mode)
        return res

    def _not_started(self, since: int) -> Outcome:
        """Why a start's state change did not happen (``Outcome`` is falsy when not ok, so
        never chain these with ``or``)."""
        late = self._overtaken(since)
        if late is not None:
            return late
        return Outcome(False, f"start refused: no start from {self.machine.effective.value}")

    def _freeze_at_vehicle_cell(self) -> Cell | None:
        """End the setpoint's walk toward the old target and return the vehicle's cell (None:
        no position, or outside the field). The setpoint leads the vehicle: when it has already
        crossed into another cell, it is put back on the vehicle, so that the way to the centre
        (``anchor_legs``) is commanded from inside the vehicle's cell."""
        pos, ned = self.position_enu(), self._pos_ned
        if pos is None or ned is None:
            return None
        limits = self.config.limits
        cell = vehicle_cell(limits, pos[0], pos[1])
        sp = self.offboard.setpoint if self.offboard.streaming else None
        if sp is not None:
            sp_enu = self._frame.local_ned_to_enu(*sp)
            self.offboard.freeze(None if vehicle_cell(limits, sp_enu[0], sp_enu[1]) == cell
                                 else ned)
        return cell

    def _refuse_at_cell(self, anchor: Cell, reason: str, hold: bool) -> Outcome:
        """The plan does not start at or next to the vehicle's cell: drop it, hold at that
        cell's centre (in OFFBOARD) or where PX4 holds, and say a replan is needed."""
        with self._lock:
            self._plan, self._plan_cells, self._next_cell = [], [], 0
        self._replan_needed = reason
        cell = f"({anchor[0]}, {anchor[1]})"
        # holding in OFFBOARD, or between plans in flight: the replan flies as it arrives; on
        # the ground nothing starts
        wanted = hold or self.machine.flies_next_plan
        self._go(S.REPLAN_HOLD if wanted else S.HOLDING, f"plan refused at cell {cell}")
        if hold:
            self._fly_stop.clear()
            self._fly_thread = threading.Thread(target=self._fly_offboard, args=(anchor, False),
                                                name="offboard-hold", daemon=True)
            self._fly_thread.start()
            then = f"holding at the centre of cell {cell}; replan needed"
        else:
            then = "nothing flown; replan needed"
        self._status = f"plan refused: {reason}; {then}"
        log.warning(self._status)
        self._emit_progress()
        return Outcome(False, self._status)

    def _stop_flying(self) -> None:
        self._fly_stop.set()
        t = self._fly_thread
        if t is not None and t is not threading.current_thread():
            # long enough for the plan's own last command (its hold at plan complete, with
            # every retry) to be answered before the caller sends the next one
            c = self.commands.timeouts
            t.join(timeout=2.0 + c.timeout_s * (c.retries + 1) + c.in_progress_timeout_s)
        self._fly_thread = None
