"""Plans in the vehicle bridge: acceptance (the safety checks and their refusals, anchoring
at the vehicle's cell, mission upload) and a plan that arrives in flight flown at once; starting
them is ``bridge_plan_start`` (mixed in here), the OFFBOARD walk ``bridge_offboard_walk``.
``VehicleBridge`` (``skypilot.mavlink.bridge``) mixes this in; it works on the bridge's own
state (link, clients, telemetry, plan).
"""

from __future__ import annotations

import logging
import math
import threading
from collections.abc import Callable, Sequence

from .bridge_plan_start import BridgePlanStart
from .bridge_types import Outcome
from .mission import TURN_HOLD_S, MissionItem, missions_equal, waypoint_mission
from .mission_legs import LegProgress, MissionLegs, mission_legs
from .mission_numbers import MissionNumbers
from .mission_setback import set_back_turns
from .mission_speed import slow_edge_turns
from .mission_turns import acceptance_radii
from .px4 import MAV_CMD_DO_CHANGE_SPEED
from .safety import Cell, PlanCheck, check_cells, check_points, reanchor_check, vehicle_cell

log = logging.getLogger("skypilot.mavlink.bridge")


class BridgePlans(BridgePlanStart):
    """Plan acceptance (and, from ``BridgePlanStart``, start), for ``VehicleBridge``."""

    # declared for the type checker (VehicleBridge.__init__ sets them); no class defaults
    _fly_thread: threading.Thread | None
    field_problem: str
    field_pending: str
    _uploading: threading.Lock  # held while a mission upload is in progress
    leg_progress: LegProgress  # mission mode: the plan points reached
    _item_reached: Callable[[int], None]  # VehicleBridge's

    def check_plan(self, cells: Sequence[tuple[int, int]],
                   altitude_m: float | None = None) -> PlanCheck:
        return check_cells(self.config.limits, list(cells),
                           self.flight_altitude() if altitude_m is None else altitude_m)

    # --- plans ---
    def submit_plan(self, cells: Sequence[tuple[int, int]]) -> Outcome:
        """Validate a whole cell plan; nothing is sent unless every cell passes."""
        cells = [(int(c[0]), int(c[1])) for c in cells]
        if (refused := self._refusal(self.check_plan(cells), "plan")) is not None:
            return refused
        frame = self._frame.field
        targets = [frame.cell_to_enu(c) for c in cells]
        return self._accept_targets(targets, cells, f"{len(cells)} cells")

    def submit_points(self, points: Sequence[tuple[float, float]]) -> Outcome:
        """Validate a whole plan of ENU points (``PathPlan.waypoints``: from the start cell,
        cell centres plus sub-cell sweeps); steps longer than one cell are refused like cell
        jumps. Nothing is sent unless all pass. In offboard the first point must lie in the
        vehicle's cell or a 4-neighbour of it, as a cell plan's first cell must.

        What keeps the legs between points clear of obstacles is the planner, not this check
        (the bridge has no map): ``skypilot.session.plan_waypoints`` puts consecutive points in
        the same cell or in two 4-adjacent cells of a walk that passed the validator (centres of
        that walk, and ``planners.mission.oriented_sweep``'s k x k sweeps inside one focus cell),
        so each leg lies in the rectangle of at most two free cells."""
        pts = [(float(x), float(y)) for x, y in points]
        step = self.config.limits.resolution * (1.0 + 1e-6)
        check = check_points(self.config.limits, pts, self.flight_altitude(), max_step_m=step)
        if (refused := self._refusal(check, "plan")) is not None:
            return refused
        return self._accept_targets(pts, self._cells_of(pts), f"{len(pts)} waypoints")

    def submit_waypoint(self, x: float, y: float) -> Outcome:
        check = check_points(self.config.limits, [(x, y)], self.flight_altitude())
        if (refused := self._refusal(check, "waypoint")) is not None:
            return refused
        return self._accept_targets([(x, y)], self._cells_of([(x, y)]),
                                    f"waypoint ({x:.2f}, {y:.2f})")

    def _cells_of(self, points: Sequence[tuple[float, float]]) -> list[Cell]:
        frame = self._frame.field
        return [frame.enu_to_cell(x, y) for x, y in points]

    def _refusal(self, check: PlanCheck, what: str) -> Outcome | None:
        """Why ``what`` cannot be flown (no field, a failed safety check, no home yet), or None."""
        if (why := self.field_problem or self.field_pending):
            return self._fail(f"{what} refused: {why}")
        if not check.ok:
            log.warning(check.message)
            self._status = check.message
            return Outcome(False, check.message)
        if self._frame is None:
            return Outcome(False, f"{what} refused: no HOME_POSITION from the vehicle yet")
        return None

    def _accept_targets(self, targets: list[tuple[float, float]], cells: list[Cell],
                        what: str) -> Outcome:
        assert self._frame is not None
        since = self._stops  # a stop during the upload or the checks: the plan is kept, not flown
        was_flying = self._fly_thread is not None and self._fly_thread.is_alive()
        self._replan_needed = ""  # a new plan answers the last refusal (or is refused anew)
        if self.config.link_mode == "mission":
            anchored = self._mission_anchor(targets, cells)
            if isinstance(anchored, Outcome):
                return anchored
            targets, cells, n_anchor = anchored
            # the waypoint PX4 flies first: in flight PX4 kept its item's number across an upload
            # and flew the new mission's item of that number from where it was, 1.2 s until
            # the bridge set another (s18 m2); from its own first cell straight on (waypoint 1)
            first = 1 if self._flies_on_at_once() and self._in_first_cell(cells) else 0
            legs, items = self._mission_items(targets, cells, first)
            numbers = MissionNumbers.of(items)
            # a start meanwhile waits for this plan (``_start``); a second upload at once is
            # the mission client's to refuse, as before
            held = self._uploading.acquire(blocking=False)
            try:
                elapsed = self._upload_verified(items)
                if isinstance(elapsed, Outcome):
                    return elapsed
                with self._lock:
                    self._uploaded = items
                    self._plan, self._plan_cells = targets, cells
                    self._cells_reached = 0
                    # the anchor (the vehicle's cell centre) is waypoint 0 when there is one
                    plan_from = numbers.seq(n_anchor) if n_anchor < numbers.waypoints else len(items)
                    self.progress.reset(len(items), plan_from, numbers)
                    self.leg_progress = LegProgress(legs, first_point=n_anchor)
                if first == 1:
                    self._item_reached(numbers.seq(0))  # the vehicle's own cell
            finally:
                if held:
                    self._uploading.release()
            self._status = (f"mission of {what} uploaded ({len(items)} items, "
                            f"{elapsed:.2f} s{', verified' if self.config.verify_upload else ''})")
            log.info(self._status)
            if self.machine.flies_next_plan or (self.config.auto_start and self._armed):
                return self._fly_arrived_plan(since)  # receding horizon: it replaces the old in flight
            return Outcome(True, self._status)
        # offboard: keep the targets; fly them now if we were flying, else on start() (which
        # re-anchors at the vehicle's cell and may still refuse them)
        self._stop_flying()
        with self._lock:
            self._plan, self._plan_cells = targets, cells
            self._next_cell = 0
            self._cells_reached = 0
        self._status = f"plan of {what} accepted for offboard"
        log.info(self._status)
        if was_flying or self.machine.flies_next_plan or (self.config.auto_start and self._armed):
            return self._fly_arrived_plan(since)
        return Outcome(True, self._status)

    def _mission_items(self, targets: list[tuple[float, float]], cells: list[Cell],
                       first: int) -> tuple[MissionLegs, list[MissionItem]]:
        """The mission flying ``targets`` (anchored) from waypoint ``first``: its legs and items."""
        assert self._frame is not None
        frame, lim, cruise = self._frame.field, self.config.limits, self.config.limits.max_speed_m_s
        legs = mission_legs(targets, self.config.mission_straight_legs)
        # a turn after a long leg, short of room beyond it, moves back along the leg (PX4
        # carries the vehicle on past it: mission_setback); the plan's points stay the centres
        set_back = dict(zip(legs.ends, set_back_turns([targets[i] for i in legs.ends], set(cells), lim.resolution,
                                                      lim.origin, base_m=self.config.acceptance_radius_m)))
        # and its leg's last stretch is flown slower (mission_speed: PX4's integrator unwinds)
        slowed = slow_edge_turns(targets, legs, set(cells), lim.resolution, lim.origin)
        legs = slowed.legs
        points = [set_back.get(i, targets[i]) for i in legs.ends]
        # in flight the first item flown gets the turn's radius: PX4 starts its line where the
        # vehicle is at the switch, with the old leg's speed still on (mission_turns)
        in_flight = self._flies_on_at_once()
        radii = acceptance_radii(points, self.config.acceptance_radius_m,  # larger at right-angle turns
                                 self.config.mission_turn_acceptance_m, lim.resolution, lim.origin,
                                 first_flown=first if in_flight else None)
        # one heading for the whole mission (param4): PX4's default yaw toward the next
        # waypoint swung the vehicle off 2 m legs as it turned; in flight after a mission with a
        # slow stretch the speed is said again before the first waypoint flown (PX4 keeps the
        # speed in force across an upload: a replan on the slow stretch would fly on slow)
        slow_before = any(it.command == MAV_CMD_DO_CHANGE_SPEED and abs(it.param2 - cruise) > 1e-6
                          for it in self._uploaded)
        items = waypoint_mission([frame.enu_to_geo(*p) for p in points], self.flight_altitude(), radii,
                                 self.config.hold_s, cruise, yaw_deg=self._mission_yaw_deg(),
                                 turn_hold_s=TURN_HOLD_S, current_waypoint=first,
                                 speeds=slowed.speeds(cruise), restate_speed=in_flight and slow_before)
        return legs, items

    def _upload_verified(self, items: list[MissionItem]) -> float | Outcome:
        """Upload (and read back, ``verify_upload``) a mission: its upload time (s), or the failure."""
        result = self.missions.upload(items)
        if not result.ok:
            return self._fail(f"mission upload failed: {result.message}")
        if self.config.verify_upload:
            got_result, got = self.missions.download()
            if not got_result.ok or not missions_equal(got, items):
                return self._fail(f"mission read-back mismatch ({got_result.message})")
        return result.elapsed_s

    def _fly_arrived_plan(self, since: int) -> Outcome:
        """A plan that arrived while plans fly as they come (or ``auto_start`` with the vehicle
        armed) flies now, unless a stop came since it arrived: a land at mission complete and
        the planner's next plan cross often, and flying it would re-arm a landed vehicle. Such a plan is kept and not flown; it never arms the vehicle either."""
        accepted = self._status
        with self._command_lock:
            wanted = self.machine.flies_next_plan or (self.config.auto_start and self._armed)
            stopped = self._stops != since
            if stopped or not wanted:
                why = f"{self._stopped_by} came first" if stopped else f"the bridge is {self.machine.effective.value}"
                self._status = f"{accepted}; not flown: {why}"
                log.info(self._status)
                return Outcome(True, self._status)
            return self._start_checked(since, arriving=True)

    def _mission_anchor(self, targets: list[tuple[float, float]], cells: list[Cell]
                        ) -> tuple[list[tuple[float, float]], list[Cell], int] | Outcome:
        """Mission mode: PX4 flies from wherever the vehicle is straight to the first item, so
        the mission starts with the centre of the vehicle's cell (a leg inside that cell) and
        the plan must start at or next to that cell (``reanchor_check``). If the vehicle moves
        on into the old plan's next cell during the upload, the leg back to the centre still
        lies in the rectangle of two 4-adjacent free cells. A refused plan leaves the mission in
        flight (validated and anchored when it was accepted) and says a replan is needed.
        Returns (targets, cells, anchor items), or the refusal. No position yet: as given."""
        pos = self.position_enu()
        if pos is None:  # (on the ground, the start checks the cell again once settled)
            return targets, cells, 0
        frame = self._frame.field
        cell = vehicle_cell(self.config.limits, pos[0], pos[1])
        reason: str | None
        if cell is None:
            reason = f"vehicle at ({pos[0]:.2f}, {pos[1]:.2f}) m is not in a cell of the field"
        else:
            reason = reanchor_check(cells, cell)
        if reason is not None:
            self._replan_needed = reason
            self._status = f"plan refused: {reason}; the mission in flight carries on; replan needed"
            log.warning(self._status)
            self._emit_progress()
            return Outcome(False, self._status)
        assert cell is not None
        centre = frame.cell_to_enu(cell)
        if cells and cells[0] == cell and math.dist(targets[0], centre) < 1e-6:
            return targets, cells, 0  # the plan starts with the anchor itself
        return [centre, *targets], [cell, *cells], 1

    def _mission_yaw_deg(self) -> float | None:
        """The vehicle's heading now (NED degrees) for every mission item; None before ATTITUDE."""
        yaw = self._yaw_ned
        return math.degrees(yaw) % 360.0 if math.isfinite(yaw) else None
