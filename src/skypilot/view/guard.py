"""Who may command the drone from the live view, and how often.

* Bind policy (:func:`check_bind`): a loopback address by default; any other address needs
  ``allow_remote`` and a token, so an open port on a field network never takes commands
  from whoever finds it. Viewing stays open to any client that can reach the port.
* Token (:meth:`CommandGate.authorize`): when a token is configured, every commanding request
  (an instruction, start / hold / land / cancel) carries it, compared in constant time.
* Rate (:class:`RateLimiter`): a token bucket per client; a flood beyond it is refused and
  counted, never queued (the planner's own coalescing still applies behind it).
* Text (:meth:`CommandGate.instruction`): the instruction topic's checks (UTF-8, length,
  control characters: :func:`skypilot.instruction.sanitize`) before anything is published.

Every refusal is counted by reason (:class:`Counters`): the node puts them on /diagnostics.
"""

from __future__ import annotations

import hmac
import ipaddress
import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from skypilot.errors import RefusedInputError
from skypilot.instruction import MAX_CHARS, InstructionError, sanitize

COMMANDS = ("start", "hold", "land", "rtl", "resume", "cancel")
MAX_BODY_BYTES = 4 * MAX_CHARS + 1024  # an instruction at its longest, UTF-8, plus the JSON round it


class Refused(RefusedInputError):
    """A request refused: ``reason`` is the counter's key, the message one line for the client."""

    def __init__(self, reason: str, message: str, status: int = 400) -> None:
        super().__init__(message)
        self.reason, self.status = reason, status


def is_loopback(host: str) -> bool:
    if host in ("localhost", "ip6-localhost"):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def check_bind(host: str, allow_remote: bool, token: str) -> None:
    """RefusedInputError naming the parameter when the bind is not allowed."""
    if is_loopback(host):
        return
    if not allow_remote:
        raise RefusedInputError(f"host {host!r} is not a loopback address: set allow_remote true to serve the network")
    if not token:
        raise RefusedInputError(f"host {host!r} serves the network: set a token (parameter token or the "
                                "SKYPILOT_VIEW_TOKEN environment variable) that every command must carry")


@dataclass
class RateLimiter:
    """A token bucket per key: ``burst`` at once, then ``rate_hz`` sustained."""

    rate_hz: float = 2.0
    burst: int = 4
    clock: Callable[[], float] = time.monotonic
    _buckets: dict[str, tuple[float, float]] = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def allow(self, key: str) -> bool:
        now = self.clock()
        with self._lock:
            level, last = self._buckets.get(key, (float(self.burst), now))
            level = min(float(self.burst), level + (now - last) * self.rate_hz)
            ok = level >= 1.0
            self._buckets[key] = (level - 1.0 if ok else level, now)
            if len(self._buckets) > 1024:  # many clients come and go: forget the full buckets
                self._buckets = {k: v for k, v in self._buckets.items() if v[0] < self.burst}
            return ok


class Counters:
    """Refusals and acceptances by reason, thread-safe."""

    def __init__(self) -> None:
        self._counts: dict[str, int] = {}
        self._lock = threading.Lock()

    def add(self, key: str, n: int = 1) -> None:
        with self._lock:
            self._counts[key] = self._counts.get(key, 0) + n

    def get(self, key: str) -> int:
        with self._lock:
            return self._counts.get(key, 0)

    def values(self) -> dict[str, int]:
        with self._lock:
            return dict(sorted(self._counts.items()))


@dataclass
class CommandGate:
    """The checks every commanding request passes, from the page or from Foxglove."""

    token: str = ""
    limiter: RateLimiter = field(default_factory=RateLimiter)
    counters: Counters = field(default_factory=Counters)

    def authorize(self, client: str, token: str | None) -> None:
        """Token first (a stranger's flood is not rate-limited on anyone's account), then the rate."""
        if self.token and not hmac.compare_digest((token or "").encode(), self.token.encode()):
            self.counters.add("refused_token")
            raise Refused("refused_token", "a command needs the view's token", status=403)
        if not self.limiter.allow(client):
            self.counters.add("refused_rate")
            raise Refused("refused_rate", "too many commands: slow down", status=429)

    def instruction(self, client: str, token: str | None, text: object) -> str:
        """The instruction to publish, checked; Refused otherwise."""
        self.authorize(client, token)
        if not isinstance(text, str):
            self.counters.add("refused_malformed")
            raise Refused("refused_malformed", "an instruction is a text field 'text'")
        try:
            clean = sanitize(text)
        except InstructionError as exc:
            self.counters.add("refused_text")
            raise Refused("refused_text", str(exc)) from None
        self.counters.add("instructions")
        return clean

    def command(self, client: str, token: str | None, name: object) -> str:
        self.authorize(client, token)
        if name not in COMMANDS:
            self.counters.add("refused_unknown")
            raise Refused("refused_unknown", f"unknown command {str(name)[:40]!r}; one of {', '.join(COMMANDS)}")
        self.counters.add("commands")
        return str(name)


def client_message(gate: CommandGate, data: bytes) -> tuple[object, str | None]:
    """A Foxglove client's message on the instruction channel (JSON ``{"data": text, "token": ...}``,
    as Foxglove's Publish panel sends a ``std_msgs/String``-like object): its text and token."""
    if len(data) > MAX_BODY_BYTES:
        gate.counters.add("refused_oversized")
        raise Refused("refused_oversized", f"message of {len(data)} bytes; at most {MAX_BODY_BYTES}")
    try:
        body = json.loads(bytes(data).decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
        body = None
    if not isinstance(body, dict):
        gate.counters.add("refused_malformed")
        raise Refused("refused_malformed", "an instruction message is a JSON object {\"data\": text}")
    token = body.get("token")
    return body.get("data"), token if isinstance(token, str) else None
