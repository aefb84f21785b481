"""Byte transports under the MAVLink link: UDP (listen or send) and serial.

A transport moves whole datagrams (UDP) or chunks (serial); it knows nothing about MAVLink.
URLs follow the mavutil/MAVSDK spelling a PX4 user already knows:

* ``udpin:HOST:PORT``  bind and answer the peer the link locked on to (PX4 SITL sends to 14540);
* ``udpout:HOST:PORT`` send to a fixed address from an ephemeral port;
* ``udp:HOST:PORT``    same as ``udpin`` (mavutil's meaning);
* ``serial:/dev/ttyACM0:921600`` or ``/dev/ttyACM0:921600`` (needs pyserial).

Port 0 with ``udpin`` binds a free port; ``local_address`` tells which (tests use it).

pymavlink's ``udpin`` replies to whoever sent last, so any stray datagram redirects the link.
Here a listening transport sends to nobody until its owner names the peer (``set_peer``, the
address the autopilot's frames came from); after that only that address gets our frames, and
``last_source`` tells the owner where each datagram came from, so it can drop the rest.
A failure to open (unknown host, port in use, no such serial device) is a ``LinkOpenError``,
a ``RefusedInputError`` whose message says what and where: bad input, not a crash.
"""

from __future__ import annotations

import errno
import select
import socket
import struct
import sys
import time
from dataclasses import dataclass
from typing import Protocol

from skypilot.errors import RefusedInputError, UnavailableError


class LinkOpenError(UnavailableError):
    """The link's URL names something that cannot be opened (host, port, device)."""


@dataclass(frozen=True)
class LinkUrl:
    scheme: str  # "udpin" | "udpout" | "serial"
    host: str = ""
    port: int = 0
    device: str = ""
    baud: int = 57600

    def __str__(self) -> str:
        if self.scheme == "serial":
            return f"serial:{self.device}:{self.baud}"
        return f"{self.scheme}:{self.host}:{self.port}"


def parse_url(url: str) -> LinkUrl:
    """Parse a link URL; raise RefusedInputError with the accepted forms on anything else."""
    text = url.strip()
    if text.startswith("/dev/") or text.startswith("serial:") or text.upper().startswith("COM"):
        body = text[len("serial:"):] if text.startswith("serial:") else text
        device, _, baud = body.partition(":")
        if not device:
            raise RefusedInputError(f"serial URL without a device: {url!r}")
        try:
            rate = int(baud) if baud else 57600
        except ValueError:
            raise RefusedInputError(f"bad baud rate in {url!r}") from None
        if not 50 <= rate <= 20_000_000:
            raise RefusedInputError(f"bad baud rate in {url!r}")
        return LinkUrl("serial", device=device, baud=rate)
    scheme, sep, rest = text.partition(":")
    if not sep or scheme not in ("udpin", "udpout", "udp"):
        raise RefusedInputError(
            f"unsupported link URL {url!r}: use udpin:HOST:PORT, udpout:HOST:PORT or serial:DEVICE:BAUD")
    host, sep, port = rest.rpartition(":")
    if not sep:
        raise RefusedInputError(f"link URL {url!r} needs HOST:PORT")
    try:
        port_no = int(port)
    except ValueError:
        raise RefusedInputError(f"bad port in {url!r}") from None
    if not 0 <= port_no <= 65535 or (scheme == "udpout" and port_no == 0):
        raise RefusedInputError(f"bad port in {url!r}")
    return LinkUrl("udpin" if scheme == "udp" else scheme, host=host or "0.0.0.0", port=port_no)


class Transport(Protocol):
    last_source: tuple[str, int] | None  # where the last datagram came from (None: serial)
    last_arrival: float  # time.monotonic() when the last datagram arrived (see UdpTransport)

    def recv(self, timeout_s: float) -> bytes | None: ...
    def send(self, data: bytes) -> None: ...
    def set_peer(self, addr: tuple[str, int] | None) -> None: ...
    def close(self) -> None: ...
    @property
    def local_address(self) -> tuple[str, int]: ...


