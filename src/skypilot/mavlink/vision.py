"""The companion's localizer as PX4's external vision: a pose in field ENU -> MAVLink ODOMETRY.

Pure (no link, no clock of its own). The encoding is the one PX4 9ececfd decodes
(``docs/px4_vision.md`` has the file:line facts):

* ``frame_id`` MAV_FRAME_LOCAL_NED; x north, y east, z down in PX4's local frame. With GPS off
  (``EKF2_GPS_CTRL`` 0) EKF2 resets its horizontal position to the first vision sample, so the
  field's ENU frame, whose geodetic point is the global origin the bridge sends
  (SET_GPS_GLOBAL_ORIGIN), *is* PX4's local frame: ``enu_to_ned`` with no offset.
* the localizer's horizontal velocity where ``velocity`` is on and the filter has one
  (``vision_velocity``; EKF2_EV_CTRL bit 2 fuses it): ``child_frame_id`` MAV_FRAME_LOCAL_NED
  (PX4 takes vx, vy, vz only all finite, and fuses all three or none), vz 0 with a variance of
  ``VZ_VARIANCE_M2_S2`` (nothing measures it here; the climb and descent stay far inside its
  3-sigma gate), ``velocity_covariance`` [0] north, [6] east, [11] down; otherwise NaN;
* no attitude (q NaN: PX4's magnetometer keeps the yaw) unless ``yaw`` is on: then the pose's
  heading as a yaw-only quaternion in NED (EKF2_EV_CTRL bit 3 fuses it), for a localizer that
  fits its own heading;
* ``pose_covariance`` the 21-entry upper triangle in NED: [0] north, [1] north-east, [6] east,
  [11] down (a large constant: the height is the range finder's, not vision's); PX4 floors the
  horizontal variances at ``EKF2_EVP_NOISE``^2;
* ``reset_counter``: the bridge steps it on the first pose after a gap (``bridge_vision``); EKF2
  then resets its horizontal position to that sample instead of gating it (ev_pos_control.cpp);
* ``time_usec`` the pose's stamp; PX4 without TIMESYNC stamps the sample at arrival. So a pose
  that is ``age`` old when sent would be fused as the position of now: ``carry_forward`` moves it
  by PX4's own displacement over that age (``Track``, PX4's local position by wall-clock time)
  and restamps it now; what is left for ``EKF2_EV_DELAY`` is the link's own delay.

A pose that is not finite, lies far outside the field, has a negative or non-finite variance,
or is older than ``max_age_s`` is refused (``VisionRefused``, one line saying why). A well-formed
pose whose horizontal standard deviation (``horizontal_sigma``: the larger axis of its x/y
covariance) exceeds ``max_sigma_m`` is the localizer saying it does not know: ``VisionUncertain``,
never sent (PX4 would fuse it as a fix: its ``EKF2_EVP_NOISE`` floor is a minimum, not a gate).
"""

from __future__ import annotations

import bisect
import math
import threading
from collections import deque
from dataclasses import dataclass, replace

from skypilot.errors import RefusedInputError
from skypilot.validation import check_number

from .frames import GeoPoint, enu_to_ned, yaw_enu_to_ned
from .vision_velocity import Velocity

VISION_MODES = ("off", "auto", "on")
MAV_FRAME_LOCAL_NED = 1
MAV_FRAME_BODY_FRD = 12
MAV_ESTIMATOR_TYPE_VISION = 2
EV_CTRL_HPOS = 1           # EKF2_EV_CTRL bit 0: horizontal position
EV_CTRL_VEL = 4            # EKF2_EV_CTRL bit 2: 3-D velocity
VZ_VARIANCE_M2_S2 = 4.0    # the vertical velocity sent (0): 2 m/s, PX4's take-off climb is 1.5 m/s
GPS_CTRL_LATLON = 1        # EKF2_GPS_CTRL bit 0: lat/lon
HEIGHT_VARIANCE_M2 = 1.0   # down: never fused from vision (EKF2_EV_CTRL bit 1 off)
FIELD_MARGIN_M = 50.0      # a pose this far outside the field is no pose of this vehicle
ORIGIN_TOLERANCE_E7 = 2    # GPS_GLOBAL_ORIGIN back within 2e-7 degrees (about 2 cm)


