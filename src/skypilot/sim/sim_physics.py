"""``SimVehicle``'s timers, failsafes and point-mass kinematics (including mission flight)."""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING

from skypilot.mavlink import px4
from skypilot.mavlink.mission import MissionItem

from .sim_config import NAV_COMMANDS
from .sim_velocity_loop import VelocityLoop

if TYPE_CHECKING:
    from .sim_config import _Upload


# PX4's failsafe_action_t of the mode a failsafe switches to (src/lib/events/enums.json)
_FAILSAFE_ACTION = {"AUTO.LOITER": 5, "AUTO.RTL": 6, "AUTO.LAND": 7}


class PhysicsMixin:
    """Timers, failsafes, kinematics and mission progress (mixed into ``SimVehicle``)."""

    # Collisions with the truth map (SimConfig.truth_map): entries into an obstacle cell while
    # airborne, and the cells entered. Class defaults, so the vehicle's constructor needs no change.
    collisions: int = 0
    collision_cells: tuple = ()
    _in_obstacle: bool = False
    # PX4's "off track" episodes (``_off_track``): the item flown to (its seq) and how far off its
    # leg the vehicle was when one began; on PX4 each was a detour (s19 m3) or an overshoot past
    # the new leg (s19 m7), so the bridge's mission should cause none. Class defaults, as above.
    off_track_items: tuple = ()
    _was_off_track: bool = False
    # PX4's velocity loop with its integrator against SIH's drag (sim_velocity_loop); None: the
    # vehicle flies the guidance's setpoint exactly. Set by the tests that need it.
    velocity_loop: VelocityLoop | None = None
    # declared for the type checker (SimVehicle.__init__ sets it); no class default
    _upload: _Upload | None

    def _check_collision(self, now: float) -> None:
        truth = self.config.truth_map
        if truth is None:
            return
        truth_ned = self.truth_ned()  # the vehicle as it is, not PX4's estimate
        east = self.config.truth_home_enu[0] + truth_ned[1]  # NED -> ENU on the map
        north = self.config.truth_home_enu[1] + truth_ned[0]
        cell = (math.floor((east - truth.origin[0]) / truth.resolution),
                math.floor((north - truth.origin[1]) / truth.resolution))
        inside = truth.in_bounds(cell) and not truth.is_free(cell) and not self.landed
        if inside and not self._in_obstacle:
            self.collisions += 1
            self.collision_cells = (*self.collision_cells, cell)
            self.events.append((now, f"collision in {cell}"))
            self._text(f"Collision: vehicle entered obstacle cell {cell}", 2)
        self._in_obstacle = inside

    # --- timers ---
    def _service_timers(self, now: float) -> None:
        up = self._upload
        if up is not None:
            if now - up.last_activity > self.config.mission_timeout_s:
                self._text("Mission upload timeout: operation aborted")
                self._mission_ack(up.partner, 15)  # MAV_MISSION_OPERATION_CANCELLED
                self._upload = None
            elif now - up.last_request > self.config.mission_rerequest_s:
                self._request_item(up, now)
        for due, cmd, src in list(self.pending_acks):
            if now >= due:
                self.pending_acks.remove((due, cmd, src))
                msg = self._deferred.pop((cmd, src), None)
                if msg is not None:
                    self._ack(cmd, self._execute_safely(msg), src)
        if self._reached_queue:
            for entry in list(self._reached_queue):
                self._send(self.mav.mission_item_reached_encode(entry[0]))
                entry[1] -= 1
                if entry[1] <= 0:
                    self._reached_queue.remove(entry)
        # failsafes (wall clock: these are link timeouts, not flight dynamics)
        if self.mode.name == "OFFBOARD" and now - self.last_setpoint > self.param("COM_OF_LOSS_T"):
            self._failsafe("offboard signal lost", int(self.param("COM_OBL_RC_ACT")),
                           {3: "AUTO.RTL", 4: "AUTO.LAND"})
        dll = int(self.param("NAV_DLL_ACT"))
        if dll and self.armed and self.gcs_heartbeats:  # only a GCS heartbeat is the data link
            silent = now - max(self.gcs_heartbeats.values())
            if silent > self.param("COM_DL_LOSS_T") and not self._dl_lost:
                self._dl_lost = True
                self._failsafe("data link lost", dll, {2: "AUTO.RTL", 3: "AUTO.LAND"})
            elif silent < 1.0:
                self._dl_lost = False

    def _failsafe(self, why: str, action: int, mapping: dict[int, str]) -> None:
        """Run a failsafe action; actions not in ``mapping`` hold (no RC here, so PX4's
        position/altitude/manual fallbacks end in hold too). Offboard-loss 6/7 disarm.
        Told as PX4's commander tells it: a failsafe event with the action (and the cause
        for a data-link loss) and the text "Failsafe activated"."""
        self.failsafe = why
        if why.startswith("offboard") and action in (6, 7):
            self._failsafe_event(why, 9)  # failsafe_action_t disarm
            self._disarm("failsafe")
            self._set_mode("AUTO.LOITER", why)
            return
        target = mapping.get(action, "AUTO.LOITER")
        self._failsafe_event(why, _FAILSAFE_ACTION[target])
        self._set_mode(target, "failsafe")

    def _failsafe_event(self, why: str, action: int) -> None:
        mode = self.mode.custom_mode  # the mode the user wanted (PX4's user_intended_mode)
        if why == "data link lost":  # failsafe_cause_t gcs_connection_loss
            self._event("commander_failsafe_enter", 2, mode, action, 2, internal=4)
        else:
            self._event("commander_failsafe_enter_generic", 2, mode, action, internal=4)
        self._text("Failsafe activated", 2, tab=True)
        self.events.append((time.monotonic(), f"failsafe: {why}"))

    # --- physics ---
    def _physics(self, dt: float, now: float) -> None:
        self.sim_time += dt
        self._update_horizontal_source(dt)
        if self.armed:
            self.battery_pct = max(0.0, self.battery_pct - self.config.battery_drain_pct_s * dt)
        ground = self._ground_z()
        loop = self.velocity_loop
        if loop is not None and (not self.armed or self.landed):
            loop.reset()
        if not self.armed:
            self.vel = [0.0, 0.0, 0.0]
            if self.landed:  # on the ground the estimate wanders with the error
                self.pos[2] = ground
            return
        if self.mode.name == "AUTO.LAND":
            self._brake_land_drift(dt)
        target, speed = self._target()
        if target is None:
            target = self.pos
        new = self._step(target, speed, dt)
        if loop is not None and dt > 0:  # the guidance's step is the setpoint; the loop flies it
            vn, ve = loop.step(((new[0] - self.pos[0]) / dt, (new[1] - self.pos[1]) / dt), dt)
            new[0], new[1] = self.pos[0] + vn * dt, self.pos[1] + ve * dt
        new[2] = min(new[2], ground)  # the ground is truth height 0
        self.vel = [(n - p) / dt if dt > 0 else 0.0 for n, p in zip(new, self.pos)]
        self.pos = new
        horiz = math.hypot(self.vel[0], self.vel[1])
        if self.setpoint_yaw is not None and self.mode.name == "OFFBOARD":
            self.yaw = self.setpoint_yaw
        elif horiz > 0.2:
            self.yaw = math.atan2(self.vel[1], self.vel[0])
        was_landed = self.landed
        self.landed = self.pos[2] > ground - 0.05 and self.vel[2] >= -0.01
        if self.landed and not was_landed:
            self.landed_since = self.sim_time
            self.events.append((now, "landed"))
        if self.landed:
            if self.mode.name == "AUTO.LAND":
                if self.sim_time - self.landed_since > self.param("COM_DISARM_LAND"):
                    self._disarm("landed")
            elif (self.mode.name != "OFFBOARD" and self.sim_time - max(self.landed_since, self.armed_at)
                  > self.param("COM_DISARM_PRFLT")):
                self._disarm("auto disarm: no takeoff")
        self._check_geofence()
        self._check_collision(now)

    def _brake_land_drift(self, dt: float) -> None:
        vx, vy = self.land_drift
        v = math.hypot(vx, vy)
        if v > 0:
            k = max(0.0, v - self.config.land_brake_m_s2 * dt) / v
            self.land_drift = (vx * k, vy * k)

    def _check_geofence(self) -> None:
        limit = self.param("GF_MAX_HOR_DIST")
        if limit > 0 and math.hypot(self.pos[0], self.pos[1]) > limit and not self.failsafe:
            action = int(self.param("GF_ACTION"))
            if action == 1:
                return
            self._failsafe("geofence breached", action, {3: "AUTO.RTL", 5: "AUTO.LAND"})

    def _step(self, target, speed: float, dt: float) -> list[float]:
        dx, dy = target[0] - self.pos[0], target[1] - self.pos[1]
        dz = target[2] - self.pos[2]
        acc = self.config.max_acc_m_s2
        if acc > 0 and dt > 0:
            dx, dy = self._accelerated(dx, dy, speed, acc, dt)
        else:
            d = math.hypot(dx, dy)
            step = speed * dt
            if d > step:
                dx, dy = dx * step / d, dy * step / d
        zstep = (self.param("MPC_LAND_SPEED") if self.mode.name == "AUTO.LAND"
                 else self.config.max_climb_m_s) * dt
        dz = max(-zstep, min(zstep, dz))
        return [self.pos[0] + dx, self.pos[1] + dy, self.pos[2] + dz]

    def _accelerated(self, dx: float, dy: float, speed: float, acc: float, dt: float) -> tuple[float, float]:
        """This step's horizontal move towards a target (dx, dy) away: the velocity that still
        stops there at ``acc`` (at most ``speed``), reached from the present velocity at most
        ``acc`` per second (PX4 limits it: MPC_ACC_HOR 3 m/s^2; SIH's truth p99 2.9-3.0 m/s^2
        in OFFBOARD)."""
        d = math.hypot(dx, dy)
        want = min(speed, math.sqrt(2 * acc * d), d / dt)
        wx, wy = (dx / d * want, dy / d * want) if d > 1e-9 else (0.0, 0.0)
        # from the last setpoint with a velocity loop (PX4's trajectory has its own state)
        vx, vy = (self.velocity_loop.setpoint if self.velocity_loop is not None else self.vel)[:2]
        cx, cy = wx - vx, wy - vy
        change = math.hypot(cx, cy)
        if change > acc * dt:
            cx, cy = cx * acc * dt / change, cy * acc * dt / change
        return (vx + cx) * dt, (vy + cy) * dt

    def _short_of(self, setpoint):
        """Where the vehicle goes for an OFFBOARD setpoint or a mission item: the setpoint,
        or with the ``hold_short_m`` fault that far short of it along the approach."""
        short = self.faults.hold_short_m
        if setpoint is None or short <= 0:
            return setpoint
        dx, dy = setpoint[0] - self.pos[0], setpoint[1] - self.pos[1]
        d = math.hypot(dx, dy)
        if d <= short:
            return [self.pos[0], self.pos[1], setpoint[2]]
        return [setpoint[0] - dx / d * short, setpoint[1] - dy / d * short, setpoint[2]]

    def _target(self) -> tuple[list[float] | tuple[float, ...] | None, float]:
        cruise = min(self.config.max_speed_m_s,
                     self.speed_override if self.speed_override else self.config.max_speed_m_s)
        name = self.mode.name
        if name == "OFFBOARD":
            return self._short_of(self.setpoint), self.config.max_speed_m_s
        if name == "AUTO.TAKEOFF":
            if self.pos[2] <= -self.takeoff_alt + 0.05:
                self._set_mode("AUTO.LOITER", "takeoff complete")
            return [self.hold_pos[0], self.hold_pos[1], -self.takeoff_alt], cruise
        if name == "AUTO.LAND":  # descend at MPC_LAND_SPEED until the ground stops it,
            vx, vy = self.land_drift  # carrying on horizontally while it brakes
            v = math.hypot(vx, vy)
            if v < 1e-9:
                return [self.pos[0], self.pos[1], self.pos[2] + 10.0], cruise
            return [self.pos[0] + vx / v * 10.0, self.pos[1] + vy / v * 10.0, self.pos[2] + 10.0], v
        if name == "AUTO.RTL":
            hx, hy = self.home_ned[0], self.home_ned[1]
            if math.hypot(self.pos[0] - hx, self.pos[1] - hy) < 0.3:
                self._set_mode("AUTO.LAND", "home reached")
            return [hx, hy, self.pos[2]], cruise
        if name == "AUTO.MISSION":  # PX4 was seen to hover short of items too (faults.py)
            return self._short_of(self._mission_target()), cruise
        if self.landed and name == "AUTO.LOITER":
            return None, cruise
        return self.hold_pos, cruise

    def _item_ned(self, it: MissionItem) -> list[float]:
        n, e = self.proj.project(it.x / 1e7, it.y / 1e7)
        if it.frame in (px4.MAV_FRAME_GLOBAL_RELATIVE_ALT, px4.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT):
            return [n, e, self.home_ned[2] - it.z]  # relative to home, as PX4 reads it
        return [n, e, self.config.home.alt_m - it.z]

    def _mission_target(self) -> list[float] | None:
        if self.mission_done or not self.mission:
            return self.hold_pos
        # non-positional items execute at once
        while self.mission_current < len(self.mission):
            it = self.mission[self.mission_current]
            if it.command == px4.MAV_CMD_DO_CHANGE_SPEED:
                if math.isfinite(it.param2) and it.param2 > 0:
                    self.speed_override = it.param2
                self._advance(reached=False)
                continue
            break
        if self.mission_done:
            return self.hold_pos
        it = self.mission[self.mission_current]
        if it.command == px4.MAV_CMD_NAV_LAND:
            self._set_mode("AUTO.LAND", "mission land item")
            return None
        if it.command == px4.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            self._set_mode("AUTO.RTL", "mission RTL item")
            return None
        tgt = self._item_ned(it)
        if it.command == px4.MAV_CMD_NAV_TAKEOFF:
            tgt = [self.pos[0], self.pos[1], tgt[2]]
        if self.pos[2] > 0.5 * tgt[2]:
            return [self.pos[0], self.pos[1], tgt[2]]  # implicit takeoff: climb first
        acc = it.param2 if math.isfinite(it.param2) and it.param2 > 0 else self.param("NAV_ACC_RAD")
        if (back := self._off_track(tgt, acc)) is not None:
            return back
        horiz = math.hypot(tgt[0] - self.pos[0], tgt[1] - self.pos[1])
        if horiz <= acc and abs(tgt[2] - self.pos[2]) <= self.param("NAV_MC_ALT_RAD"):
            if self._wp_hold_until is None:
                hold = it.param1 if math.isfinite(it.param1) else 0.0
                self._wp_hold_until = self.sim_time + min(max(0.0, hold), 3600.0)
            if self.sim_time >= self._wp_hold_until:
                self._wp_hold_until = None
                self._advance(reached=True)
        return tgt

    def _off_track(self, tgt: list[float], acc: float) -> list[float] | None:
        """PX4 9ececfd's "off track" (``FlightTaskAuto::_getCurrentState``): farther than the item's
        acceptance radius from the line from the previous item to it, the vehicle first flies to
        the nearest point of that line. It happens when a larger radius took the previous item
        early (a turn's: the vehicle up to that radius off the new leg; s19 m3 on SIH). None: on track."""
        start = self._leg_from
        # The hold_short_m fault stops the vehicle short of every target, this line's point too,
        # so it could never come back on track: with that fault, no off-track detour.
        if start is None or self.faults.hold_short_m > 0:
            return None
        ux, uy = tgt[0] - start[0], tgt[1] - start[1]
        length = math.hypot(ux, uy)
        if length < 1e-6:
            return None
        ux, uy = ux / length, uy / length
        along = (self.pos[0] - start[0]) * ux + (self.pos[1] - start[1]) * uy
        closest = [start[0] + ux * along, start[1] + uy * along, tgt[2]]
        off = math.hypot(self.pos[0] - closest[0], self.pos[1] - closest[1])
        if off <= acc:
            self._was_off_track = False
            return None
        if not self._was_off_track:
            self.off_track_items = (*self.off_track_items, (self.mission_current, round(off, 2)))
            self._was_off_track = True
        return closest

    def _advance(self, reached: bool) -> None:
        seq = self.mission_current
        self._was_off_track = False  # an episode is counted per item
        if reached:
            self._reached_queue.append([seq, max(1, self.config.reached_repeats)])
        # the leg to the next item starts at this one (PX4's triplet: previous, current); a
        # set-current or a new mission has none, and then the vehicle flies straight to its item
        it = self.mission[seq] if 0 <= seq < len(self.mission) else None
        self._leg_from = self._item_ned(it) if reached and it is not None and it.command in NAV_COMMANDS else None
        if seq + 1 >= len(self.mission):
            self.mission_done = True
            self.hold_pos = list(self.pos)
            self._text("Mission finished, loitering", 6)
        else:
            self.mission_current = seq + 1
        self._send_mission_current()
