"""Offboard setpoint stream: SET_POSITION_TARGET_LOCAL_NED, frame LOCAL_NED, position + yaw
(type_mask 2552) or position + velocity + yaw (2496), at ``rate_hz`` (20 Hz, each send timed from
when it was due; PX4's docs ask > 2 Hz for > 1 s before OFFBOARD, PX4 9ececfd checks for a setpoint
within COM_OF_LOSS_T and fails safe after COM_OF_LOSS_T without one).

The streamed setpoint walks toward the commanded target on a straight line from where it is (the
legs the bridge commands are the legs streamed), at up to ``max_speed_m_s``: it speeds up and
slows down over ``ramp_s`` (so it stops on the target, and a far target never becomes a step
input), braking at most ``brake_m_s2`` (a corner braked harder left PX4's velocity estimate
biased for seconds: docs/px4.md), and toward a stop never faster than the vehicle, braking at
``stop_decel_m_s2`` (what PX4 really achieves), can still stop within the stop's margin (the
room left inside its cell beyond it). PX4 commands the vehicle the walk's velocity plus
``px4_xy_p`` (MPC_XY_P) times its distance to the setpoint, so a vehicle that trails the walk
is driven faster than the walk: with the vehicle's position, that command is what is bounded.
With ``feedforward`` the walk's velocity goes with the position (type_mask 2496,
position + velocity + yaw), so PX4 flies the walk instead of chasing a point that runs ahead of
it; the vehicle stops only where a target ends (a turn, the plan's end). ``freeze()`` ends a
walk at once (a new plan is flown from where the vehicle is, not from where the old leg was
going). ``stop()`` returns within one period.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from ..validation import check_number
from .link import MavLink
from .px4 import MAV_FRAME_LOCAL_NED, TYPE_MASK_POSITION_VELOCITY_YAW, TYPE_MASK_POSITION_YAW
from .safety import MAX_SPEED_LIMIT_M_S

log = logging.getLogger("skypilot.mavlink.offboard")

Ned = tuple[float, float, float]


@dataclass
class OffboardConfig:
    rate_hz: float = 20.0
    warmup_s: float = 1.5        # stream this long before asking for OFFBOARD
    max_speed_m_s: float = 1.0
    ramp_s: float = 0.5          # from standstill to max_speed_m_s (and back to a stop)
    feedforward: bool = True     # send the walk's velocity with the position
    brake_m_s2: float = 2.0      # the walk slows down at most this hard; 0: as it speeds up
    # horizontal speed at most sqrt(2 a (d + margin)) toward a stop: a = the deceleration PX4
    # really achieves (SIH truth, docs/px4.md section 9); 0: off
    stop_decel_m_s2: float = 0.8
    px4_xy_p: float = 0.95       # PX4's MPC_XY_P (default 0.95): its speed per metre of lag

    def validate(self) -> None:
        # PX4's docs ask > 2 Hz of setpoints for > 1 s before OFFBOARD
        check_number("offboard_rate_hz", self.rate_hz, 5.0, 200.0)
        check_number("offboard_warmup_s", self.warmup_s, 1.0, 30.0)
        check_number("max_speed_m_s", self.max_speed_m_s, 0.0, MAX_SPEED_LIMIT_M_S, lo_open=True)
        check_number("offboard_ramp_s", self.ramp_s, 0.0, 10.0)
        check_number("offboard_brake_m_s2", self.brake_m_s2, 0.0, 100.0)
        check_number("offboard_stop_decel_m_s2", self.stop_decel_m_s2, 0.0, 100.0)
        check_number("offboard_px4_xy_p", self.px4_xy_p, 0.0, 10.0)


def walk(setpoint: Ned, target: Ned, speed: float, config: OffboardConfig,
         dt: float, margin_m: float = 0.0, lag_m: float = 0.0,
         reaction_s: float = 0.0) -> tuple[Ned, Ned]:
    """One tick of the setpoint's walk toward ``target``: (new setpoint, its velocity). From
    ``speed`` (the walk's speed last tick) it accelerates by at most max_speed / ramp_s per
    second and never goes faster than it can still stop on the target braking at ``brake_m_s2``
    (or, 0, at the acceleration); toward the target PX4's command to a vehicle ``lag_m`` behind
    the setpoint (its speed plus ``px4_xy_p`` x ``lag_m``) is at most ``stop_speed`` from the
    vehicle's distance: it can stop within ``margin_m`` beyond the target, after
    ``reaction_s`` (``stop_speed``); the setpoint never passes the target (it lands on it with
    velocity 0)."""
    d = [t - c for c, t in zip(setpoint, target)]
    dist = math.sqrt(sum(v * v for v in d))
    vmax = config.max_speed_m_s
    accel = vmax / config.ramp_s if config.ramp_s > 0 else math.inf
    brake = config.brake_m_s2 if config.brake_m_s2 > 0 else accel
    v = min(vmax, speed + accel * dt)
    if math.isfinite(brake):
        # at most the speed from which braking at ``brake`` (tick by tick) stops on the target
        bdt = brake * dt
        v = min(v, math.sqrt(bdt * bdt / 4.0 + 2.0 * brake * dist) - bdt / 2.0)
    horiz = math.hypot(d[0], d[1])
    if horiz > 1e-9 and config.stop_decel_m_s2 > 0:
        lag = max(0.0, lag_m)
        vh = stop_speed(horiz + lag, margin_m, config.stop_decel_m_s2, reaction_s) - config.px4_xy_p * lag
        v = min(v, max(0.0, vh) * dist / horiz)
    step = v * dt
    if dist <= step + 1e-9:
        return target, (0.0, 0.0, 0.0)
    k = step / dist
    new = (setpoint[0] + d[0] * k, setpoint[1] + d[1] * k, setpoint[2] + d[2] * k)
    return new, (d[0] / dist * v, d[1] / dist * v, d[2] / dist * v)


def stop_speed(dist_m: float, margin_m: float, decel_m_s2: float, reaction_s: float = 0.0) -> float:
    """The highest horizontal speed from which braking at ``decel_m_s2`` stops within
    ``dist_m`` + ``margin_m`` = D: sqrt(2 a D); with a ``reaction_s`` (the time PX4's vehicle
    goes on at the commanded speed before it brakes as commanded) the v with v t + v^2 / (2 a)
    = D: a (sqrt(t^2 + 2 D / a) - t)."""
    room = max(0.0, dist_m + margin_m)
    if reaction_s <= 0:
        return math.sqrt(2.0 * decel_m_s2 * room)
    return decel_m_s2 * (math.sqrt(reaction_s * reaction_s + 2.0 * room / decel_m_s2) - reaction_s)


def lag_behind(setpoint: Ned, target: Ned, vehicle: Ned) -> float:
    """How far (horizontally) ``vehicle`` trails ``setpoint`` along the way to ``target``."""
    dx, dy = target[0] - setpoint[0], target[1] - setpoint[1]
    d = math.hypot(dx, dy)
    if d < 1e-9:
        return 0.0
    return ((setpoint[0] - vehicle[0]) * dx + (setpoint[1] - vehicle[1]) * dy) / d


class OffboardStreamer:
    def __init__(self, link: MavLink, config: OffboardConfig | None = None) -> None:
        self.link = link
        self.config = config or OffboardConfig()
        self.config.validate()
        self._lock = threading.Lock()
        self._setpoint: Ned | None = None
        self._target: Ned | None = None
        self._velocity: Ned = (0.0, 0.0, 0.0)
        self._margin_m = 0.0
        self._reaction_s = 0.0
        self._vehicle: Callable[[], Ned | None] | None = None
        self._yaw_ned = 0.0
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._kick = threading.Event()
        self.started_at: float | None = None
        self.sent = 0

    @property
    def streaming(self) -> bool:
        """Streaming and not told to stop (a stopped thread may take one more step to end)."""
        return self._thread is not None and self._thread.is_alive() and not self._stop.is_set()

    @property
    def streaming_for_s(self) -> float:
        return time.monotonic() - self.started_at if self.streaming and self.started_at else 0.0

    @property
    def setpoint(self) -> Ned | None:
        with self._lock:
            return self._setpoint

    @property
    def velocity(self) -> Ned:
        """The walk's velocity now (what goes with the setpoint as feed-forward)."""
        with self._lock:
            return self._velocity

    @property
    def target(self) -> Ned | None:
        """Where the walk is going (the bridge's active target)."""
        with self._lock:
            return self._target

    def start(self, initial_ned: Ned, yaw_ned: float = 0.0) -> None:
        """Start streaming at ``initial_ned`` (the vehicle's own position: no jump)."""
        with self._lock:
            self._setpoint = initial_ned
            self._target = initial_ned
            self._velocity = (0.0, 0.0, 0.0)
            self._margin_m = self._reaction_s = 0.0
            self._vehicle = None
            self._yaw_ned = yaw_ned
        if self.streaming:
            return
        # a stop event of this thread's own: a previous thread still ending (a stop that
        # timed out) sees its own event set and ends; it is never revived into a second stream
        self._stop = threading.Event()
        self.started_at = time.monotonic()
        self._thread = threading.Thread(target=self._run, args=(self._stop,), name="offboard-stream", daemon=True)
        self._thread.start()
        log.info("offboard stream started at %.1f Hz", self.config.rate_hz)

    def set_target(self, target_ned: Ned, yaw_ned: float | None = None, margin_m: float = 0.0,
                   vehicle: Callable[[], Ned | None] | None = None, reaction_s: float = 0.0) -> None:
        """Walk to ``target_ned`` and stop there; ``margin_m``: how far beyond it the vehicle
        may still come to a stop (the room left in the target's cell), ``reaction_s`` after
        it is told to (``stop_speed``); ``vehicle``: its position now (NED), for its lag behind
        the setpoint."""
        with self._lock:
            self._target = target_ned
            self._margin_m = max(0.0, margin_m)
            self._reaction_s = max(0.0, reaction_s)
            self._vehicle = vehicle
            if yaw_ned is not None:
                self._yaw_ned = yaw_ned

    def freeze(self, at: Ned | None = None) -> Ned | None:
        """End the horizontal walk toward the current target: the setpoint stays where it is,
        or moves to ``at`` at once (the vehicle's own position, when the setpoint has run ahead
        of it into another cell). The target's altitude is kept: a climb in progress goes on,
        straight up. Returns the setpoint now; None when nothing was streamed yet."""
        with self._lock:
            if self._setpoint is None or self._target is None:
                return None
            if at is not None:
                self._setpoint = at
            self._target = (self._setpoint[0], self._setpoint[1], self._target[2])
            self._margin_m = self._reaction_s = 0.0
            self._vehicle = None
            self._velocity = (0.0, 0.0, self._velocity[2])
            return self._setpoint

    def stop(self) -> None:
        self._stop.set()
        self._kick.set()
        thread = self._thread
        if thread is not None:
            thread.join(timeout=1.0)
            if thread.is_alive():  # a send blocked past 1 s: it ends at its next step (its event is set)
                log.warning("offboard stream thread still ending after 1 s; it sends nothing more once it wakes")
            else:
                self._thread = None
            log.info("offboard stream stopped after %d setpoints", self.sent)
        self.started_at = None

    def _run(self, stop: threading.Event) -> None:
        period = 1.0 / self.config.rate_hz
        last = due = time.monotonic()
        while not stop.is_set():
            now = time.monotonic()
            dt = min(now - last, 2 * period)
            last = now
            config = self.config  # one read: a speed change is never half applied
            vehicle = self._vehicle
            pos = vehicle() if vehicle is not None else None
            with self._lock:
                assert self._setpoint is not None and self._target is not None
                speed = math.sqrt(sum(v * v for v in self._velocity))
                lag = 0.0 if pos is None else lag_behind(self._setpoint, self._target, pos)
                self._setpoint, self._velocity = walk(self._setpoint, self._target, speed,
                                                      config, max(dt, 1e-3), self._margin_m, lag,
                                                      self._reaction_s)
                sp, vel, yaw = self._setpoint, self._velocity, self._yaw_ned
            mask = TYPE_MASK_POSITION_VELOCITY_YAW if config.feedforward else TYPE_MASK_POSITION_YAW
            if not config.feedforward:
                vel = (0.0, 0.0, 0.0)
            self.link.send(self.link.mav.set_position_target_local_ned_encode(
                int(now * 1000) & 0xFFFFFFFF, self.link.target_system,
                self.link.target_component, MAV_FRAME_LOCAL_NED, mask,
                sp[0], sp[1], sp[2], vel[0], vel[1], vel[2], 0.0, 0.0, 0.0, yaw, 0.0))
            self.sent += 1
            # the next send is due a period after this one was due, whatever the work and the
            # wait for the interpreter took (a fixed sleep after the work added that time to
            # every period on a loaded machine); a thread that fell a period behind sends at
            # once and keeps the rate from there: it never bursts to catch up
            due += period
            wait = due - time.monotonic()
            if wait < 0.0:
                due, wait = time.monotonic(), 0.0
            self._kick.wait(wait)
            self._kick.clear()
