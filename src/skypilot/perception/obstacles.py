"""The coverage map's obstacles from radar evidence: a fine log-odds grid under the coverage
grid, and coverage cells promoted to obstacles when enough of them is confidently occupied.

Prior-map obstacles stay obstacles (a radar at 0.8 m sees a wall's face, not what is behind it)
unless ``allow_clearing_prior`` and the cell is seen to be free almost everywhere. A detected
cell is released only when no pixel of it is confidently occupied any more (hysteresis: one
noisy scan neither makes nor unmakes an obstacle). The cell the scan was taken from is never
promoted: the vehicle is in it, so it is not solid, whatever a bad pose says. Hits within
``face_margin_m`` of an obstacle already on the map are explained by it and do not count
towards a neighbour's promotion: with a few centimetres of pose error, a wall seen at a grazing
angle spills its hits a pixel into the free cell beside it.

Bad scans change nothing and are counted by reason (``rejected``): malformed fields, negative
ranges, angle fields that do not agree with the number of beams, no usable beam, a non-finite
or absurd pose.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap
from skypilot.localization.scan import Scan, ScanError
from skypilot.perception.occupancy import BeamSplit, LogOddsGrid, OccupancyConfig
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_int, check_number


class ScanRejected(RefusedInputError):
    """A scan that must not touch the map; ``reason`` is the counter it goes to."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


@dataclass(frozen=True)
class PromotionConfig:
    min_occupied_pixels: int = 3       # confidently occupied pixels that make a coverage cell an obstacle
    allow_clearing_prior: bool = False  # may strong free evidence lift a prior-map obstacle?
    clear_free_fraction: float = 0.8   # ... share of its pixels confidently free, none occupied
    max_pose_outside_m: float = 10.0   # a scan pose farther than this outside the map is absurd
    face_margin_m: float = 0.25        # hits this close to a known obstacle are its, not a new one's

    def validate(self) -> PromotionConfig:
        check_int("min_occupied_pixels", self.min_occupied_pixels, 1, 1_000_000)
        check_number("clear_free_fraction", self.clear_free_fraction, 0.0, 1.0, lo_open=True)
        check_number("max_pose_outside_m", self.max_pose_outside_m, 0.0, 1e6)
        check_number("face_margin_m", self.face_margin_m, 0.0, 1e3)
        return self


@dataclass(frozen=True)
class Detection:
    """A coverage cell that became (or stopped being) an obstacle, and where from."""

    cell: Cell
    scan: int                 # index of the scan that did it (1 = first integrated)
    pose: tuple[float, float]  # ENU metres of that scan
    distance_m: float         # from the pose to the cell centre
    stamp: float = 0.0        # seconds (the scan's stamp)
    cleared: bool = False     # True: the cell was released (or a prior obstacle lifted)


@dataclass(frozen=True)
class ScanUpdate:
    beams: BeamSplit
    new: tuple[Cell, ...] = ()      # cells that became obstacles with this scan
    released: tuple[Cell, ...] = ()  # cells that stopped being obstacles

    @property
    def changed(self) -> bool:
        return bool(self.new or self.released)


