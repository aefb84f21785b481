"""Where the scan leaves the fix free to slide: the fit's flat valleys, probed along a line.

The Gauss-Newton covariance (``scan_matcher.fit_covariance``) is the curvature at the fix, so it
trusts every beam's gradient there as a two-sided constraint. Two things break that beside the end
of a face: a beam on a face near its end holds the fix only one way (moved past the end it leaves
the face; moved the other way it stays on it), and the bilinear field's gradient is smeared over the
last pixel of a face, so such a beam shows a component along the face that the wall does not have.

PX4 SIH, s19 s11: flying west at 2 m/s along the block's north face (y 16, x 4-8), the radar saw the
face from x 4.0 to 7.4 and one beam 9 m away on the corner of the next block. Along x the fit could
sit anywhere over 0.56 m of the face; seeded east of the truth (the last fixes' lag) it stopped where
the east-most face beam reached the face's end, 0.42-0.51 m east of the truth, and that one beam's
smeared gradient gave a sigma of 0.04-0.11 m. PX4 fused four such fixes, then gated the right ones.

So after each fit the matcher probes the cost (each fitted beam's squared distance to a face, at
most ``inlier_m`` squared) along both principal directions of the covariance, ``VALLEY_STEP_M``
apart out to ``VALLEY_REACH_M`` each way:

* a position along the line where the scan fits clearly better (by more than ``VALLEY_CHI2`` beam
  variances) means the fit stopped in a flat stretch before its minimum: it is refitted from there
  (s11: the corner beam 9 m away fits 0.5 m west, at the truth);
* the stretch around the fix where the cost stays within ``VALLEY_CHI2`` beam variances of the
  fix's is where the scan cannot tell the vehicle apart: the covariance along that direction is at
  least the second moment about the fix of a position uniform over it (length^2 / 12 plus the
  offset of its middle squared; a fix held at one end of a 0.5 m stretch says a sigma of 0.29 m). A
  wider stretch says more than 0.3 m, and the node's ``max_sigma_m`` keeps the fix from PX4.

A cell away (2 m) the scan may fit as well again: that is ``aliases``' probe, after a gap.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

VALLEY_REACH_M = 1.0   # probed this far each way: half a 2 m cell (a cell away is an alias's)
VALLEY_STEP_M = 0.05   # ... this far apart
VALLEY_CHI2 = 4.0      # a cost within this many beam variances of the fix's fits as well (about 2 sigma)


@dataclass(frozen=True)
class Valley:
    """What the probe found: a position where the scan fits clearly better (None: the fix is the
    line's minimum), and the covariance widened along the directions the scan leaves free."""

    better: tuple[float, float] | None
    covariance: np.ndarray
    widths_m: tuple[float, float]  # the flat stretch's length along each principal direction


def clipped_cost(residuals: np.ndarray, clip_m: float) -> np.ndarray:
    """Each beam's squared distance to a face, at most ``clip_m`` squared, summed over the last axis."""
    return np.sum(np.minimum(residuals**2, clip_m**2), axis=-1)


def _flat_stretch(costs: np.ndarray, centre: int, threshold: float) -> tuple[int, int]:
    """The run of costs within ``threshold`` of ``costs[centre]`` around it: its first and last step
    relative to ``centre`` (0, 0: the cost rises at once both ways)."""
    lo = hi = centre
    while lo > 0 and costs[lo - 1] - costs[centre] <= threshold:
        lo -= 1
    while hi < len(costs) - 1 and costs[hi + 1] - costs[centre] <= threshold:
        hi += 1
    return lo - centre, hi - centre


def probe(sdf, pts: np.ndarray, xy: np.ndarray, covariance: np.ndarray, beam_variance: float,
          clip_m: float, reach_m: float = VALLEY_REACH_M, step_m: float = VALLEY_STEP_M) -> Valley:
    """Probe the fit at ``xy`` of the endpoints ``pts`` (rotated beams, N x 2) along the principal
    directions of its ``covariance``; ``beam_variance`` is one beam's (m^2: the range noise and the
    misfit, as in the covariance), ``clip_m`` the largest residual that counts (the inlier band)."""
    cov = np.asarray(covariance, dtype=float)
    _values, vectors = np.linalg.eigh(cov)
    k = int(round(reach_m / step_m))
    offsets = np.arange(-k, k + 1) * step_m
    # every shifted copy of the scan at once: (2 directions, 2k + 1 offsets, N beams, 2)
    shifts = offsets[None, :, None] * vectors.T[:, None, :]
    shifted = pts[None, None, :, :] + xy + shifts[:, :, None, :]
    costs = clipped_cost(sdf(shifted.reshape(-1, 2)).reshape(2, len(offsets), len(pts)), clip_m)
    threshold = VALLEY_CHI2 * beam_variance
    base = costs[:, k]
    gain = base - costs.min(axis=1)
    better = None
    if gain.max() > threshold:
        d = int(np.argmax(gain))
        at = xy + offsets[int(np.argmin(costs[d]))] * vectors[:, d]
        better = (float(at[0]), float(at[1]))
    widths = []
    for d in range(2):
        lo, hi = _flat_stretch(costs[d], k, threshold)
        width, middle = (hi - lo) * step_m, 0.5 * (hi + lo) * step_m
        # the vehicle uniform over the stretch, about the fix (which may sit at one end of it, as in
        # s11, where a face's end held it one way): the stretch's variance plus its middle's offset^2
        floor = width**2 / 12.0 + middle**2
        u = vectors[:, d]
        along = float(u @ cov @ u)
        if floor > along:
            cov = cov + (floor - along) * np.outer(u, u)
        widths.append(width)
    return Valley(better, cov, (widths[0], widths[1]))
