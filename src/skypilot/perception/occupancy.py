"""Log-odds occupancy grid from range scans (classic occupancy-grid mapping, Thrun, Burgard and
Fox, Probabilistic Robotics ch. 9), ray casting vectorised in numpy.

Each valid beam lowers the log-odds of the pixels it crossed (free space) and raises the pixel it
ended in (a hit); each pixel moves at most once per scan per kind however many beams touch it
(as Nav2's obstacle layer clears and marks once per observation), a hit wins over a crossing in
the same scan, and values are clamped so that old evidence can be overturned.

Beams follow REP-117: NaN is an erroneous reading (dropped), -inf an object closer than
``range_min`` (dropped: where it is is unknown), +inf and any reading at or past ``range_max``
"no return" (free space out to ``range_max`` when ``no_return_clears``, never a hit), finite
readings under ``range_min`` dropped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from skypilot.errors import RefusedInputError
from skypilot.localization.scan import Scan
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_memory, check_number, check_origin

BYTES_PER_PIXEL = 4  # float32 log-odds


def logit(p: float) -> float:
    return math.log(p / (1.0 - p))


@dataclass(frozen=True)
class OccupancyConfig:
    """The inverse sensor model and its thresholds (probabilities as in map_server YAML)."""

    resolution_m: float = 0.25   # pixel side; finer than the 2 m coverage cells
    p_hit: float = 0.7           # P(occupied | beam ended here)
    p_miss: float = 0.4          # P(occupied | beam crossed)
    p_min: float = 0.12          # clamping: evidence never saturates, a changed world shows
    p_max: float = 0.97
    occupied_thresh: float = 0.65  # P above: confidently occupied (map_server's default)
    free_thresh: float = 0.35      # P below: confidently free
    hit_depth_m: float | None = None  # the hit is binned this far past the endpoint (None: half a pixel)
    free_margin_m: float | None = None  # free space stops this short of the endpoint (None: half a pixel)
    no_return_clears: bool = True  # +inf / max-range beams clear out to range_max (REP-117 "no return")
    max_usable_range_m: float | None = None  # longer readings only clear up to here (gmapping's maxUrange): far hits are loose
    # Bilinear hit splatting: a hit's weight is shared among the 4 pixels round its sub-pixel
    # position (at most one full hit per pixel per scan), so that a wall on a pixel border is not
    # binned to either side at the noise's whim. Off: the whole hit goes to the pixel it is in.
    hit_splat: bool = False

    def validate(self) -> OccupancyConfig:
        check_number("resolution_m", self.resolution_m, 1e-3, 100.0)
        for name in ("p_hit", "p_miss", "p_min", "p_max", "occupied_thresh", "free_thresh"):
            check_number(name, getattr(self, name), 0.0, 1.0, lo_open=True, hi_open=True)
        if not (self.p_min < self.free_thresh < 0.5 < self.occupied_thresh < self.p_max):
            raise RefusedInputError("need p_min < free_thresh < 0.5 < occupied_thresh < p_max, got "
                                    f"{self.p_min}, {self.free_thresh}, {self.occupied_thresh}, {self.p_max}")
        if not (self.p_miss < 0.5 < self.p_hit):
            raise RefusedInputError(f"need p_miss < 0.5 < p_hit, got p_miss {self.p_miss}, p_hit {self.p_hit}")
        if self.max_usable_range_m is not None:
            check_number("max_usable_range_m", self.max_usable_range_m, 0.0, 1e4, lo_open=True)
        for name in ("hit_depth_m", "free_margin_m"):
            if getattr(self, name) is not None:
                check_number(name, getattr(self, name), 0.0, 100.0)
        return self

    @property
    def hit_depth(self) -> float:
        return 0.5 * self.resolution_m if self.hit_depth_m is None else self.hit_depth_m

    @property
    def free_margin(self) -> float:
        return 0.5 * self.resolution_m if self.free_margin_m is None else self.free_margin_m


@dataclass(frozen=True)
class BeamSplit:
    """What a scan's beams are, REP-117-wise: how many hit, cleared only, or were dropped."""

    hits: int
    no_returns: int
    dropped: int


