"""``SimVehicle``'s reports as PX4 sends them: STATUSTEXT only to a link where a GCS heartbeat
is heard, chunked in 50 characters, and EVENTs (with their sequence protocol) to every link.

PX4 streams STATUSTEXT on a MAVLink instance only while a MAV_TYPE_GCS heartbeat is heard on it
(``is_gcs_connected()``; an onboard controller's heartbeat is not enough in the version measured,
upstream 9ececfd). The simulated vehicle has one socket for every peer, so "a link" is a peer
address here. Texts that wait for a GCS are kept five seconds (PX4 drops older ones), up to a
queue of eight. A text is cut to 126 characters (PX4's mavlink_log buffer) and sent in chunks
of 50 with one ``id`` per text (counting from 0) and ``chunk_seq`` 0, 1, ...
Events go to every peer, numbered from PX4's initial sequence (65525), announced every few
seconds with CURRENT_EVENT_SEQUENCE, and re-sent on REQUEST_EVENT from a buffer of the last 20.
"""

from __future__ import annotations

import logging
import time
from collections import deque

from skypilot.mavlink import events_wire, px4
from skypilot.mavlink import px4_events as ev

log = logging.getLogger("skypilot.sim.vehicle")

GCS_TIMEOUT_S = 3.0          # a GCS stays "connected" this long after its last heartbeat
TEXT_MAX = 126               # PX4's mavlink_log text buffer (127 with the NUL)
TEXT_BACKLOG_S = 5.0         # PX4 does not send texts older than this
EVENT_SEQUENCE_START = 65535 - 10  # PX4's events::initial_event_sequence
EVENT_SEQUENCE_INTERVAL_S = 3.0
ARMING_REPORT_INTERVAL_S = 2.0


class ReportsMixin:
    """Texts, events and who hears them (mixed into ``SimVehicle``)."""

    def _init_reports(self) -> None:
        self.gcs_heartbeats: dict[object, float] = {}  # peer address -> last GCS HEARTBEAT
        self.texts_sent = 0       # STATUSTEXT chunks put on the wire (tests)
        self.events_sent: list[ev.Px4Event] = []
        self._text_id = 0
        self._text_backlog: deque = deque(maxlen=8)  # (time, chunks)
        self._event_seq = EVENT_SEQUENCE_START
        self._event_buffer: deque = deque(maxlen=20)
        self._next_event_seq_report = 0.0
        self._last_report: list | None = None
        self._next_report = 0.0

    # --- who is a GCS ---
    def _note_heartbeat(self, msg, address: object) -> None:
        if msg.type != px4.MAV_TYPE_GCS:
            return
        now = time.monotonic()
        new = now - self.gcs_heartbeats.get(address, -1e9) > GCS_TIMEOUT_S
        self.gcs_heartbeats[address] = now
        if new:  # PX4 sends what is still queued (younger than 5 s) once a GCS appears
            for t, chunks in list(self._text_backlog):
                if now - t < TEXT_BACKLOG_S:
                    for c in chunks:
                        self._send_to(c, address)
            self._send_current_event_sequence(now)

    def gcs_addresses(self, now: float | None = None) -> list[object]:
        now = time.monotonic() if now is None else now
        return [a for a, t in self.gcs_heartbeats.items() if now - t < GCS_TIMEOUT_S]

    def gcs_heard_within(self, seconds: float, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        return any(now - t < seconds for t in self.gcs_heartbeats.values())

    # --- STATUSTEXT ---
    def _text(self, text: str, severity: int = 4, tab: bool = False) -> None:
        """What PX4's mavlink_log_* does: the text in the log, and on the wire to GCS links.
        ``tab``: the text also exists as an event (PX4 ends such texts with a tab)."""
        text = text[:TEXT_MAX - (1 if tab else 0)]
        self.statustexts.append(text)
        self.events.append((time.monotonic(), text))
        log.info("sim: %s", text)
        wire = (text + ("\t" if tab else "")).encode()
        text_id, self._text_id = self._text_id, (self._text_id + 1) & 0xFFFF
        chunks = [self.codec.pack(self.mav.statustext_encode(severity, wire[i:i + 50], text_id, n))
                  for n, i in enumerate(range(0, max(len(wire), 1), 50))]
        now = time.monotonic()
        self._text_backlog.append((now, chunks))
        for address in self.gcs_addresses(now):
            for c in chunks:
                self._send_to(c, address)

    def _send_to(self, data: bytes, address: object) -> None:
        if self.transport is not None:
            self.transport.send(data, to=address)
            self.texts_sent += 1

    # --- EVENT ---
    def _event(self, name: str, external: int, *values: object, internal: int | None = None) -> None:
        eid = ev.event_id(name)
        args = ev.encode_arguments(name, *values)
        seq, self._event_seq = self._event_seq, (self._event_seq + 1) & 0xFFFF
        levels = ev.log_levels(external, internal)
        msg = events_wire.EventMessage(0, 0, eid, self._boot_ms(), seq, levels, args)
        self._event_buffer.append((seq, msg))
        self.events_sent.append(ev.decode_event(eid, seq, levels, args))
        self._send(msg)

    def _send_current_event_sequence(self, now: float) -> None:
        self._next_event_seq_report = now + EVENT_SEQUENCE_INTERVAL_S
        last = (self._event_seq - 1) & 0xFFFF
        flags = 0 if self._event_buffer else events_wire.MAV_EVENT_CURRENT_SEQUENCE_FLAGS_RESET
        self._send(events_wire.CurrentEventSequence(last, flags))

    def _service_events(self, now: float) -> None:
        if now >= self._next_event_seq_report:
            self._send_current_event_sequence(now)
        self._service_arming_report(now)

    def _on_request_event(self, msg, src) -> None:
        have = dict(self._event_buffer)
        seq = msg.first_sequence
        for _ in range(256):  # a request spans at most the buffer; never loop on a bad range
            if seq in have:
                self._send(have[seq])
            else:
                oldest = self._event_buffer[0][0] if self._event_buffer else self._event_seq
                self._send(events_wire.ResponseEventError(
                    src[0], src[1], seq, oldest, events_wire.MAV_EVENT_ERROR_REASON_UNAVAILABLE))
            if seq == msg.last_sequence:
                break
            seq = (seq + 1) & 0xFFFF

    # --- PX4's arming report ---
    def _service_arming_report(self, now: float) -> None:
        """As commander's health and arming checks do (measured on PX4 SITL): a report at boot,
        every 2 s during the estimator's start-up (its health keeps changing), then whenever
        the failing checks change, at most every 2 s: the summary event, one event per failing
        check (info-level ones included), the health summary."""
        checks = [c[:4] for c in self.check_events()]
        if (checks == self._last_report and self.estimator_ready()) or now < self._next_report:
            return
        self._last_report, self._next_report = checks, now + ARMING_REPORT_INTERVAL_S
        self._event("commander_arming_check_summary", ev.LOG_PROTOCOL, 0, 0, 0, 0)
        for name, level, modes, component in checks:
            self._event(name, level, modes, component)
        self._event("commander_health_summary", ev.LOG_PROTOCOL, 0, 0, 0, 0)

    def _report_arm_denied(self) -> None:
        """A refused arm: PX4 says only this (the reasons are in the last check report)."""
        self._event("commander_arm_denied_resolve_failures", 2, internal=ev.LOG_INFO)
        self._text("Arming denied: Resolve system health failures first", 2, tab=True)