class VisionRefused(RefusedInputError):
    """A pose the bridge will not send to the autopilot: malformed or impossible."""


class VisionStale(VisionRefused):
    """A well-formed pose too old (or too far ahead) to send."""


class VisionUncertain(VisionRefused):
    """A well-formed pose the localizer itself gives a horizontal sigma above ``max_sigma_m``."""


@dataclass(frozen=True)
class VisionConfig:
    mode: str = "off"          # off | auto (when PX4 fuses vision position) | on
    # an older pose is stale: not sent. A late pose is carried by PX4's own displacement, its
    # variance grown 0.3 m/s x its age; carried 1.0 s it is off p50 0.10-0.12, p95 0.27-0.41 m
    # from SIH's truth (s16 q6, q14, q15, s17 a1, m1), no worse than PX4's own estimate (p95
    # 0.29-0.45 m), and without it PX4 stops vision after 0.4 s (ev_control.cpp 79-89)
    max_age_s: float = 1.0
    origin_alt_m: float = 0.0  # altitude (AMSL) of the global origin sent with the field's lat/lon
    carry_forward: bool = True  # move a pose by PX4's displacement since its stamp (``carry_forward``)
    yaw: bool = False          # send the pose's heading too (a localizer that fits it)
    yaw_sigma_deg: float = 1.0  # its standard deviation where the pose gives none
    # a pose less sure than this (horizontal sigma, m) is not sent: honest radar fixes carry
    # 0.01-0.03 m, their error against SIH's truth is p95 0.05 m at the scan and 0.10-0.17 m on
    # arrival (s15 v12, v15); at a one-sided landing stop half the fixes carried 20 m (s15 w4)
    max_sigma_m: float = 0.3
    # send the localizer's velocity too (vision_velocity.VelocityFilter; EKF2_EV_CTRL bit 2 fuses it)
    velocity: bool = True

    def validate(self) -> None:
        if self.mode not in VISION_MODES:
            raise RefusedInputError(f"vision must be one of {', '.join(VISION_MODES)}, got {self.mode!r}")
        check_number("vision_max_age_s", self.max_age_s, 0.01, 10.0)
        check_number("vision_origin_alt_m", self.origin_alt_m, -500.0, 9000.0)
        check_number("vision_yaw_sigma_deg", self.yaw_sigma_deg, 0.01, 90.0)
        check_number("vision_max_sigma_m", self.max_sigma_m, 0.01, 100.0)


@dataclass(frozen=True)
class VisionPose:
    """The localizer's pose: field ENU metres, its x/y covariance (m^2), its stamp (s)."""

    x: float
    y: float
    z: float
    var_x: float
    var_y: float
    cov_xy: float
    stamp_s: float
    yaw: float = math.nan      # ENU heading (rad), NaN: none
    var_yaw: float = math.nan  # its variance (rad^2), NaN: none given


@dataclass(frozen=True)
class FieldBounds:
    """The field in ENU metres: [x0, x1] x [y0, y1]."""

    x0: float
    y0: float
    x1: float
    y1: float

    def contains(self, x: float, y: float, margin: float) -> bool:
        return self.x0 - margin <= x <= self.x1 + margin and self.y0 - margin <= y <= self.y1 + margin


@dataclass(frozen=True)
class Odometry:
    """The fields of one MAVLink ODOMETRY, in pymavlink's ``odometry_encode`` order."""

    time_usec: int
    x: float
    y: float
    z: float
    pose_covariance: tuple[float, ...]
    q: tuple[float, float, float, float] = (math.nan, 0.0, 0.0, 0.0)  # NED/FRD, NaN: no attitude
    velocity: tuple[float, float, float] | None = None  # NED m/s, None: none sent
    velocity_covariance: tuple[float, ...] = (math.nan,) + (0.0,) * 20
    reset_counter: int = 0  # a change makes EKF2 reset its position to this sample (``bridge_vision``)

    def encode(self, mav):  # mav: the link's pymavlink encoder
        nan = math.nan
        vel = self.velocity or (nan, nan, nan)
        child = MAV_FRAME_LOCAL_NED if self.velocity else MAV_FRAME_BODY_FRD
        return mav.odometry_encode(
            self.time_usec, MAV_FRAME_LOCAL_NED, child, self.x, self.y, self.z,
            list(self.q), vel[0], vel[1], vel[2], nan, nan, nan,
            list(self.pose_covariance), list(self.velocity_covariance),
            reset_counter=self.reset_counter % 256, estimator_type=MAV_ESTIMATOR_TYPE_VISION, quality=100)