class LogOddsGrid:
    """A log-odds raster, ``values[row, col]`` with row 0 at the south edge, origin the ENU
    metres of its south-west corner (the OccupancyGrid convention)."""

    def __init__(self, width: int, height: int, origin: tuple[float, float], config: OccupancyConfig | None = None,
                 limits: SizeLimits = DEFAULT_LIMITS) -> None:
        self.config = (config or OccupancyConfig()).validate()
        if not (isinstance(width, int) and isinstance(height, int) and width > 0 and height > 0):
            raise RefusedInputError(f"an occupancy grid needs a positive integer size, got {width} x {height}")
        check_memory(f"a {width} x {height} occupancy grid", float(width) * height * BYTES_PER_PIXEL, limits)
        self.origin = check_origin("occupancy origin", origin)
        self.resolution = float(self.config.resolution_m)
        self.values = np.zeros((height, width), dtype=np.float32)
        c = self.config
        self._l_hit, self._l_miss = np.float32(logit(c.p_hit)), np.float32(logit(c.p_miss))
        self._l_min, self._l_max = np.float32(logit(c.p_min)), np.float32(logit(c.p_max))
        self._l_occ, self._l_free = logit(c.occupied_thresh), logit(c.free_thresh)
        self.scans = 0

    @classmethod
    def covering(cls, x0: float, y0: float, x1: float, y1: float, config: OccupancyConfig | None = None,
                 limits: SizeLimits = DEFAULT_LIMITS) -> LogOddsGrid:
        """A grid whose pixels tile the ENU box [x0, x1] x [y0, y1] (its SW corner at (x0, y0))."""
        cfg = config or OccupancyConfig()
        res = check_number("resolution_m", cfg.resolution_m, 1e-3, 100.0)
        if not (x1 > x0 and y1 > y0):
            raise RefusedInputError(f"empty box [{x0}, {x1}] x [{y0}, {y1}]")
        return cls(int(math.ceil((x1 - x0) / res - 1e-9)), int(math.ceil((y1 - y0) / res - 1e-9)), (x0, y0), cfg, limits)

    @property
    def width(self) -> int:
        return int(self.values.shape[1])

    @property
    def height(self) -> int:
        return int(self.values.shape[0])

    def occupied(self) -> np.ndarray:
        """Pixels confidently occupied (P > occupied_thresh)."""
        return self.values > self._l_occ

    def free(self) -> np.ndarray:
        """Pixels confidently free (P < free_thresh)."""
        return self.values < self._l_free

    def probability(self) -> np.ndarray:
        return 1.0 / (1.0 + np.exp(-self.values.astype(np.float64)))

    def to_percent(self) -> np.ndarray:
        """nav_msgs/OccupancyGrid data: 0-100, -1 where no beam has told anything yet."""
        out = np.rint(100.0 * self.probability()).astype(np.int8)
        out[self.values == 0] = -1
        return out

    def split(self, scan: Scan) -> tuple[np.ndarray, np.ndarray, np.ndarray, BeamSplit]:
        """Beam angles (sensor frame), free-space lengths and hit flags of the usable beams."""
        r = scan.ranges
        usable = scan.range_max if self.config.max_usable_range_m is None else min(scan.range_max, self.config.max_usable_range_m)
        with np.errstate(invalid="ignore"):
            hit = np.isfinite(r) & (r >= scan.range_min) & (r < usable)
            no_return = (r == np.inf) | (np.isfinite(r) & (r >= usable))
        if not self.config.no_return_clears:
            no_return = (np.isfinite(r) & (r >= usable) & (r < scan.range_max))  # a far return still says "free up to it"
        use = hit | no_return
        length = np.where(hit, r, usable)[use]
        info = BeamSplit(hits=int(hit.sum()), no_returns=int(no_return.sum()), dropped=int(r.size - use.sum()))
        return scan.angles[use], length, hit[use], info

    def integrate(self, scan: Scan, x: float, y: float, yaw: float) -> BeamSplit:
        """Fold one scan taken at (x, y) with heading ``yaw`` (ENU, rad) into the grid."""
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(yaw)):
            raise RefusedInputError(f"scan pose must be finite, got ({x}, {y}, {yaw})")
        angles, length, hit, info = self.split(scan)
        self.scans += 1
        if angles.size == 0:
            return info
        a = angles + yaw
        dx, dy = np.cos(a), np.sin(a)
        flat = self.values.reshape(-1)
        if self.config.hit_splat:
            hit_idx, mass = self._splat(x, y, dx[hit], dy[hit], length[hit])
        else:
            hit_idx, mass = self._hit_pixels(x, y, dx[hit], dy[hit], length[hit]), np.float32(1.0)
        before = flat[hit_idx]  # a hit wins over any crossing of the same scan
        free_len = np.where(hit, length - self.config.free_margin, length)
        free_len = np.minimum(free_len, self._exit_distance(x, y, dx, dy))
        free_idx = self._free_pixels(x, y, dx, dy, free_len)
        if free_idx.size:
            flat[free_idx] = np.maximum(flat[free_idx] + self._l_miss, self._l_min)
        if hit_idx.size:
            flat[hit_idx] = np.minimum(before + self._l_hit * mass, self._l_max)
        return info

    # -- ray casting ---------------------------------------------------------------------------
    def _pixel_index(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        col = np.floor((px - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((py - self.origin[1]) / self.resolution).astype(np.int64)
        inside = (col >= 0) & (col < self.width) & (row >= 0) & (row < self.height)
        return (row * self.width + col)[inside]

    def _hit_pixels(self, x: float, y: float, dx: np.ndarray, dy: np.ndarray, r: np.ndarray) -> np.ndarray:
        d = r + self.config.hit_depth
        return self._pixel_index(x + d * dx, y + d * dy)

    def _splat(self, x: float, y: float, dx: np.ndarray, dy: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixels round each hit and their share of it (bilinear in the hit's sub-pixel position,
        summed over the scan's hits and capped at one hit a pixel)."""
        d = r + self.config.hit_depth
        px = (x + d * dx - self.origin[0]) / self.resolution - 0.5  # in pixel-centre units
        py = (y + d * dy - self.origin[1]) / self.resolution - 0.5
        c0, r0 = np.floor(px).astype(np.int64), np.floor(py).astype(np.int64)
        fx, fy = px - c0, py - r0
        cols = np.concatenate((c0, c0 + 1, c0, c0 + 1))
        rows = np.concatenate((r0, r0, r0 + 1, r0 + 1))
        weight = np.concatenate(((1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy))
        inside = (cols >= 0) & (cols < self.width) & (rows >= 0) & (rows < self.height) & (weight > 0)
        idx, inverse = np.unique((rows * self.width + cols)[inside], return_inverse=True)
        mass = np.minimum(np.bincount(inverse, weights=weight[inside]), 1.0).astype(np.float32)
        return idx, mass

    def _exit_distance(self, x: float, y: float, dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """How far each ray runs before it leaves the raster (slab method; 0 if it never enters)."""
        x0, y0 = self.origin
        x1, y1 = x0 + self.width * self.resolution, y0 + self.height * self.resolution
        with np.errstate(divide="ignore", invalid="ignore"):
            tx = np.where(dx > 0, (x1 - x) / dx, np.where(dx < 0, (x0 - x) / dx, np.inf))
            ty = np.where(dy > 0, (y1 - y) / dy, np.where(dy < 0, (y0 - y) / dy, np.inf))
        return np.maximum(np.minimum(tx, ty), 0.0)

    def _free_pixels(self, x: float, y: float, dx: np.ndarray, dy: np.ndarray, length: np.ndarray) -> np.ndarray:
        """Pixels the rays cross: samples every half pixel along each ray (all rays at once, one
        (beams x samples) array). A sample step of half a pixel visits every pixel a ray crosses
        except corners it clips by less than that, which free space can afford to miss."""
        step = 0.5 * self.resolution
        longest = float(length.max(initial=0.0))
        if longest <= 0:
            return np.empty(0, dtype=np.int64)
        t = np.arange(0.0, longest, step, dtype=np.float64)
        keep = t[None, :] < length[:, None]
        tt = np.broadcast_to(t, keep.shape)[keep]
        beam = np.broadcast_to(np.arange(length.size)[:, None], keep.shape)[keep]
        return self._pixel_index(x + tt * dx[beam], y + tt * dy[beam])
