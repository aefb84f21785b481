"""Signed-distance field g(.) of an occupancy grid, bilinear so that it has a gradient.

Positive in free space, negative inside obstacles, zero on obstacle faces, in metres. The
coverage grid is coarse (2 m cells), so the field is computed on a finer raster where each
map cell becomes ``upsample`` x ``upsample`` pixels; obstacle faces then sit on cell edges.
Outside the map is free space (an open field has no walls) for ``margin_m`` metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from skypilot.errors import RefusedInputError
from skypilot.grid import GridMap
from skypilot.validation import DEFAULT_LIMITS, SizeLimits, check_int, check_memory, check_number, check_resolution

SDF_BYTES_PER_PIXEL = 48


@dataclass(frozen=True)
class SignedDistanceField:
    values: np.ndarray        # (rows, cols) metres, row 0 at the south edge of the raster
    pixel_m: float            # raster pitch
    origin: tuple[float, float]  # ENU metres of the raster's south-west corner
    truncate_m: float | None = None
    _grad: tuple[np.ndarray, np.ndarray] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        gy, gx = np.gradient(self.values, self.pixel_m)
        object.__setattr__(self, "_grad", (gx, gy))

    @classmethod
    def from_grid(cls, grid: GridMap, upsample: int | None = None, margin_m: float = 4.0,
                  truncate_m: float | None = None, surface: str = "faces",
                  limits: SizeLimits = DEFAULT_LIMITS) -> SignedDistanceField:
        """``upsample`` defaults to a raster of about 0.1 m (at least 1 pixel per cell).

        ``surface="faces"``: zero on obstacle faces (block maps: the coverage grid).
        ``surface="centres"``: zero at occupied pixel centres, never negative (maps drawn from
        scan endpoints, whose walls are one pixel thick, as AMCL's likelihood field treats them)."""
        if surface not in ("faces", "centres"):
            raise RefusedInputError(f"surface must be 'faces' or 'centres', got {surface!r}")
        if not grid.obstacles.any():
            raise RefusedInputError("the map has no obstacles: a range scan cannot fix a position on it")
        check_resolution(grid.resolution, limits, name="map resolution")
        check_number("margin_m", margin_m, 0.0, 1e4)
        up = upsample if upsample is not None else max(1, int(round(grid.resolution / 0.1)))
        check_int("upsample", up, 1, 10_000)
        pixel = grid.resolution / up
        pad = int(np.ceil(margin_m / pixel))
        # The raster, its two distance transforms, the field and its gradient: ~48 bytes a pixel.
        rows, cols = grid.height * up + 2 * pad, grid.width * up + 2 * pad
        check_memory(f"the distance field of a {grid.width} x {grid.height} map at {grid.resolution:g} m "
                     f"({cols} x {rows} pixels of {pixel:g} m)", SDF_BYTES_PER_PIXEL * float(rows) * cols, limits)
        mask = np.kron(grid.obstacles.astype(np.uint8), np.ones((up, up), dtype=np.uint8)).astype(bool)
        mask = np.pad(mask, pad, constant_values=False)
        outside = ndimage.distance_transform_edt(~mask) * pixel
        inside = ndimage.distance_transform_edt(mask) * pixel
        # EDT measures pixel centre to pixel centre; half a pixel puts zero on the face.
        if surface == "centres":
            values = outside
        else:
            values = np.where(mask, -(inside - 0.5 * pixel), outside - 0.5 * pixel)
        if truncate_m is not None:
            values = np.clip(values, -truncate_m, truncate_m)
        origin = (grid.origin[0] - pad * pixel, grid.origin[1] - pad * pixel)
        return cls(values=values, pixel_m=pixel, origin=origin, truncate_m=truncate_m)

    def _pixel_coords(self, points: np.ndarray) -> np.ndarray:
        # Value i is sampled at the centre of pixel i, hence the half-pixel shift.
        cols = (points[:, 0] - self.origin[0]) / self.pixel_m - 0.5
        rows = (points[:, 1] - self.origin[1]) / self.pixel_m - 0.5
        return np.vstack((rows, cols))

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """g at N x 2 ENU points; off the raster the edge value holds."""
        return ndimage.map_coordinates(self.values, self._pixel_coords(points), order=1, mode="nearest")

    def gradient(self, points: np.ndarray) -> np.ndarray:
        """dg/dx, dg/dy at N x 2 points (N x 2)."""
        coords = self._pixel_coords(points)
        gx = ndimage.map_coordinates(self._grad[0], coords, order=1, mode="nearest")
        gy = ndimage.map_coordinates(self._grad[1], coords, order=1, mode="nearest")
        return np.column_stack((gx, gy))
