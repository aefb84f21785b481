"""skypilot.sim.sih_truth: PX4 SIH's HIL_STATE_QUATERNION -> the true pose in the field's ENU frame.

The messages are encoded here as SIH writes them (sih.cpp publish_ground_truth: lat = LAT0 +
deg(north / R), lon = LON0 + deg(east / R) / cos(LAT0), alt = H0 - z; HIL_STATE_QUATERNION.hpp:
lat / lon e7, alt mm, velocities cm/s NED), with SIH's home where scripts/px4_sitl.sh puts it."""

from __future__ import annotations

import math

import pytest
from pymavlink.dialects.v20 import common as mavlink2

from skypilot.errors import RefusedInputError
from skypilot.mavlink.frames import FieldFrame, euler_from_quat
from skypilot.sim.sih_truth import SIH_GROUND_ALT_M, TruthDecoder, TruthError, TruthStream
from skypilot.sim.sim_config import PX4_SITL_HOME

R = 6371000.0  # PX4 CONSTANTS_RADIUS_OF_EARTH
SIH_LAT0, SIH_LON0 = 47.3977510, 8.5456073  # px4_sitl.sh PX4_HOME_LAT / LON: cell (0, 0)'s centre
FIELD = FieldFrame(geo_origin=PX4_SITL_HOME)
MAV = mavlink2.MAVLink(None, 1, 1)


def hil(north=0.0, east=0.0, height=0.0, yaw_ned=0.0, v_ned_cm_s=(0, 0, 0), q=None, lat_e7=None):
    lat = SIH_LAT0 + math.degrees(north / R)
    lon = SIH_LON0 + math.degrees(east / R) / math.cos(math.radians(SIH_LAT0))
    q = q if q is not None else [math.cos(yaw_ned / 2), 0.0, 0.0, math.sin(yaw_ned / 2)]
    return MAV.hil_state_quaternion_encode(
        123456, q, 0.0, 0.0, 0.0, int(round(lat * 1e7)) if lat_e7 is None else lat_e7, int(round(lon * 1e7)),
        int(round((SIH_GROUND_ALT_M + height) * 1000)), *v_ned_cm_s, 0, 0, 0, 0, 0)


def frame(msg) -> bytes:
    return bytes(msg.pack(MAV))


def test_sih_home_is_the_centre_of_cell_0_0_and_a_truth_north_east_lands_where_sih_put_it():
    d = TruthDecoder(FIELD)
    home = d.decode(hil())
    assert home.x == pytest.approx(1.0, abs=0.02) and home.y == pytest.approx(1.0, abs=0.02)
    assert FIELD.enu_to_cell(home.x, home.y) == (0, 0)
    p = d.decode(hil(north=7.3, east=12.6, height=0.8))
    assert (p.x, p.y, p.z) == (pytest.approx(13.6, abs=0.02), pytest.approx(8.3, abs=0.02),
                               pytest.approx(0.8, abs=0.001))
    assert FIELD.enu_to_cell(p.x, p.y) == (6, 4)
    assert p.time_usec == 123456


def test_attitude_and_velocity_turn_from_ned_frd_into_enu_flu():
    d = TruthDecoder(FIELD)
    east_facing = d.decode(hil(yaw_ned=math.pi / 2, v_ned_cm_s=(100, -200, -50)))
    assert euler_from_quat(east_facing.q)[2] == pytest.approx(0.0, abs=1e-6)  # ENU yaw 0 = east
    north_facing = d.decode(hil(yaw_ned=0.0))
    assert euler_from_quat(north_facing.q)[2] == pytest.approx(math.pi / 2, abs=1e-6)
    assert east_facing.velocity == pytest.approx((-2.0, 1.0, 0.5))  # east, north, up


@pytest.mark.parametrize("kwargs,says", [
    ({"q": [math.nan, 0.0, 0.0, 1.0]}, "not finite"),
    ({"q": [math.inf, 0.0, 0.0, 0.0]}, "not finite"),
    ({"q": [0.0, 0.0, 0.0, 0.0]}, "norm 0.000"),  # what SIH sends before its attitude exists
    ({"lat_e7": 0}, "from the field's origin"),  # no global position yet: lat 0
    ({"north": 5000.0}, "from the field's origin"),
    ({"height": 5000.0}, "from the field's origin"),
    ({"lat_e7": 2_000_000_000}, "is not a position"),
    ({"v_ned_cm_s": (20000, 20000, 0)}, "beyond 100 m/s"),
])
def test_a_truth_that_cannot_be_the_vehicle_is_refused_naming_the_field(kwargs, says):
    with pytest.raises(TruthError, match="HIL_STATE_QUATERNION") as exc:
        TruthDecoder(FIELD).decode(hil(**kwargs))
    assert says in str(exc.value)
    assert isinstance(exc.value, RefusedInputError)


def test_a_message_without_the_fields_is_refused_not_raised_as_something_else():
    with pytest.raises(TruthError, match="malformed"):
        TruthDecoder(FIELD).decode(object())


def test_the_stream_decodes_datagrams_and_counts_stray_bytes_other_messages_and_refusals():
    s = TruthStream(TruthDecoder(FIELD))
    good = frame(hil(north=2.0))
    assert [round(p.y, 1) for p in s.feed(good)] == [3.0]
    assert s.feed(b"\x00garbage that is no frame\xff" * 3) == []
    assert s.stats.rx_garbage > 0
    assert s.feed(good[:20]) == []  # truncated: counted, and the next datagram is whole again
    assert s.stats.rx_truncated == 1
    assert len(s.feed(good + frame(hil(east=4.0)))) == 2  # two frames in one datagram
    assert s.feed(frame(MAV.heartbeat_encode(2, 12, 0, 0, 4))) == []
    assert s.feed(frame(hil(q=[math.nan, 0.0, 0.0, 1.0]))) == []
    assert (s.poses, s.other, s.refused) == (3, 1, 1)
    assert "not finite" in s.last_refusal
    assert s.feed(b"") == [] and s.poses == 3
