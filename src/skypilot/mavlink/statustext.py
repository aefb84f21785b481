"""STATUSTEXT reassembly: PX4 splits a text longer than 50 characters into chunks.

PX4's STATUSTEXT stream (modules/mavlink/streams/STATUSTEXT.hpp) gives every text an ``id``
(a counter, so the first text of a boot has id 0) and numbers its chunks from ``chunk_seq`` 0;
every chunk but the last holds exactly 50 characters, the last fewer (NUL-padded), and a text
of exactly 50, 100 ... characters ends on a full chunk. So a chunk shorter than 50 ends its
text; a full one waits for the next chunk of the same sender and id, or for ``flush_after_s``
(a lost or absent last chunk). A chunk from another id, or out of order, closes the text
before it with what arrived, marked ``[...]`` where a chunk is missing. PX4 ends texts that
also exist as events with a tab (for a GCS that shows the event instead); it is stripped.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

CHUNK = 50


@dataclass(frozen=True)
class StatusText:
    severity: int
    text: str
    source: tuple[int, int] = (0, 0)


@dataclass
class _Partial:
    severity: int
    text_id: int
    parts: list[str] = field(default_factory=list)
    next_seq: int = 0
    gap: bool = False
    since: float = 0.0

    def joined(self) -> str:
        return "".join(self.parts) + (" [...]" if self.gap else "")


def chunk_text(msg) -> tuple[str, bool]:
    """The text of one STATUSTEXT and whether it is a full 50-character chunk."""
    raw = msg.text
    if isinstance(raw, str):
        raw = raw.encode("utf-8", "replace")
    raw = bytes(raw)
    full = len(raw) >= CHUNK and b"\x00" not in raw[:CHUNK]
    return raw.split(b"\x00", 1)[0].decode("utf-8", "replace"), full


def clean(text: str) -> str:
    return text.strip().replace("\t", " ").strip()


class TextAssembler:
    """Feed STATUSTEXT messages (``add``), get whole texts back; ``flush`` on a timer."""

    def __init__(self, flush_after_s: float = 0.5) -> None:
        self.flush_after_s = flush_after_s
        self._open: dict[tuple[int, int], _Partial] = {}

    def add(self, msg, now: float | None = None) -> list[StatusText]:
        now = time.monotonic() if now is None else now
        src = (msg.get_srcSystem(), msg.get_srcComponent())
        text, full = chunk_text(msg)
        text_id = int(getattr(msg, "id", 0) or 0)
        seq = int(getattr(msg, "chunk_seq", 0) or 0)
        out: list[StatusText] = []
        part = self._open.get(src)
        if part is not None and (part.text_id != text_id or seq != part.next_seq):
            if part.text_id == text_id and seq > part.next_seq:
                part.gap = True  # a lost chunk inside this text: keep going
            else:
                out.append(self._close(src))
                part = None
        if part is None:
            part = _Partial(msg.severity, text_id, gap=seq > 0, since=now)
            self._open[src] = part
        part.parts.append(text)
        part.next_seq = seq + 1
        if not full:
            out.append(self._close(src))
        return [t for t in out if t.text]

    def flush(self, now: float | None = None) -> list[StatusText]:
        """Texts whose last chunk has not come within ``flush_after_s``."""
        now = time.monotonic() if now is None else now
        stale = [s for s, p in self._open.items() if now - p.since >= self.flush_after_s]
        return [t for t in (self._close(s) for s in stale) if t.text]

    def _close(self, src: tuple[int, int]) -> StatusText:
        part = self._open.pop(src)
        return StatusText(part.severity, clean(part.joined()), src)
