"""The MAVLink link to one autopilot: heartbeat, who the autopilot is, filtering, link loss.

One thread owns the socket. It decodes frames, locks on to one autopilot (below), drops
traffic from anyone else (counted), delivers the rest to handlers and subscriber queues,
sends our HEARTBEAT at 1 Hz as
an onboard controller, and (``gcs_heartbeat``, off by default) a second HEARTBEAT of type GCS
from component ``gcs_compid``: PX4 streams STATUSTEXT only to a link where a GCS heartbeat is
heard, but it then counts the companion as its ground station, so it arms with NAV_DLL_ACT > 0
and no real GCS and a lost real GCS no longer triggers its data-link-loss failsafe; PX4's
EVENTs, which carry the same reasons, come on every link (docs/bridge_px4_texts.md), and
declares the link lost after ``link_timeout_s`` of silence, then reopens the transport every
``reconnect_interval_s`` until the autopilot is heard again (a USB re-plug or a restarted
radio needs the reopen; UDP just keeps listening). Silence is counted on the loop's own turns
(``skypilot.silence``): each turn first reads everything queued in the socket, and a turn that
comes late (this process stalled: every thread queued for the GIL on a loaded machine) counts at
most 0.5 s of its gap, so the link's own starvation is not the autopilot's silence; a loop
starved for good still judges the link lost ``GRACE_S`` (3 s) after ``link_timeout_s``.

Lock-on: a HEARTBEAT alone proves nothing; a sender becomes the autopilot by the rule in
lock_on.py (a HEARTBEAT of an autopilot and telemetry of two kinds, in sequence, within
``lock_window_s``). That rule is easy to forge, so it is used once: for the first lock. The
choice, and who else was heard, is logged. From then on only datagrams from that address are
decoded (the others are counted in ``rx_other_address``), only frames from that sysid/compid are
delivered (``rx_foreign``; frames of a message id the dialect lacks are counted apart,
``rx_unknown_msgid``), and our frames go only to that address. After a link loss only
that address (and sysid/compid) is taken back, at its first frame: a sender anywhere else is
refused however autopilot-like its stream (counted in ``rx_refused_peer``, named in
``refused_peer`` and the log, never answered), until the operator's ``accept_new_address()``
lets the next lock come from a new address (a restarted SITL on another port, a new radio).
With a signing key (docs/hardening_mavlink.md) every frame must be signed with it, always.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from skypilot.errors import SkypilotError

from ..silence import ServedClock, SilenceWatch
from ..validation import check_int, check_number
from .autopilot_reports import AutopilotReports
from .codec import FrameCodec, LinkStats, MAVLinkMessage, load_signing_key, new_mavlink
from .lock_on import Candidate, LockOnRule
from .px4 import (
    MAV_AUTOPILOT_INVALID,
    MAV_COMP_ID_ONBOARD_COMPUTER,
    MAV_TYPE_GCS,
    MAV_TYPE_ONBOARD_CONTROLLER,
    mode_name,
)
from .transport import Transport, open_transport, parse_url

log = logging.getLogger("skypilot.mavlink.link")

Handler = Callable[[MAVLinkMessage], None]
MAV_COMP_ID_MISSIONPLANNER = 190  # the component id ground stations (QGC, MAVSDK) use


@dataclass
class LinkConfig:
    url: str = "udpin:0.0.0.0:14540"  # PX4 SITL sends its onboard API stream to 14540
    sysid: int = 1                    # a companion shares the vehicle's system id
    compid: int = MAV_COMP_ID_ONBOARD_COMPUTER
    target_system: int = 0            # 0: any sysid that passes the lock-on rule
    target_component: int = 0         # 0: any compid
    heartbeat_hz: float = 1.0
    link_timeout_s: float = 3.0
    reconnect_interval_s: float = 1.0
    signing_key_file: str = ""        # MAVLink 2 signing when set: unsigned frames refused
    lock_telemetry_messages: int = 3  # telemetry frames needed, with a HEARTBEAT, to lock on
    lock_window_s: float = 2.0        # ... all within this window
    gcs_heartbeat: bool = False       # also heartbeat as a GCS so that PX4 sends its texts
                                      # (PX4 then takes the companion for its GCS: see above)
    gcs_compid: int = MAV_COMP_ID_MISSIONPLANNER  # ... from this component id

    def validate(self) -> None:
        parse_url(self.url)
        check_int("sysid", self.sysid, 1, 255)
        check_int("compid", self.compid, 1, 255)
        check_int("target_system", self.target_system, 0, 255)
        check_int("target_component", self.target_component, 0, 255)
        check_number("heartbeat_hz", self.heartbeat_hz, 0.1, 50.0)
        check_number("link_timeout_s", self.link_timeout_s, 0.1, 600.0)
        check_number("reconnect_interval_s", self.reconnect_interval_s, 0.05, 600.0)
        check_int("lock_telemetry_messages", self.lock_telemetry_messages, 0, 1000)
        check_number("lock_window_s", self.lock_window_s, 0.1, 60.0)
        check_int("gcs_compid", self.gcs_compid, 1, 255)


class Subscription:
    """A bounded queue of the messages of some types; use as a context manager."""

    def __init__(self, link: MavLink, types: Iterable[str], maxsize: int = 1000) -> None:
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

    def __enter__(self) -> Subscription:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class MavLink:
    """Thread-owning link to one autopilot. ``start()``, then ``send``/``subscribe``."""

    def __init__(self, config: LinkConfig) -> None:
        config.validate()
        self.config = config
        key = load_signing_key(config.signing_key_file) if config.signing_key_file else None
        self.codec = FrameCodec(new_mavlink(config.sysid, config.compid, key))
        self.codec.datagram_boundaries = parse_url(config.url).scheme != "serial"
        # the GCS identity's frames: their own sequence numbers (a second component)
        self._gcs_codec = FrameCodec(new_mavlink(config.sysid, config.gcs_compid, key),
                                     stats=self.codec.stats)
        self.target_system = 0      # the locked autopilot (0 until lock-on)
        self.target_component = 0
        self.autopilot_address: tuple[str, int] | None = None
        self.lock_reason = ""       # why this autopilot was chosen (logged, on /diagnostics)
        self._want = (config.target_system, config.target_component)  # 0: any
        self._lock_rule = LockOnRule(config.lock_telemetry_messages, config.lock_window_s)
        # after a loss only the address the link had is taken back, unless the operator says
        # otherwise (accept_new_address); who else tried is named here (bounded)
        self._new_address_allowed = False
        self.refused_peers: dict[object, str] = {}
        self._lock_heartbeat: MAVLinkMessage | None = None
        self._transport: Transport | None = None
        self._handlers: list[Handler] = []
        self._subs: list[Subscription] = []
        self._subs_lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._running = threading.Event()
        self._connected = threading.Event()
        self._ever_connected = False
        # the loop's turns serve this clock; the autopilot's silence and any stream the owner
        # watches (SilenceWatch(..., clock=link.clock), heard in a handler) are counted on it
        self.clock = ServedClock()
        self._silence = SilenceWatch(config.link_timeout_s, clock=self.clock)
        self._last_reopen = 0.0
        self.healthy = True  # the owner clears this on an internal fault: heartbeats stop
        # optional: asked before each HEARTBEAT; False (e.g. a watchdog not fed) skips it
        self.health_check: Callable[[], bool] | None = None
        self.on_connection_change: list[Callable[[bool], None]] = []
        # what the autopilot said, and its mode: PX4's arming check report explains a later
        # refused arm (commands.py)
        self.reports = AutopilotReports()
        self.autopilot_mode = ""

    # --- lifecycle ---
    def start(self) -> MavLink:
        self._transport = open_transport(self.config.url)
        self._running.set()
        self._thread = threading.Thread(target=self._run, name="mavlink-link", daemon=True)
        self._thread.start()
        log.info("link open on %s as sysid %d compid %d", self.config.url,
                 self.config.sysid, self.config.compid)
        if self.config.gcs_heartbeat:
            log.warning("gcs_heartbeat on: also heartbeating as a ground station (compid %d); "
                        "PX4 counts this companion as its GCS link, so its data-link-loss "
                        "failsafe (NAV_DLL_ACT) watches the companion, not a real GCS",
                        self.config.gcs_compid)
        return self

    def close(self) -> None:
        self._running.clear()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        if self._transport is not None:
            self._transport.close()
            self._transport = None

    def __enter__(self) -> MavLink:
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

    @property
    def locked(self) -> bool:
        return self.target_system != 0

    def heard(self) -> list[str]:
        """Who was heard and not (yet) taken as the autopilot: for "no autopilot" messages."""
        return self._lock_rule.heard()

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
    # datagrams read per turn at most: everything queued is heard before the link is judged,
    # but a flood cannot stop our HEARTBEAT
    RX_BURST = 256

    def _run(self) -> None:
        next_hb = 0.0
        period = 1.0 / self.config.heartbeat_hz
        while self._running.is_set():
            transport = self._transport
            now = time.monotonic()
            self.clock.tick(now)  # this turn was served (a late one counts at most MAX_GAP_S)
            if now >= next_hb:
                if self.healthy and (self.health_check is None or self.health_check()):
                    self._send_heartbeat()
                next_hb = now + period
            if transport is None:
                time.sleep(0.01)
                continue
            data = transport.recv(min(0.02, max(0.0, next_hb - now)))
            taken = 0
            while data:
                self._take(data, transport.last_source)
                taken += 1
                if taken >= self.RX_BURST:
                    break  # never read one more than is taken: a datagram read is a datagram heard
                data = transport.recv(0.0)
            self._check_link(time.monotonic())

    def _take(self, data: bytes, source: tuple[str, int] | None) -> None:
        if (self.autopilot_address is not None and source is not None
                and source != self.autopilot_address and self._connected.is_set()):
            # not our autopilot's address: never decoded, never answered
            self.stats.rx_other_address += 1
            return
        for msg in self.codec.unpack(data):
            self._accept(msg, source)

    def _send_heartbeat(self) -> None:
        # base_mode 0 / custom_mode 0: we are not a flight controller; state ACTIVE (4)
        self.send(self.mav.heartbeat_encode(MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID,
                                            0, 0, 4))
        transport = self._transport
        # a client that is itself compid gcs_compid (a GCS tool) sends one heartbeat, not two
        if self.config.gcs_heartbeat and transport is not None and \
                self.config.gcs_compid != self.config.compid:
            gcs = self._gcs_codec
            transport.send(gcs.pack(gcs.mav.heartbeat_encode(MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID,
                                                             0, 0, 4)))

    def _accept(self, msg: MAVLinkMessage, source: tuple[str, int] | None = None) -> None:
        src_sys, src_comp = msg.get_srcSystem(), msg.get_srcComponent()
        if not self._connected.is_set():
            # before lock-on, and after a link loss until the autopilot is heard again
            if not self._consider(msg, source, src_sys, src_comp):
                self.stats.rx_before_lock += 1
                return
            hb, self._lock_heartbeat = self._lock_heartbeat, None
            if hb is not None and hb is not msg:
                self._deliver(hb)  # the HEARTBEAT that locked: mode and armed state at once
        self._deliver(msg)

    def _deliver(self, msg: MAVLinkMessage) -> None:
        if (msg.get_srcSystem(), msg.get_srcComponent()) != (self.target_system, self.target_component):
            self.stats.rx_foreign += 1
            return
        tgt_sys = getattr(msg, "target_system", 0)
        tgt_comp = getattr(msg, "target_component", 0)
        if (tgt_sys not in (0, self.config.sysid)
                or tgt_comp not in (0, self.config.compid)):
            self.stats.rx_not_for_us += 1
            return
        self._silence.heard(time.monotonic())
        if not self._connected.is_set():
            self._connected.set()
            if self._ever_connected:
                self.stats.reconnects += 1
                log.warning("link restored: autopilot %d/%d heard again",
                            self.target_system, self.target_component)
            self._ever_connected = True
            self._notify(True)
        mtype = msg.get_type()
        if mtype in AutopilotReports.TYPES:
            self.reports.feed(msg)
        elif mtype == "HEARTBEAT":
            self.autopilot_mode = mode_name(msg.custom_mode)
        for handler in self._handlers:
            try:
                handler(msg)
            except Exception:  # a handler bug must not kill the link
                log.exception("handler failed on %s", msg.get_type())
        with self._subs_lock:
            subs = [s for s in self._subs if mtype in s.types]
        for sub in subs:
            sub.put(msg)

    def _consider(self, msg: MAVLinkMessage, source: tuple[str, int] | None,
                  src_sys: int, src_comp: int) -> bool:
        """Lock-on bookkeeping for one frame heard while not connected; True when its sender
        is (now) the locked autopilot and the frame is to be delivered."""
        if self.locked and source == self.autopilot_address and (
                (src_sys, src_comp) == (self.target_system, self.target_component)):
            return True  # the autopilot we had, heard again where it was
        if self.locked and source != self.autopilot_address and not self._new_address_allowed:
            self._refuse(source, src_sys, src_comp, msg)
            return False
        want = (self.target_system, self.target_component) if self.locked else self._want
        cand = self._lock_rule.judge(msg, source, want, time.monotonic())
        if cand is None:
            return False
        self._lock_on(cand)
        return True

    def accept_new_address(self) -> None:
        """The operator's command: after a link loss, let the autopilot lock on again from a
        new address (a restarted SITL, a new radio) by the lock-on rule; once, for the next
        lock. Without it only the address the link had is taken back."""
        self._new_address_allowed = True
        log.warning("operator: the next autopilot that passes the lock-on rule may lock from a "
                    "new address")

    def _refuse(self, source: tuple[str, int] | None, src_sys: int, src_comp: int, msg) -> None:
        """A sender at a new address after a loss: counted, named, never answered."""
        self.stats.rx_refused_peer += 1
        where = f"{source[0]}:{source[1]}" if source else "?"
        kind = f", HEARTBEAT autopilot {msg.autopilot}" if msg.get_type() == "HEARTBEAT" else ""
        name = f"{where} (sysid {src_sys} compid {src_comp}{kind})"
        self.stats.refused_peer = name
        if source not in self.refused_peers:
            if len(self.refused_peers) >= 16:
                self.refused_peers.pop(next(iter(self.refused_peers)))
            self.refused_peers[source] = name
            had = self.autopilot_address
            log.warning("refused %s: after the link loss only the autopilot %d/%d at %s is "
                        "taken back (an operator's accept_new_address() allows a new address)",
                        name, self.target_system, self.target_component,
                        f"{had[0]}:{had[1]}" if had else "?")

    def _lock_on(self, cand: Candidate) -> None:
        others = self._lock_rule.others(cand)
        relock = self.locked
        self.target_system, self.target_component = cand.sysid, cand.compid
        self.autopilot_address = cand.source
        self._lock_heartbeat = cand.heartbeat
        self.lock_reason = (f"HEARTBEAT (autopilot type {cand.autopilot}) and "
                            f"{len(cand.telemetry)} telemetry frames in sequence "
                            f"({', '.join(sorted({t for _, t in cand.telemetry}))}) within "
                            f"{self.config.lock_window_s:g} s")
        if self._transport is not None and cand.source is not None:
            self._transport.set_peer(cand.source)
        self._lock_rule.clear()
        self._new_address_allowed = False
        where = f" at {cand.source[0]}:{cand.source[1]}" if cand.source else ""
        log.info("autopilot %s: sysid %d compid %d%s (%s)%s", "heard again" if relock else "locked",
                 cand.sysid, cand.compid, where, self.lock_reason,
                 f"; also heard, not taken: {'; '.join(others)}" if others else "")

    def _check_link(self, now: float) -> None:
        if self._connected.is_set() and self._silence.silent(now):
            self._connected.clear()
            self.stats.link_losses += 1
            self._last_reopen = now
            log.warning("link lost: nothing from autopilot for %.1f s", self._silence.silence_s(now))
            self._notify(False)
        elif (not self._connected.is_set() and self._ever_connected
              and now - self._last_reopen >= self.config.reconnect_interval_s):
            self._last_reopen = now
            self._reopen()

    def _reopen(self) -> None:
        try:
            new = open_transport(self.config.url) if parse_url(self.config.url).scheme != "udpin" else None
        except (OSError, SkypilotError) as exc:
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
