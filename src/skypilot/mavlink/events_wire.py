"""The MAVLink events messages pymavlink 2.4.50 lacks: EVENT (410), CURRENT_EVENT_SEQUENCE
(411), REQUEST_EVENT (412), RESPONSE_EVENT_ERROR (413), as common.xml defines them.

Without them pymavlink cannot decode PX4's EVENT frames (the link would count them as
``rx_unknown_msgid``), and with them PX4's reasons. ``register()`` adds the four to pymavlink's common
dialect so the link decodes them like any other message; the CRC extra byte of each is
computed from its definition the way mavgen does (EVENT's is 160, as in the C headers).
"""

from __future__ import annotations

import struct

from pymavlink.dialects.v20 import common as mavlink2
from pymavlink.generator.mavcrc import x25crc

_SIZES = {"uint8_t": 1, "uint16_t": 2, "uint32_t": 4}
_FORMATS = {"uint8_t": "B", "uint16_t": "H", "uint32_t": "I"}

# (name, C type, array length) in common.xml's order
_DEFS: dict[int, tuple[str, list[tuple[str, str, int]]]] = {
    410: ("EVENT", [("destination_component", "uint8_t", 0), ("destination_system", "uint8_t", 0),
                    ("id", "uint32_t", 0), ("event_time_boot_ms", "uint32_t", 0),
                    ("sequence", "uint16_t", 0), ("log_levels", "uint8_t", 0),
                    ("arguments", "uint8_t", 40)]),
    411: ("CURRENT_EVENT_SEQUENCE", [("sequence", "uint16_t", 0), ("flags", "uint8_t", 0)]),
    412: ("REQUEST_EVENT", [("target_system", "uint8_t", 0), ("target_component", "uint8_t", 0),
                           ("first_sequence", "uint16_t", 0), ("last_sequence", "uint16_t", 0)]),
    413: ("RESPONSE_EVENT_ERROR", [("target_system", "uint8_t", 0), ("target_component", "uint8_t", 0),
                                  ("sequence", "uint16_t", 0),
                                  ("sequence_oldest_available", "uint16_t", 0), ("reason", "uint8_t", 0)]),
}
MAV_EVENT_CURRENT_SEQUENCE_FLAGS_RESET = 1
MAV_EVENT_ERROR_REASON_UNAVAILABLE = 0


def _wire(fields: list[tuple[str, str, int]]) -> list[tuple[str, str, int]]:
    # MAVLink 2 sends fields sorted by type size, largest first (stable for equal sizes)
    return sorted(fields, key=lambda f: -_SIZES[f[1]])


def crc_extra(name: str, fields: list[tuple[str, str, int]]) -> int:
    crc = x25crc()
    crc.accumulate_str(name + " ")
    for fname, ctype, length in _wire(fields):
        crc.accumulate_str(ctype + " ")
        crc.accumulate_str(fname + " ")
        if length:
            crc.accumulate([length])
    return (crc.crc & 0xFF) ^ (crc.crc >> 8)


def _make(msg_id: int, name: str, fields: list[tuple[str, str, int]]) -> type:
    wire = _wire(fields)
    fmt = "<" + "".join(f"{n}s" if n else _FORMATS[t] for _, t, n in wire)
    names = [f[0] for f in fields]
    extra = crc_extra(name, fields)

    def __init__(self, *args, **kw) -> None:
        mavlink2.MAVLink_message.__init__(self, msg_id, name)
        self._fieldnames = names
        self._instance_field = None
        self._instance_offset = -1
        values = dict(zip(names, args), **kw)
        for fname, _, length in fields:
            value = values.get(fname, b"" if length else 0)
            if length:
                value = bytes(value)
            setattr(self, fname, value)

    def pack(self, mav, force_mavlink1: bool = False) -> bytes:
        payload = struct.pack(fmt, *(getattr(self, f) if not n else bytes(getattr(self, f)).ljust(n, b"\x00")
                                     for f, _, n in wire))
        return self._pack(mav, extra, payload, force_mavlink1=force_mavlink1)

    attrs = {"id": msg_id, "msgname": name, "fieldnames": names,
             "ordered_fieldnames": [f[0] for f in wire], "fieldtypes": [f[1] for f in fields],
             "fielddisplays_by_name": {}, "fieldenums_by_name": {}, "fieldunits_by_name": {},
             "native_format": bytearray(fmt.encode()), "orders": [wire.index(f) for f in fields],
             "lengths": [1] * len(fields), "array_lengths": [f[2] for f in wire],
             "crc_extra": extra, "unpacker": struct.Struct(fmt), "instance_field": None,
             "instance_offset": -1, "__init__": __init__, "pack": pack,
             "name": name}  # pymavlink's older spelling of msgname
    return type(f"MAVLink_{name.lower()}_message", (mavlink2.MAVLink_message,), attrs)


MESSAGES: dict[int, type] = {mid: _make(mid, name, fields) for mid, (name, fields) in _DEFS.items()}
EventMessage, CurrentEventSequence, RequestEvent, ResponseEventError = (MESSAGES[i] for i in (410, 411, 412, 413))


def register() -> None:
    """Teach pymavlink's common dialect these messages (idempotent; the real ones win if a
    newer pymavlink has them)."""
    for mid, cls in MESSAGES.items():
        mavlink2.mavlink_map.setdefault(mid, cls)


register()