def pose_covariance_ned(var_x: float, var_y: float, cov_xy: float, var_yaw: float = math.nan) -> tuple[float, ...]:
    """ENU x/y covariance -> the ODOMETRY upper triangle in NED (x north = ENU y); roll, pitch
    and yaw variances ``var_yaw`` (NaN: no attitude sent; PX4 takes the yaw only)."""
    cov = [0.0] * 21
    cov[0], cov[1], cov[6], cov[11] = var_y, cov_xy, var_x, HEIGHT_VARIANCE_M2
    cov[15] = cov[18] = cov[20] = var_yaw
    return tuple(cov)


def velocity_ned(v: Velocity) -> tuple[tuple[float, float, float], tuple[float, ...]]:
    """An ENU horizontal velocity -> ODOMETRY's NED velocity (vz 0) and its covariance triangle."""
    cov = [0.0] * 21
    cov[0], cov[6], cov[11] = v.var_vy, v.var_vx, VZ_VARIANCE_M2_S2
    return (v.vy, v.vx, 0.0), tuple(cov)


def check_velocity(v: Velocity) -> bool:
    """Finite, under 50 m/s, variances finite and non-negative: else not sent (the pose still is)."""
    values = (v.vx, v.vy, v.var_vx, v.var_vy)
    return all(math.isfinite(c) for c in values) and math.hypot(v.vx, v.vy) < 50.0 and min(v.var_vx, v.var_vy) >= 0


def check_pose(pose: VisionPose, now_s: float, max_age_s: float, bounds: FieldBounds) -> None:
    """VisionRefused (one line) unless the pose may go to the autopilot."""
    values = (pose.x, pose.y, pose.z, pose.var_x, pose.var_y, pose.cov_xy, pose.stamp_s)
    if not all(math.isfinite(v) for v in values):
        raise VisionRefused(f"pose not finite: x {pose.x}, y {pose.y}, z {pose.z}, "
                            f"var {pose.var_x}, {pose.var_y}, stamp {pose.stamp_s}")
    if not bounds.contains(pose.x, pose.y, FIELD_MARGIN_M):
        raise VisionRefused(f"pose ({pose.x:.6g}, {pose.y:.6g}) m is more than {FIELD_MARGIN_M:g} m "
                            "outside the field")
    if abs(pose.z) > 1e4:
        raise VisionRefused(f"pose z {pose.z:.6g} m is out of range")
    if pose.var_x < 0 or pose.var_y < 0 or pose.cov_xy * pose.cov_xy > pose.var_x * pose.var_y * (1 + 1e-9):
        raise VisionRefused(f"pose covariance is not one: var {pose.var_x:g}, {pose.var_y:g}, "
                            f"cov {pose.cov_xy:g}")
    if max(pose.var_x, pose.var_y) > 1e4:
        raise VisionRefused(f"pose variance {max(pose.var_x, pose.var_y):g} m^2 is out of range")
    age = now_s - pose.stamp_s
    if age > max_age_s:
        raise VisionStale(f"pose {age:.2f} s old (vision_max_age_s {max_age_s:g})")
    if age < -max_age_s:
        raise VisionStale(f"pose stamped {-age:.2f} s in the future")
    if math.isfinite(pose.yaw) and abs(pose.yaw) > 2 * math.pi or math.isinf(pose.yaw):
        raise VisionRefused(f"pose yaw {pose.yaw} rad is out of range")


def horizontal_sigma(var_x: float, var_y: float, cov_xy: float) -> float:
    """The standard deviation along the x/y covariance's least certain axis (m): the square root
    of its larger eigenvalue (NaN for a non-finite covariance)."""
    half_trace, half_diff = (var_x + var_y) / 2, (var_x - var_y) / 2
    return math.sqrt(max(half_trace + math.hypot(half_diff, cov_xy), 0.0))


