"""The progress watchdog's side of the vehicle bridge: sampled at 10 Hz while the bridge flies, a
stall (no progress toward the active target, or on the ground while flying) is reported, held and
handled by the configured stall action. A mixin of ``VehicleBridge``."""

from __future__ import annotations

import logging
import math
import time

from .bridge_state import BridgeState
from .bridge_vision import LOST_AFTER_S
from .mission_guard import LEFT
from .mission_nudge import NONE
from .mission_resume import RESUME, ResumeConfig, ShortStop
from .mode_confirm import NO_ACK
from .own_hold import OwnHold
from .px4 import mode_name
from .watchdog import MAV_LANDED_STATE_ON_GROUND, VISION_LOST, Stall

log = logging.getLogger("skypilot.mavlink.bridge")
S = BridgeState


class BridgeWatch:
    short_stop: ShortStop  # set by _watch
    own_hold: OwnHold  # the hold-and-resume as commanded and as PX4 reports it (own_hold.py)

    def _watch(self) -> None:
        """10 Hz while the bridge flies (its own flight: flying, or holding between plans)."""
        # the watch's own detector: a vehicle PX4 leaves standing short of an item, off its cell
        self.short_stop = ShortStop(ResumeConfig(self.config.limits.resolution,
                                                 window_s=self.config.mission_nudge_s or 1.0))
        while not self._watch_stop.wait(0.1):
            try:
                self._watch_once(time.monotonic())
            except Exception:  # the watchdog must outlive a bug in one of its checks
                log.exception("progress watchdog failed")

    def _watch_once(self, now: float) -> None:
        if not (self.machine.state in (S.FLYING, S.AWAITING_PLAN, S.REPLAN_HOLD)
                and self._armed and self.link.connected):
            self.watchdog.reset()
            if not self._guard_busy.is_set():  # a hold-and-resume in progress ends its own phase
                self.own_hold.reset()
            return
        lost = self._vision_lost(now)
        if lost is not None:
            self.watchdog.reset()
            self._on_stall(lost)
            return
        target = self.offboard.target if self.config.link_mode == "offboard" else None
        if self.config.link_mode == "mission":
            self._count_passed()
        if self.config.link_mode == "mission" and self.config.mission_leg_margin_m > 0:
            self._guard_leg(now)
        if self.config.link_mode == "mission" and self.config.mission_nudge_s > 0:
            self._nudge_mission(now)
            self._resume_short(now)
        stall = self.watchdog.update(now, self._active_target(), self.position_enu(),
                                     self._landed_state, self.heights(), self.flight_altitude(),
                                     reached=target is not None and target == self.accepted_target)
        if stall is not None:
            self.watchdog.reset()
            self._on_stall(stall)

    def _vision_lost(self, now: float) -> Stall | None:
        """In the air on vision and no pose sent to PX4 for LOST_AFTER_S (monotonic): land now, while
        PX4 still dead-reckons a position (s21 m7: 4.6 s after the last pose PX4 had none, its descend
        failsafe came down 1.59 m outside the field and refused the bridge's land). Keyed on the
        poses SENT (a pose refused reaches PX4 no more than a missing one: V1-F)."""
        v = self.vision
        if (self.config.vision_lost_action != "land" or not v.wanted or not v.sent
                or self._landed_state == MAV_LANDED_STATE_ON_GROUND or now - v.last_sent_at <= LOST_AFTER_S):
            return None
        return Stall(VISION_LOST, f"vision lost: no pose sent to PX4 for {now - v.last_sent_at:.1f} s "
                                  "(PX4 dead-reckons); landing while it still has a position")

    def _nudge_mission(self, now: float) -> None:
        """PX4 stays short of the current item inside its cell without accepting it
        (mission_nudge.py): the cell is covered, and the next item is set current (a WARN).
        Once per item, before the watchdog's deadline; outside the cell the watchdog decides."""
        target, position, seq = self._active_target(), self.position_enu(), self.progress.current
        if target is None or position is None or seq in self.progress.reached or self._guard_busy.is_set():
            self.nudge.reset()
            return
        if self.nudge.update(now, seq, position, target) == NONE:
            return
        away = math.hypot(position[0] - target[0], position[1] - target[1])
        self._item_reached(seq)
        # PX4's MISSION_CURRENT for the next item comes later: the watchdog must not fire on
        # the old item meanwhile (it did, 0.9 s after a nudge, on PX4 SIH)
        self.watchdog.restart_clock(now)
        # the item after it, a DO item included (PX4 runs it, then flies on: a speed change stays)
        after = self.progress.numbers.after(seq)
        log.warning("mission item %d (%.2f, %.2f): PX4 stays %.2f m from it, inside its cell, "
                    "without accepting it; the cell is covered: %s", seq, target[0], target[1],
                    away, "the plan's last item" if after is None else f"setting item {after} current")
        if after is None:
            self._status = f"plan complete: {self._cells_reached} cells reached"
        else:
            self._pool.submit(self._set_mission_current, after)
        self._emit_progress()

    def _resume_short(self, now: float) -> None:
        """PX4 leaves the vehicle standing short of the current item, outside its cell
        (mission_resume.py): hold, then AUTO.MISSION from the same item, a bounded number of
        times per item; then the progress watchdog's policy."""
        target, position, seq = self._active_target(), self.position_enu(), self.progress.current
        if (target is None or position is None or seq in self.progress.reached
                or self._guard_busy.is_set() or self.machine.state is not S.FLYING):
            self.short_stop.reset()
            return
        if self.short_stop.update(now, seq, position, target) != RESUME:
            return
        self._guard_busy.set()
        # no restart of the progress watchdog's clock: a resume that brings the vehicle no closer
        # is still no progress (the PX4 tier's speed-limit-0 stop: two resumes, each restarting
        # it, put the stall past the watchdog's time); one that works gets closer within it
        away = math.hypot(position[0] - target[0], position[1] - target[1])
        log.warning("mission item %d (%.2f, %.2f): PX4 stays %.2f m from it, outside its cell, "
                    "without getting closer: holding, then resuming from item %d (resume %d of %d)",
                    seq, target[0], target[1], away, seq, self.short_stop.resumes,
                    self.short_stop.config.max_resumes)
        self._pool.submit(self._back_to_leg, self._stops, "stopped short")

    def _guard_leg(self, now: float) -> None:
        """PX4's own trajectory takes the vehicle off the cells of its leg (mission_guard.py):
        hold at once, then send PX4 on to the item (AUTO.MISSION flies straight back to it)."""
        seq, position = self.progress.current, self.position_enu()
        k, cells = self.progress.current_waypoint, self._plan_cells
        if (position is None or self._guard_busy.is_set() or self.machine.state is not S.FLYING
                or mode_name(self._custom_mode) != "AUTO.MISSION" or k is None or k >= len(cells)):
            return
        # waypoint k flies to cells[ends[k]] (mission_legs): the cells from the previous
        # waypoint's to the next one's, from the waypoint PX4 reported current or the one after
        # the last reached, whichever is later
        ahead = max([k + 1, *(r + 2 for r in self.progress.reached_waypoints)])
        leg = [cells[i] for i in self.leg_progress.legs.span(k - 1, ahead) if i < len(cells)]
        limits = self.config.limits
        if self.leg_guard.update((position[0], position[1]), leg, limits.resolution,
                                 limits.origin) != LEFT:
            return
        self._guard_busy.set()
        self.watchdog.restart_clock(now)
        log.warning("mission item %d: the vehicle is %.2f m outside the cells of its leg, at "
                    "(%.2f, %.2f): PX4's trajectory left the plan; holding, then on to the item",
                    seq, self.leg_guard.away_m, position[0], position[1])
        self._pool.submit(self._back_to_leg, self._stops, "held off the leg")

    def _back_to_leg(self, since: int, why: str) -> None:
        """Hold (AUTO.LOITER) until the vehicle has slowed (or 3 s), then AUTO.MISSION again
        (PX4 flies the current item from where the vehicle is) unless a stop came meanwhile or
        the bridge no longer flies the mission; ``why`` starts the log lines."""
        try:
            self.own_hold.hold_asked()  # before the command: PX4 may report the hold before its ACK
            held = self.commands.set_mode("hold")
            deadline, last = time.monotonic() + 3.0, self.position_enu()
            while time.monotonic() < deadline and self._stops == since:
                time.sleep(0.5)
                pos = self.position_enu()
                if pos is not None and last is not None and math.dist(pos[:2], last[:2]) < 0.1:
                    break
                last = pos
            with self._command_lock:
                if self._stops != since or self.machine.state is not S.FLYING:
                    log.info("mission: %s (hold %s); a stop came first, not resumed", why,
                             held.result_name)
                    self.own_hold.reset()
                    return
                resumed = self._set_mode_retrying("mission")
                if resumed.ok or resumed.result == NO_ACK:  # (no answer: PX4 may have taken it)
                    self.own_hold.resume_accepted()
                elif not (held.ok or held.result == NO_ACK):
                    self.own_hold.reset()  # the hold refused too: PX4 never held for the bridge
                # refused: the vehicle stays in the bridge's hold, the item its target, and the
                # watchdog sees the stall (at 93e3b08 the item was no target 2.5 s on: no stall)
            log.warning("mission: %s (hold %s), on to item %d (AUTO.MISSION %s)", why,
                        held.result_name, self.progress.current, resumed.result_name)
        finally:
            self._guard_busy.clear()

    def _set_mission_current(self, seq: int) -> None:
        result = self.missions.set_current_item(seq)
        if not result.ok:
            log.warning("setting mission item %d current: %s", seq, result.message)

    def _active_target(self) -> tuple[float, float, float] | None:
        """Where the vehicle should be going now (ENU): the setpoint's target in offboard,
        the mission item PX4 flies to in mission mode; None when there is none."""
        frame = self._frame
        if frame is None:
            return None
        if self.config.link_mode == "offboard":
            target = self.offboard.target if self.offboard.streaming else None
            return frame.local_ned_to_enu(*target) if target is not None else None
        k, ends = self.progress.current_waypoint, self.leg_progress.legs.ends
        # the bridge's own hold-and-resume (_back_to_leg: AUTO.LOITER up to 3 s, and PX4's 1 Hz
        # HEARTBEAT showing it until PX4 reports AUTO.MISSION again) still flies the item: with
        # None here the watchdog forgot it at each hold and restarted its clock when AUTO.MISSION
        # came back (the PX4 tier's speed-limit-0 stop: two resumes, no stall in 18 s)
        own_hold = self.own_hold.holds(mode_name(self._custom_mode))
        if ((mode_name(self._custom_mode) != "AUTO.MISSION" and not own_hold) or k is None
                or k >= len(ends) or ends[k] >= len(self._plan)):
            return None  # (a DO item current: PX4 runs it at once and reports the next)
        x, y = self._plan[ends[k]]
        return x, y, self.flight_altitude()

    def _count_passed(self) -> None:
        """Mission mode: the plan points of the current item's leg the vehicle has passed
        count as reached (mission_legs.LegProgress.passing)."""
        pos, k = self.position_enu(), self.progress.current_waypoint
        if pos is None or k is None or mode_name(self._custom_mode) != "AUTO.MISSION":
            return
        limits = self.config.limits
        with self._lock:
            more = self.leg_progress.passing(k, self._plan, (pos[0], pos[1]),
                                             self.config.acceptance_radius_m, limits.resolution / 2)
            if more:
                self._cells_reached = self.leg_progress.count
        if more:
            self._emit_progress()

    def _on_stall(self, stall: Stall) -> None:
        """The watchdog fired: an ERROR (``stalled``) until the next start; hold, then the
        configured policy. A vehicle on the ground is landed whatever the policy: neither a
        hold nor a replan lifts it safely, and landing lets PX4 disarm it."""
        reason = stall.message
        action = "land" if stall.grounded or stall.kind == VISION_LOST else self.config.progress.action
        log.error("flight stalled: %s; holding, then %s", reason, action)
        self._stalled = reason
        self._preempt("a stalled flight")
        self._go(S.STALLED, reason)
        self._pool.submit(self._react_stall, reason, action)

    def _react_stall(self, reason: str, action: str) -> None:
        held = self._stop_and_set_mode("hold", "hold: flight stalled", S.STALLED)
        if action == "land":
            done = self.land()
        elif action == "rtl":
            done = self.rtl()
        elif action == "replan":
            with self._lock:
                self._replan_needed = f"flight stalled: {reason}"
                self._go(S.REPLAN_HOLD, "stalled: replan from where the vehicle is")
            done = held
        else:
            done = held
        self._status = f"flight stalled: {reason}; {action}: {done.message}"
        self._fault = True
        log.error(self._status)
        self._emit_progress()