class UdpTransport:
    """One UDP socket.

    ``udpin`` (link use): sends only to the peer set with ``set_peer`` (nobody before), so a
    stray sender never receives, or redirects, our frames. ``udpout``: always sends to its fixed
    remote. ``multi_peer`` (the simulated vehicle): also sends to every recent sender, so that a
    GCS and a companion can both talk to it, as they do with PX4 (at most ``MAX_PEERS``).

    ``stamp_arrival`` (the simulated vehicle): ``last_arrival`` is when the kernel received the
    datagram (SO_TIMESTAMPNS, on the monotonic clock), not when its reader got round to it, as
    PX4's MAVLink receiver thread stamps a setpoint the moment it comes in; without the option,
    or where the platform has no such stamp, it is the time of the read."""

    PEER_EXPIRY_S = 10.0
    MAX_PEERS = 16

    def __init__(self, url: LinkUrl, multi_peer: bool = False, stamp_arrival: bool = False) -> None:
        self.url = url
        self.multi_peer = multi_peer
        self.last_arrival = time.monotonic()
        self._remote: tuple[str, int] | None = None
        self._peer: tuple[str, int] | None = None
        self._peers: dict[tuple[str, int], float] = {}
        self.last_source: tuple[str, int] | None = None
        # no SO_REUSEADDR: on Linux it would let a second socket bind our port and take over
        # the traffic; a port in use must be an error instead
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            if url.scheme == "udpin":
                self._sock.bind((_resolve(url), url.port))
            else:
                self._remote = (_resolve(url), url.port)
                self._sock.bind(("0.0.0.0", 0))
        except OSError as exc:
            self._sock.close()
            why = "address already in use" if exc.errno == errno.EADDRINUSE else (exc.strerror or str(exc))
            raise LinkOpenError(f"cannot open {url}: {why}") from None
        except LinkOpenError:
            self._sock.close()
            raise
        self._sock.setblocking(False)
        self._kernel_stamps = False
        if stamp_arrival and SO_TIMESTAMPNS is not None:
            try:
                self._sock.setsockopt(socket.SOL_SOCKET, SO_TIMESTAMPNS, 1)
                self._kernel_stamps = True
            except OSError:
                pass  # no kernel stamps here: the time of the read

    @property
    def local_address(self) -> tuple[str, int]:
        return self._sock.getsockname()

    @property
    def peers(self) -> list[tuple[str, int]]:
        return list(self._peers)

    @property
    def peer(self) -> tuple[str, int] | None:
        return self._remote or self._peer

    def set_peer(self, addr: tuple[str, int] | None) -> None:
        """Where a listening transport sends from now on (udpout keeps its remote)."""
        self._peer = addr

    def recv(self, timeout_s: float) -> bytes | None:
        ready, _, _ = select.select([self._sock], [], [], max(0.0, timeout_s))
        if not ready:
            return None
        try:
            if self._kernel_stamps:
                data, ancillary, _flags, addr = self._sock.recvmsg(65535, _TIMESPEC_SPACE)
                self.last_arrival = _arrival(ancillary)
            else:
                data, addr = self._sock.recvfrom(65535)
                self.last_arrival = time.monotonic()
        except (BlockingIOError, ConnectionRefusedError, OSError):
            return None
        self.last_source = addr
        if self.multi_peer:
            now = time.monotonic()
            self._peers[addr] = now
            if len(self._peers) > self.MAX_PEERS:  # a flood from many ports: keep the recent
                for a, _ in sorted(self._peers.items(), key=lambda kv: kv[1])[:-self.MAX_PEERS]:
                    del self._peers[a]
        return data

    def send(self, data: bytes) -> None:
        targets: list[tuple[str, int]] = []
        if self._remote is not None:
            targets.append(self._remote)
        elif self._peer is not None:
            targets.append(self._peer)
        if self.multi_peer:
            now = time.monotonic()
            targets.extend(a for a, t in self._peers.items()
                           if now - t < self.PEER_EXPIRY_S and a not in targets)
        for addr in targets:
            self.send_to(data, addr)

    def send_to(self, data: bytes, addr: tuple[str, int]) -> None:
        """One datagram to one address (the simulated vehicle's per-peer texts)."""
        try:
            self._sock.sendto(data, addr)
        except OSError:
            pass  # nobody listening (ICMP refused) is link loss, detected by silence

    def close(self) -> None:
        self._sock.close()


