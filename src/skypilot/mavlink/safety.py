"""Safety the bridge enforces whatever the planner sends: geofence, altitude band, speed limit,
whole-plan validation, and the breach reaction (hold at once, land if it persists).

A plan is checked completely before anything is sent, and rejected whole on any violation,
with one message per problem (the planner's feedback text, "cell (12, 3) is outside ...").

Offboard plans are flown from the centre of the vehicle's own cell (re-anchoring, see
``anchor_legs``) and only when they start at or next to it (``reanchor_check``): with 4-connected
steps after that, every commanded leg stays inside one free cell or two 4-adjacent free cells
(a rectangle), whatever cell the planner thought the vehicle was in.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

from ..validation import DEFAULT_LIMITS, ValidationError, check_int, check_number, check_resolution

Cell = tuple[int, int]

# The sim flies accelerated tests at up to 100 m/s; no multirotor PX4 flies does.
MAX_SPEED_LIMIT_M_S = 100.0


@dataclass(frozen=True)
class SafetyLimits:
    field_width: int = 10             # cells
    field_height: int = 10
    resolution: float = 2.0           # metres per cell
    origin: tuple[float, float] = (0.0, 0.0)  # ENU of cell (0,0)'s SW corner
    plan_margin_m: float = 0.5        # a planned point must lie this far inside the field
    breach_margin_m: float = 1.0      # flying this far outside the field is a breach
    min_altitude_m: float = 0.5
    max_altitude_m: float = 3.0
    max_speed_m_s: float = 1.0
    max_plan_cells: int = 500
    max_plan_points: int = 2000       # dense waypoint plans (sub-cell sweeps) may have more
    land_after_breach_s: float = 5.0

    def validate(self) -> None:
        """Every limit finite and in range (ValidationError naming it): a NaN speed limit
        would stream NaN setpoints, an infinite one would remove the limit."""
        side = DEFAULT_LIMITS.max_cells_per_side
        check_int("field_width", self.field_width, 1, side)
        check_int("field_height", self.field_height, 1, side)
        check_resolution(self.resolution)
        if not (isinstance(self.origin, (tuple, list)) and len(self.origin) == 2):
            raise ValidationError(f"origin must be (x, y) metres, got {self.origin!r}")
        check_number("grid_origin_x", self.origin[0], -1e6, 1e6)
        check_number("grid_origin_y", self.origin[1], -1e6, 1e6)
        check_number("plan_margin_m", self.plan_margin_m, 0.0, 100.0)
        check_number("breach_margin_m", self.breach_margin_m, 0.0, 1000.0)
        check_number("min_altitude_m", self.min_altitude_m, 0.0, 120.0, lo_open=True)
        check_number("max_altitude_m", self.max_altitude_m, 0.0, 120.0, lo_open=True)
        if not self.min_altitude_m < self.max_altitude_m:
            raise ValidationError(f"min_altitude_m ({self.min_altitude_m:g}) must be below "
                                  f"max_altitude_m ({self.max_altitude_m:g})")
        check_number("max_speed_m_s", self.max_speed_m_s, 0.0, MAX_SPEED_LIMIT_M_S, lo_open=True)
        check_int("max_plan_cells", self.max_plan_cells, 1, DEFAULT_LIMITS.max_cells)
        check_int("max_plan_points", self.max_plan_points, 1, 100_000)
        check_number("land_after_breach_s", self.land_after_breach_s, 0.0, 600.0)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the field in ENU metres."""
        x0, y0 = self.origin
        return x0, y0, x0 + self.field_width * self.resolution, y0 + self.field_height * self.resolution


@dataclass(frozen=True)
class PlanCheck:
    ok: bool
    problems: tuple[str, ...] = ()

    @property
    def message(self) -> str:
        return "plan accepted" if self.ok else "plan rejected: " + "; ".join(self.problems)


def inside(limits: SafetyLimits, x: float, y: float, margin: float) -> bool:
    """Inside the field shrunk by ``margin`` (negative margin = grown)."""
    xmin, ymin, xmax, ymax = limits.bounds
    return xmin + margin <= x <= xmax - margin and ymin + margin <= y <= ymax - margin


