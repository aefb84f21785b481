"""When should the bridge hold a PX4 mission and resume it from the same item?

PX4 flies a mission item along the line from the previous item; a vehicle more than the item's
acceptance radius off that line is "off track" and PX4 first flies to the nearest point of the
line (PX4 9ececfd ``FlightTaskAuto::_getCurrentState``). On SIH, with its velocity estimate
biased after a turn, the vehicle was seen to stand 0.5-0.7 m beside its setpoint, and that
setpoint on the nearest point of the line, 1.1 m short of the item and outside the item's cell,
until the progress watchdog landed it (docs/px4_mission_mode.md). A hold (AUTO.LOITER) and
AUTO.MISSION again make PX4 fly the item from where the vehicle is, on a new line.

``ShortStop`` is fed the vehicle's positions for the current item and answers ``RESUME`` when for
``window_s`` the vehicle has come no closer to the item than ``min_progress_m`` while at flight
height and outside the item's cell (a square of ``cell_m``; inside it the cell is covered and
``MissionNudge`` moves the mission on). At most ``max_resumes`` times per item (its sequence
number and position): after that it answers ``NONE`` and the progress watchdog's policy
decides. Pure logic on the caller's clock.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Point = tuple[float, float, float]
NONE, RESUME = "none", "resume"


@dataclass(frozen=True)
class ResumeConfig:
    cell_m: float = 2.0           # the item's cell: a square this wide around it
    window_s: float = 3.0         # no progress for this long ...
    min_progress_m: float = 0.25  # ... (progress: this much closer to the item)
    height_tol_m: float = 0.3     # at flight height: within this of the item's height
    max_resumes: int = 2          # per item; then the watchdog decides


class ShortStop:
    def __init__(self, config: ResumeConfig) -> None:
        self.config = config
        self._item: tuple[int, float, float] | None = None
        self.resumes = 0  # for the current item
        self.reset()

    def reset(self) -> None:
        """Restart the clock (a hold, a mode change); the count of resumes stays with the item."""
        self._best = math.inf
        self._since: float | None = None

    def update(self, now: float, seq: int, position: Point, target: Point) -> str:
        """What to do about item ``seq`` (at ``target``) with the vehicle at ``position``."""
        c = self.config
        item = (seq, round(target[0], 2), round(target[1], 2))
        if item != self._item:
            self._item, self.resumes = item, 0
            self.reset()
        dx, dy = position[0] - target[0], position[1] - target[1]
        dist = math.hypot(dx, dy)
        short = (max(abs(dx), abs(dy)) > c.cell_m / 2
                 and abs(position[2] - target[2]) <= c.height_tol_m)
        if not short or self._since is None or dist < self._best - c.min_progress_m:
            # inside the cell, off height, or getting closer: the clock starts (again) here
            self._best, self._since = dist, (now if short else None)
            return NONE
        if now - self._since < c.window_s or self.resumes >= c.max_resumes:
            return NONE
        self.resumes += 1
        self.reset()
        return RESUME
