"""``SimVehicle``'s estimator as PX4 SIH showed it: a start-up during which arming is refused,
a height estimate that wanders without a range finder as height reference, a range finder
(DISTANCE_SENSOR), and the home position re-set at arming.

The vehicle state ``pos`` is PX4's estimate, which the controllers fly to the setpoint; the
truth is the estimate minus the height error, so with a wandering estimate the vehicle holds
the estimated height while the real one swings (measured on SIH: -1.6 to +2.1 m with the
default height source, +-0.13 m with ``EKF2_HGT_REF 2`` / ``EKF2_RNG_CTRL 2``). The error here
is ``baro_bias_m + baro_swing_m * sin(2 pi t / baro_period_s)`` (t in sim seconds), and
``range_error_m`` times a faster sine when the range finder is the height reference.
The ground is truth height 0. Arming re-sets home to the estimated position, so
HOME_POSITION's altitude moves by the error at that moment (0.4-0.7 m in the runs measured);
while disarmed in the first 1.5 x start-up, home is re-set every 2 s as PX4 SITL did, its
altitude then reading low by 0.5-1 x ``home_jitter_m`` (SITL: 31.2-33.6 m before arming, 34.27 m
at arming, the vehicle at 34.28 m).
ATTITUDE and GLOBAL_POSITION_INT are sent only once the estimator is ready (PX4: ~34 s).

The horizontal estimate (what LOCAL_POSITION_NED and GLOBAL_POSITION_INT report; the state
``pos`` and every truth stay put) as PX4 SIH showed it standing at home: before the estimator
is ready ESTIMATOR_STATUS reports no horizontal position (CONST_POS_MODE) and the position walks
off, reaching ``position_wander_m`` at the start-up's end (SIH: 5-400 m); once ready it starts
``position_settle_error_m`` off and converges (an exponential of ``position_settle_s`` / 3; SIH:
2.4-5.5 m off when aided, within 0.3 m 5-8 s later), while arming is already allowed.

PX4's first home has no local part (commander HomePosition.cpp: before the estimator has a local
position the home comes from raw GNSS, and x/y/z stay 0): with a start-up, until
``home_local_delay_s`` after the estimator first has a position, HOME_POSITION carries the GNSS
fix (the truth plus the GNSS error) with local (0, 0, 0) (``home_has_local``; PX4 SIH 9ececfd re-set
it with the local part 2.0-2.4 s after, P2 s21: a bridge that tied the field to it placed the vehicle
4.3 m off with vision, the GNSS error off here).
"""

from __future__ import annotations

import math

from skypilot.mavlink.frames import GeoPoint

RANGE_MIN_M, RANGE_MAX_M = 0.1, 40.0  # what the sim's range finder reports (DISTANCE_SENSOR)
# ESTIMATOR_STATUS flags as PX4 SIH sent them: before a horizontal position is fused (vertical
# velocity and position, constant-position mode), and after (attitude, velocities, relative and
# absolute horizontal position, vertical position and height above ground, predicted ones)
FLAGS_STARTING, FLAGS_AIDED = 0x00E4, 0x037F
FLAGS_UNAIDED = 0x00E5  # attitude, vertical only, constant-position mode: no horizontal source
_WANDER_DIRECTION = (math.cos(3.6), math.sin(3.6))  # SIH run 2 walked off south-west


