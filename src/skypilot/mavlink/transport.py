"""Byte transports under the MAVLink link: UDP (listen or send) and serial.

A transport moves whole datagrams (UDP) or chunks (serial); it knows nothing about MAVLink.
URLs follow the mavutil/MAVSDK spelling a PX4 user already knows:

* ``udpin:HOST:PORT``  bind and answer whoever talks to us (PX4 SITL sends to 14540);
* ``udpout:HOST:PORT`` send to a fixed address from an ephemeral port;
* ``udp:HOST:PORT``    same as ``udpin`` (mavutil's meaning);
* ``serial:/dev/ttyACM0:921600`` or ``/dev/ttyACM0:921600`` (needs pyserial).

Port 0 with ``udpin`` binds a free port; ``local_address`` tells which (tests use it).
"""

from __future__ import annotations

import select
import socket
import time
from dataclasses import dataclass
from typing import Protocol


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
    """Parse a link URL; raise ValueError with the accepted forms on anything else."""
    text = url.strip()
    if text.startswith("/dev/") or text.startswith("serial:") or text.upper().startswith("COM"):
        body = text[len("serial:"):] if text.startswith("serial:") else text
        device, _, baud = body.partition(":")
        if not device:
            raise ValueError(f"serial URL without a device: {url!r}")
        try:
            return LinkUrl("serial", device=device, baud=int(baud) if baud else 57600)
        except ValueError:
            raise ValueError(f"bad baud rate in {url!r}") from None
    scheme, sep, rest = text.partition(":")
    if not sep or scheme not in ("udpin", "udpout", "udp"):
        raise ValueError(
            f"unsupported link URL {url!r}: use udpin:HOST:PORT, udpout:HOST:PORT or serial:DEVICE:BAUD")
    host, sep, port = rest.rpartition(":")
    if not sep:
        raise ValueError(f"link URL {url!r} needs HOST:PORT")
    try:
        port_no = int(port)
    except ValueError:
        raise ValueError(f"bad port in {url!r}") from None
    if not 0 <= port_no <= 65535 or (scheme == "udpout" and port_no == 0):
        raise ValueError(f"bad port in {url!r}")
    return LinkUrl("udpin" if scheme == "udp" else scheme, host=host or "0.0.0.0", port=port_no)


class Transport(Protocol):
    def recv(self, timeout_s: float) -> bytes | None: ...
    def send(self, data: bytes) -> None: ...
    def close(self) -> None: ...
    @property
    def local_address(self) -> tuple[str, int]: ...


class UdpTransport:
    """One UDP socket. ``udpin`` replies to the last sender (or to every recent sender when
    ``multi_peer``, which the simulated vehicle uses so that a GCS and a companion can both talk
    to it, as they do with PX4); ``udpout`` always sends to its fixed remote (and, with
    ``multi_peer``, also to anyone who wrote to it)."""

    PEER_EXPIRY_S = 10.0

    def __init__(self, url: LinkUrl, multi_peer: bool = False) -> None:
        self.url = url
        self.multi_peer = multi_peer
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._remote: tuple[str, int] | None = None
        self._peers: dict[tuple[str, int], float] = {}
        if url.scheme == "udpin":
            self._sock.bind((url.host, url.port))
        else:
            self._sock.bind(("0.0.0.0", 0))
            self._remote = (socket.gethostbyname(url.host), url.port)
        self._sock.setblocking(False)

    @property
    def local_address(self) -> tuple[str, int]:
        return self._sock.getsockname()

    @property
    def peers(self) -> list[tuple[str, int]]:
        return list(self._peers)

    def recv(self, timeout_s: float) -> bytes | None:
        ready, _, _ = select.select([self._sock], [], [], max(0.0, timeout_s))
        if not ready:
            return None
        try:
            data, addr = self._sock.recvfrom(65535)
        except (BlockingIOError, ConnectionRefusedError, OSError):
            return None
        self._peers[addr] = time.monotonic()
        return data

    def send(self, data: bytes) -> None:
        targets: list[tuple[str, int]] = []
        if self._remote is not None:
            targets.append(self._remote)
        now = time.monotonic()
        if self.multi_peer or self._remote is None:
            recent = [(t, a) for a, t in self._peers.items() if now - t < self.PEER_EXPIRY_S]
            recent.sort(reverse=True)
            peers = [a for _, a in recent] if self.multi_peer else [a for _, a in recent[:1]]
            targets.extend(a for a in peers if a not in targets)
        for addr in targets:
            try:
                self._sock.sendto(data, addr)
            except OSError:
                pass  # nobody listening (ICMP refused) is link loss, detected by silence

    def close(self) -> None:
        self._sock.close()


class SerialTransport:
    """Serial port (USB or UART to the flight controller), via pyserial."""

    def __init__(self, url: LinkUrl) -> None:
        try:
            import serial  # type: ignore[import-not-found]
        except ImportError:
            raise ValueError("serial links need pyserial: pip install pyserial") from None
        self.url = url
        self._port = serial.Serial(url.device, url.baud, timeout=0)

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
