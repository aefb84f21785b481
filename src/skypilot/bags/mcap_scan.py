"""Read an MCAP file record by record, without its summary: what survives of a file whose end
is missing (a recorder killed, a copy cut short).

rosbags reads an MCAP from its footer and summary (the index at the end); a file cut anywhere
has neither, and its reader refuses it whole ("File end magic is invalid"). The data section
holds everything needed on its own: schemas, channels and messages, inside chunks or not.
``scan_mcap`` walks it from the start and keeps every complete record up to the first one that
runs past the end of the file (a truncation: the rest is lost, and said) or does not parse
(corruption: a BagError naming the byte).
"""

from __future__ import annotations

import struct
from binascii import crc32
from dataclasses import dataclass, field
from pathlib import Path

from rosbags.rosbag2.storage_mcap import DECOMPRESSORS

from skypilot.bags.messages import BagError

MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK, OP_DATA_END = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x0F


class _Corrupt(Exception):
    """A record that does not parse (raised inside a record; turned into a BagError)."""


@dataclass(frozen=True)
class ScannedMessage:
    channel_id: int
    sequence: int
    log_time: int
    data: bytes


@dataclass
class McapScan:
    """Everything complete in the data section, in file order."""

    path: Path
    size: int
    schemas: dict[int, tuple[str, str, str]] = field(default_factory=dict)  # id -> (name, encoding, data)
    channels: dict[int, tuple[int, str, str]] = field(default_factory=dict)  # id -> (schema id, topic, encoding)
    messages: list[ScannedMessage] = field(default_factory=list)
    complete: bool = False       # reached the end of the data section
    read_to: int = 0             # bytes of the file read as complete records
    cut_chunk: tuple[int, int] | None = None  # (start, end) log time of a chunk cut short, when its header survived
    salvaged_from_cut: int = 0   # messages read from inside that cut chunk (an uncompressed chunk's whole records)

    ends_whole: bool = False     # the file ends with the MCAP magic (its footer is there)

    @property
    def lost_bytes(self) -> int:
        return 0 if self.complete else self.size - self.read_to

    def topic_of(self, channel_id: int) -> tuple[str, str] | None:
        """(topic, type) of a channel, or None for a channel the file never defined."""
        ch = self.channels.get(channel_id)
        if ch is None:
            return None
        schema = self.schemas.get(ch[0])
        return ch[1], schema[0] if schema else ""

    def loss_note(self) -> str:
        """One line: how much of the file could not be read, or '' when nothing was lost."""
        if self.complete:
            return ""
        if not self.lost_bytes:
            return (f"{self.path.name}: truncated MCAP (no footer): it ends after its last complete record; all "
                    f"{len(self.messages)} messages in it read (what its writer had not flushed yet never reached it)")
        lost = f"the last {self.lost_bytes} of {self.size} bytes (after byte {self.read_to}) lost"
        if self.cut_chunk is not None:
            a, b = self.cut_chunk
            lost += (f", of a chunk logged over {(b - a) * 1e-9:.2f} s that was cut short"
                     + (f" ({self.salvaged_from_cut} whole messages read from it)" if self.salvaged_from_cut else ""))
        last = max((m.log_time for m in self.messages), default=0)
        return (f"{self.path.name}: truncated MCAP (no footer): read {len(self.messages)} messages up to its last "
                f"complete record (log time {last * 1e-9:.3f} s); {lost}")


def _u(fmt: str, buf: bytes, pos: int) -> tuple[int, ...]:
    try:
        return struct.unpack_from(fmt, buf, pos)
    except struct.error:
        raise _Corrupt(f"a field runs past its record at byte {pos}") from None


def _string(buf: bytes, pos: int) -> tuple[str, int]:
    (n,) = _u("<I", buf, pos)
    end = pos + 4 + n
    if end > len(buf):
        raise _Corrupt(f"a string of {n} bytes runs past its record at byte {pos}")
    try:
        return buf[pos + 4:end].decode(), end
    except UnicodeDecodeError:
        raise _Corrupt(f"a string at byte {pos} is not UTF-8") from None


