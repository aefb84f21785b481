"""Does the vehicle stay on the cells of its leg in mission mode?

In OFFBOARD the bridge streams every setpoint, so the commanded legs are the legs planned. In a
PX4 mission PX4 makes the trajectory itself, and on PX4 SIH it was seen to walk off: 1.7 m past
an item and back, 2.7 m off an item into an obstacle cell, 1 m out of the field (docs/px4.md
section 8). ``LegGuard`` is fed the vehicle's position and the cells of the previous, current and
next items (PX4's MISSION_CURRENT comes once a second, so the next leg counts too) and answers
``LEFT`` once when the vehicle is more than ``margin_m`` outside all of them: the bridge then holds
at once and sends PX4 on to the item. It answers ``LEFT`` again only after the vehicle has been
back inside. Pure logic (docs/bridge.md, "Mission mode on PX4"; docs/px4_mission_mode.md).
"""

from __future__ import annotations

from collections.abc import Iterable

Cell = tuple[int, int]
INSIDE, OUTSIDE, LEFT = "inside", "outside", "left"


def outside_by(position: tuple[float, float], cells: Iterable[Cell], resolution: float,
               origin: tuple[float, float] = (0.0, 0.0)) -> float:
    """How far ``position`` (ENU) lies outside the union of the square ``cells`` (0 inside one);
    inf without cells."""
    best = float("inf")
    x, y = position
    for cx, cy in cells:
        x0, y0 = origin[0] + cx * resolution, origin[1] + cy * resolution
        dx = max(x0 - x, 0.0, x - (x0 + resolution))
        dy = max(y0 - y, 0.0, y - (y0 + resolution))
        best = min(best, max(dx, dy))
    return best


class LegGuard:
    def __init__(self, margin_m: float) -> None:
        self.margin_m = margin_m
        self.armed = True
        self.away_m = 0.0  # how far outside at the last update

    def update(self, position: tuple[float, float], cells: Iterable[Cell], resolution: float,
               origin: tuple[float, float] = (0.0, 0.0)) -> str:
        """``LEFT`` the first time the vehicle is beyond the margin, ``OUTSIDE`` while it stays
        beyond it (or is outside within the margin), ``INSIDE`` otherwise."""
        self.away_m = outside_by(position, cells, resolution, origin)
        if self.away_m <= 0.0:
            self.armed = True
            return INSIDE
        if self.away_m > self.margin_m and self.armed:
            self.armed = False
            return LEFT
        return OUTSIDE