def check_points(limits: SafetyLimits, points: Sequence[tuple[float, float]],
                 altitude_m: float, max_problems: int = 10,
                 max_step_m: float | None = None) -> PlanCheck:
    """Whole-plan check of ENU points: count, altitude, every point inside the geofence and,
    with ``max_step_m``, no step between consecutive points longer than that."""
    problems: list[str] = []
    if not points:
        problems.append("plan is empty")
    if len(points) > limits.max_plan_points:
        problems.append(f"plan has {len(points)} points, more than {limits.max_plan_points}")
    if not math.isfinite(altitude_m) or not limits.min_altitude_m <= altitude_m <= limits.max_altitude_m:
        problems.append(f"altitude {altitude_m} m outside [{limits.min_altitude_m}, "
                        f"{limits.max_altitude_m}] m")
    xmin, ymin, xmax, ymax = limits.bounds
    for i, (x, y) in enumerate(points):
        if not (math.isfinite(x) and math.isfinite(y)):
            problems.append(f"point {i} is not a number")
        elif not inside(limits, x, y, limits.plan_margin_m):
            problems.append(f"point {i} ({x:.2f}, {y:.2f}) m is outside the geofence "
                            f"(field {xmin:g}..{xmax:g} x {ymin:g}..{ymax:g} m, "
                            f"margin {limits.plan_margin_m:g} m)")
        if max_step_m is not None and i > 0 and math.isfinite(x) and math.isfinite(y):
            px, py = points[i - 1]
            step = math.hypot(x - px, y - py)
            if step > max_step_m:
                problems.append(f"jump of {step:.2f} m from point {i - 1} to point {i} "
                                f"(more than {max_step_m:.2f} m)")
        if len(problems) >= max_problems:
            break
    return PlanCheck(not problems, tuple(problems))


def check_cells(limits: SafetyLimits, cells: Sequence[tuple[int, int]],
                altitude_m: float, max_problems: int = 10) -> PlanCheck:
    """Whole-plan check of a cell path: count, altitude, every cell inside the geofence,
    4-connected steps (no jump of more than one cell). Steps are numbered as the planner's
    validator numbers them (``skypilot.coverage.validate_plan``): step 1 goes from the start,
    here the vehicle's cell (``reanchor_check``), to ``cells[0]``, so ``cells[i - 1] ->
    cells[i]`` is step ``i + 1``. A repeated cell is allowed (it flies nowhere)."""
    from .frames import cell_to_enu
    problems: list[str] = []
    bad_cells: list[str] = []
    for i, c in enumerate(cells):
        if not (isinstance(c[0], int) and isinstance(c[1], int)):
            problems.append(f"cell {i} {c!r} is not an integer pair")
            continue
        x, y = cell_to_enu((c[0], c[1]), limits.resolution, limits.origin)
        if not inside(limits, x, y, limits.plan_margin_m):
            bad_cells.append(f"({c[0]}, {c[1]})")
        if i > 0:
            px, py = cells[i - 1]
            if abs(c[0] - px) + abs(c[1] - py) > 1:
                # a diagonal or longer leg could clip an obstacle's corner: moves are 4-neighbours
                problems.append(f"step {i + 1} jumps from ({px}, {py}) to ({c[0]}, {c[1]})")
    if bad_cells:
        xmin, ymin, xmax, ymax = limits.bounds
        problems.insert(0, f"cell {', '.join(bad_cells[:max_problems])}"
                        f"{' ...' if len(bad_cells) > max_problems else ''} outside the geofence "
                        f"(field {limits.field_width}x{limits.field_height} cells, "
                        f"{xmin:g}..{xmax:g} x {ymin:g}..{ymax:g} m, margin {limits.plan_margin_m:g} m)")
    if not cells:
        problems.append("plan is empty")
    if len(cells) > limits.max_plan_cells:
        problems.append(f"plan has {len(cells)} cells, more than {limits.max_plan_cells}")
    if not math.isfinite(altitude_m) or not limits.min_altitude_m <= altitude_m <= limits.max_altitude_m:
        problems.append(f"altitude {altitude_m} m outside [{limits.min_altitude_m}, "
                        f"{limits.max_altitude_m}] m")
    return PlanCheck(not problems, tuple(problems[:max_problems]))


