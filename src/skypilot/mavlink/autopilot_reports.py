"""What the autopilot says, as sentences: STATUSTEXT chunks joined, EVENTs decoded.

PX4 explains itself two ways (docs/bridge_px4_texts.md): STATUSTEXT, only on a link where a
GCS heartbeat is heard and split in 50-character chunks, and EVENT messages (410) on every link,
with an id, a level and packed arguments. ``AutopilotReports.feed`` takes either message and
returns the ``Report``s it completes (a text waits for its last chunk; an event is complete at
once). Protocol-level events (arming and health summaries, for a GCS's display) are decoded
but not reported as sentences; an event heard twice (PX4 re-sends on request) is reported once.

PX4 answers a refused arm with only "Arming denied: Resolve system health failures first"; the
reasons are in its arming check report, sent at boot and whenever the checks change: the
summary event, one event per failing check, the health summary (measured on PX4 SITL). The
last complete report is kept (``checks``), and ``blocking(mode)`` names the checks that keep
the vehicle from arming in that mode.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass

from . import px4_events
from .statustext import TextAssembler

SEVERITY_NAMES = ("emergency", "alert", "critical", "error", "warning", "notice", "info", "debug")


@dataclass(frozen=True)
class Report:
    kind: str          # "text" (STATUSTEXT), "event" (EVENT) or "checks" (a check report)
    severity: int      # MAV_SEVERITY / events log level: 0 emergency ... 7 debug
    text: str
    at: float = 0.0    # time.monotonic() when complete
    event_name: str = ""

    @property
    def severity_name(self) -> str:
        return SEVERITY_NAMES[self.severity] if 0 <= self.severity < 8 else str(self.severity)

    def __str__(self) -> str:
        return self.text


class AutopilotReports:
    """Feed STATUSTEXT and EVENT messages; keeps the last ``keep`` reports (``recent``)."""

    TYPES = frozenset({"STATUSTEXT", "EVENT"})

    def __init__(self, keep: int = 50, flush_after_s: float = 0.5) -> None:
        self.texts = TextAssembler(flush_after_s)
        self.recent: deque[Report] = deque(maxlen=keep)
        self._seen_events: deque[tuple[int, int]] = deque(maxlen=64)  # (sequence, id)
        self.events_decoded = 0
        self.events_unknown = 0
        self.checks: tuple[px4_events.Px4Event, ...] = ()  # the last complete check report
        self.last_sequence: int | None = None  # of the newest event heard
        self._report: list[px4_events.Px4Event] | None = None  # one being received

    def feed(self, msg, now: float | None = None) -> list[Report]:
        now = time.monotonic() if now is None else now
        out: list[Report] = []
        mtype = msg.get_type()
        if mtype == "STATUSTEXT":
            out = [Report("text", t.severity, t.text, now) for t in self.texts.add(msg, now)]
        elif mtype == "EVENT":
            out = self._event(msg, now)
        out += self.flush(now)
        self.recent.extend(out)
        return out

    def flush(self, now: float | None = None) -> list[Report]:
        """Texts whose last chunk never came (call on a timer; ``feed`` calls it too)."""
        now = time.monotonic() if now is None else now
        return [Report("text", t.severity, t.text, now) for t in self.texts.flush(now)]

    def _event(self, msg, now: float) -> list[Report]:
        key = (msg.sequence, msg.id)
        if key in self._seen_events:
            return []
        self._seen_events.append(key)
        if self.last_sequence is None or 0 < (msg.sequence - self.last_sequence) % 65536 < 32768:
            self.last_sequence = msg.sequence
        event = px4_events.decode_event_message(msg)
        if event.name:
            self.events_decoded += 1
        else:
            self.events_unknown += 1
        if event.name == "commander_arming_check_summary":
            self._report = []
        elif event.name == "commander_health_summary":
            if self._report is not None:
                changed = tuple(self._report) != self.checks
                self.checks, self._report = tuple(self._report), None
                if changed:
                    return [self._checks_report(now)]
        elif self._report is not None and event.check_modes is not None:
            self._report.append(event)
            return []  # part of the report: told as a whole when it changes
        if event.is_protocol:
            return []
        return [Report("event", event.external_level, event.text(), now, event.name)]

    def _checks_report(self, now: float) -> Report:
        """PX4's failing checks (warnings and worse) as one line, when the report changed."""
        bad = [e for e in self.checks if e.external_level <= px4_events.LOG_WARNING]
        text = "; ".join(e.text() for e in bad) if bad else "none"
        return Report("checks", min((e.external_level for e in bad), default=6),
                      f"arming checks failing: {text}", now)

    def blocking(self, mode_name: str) -> list[str]:
        """The checks of the last report that keep the vehicle from arming in ``mode_name``."""
        group = px4_events.mode_group(mode_name)
        return [e.text() for e in self.checks if e.blocks(group)]

    def since(self, t: float) -> list[Report]:
        return [r for r in list(self.recent) if r.at >= t]


def explain(reports: list[Report]) -> tuple[str, ...]:
    """The sentences of ``reports`` once each, texts and events merged (PX4 often says the
    same thing both ways: "Preflight Fail: X" and the event "X")."""
    out: list[str] = []
    for r in reports:
        text = r.text
        if text and not any(text == o or text in o for o in out):
            out.append(text)
    return tuple(out)


def log_report(report: Report, logger) -> str:
    """Log one of the autopilot's sentences ("PX4: ..."; warnings and worse at WARNING) and
    return it (the bridge keeps the last one as ``last_statustext``)."""
    level = 30 if report.severity <= 4 else 20  # logging.WARNING / logging.INFO
    logger.log(level, "PX4%s: %s", "" if report.kind == "text" else " " + report.kind, report.text)
    return report.text