def scan_from_fields(ranges, angle_min: float, angle_max: float, angle_increment: float,
                     range_min: float, range_max: float) -> Scan:
    """A Scan from LaserScan's fields, refused (ScanRejected) when they do not agree: NaN or
    infinite geometry, a zero increment, ``angle_max`` not where ``angle_min`` + (n - 1)
    increments puts it, more than one turn, or negative ranges (a broken sensor, not a reading)."""
    try:
        scan = Scan(ranges=np.asarray(ranges, dtype=float), angle_min=angle_min, angle_increment=angle_increment,
                    range_min=range_min, range_max=range_max)
    except (ScanError, TypeError, ValueError) as exc:
        raise ScanRejected("malformed", f"malformed scan: {exc}") from None
    n = scan.ranges.size
    if not math.isfinite(angle_max):
        raise ScanRejected("malformed", f"malformed scan: angle_max is not finite: {angle_max}")
    if angle_increment == 0 and n > 1:
        raise ScanRejected("angles", "scan angle_increment is 0 for more than one beam")
    expected = angle_min + angle_increment * (n - 1)
    if abs(expected - angle_max) > 0.5 * abs(angle_increment) + 1e-4:
        raise ScanRejected("angles", f"scan angle fields disagree with its {n} beams: angle_min {angle_min:.4f} + "
                                     f"{n - 1} x {angle_increment:.5f} = {expected:.4f}, angle_max {angle_max:.4f}")
    if abs(angle_increment) * (n - 1) > 2 * math.pi + 1e-3:
        raise ScanRejected("angles", f"scan spans {abs(angle_increment) * (n - 1):.3f} rad: more than one turn")
    with np.errstate(invalid="ignore"):
        negative = int(np.sum(scan.ranges < 0))  # -inf is REP-117 "too close"; finite negatives are broken
    negative -= int(np.sum(scan.ranges == -np.inf))
    if negative:
        raise ScanRejected("negative", f"scan has {negative} negative range(s): a broken sensor")
    return scan