# Python names no SO_TIMESTAMPNS; Linux's is 35 on every architecture this runs on (x86, arm)
SO_TIMESTAMPNS: int | None = getattr(socket, "SO_TIMESTAMPNS", 35 if sys.platform.startswith("linux") else None)
_TIMESPEC = struct.Struct("@ll")  # struct timespec: tv_sec, tv_nsec
_TIMESPEC_SPACE = socket.CMSG_SPACE(_TIMESPEC.size)


def _arrival(ancillary: list[tuple[int, int, bytes]]) -> float:
    """The kernel's receive stamp (CLOCK_REALTIME) moved onto the monotonic clock; the time of
    the read when there is none. Never later than now (a wall-clock step cannot make a datagram
    arrive in the future)."""
    now = time.monotonic()
    for level, kind, payload in ancillary:
        if level == socket.SOL_SOCKET and kind == SO_TIMESTAMPNS and len(payload) >= _TIMESPEC.size:
            sec, nsec = _TIMESPEC.unpack_from(payload)
            return min(now, sec + nsec * 1e-9 - (time.time() - now))
    return now


def _resolve(url: LinkUrl) -> str:
    try:
        return socket.gethostbyname(url.host)
    except (socket.gaierror, UnicodeError):
        raise LinkOpenError(f"cannot open {url}: unknown host {url.host!r}") from None


class SerialTransport:
    """Serial port (USB or UART to the flight controller), via pyserial."""

    def __init__(self, url: LinkUrl) -> None:
        try:
            import serial
        except ImportError:
            raise UnavailableError("serial links need pyserial: pip install pyserial") from None
        self.url = url
        self.last_source: tuple[str, int] | None = None  # one peer on a wire: nothing to tell apart
        self.last_arrival = time.monotonic()
        try:
            self._port = serial.Serial(url.device, url.baud, timeout=0)
        except (OSError, ValueError) as exc:  # SerialException is an OSError
            cause = exc.__context__ if isinstance(exc.__context__, OSError) else exc
            errno_ = getattr(cause, "errno", None)
            why = ("no such device" if errno_ == errno.ENOENT else
                   "permission denied (add the user to group dialout)" if errno_ == errno.EACCES
                   else getattr(cause, "strerror", None) or str(exc))
            raise LinkOpenError(f"cannot open {url}: {why}") from None

    def set_peer(self, addr: object) -> None:
        pass

    @property
    def local_address(self) -> tuple[str, int]:
        return (self.url.device, self.url.baud)

    def recv(self, timeout_s: float) -> bytes | None:
        ready, _, _ = select.select([self._port.fileno()], [], [], max(0.0, timeout_s))
        if not ready:
            return None
        try:
            data = self._port.read(4096)
        except OSError:
            return None
        self.last_arrival = time.monotonic()
        return bytes(data) or None

    def send(self, data: bytes) -> None:
        try:
            self._port.write(data)
        except OSError:
            pass

    def close(self) -> None:
        self._port.close()


def open_transport(url: LinkUrl | str, multi_peer: bool = False) -> Transport:
    parsed = parse_url(url) if isinstance(url, str) else url
    if parsed.scheme == "serial":
        return SerialTransport(parsed)
    return UdpTransport(parsed, multi_peer=multi_peer)
