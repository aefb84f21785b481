"""The seeded fields of ``bench scale``: blocks or scattered obstacles at any fraction, any size.

Like ``skypilot.grid.generate_map`` (same shapes, same rule: an obstacle that would cut the free
space is refused, so every free cell is reachable), but at a fraction of cells rather than a
named density (the scale bench uses 15 % and 30 %), and fast on 200 x 200: a shape whose
one-cell ring is free and inside the map cannot cut anything (shapes have no holes), so only
shapes that touch an obstacle or the edge pay for the connectivity check.
"""

from __future__ import annotations

import zlib

import numpy as np
from scipy import ndimage

from skypilot.grid import FAMILIES, Cell, GridError, GridMap, obstacle_shape

_FOUR = ndimage.generate_binary_structure(2, 1)


def _shape(rng: np.random.Generator, family: str) -> np.ndarray:
    if family == "scattered":
        return np.ones((1, 1), dtype=bool)
    return obstacle_shape(rng)  # the Table I families' shapes (same draws)


def scale_field(family: str, fraction: float, width: int, height: int, seed: int) -> GridMap:
    """A connected seeded field with round(fraction * cells) obstacle cells."""
    if family not in FAMILIES:
        raise GridError(f"unknown map family {family!r}; known: {', '.join(FAMILIES)}")
    if not 0.0 <= fraction < 0.6:
        raise GridError(f"obstacle fraction must be in [0, 0.6), got {fraction}")
    if width < 2 or height < 2:
        raise GridError(f"map must be at least 2 x 2, got {width} x {height}")
    target = round(fraction * width * height)
    salt = zlib.crc32(f"scale/{family}/{fraction:.4f}/{width}x{height}".encode())
    rng = np.random.default_rng([int(seed) & 0xFFFFFFFF, salt])
    obs = np.zeros((height, width), dtype=bool)
    count = 0
    for _ in range(200 * max(target, 1)):
        if count >= target:
            break
        shape = _shape(rng, family)
        extra = count + int(shape.sum()) - target
        if extra > 0:  # trim so the fraction is hit exactly
            ys, xs = np.nonzero(shape)
            shape = shape.copy()
            for k in range(extra):
                shape[ys[-1 - k], xs[-1 - k]] = False
            if not shape.any():
                continue
        sh, sw = shape.shape
        if sh > height or sw > width:
            continue
        y0 = int(rng.integers(0, height - sh + 1))
        x0 = int(rng.integers(0, width - sw + 1))
        if (obs[y0 : y0 + sh, x0 : x0 + sw] & shape).any():
            continue
        interior = y0 >= 1 and x0 >= 1 and y0 + sh < height and x0 + sw < width
        if not (interior and not obs[y0 - 1 : y0 + sh + 1, x0 - 1 : x0 + sw + 1].any()):
            trial = obs.copy()
            trial[y0 : y0 + sh, x0 : x0 + sw] |= shape
            if ndimage.label(~trial, structure=_FOUR)[1] != 1:
                continue  # would cut off free cells
        obs[y0 : y0 + sh, x0 : x0 + sw] |= shape
        count = int(obs.sum())
    if count < target:
        raise GridError(f"could not place {target} obstacle cells in a connected {width} x {height} {family} map")
    return GridMap(obs)


def scale_episode(family: str, fraction: float, size: int, episode: int, seed: int = 0) -> tuple[GridMap, Cell, str]:
    """Map, random free start cell and a key naming both (with a checksum of the obstacles)."""
    map_seed = seed * 100_003 + episode
    grid = scale_field(family, fraction, size, size, map_seed)
    rng = np.random.default_rng([map_seed & 0xFFFFFFFF, zlib.crc32(f"scale-start/{family}".encode())])
    free = grid.free_cells()
    start = free[int(rng.integers(len(free)))]
    crc = zlib.crc32(grid.obstacles.tobytes())
    key = f"{family}-{round(100 * fraction)}-{size}x{size}-s{seed}-e{episode}-{start[0]}_{start[1]}-{crc:08x}"
    return grid, start, key
