"""Where else a scan fits the map as well as at its fix (its aliases), and which of them to believe.

The fit's covariance (``scan_matcher.fit_covariance``) is the curvature at one minimum: it cannot
see a second minimum a cell away. On a field of regular blocks a scan that sees one straight wall
and little else fits as well one cell along it. PX4 SIH, s18 s7: on the east edge after a 1.4 s
gap, seeded from the last fix, the localizer fixed one cell south at sigma 0.06-0.09 m, PX4 fused
it and flew 3 m out of the field. Here the scan cast at (19.2, 14.04) on the sample field, seeded
2 m south, fits at (19.2, 12.04) with an rmse of 0.016 m and a sigma of 0.017 m.

So the matcher probes one step (``MatcherConfig.alias_step_m``: the map's cell) each way from the
fix, in eight directions. It scores each shifted position by the fit's own robust cost first, which
is cheap, and refits only those that score near the fix. An alias is a refitted position at least
half a step from the fix that holds as many inliers, less ``ALIAS_INLIER_SLACK``, at an rmse no
worse than ``ALIAS_RMSE_FACTOR`` times the fix's (or the fix's plus ``ALIAS_RMSE_SLACK_M``). Where
the scan has an alias, the scan alone cannot place the vehicle. Only a second source can:

``resolve`` weighs the fix and its aliases by a reference position and its sigma. While fixes
flow, the reference is the last fix's prediction, 0.1 s old, and an alias 2 m away carries no
weight. After a gap, it is the autopilot's own dead reckoning at the scan's instant. The most
probable candidate is the fix. Its covariance is the mixture's about it: the fit's own covariance
plus each other candidate's weight times its offset squared. So a fix the reference cannot tell
from its alias says so in its covariance, and the node's ``max_sigma_m`` keeps it from PX4.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from skypilot.errors import RefusedInputError

ALIAS_INLIER_SLACK = 0.1    # an alias may hold this share fewer inliers than the fix (noise, dropouts)
ALIAS_RMSE_FACTOR = 1.5     # ... and an rmse this many times the fix's
ALIAS_RMSE_SLACK_M = 0.02   # ... or the fix's plus this (one range sigma): a fix at 0.01 m is not special
PROBE_COST_FACTOR = 1.5     # a shifted position scoring worse than this times the fix's cost is not refitted
DIRECTIONS = tuple((math.cos(k * math.pi / 4), math.sin(k * math.pi / 4)) for k in range(8))


@dataclass(frozen=True)
class Resolved:
    """The candidate believed (a fix or one of its aliases), its covariance about that position
    (m^2), and the weight the reference gave it."""

    x: float
    y: float
    covariance: np.ndarray
    weight: float
    alias: bool  # an alias was believed over the fit's own position

    @property
    def position(self) -> tuple[float, float]:
        return (self.x, self.y)


def robust_cost(residuals: np.ndarray, inlier_m: float) -> float:
    """The probe's score: each beam counts its distance to a face, at most ``inlier_m``."""
    return float(np.sum(np.minimum(np.abs(residuals), inlier_m)))


def probe_offsets(step_m: float) -> list[np.ndarray]:
    """One step in each of eight directions (the diagonals a step long too: a cell's corner
    neighbour is one cell along each axis, not along the diagonal)."""
    return [np.array((step_m * (1 if dx > 0.5 else -1 if dx < -0.5 else 0),
                      step_m * (1 if dy > 0.5 else -1 if dy < -0.5 else 0))) for dx, dy in DIRECTIONS]


def is_alias(inliers: int, rmse_m: float, fix_inliers: int, fix_rmse_m: float) -> bool:
    """Does a fit with ``inliers`` at ``rmse_m`` explain the scan as well as the fix does?"""
    enough = inliers >= fix_inliers - max(1, math.ceil(ALIAS_INLIER_SLACK * fix_inliers))
    return enough and rmse_m <= max(ALIAS_RMSE_FACTOR * fix_rmse_m, fix_rmse_m + ALIAS_RMSE_SLACK_M)


def resolve(position: tuple[float, float], covariance: np.ndarray, aliases: tuple[tuple[float, float], ...],
            reference: tuple[float, float], sigma_m: float) -> Resolved:
    """The most probable of the fix ``position`` and its ``aliases`` given a ``reference`` with a
    normal error of ``sigma_m`` (the scan fits each as well, so the reference alone weighs them),
    and the mixture's covariance about it. Without aliases: the fix as it is."""
    cov = np.asarray(covariance, dtype=float)
    if cov.shape != (2, 2) or not np.all(np.isfinite(cov)):
        raise RefusedInputError(f"aliases.resolve: the covariance must be a finite 2 x 2 matrix, got {cov.tolist()}")
    if not aliases:
        return Resolved(position[0], position[1], cov, 1.0, False)
    cands = np.array([position, *aliases], dtype=float)
    ref = np.asarray(reference, dtype=float)
    if cands.shape[1:] != (2,) or not np.all(np.isfinite(cands)) or ref.shape != (2,) or not np.all(np.isfinite(ref)):
        raise RefusedInputError(f"aliases.resolve: the fix {position}, its aliases {aliases} and the reference "
                                f"{reference} must be finite (x, y) positions")
    if not (math.isfinite(sigma_m) and sigma_m >= 0.0):
        raise RefusedInputError(f"aliases.resolve: the reference's sigma must be finite and >= 0 m, got {sigma_m}")
    with np.errstate(over="ignore"):
        d2 = np.sum((cands - ref) ** 2, axis=1)
    if not np.all(np.isfinite(d2)):  # metres beyond float range: no field is that large
        raise RefusedInputError(f"aliases.resolve: the reference {reference} is too far from the fix {position} "
                                "to weigh anything")
    s2 = max(sigma_m, 1e-3) ** 2
    w = np.exp(-(d2 - d2.min()) / (2.0 * s2))
    w /= w.sum()
    best = int(np.argmax(w))
    off = cands - cands[best]
    spread = sum(w[i] * np.outer(off[i], off[i]) for i in range(len(cands)) if i != best)
    return Resolved(float(cands[best][0]), float(cands[best][1]), cov + spread, float(w[best]), best != 0)
