"""Relocking after the scans stopped fitting: a joint search over heading and position.

The localizer fits each scan with the autopilot's heading plus a tracked correction, and seeds it at
the autopilot's estimate or the last fix; the matcher's correlative search covers ``search_radius_m``
(0.5 m) around that seed, and after the first fix the heading correction moves at most 3 deg a scan.
Both assume the seed and the heading are nearly right, and once either is not, no scan fits and the
localizer goes silent.

s21 m7 (PX4 SIH, mission mode, the north row): PX4's ATTITUDE yaw jumped 94.5 -> 108.3 deg in one
scan while SIH's truth stayed at 95.0 (13.8 deg off, ~12.5 deg for the next 7 s). Every scan from then
fits at the truth with the truth's heading (sigma 0.01-0.04 m, every beam an inlier) and none with
PX4's heading + the correction: "scan does not fit the map" for 7 s. Without poses PX4 dead-reckoned,
its estimate stayed on the row while the vehicle drifted 2.6 m north, 1.59 m out of the field, and
PX4's descend failsafe landed it there. Replayed from the bag (/work/px4/s22/p2/ana/replay.py).

So once no fix has come for a while (the node's ``RELOCK_AFTER_S``) the localizer relocks: every
heading offset in the whole window (``yaw_search_deg``, every ``step_deg``) is scored with a
correlative search over positions within ``radius_m`` of the seed, the radius growing with the time
since the last fix (the autopilot's dead reckoning drifts; PX4 on no vision: 1.15 m in 2.7 s, s18),
bounded by ``RELOCK_MAX_RADIUS_M``. The best (heading, position) seeds the ordinary fit, which then
passes every gate a fix passes (inliers, rmse, covariance, aliases after a gap, the jump from the
last fix at the top speed). Each heading's score is one vectorised evaluation of the distance field
(at 2 m, 21 x 21 positions of 0.2 m x the scan's returns x 17 headings: about 0.2 M points), paid only
while lost.
"""

from __future__ import annotations

import math

import numpy as np

from skypilot.localization.scan import Scan
from skypilot.localization.sdf import SignedDistanceField

RELOCK_MAX_RADIUS_M = 2.0   # the widest position search (m): beyond it a fix is too far to trust by its fit alone
RELOCK_GROWTH_M_S = 0.5     # the search radius grows this much per second without a fix (PX4's drift, ~0.4 m/s)
STEP_M = 0.1                # the position grid of the search ...
WIDE_STEP_M = 0.2           # ... beyond WIDE_FROM_M (the ordinary fit converges from ~0.5 m): 4x fewer points
WIDE_FROM_M = 0.8


def relock_radius(base_m: float, since_fix_s: float) -> float:
    """The position search's half-width after ``since_fix_s`` without a fix."""
    return min(RELOCK_MAX_RADIUS_M, max(base_m, base_m + RELOCK_GROWTH_M_S * max(since_fix_s, 0.0)))


def relock_search(sdf: SignedDistanceField, scan: Scan, yaw: float, seed: tuple[float, float],
                  offsets_rad: list[float], radius_m: float, band_m: float) -> tuple[float, tuple[float, float]]:
    """The heading offset (rad, added to ``yaw``) and the position within ``radius_m`` of ``seed``
    where the scan's endpoints lie nearest the map's faces (each beam counted at most ``band_m``, with
    a weak pull towards the seed so an unseen direction does not pick the window's edge)."""
    step = WIDE_STEP_M if radius_m > WIDE_FROM_M else STEP_M
    steps = np.arange(-radius_m, radius_m + 1e-9, step)
    grid = np.stack(np.meshgrid(steps, steps, indexing="ij"), axis=-1).reshape(-1, 2)
    best = (math.inf, 0.0, seed)
    for off in offsets_rad:
        pts = scan.endpoints(yaw + off)
        if len(pts) == 0:
            continue
        at = pts[None, :, :] + (np.asarray(seed) + grid)[:, None, :]
        r = np.abs(sdf(at.reshape(-1, 2))).reshape(len(grid), len(pts))
        cost = np.minimum(r, band_m).sum(axis=1) + 0.02 * len(pts) * (grid ** 2).sum(axis=1)
        i = int(np.argmin(cost))
        if cost[i] < best[0]:
            best = (float(cost[i]), off, (seed[0] + float(grid[i, 0]), seed[1] + float(grid[i, 1])))
    return best[1], best[2]
