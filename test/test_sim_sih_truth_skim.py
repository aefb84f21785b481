"""TruthStream's header skim (sih_truth.other_frames): SIH's truth link carries HIL_ACTUATOR_CONTROLS
at 200 Hz beside the 25 Hz HIL_STATE_QUATERNION; datagrams of other whole frames are counted from
their headers, never parsed byte by byte, and anything else still goes through the codec."""

from __future__ import annotations

import time

from pymavlink.dialects.v10 import common as mavlink1
from test_sim_sih_truth import FIELD, MAV, frame, hil

from skypilot.sim.sih_truth import TruthDecoder, TruthStream, other_frames


def actuators() -> bytes:
    return frame(MAV.hil_actuator_controls_encode(0, [0.5] * 16, 1, 0))


def test_a_datagram_of_other_frames_is_counted_from_the_headers_and_not_parsed():
    s = TruthStream(TruthDecoder(FIELD))
    assert other_frames(actuators()) == 1 and other_frames(actuators() * 3) == 3
    assert s.feed(actuators() * 3) == []
    assert s.other == 3 and s.stats.rx_messages == 0  # the codec never saw them
    assert s.stats.rx_bytes == 3 * len(actuators())


def test_a_truth_frame_anywhere_in_the_datagram_is_parsed_as_before():
    s = TruthStream(TruthDecoder(FIELD))
    assert other_frames(actuators() + frame(hil(north=2.0))) == 0
    poses = s.feed(actuators() + frame(hil(north=2.0)) + actuators())
    assert [round(p.y, 1) for p in poses] == [3.0] and s.other == 2


def test_bytes_that_are_no_whole_frames_go_to_the_codec():
    s = TruthStream(TruthDecoder(FIELD))
    for bad in (actuators()[:-3], actuators() + b"\x00junk", b"\xfd\x01"):
        assert other_frames(bad) == 0
    s.feed(actuators()[:-3])
    assert s.stats.rx_truncated == 1


def test_mavlink1_frames_and_signed_mavlink2_frames_are_read_by_their_headers():
    m1 = mavlink1.MAVLink(None, 1, 1)
    assert other_frames(bytes(m1.heartbeat_encode(2, 12, 0, 0, 4).pack(m1))) == 1
    signed = bytearray(actuators())
    signed[2] |= 1  # the incompatibility flag of a signed frame: 13 more bytes of signature
    assert other_frames(bytes(signed) + bytes(13)) == 1 and other_frames(bytes(signed)) == 0


def test_skimming_costs_a_fraction_of_parsing():
    data = actuators()
    parsed, skimmed = TruthStream(TruthDecoder(FIELD)), TruthStream(TruthDecoder(FIELD))
    t0 = time.process_time()
    for _ in range(400):
        list(parsed.codec.unpack(data))
    t1 = time.process_time()
    for _ in range(400):
        skimmed.feed(data)
    t2 = time.process_time()
    assert skimmed.other == 400
    assert (t2 - t1) < 0.5 * (t1 - t0), (t1 - t0, t2 - t1)
