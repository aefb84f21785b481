"""The MAVLink link to one autopilot: heartbeat, who the autopilot is, filtering, link loss.

One thread owns the socket. It decodes frames, learns the autopilot's sysid/compid from the
first HEARTBEAT whose autopilot is not MAV_AUTOPILOT_INVALID, drops traffic from anyone else
(counted), delivers the rest to handlers and subscriber queues, sends our HEARTBEAT at 1 Hz as
an onboard controller (not as a GCS: a companion posing as a GCS hides GCS-loss failsafes), and
declares the link lost after ``link_timeout_s`` of silence, then reopens the transport every
``reconnect_interval_s`` until the autopilot is heard again (a USB re-plug or a restarted
radio needs the reopen; UDP just keeps listening).
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from .codec import FrameCodec, LinkStats, MAVLinkMessage, load_signing_key, new_mavlink
from .px4 import (MAV_AUTOPILOT_INVALID, MAV_COMP_ID_ONBOARD_COMPUTER,
                  MAV_TYPE_ONBOARD_CONTROLLER)
from .transport import Transport, open_transport, parse_url

log = logging.getLogger("skypilot.mavlink.link")

Handler = Callable[[MAVLinkMessage], None]


@dataclass
class LinkConfig:
    url: str = "udpin:0.0.0.0:14540"  # PX4 SITL sends its onboard API stream to 14540
    sysid: int = 1                    # a companion shares the vehicle's system id
    compid: int = MAV_COMP_ID_ONBOARD_COMPUTER
    target_system: int = 0            # 0: learn from the first autopilot HEARTBEAT
    target_component: int = 0
    heartbeat_hz: float = 1.0
    link_timeout_s: float = 3.0
    reconnect_interval_s: float = 1.0
    signing_key_file: str = ""        # MAVLink 2 signing when set
    allow_unsigned: bool = False

    def validate(self) -> None:
        parse_url(self.url)
        if not 1 <= self.sysid <= 255 or not 1 <= self.compid <= 255:
            raise ValueError("sysid and compid must be 1..255")
        if self.heartbeat_hz <= 0 or self.link_timeout_s <= 0 or self.reconnect_interval_s <= 0:
            raise ValueError("heartbeat_hz, link_timeout_s and reconnect_interval_s must be > 0")


class Subscription:
    """A bounded queue of the messages of some types; use as a context manager."""

    def __init__(self, link: "MavLink", types: Iterable[str], maxsize: int = 1000) -> None:
        self.types = frozenset(types)
        self.queue: queue.Queue[MAVLinkMessage] = queue.Queue(maxsize)
        self._link = link

    def put(self, msg: MAVLinkMessage) -> None:
        try:
            self.queue.put_nowait(msg)
        except queue.Full:
            pass

    def get(self, timeout_s: float) -> MAVLinkMessage | None:
        try:
            return self.queue.get(timeout=max(0.0, timeout_s))
        except queue.Empty:
            return None

    def close(self) -> None:
        self._link.unsubscribe(self)

    def __enter__(self) -> "Subscription":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class MavLink:
    """Thread-owning link to one autopilot. ``start()``, then ``send``/``subscribe``."""

    def __init__(self, config: LinkConfig) -> None:
        config.validate()
        self.config = config
        key = load_signing_key(config.signing_key_file) if config.signing_key_file else None
        self.codec = FrameCodec(new_mavlink(config.sysid, config.compid, key,
                                            allow_unsigned=config.allow_unsigned))
        self.codec.datagram_boundaries = parse_url(config.url).scheme != "serial"
        self.target_system = config.target_system
        self.target_component = config.target_component
        self._transport: Transport | None = None
        self._handlers: list[Handler] = []
        self._subs: list[Subscription] = []
        self._subs_lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._running = threading.Event()
        self._connected = threading.Event()
        self._ever_connected = False
        self._last_rx = 0.0
        self._last_reopen = 0.0
        self.healthy = True  # the owner clears this on an internal fault: heartbeats stop
        # optional: asked before each HEARTBEAT; False (e.g. a watchdog not fed) skips it
        self.health_check: Callable[[], bool] | None = None
        self.on_connection_change: list[Callable[[bool], None]] = []

    # --- lifecycle ---
    def start(self) -> "MavLink":
        self._transport = open_transport(self.config.url)
        self._running.set()
        self._thread = threading.Thread(target=self._run, name="mavlink-link", daemon=True)
        self._thread.start()
        log.info("link open on %s as sysid %d compid %d", self.config.url,
                 self.config.sysid, self.config.compid)
        return self

    def close(self) -> None:
        self._running.clear()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        if self._transport is not None:
            self._transport.close()
            self._transport = None

    def __enter__(self) -> "MavLink":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- state ---
    @property
    def stats(self) -> LinkStats:
        return self.codec.stats

    @property
    def running(self) -> bool:
        """Started and not closed (waiters give up when this goes False)."""
        return self._running.is_set()

    @property
    def connected(self) -> bool:
        return self._connected.is_set()

    @property
    def local_address(self) -> tuple[str, int]:
        assert self._transport is not None, "link not started"
        return self._transport.local_address

    @property
    def mav(self):  # the pymavlink encoder: mav.xxx_encode(...)
        return self.codec.mav

    def wait_connected(self, timeout_s: float) -> bool:
        return self._connected.wait(timeout_s)

    # --- I/O ---
    def send(self, msg: MAVLinkMessage) -> None:
        transport = self._transport
        if transport is None:
            return
        transport.send(self.codec.pack(msg))

    def send_raw(self, data: bytes) -> None:
        if self._transport is not None:
            self._transport.send(data)

    def add_handler(self, handler: Handler) -> None:
        """Called on the link thread for every accepted message; keep it short."""
        self._handlers.append(handler)

    def subscribe(self, types: Iterable[str]) -> Subscription:
        sub = Subscription(self, types)
        with self._subs_lock:
            self._subs.append(sub)
        return sub

    def unsubscribe(self, sub: Subscription) -> None:
        with self._subs_lock:
            if sub in self._subs:
                self._subs.remove(sub)

    # --- the loop ---
    def _run(self) -> None:
        next_hb = 0.0
        period = 1.0 / self.config.heartbeat_hz
        while self._running.is_set():
            transport = self._transport
            now = time.monotonic()
            if now >= next_hb:
                if self.healthy and (self.health_check is None or self.health_check()):
                    self._send_heartbeat()
                next_hb = now + period
            if transport is None:
                time.sleep(0.01)
                continue
            data = transport.recv(min(0.02, max(0.0, next_hb - now)))
            if data:
                for msg in self.codec.unpack(data):
                    self._accept(msg)
            self._check_link(time.monotonic())

    def _send_heartbeat(self) -> None:
        # base_mode 0 / custom_mode 0: we are not a flight controller; state ACTIVE (4)
        self.send(self.mav.heartbeat_encode(MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID,
                                            0, 0, 4))

    def _accept(self, msg: MAVLinkMessage) -> None:
        src_sys, src_comp = msg.get_srcSystem(), msg.get_srcComponent()
        if self.target_system == 0 or self.target_component == 0:
            if (msg.get_type() == "HEARTBEAT" and msg.autopilot != MAV_AUTOPILOT_INVALID
                    and self.target_system in (0, src_sys)):
                self.target_system, self.target_component = src_sys, src_comp
                log.info("autopilot found: sysid %d compid %d", src_sys, src_comp)
            else:
                return  # nobody to compare with yet: not counted as foreign
        if (src_sys, src_comp) != (self.target_system, self.target_component):
            self.stats.rx_foreign += 1
            return
        tgt_sys = getattr(msg, "target_system", 0)
        tgt_comp = getattr(msg, "target_component", 0)
        if (tgt_sys not in (0, self.config.sysid)
                or tgt_comp not in (0, self.config.compid)):
            self.stats.rx_not_for_us += 1
            return
        self._last_rx = time.monotonic()
        if not self._connected.is_set():
            self._connected.set()
            if self._ever_connected:
                self.stats.reconnects += 1
                log.warning("link restored: autopilot %d/%d heard again",
                            self.target_system, self.target_component)
            self._ever_connected = True
            self._notify(True)
        for handler in self._handlers:
            try:
                handler(msg)
            except Exception:  # a handler bug must not kill the link
                log.exception("handler failed on %s", msg.get_type())
        mtype = msg.get_type()
        with self._subs_lock:
            subs = [s for s in self._subs if mtype in s.types]
        for sub in subs:
            sub.put(msg)

    def _check_link(self, now: float) -> None:
        if self._connected.is_set() and now - self._last_rx > self.config.link_timeout_s:
            self._connected.clear()
            self.stats.link_losses += 1
            self._last_reopen = now
            log.warning("link lost: nothing from autopilot for %.1f s", self.config.link_timeout_s)
            self._notify(False)
        elif (not self._connected.is_set() and self._ever_connected
              and now - self._last_reopen >= self.config.reconnect_interval_s):
            self._last_reopen = now
            self._reopen()

    def _reopen(self) -> None:
        try:
            new = open_transport(self.config.url) if parse_url(self.config.url).scheme != "udpin" else None
        except (OSError, ValueError) as exc:
            log.info("reopen of %s failed: %s", self.config.url, exc)
            return
        if new is not None:  # udpin keeps its bound socket: rebinding could lose the port
            old, self._transport = self._transport, new
            if old is not None:
                old.close()
            log.info("reopened %s", self.config.url)

    def _notify(self, up: bool) -> None:
        for cb in list(self.on_connection_change):
            try:
                cb(up)
            except Exception:
                log.exception("connection callback failed")