def check_sigma(pose: VisionPose, max_sigma_m: float) -> None:
    """VisionUncertain where a checked pose's horizontal sigma exceeds ``max_sigma_m``."""
    sigma = horizontal_sigma(pose.var_x, pose.var_y, pose.cov_xy)
    if not sigma <= max_sigma_m:
        raise VisionUncertain(f"pose sigma {sigma:.3g} m above vision_max_sigma_m {max_sigma_m:g}")


def yaw_quaternion_ned(yaw_enu: float) -> tuple[float, float, float, float]:
    """An ENU heading as PX4's yaw-only attitude (body FRD in NED)."""
    yaw = yaw_enu_to_ned(yaw_enu)
    return math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)


def odometry_from_pose(pose: VisionPose, now_s: float, max_age_s: float, bounds: FieldBounds,
                       yaw_sigma_rad: float | None = None, velocity: Velocity | None = None) -> Odometry:
    """The ODOMETRY for a pose in field ENU, with its heading where ``yaw_sigma_rad`` is given
    (the pose's own yaw variance where it has one below that sigma's 100-fold) and ``velocity``
    where given and sound (``check_velocity``); VisionRefused for a pose that may not be sent."""
    check_pose(pose, now_s, max_age_s, bounds)
    north, east, down = enu_to_ned(pose.x, pose.y, pose.z)
    stamp = int(round(pose.stamp_s * 1e6))
    odo = Odometry(stamp, north, east, down, pose_covariance_ned(pose.var_x, pose.var_y, pose.cov_xy))
    if velocity is not None and check_velocity(velocity):
        vel, vel_cov = velocity_ned(velocity)
        odo = replace(odo, velocity=vel, velocity_covariance=vel_cov)
    if yaw_sigma_rad is None or not math.isfinite(pose.yaw):
        return odo
    var = pose.var_yaw if 0 <= pose.var_yaw < 100 * yaw_sigma_rad ** 2 else yaw_sigma_rad ** 2
    return replace(odo, pose_covariance=pose_covariance_ned(pose.var_x, pose.var_y, pose.cov_xy, var),
                   q=yaw_quaternion_ned(pose.yaw))


class Track:
    """PX4's own horizontal position (field ENU x, y: PX4's local frame is the vision frame) by
    wall-clock time, the last ``horizon_s`` of it; read back by linear interpolation."""

    def __init__(self, horizon_s: float = 2.0) -> None:
        self.horizon_s = horizon_s
        self._t: deque[float] = deque()
        self._xy: deque[tuple[float, float]] = deque()
        self._v: deque[tuple[float, float]] = deque()  # PX4's velocity (NaN where not given)
        # The link's thread adds while the vision sender's thread reads: the three deques are
        # seen together (cc40: _t one longer than _v mid-add, an IndexError killed the sender).
        self._lock = threading.RLock()

    def add(self, t: float, x: float, y: float, vx: float = math.nan, vy: float = math.nan) -> None:
        with self._lock:
            if not (math.isfinite(t) and math.isfinite(x) and math.isfinite(y)) or (self._t and t <= self._t[-1]):
                return  # out of order or not a position: PX4's stream is in order, so nothing is lost
            self._t.append(t)
            self._xy.append((x, y))
            self._v.append((vx, vy))
            while self._t and self._t[0] < t - self.horizon_s:
                self._t.popleft()
                self._xy.popleft()
                self._v.popleft()

    def velocity_at(self, t: float) -> tuple[float, float] | None:
        """PX4's own velocity at ``t`` (interpolated); None outside the history or where PX4's
        velocity was not given."""
        with self._lock:
            if not self._t or not self._t[0] <= t <= self._t[-1]:
                return None
            i = bisect.bisect_left(self._t, t)
            (ax, ay), (bx, by) = self._v[max(i - 1, 0)], self._v[i]
            f = 1.0 if i == 0 or self._t[i] == t else (t - self._t[i - 1]) / (self._t[i] - self._t[i - 1])
            v = (ax + f * (bx - ax), ay + f * (by - ay))
            return v if math.isfinite(v[0]) and math.isfinite(v[1]) else None

    def velocity_change(self, t0: float, t1: float | None = None) -> tuple[float, float] | None:
        """PX4's own velocity at ``t1`` (default: its latest sample) minus at ``t0``; None where
        either is not known."""
        with self._lock:
            then = self.velocity_at(t0)
            now = self.velocity_at(t1) if t1 is not None else (self.velocity_at(self._t[-1]) if self._t else None)
            if then is None or now is None:
                return None
            return now[0] - then[0], now[1] - then[1]

    def latest(self) -> tuple[float, tuple[float, float]] | None:
        with self._lock:
            return (self._t[-1], self._xy[-1]) if self._t else None

    def at(self, t: float) -> tuple[float, float] | None:
        """The position at ``t``; None outside the history."""
        with self._lock:
            if not self._t or not self._t[0] <= t <= self._t[-1]:
                return None
            i = bisect.bisect_left(self._t, t)
            if self._t[i] == t:
                return self._xy[i]
            t0, t1 = self._t[i - 1], self._t[i]
            (x0, y0), (x1, y1) = self._xy[i - 1], self._xy[i]
            f = (t - t0) / (t1 - t0)
            return x0 + f * (x1 - x0), y0 + f * (y1 - y0)


