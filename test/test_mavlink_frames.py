"""Frames, PX4 modes and URL parsing: pure functions, no sockets."""

import math

import pytest

from skypilot.errors import RefusedInputError
from skypilot.mavlink import frames as F
from skypilot.mavlink import px4
from skypilot.mavlink.transport import parse_url


def test_enu_ned_axes_swap_and_down_is_minus_up():
    assert F.enu_to_ned(1.0, 2.0, 3.0) == (2.0, 1.0, -3.0)
    assert F.ned_to_enu(*F.enu_to_ned(1.0, 2.0, 3.0)) == (1.0, 2.0, 3.0)


@pytest.mark.parametrize("yaw_enu_deg, yaw_ned_deg", [(0, 90), (90, 0), (180, -90), (-90, 180)])
def test_yaw_conversion_at_cardinal_headings(yaw_enu_deg, yaw_ned_deg):
    # ENU yaw 0 = facing east = NED yaw 90; ENU 90 = north = NED 0; ENU 180 = west = NED -90
    got = math.degrees(F.yaw_enu_to_ned(math.radians(yaw_enu_deg)))
    assert math.isclose(F.wrap_pi(math.radians(got - yaw_ned_deg)), 0.0, abs_tol=1e-9)
    back = F.yaw_ned_to_enu(math.radians(yaw_ned_deg))
    assert math.isclose(F.wrap_pi(back - math.radians(yaw_enu_deg)), 0.0, abs_tol=1e-9)


@pytest.mark.parametrize("yaw_ned_deg", [0.0, 90.0, 180.0, -45.0])
@pytest.mark.parametrize("roll_deg, pitch_deg", [(0, 0), (10, 0), (0, 15), (5, -20)])
def test_attitude_ned_frd_to_enu_flu(yaw_ned_deg, roll_deg, pitch_deg):
    r, p, y = map(math.radians, (roll_deg, pitch_deg, yaw_ned_deg))
    q = F.attitude_enu_from_px4_euler(r, p, y)
    er, ep, ey = F.euler_from_quat(q)
    # FLU/ENU: roll kept, pitch negated (nose-up is negative about a left-pointing y), yaw = pi/2 - yaw
    assert math.isclose(er, r, abs_tol=1e-9)
    assert math.isclose(ep, -p, abs_tol=1e-9)
    assert math.isclose(F.wrap_pi(ey - (math.pi / 2 - y)), 0.0, abs_tol=1e-9)


def test_facing_north_in_ned_is_yaw_90_in_enu_quaternion():
    q = F.attitude_enu_from_px4_euler(0.0, 0.0, 0.0)
    s = math.sqrt(0.5)
    assert all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(q, (s, 0.0, 0.0, s)))


def test_geodetic_round_trip_through_int_encoding_under_5cm():
    origin = F.GeoPoint(47.397742, 8.545594, 488.0)
    field = F.FieldFrame(origin, resolution=2.0, origin=(0.0, 0.0))
    worst = 0.0
    for cx in range(10):
        for cy in range(10):
            x, y = field.cell_to_enu((cx, cy))
            lat, lon = field.enu_to_geo(x, y)
            lat_i, lon_i = int(round(lat * 1e7)), int(round(lon * 1e7))  # the wire format
            bx, by = field.geo_to_enu(lat_i / 1e7, lon_i / 1e7)
            worst = max(worst, math.hypot(bx - x, by - y))
    assert worst < 0.05
    # and the projection itself is exact well below a millimetre
    lat, lon = field.enu_to_geo(123.4, -56.7)
    bx, by = field.geo_to_enu(lat, lon)
    assert math.hypot(bx - 123.4, by + 56.7) < 1e-6


def test_projection_scale_is_metres():
    proj = F.LocalProjection(F.GeoPoint(0.0, 0.0))
    north, east = proj.project(1.0, 0.0)  # one degree of latitude
    assert math.isclose(north, F.EARTH_RADIUS_M * math.pi / 180, rel_tol=1e-9)
    assert abs(east) < 1e-6


def test_cells_and_enu_centres_with_offset_origin():
    assert F.cell_to_enu((0, 0), 2.0) == (1.0, 1.0)
    assert F.cell_to_enu((3, 1), 2.0, origin=(-10.0, 5.0)) == (-3.0, 8.0)
    assert F.enu_to_cell(-3.0, 8.0, 2.0, origin=(-10.0, 5.0)) == (3, 1)
    assert F.enu_to_cell(-0.1, 0.1, 2.0) == (-1, 0)


def test_local_frame_link_places_field_relative_to_home_ned():
    home = F.GeoPoint(47.0, 8.0, 400.0)
    field = F.FieldFrame(home, 2.0)
    link = F.LocalFrameLink(field, home, home_ned=(5.0, -3.0, -1.0))
    ned = link.enu_to_local_ned(2.0, 4.0, 0.8)
    assert ned == pytest.approx((9.0, -1.0, -1.8))
    assert link.local_ned_to_enu(*ned) == pytest.approx((2.0, 4.0, 0.8))


def test_parse_latlon():
    assert F.parse_latlon("47.1, 8.2") == F.GeoPoint(47.1, 8.2, 0.0)
    with pytest.raises(RefusedInputError):
        F.parse_latlon("north")
    with pytest.raises(RefusedInputError):
        F.parse_latlon("95,8")


@pytest.mark.parametrize("name, main, sub", [
    ("OFFBOARD", 6, 0), ("AUTO.MISSION", 4, 4), ("AUTO.LOITER", 4, 3), ("AUTO.RTL", 4, 5),
    ("AUTO.LAND", 4, 6), ("POSCTL", 3, 0)])
def test_px4_custom_mode_round_trip(name, main, sub):
    mode = px4.px4_mode(name)
    assert mode.custom_mode == (main << 16) | (sub << 24)
    assert px4.decode_custom_mode(mode.custom_mode) == (main, sub)
    assert px4.mode_name(mode.custom_mode) == name
    assert mode.set_mode_params() == (1.0, float(main), float(sub))


def test_px4_mode_aliases_and_unknown():
    assert px4.px4_mode("hold").name == "AUTO.LOITER"
    assert px4.px4_mode("mission").name == "AUTO.MISSION"
    assert px4.mode_name((4 << 16) | (9 << 24)) == "UNKNOWN(4,9)"
    with pytest.raises(RefusedInputError):
        px4.px4_mode("warp")


def test_parse_url_forms():
    assert parse_url("udpin:0.0.0.0:14540").scheme == "udpin"
    assert parse_url("udp:127.0.0.1:14540").scheme == "udpin"
    u = parse_url("udpout:10.0.0.2:14557")
    assert (u.scheme, u.host, u.port) == ("udpout", "10.0.0.2", 14557)
    s = parse_url("/dev/ttyACM0:921600")
    assert (s.scheme, s.device, s.baud) == ("serial", "/dev/ttyACM0", 921600)
    for bad in ("tcp:1.2.3.4:5760", "udpout:host:0", "udpin:host", "udpin:h:99999"):
        with pytest.raises(RefusedInputError):
            parse_url(bad)
