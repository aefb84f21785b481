"""The simulated PX4's heading error (``TelemetryMixin.heading_error_rad``): what it reports as its yaw
(ATTITUDE, GLOBAL_POSITION_INT's hdg) is off its true heading by it, while it flies by the truth. s21 m7
on PX4 SIH, GNSS off: PX4's yaw jumped 13.8 deg off SIH's truth within one scan and the radar localizer,
fitting with PX4's yaw, lost its lock for 7 s (docs/px4_vision.md section 13). Stepped by hand."""

from __future__ import annotations

import math

import pytest
from pymavlink.dialects.v20 import common as mavlink2
from test_sim_vision import run, vehicle

READER = mavlink2.MAVLink(None)


def _reported(sent: list, kind: str):
    msgs = [READER.decode(bytearray(m.pack(mavlink2.MAVLink(None, 1, 1)))) for m in sent]
    return [m for m in msgs if m.get_type() == kind][-1]


def test_the_reported_yaw_carries_the_heading_error_and_the_truth_does_not() -> None:
    v, sent = vehicle()
    run(v, 1.0)
    v.yaw = math.radians(95.0)
    v._send_attitude()
    v._send_global_position()
    assert math.degrees(_reported(sent, "ATTITUDE").yaw) == pytest.approx(95.0, abs=1e-3)
    v.heading_error_rad = math.radians(13.8)  # m7's jump
    v._send_attitude()
    v._send_global_position()
    assert math.degrees(_reported(sent, "ATTITUDE").yaw) == pytest.approx(108.8, abs=1e-3)
    assert _reported(sent, "GLOBAL_POSITION_INT").hdg == 10880
    assert math.degrees(v.yaw) == pytest.approx(95.0, abs=1e-3)  # the vehicle's own heading: the radar's

