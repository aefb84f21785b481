"""The localizer's horizontal velocity, for PX4's external vision (ODOMETRY vx, vy).

A Kalman filter per axis over the poses at their own stamps (the scan's instant, so the link's
delay does not enter). Between two poses the velocity changes by PX4's own change of velocity
over that time where the bridge has it (``dv``: PX4's IMU sees a turn at once), leaving white
acceleration of ``SIGMA_ACC_AIDED_M_S2`` for the filter; without it, constant velocity and
``SIGMA_ACC_M_S2``. Chosen by measurement against SIH's truth (docs/px4_vision.md section 9; s17
s12 and s18 s1-s4, bags and ulogs, clocks aligned by the truth), error at the pose's stamp: with
PX4's change p50 0.07, p95 0.17-0.24 m/s; constant velocity p50 0.10, p95 0.40 (raw pose
differences p95 0.46-0.53; a 0.2-0.4 s line fit 0.35-0.49; PX4's own velocity on vision p95
0.37-0.54); the filter's own sigma honest (``SIGMA_ACC_AIDED_M_S2``).

An estimate exists after ``MIN_UPDATES`` poses no more than ``reset_gap_s`` apart; a longer gap,
or a stamp that goes back, starts the filter again. A pose more than ``GATE_SIGMAS`` from the
prediction is skipped (a fix that jumped); ``MAX_SKIPS`` in a row restart the filter there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SIGMA_ACC_M_S2 = 3.0   # white acceleration: the vehicle turns at 2-4 m/s^2 on the demo's legs
# what PX4's own change of velocity leaves unexplained: 0.5-1.0 equally accurate (p95 0.16-0.24 m/s);
# 0.5 makes the filter's sigma honest (error over sigma p95 1.8-2.5, a 2-D normal's 2.45; 1.0: 1.0-1.4)
SIGMA_ACC_AIDED_M_S2 = 0.5
POSE_SIGMA_MIN_M = 0.03  # the localizer's sigma is 0.01 p50; its error against the truth is larger
RESET_GAP_S = 0.5      # poses further apart than this share no velocity
START_VAR_M2_S2 = 4.0  # the velocity's variance before any motion is seen (2 m/s, the demo's speed)
MIN_UPDATES = 3
GATE_SIGMAS = 5.0
MAX_SKIPS = 3


@dataclass(frozen=True)
class Velocity:
    """ENU m/s and its variances (m^2/s^2), at ``stamp_s`` (the last pose's stamp)."""

    vx: float
    vy: float
    var_vx: float
    var_vy: float
    stamp_s: float


class _Axis:
    """One axis: state (position, velocity), covariance [[a, b], [b, c]]."""

    def __init__(self, z: float, var: float) -> None:
        self.p, self.v = z, 0.0
        self.a, self.b, self.c = var, 0.0, START_VAR_M2_S2

    def predict(self, dt: float, q: float, dv: float = 0.0) -> None:
        self.p += (self.v + dv / 2) * dt
        self.v += dv
        a, b, c = self.a, self.b, self.c
        self.a = a + 2 * dt * b + dt * dt * c + q * dt ** 4 / 4
        self.b = b + dt * c + q * dt ** 3 / 2
        self.c = c + q * dt * dt

    def innovation(self, z: float, var: float) -> tuple[float, float]:
        return z - self.p, self.a + var

    def update(self, z: float, var: float) -> None:
        r, s = self.innovation(z, var)
        k0, k1 = self.a / s, self.b / s
        self.p, self.v = self.p + k0 * r, self.v + k1 * r
        a, b, c = self.a, self.b, self.c
        self.a, self.b, self.c = a - k0 * a, b - k0 * b, c - k1 * b


class VelocityFilter:
    """Feed every pose sent (field ENU, its variances, its stamp); ``estimate`` the velocity."""

    def __init__(self, sigma_acc_m_s2: float = SIGMA_ACC_M_S2, reset_gap_s: float = RESET_GAP_S,
                 sigma_acc_aided_m_s2: float = SIGMA_ACC_AIDED_M_S2) -> None:
        self.q, self.q_aided = sigma_acc_m_s2 ** 2, sigma_acc_aided_m_s2 ** 2
        self.reset_gap_s = reset_gap_s
        self._x: _Axis | None = None
        self._y: _Axis | None = None
        self._stamp = -math.inf
        self.updates = self.skips = self.restarts = 0
        self._skipped = 0

    def add(self, x: float, y: float, var_x: float, var_y: float, stamp_s: float,
            dv: tuple[float, float] | None = None) -> None:
        """One pose; ``dv``: PX4's own change of velocity (ENU) since the previous pose's stamp."""
        if not all(math.isfinite(v) for v in (x, y, var_x, var_y, stamp_s)):
            return
        if dv is not None and not (math.isfinite(dv[0]) and math.isfinite(dv[1])):
            dv = None
        rx, ry = max(var_x, POSE_SIGMA_MIN_M ** 2), max(var_y, POSE_SIGMA_MIN_M ** 2)
        dt = stamp_s - self._stamp
        if self._x is None or self._y is None or not 0 < dt <= self.reset_gap_s:
            self._start(x, y, rx, ry, stamp_s)
            return
        q, (dvx, dvy) = (self.q, (0.0, 0.0)) if dv is None else (self.q_aided, dv)
        self._x.predict(dt, q, dvx)
        self._y.predict(dt, q, dvy)
        self._stamp = stamp_s
        (ix, sx), (iy, sy) = self._x.innovation(x, rx), self._y.innovation(y, ry)
        if ix * ix / sx + iy * iy / sy > GATE_SIGMAS ** 2:
            self.skips += 1
            self._skipped += 1
            if self._skipped >= MAX_SKIPS:
                self._start(x, y, rx, ry, stamp_s)
            return
        self._skipped = 0
        self._x.update(x, rx)
        self._y.update(y, ry)
        self.updates += 1

    def _start(self, x: float, y: float, rx: float, ry: float, stamp_s: float) -> None:
        if self._x is not None:
            self.restarts += 1
        self._x, self._y = _Axis(x, rx), _Axis(y, ry)
        self._stamp, self.updates, self._skipped = stamp_s, 0, 0

    @property
    def stamp_s(self) -> float | None:
        """The filter state's time (the last pose's stamp); None before the first pose."""
        return self._stamp if self._x is not None else None

    def estimate(self) -> Velocity | None:
        """The velocity at the last pose's stamp; None before ``MIN_UPDATES`` poses in a row."""
        if self._x is None or self._y is None or self.updates < MIN_UPDATES:
            return None
        return Velocity(self._x.v, self._y.v, self._x.c, self._y.c, self._stamp)
