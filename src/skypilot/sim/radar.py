"""A ray-cast 2-D radar over a GridMap: the N-beam range vector d of the paper.

Exact grid traversal (Amanatides & Woo) per beam, so a range is the distance to the first
obstacle face it crosses; beams that leave the field or exceed ``range_max`` return +inf
(REP-117 "no return"). Noise and dropouts are optional, seeded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from skypilot.grid import GridMap
from skypilot.localization.scan import Scan


@dataclass(frozen=True)
class RadarModel:
    beams: int = 72
    fov_rad: float = 2 * math.pi
    range_min: float = 0.1
    range_max: float = 20.0
    noise_std_m: float = 0.0
    dropout: float = 0.0           # probability a beam returns NaN

    @property
    def angle_increment(self) -> float:
        full = math.isclose(self.fov_rad, 2 * math.pi)
        return self.fov_rad / (self.beams if full else max(1, self.beams - 1))

    @property
    def angle_min(self) -> float:
        return -math.pi if math.isclose(self.fov_rad, 2 * math.pi) else -self.fov_rad / 2


def cast_ray(grid: GridMap, x: float, y: float, angle: float, range_max: float) -> float:
    """Distance from (x, y) along ``angle`` to the first obstacle face, +inf if none in range."""
    res = grid.resolution
    gx, gy = (x - grid.origin[0]) / res, (y - grid.origin[1]) / res  # grid units
    dx, dy = math.cos(angle), math.sin(angle)
    cx, cy = math.floor(gx), math.floor(gy)
    step_x, step_y = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
    inf = math.inf
    t_dx = abs(1 / dx) if dx else inf
    t_dy = abs(1 / dy) if dy else inf
    t_x = ((cx + 1 - gx) if dx > 0 else (gx - cx)) * t_dx if dx else inf
    t_y = ((cy + 1 - gy) if dy > 0 else (gy - cy)) * t_dy if dy else inf
    t = 0.0
    limit = range_max / res
    while t <= limit:
        if 0 <= cx < grid.width and 0 <= cy < grid.height:
            if grid.obstacles[cy, cx]:
                return t * res
        elif (cx < 0 and dx <= 0) or (cx >= grid.width and dx >= 0) or (cy < 0 and dy <= 0) or (cy >= grid.height and dy >= 0):
            return inf  # left the field for good: nothing out there
        if t_x < t_y:
            t, t_x, cx = t_x, t_x + t_dx, cx + step_x
        else:
            t, t_y, cy = t_y, t_y + t_dy, cy + step_y
    return inf


def simulate_scan(grid: GridMap, x: float, y: float, yaw: float, model: RadarModel | None = None,
                  rng: np.random.Generator | None = None) -> Scan:
    """A scan taken at (x, y) with heading ``yaw`` (rad, ENU); beam angles are body-relative."""
    m = model or RadarModel()
    angles = m.angle_min + m.angle_increment * np.arange(m.beams)
    ranges = np.array([cast_ray(grid, x, y, yaw + a, m.range_max) for a in angles])
    if rng is not None and m.noise_std_m > 0:
        ranges = ranges + rng.normal(0.0, m.noise_std_m, size=ranges.shape)
    if rng is not None and m.dropout > 0:
        ranges[rng.random(ranges.shape) < m.dropout] = np.nan
    cell = (math.floor((x - grid.origin[0]) / grid.resolution), math.floor((y - grid.origin[1]) / grid.resolution))
    if grid.in_bounds(cell) and not grid.is_free(cell):
        ranges[:] = -np.inf  # inside an obstacle: everything too close
    return Scan(ranges=ranges, angle_min=m.angle_min, angle_increment=m.angle_increment,
                range_min=m.range_min, range_max=m.range_max)
