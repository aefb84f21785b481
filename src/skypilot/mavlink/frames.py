"""Frames: grid cells <-> field ENU metres <-> PX4 local NED <-> WGS-84 lat/lon.

* Cells are (x east, y north) integers; cell (0, 0)'s south-west corner sits at ``origin``
  (ENU metres) and a cell is ``resolution`` metres wide (same convention as GridMap).
* ENU <-> NED: x_n = y_e, y_n = x_e, z_n = -z_e; yaw_ned = pi/2 - yaw_enu (REP-103 / PX4 docs).
* Body: PX4 attitude is FRD in NED; ROS wants FLU in ENU (roll kept, pitch and yaw change).
* Geodetic: azimuthal equidistant projection about a reference point, the projection PX4's
  navigator uses for its local frame; on a 20 m field its error is far below a centimetre, so
  the round trip is dominated by the 1e-7 degree (about 1.1 cm) integer encoding of lat/lon.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from skypilot.errors import RefusedInputError

EARTH_RADIUS_M = 6371000.0  # PX4 CONSTANTS_RADIUS_OF_EARTH


@dataclass(frozen=True)
class GeoPoint:
    lat_deg: float
    lon_deg: float
    alt_m: float = 0.0  # AMSL

    @property
    def lat_e7(self) -> int:
        return int(round(self.lat_deg * 1e7))

    @property
    def lon_e7(self) -> int:
        return int(round(self.lon_deg * 1e7))

    @staticmethod
    def from_e7(lat_e7: int, lon_e7: int, alt_m: float = 0.0) -> GeoPoint:
        return GeoPoint(lat_e7 / 1e7, lon_e7 / 1e7, alt_m)


def parse_latlon(text: str, name: str = "origin") -> GeoPoint:
    """``"47.397742,8.545594"`` (optionally ``,ALT``) -> GeoPoint; RefusedInputError (naming
    ``name``) otherwise, NaN and infinities included."""
    parts = [p.strip() for p in text.split(",")]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise RefusedInputError(f"{name} must be LAT,LON[,ALT] in degrees, got {text!r}") from None
    if len(values) not in (2, 3) or not -90 <= values[0] <= 90 or not -180 <= values[1] <= 180 \
            or not all(math.isfinite(v) for v in values) or (len(values) == 3 and abs(values[2]) > 1e5):
        raise RefusedInputError(f"{name} must be LAT,LON[,ALT] in degrees (ALT in metres), got {text!r}")
    return GeoPoint(*values)


@dataclass(frozen=True)
class LocalProjection:
    """North/east metres about ``ref`` (azimuthal equidistant)."""

    ref: GeoPoint

    def project(self, lat_deg: float, lon_deg: float) -> tuple[float, float]:
        lat0, lon0 = math.radians(self.ref.lat_deg), math.radians(self.ref.lon_deg)
        lat, lon = math.radians(lat_deg), math.radians(lon_deg)
        cos_dlon = math.cos(lon - lon0)
        arg = math.sin(lat0) * math.sin(lat) + math.cos(lat0) * math.cos(lat) * cos_dlon
        c = math.acos(max(-1.0, min(1.0, arg)))
        k = c / math.sin(c) if abs(c) > 1e-12 else 1.0
        north = k * (math.cos(lat0) * math.sin(lat) - math.sin(lat0) * math.cos(lat) * cos_dlon)
        east = k * math.cos(lat) * math.sin(lon - lon0)
        return north * EARTH_RADIUS_M, east * EARTH_RADIUS_M

    def reproject(self, north_m: float, east_m: float) -> tuple[float, float]:
        lat0, lon0 = math.radians(self.ref.lat_deg), math.radians(self.ref.lon_deg)
        x, y = north_m / EARTH_RADIUS_M, east_m / EARTH_RADIUS_M
        c = math.hypot(x, y)
        if c < 1e-15:
            return self.ref.lat_deg, self.ref.lon_deg
        sin_c, cos_c = math.sin(c), math.cos(c)
        lat = math.asin(cos_c * math.sin(lat0) + x * sin_c * math.cos(lat0) / c)
        lon = lon0 + math.atan2(y * sin_c, c * math.cos(lat0) * cos_c - x * math.sin(lat0) * sin_c)
        return math.degrees(lat), math.degrees(lon)


# --- ENU <-> NED -------------------------------------------------------------------------

def enu_to_ned(x_e: float, y_n: float, z_u: float) -> tuple[float, float, float]:
    return y_n, x_e, -z_u


def ned_to_enu(north: float, east: float, down: float) -> tuple[float, float, float]:
    return east, north, -down


def wrap_pi(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def yaw_enu_to_ned(yaw_enu: float) -> float:
    return wrap_pi(math.pi / 2 - yaw_enu)


def yaw_ned_to_enu(yaw_ned: float) -> float:
    return wrap_pi(math.pi / 2 - yaw_ned)


Quat = tuple[float, float, float, float]  # (w, x, y, z)


def quat_multiply(a: Quat, b: Quat) -> Quat:
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def quat_from_euler(roll: float, pitch: float, yaw: float) -> Quat:
    """Z-Y-X (yaw, pitch, roll) Euler angles -> quaternion (w, x, y, z)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def euler_from_quat(q: Quat) -> tuple[float, float, float]:
    w, x, y, z = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


