"""Progress bars: a live tqdm bar on a terminal, one plain line every few seconds elsewhere.

tqdm redraws on every update; where the stream is not a terminal (a log file, CI, a pipe) each
redraw would be a new line, so a long run would fill its log. Every
progress bar in the project comes from ``progress``: on a terminal it is tqdm, otherwise a
``LineProgress`` with the same small interface (``update``, ``set_postfix``,
``set_postfix_str``, ``refresh``, ``close``, ``n``, a context manager) that writes at most one
line per ``interval_s`` and a last one at ``close``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import IO, Any

INTERVAL_S = 5.0  # non-terminal: seconds between progress lines


def progress(total: int | None = None, desc: str = "", unit: str = "it", initial: int = 0, disable: bool = False,
             leave: bool = True, stream: IO[str] | None = None, interval_s: float | None = None) -> Any:
    """A progress bar on ``stream`` (default: stderr at call time): tqdm where it is a terminal,
    else a ``LineProgress`` writing a line every ``interval_s`` seconds (default ``INTERVAL_S``)."""
    out = sys.stderr if stream is None else stream
    if not disable and _is_tty(out):
        from tqdm import tqdm  # noqa: PLC0415 - only terminals need it

        return tqdm(total=total, desc=desc, unit=unit, initial=initial, leave=leave, file=out, dynamic_ncols=True)
    return LineProgress(total, desc, unit, initial, disable, out, INTERVAL_S if interval_s is None else interval_s)


def _is_tty(stream: IO[str]) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


class LineProgress:
    """A progress bar for logs: ``desc: n/total unit (pct), elapsed, left, postfix`` at most once
    per ``interval_s`` (the first update included) and once more at ``close`` if anything
    changed since the last line. ``clock`` is injectable for tests."""

    def __init__(self, total: int | None = None, desc: str = "", unit: str = "it", initial: int = 0, disable: bool = False,
                 stream: IO[str] | None = None, interval_s: float = INTERVAL_S, clock: Callable[[], float] = time.monotonic) -> None:
        self.total, self.desc, self.unit, self.n = total, desc, unit, initial
        self.disable, self.interval_s, self._clock = disable, max(0.0, float(interval_s)), clock
        self._stream = stream
        self._t0 = clock()
        self._last_t: float | None = None
        self._last_n: int | None = None
        self._postfix = ""
        self.lines = 0  # lines written so far

    def __enter__(self) -> LineProgress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def update(self, n: int = 1) -> None:
        self.n += n
        self.refresh()

    def set_postfix(self, **kwargs: Any) -> None:
        self._postfix = ", ".join(f"{k}={v}" for k, v in kwargs.items())

    def set_postfix_str(self, s: str = "") -> None:
        self._postfix = str(s)

    def refresh(self) -> None:
        """Write a line if the last one is ``interval_s`` old (or there is none yet)."""
        now = self._clock()
        if self._last_t is None or now - self._last_t >= self.interval_s:
            self._write(now)

    def close(self) -> None:
        if self._last_n != self.n:
            self._write(self._clock())
        self.disable = True  # nothing after close

    def _write(self, now: float) -> None:
        if self.disable:
            return
        self._last_t, self._last_n = now, self.n
        elapsed = now - self._t0
        head = f"{self.desc}: " if self.desc else ""
        if self.total:
            line = f"{head}{self.n}/{self.total} {self.unit} ({100 * self.n / self.total:.0f} %), {_clock_text(elapsed)} elapsed"
            if 0 < self.n < self.total and elapsed >= 1.0:  # a rate needs some time behind it
                line += f", ~{_clock_text(elapsed * (self.total - self.n) / self.n)} left"
        else:
            line = f"{head}{self.n} {self.unit}, {_clock_text(elapsed)} elapsed"
        if self._postfix:
            line += f", {self._postfix}"
        out = sys.stderr if self._stream is None else self._stream
        print(line, file=out, flush=True)
        self.lines += 1


def _clock_text(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"
