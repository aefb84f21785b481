"""The operator console's HTTP server: static files and a small JSON API, standard library only.

* ``GET /`` and ``GET /static/<file>``: the page (files of one directory; nothing else is served);
* ``GET /api/state``: :meth:`ViewState.snapshot` plus the server's refusal counters;
* ``POST /api/instruction`` ``{"text": ..., "token": ...}``: checked by the
  :class:`~skypilot.view.guard.CommandGate`, then handed to ``on_instruction``;
* ``POST /api/command`` ``{"name": "start" | "hold" | ..., "token": ...}``: likewise, ``on_command``.

The token may also come in the ``X-Skypilot-Token`` header. Bodies over
:data:`~skypilot.view.guard.MAX_BODY_BYTES` or not JSON objects are refused and counted.
"""

from __future__ import annotations

import json
import mimetypes
import threading
from collections.abc import Callable
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

from skypilot.view.guard import MAX_BODY_BYTES, CommandGate, Refused
from skypilot.view.state import ViewState

Handler = Callable[[str], dict[str, Any]]


class ConsoleServer:
    """Serves ``static_dir`` and the API on ``host:port`` (0 = any free port) in a thread."""

    def __init__(self, host: str, port: int, static_dir: Path, state: ViewState, gate: CommandGate,
                 on_instruction: Handler, on_command: Handler,
                 extra_status: Callable[[], dict[str, Any]] = dict) -> None:
        self.static_dir = static_dir.resolve()
        self.state, self.gate = state, gate
        self.on_instruction, self.on_command, self.extra_status = on_instruction, on_command, extra_status
        console = self

        class _Handler(_ConsoleHandler):
            server_console = console

        self.httpd = ThreadingHTTPServer((host, port), _Handler)
        self.httpd.daemon_threads = True
        self._thread = threading.Thread(target=self.httpd.serve_forever, name="console-http", daemon=True)

    @property
    def port(self) -> int:
        return int(self.httpd.server_address[1])

    def start(self) -> ConsoleServer:
        self._thread.start()
        return self

    def stop(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        self._thread.join(timeout=5.0)


class _ConsoleHandler(BaseHTTPRequestHandler):
    server_console: ConsoleServer
    # HTTP/1.0: one request a connection, so a stopped server (or a dropped link) is seen by the
    # page's next poll, not hidden behind a kept-alive connection to a handler thread
    protocol_version = "HTTP/1.0"

    def log_message(self, format: str, *args: Any) -> None:
        pass  # the node reports on /diagnostics; a log line per poll would drown its log

    def _send(self, status: int, body: bytes, ctype: str = "application/json") -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _json(self, status: int, obj: dict[str, Any]) -> None:
        self._send(status, json.dumps(obj).encode())

    def do_GET(self) -> None:  # noqa: N802 - the stdlib's name
        c = self.server_console
        path = self.path.split("?", 1)[0]
        if path == "/api/state":
            snap = c.state.snapshot()
            snap["server"] = {"counters": c.gate.counters.values(), "token_required": bool(c.gate.token),
                              **c.extra_status()}
            self._json(200, snap)
            return
        name = "index.html" if path in ("/", "/index.html") else path.removeprefix("/static/")
        target = (c.static_dir / name).resolve()
        if path != "/" and not path.startswith("/static/") and path != "/index.html" or \
                target.parent != c.static_dir or not target.is_file():
            self._json(404, {"error": f"no such page {path[:80]!r}"})
            return
        ctype = mimetypes.guess_type(target.name)[0] or "application/octet-stream"
        self._send(200, target.read_bytes(), ctype)

    def do_POST(self) -> None:  # noqa: N802
        c = self.server_console
        client = self.client_address[0]
        try:
            body = self._body()
            token = self.headers.get("X-Skypilot-Token") or body.get("token")
            if self.path == "/api/instruction":
                text = c.gate.instruction(client, token if isinstance(token, str) else None, body.get("text"))
                self._json(200, {"ok": True, **c.on_instruction(text)})
            elif self.path == "/api/command":
                name = c.gate.command(client, token if isinstance(token, str) else None, body.get("name"))
                self._json(200, {"ok": True, **c.on_command(name)})
            else:
                c.gate.counters.add("refused_unknown")
                self._json(404, {"ok": False, "error": f"no such command endpoint {self.path[:80]!r}"})
        except Refused as exc:
            self._json(exc.status, {"ok": False, "error": str(exc), "reason": exc.reason})

    def _body(self) -> dict[str, Any]:
        gate = self.server_console.gate
        try:
            length = int(self.headers.get("Content-Length", "0"))
        except ValueError:
            length = -1
        if length < 0 or length > MAX_BODY_BYTES:
            gate.counters.add("refused_oversized")
            self.close_connection = True  # the rest of an oversized body is not read
            raise Refused("refused_oversized", f"request body of {length} bytes; at most {MAX_BODY_BYTES}",
                          status=HTTPStatus.REQUEST_ENTITY_TOO_LARGE)
        raw = self.rfile.read(length)
        try:
            body = json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
            body = None
        if not isinstance(body, dict):
            gate.counters.add("refused_malformed")
            raise Refused("refused_malformed", "the request body must be a JSON object")
        return body
