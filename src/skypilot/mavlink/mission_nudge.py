"""When should the bridge move a PX4 mission on by itself?

PX4 accepts a mission item when its own estimate is within the item's acceptance radius. On SIH
it was seen, after a stop, to hover 0.75-0.9 m short of its own setpoint for the progress
watchdog's whole 8 s (its velocity estimate biased: it reports a speed it does not have), or
to drift off the item with its trajectory setpoint, and never to accept the item.
``MissionNudge`` is fed the vehicle's positions for the current item and answers ``ADVANCE``,
once per item, when for ``window_s`` the vehicle has come no closer to the item than
``min_progress_m`` and is inside the item's cell (a square of ``cell_m``) at flight height but
outside the acceptance radius: the cell is covered, so the bridge sets the next item current.
Anything else is ``NONE``: PX4 is still getting there, or the progress watchdog decides.
Pure logic on the caller's clock (docs/bridge.md, "Mission mode on PX4").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Point = tuple[float, float, float]
NONE, ADVANCE = "none", "advance"


@dataclass(frozen=True)
class NudgeConfig:
    cell_m: float = 2.0          # the item's cell: a square this wide around it
    radius_m: float = 0.3        # PX4 accepts within this itself: never nudged
    window_s: float = 3.0        # no progress for this long ...
    min_progress_m: float = 0.25  # ... (progress: this much closer to the item)
    height_tol_m: float = 0.3    # and within this of the item's height


class MissionNudge:
    def __init__(self, config: NudgeConfig) -> None:
        self.config = config
        self.reset()

    def reset(self) -> None:
        self._seq: int | None = None
        self._done = False
        self._best = math.inf
        self._since: float | None = None

    def update(self, now: float, seq: int, position: Point, target: Point) -> str:
        """What to do about item ``seq`` (at ``target``) with the vehicle at ``position``."""
        c = self.config
        if seq != self._seq:
            self.reset()
            self._seq = seq
        if self._done:
            return NONE
        dx, dy = position[0] - target[0], position[1] - target[1]
        dist = math.hypot(dx, dy)
        half = c.cell_m / 2
        inside = (abs(dx) <= half and abs(dy) <= half and dist > c.radius_m
                  and abs(position[2] - target[2]) <= c.height_tol_m)
        if not inside or self._since is None or dist < self._best - c.min_progress_m:
            # outside the cell, or getting closer: the clock starts (again) from here
            self._best, self._since = dist, (now if inside else None)
            return NONE
        if now - self._since < c.window_s:
            return NONE
        self._done = True
        return ADVANCE