def vehicle_cell(limits: SafetyLimits, x: float, y: float, edge_tol_m: float = 0.01) -> Cell | None:
    """The field cell the vehicle is in at ENU ``(x, y)``, or None when it is outside the field
    (more than ``edge_tol_m`` beyond an edge: there is no cell to re-anchor to). A point on a
    border belongs to the cell east / north of it; one on the field's own edge to the edge cell."""
    if not (math.isfinite(x) and math.isfinite(y)) or not inside(limits, x, y, -edge_tol_m):
        return None
    cx = math.floor((x - limits.origin[0]) / limits.resolution)
    cy = math.floor((y - limits.origin[1]) / limits.resolution)
    return min(max(cx, 0), limits.field_width - 1), min(max(cy, 0), limits.field_height - 1)


def reanchor_check(plan_cells: Sequence[Cell], vehicle: Cell) -> str | None:
    """Why a plan cannot be flown from the centre of the vehicle's cell, or None.

    The bridge first goes back to that centre (``anchor_legs``), so the plan's first leg is
    axis-aligned exactly when its first cell is the vehicle's cell or a 4-neighbour of it. A
    plan computed from a cell the vehicle has already left (localization lag) may start
    diagonally or further away: flown as is, that leg could clip an obstacle's corner."""
    if not plan_cells:
        return "plan is empty"
    first = plan_cells[0]
    if abs(first[0] - vehicle[0]) + abs(first[1] - vehicle[1]) > 1:
        return (f"plan starts at ({first[0]}, {first[1]}), not at or next to the vehicle's "
                f"cell ({vehicle[0]}, {vehicle[1]})")
    return None


def anchor_legs(start: tuple[float, float], centre: tuple[float, float],
                min_leg_m: float = 1e-3) -> list[tuple[float, float]]:
    """Axis-aligned way points from ``start`` to the ``centre`` of the cell both lie in, ending
    on the centre: the smaller offset first (the cross-track correction on a leg), then the
    larger. Both legs stay inside the bounding box of the two points, so inside the cell. The
    corner is left out when a leg to or from it would be shorter than ``min_leg_m``."""
    (sx, sy), (cx, cy) = start, centre
    corner = (cx, sy) if abs(cx - sx) <= abs(cy - sy) else (sx, cy)
    if math.dist(start, corner) >= min_leg_m and math.dist(corner, centre) >= min_leg_m:
        return [corner, centre]
    return [centre]


def limit_step(current: tuple[float, float, float], target: tuple[float, float, float],
               max_step: float) -> tuple[float, float, float]:
    """Move ``current`` toward ``target`` by at most ``max_step`` metres (the speed limit
    applied to streamed setpoints: v_max * dt per tick)."""
    d = [t - c for c, t in zip(current, target)]
    dist = math.sqrt(sum(v * v for v in d))
    if dist <= max_step or dist == 0.0:
        return target
    k = max_step / dist
    return tuple(c + v * k for c, v in zip(current, d))  # type: ignore[return-value]


class BreachMonitor:
    """Feed it positions; it says when to hold (breach started) and when to land (breach has
    lasted ``land_after_breach_s``). Altitude above max, or outside field + breach margin."""

    def __init__(self, limits: SafetyLimits) -> None:
        self.limits = limits
        self.breach_since: float | None = None
        self.reason = ""
        self._landed_ordered = False

    def update(self, x: float, y: float, z: float, now: float | None = None) -> str | None:
        """Returns "hold", "land" or None (nothing new to do)."""
        now = time.monotonic() if now is None else now
        reason = ""
        if not inside(self.limits, x, y, -self.limits.breach_margin_m):
            reason = f"position ({x:.1f}, {y:.1f}) m outside the field + {self.limits.breach_margin_m:g} m"
        elif z > self.limits.max_altitude_m:
            reason = f"altitude {z:.1f} m above {self.limits.max_altitude_m:g} m"
        if not reason:
            self.breach_since, self.reason, self._landed_ordered = None, "", False
            return None
        self.reason = reason
        if self.breach_since is None:
            self.breach_since = now
            return "hold"
        if not self._landed_ordered and now - self.breach_since > self.limits.land_after_breach_s:
            self._landed_ordered = True
            return "land"
        return None
