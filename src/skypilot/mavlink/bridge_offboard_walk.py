"""The OFFBOARD walk of a plan in the vehicle bridge: climb where the vehicle is, back to the
centre of its cell on axis-aligned legs, then each straight run of the plan as one streamed leg
(``legs``), the points on the way counted as passed, until the plan's end and PX4's hold.
``BridgePlans`` (and so ``VehicleBridge``) mixes this in; it works on the bridge's own state.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import replace

from .arrival import ArrivalTest
from .bridge_state import settle
from .frames import LocalFrameLink
from .legs import inset_stop, overshoot_leaves, passed, run_end, stop_margin, turn_radius
from .safety import Cell, anchor_legs

log = logging.getLogger("skypilot.mavlink.bridge")
# At a turn where an overshoot leaves the plan's cells the next run starts only once the vehicle
# moves slower than this along the old run (from its positions, over EDGE_SPEED_WINDOW_S), or
# EDGE_SLOW_WAIT_S after it arrived: PX4 SIH (s21 o1) arrived within 0.3 m of such a stop at
# 1.6 m/s, the next run's 1.5 m/s feed-forward took PX4's acceleration, and the vehicle braked
# at ~1 m/s^2, 1.55 m past the stop and 0.02 m into the obstacle beyond the corner
EDGE_TURN_SPEED_M_S = 0.5
EDGE_SPEED_WINDOW_S = 0.25
EDGE_SLOW_WAIT_S = 1.5


class BridgeOffboardWalk:
    """The plan flown in OFFBOARD, for ``BridgePlans``."""

    # declared for the type checker (VehicleBridge.__init__ sets them); no class defaults
    flying_run: tuple[tuple[float, float], int] | None  # offboard: (from, index of its end)
    settle_at_plan_end: Callable[[], None]  # BridgeLanding's
    accepted_target: tuple[float, float, float] | None  # local NED: the last target arrived at
    _fly_stop: threading.Event

    def _fly_offboard(self, anchor: Cell, fly_plan: bool = True) -> None:
        """Climb where we are, go back to the centre of ``anchor`` (the vehicle's cell) on
        axis-aligned legs inside it, then fly the plan cell by cell; ``fly_plan=False`` stops at
        the centre and holds there (the stream keeps the last setpoint)."""
        frame = self._frame
        assert frame is not None
        self.flying_run = None
        alt = self.flight_altitude()
        acc = self.config.acceptance_radius_m
        here = self._setpoint_enu() or self.position_enu()
        if here is None:
            return
        # climb where we are before the first cell
        pos = self.position_enu()
        if pos is not None and pos[2] < alt - 0.2:
            if not fly_plan:
                return  # a refused plan takes nothing off: hold where the freeze left it
            if not self._goto(frame, (here[0], here[1], alt), acc):
                return
        # re-anchor: the plan's first leg is axis-aligned only from the centre of this cell.
        # exact: the setpoint reaches each corner, so the streamed legs are the legs planned.
        centre = frame.field.cell_to_enu(anchor)
        for x, y in anchor_legs((here[0], here[1]), centre):
            if not self._goto(frame, (x, y, alt), acc, exact=True):
                return
        if not fly_plan:
            log.info("holding at the centre of cell (%d, %d)", *anchor)
            return
        with self._lock:
            # a plan that starts with this cell: its centre is where we are
            i = self._next_cell
            skip = (i < len(self._plan) and self._plan_cells[i] == anchor
                    and math.dist(self._plan[i], centre) < 1e-6)
            if skip:
                self._next_cell += 1
                self._cells_reached += 1
        if skip:
            self._emit_progress()
        while self._next_cell < len(self._plan):
            i = self._next_cell
            prev = self._plan[i - 1] if i > 0 else centre
            if not self._fly_run(frame, prev, run_end(prev, self._plan, i), alt, acc):
                return
        self.settle_at_plan_end()  # still on the last setpoint before PX4's own hold (bridge_landing)
        with self._lock:  # atomic with _preempt: a stop that came first owns the next mode
            if self._fly_stop.is_set():
                return
            self._go(settle(True, self.machine.flies_next_plan), "plan complete")
            self._fly_stop.set()  # the mode change below is ours, not PX4 leaving OFFBOARD
        self._status = f"plan complete: {self._cells_reached} cells reached; holding"
        log.info(self._status)
        self.offboard.stop()
        self.commands.set_mode("hold")
        self._emit_progress()

    def _fly_run(self, frame: LocalFrameLink, prev: tuple[float, float], j: int, alt: float,
                 acc: float) -> bool:
        """Fly the straight run from ``prev`` to plan point ``j`` as one leg (``legs``): the
        points on the way count as reached as the vehicle passes them, ``j`` on arrival, or at
        a turn once the setpoint is on it and the vehicle within the turn radius."""
        end = self._plan[j]
        limits = self.config.limits
        cross_tol = limits.resolution / 2
        turn = (turn_radius(prev, end, self._plan[j + 1], self.config.turn_radius_m,
                            limits.resolution, limits.origin) if j + 1 < len(self._plan) else 0.0)
        # the vehicle trails the setpoint: toward the run's end it is slowed so that it can
        # still stop inside the end's cell (less a clearance for PX4's estimate error)
        # (a turn: the cells beside the next run's first two points, where an overshoot goes on);
        # where an overshoot leaves the plan's cells the walk stops short of a turn (inset_stop);
        # the plan's last point is reached (a waypoint commanded is a waypoint flown to)
        margin, reaction, edge = self._stop_room(prev, end, self._plan[j + 1:j + 3])
        turn_inset = self.config.offboard_edge_inset_m if edge and j + 1 < len(self._plan) else 0.0
        stop = inset_stop(prev, end, turn_inset)
        target_ned = frame.enu_to_local_ned(stop[0], stop[1], alt)
        self.offboard.set_target(target_ned, margin_m=margin, vehicle=lambda: self._pos_ned,
                                 reaction_s=reaction)
        self.flying_run = (prev, j)  # for a land in flight: where the walk can stop (bridge_landing)
        test = ArrivalTest(self.config.arrival_config())
        slow = _SlowAlong(prev, end) if edge and j + 1 < len(self._plan) else None  # an edge turn: slow first
        while not self._fly_stop.is_set():
            pos = self.position_enu()
            if pos is not None:
                while (self._next_cell < j and passed(prev, end, self._plan[self._next_cell],
                                                      (pos[0], pos[1]), acc, cross_tol)):
                    self._reach_next()
                now = time.monotonic()
                if (test.arrived(now, pos, (stop[0], stop[1], alt), self.offboard.setpoint == target_ned, turn)
                        and (slow is None or slow.ready(now, pos))):
                    self.accepted_target = target_ned
                    while self._next_cell <= j:
                        self._reach_next()
                    return True
            self._fly_stop.wait(0.005)
        return False

    def _stop_room(self, prev: tuple[float, float], end: tuple[float, float],
                   after: Sequence[tuple[float, float]] = ()) -> tuple[float, float, bool]:
        """(margin, reaction, edge) for the stop ``end`` flown from ``prev`` (``after``: the next run's
        first points): where an overshoot would leave the plan's cells (``legs.overshoot_leaves``)
        the edge clearance and PX4's reaction time (``offboard.stop_speed``), else the plain
        clearance and none: overshooting into a cell of the plan is harmless."""
        c, limits = self.config, self.config.limits
        edge = overshoot_leaves(prev, end, set(self._plan_cells), limits.resolution, limits.origin, after)
        margin = stop_margin(prev, end, set(self._plan_cells), limits.resolution, limits.origin,
                             c.offboard_stop_clearance_m, c.offboard_edge_clearance_m, after)
        return margin, c.offboard_stop_reaction_s if edge else 0.0, edge

    def _reach_next(self) -> None:
        with self._lock:
            self._next_cell += 1
            self._cells_reached += 1
        self._emit_progress()

    def _setpoint_enu(self) -> tuple[float, float, float] | None:
        sp = self.offboard.setpoint if self.offboard.streaming else None
        return None if sp is None or self._frame is None else self._frame.local_ned_to_enu(*sp)

    def _goto(self, frame: LocalFrameLink, enu: tuple[float, float, float], acc: float,
              exact: bool = False) -> bool:
        """Stream toward ``enu`` until the vehicle has arrived (``arrival``: within ``acc``, or
        hovering within the settle radius with the setpoint on it) and, ``exact``, the setpoint
        is on it: the next leg then starts exactly there."""
        target_ned = frame.enu_to_local_ned(*enu)
        self.offboard.set_target(target_ned)  # heading stays as it was when offboard began
        test = ArrivalTest(replace(self.config.arrival_config(), radius_m=acc))
        while not self._fly_stop.is_set():
            pos = self.position_enu()
            on_target = self.offboard.setpoint == target_ned
            if pos is not None and test.arrived(time.monotonic(), pos, enu, on_target) \
                    and (not exact or on_target):
                self.accepted_target = target_ned
                return True
            self._fly_stop.wait(0.005)
        return False


class _SlowAlong:
    """At an edge turn (``EDGE_TURN_SPEED_M_S``): has the vehicle, once arrived, slowed along the run
    ``prev -> end``? Its speed from its own positions (PX4's reported velocity can be biased after
    hard braking, ``arrival``), or enough time since it first arrived: it never waits for good."""

    def __init__(self, prev: tuple[float, float], end: tuple[float, float]) -> None:
        d = math.dist(prev, end)
        self.u = ((end[0] - prev[0]) / d, (end[1] - prev[1]) / d) if d > 1e-9 else (0.0, 0.0)
        self.track: list[tuple[float, float]] = []  # (time, position along the run)
        self.arrived_at: float | None = None

    def ready(self, now: float, pos: Sequence[float]) -> bool:
        along = pos[0] * self.u[0] + pos[1] * self.u[1]
        self.track = [(t, a) for t, a in self.track if now - t <= 2 * EDGE_SPEED_WINDOW_S] + [(now, along)]
        if self.arrived_at is None:
            self.arrived_at = now
        if now - self.arrived_at >= EDGE_SLOW_WAIT_S:
            return True
        t0, a0 = self.track[0]
        if now - t0 < EDGE_SPEED_WINDOW_S:
            return False
        return (along - a0) / (now - t0) <= EDGE_TURN_SPEED_M_S
