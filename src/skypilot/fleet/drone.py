"""One drone of a fleet as the fleet planner sees it: where it is, how fast it flies, how long it may still fly."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from skypilot.errors import RefusedInputError
from skypilot.grid import Cell


class FleetError(RefusedInputError):
    """A fleet request that cannot be planned as given (one line naming the drone and the field)."""


@dataclass(frozen=True)
class Drone:
    """``start`` is the cell the drone is in now; ``speed_m_s`` its cruise speed over the cells;
    ``endurance_s`` the flight time it has left (inf: not limiting); ``layer`` an altitude layer
    the operator configured for it (None: the fleet shares one altitude, so the schedule must
    keep drones out of each other's cells)."""

    name: str
    start: Cell
    speed_m_s: float = 5.0
    endurance_s: float = math.inf
    layer: int | None = None

    def __post_init__(self) -> None:
        if not self.name or not isinstance(self.name, str):
            raise FleetError(f"drone name must be a non-empty string, got {self.name!r}")
        if not (isinstance(self.speed_m_s, (int, float)) and math.isfinite(self.speed_m_s) and self.speed_m_s > 0):
            raise FleetError(f"drone {self.name}: speed_m_s must be a positive number, got {self.speed_m_s!r}")
        if not (isinstance(self.endurance_s, (int, float)) and self.endurance_s > 0):
            raise FleetError(f"drone {self.name}: endurance_s must be positive (inf: not limiting), got {self.endurance_s!r}")
        object.__setattr__(self, "start", (int(self.start[0]), int(self.start[1])))

    def seconds(self, length_cells: float, resolution_m: float) -> float:
        """Flight time of a path ``length_cells`` cell sides long on cells ``resolution_m`` wide."""
        return length_cells * resolution_m / self.speed_m_s


def check_fleet(drones: list[Drone], grid_free: Callable[[Cell], bool]) -> None:
    """Refuse an empty fleet, repeated names and starts off the free cells, one line each."""
    check_names([d.name for d in drones])
    for d in drones:
        if not grid_free(d.start):
            raise FleetError(f"drone {d.name}: start {d.start} is not a free cell of the field")


def check_names(names: list[str]) -> None:
    """Refuse an empty fleet or a repeated drone name, one line."""
    if not names:
        raise FleetError("a fleet needs at least one drone")
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise FleetError(f"drone names must be unique: {dup[0]!r} appears more than once")
