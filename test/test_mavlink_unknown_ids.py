"""Frames of a message id the dialect lacks: counted apart (rx_unknown_msgid, their ids named,
bounded), never delivered, never bad frames."""

from __future__ import annotations

import struct

from skypilot.mavlink.codec import MAX_UNKNOWN_IDS, FrameCodec, new_mavlink


def _frame(msg_id: int, seq: int = 0) -> bytes:
    """A MAVLink 2 frame from sysid 1 compid 1 with a 4-byte payload (the CRC is not checked
    for an id the dialect lacks: it has no CRC extra for it)."""
    payload = b"\x01\x02\x03\x04"
    header = struct.pack("<BBBBBBB", 0xFD, len(payload), 0, 0, seq, 1, 1)
    return header + msg_id.to_bytes(3, "little") + payload + b"\x00\x00"


def test_unknown_ids_counted_apart_named_and_bounded():
    codec = FrameCodec(new_mavlink(1, 191))
    good = FrameCodec(new_mavlink(1, 1))
    hb = good.pack(good.mav.heartbeat_encode(2, 12, 0, 0, 4))
    assert [m.get_type() for m in codec.unpack(_frame(436) + hb + _frame(8))] == ["HEARTBEAT"]
    assert codec.stats.rx_unknown_msgid == 2 and codec.stats.unknown_msgids == "8, 436"
    for i in range(100):  # a flood of made-up ids: all counted, only the first few named
        assert codec.unpack(_frame(20000 + i, i % 256)) == []
    assert codec.stats.rx_unknown_msgid == 102
    assert len(codec.stats.unknown_msgids.split(", ")) == MAX_UNKNOWN_IDS
    assert codec.stats.rx_bad_frames == 0 and codec.stats.rx_messages == 1
