"""Arming and take-off of the vehicle bridge: wait until the autopilot allows arming, retry a
temporarily rejected arm, and take off to a height above where the vehicle stands (PX4 re-sets
home at arming). A mixin of ``VehicleBridge``, which owns the link, state machine and settings."""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable

from .bridge_state import settle
from .bridge_types import Outcome
from .px4 import MAV_RESULT_TEMPORARILY_REJECTED, mode_name
from .start_fix import StartFix

# modes PX4 9ececfd refuses to arm in (mode_req_prevent_arming) that the bridge decodes; its
# DESCEND failsafe reads as AUTO.LAND on MAVLink (commander/px4_custom_mode.h 143-146)
UNARMABLE_MODES = ("AUTO.LAND", "AUTO.RTL")

log = logging.getLogger("skypilot.mavlink.bridge")


class BridgeFlightStart:
    # the height above home the last take-off climbs to (after ``_altitude_decision``); NaN before
    takeoff_altitude_m: float = math.nan

    def arm(self) -> Outcome:
        with self._command_lock:
            return self._arm()

    def _arm(self) -> Outcome:
        """Wait (up to ``arm_timeout_s``) until the autopilot reports it can arm and its
        position estimate has settled, then arm, retrying a TEMPORARILY_REJECTED arm until the
        same deadline; a stop ends the wait."""
        if (bad := self._need_link()) is not None:
            return bad
        if self.config.param_check == "refuse" and self._param_warnings:
            return Outcome(False, "arming refused by param_check: " + "; ".join(self._param_warnings))
        since = self._stops
        deadline = time.monotonic() + self.config.arm_timeout_s

        def go_on() -> bool:
            return self._stops == since and self.link.connected

        if self._takes_off_in_offboard() and not self.offboard.streaming and self._pos_ned is not None:
            # warm the stream up while waiting, so OFFBOARD and the arm follow the moment PX4
            # allows them (the setpoint is reset to the vehicle before the switch)
            self.offboard.start(self._pos_ned, self._yaw_ned if math.isfinite(self._yaw_ned) else 0.0)
        self._leave_unarmable_mode()
        not_ready = self.readiness.wait(deadline, go_on, lambda: self._statustext)
        # PX4 allows arming while its position still converges by metres: a take-off from
        # there flies the vehicle off as it converges (``estimate.py``)
        # (not ready by the deadline: no wait; the one arm below gets PX4's own reason)
        unsettled = "" if self._armed or not_ready or not go_on() else self.estimate.wait(deadline, go_on)
        if not (unsettled or self._armed) and go_on():
            # the one arm after a not-ready deadline (below) must not go on a fix that is not
            # believable either: the start-fix check then gets a short window of its own
            fix_by = time.monotonic() + self.config.start_fix.hold_s + 1.0 if not_ready else deadline
            unsettled = self._wait_start_fix(fix_by, go_on)
        if not go_on() or unsettled:
            self.offboard.stop()
            why = "; ".join(w for w in (not_ready, unsettled) if w) or "stopped"
            return Outcome(False, f"arm refused: {why}")
        # not ready by the deadline: one arm all the same, for PX4's own reasons in its refusal
        if self._takes_off_in_offboard():
            engaged = self._engage_offboard()
            if not engaged:
                return engaged
        tries = 1
        res = self.commands.arm(True)
        while (res.result == MAV_RESULT_TEMPORARILY_REJECTED and go_on()
               and time.monotonic() + 1.0 < deadline):
            log.info("arm temporarily rejected (%s); retrying (try %d)",
                     " | ".join(res.status_text) or "no reason given", tries + 1)
            time.sleep(1.0)
            tries += 1
            res = self.commands.arm(True)
        if res.ok:
            self._armed_at = time.monotonic()
        if not res.ok and self._takes_off_in_offboard():
            self.offboard.stop()
        what = "arm" if tries == 1 else f"arm (after {tries} tries)"
        return self._cmd(res, f"{not_ready}; {what}" if not_ready and not res.ok else what)

    def _wait_start_fix(self, deadline: float, go_on: Callable[[], bool], log_every_s: float = 5.0) -> str:
        """On the ground before the arm: wait (up to ``deadline``, logged) until the position is
        believable where the vehicle stands for ``start_fix.hold_s`` (``start_fix.py``: on vision the
        localizer's pose and PX4's estimate agree, and both are near the start cell's centre). ""
        when it is, or the check is off; else why not (the arm is refused: s18 m6 took off on a fix
        1.4 m off and left the field)."""
        cfg, vision = self.config.start_fix, self.flies_on_vision
        start = self._start_centre()
        if cfg.hold_s <= 0 or (not vision and start is None):
            return ""
        check, logged = StartFix(cfg), time.monotonic()
        while go_on():
            now = time.monotonic()
            pos = self.position_enu()
            check.observe(now, self._recent_pose(), pos[:2] if pos is not None else None, start, vision)
            if check.held(now):
                return ""
            if now >= deadline:
                break
            if now - logged >= log_every_s:
                log.info("arm: waiting for a believable position at the start: %s", check.problem)
                logged = now
            time.sleep(0.05)
        return (f"the position at the start is not believable: {check.problem} "
                f"(start_fix_max_offset_m {cfg.max_offset_m:g})")

    def _start_centre(self) -> tuple[float, float] | None:
        """The centre of ``start_cell`` (field ENU), or None: none configured."""
        if (cell := self.config.start_cell) is None:
            return None
        lim = self.config.limits
        return (lim.origin[0] + (cell[0] + 0.5) * lim.resolution, lim.origin[1] + (cell[1] + 0.5) * lim.resolution)

    def _recent_pose(self) -> tuple[float, float] | None:
        """The localizer's last pose accepted, if no older than ``vision_max_age_s``."""
        pose = self.vision.last_pose
        if pose is None or time.time() - pose.stamp_s > self.config.vision.max_age_s:
            return None
        return pose.x, pose.y

    def _takes_off_in_offboard(self) -> bool:
        """The take-off (and so the arm) goes through OFFBOARD: always in offboard, and in
        mission mode unless ``mission_takeoff`` is "auto" (``BridgeConfig``: PX4's AUTO.TAKEOFF
        let the height estimate run away on SIH with GPS off). Mission mode then switches from
        the OFFBOARD hover at the flight altitude to AUTO.MISSION (``_start_mission``)."""
        return self.config.link_mode == "offboard" or self.config.mission_takeoff == "offboard"

    def _leave_unarmable_mode(self) -> None:
        """PX4 never arms in a mode with ``mode_req_prevent_arming`` (``ModeUtil/mode_requirements.cpp``
        114-172: RTL, DESCEND and AUTO.LAND among them), and its SYS_STATUS pre-arm bit stays
        unhealthy there (``mavlink/streams/SYS_STATUS.hpp`` 140): after a landing the vehicle sits
        disarmed in AUTO.LAND, so a start waited out ``arm_timeout_s`` for nothing. Hold first."""
        mode = mode_name(self._custom_mode)
        if not self._armed and mode in UNARMABLE_MODES:
            res = self.commands.set_mode("hold")
            log.info("arm: PX4 does not arm in %s; hold first (%s)", mode, res.describe())

    def _wait_estimate(self, since: int) -> str:
        """On the ground, before a start places anything by the vehicle's position: wait (up to
        ``arm_timeout_s``) for the autopilot's position estimate to settle (``estimate.py``;
        PX4 allows arming while it still converges by metres). "" when settled or armed, also
        once PX4's HEARTBEAT says armed during the wait: a start right after a take-off (the
        executive's, s16 m5) came before PX4's next HEARTBEAT and waited here for 25 s while the
        vehicle hovered over the start corner, until PX4 lost its position there."""
        if self._armed:
            return ""
        deadline = time.monotonic() + self.config.arm_timeout_s
        why = self.estimate.wait(deadline, lambda: self._stops == since and self.link.connected and not self._armed)
        return "" if self._armed and self._stops == since and self.link.connected else why

    def disarm(self) -> Outcome:
        with self._command_lock:
            res = self.commands.arm(False)
            if res.ok:
                self.offboard.stop()
            return self._cmd(res, "disarm")

    def takeoff(self, altitude_m: float) -> Outcome:
        with self._command_lock:
            return self._takeoff(altitude_m)

    def _takeoff(self, altitude_m: float) -> Outcome:
        """Arm if needed and climb to ``altitude_m`` above the home PX4 set at arming; 0 means
        the configured altitude (``flight_altitude``: raised on an imprecise height source)."""
        lim = self.config.limits
        if altitude_m == 0.0:
            altitude_m = self.config.altitude_m
        if not (math.isfinite(altitude_m) and lim.min_altitude_m <= altitude_m <= lim.max_altitude_m):
            return Outcome(False, f"takeoff refused: {altitude_m} m outside "
                                  f"[{lim.min_altitude_m}, {lim.max_altitude_m}] m")
        self.height_checked.wait(timeout=5.0)  # the verdict comes with the link's first checks
        decision = self._altitude_decision(altitude_m)
        if decision.altitude_m is None:
            return self._fail(f"takeoff to {altitude_m:.2f} m {decision.message}")
        if decision.message:
            log.warning("takeoff to %.2f m %s", altitude_m, decision.message)
        altitude_m = decision.altitude_m
        self.takeoff_altitude_m = altitude_m
        if (bad := self._need_link()) is not None:
            return bad
        if (why := self.field_problem or self.field_pending):
            return Outcome(False, f"takeoff refused: {why}")
        if self._frame is None or self._home is None or self._pos_ned is None:
            return Outcome(False, "takeoff refused: no HOME_POSITION yet")
        self._stalled = ""
        if self._takes_off_in_offboard():
            homes = self._home_count
            armed = self.arm() if not self._armed else Outcome(True, "armed")
            if not armed:
                return armed
            self._home_after(homes)
            n, e, _ = self._pos_ned
            self.offboard.set_target((n, e, self._frame.home_ned[2] - altitude_m))
            if self.config.link_mode == "offboard":
                # (mission mode keeps its state: the start that follows flies the mission)
                self._go(settle(False, self.machine.flies_next_plan), f"takeoff to {altitude_m:.2f} m")
            self._status = f"taking off to {altitude_m:.2f} m in OFFBOARD"
            return Outcome(True, self._status)
        if not self._armed:
            armed = self.arm()
            if not armed:
                return armed
        return self._cmd(self.commands.takeoff(self._takeoff_amsl(altitude_m)),
                         f"takeoff to {altitude_m:.2f} m")

    def _takeoff_amsl(self, height_m: float, timeout_s: float = 3.0) -> float:
        """The AMSL take-off target: ``height_m`` above the higher of the vehicle's altitude now
        (GLOBAL_POSITION_INT) and the home PX4 set at arming (a HOME_POSITION heard after the arm
        was accepted), so never below where the vehicle stands + ``height_m``. Homes heard before
        arming are no base: PX4 re-sends a wandering home while disarmed (docs/px4.md). Waits,
        bounded and asking for it, for the new home; falls back to the last home with a WARN."""
        deadline = time.monotonic() + timeout_s
        asked = 0.0
        while self._home_heard_at <= self._armed_at and time.monotonic() < deadline:
            if time.monotonic() - asked > 1.0:
                asked = time.monotonic()
                self.commands.request_message(242)
            time.sleep(0.02)
        bases = []
        if self._home is not None and self._home_heard_at > self._armed_at:
            bases.append(self._home.alt_m)
        # heard within 2 s of the link's served time: a stall of this process is not a stale altitude
        if math.isfinite(self._global_alt) and not self._global_heard.silent(time.monotonic()):
            bases.append(self._global_alt)
        if not bases and self._home is not None:
            log.warning("no HOME_POSITION after arming and no GLOBAL_POSITION_INT within %.0f s: "
                        "take-off altitude above the home from before arming", timeout_s)
            bases.append(self._home.alt_m)
        return max(bases) + height_m

    def _home_after(self, count: int, timeout_s: float = 3.0) -> bool:
        """PX4 re-sets home at arming: wait (bounded) for a HOME_POSITION newer than the
        ``count``-th, asking for it, so a take-off altitude is above the home now in force."""
        deadline = time.monotonic() + timeout_s
        asked = 0.0
        while self._home_count <= count and time.monotonic() < deadline:
            if time.monotonic() - asked > 1.0:
                asked = time.monotonic()
                self.commands.request_message(242)
            time.sleep(0.02)
        if self._home_count <= count:
            log.warning("no HOME_POSITION after arming within %.0f s: take-off altitude above "
                        "the home from before arming", timeout_s)
            return False
        return True
