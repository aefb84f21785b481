"""What the coverage mission executive observes and the pure functions it judges progress by.

A coverage map (:class:`CoverageSnapshot`), a vehicle state (:class:`VehicleSnapshot`, and
:func:`bridge_ended`), the cells a mission must cover and its :class:`Progress`; no ROS.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from skypilot.grid import Cell, GridMap
from skypilot.mission import MissionSpec, MissionSpecError

log = logging.getLogger("skypilot.executive")


@dataclass(frozen=True)
class CoverageSnapshot:
    """One CoverageMap: the map (obstacles as the mapper knows them), visits, where the vehicle is."""

    grid: GridMap
    visits: np.ndarray  # (height, width) visit counts
    current_cell: Cell | None
    duplicate_rate: float
    trajectory_length: int


@dataclass(frozen=True)
class VehicleSnapshot:
    """One VehicleState, read defensively (fields another engineer may add are not needed)."""

    connected: bool
    armed: bool
    mode: str
    holding: bool
    fresh: bool = True  # false: no VehicleState lately (the bridge is inactive, gone or blocked)
    plan_items: int | None = None  # items of the plan the bridge accepted (0: none yet); None: not reported
    bridge_state: str = ""  # the bridge's own state (flying, stalled, landing, ...); "" = not reported
    reason: str = ""        # the bridge's words for it (its health message or status)


# The bridge flies no more on its own: a stall (then its policy), a landing or a return it
# decided, a geofence breach (held, then landed), PX4 leaving OFFBOARD (a failsafe, a pilot or a
# GCS: held), a hold another client commanded. Its replan hold is not here: the flight goes on
# once a plan comes.
BRIDGE_ENDED_STATES = frozenset({"stalled", "landing", "returning", "breach", "failsafe", "holding"})
# ... of those, the ends another owns (its return, PX4's or a pilot's mode, an operator's hold):
# the executive commands nothing over them
BRIDGE_OWNED_ENDS = frozenset({"returning", "failsafe", "holding"})
# ... and those a bridge may still report from before the start (a plan refused on the ground
# holds; a breach or PX4's mode change at take-off): they count once it was seen flying
BRIDGE_PRESTART_HOLDS = frozenset({"breach", "failsafe", "holding"})
BRIDGE_FLYING_STATES = frozenset({"flying", "awaiting_plan", "replan_hold"})


def bridge_ended(v: VehicleSnapshot) -> str:
    """Why the bridge ended the flight by itself, in its own words ("" while it flies on)."""
    if v.bridge_state not in BRIDGE_ENDED_STATES:
        return ""
    return f"the bridge is {v.bridge_state}: {v.reason or 'no reason given'}"


@dataclass(frozen=True)
class Progress:
    coverage_rate: float  # of the required cells
    duplicate_rate: float
    cells_covered: int
    cells_required: int

    @property
    def cells_remaining(self) -> int:
        return self.cells_required - self.cells_covered

    @property
    def complete(self) -> bool:
        return self.cells_covered >= self.cells_required


def required_cells(grid: GridMap, start: Cell, spec: MissionSpec | None) -> frozenset[Cell]:
    """What the mission must cover: the free cells reachable from ``start`` without entering a
    no-fly cell, of those the ones the spec asks for (cover / focus; "skip" and "pass quickly"
    are not required). Recomputed from each map: an obstacle found in flight may wall cells in."""
    avoid = spec.avoid_cells() if spec is not None else frozenset()
    reach = grid.reachable_from(start, blocked=avoid)
    return spec.required_cells(reach) if spec is not None else frozenset(reach)


def required_mask(shape: tuple[int, int], required: frozenset[Cell]) -> np.ndarray:
    """``required`` as a (height, width) boolean mask (progress is counted at every poll)."""
    mask = np.zeros(shape, dtype=bool)
    if required:
        xs, ys = zip(*required, strict=True)
        mask[list(ys), list(xs)] = True
    return mask


def progress(snapshot: CoverageSnapshot, required: np.ndarray) -> Progress:
    """Coverage of the ``required`` mask's cells in ``snapshot`` (its DR is the mapper's)."""
    total = int(np.count_nonzero(required))
    covered = int(np.count_nonzero(snapshot.visits[required] > 0)) if total else 0
    return Progress(coverage_rate=covered / total if total else 1.0,
                    duplicate_rate=float(snapshot.duplicate_rate),
                    cells_covered=covered, cells_required=total)


def parse_spec(spec_json: str) -> MissionSpec | None:
    """The planner's understanding of the instruction (PathPlan.mission_spec_json), or None."""
    if not spec_json:
        return None
    try:
        return MissionSpec.from_json(spec_json, validate=False)
    except MissionSpecError as exc:
        log.warning("mission spec unreadable (%s): every reachable free cell is required", exc)
        return None

