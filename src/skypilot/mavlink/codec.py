"""MAVLink framing on top of pymavlink: decode what arrives, count what is bad, sign what leaves.

pymavlink's parser, fed a truncated frame, waits for the missing bytes and then swallows the
next good frame as its tail. On UDP each datagram carries whole frames, so we reset the parser
at every datagram boundary: a truncated frame costs only itself, and is counted.
"""

from __future__ import annotations

import hashlib
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from pymavlink.dialects.v20 import common as mavlink2

# imported by name (not assigned) so that the type checker takes them as types (pymavlink is untyped)
from pymavlink.dialects.v20.common import MAVLink
from pymavlink.dialects.v20.common import MAVLink_message as MAVLinkMessage

from skypilot.errors import RefusedInputError

from . import events_wire

events_wire.register()  # EVENT and its protocol, which PX4 sends and this pymavlink lacks
MAX_UNKNOWN_IDS = 32  # unknown message ids named in LinkStats.unknown_msgids (a flood is bounded)


@dataclass
class LinkStats:
    """Counters a link keeps; all monotonic, surfaced on /diagnostics."""

    rx_bytes: int = 0
    rx_messages: int = 0          # good frames delivered
    rx_garbage: int = 0           # bytes runs that are not a frame start
    rx_bad_frames: int = 0        # CRC, bad length
    rx_unknown_msgid: int = 0     # well-formed frames of a message id this dialect lacks (PX4's
                                  # LINK_NODE_STATUS 8, ...): not decoded (no CRC extra), not delivered
    unknown_msgids: str = ""      # those ids, ascending ("8, 380, 436"; the first MAX_UNKNOWN_IDS)
    rx_truncated: int = 0         # datagram ended inside a frame
    rx_bad_signature: int = 0     # signing on and the signature did not verify
    rx_foreign: int = 0           # from a sysid/compid other than our autopilot
    rx_other_address: int = 0     # datagrams from an address other than our autopilot's (dropped undecoded)
    rx_before_lock: int = 0       # frames heard while no autopilot was locked on (not delivered)
    rx_not_for_us: int = 0        # addressed to another system/component
    rx_refused_peer: int = 0      # after a link loss: frames from an address the link never had
    refused_peer: str = ""        # the last such sender, named (address, sysid/compid)
    tx_messages: int = 0
    link_losses: int = 0
    reconnects: int = 0

    def as_dict(self) -> dict[str, int | str]:
        return dict(vars(self))


def load_signing_key(path: str | Path) -> bytes:
    """A 32-byte MAVLink 2 signing key from a file: 64 hex digits, 32 raw bytes, or else a
    passphrase, hashed with SHA-256 as QGroundControl does."""
    try:
        raw = Path(path).read_bytes()
    except FileNotFoundError:
        raise
    except OSError as exc:
        raise RefusedInputError(f"signing key file {path}: cannot read ({exc.strerror or exc})") from None
    text = raw.strip()
    try:
        if len(text) == 64:
            return bytes.fromhex(text.decode("ascii"))
    except (UnicodeDecodeError, ValueError):
        pass
    if len(raw) == 32:
        return raw
    if not text:
        raise RefusedInputError(f"signing key file {path} is empty")
    return hashlib.sha256(text).digest()


def new_mavlink(sysid: int, compid: int, signing_key: bytes | None = None,
                link_id: int = 0, allow_unsigned: bool = False) -> MAVLink:
    """A pymavlink encoder/decoder with robust parsing (bad input becomes BAD_DATA, never an
    exception) and, with a key, MAVLink 2 signing of every outgoing frame and every incoming
    frame refused unless signed with that key (``allow_unsigned``: test tools only)."""
    mav = MAVLink(None, sysid, compid)
    mav.robust_parsing = True
    if signing_key is not None:
        if len(signing_key) != 32:
            raise RefusedInputError("a MAVLink signing key is 32 bytes")
        mav.signing.secret_key = signing_key
        mav.signing.link_id = link_id
        mav.signing.sign_outgoing = True
        # signing timestamps are 10 us units since 2015-01-01 (MAVLink 2 signing spec)
        mav.signing.timestamp = int((time.time() - 1420070400) * 100000)
        if allow_unsigned:
            mav.signing.allow_unsigned_callback = lambda _mav, _msgid: True
    return mav


@dataclass
class FrameCodec:
    """Thread-safe pack/unpack around one pymavlink MAVLink object."""

    mav: MAVLink
    stats: LinkStats = field(default_factory=LinkStats)
    datagram_boundaries: bool = True
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _unknown_ids: set[int] = field(default_factory=set, repr=False)

    def pack(self, msg: MAVLinkMessage) -> bytes:
        with self._lock:
            buf = msg.pack(self.mav)
            self.mav.seq = (self.mav.seq + 1) % 256
            self.stats.tx_messages += 1
            return bytes(buf)

    def unpack(self, data: bytes) -> list[MAVLinkMessage]:
        good: list[MAVLinkMessage] = []
        with self._lock:
            self.stats.rx_bytes += len(data)
            try:
                msgs = self.mav.parse_buffer(data) or []
            except Exception:  # pymavlink raises on a few malformed inputs even when robust
                msgs = []
                self.stats.rx_bad_frames += 1
                self._reset()
            for m in msgs:
                if m.get_type() == "BAD_DATA":
                    reason = str(getattr(m, "reason", ""))
                    if "prefix" in reason:
                        self.stats.rx_garbage += 1
                    elif "ignature" in reason:
                        self.stats.rx_bad_signature += 1
                    else:
                        self.stats.rx_bad_frames += 1
                    continue
                if isinstance(m, mavlink2.MAVLink_unknown):
                    self._unknown(m)
                    continue
                good.append(m)
            if self.datagram_boundaries and self.mav.buf_len() > 0:
                self.stats.rx_truncated += 1
                self._reset()
            self.stats.rx_messages += len(good)
        return good

    def _unknown(self, msg: MAVLinkMessage) -> None:
        """A frame of a message id pymavlink's dialect lacks: counted apart from bad frames
        (its framing was sound) and never delivered (it carries no source ids to filter on)."""
        self.stats.rx_unknown_msgid += 1
        msg_id = int(msg.get_type().rpartition("_")[2])  # pymavlink names it UNKNOWN_<id>
        if msg_id not in self._unknown_ids and len(self._unknown_ids) < MAX_UNKNOWN_IDS:
            self._unknown_ids.add(msg_id)
            self.stats.unknown_msgids = ", ".join(str(i) for i in sorted(self._unknown_ids))

    def _reset(self) -> None:
        self.mav.buf = bytearray()
        self.mav.buf_index = 0
        self.mav.expected_length = mavlink2.HEADER_LEN_V1 + 2