@dataclass
class ObstacleMapper:
    """Owns the prior map, the fine occupancy under it, and the coverage obstacles in force."""

    prior: GridMap
    occupancy_config: OccupancyConfig = field(default_factory=OccupancyConfig)
    promotion: PromotionConfig = field(default_factory=PromotionConfig)
    limits: SizeLimits = DEFAULT_LIMITS
    rejected: Counter = field(default_factory=Counter, init=False)
    detections: list[Detection] = field(default_factory=list, init=False)
    scans: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        self.promotion.validate()
        ratio = self.prior.resolution / self.occupancy_config.resolution_m
        self.k = int(round(ratio))
        if self.k < 1 or abs(ratio - self.k) > 1e-6:
            raise RefusedInputError(f"occupancy resolution {self.occupancy_config.resolution_m} m must divide the "
                                    f"coverage cells of {self.prior.resolution} m a whole number of times")
        g = self.prior
        self.occupancy = LogOddsGrid(g.width * self.k, g.height * self.k, g.origin, self.occupancy_config, self.limits)
        self._detected = np.zeros_like(g.obstacles)   # cells promoted from evidence
        self._lifted = np.zeros_like(g.obstacles)     # prior obstacles cleared by evidence
        self.grid = g
        self._explained = self._near_obstacles(g.obstacles)

    # -- the map in force ----------------------------------------------------------------------
    @property
    def detected(self) -> set[Cell]:
        ys, xs = np.nonzero(self._detected)
        return {(int(x), int(y)) for x, y in zip(xs, ys)}

    def obstacles(self) -> np.ndarray:
        return (self.prior.obstacles & ~self._lifted) | self._detected

    def _near_obstacles(self, obstacles: np.ndarray) -> np.ndarray:
        """Pixels outside the obstacle cells whose centre is within face_margin_m of one."""
        k = self.k
        mask = np.kron(obstacles.astype(np.uint8), np.ones((k, k), dtype=np.uint8)).astype(bool)
        if not mask.any():
            return np.zeros_like(mask)
        distance = ndimage.distance_transform_edt(~mask) * self.occupancy.resolution  # pixel centres
        return ~mask & (distance - 0.5 * self.occupancy.resolution < self.promotion.face_margin_m)

    def _per_cell(self, pixels: np.ndarray) -> np.ndarray:
        k, h, w = self.k, self.prior.height, self.prior.width
        return pixels.reshape(h, k, w, k).sum(axis=(1, 3))

    def cell_counts(self) -> tuple[np.ndarray, np.ndarray]:
        """Per coverage cell: confidently occupied and confidently free pixels."""
        return self._per_cell(self.occupancy.occupied()), self._per_cell(self.occupancy.free())

    # -- input ---------------------------------------------------------------------------------
    def check_pose(self, x: float, y: float, yaw: float) -> None:
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            raise ScanRejected("poses", f"scan pose is not finite: ({x}, {y}, {yaw})")
        g, m = self.prior, self.promotion.max_pose_outside_m
        x0, y0 = g.origin
        x1, y1 = x0 + g.width * g.resolution, y0 + g.height * g.resolution
        if not (x0 - m <= x <= x1 + m and y0 - m <= y <= y1 + m):
            raise ScanRejected("poses", f"scan pose ({x:.1f}, {y:.1f}) m is more than {m:g} m outside the map")

    def integrate(self, scan: Scan, x: float, y: float, yaw: float, stamp: float = 0.0) -> ScanUpdate:
        """Fold a scan in and re-derive the coverage obstacles; ScanRejected (counted, nothing
        changed) for an absurd pose or a scan with no usable beam."""
        try:
            self.check_pose(x, y, yaw)
            _angles, _length, _hit, split = self.occupancy.split(scan)
            if split.hits + split.no_returns == 0:
                raise ScanRejected("empty", f"none of the scan's {scan.ranges.size} beams is usable "
                                            "(NaN, -inf or under range_min)")
        except ScanRejected as exc:
            self.rejected[exc.reason] += 1
            raise
        self.occupancy.integrate(scan, x, y, yaw)
        self.scans += 1
        return self._promote(x, y, stamp, split)

    def reject(self, reason: str) -> None:
        """Count a scan refused before it got here (malformed fields, no pose for it)."""
        self.rejected[reason] += 1

    def _promote(self, x: float, y: float, stamp: float, split: BeamSplit) -> ScanUpdate:
        occupied = self.occupancy.occupied()
        occ, free = self._per_cell(occupied), self._per_cell(self.occupancy.free())
        unexplained = self._per_cell(occupied & ~self._explained)
        p = self.promotion
        prior = self.prior.obstacles
        here = self._cell_of(x, y)
        make = ~prior & ~self._detected & (unexplained >= p.min_occupied_pixels)
        release = self._detected & (occ == 0)
        if here is not None:
            make[here[1], here[0]] = False  # the vehicle is in it: not solid
        lift = np.zeros_like(prior)
        if p.allow_clearing_prior:
            lift = prior & ~self._lifted & (occ == 0) & (free >= p.clear_free_fraction * self.k * self.k)
        self._detected = (self._detected | make) & ~release
        self._lifted |= lift
        new = self._cells(make)
        gone = self._cells(release | lift)
        for cell in new:
            self.detections.append(self._event(cell, x, y, stamp, cleared=False))
        for cell in gone:
            self.detections.append(self._event(cell, x, y, stamp, cleared=True))
        if new or gone:
            self.grid = GridMap(obstacles=self.obstacles(), resolution=self.prior.resolution, origin=self.prior.origin)
            self._explained = self._near_obstacles(self.grid.obstacles)
        return ScanUpdate(beams=split, new=tuple(new), released=tuple(gone))

    def _event(self, cell: Cell, x: float, y: float, stamp: float, cleared: bool) -> Detection:
        cx, cy = self.prior.cell_center(cell)
        return Detection(cell=cell, scan=self.scans, pose=(float(x), float(y)),
                         distance_m=float(math.hypot(cx - x, cy - y)), stamp=float(stamp), cleared=cleared)

    def _cell_of(self, x: float, y: float) -> Cell | None:
        g = self.prior
        c = (math.floor((x - g.origin[0]) / g.resolution), math.floor((y - g.origin[1]) / g.resolution))
        return c if g.in_bounds(c) else None

    @staticmethod
    def _cells(mask: np.ndarray) -> list[Cell]:
        ys, xs = np.nonzero(mask)
        return [(int(x), int(y)) for x, y in zip(xs, ys)]
