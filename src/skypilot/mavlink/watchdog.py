"""The progress watchdog: is the vehicle still getting to where the bridge sends it?

Fed at a steady rate while the bridge flies (offboard or mission), with the active target (the
setpoint's target, or the mission item PX4 flies to), the vehicle's position and what it says
about the ground (EXTENDED_SYS_STATE landed state, and every height it reports), it returns
why the flight is stalled, or None:

* no progress: the distance to the target has not shrunk by ``min_progress_m`` for
  ``timeout_s`` (a new target starts the clock again; being within ``arrived_m`` of it is
  progress: the bridge is about to move on; so is hovering within ``settled_m`` of a target the
  bridge has already accepted as reached, ``reached``: it waits there for the next plan);
* on the ground: the vehicle says it has landed (``landed_state`` ON_GROUND) for ``landed_s``,
  after it was seen in the air during this flight;
* too low: after the vehicle reached flight height once, a reported height (estimate or range
  finder) stays below ``low_m`` for ``landed_s``.

Pure logic on the caller's clock; the bridge turns a reason into an ERROR, a hold and the
configured ``action``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..validation import ValidationError, check_number

STALL_ACTIONS = ("hold", "replan", "rtl", "land")
NO_PROGRESS, ON_GROUND, TOO_LOW = "no_progress", "on_ground", "too_low"
VISION_LOST = "vision_lost"  # the bridge's own check (bridge_watch): no pose sent to PX4 in flight
MAV_LANDED_STATE_ON_GROUND, MAV_LANDED_STATE_IN_AIR = 1, 2

Point = tuple[float, float, float]


@dataclass(frozen=True)
class WatchdogConfig:
    timeout_s: float = 8.0        # no progress for this long: stalled; 0 = off
    min_progress_m: float = 0.25  # progress means getting this much closer
    landed_s: float = 1.0         # on the ground (or too low) this long while flying
    action: str = "land"          # then: hold, replan (from where it is), rtl or land

    def validate(self) -> None:
        check_number("progress_timeout_s", self.timeout_s, 0.0, 3600.0)
        check_number("progress_min_m", self.min_progress_m, 0.0, 100.0, lo_open=True)
        check_number("progress_landed_s", self.landed_s, 0.0, 600.0)
        if self.action not in STALL_ACTIONS:
            raise ValidationError(f"stall_action must be one of {', '.join(STALL_ACTIONS)}, "
                                  f"got {self.action!r}")


@dataclass(frozen=True)
class Stall:
    kind: str      # NO_PROGRESS, ON_GROUND, TOO_LOW or VISION_LOST
    message: str

    @property
    def grounded(self) -> bool:
        """The vehicle is on (or at) the ground: only a land helps."""
        return self.kind in (ON_GROUND, TOO_LOW)


class ProgressWatchdog:
    def __init__(self, config: WatchdogConfig, arrived_m: float, low_m: float,
                 settled_m: float = 0.0) -> None:
        self.config = config
        self.arrived_m = arrived_m
        self.settled_m = max(settled_m, arrived_m)
        self.low_m = low_m
        self.reset()

    def reset(self) -> None:
        """A new flight (start, resume): nothing seen yet."""
        self._target: Point | None = None
        self._best = math.inf
        self._since: float | None = None
        self._airborne = False
        self._at_height = False
        self._ground_since: float | None = None
        self._low_since: float | None = None

    def restart_clock(self, now: float) -> None:
        """The bridge moved the flight on itself (a mission item set current): no progress
        counts from ``now`` again, until the autopilot reports the new target."""
        if self._since is not None:
            self._since = now

    def update(self, now: float, target: Point | None, position: Point | None,
               landed_state: int, heights: dict[str, float], flight_height: float,
               reached: bool = False) -> Stall | None:
        """Why the flight is stalled now, or None. ``heights``: source name -> metres above
        home or ground as the vehicle reports them (NaN entries ignored)."""
        if landed_state == MAV_LANDED_STATE_IN_AIR:
            self._airborne = True
        known = {k: v for k, v in heights.items() if math.isfinite(v)}
        if known and max(known.values()) >= flight_height - 0.3:
            self._at_height = True
        why = self._ground(now, landed_state, known)
        if why is not None:
            return why
        if target is None or position is None or self.config.timeout_s <= 0:
            self._target, self._since = None, None
            return None
        dist = math.dist(target, position)
        if self._target is None or math.dist(target, self._target) > 1e-3:
            self._target, self._best, self._since = target, dist, now
            return None
        if (dist < self._best - self.config.min_progress_m or dist <= self.arrived_m
                or (reached and dist <= self.settled_m)):
            self._best, self._since = min(dist, self._best), now
            return None
        assert self._since is not None
        if now - self._since > self.config.timeout_s:
            x, y, z = target
            return Stall(NO_PROGRESS, f"no progress toward ({x:.2f}, {y:.2f}, {z:.2f}) m for "
                                      f"{now - self._since:.1f} s ({dist:.2f} m away)")
        return None

    def _ground(self, now: float, landed_state: int, heights: dict[str, float]) -> Stall | None:
        grounded = self._airborne and landed_state == MAV_LANDED_STATE_ON_GROUND
        self._ground_since = _since(self._ground_since, now, grounded)
        if self._ground_since is not None and now - self._ground_since >= self.config.landed_s:
            return Stall(ON_GROUND, "the vehicle reports it is on the ground (landed state) while flying")
        low = {k: v for k, v in heights.items() if v < self.low_m} if self._at_height else {}
        self._low_since = _since(self._low_since, now, bool(low))
        if self._low_since is not None and now - self._low_since >= self.config.landed_s:
            words = ", ".join(f"{k} {v:.2f} m" for k, v in sorted(low.items()))
            return Stall(TOO_LOW, f"height below {self.low_m:.2f} m while flying ({words})")
        return None


def _since(start: float | None, now: float, condition: bool) -> float | None:
    """When a condition that holds now began (None: it does not hold)."""
    if not condition:
        return None
    return now if start is None else start
