"""A planar range scan, as sensor_msgs/LaserScan carries it, with REP-117 beam semantics."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from skypilot.errors import RefusedInputError

MAX_BEAMS = 100_000


class ScanError(RefusedInputError):
    """A scan that cannot be used at all (wrong shape, non-finite geometry)."""


@dataclass(frozen=True)
class Scan:
    """Ranges in metres; beam i points at ``angle_min + i * angle_increment`` (rad, CCW from the
    sensor's x axis). REP-117: -inf too close, NaN erroneous, +inf no return; values outside
    [range_min, range_max] are discarded."""

    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_min: float = 0.05
    range_max: float = 30.0

    def __post_init__(self) -> None:
        ranges = np.asarray(self.ranges, dtype=float)
        if ranges.ndim != 1 or ranges.size == 0:
            raise ScanError(f"a scan needs a 1-D array of ranges, got shape {ranges.shape}")
        if ranges.size > MAX_BEAMS:  # a radar has tens to thousands; the solver's work grows with them
            raise ScanError(f"a scan of {ranges.size} beams is over the limit of {MAX_BEAMS}")
        for name in ("angle_min", "angle_increment", "range_min", "range_max"):
            if not np.isfinite(getattr(self, name)):
                raise ScanError(f"scan {name} is not finite: {getattr(self, name)}")
        if not 0 <= self.range_min < self.range_max:
            raise ScanError(f"scan range_min {self.range_min} must be in [0, range_max {self.range_max})")
        object.__setattr__(self, "ranges", ranges)

    @property
    def angles(self) -> np.ndarray:
        return self.angle_min + self.angle_increment * np.arange(self.ranges.size)

    def valid_mask(self) -> np.ndarray:
        """Beams with a real return: finite and inside [range_min, range_max)."""
        r = self.ranges
        with np.errstate(invalid="ignore"):
            return np.isfinite(r) & (r >= self.range_min) & (r < self.range_max)

    def endpoints(self, yaw: float) -> np.ndarray:
        """Valid beam endpoints in a frame at the sensor, rotated by ``yaw`` (N x 2, metres)."""
        mask = self.valid_mask()
        a = self.angles[mask] + yaw
        r = self.ranges[mask]
        return np.column_stack((r * np.cos(a), r * np.sin(a)))