CARRY_SIGMA_M_S = 0.3  # PX4's velocity error with vision (s15: p50 0.14-0.17, p95 0.32-0.41 m/s)


def carry_forward(pose: VisionPose, track: Track, now_s: float, max_speed_m_s: float) -> VisionPose:
    """The pose moved by PX4's displacement from its stamp to PX4's latest position, stamped
    ``now_s``, its variance grown by PX4's velocity error over that time; unchanged where the
    track does not cover the stamp, or where the displacement is faster than ``max_speed_m_s``
    (PX4 dead-reckoning before it fuses vision: not a motion)."""
    then, latest = track.at(pose.stamp_s), track.latest()
    if then is None or latest is None:
        return pose
    dt = max(latest[0] - pose.stamp_s, 0.0)
    dx, dy = latest[1][0] - then[0], latest[1][1] - then[1]
    if math.hypot(dx, dy) > max_speed_m_s * dt + 0.05:
        return pose
    grown = (CARRY_SIGMA_M_S * max(now_s - pose.stamp_s, 0.0)) ** 2
    return replace(pose, x=pose.x + dx, y=pose.y + dy, stamp_s=now_s,
                   var_x=pose.var_x + grown, var_y=pose.var_y + grown)


def carry_velocity(v: Velocity, track: Track, now_s: float) -> Velocity:
    """The velocity moved by PX4's own change of velocity from its stamp to PX4's latest sample
    (its IMU sees a turn at once; a velocity 60-100 ms old is off p95 0.55-0.62 m/s in a turn
    uncarried, 0.41-0.46 carried: s17 s11, s12), stamped ``now_s``; unchanged where the track
    does not cover the stamp or has no velocity."""
    dv = track.velocity_change(v.stamp_s)
    if dv is None:
        return v
    return replace(v, vx=v.vx + dv[0], vy=v.vy + dv[1], stamp_s=now_s)


def vision_wanted(mode: str, ev_ctrl: float | None) -> tuple[bool, str]:
    """Whether to stream, and why: ``on`` always, ``off`` never, ``auto`` when PX4's
    EKF2_EV_CTRL fuses horizontal position (bit 0); an unread EKF2_EV_CTRL is no."""
    if mode == "on":
        return True, "vision on"
    if mode == "off":
        return False, "vision off"
    if ev_ctrl is None:
        return False, "vision auto: EKF2_EV_CTRL not read, not sent"
    fuses = bool(int(ev_ctrl) & EV_CTRL_HPOS)
    return fuses, (f"vision auto: EKF2_EV_CTRL {int(ev_ctrl)} "
                   + ("fuses horizontal position: sent" if fuses else "fuses no horizontal position: not sent"))


def origin_message(mav, target_system: int, origin: GeoPoint):
    """SET_GPS_GLOBAL_ORIGIN for the field's geodetic origin (altitude in mm)."""
    return mav.set_gps_global_origin_encode(target_system, origin.lat_e7, origin.lon_e7,
                                            int(round(origin.alt_m * 1000.0)))


def origin_matches(lat_e7: int, lon_e7: int, origin: GeoPoint) -> bool:
    """PX4's GPS_GLOBAL_ORIGIN is the one sent (within the 1e-7 degree encoding)."""
    return abs(lat_e7 - origin.lat_e7) <= ORIGIN_TOLERANCE_E7 and abs(lon_e7 - origin.lon_e7) <= ORIGIN_TOLERANCE_E7
