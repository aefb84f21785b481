"""What the autopilot says, as sentences: STATUSTEXT chunks joined, EVENTs decoded.

PX4 explains itself two ways (docs/bridge_px4_texts.md): STATUSTEXT, only on a link where a
GCS heartbeat is heard and split in 50-character chunks, and EVENT messages (410) on every link,
with an id, a level and packed arguments. ``AutopilotReports.feed`` takes either message and
returns the ``Report``s it completes (a text waits for its last chunk; an event is complete at
once). Protocol-level events (arming and health summaries, for a GCS's display) are decoded
but not reported as sentences; an event heard twice (PX4 re-sends on request) is reported once.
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
    kind: str          # "text" (STATUSTEXT) or "event" (EVENT)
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
        event = px4_events.decode_event_message(msg)
        if event.name:
            self.events_decoded += 1
        else:
            self.events_unknown += 1
        if event.is_protocol:
            return []
        return [Report("event", event.external_level, event.text(), now, event.name)]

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
    logger.log(level, "PX4%s: %s", " event" if report.kind == "event" else "", report.text)
    return report.text
