"""A land in flight, from a stop: ``VehicleBridge`` mixes this in (its own state: link,
offboard stream, plan, telemetry).

PX4's AUTO.LAND commanded while the vehicle moves brakes on its own and drifted 1.2-1.5 m on
PX4 SIH (``stopping``). Before the land, in OFFBOARD, the walk is ended on the nearest stop of
the run it flies that the vehicle can still make inside a cell of the plan (the stop bound of
``offboard.walk``; the vehicle's own cell when it is slow enough); in AUTO.MISSION PX4 is told
to hold. Then the bridge waits, at most ``land_settle_s`` (a pull starts it again), for the vehicle to be still
(``still_window``: its positions within 0.05 m of their mean for 1 s, PX4's reported speed under
0.5 m/s), logs how it went, and the caller commands the land. Still is not enough in OFFBOARD:
PX4 can hold the vehicle still off its stop (its velocity estimate biased; PX4 SIH s22: 0.56 m off,
the land's drift then 0.12 m into the obstacle beside the cell), so a land's stop more than
``stopping.ON_STOP_M`` off is pulled beyond by that offset, inside the cell, and waited on again
(``stopping.pull_beyond``, at most ``MAX_PULLS`` times; the wait's bound starts again). On vision, a stop in a cell
where the localizer's poses were poor goes first, in OFFBOARD, back along the cells flown to the
nearest good one (``vision_cells``), and stops there: PX4 lands on those poses. Only while the
poses come: once they stop (none for ``VisionCells.gap_s``) the wait ends, as soon as the
vehicle is slower than the still test's speed, and PX4 lands where it is on its last poses,
before its estimate drifts (PX4 SIH s16 q6 / q14: a hold on vision never still for 8 s, the
poses stopped in it, and a way back flown without them lost PX4's position).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable

from .bridge_types import BridgeConfig, Outcome
from .bridge_vision import VisionStream
from .commands import CommandClient
from .frames import LocalFrameLink, cell_to_enu, enu_to_cell
from .legs import room_in_cell
from .link import MavLink
from .offboard import OffboardStreamer, lag_behind
from .px4 import mode_name
from .still_window import StillWindow, WindowConfig
from .stopping import MAX_PULLS, ON_STOP_M, StopCandidate, pull_beyond, stop_choice
from .watchdog import MAV_LANDED_STATE_ON_GROUND

log = logging.getLogger("skypilot.mavlink.bridge")

Ned = tuple[float, float, float]


class BridgeLanding:
    """Stop, then land, for ``VehicleBridge``."""

    # declared for the type checker (VehicleBridge.__init__ and the other mixins set them)
    config: BridgeConfig
    offboard: OffboardStreamer
    flying_run: tuple[tuple[float, float], int] | None
    _plan: list[tuple[float, float]]
    _next_cell: int
    _pos_ned: Ned | None
    _vel_ned: Ned
    _armed: bool
    _custom_mode: int
    _landed_state: int
    _stops: int
    _frame: LocalFrameLink | None
    commands: CommandClient
    link: MavLink
    _stop_room: Callable[[tuple[float, float], tuple[float, float]], tuple[float, float, bool]]  # BridgePlans'
    vision: VisionStream
    _engage_offboard: Callable[..., Outcome]  # VehicleBridge's

    def _stop_before_land(self) -> None:
        """Bring an airborne vehicle to a stop before a land (module docstring). Returns once
        it is still, at ``land_settle_s``, or at once when another stop comes, the link goes,
        the stream ends or the vehicle is down."""
        if self.config.land_settle_s <= 0 or not self._airborne():
            return
        t0 = time.monotonic()
        mode = mode_name(self._custom_mode)
        stop: Ned | None = None
        if mode == "OFFBOARD" and self.offboard.streaming:
            stop = self._end_walk_on_a_stop()
        elif mode == "AUTO.MISSION":
            res = self.commands.set_mode("hold")  # PX4 brakes and holds where it stops
            log.info("land: holding first to stop (%s)", res.describe())
        self._wait_still(t0, stop, pull=stop is not None)
        self._retreat_for_vision()

    def _retreat_for_vision(self) -> None:
        """On vision, stopped in a cell whose poses were poor: back along the cells flown to the
        nearest good one (``VisionCells.retreat_path``), in OFFBOARD, stopping on each centre."""
        frame, pos = self._frame, self._pos_ned
        if not self.vision.wanted or frame is None or pos is None or not self._airborne():
            return
        if self._poses_stopped():
            log.warning("land: no pose for over %.1f s: landing here (a way back needs the poses)",
                        self.vision.cells.gap_s)
            return
        lim = self.config.limits
        enu = frame.local_ned_to_enu(*pos)
        here = enu_to_cell(enu[0], enu[1], lim.resolution, lim.origin)
        path = self.vision.cells.retreat_path(here, time.monotonic())
        if not path:
            return
        if not (mode_name(self._custom_mode) == "OFFBOARD" and self.offboard.streaming):
            res = self._engage_offboard()
            if not res.ok:
                log.warning("land: the poses in %s were poor, but %s: landing here", here, res.message)
                return
        log.warning("land: the poses in %s were poor; back through %s first", here, path)
        for cell in path:
            target = frame.enu_to_local_ned(*cell_to_enu(cell, lim.resolution, lim.origin), enu[2])
            self.offboard.set_target(target)
            self._wait_still(time.monotonic(), target, f"land (back to {cell})", "on")
            if self._poses_stopped():
                return

    def _poses_stopped(self) -> bool:
        """On vision, poses were sent and none for ``VisionCells.gap_s`` (monotonic clock)."""
        if not self.vision.wanted:
            return False
        cells = self.vision.cells
        return cells.last_sent_s is not None and cells.silent(time.monotonic())

    def _airborne(self) -> bool:
        return (self._armed and self.link.connected and self._pos_ned is not None
                and self._landed_state != MAV_LANDED_STATE_ON_GROUND)

    def _end_walk_on_a_stop(self) -> Ned | None:
        """Point the walk at the first stop of its run the vehicle can still make (or the
        target it walks to, outside a run) and return it (local NED)."""
        frame, pos = self._frame, self._pos_ned
        sp, target, vel = self.offboard.setpoint, self.offboard.target, self.offboard.velocity
        if frame is None or pos is None or sp is None or target is None:
            return None
        limits = self.config.limits
        stops: list[Ned] = []
        candidates: list[StopCandidate] = []
        run, enu = self.flying_run, frame.local_ned_to_enu(*target)
        if run is not None and run[1] < len(self._plan):
            prev, j = run
            for k in range(self._next_cell, j + 1):  # the points of the run not yet passed
                x, y = self._plan[k]
                stops.append(frame.enu_to_local_ned(x, y, enu[2]))  # at the target's height
                candidates.append(StopCandidate(stops[-1][:2], *self._stop_room(prev, (x, y))[:2]))
        if not candidates:
            stops.append(target)
            candidates.append(StopCandidate(target[:2], room_in_cell(
                enu[:2], limits.resolution, limits.origin) - self.config.offboard_stop_clearance_m))
        speed = math.hypot(vel[0], vel[1]) + self.offboard.config.px4_xy_p * max(
            0.0, lag_behind(sp, target, pos))
        i = stop_choice(pos[:2], sp[:2], speed, candidates, self.offboard.config.stop_decel_m_s2)
        self.offboard.set_target(stops[i], margin_m=candidates[i].margin_m,
                                 vehicle=lambda: self._pos_ned, reaction_s=candidates[i].reaction_s)
        e = frame.local_ned_to_enu(*stops[i])
        log.info("land: stopping first at (%.2f, %.2f) m (vehicle commanded %.2f m/s, %.2f m away)",
                 e[0], e[1], speed, math.dist(pos[:2], stops[i][:2]))
        return stops[i]

    def settle_at_plan_end(self) -> None:
        """At a plan's end in OFFBOARD, before PX4's own hold: wait (``land_settle_s`` at
        most) until the vehicle is still on the walk's last setpoint. PX4 SIH s14 r9: AUTO.LOITER
        engaged at 0.4 m/s braked on its own and, on a velocity estimate 0.6 m/s off, drifted the
        vehicle 0.22 m out of the field; in OFFBOARD PX4 holds the setpoint inside the cell."""
        if self.config.land_settle_s > 0 and self._airborne() and self.offboard.streaming:
            self._wait_still(time.monotonic(), self.offboard.target, "plan complete", "holding",
                             preempted="no hold: the stop that came sends its own mode")

    def _wait_still(self, t0: float, stop: Ned | None, what: str = "land", then: str = "landing",
                    clock: Callable[[], float] = time.monotonic,
                    sleep: Callable[[float], None] = time.sleep, pull: bool = False,
                    preempted: str = "") -> None:
        """Wait (bounded by ``land_settle_s`` from ``t0``, on ``clock``) until the vehicle is
        still and, with a ``stop``, the setpoint is on it; log the outcome either way. ``pull``
        (a land's stop, in OFFBOARD): still but more than ``ON_STOP_M`` off the stop, the
        setpoint is pulled beyond it (``stopping.pull_beyond``) and the wait starts again, at
        most ``MAX_PULLS`` times. ``preempted``: what follows when another stop ends the wait
        (default: ``then``)."""
        since, deadline = self._stops, t0 + self.config.land_settle_s
        test = StillWindow(WindowConfig())
        streaming = self.offboard.streaming
        aim, pulls, ended = stop, 0, ""
        while not ended:
            now, pos, speed = clock(), self._pos_ned, math.hypot(self._vel_ned[0], self._vel_ned[1])
            if pos is not None:
                test.add(now, pos[0], pos[1], speed)
            if pos is not None and test.still(now) and (aim is None or self.offboard.setpoint == aim):
                off = math.dist(pos[:2], stop[:2]) if stop is not None else 0.0
                if pull and stop is not None and aim is not None and off > ON_STOP_M and pulls < MAX_PULLS:
                    aim, pulls = self._pull(aim, stop, pos, test.speed_m_s(now), pulls + 1), pulls + 1
                    test.clear()
                    deadline = now + self.config.land_settle_s
                    continue
                off_stop = pull and (pulls > 0 or off > ON_STOP_M)  # a pull or one too many said
                log.log(logging.WARNING if off_stop and off > ON_STOP_M else logging.INFO,
                        "%s: the vehicle is still after %.1f s (within %.2f m of its mean for %.1f s, "
                        "PX4 says %.2f m/s%s); %s", what, now - t0, test.spread_m(now), test.config.window_s,
                        test.speed_m_s(now), f", {off:.2f} m off its stop after {pulls} pull(s)"
                        if off_stop else "", then)
                return
            ended = ("another stop came" if self._stops != since else
                     "the setpoint stream ended" if streaming and not self.offboard.streaming else
                     "the vehicle is down or the link lost" if not self._airborne() else
                     "the poses stopped" if self._poses_stopped() and speed < test.config.speed_m_s else
                     f"not still after {self.config.land_settle_s:g} s" if now >= deadline else "")
            if not ended:
                sleep(0.05)
        after = preempted if ended == "another stop came" and preempted else f"{then} now"
        log.warning("%s: %s (%.2f m from its mean in the last %.1f s, PX4 says %.2f m/s); %s",
                    what, ended, test.spread_m(now), test.config.window_s, test.speed_m_s(now), after)

    def _pull(self, aim: Ned, stop: Ned, pos: Ned, speed_m_s: float, n: int) -> Ned:
        """Pull the setpoint beyond ``stop`` by what PX4 holds the still vehicle off it, within
        the room of the stop's cell less the stop clearance (``stopping``), and return it."""
        room = self.config.offboard_stop_clearance_m
        frame = self._frame
        if frame is not None:
            lim = self.config.limits
            room = room_in_cell(frame.local_ned_to_enu(*stop)[:2], lim.resolution, lim.origin) - room
        x, y = pull_beyond(aim[:2], stop[:2], pos[:2], room)
        target = (x, y, aim[2])
        self.offboard.set_target(target, margin_m=0.0, vehicle=lambda: self._pos_ned)
        log.warning("land: still %.2f m off its stop (PX4 says %.2f m/s standing still: its velocity "
                    "estimate is off); the setpoint pulled %.2f m beyond the stop to bring the vehicle on "
                    "(pull %d of %d)", math.dist(pos[:2], stop[:2]), speed_m_s,
                    math.dist(target[:2], stop[:2]), n, MAX_PULLS)
        return target