def _inner(scan: McapScan, op: int, body: bytes) -> None:
    """A schema, channel or message record (top level or inside a chunk); others are skipped."""
    if op == OP_SCHEMA:
        (sid,) = _u("<H", body, 0)
        name, p = _string(body, 2)
        enc, p = _string(body, p)
        (n,) = _u("<I", body, p)
        scan.schemas[sid] = (name, enc, body[p + 4:p + 4 + n].decode("utf-8", "replace"))
    elif op == OP_CHANNEL:
        cid, sid = _u("<HH", body, 0)
        topic, p = _string(body, 4)
        enc, p = _string(body, p)
        scan.channels[cid] = (sid, topic, enc)
    elif op == OP_MESSAGE:
        cid, seq, log_time, _pub = _u("<HIQQ", body, 0)
        scan.messages.append(ScannedMessage(cid, seq, log_time, bytes(body[22:])))


def _records(buf: bytes) -> tuple[list[tuple[int, bytes]], int]:
    """The whole records of ``buf`` and where the first incomplete one starts."""
    out, pos = [], 0
    while pos + 9 <= len(buf):
        op, n = buf[pos], struct.unpack_from("<Q", buf, pos + 1)[0]
        if pos + 9 + n > len(buf):
            break
        out.append((op, buf[pos + 9:pos + 9 + n]))
        pos += 9 + n
    return out, pos


def _chunk(scan: McapScan, body: bytes, at: int) -> None:
    start, end, size, crc = _u("<QQQI", body, 0)
    compression, p = _string(body, 28)
    (n,) = _u("<Q", body, p)
    data = body[p + 8:p + 8 + n]
    if len(data) != n:
        raise _Corrupt(f"chunk at byte {at}: {n} bytes of records announced, {len(data)} present")
    if compression not in DECOMPRESSORS:
        raise _Corrupt(f"chunk at byte {at}: unknown compression {compression[:20]!r}")
    try:
        raw = DECOMPRESSORS[compression](data, size)
    except Exception:  # noqa: BLE001 - lz4 / zstd raise their own types
        raise _Corrupt(f"chunk at byte {at} does not decompress ({compression})") from None
    if len(raw) != size or (crc and crc32(raw) != crc):
        raise _Corrupt(f"chunk at byte {at} fails its size or checksum")
    records, used = _records(raw)
    if used != len(raw):
        raise _Corrupt(f"chunk at byte {at}: its last record runs past the chunk")
    for op, rec in records:
        _inner(scan, op, rec)


def _cut_chunk(scan: McapScan, buf: bytes, at: int) -> None:
    """A chunk record cut by the end of the file: its time span if its header survived, and the
    whole messages at its start when it is uncompressed (rosbags writes them so)."""
    try:
        start, end, _size, _crc = struct.unpack_from("<QQQI", buf, 0)
        compression, p = _string(buf, 28)
    except (struct.error, _Corrupt):
        return
    scan.cut_chunk = (start, end)
    if compression:
        return
    before = len(scan.messages)
    records, used = _records(buf[p + 8:])
    try:
        for op, rec in records:
            _inner(scan, op, rec)
    except _Corrupt:
        return
    scan.salvaged_from_cut = len(scan.messages) - before
    if scan.salvaged_from_cut:
        scan.read_to = at + 9 + p + 8 + used


def scan_mcap(path: Path) -> McapScan:
    """Every complete record of the data section. A BagError when the file is no MCAP or a
    record inside it does not parse; a truncation is not an error (``lost_bytes``, ``loss_note``)."""
    buf = path.read_bytes()
    scan = McapScan(path, len(buf), ends_whole=len(buf) > 16 and buf.endswith(MAGIC))
    if not buf:
        raise BagError(f"{path} is empty (0 bytes): nothing was ever written to it")
    if not buf.startswith(MAGIC):
        raise BagError(f"{path}: not an MCAP file (no MCAP magic at its start)")
    pos = len(MAGIC)
    try:
        while pos + 9 <= len(buf):
            op, n = buf[pos], struct.unpack_from("<Q", buf, pos + 1)[0]
            if pos + 9 + n > len(buf):
                if op == OP_CHUNK:
                    _cut_chunk(scan, buf[pos + 9:], pos)
                break
            body = buf[pos + 9:pos + 9 + n]
            if op == OP_CHUNK:
                _chunk(scan, body, pos)
            elif op in (OP_DATA_END, OP_FOOTER):
                scan.complete = True
            else:
                _inner(scan, op, body)
            pos += 9 + n
            scan.read_to = pos
            if scan.complete:
                break
    except _Corrupt as exc:
        raise BagError(f"{path}: corrupt MCAP: {exc}; {len(buf) - pos} bytes from byte {pos} unreadable") from None
    if not scan.read_to:
        scan.read_to = pos
    return scan
