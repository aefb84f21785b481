"""Scan-to-SDF least squares (the paper's Eq. 1):

    p* = argmin_p  sum_i rho( g( R(yaw) [r_i cos a_i, r_i sin a_i]^T + p )^2 )

with the attitude's yaw known (the paper takes attitude from the autopilot), g the signed
distance field, rho a robust loss (beams that hit something not on the map should not drag the
fix). An optional correlative search over a window around the prior seeds the solver, since
gradient methods only converge from about a cell away (hector, Cartographer, LaMa all say so).

Beams that hit something the prior map does not know (an unmapped obstacle) end well inside
the map's free space: their residual is a large positive distance. They are counted as
``unmapped`` returns, left out of the fit (a second, trimmed solve) and out of the inlier ratio,
so a pole next to the vehicle costs the fix a few beams instead of rejecting it; a scan where
more than ``max_unmapped_ratio`` of the returns are such is still refused.

The covariance (``fit_covariance``) is the Gauss-Newton one of the fit in x, y and yaw, with the
yaw marginalised under the attitude's uncertainty (``yaw_sigma_deg``): a scan that sees little (a
corner or an edge of the field: a few returns on one or two faces, far away) trades a heading
error for a position error, and the x/y covariance says so. The range noise averages over the
beams; a misfit beyond it does not (it is systematic: the fit has settled on the wrong faces or
the wrong heading, as at PX4 SIH's field corner, rmse 0.08-0.12 m against 0.02 m of noise, 0.3-0.7
m off), so it counts once per beam, not once per scan. Directions the scan cannot see (a corridor)
get a variance of ``1 / UNOBSERVED_INFORMATION`` (400 m^2), never silently small, and no direction
is ever tighter than the sensor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from skypilot.errors import RefusedInputError
from skypilot.localization.aliases import PROBE_COST_FACTOR, is_alias, probe_offsets, robust_cost
from skypilot.localization.scan import Scan
from skypilot.localization.sdf import SignedDistanceField
from skypilot.localization.valley import probe as probe_valley

UNOBSERVED_INFORMATION = 1.0 / 400.0  # m^-2: a direction no return constrains gets 400 m^2 (sigma 20 m)


class LocalizationError(RefusedInputError):
    """No trustworthy fix from this scan; the message says why."""


@dataclass(frozen=True)
class MatcherConfig:
    min_beams: int = 8             # fewer valid returns than this: no fix
    loss_scale_m: float = 0.15     # soft-L1 scale: residuals beyond it count linearly
    inlier_m: float = 0.3          # residuals under this count as inliers for rmse / covariance
    max_rmse_m: float = 0.25       # inlier rmse above this: the fix is rejected
    min_inlier_ratio: float = 0.5
    search_radius_m: float = 0.0   # correlative search half-width, tried when the plain fit fails (0 = off)
    search_step_m: float = 0.1
    max_iterations: int = 50
    range_sigma_m: float = 0.02    # floor of the residual sigma: a perfect fit is not a perfect fix
    unmapped_m: float = 0.5        # residual above this (endpoint deep in the map's free space): an unmapped return
    max_unmapped_ratio: float = 0.6  # more unmapped returns than this share: the scan is refused
    max_inside_obstacle_m: float = 0.25  # a fix deeper than this inside a mapped obstacle is refused
    yaw_sigma_deg: float = 2.0     # the attitude's heading uncertainty, marginalised into the x/y covariance
    # > 0: probe this far (the map's cell) each way for positions where the scan fits as well
    # (``aliases``; the covariance is local and cannot see them). 0: no probe
    alias_step_m: float = 0.0


@dataclass(frozen=True)
class LocalizationResult:
    x: float
    y: float
    covariance: np.ndarray         # 2 x 2, m^2
    rmse_m: float                  # over inliers
    beams: int                     # valid returns used
    inliers: int
    iterations: int
    unmapped: int = 0              # returns from things the prior map does not know (left out)
    aliases: tuple[tuple[float, float], ...] = ()  # other positions the scan fits as well (alias_step_m)

    @property
    def position(self) -> tuple[float, float]:
        return (self.x, self.y)


def _correlative_seed(sdf: SignedDistanceField, pts: np.ndarray, prior: np.ndarray, cfg: MatcherConfig) -> np.ndarray:
    steps = np.arange(-cfg.search_radius_m, cfg.search_radius_m + 1e-9, cfg.search_step_m)
    # A weak pull towards the prior: along a direction the scan cannot see every offset costs
    # the same, and without it the search would pick the window's corner (0.5 m off).
    pull = 0.02 * len(pts)
    best, best_cost = prior, np.inf
    for dx in steps:
        for dy in steps:
            r = sdf(pts + prior + (dx, dy))
            cost = np.sum(np.minimum(np.abs(r), cfg.inlier_m)) + pull * (dx * dx + dy * dy)
            if cost < best_cost:
                best, best_cost = prior + (dx, dy), cost
    return best


def localize(sdf: SignedDistanceField, scan: Scan, yaw: float, prior_xy: tuple[float, float],
             config: MatcherConfig | None = None) -> LocalizationResult:
    """The position of the sensor given its yaw (rad, ENU) and a prior position (m)."""
    cfg = config or MatcherConfig()
    prior = np.asarray(prior_xy, dtype=float)
    if prior.shape != (2,) or not np.all(np.isfinite(prior)) or not np.isfinite(yaw):
        raise LocalizationError(f"prior pose must be finite, got xy={prior_xy}, yaw={yaw}")
    pts = scan.endpoints(yaw)
    if len(pts) < cfg.min_beams:
        raise LocalizationError(
            f"only {len(pts)} of {scan.ranges.size} beams are valid returns (need {cfg.min_beams}); "
            "NaN, inf and out-of-range beams are discarded"
        )
    try:
        return _solve(sdf, pts, prior, cfg)
    except LocalizationError:
        if cfg.search_radius_m <= 0:
            raise
    # The prior was too far off for the gradient: seed from a correlative search and retry.
    return _solve(sdf, pts, _correlative_seed(sdf, pts, prior, cfg), cfg)


def inside_obstacle_m(sdf: SignedDistanceField, xy: tuple[float, float]) -> float:
    """How deep ``xy`` lies inside a mapped obstacle (metres; 0 outside). Fields that are never
    negative (``surface="centres"``, lidar maps) always give 0."""
    return max(0.0, -float(sdf(np.array([xy], dtype=float))[0]))


def _fit(sdf: SignedDistanceField, pts: np.ndarray, x0: np.ndarray, cfg: MatcherConfig):
    return least_squares(
        lambda p: sdf(pts + p),
        x0,
        jac=lambda p: sdf.gradient(pts + p),
        loss="soft_l1",
        f_scale=cfg.loss_scale_m,
        max_nfev=cfg.max_iterations,
        method="trf",
    )


def _solve(sdf: SignedDistanceField, pts: np.ndarray, x0: np.ndarray, cfg: MatcherConfig,
           refit: bool = True) -> LocalizationResult:
    # Unmapped returns are told at the seed (a prior within capture range of the gradient, about
    # half a metre): fitted first, a cluster of them on one side drags the fix towards wherever
    # they fall on a face, and judged at that fix they no longer look unmapped.
    unmapped = sdf(pts + x0) > cfg.unmapped_m
    nfev = 0
    for _ in range(3):  # fit without them, judge again at the fix; settles in one or two rounds
        keep = ~unmapped if (~unmapped).sum() >= cfg.min_beams else np.ones(len(pts), dtype=bool)
        sol = _fit(sdf, pts[keep], x0, cfg)
        nfev += int(sol.nfev)
        residuals = sdf(pts + sol.x)
        again = residuals > cfg.unmapped_m
        if np.array_equal(again, unmapped):
            break
        unmapped, x0 = again, sol.x
    n_unmapped = int(unmapped.sum())
    if n_unmapped > cfg.max_unmapped_ratio * len(pts):
        raise LocalizationError(f"scan does not fit the map: {n_unmapped} of {len(pts)} returns are "
                                f"more than {cfg.unmapped_m} m from any obstacle face (unmapped)")
    inlier = np.abs(residuals) < cfg.inlier_m
    n_in = int(inlier.sum())
    if n_in < max(cfg.min_beams, cfg.min_inlier_ratio * (len(pts) - n_unmapped)):
        raise LocalizationError(
            f"scan does not fit the map: {n_in} of {len(pts)} beams within {cfg.inlier_m} m of an obstacle face"
            + (f" ({n_unmapped} unmapped returns left out)" if n_unmapped else "")
        )
    rmse = float(np.sqrt(np.mean(residuals[inlier] ** 2)))
    if rmse > cfg.max_rmse_m:
        raise LocalizationError(f"scan fits the map poorly: rmse {rmse:.3f} m > {cfg.max_rmse_m} m")
    depth = inside_obstacle_m(sdf, (float(sol.x[0]), float(sol.x[1])))
    if depth > cfg.max_inside_obstacle_m:
        # A drone cannot be inside a wall: such a fit matched a subset of the beams to the wrong
        # faces (seen in a mission: a fix in the bar of a 6 x 5 field, then false obstacles).
        raise LocalizationError(f"fix ({sol.x[0]:.2f}, {sol.x[1]:.2f}) is {depth:.2f} m inside an obstacle")
    covariance = fit_covariance(sdf, pts[inlier], residuals[inlier], sol.x, cfg)
    # the fit may have stopped in a flat stretch (a face's end): refit from where the line's cost is
    # clearly lower, and let the covariance cover the stretch (``valley``; PX4 SIH s19 s11)
    valley = probe_valley(sdf, pts[keep], sol.x, covariance, beam_variance(residuals[inlier], cfg), cfg.inlier_m)
    if valley.better is not None and refit:
        try:
            return _solve(sdf, pts, np.asarray(valley.better), cfg, refit=False)
        except LocalizationError:
            pass  # the better position fits no better once refitted: the fix stands, widened
    covariance = valley.covariance
    aliases = find_aliases(sdf, pts, keep, sol.x, n_in, rmse, cfg) if cfg.alias_step_m > 0 else ()
    return LocalizationResult(
        x=float(sol.x[0]), y=float(sol.x[1]), covariance=covariance, rmse_m=rmse,
        beams=len(pts), inliers=n_in, iterations=nfev, unmapped=n_unmapped, aliases=aliases,
    )


def find_aliases(sdf: SignedDistanceField, pts: np.ndarray, keep: np.ndarray, xy: np.ndarray, inliers: int,
                 rmse: float, cfg: MatcherConfig) -> tuple[tuple[float, float], ...]:
    """Positions one ``cfg.alias_step_m`` each way from the fix ``xy`` where the scan's endpoints
    ``pts`` (the fitted ones: ``keep``) fit as well as at the fix (``aliases`` module). Each shifted
    position is scored first and refitted only when it scores near the fix: a scan with no alias
    costs eight evaluations of the field, not eight fits."""
    base = robust_cost(sdf(pts[keep] + xy), cfg.inlier_m)
    found: list[np.ndarray] = []
    for off in probe_offsets(cfg.alias_step_m):
        if robust_cost(sdf(pts[keep] + xy + off), cfg.inlier_m) > PROBE_COST_FACTOR * base + cfg.range_sigma_m * keep.sum():
            continue
        at = _fit(sdf, pts[keep], xy + off, cfg).x
        if np.hypot(*(at - xy)) < 0.5 * cfg.alias_step_m or any(np.hypot(*(at - f)) < 0.5 * cfg.alias_step_m
                                                                for f in found):
            continue  # slid back to the fix, or to an alias already found
        r = sdf(pts + at)
        inlier = np.abs(r) < cfg.inlier_m
        n_in = int(inlier.sum())
        if n_in and is_alias(n_in, float(np.sqrt(np.mean(r[inlier] ** 2))), inliers, rmse) \
                and inside_obstacle_m(sdf, (float(at[0]), float(at[1]))) <= cfg.max_inside_obstacle_m:
            found.append(at)
    return tuple((float(a[0]), float(a[1])) for a in found)


def beam_variance(residuals: np.ndarray, cfg: MatcherConfig) -> float:
    """One beam's variance (m^2) in a fit with these inlier ``residuals``: the range noise plus N times
    the misfit beyond it (noise averages over the beams; a systematic misfit does not)."""
    n = len(residuals)
    noise = cfg.range_sigma_m**2
    misfit = max(0.0, float(np.sum(residuals**2)) / max(1, n - 3) - noise)
    return noise + misfit * n


def fit_covariance(sdf: SignedDistanceField, pts: np.ndarray, residuals: np.ndarray, xy: np.ndarray,
                   cfg: MatcherConfig) -> np.ndarray:
    """The x/y covariance (2 x 2, m^2) of a fit at ``xy`` of the inlier endpoints ``pts`` (rotated
    beams, N x 2) with their ``residuals``: Gauss-Newton in (x, y, yaw), the yaw's prior sigma
    ``cfg.yaw_sigma_deg``; per-beam variance the range noise plus N times the misfit beyond it."""
    grad = sdf.gradient(pts + xy)
    # an endpoint R(yaw) q + p moves by perp(R q) = (-y, x) of the rotated beam per radian of yaw
    jac = np.column_stack((grad, grad[:, 1] * pts[:, 0] - grad[:, 0] * pts[:, 1]))
    per_beam = beam_variance(residuals, cfg)
    yaw_information = 1.0 / max(1e-9, math.radians(cfg.yaw_sigma_deg)) ** 2
    prior = np.diag([UNOBSERVED_INFORMATION, UNOBSERVED_INFORMATION, yaw_information])
    return np.asarray(np.linalg.inv(jac.T @ jac / per_beam + prior)[:2, :2])