_S = math.sqrt(0.5)
_Q_NED_TO_ENU: Quat = (0.0, _S, _S, 0.0)  # rotation that maps NED axes onto ENU axes
_Q_FRD_TO_FLU: Quat = (0.0, 1.0, 0.0, 0.0)  # pi about body x


def attitude_ned_frd_to_enu_flu(q_ned_frd: Quat) -> Quat:
    """PX4 attitude (body FRD in world NED) -> ROS attitude (body FLU in world ENU)."""
    q = quat_multiply(quat_multiply(_Q_NED_TO_ENU, q_ned_frd), _Q_FRD_TO_FLU)
    n = math.sqrt(sum(c * c for c in q)) or 1.0
    w, x, y, z = (c / n for c in q)
    return (w, x, y, z) if w >= 0 else (-w, -x, -y, -z)


def attitude_enu_from_px4_euler(roll: float, pitch: float, yaw: float) -> Quat:
    """ATTITUDE message (roll, pitch, yaw in NED/FRD) -> ENU/FLU quaternion."""
    return attitude_ned_frd_to_enu_flu(quat_from_euler(roll, pitch, yaw))


# --- cells and the field ------------------------------------------------------------------

def cell_to_enu(cell: tuple[int, int], resolution: float,
                origin: tuple[float, float] = (0.0, 0.0)) -> tuple[float, float]:
    """Centre of a cell in ENU metres."""
    return origin[0] + (cell[0] + 0.5) * resolution, origin[1] + (cell[1] + 0.5) * resolution


def enu_to_cell(x: float, y: float, resolution: float,
                origin: tuple[float, float] = (0.0, 0.0)) -> tuple[int, int]:
    return math.floor((x - origin[0]) / resolution), math.floor((y - origin[1]) / resolution)


@dataclass(frozen=True)
class FieldFrame:
    """Where the field is: the grid (resolution, ENU origin of cell (0,0)'s SW corner) and the
    geodetic point that is ENU (0, 0, 0). Altitude references are relative to that point."""

    geo_origin: GeoPoint
    resolution: float = 2.0
    origin: tuple[float, float] = (0.0, 0.0)

    @property
    def projection(self) -> LocalProjection:
        return LocalProjection(self.geo_origin)

    def cell_to_enu(self, cell: tuple[int, int]) -> tuple[float, float]:
        return cell_to_enu(cell, self.resolution, self.origin)

    def enu_to_cell(self, x: float, y: float) -> tuple[int, int]:
        return enu_to_cell(x, y, self.resolution, self.origin)

    def enu_to_geo(self, x: float, y: float) -> tuple[float, float]:
        return self.projection.reproject(y, x)

    def geo_to_enu(self, lat_deg: float, lon_deg: float) -> tuple[float, float]:
        north, east = self.projection.project(lat_deg, lon_deg)
        return east, north

    def cell_to_geo(self, cell: tuple[int, int]) -> tuple[float, float]:
        return self.enu_to_geo(*self.cell_to_enu(cell))


@dataclass(frozen=True)
class LocalFrameLink:
    """Ties the field ENU frame to PX4's local NED frame using HOME_POSITION, which carries
    home both as lat/lon and as local NED: field ENU p -> NED = home_ned + offset + enu_to_ned(p)."""

    field: FieldFrame
    home: GeoPoint
    home_ned: tuple[float, float, float]

    @property
    def origin_ned(self) -> tuple[float, float, float]:
        """PX4 local NED of the field's ENU origin (at home altitude)."""
        north, east = LocalProjection(self.home).project(self.field.geo_origin.lat_deg,
                                                         self.field.geo_origin.lon_deg)
        return self.home_ned[0] + north, self.home_ned[1] + east, self.home_ned[2]

    def enu_to_local_ned(self, x: float, y: float, z: float) -> tuple[float, float, float]:
        o = self.origin_ned
        n, e, d = enu_to_ned(x, y, z)
        return o[0] + n, o[1] + e, o[2] + d

    def local_ned_to_enu(self, north: float, east: float, down: float) -> tuple[float, float, float]:
        o = self.origin_ned
        return ned_to_enu(north - o[0], east - o[1], down - o[2])