class EstimatorMixin:
    """Height estimate, start-up and home (mixed into ``SimVehicle``)."""

    _next_home_s: float = 0.0
    _position_since: float | None = None  # sim time the estimator first had a position

    def home_has_local(self) -> bool:
        """PX4 has set its home with a local part (``home_local_delay_s`` after the estimator's
        first position; at once without a start-up)."""
        if self.config.estimator_startup_s <= 0.0:
            return True
        if self.armed:  # PX4 arms only with a local position, and re-sets home with it there
            self._position_since = -math.inf
        if self._position_since is None and self.position_valid():
            self._position_since = self.sim_time
        return (self._position_since is not None
                and self.sim_time >= self._position_since + self.config.home_local_delay_s)

    def gnss_home(self) -> GeoPoint:
        """The home PX4 takes from raw GNSS before it has a local position: the fix (truth plus
        the GNSS error) at the home's altitude."""
        n, e, _ = self.truth_ned()
        en, ee = self.gps_error_ne()
        lat, lon = self.proj.reproject(n + en, e + ee)
        return GeoPoint(lat, lon, self.home.alt_m)

    def estimator_ready(self) -> bool:
        return self.sim_time >= self.config.estimator_startup_s

    def horizontal_error_ne(self) -> tuple[float, float]:
        """The horizontal estimate minus the state (north, east metres); 0 without a start-up."""
        c, t = self.config, self.sim_time
        if c.estimator_startup_s <= 0.0:
            return 0.0, 0.0
        if t < c.estimator_startup_s:  # constant-position mode: the estimate walks off
            d = c.position_wander_m * (t / c.estimator_startup_s) ** 2
            return d * _WANDER_DIRECTION[0], d * _WANDER_DIRECTION[1]
        d = c.position_settle_error_m * math.exp(-3.0 * (t - c.estimator_startup_s)
                                                 / max(c.position_settle_s, 1e-6))
        return d * _WANDER_DIRECTION[0], d * _WANDER_DIRECTION[1]

    def estimate_ned(self) -> tuple[float, float, float]:
        """What PX4 reports as the vehicle's local position."""
        en, ee = self.horizontal_error_ne()
        return self.pos[0] + en, self.pos[1] + ee, self.pos[2]

    def _send_estimator_status(self) -> None:
        flags = (FLAGS_AIDED if self.position_valid() else FLAGS_UNAIDED) if self.estimator_ready() else FLAGS_STARTING
        ratio = self.ev_pos_ratio if self.horizontal_source() == "vision" else 0.0
        self._send(self.mav.estimator_status_encode(int(self.sim_time * 1e6), flags, 0.0, ratio, 0.0,
                                                    0.0, 0.0, 0.0, 0.3, 0.1))

    def range_is_height_reference(self) -> bool:
        return (self.config.range_finder and int(self.param("EKF2_HGT_REF")) == 2
                and int(self.param("EKF2_RNG_CTRL")) > 0)

    def height_error_m(self) -> float:
        """Estimated NED z minus true NED z (positive: the estimate reads low)."""
        c, t = self.config, self.sim_time
        if self.range_is_height_reference():
            return c.range_error_m * math.sin(2 * math.pi * t / 7.0)
        return c.baro_bias_m + c.baro_swing_m * math.sin(2 * math.pi * t / c.baro_period_s)

    def truth_ned(self) -> list[float]:
        x, y, z = self.pos
        return [x - self.nav_error[0], y - self.nav_error[1], z - self.height_error_m()]

    def _ground_z(self) -> float:
        """The estimated z at which the vehicle stands on the ground (truth height 0)."""
        return self.height_error_m()

    def _reset_home(self, settling: bool = False) -> None:
        """PX4 sets home to where the estimate says the vehicle is when it arms, and sends it
        on its HOME_POSITION stream (~0.9 s later on SITL). While the estimator settles
        (``settling``) the home's altitude reads low by up to ``home_jitter_m``."""
        self.home_ned = list(self.pos)
        lat, lon = self.proj.reproject(self.pos[0], self.pos[1])
        low = self.config.home_jitter_m * (0.75 + 0.25 * math.sin(1.3 * self.sim_time)) \
            if settling else 0.0
        self.home = GeoPoint(lat, lon, self.config.home.alt_m - self.pos[2] - low)
        if settling:
            self._send_home()

    def _service_home(self) -> None:
        """Disarmed during start-up PX4 sets a new home every ~2 s (18 homes in 36 s measured,
        altitude over 1.8 m): until 1.5 x the start-up, home follows the estimate."""
        if (not self.armed and self.sim_time < 1.5 * self.config.estimator_startup_s
                and self.sim_time >= self._next_home_s):
            self._next_home_s = self.sim_time + 2.0
            self._reset_home(settling=True)

    def _send_distance_sensor(self) -> None:
        if not self.config.range_finder:
            return
        height = -self.truth_ned()[2]
        cm = int(round(min(max(height, RANGE_MIN_M), RANGE_MAX_M) * 100))
        # laser (0), facing down (MAV_SENSOR_ROTATION_PITCH_270 = 25), covariance unknown
        self._send(self.mav.distance_sensor_encode(self._boot_ms(), int(RANGE_MIN_M * 100),
                                                   int(RANGE_MAX_M * 100), cm, 0, 0, 25, 255))
