"""A real HTTP server on 127.0.0.1 that speaks the OpenAI chat-completions protocol.

The stand-in for GPT-4o / vLLM / llama-server in tests and measurements: the ``openai`` backend
talks to it over real sockets exactly as it would to a remote server. Written from the API
reference: ``POST /v1/chat/completions`` (``chat.completion`` objects with ``choices`` and
``usage``), ``GET /v1/models``, errors as ``{"error": {"message", "type", "param", "code"}}``.

What it answers, in this order:

* a *script*: a list of :class:`Reply` (a text, or a fault: HTTP 500, 429 with Retry-After, a
  delay past the client's timeout, a malformed body, a reply that streams a chunk every few
  seconds and never ends, a huge reply), one per request, consumed in order;
* then a *responder*: a callable ``messages -> text``, or any LLMBackend (the tiny transformers
  model, the proposer) that gets the request's parameters.

It counts requests and tokens (``stats``), so "calls and tokens per episode" are measured at
the server, not claimed by the client::

    with LoopbackServer(lambda msgs: "N E E") as srv:
        backend = OpenAIBackend(srv.base_url, model="loopback")
"""

from __future__ import annotations

import json
import threading
import time
import uuid
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

from skypilot.llm.backend import ChatMessage, GenerationParams
from skypilot.llm.openai_backend import estimate_tokens

Responder = Callable[[list[dict[str, str]]], str]


@dataclass(frozen=True)
class Reply:
    """One scripted answer. ``text`` with status 200 is a normal completion; a ``status`` >= 400
    answers an error body; ``delay_s`` sleeps first (past a client timeout: the client gives up);
    ``raw`` replaces the body verbatim (malformed JSON, an object with no choices, ...);
    ``drip_s`` sends the headers and then one byte of a JSON body every ``drip_s`` seconds,
    forever (until the client goes or the server stops); ``huge_bytes`` streams a completion
    whose text is that many bytes, in chunks, without a Content-Length."""

    text: str = ""
    status: int = 200
    retry_after: float | None = None
    delay_s: float = 0.0
    raw: bytes | None = None
    finish_reason: str = "stop"
    usage: bool = True
    prompt_tokens: int | None = None  # None: counted by the server's token_counter
    completion_tokens: int | None = None
    drip_s: float | None = None
    huge_bytes: int = 0

    @classmethod
    def endless(cls, every_s: float = 2.0) -> Reply:
        return cls(drip_s=every_s)

    @classmethod
    def huge(cls, n_bytes: int) -> Reply:
        return cls(huge_bytes=n_bytes)

    @classmethod
    def error(cls, status: int = 500) -> Reply:
        return cls(status=status)

    @classmethod
    def rate_limited(cls, retry_after: float = 0.0) -> Reply:
        return cls(status=429, retry_after=retry_after)

    @classmethod
    def slow(cls, delay_s: float, text: str = "") -> Reply:
        return cls(text=text, delay_s=delay_s)

    @classmethod
    def malformed(cls, raw: bytes = b'{"id": "chatcmpl-1", "choices": [{"message": ') -> Reply:
        return cls(raw=raw)


@dataclass
class ServerStats:
    requests: int = 0  # every HTTP request to the completions endpoint
    completions: int = 0  # of which answered 200 with a completion
    prompt_tokens: int = 0
    completion_tokens: int = 0
    faults: int = 0
    bodies: list[dict[str, Any]] = field(default_factory=list)  # the decoded request bodies, in order

    def as_dict(self) -> dict[str, int]:
        return {"requests": self.requests, "completions": self.completions, "prompt_tokens": self.prompt_tokens,
                "completion_tokens": self.completion_tokens, "faults": self.faults}


_ERROR_TYPES = {400: "invalid_request_error", 401: "authentication_error", 404: "not_found_error",
                429: "rate_limit_exceeded", 500: "server_error", 503: "server_error"}


class LoopbackServer:
    def __init__(self, responder: Responder | Any | None = None, script: Iterable[Reply | str] = (), *,
                 model: str = "loopback", api_key: str | None = None,
                 token_counter: Callable[[str], int] | None = None, host: str = "127.0.0.1", port: int = 0):
        self.responder = responder
        self.script: list[Reply] = [Reply(s) if isinstance(s, str) else s for s in script]
        self.model = model
        self.api_key = api_key
        self.count = token_counter or estimate_tokens
        self.stats = ServerStats()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._httpd = ThreadingHTTPServer((host, port), self._handler_class())
        self._httpd.daemon_threads = True
        self._thread: threading.Thread | None = None

    # -- life cycle -------------------------------------------------------------------------
    @property
    def port(self) -> int:
        return int(self._httpd.server_address[1])

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.port}/v1"

    def start(self) -> LoopbackServer:
        if self._thread is None:
            # A short poll interval: stop() (shutdown) returns within 50 ms, tests tear down fast.
            self._thread = threading.Thread(target=self._httpd.serve_forever, kwargs={"poll_interval": 0.05},
                                            name="loopback-llm", daemon=True)
            self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()  # wakes handlers sleeping in a delay fault
        if self._thread is not None:
            self._httpd.shutdown()
            self._thread.join(timeout=5)
            self._thread = None
        self._httpd.server_close()

    def __enter__(self) -> LoopbackServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def push(self, *replies: Reply | str) -> None:
        """Append to the script (a test queues faults between calls)."""
        with self._lock:
            self.script.extend(Reply(r) if isinstance(r, str) else r for r in replies)

    # -- answers ----------------------------------------------------------------------------
    def _next_reply(self, messages: list[dict[str, str]], body: dict[str, Any]) -> Reply:
        with self._lock:
            if self.script:
                return self.script.pop(0)
        if self.responder is None:
            return Reply(status=500, text="loopback server: script exhausted and no responder")
        if hasattr(self.responder, "chat"):  # an LLMBackend
            params = GenerationParams(
                max_new_tokens=int(body.get("max_tokens") or body.get("max_completion_tokens") or 512),
                temperature=float(body.get("temperature", 0.7)), top_p=float(body.get("top_p", 1.0)),
                top_k=int(body.get("top_k", 0)), seed=int(body.get("seed", 0)))
            out = self.responder.chat([ChatMessage(m["role"], m["content"]) for m in messages], params)
            # The backend's own counts (its tokenizer), not the server's estimate.
            return Reply(out.text, finish_reason=out.finish_reason, prompt_tokens=out.prompt_tokens,
                         completion_tokens=out.completion_tokens)
        return Reply(str(self.responder(messages)))

    def _handler_class(self) -> type[BaseHTTPRequestHandler]:
        return type("Handler", (_Handler,), {"loopback": self})


class _Handler(BaseHTTPRequestHandler):
    """The chat-completions routes; ``_handler_class`` binds a subclass to its LoopbackServer."""

    loopback: LoopbackServer  # set on the per-server subclass
    protocol_version = "HTTP/1.1"  # keep-alive, as real servers; every answer has a Content-Length
    # TCP_NODELAY, as uvicorn (vLLM) sets it: headers and body go out as two writes, and with
    # Nagle's algorithm against the client's delayed ACK every answer waited 40 ms
    disable_nagle_algorithm = True

    def log_message(self, fmt: str, *args: Any) -> None:  # quiet: tests read stats, not logs
        pass

    def _send(self, status: int, payload: Any, headers: dict[str, str] | None = None,
              raw: bytes | None = None) -> None:
        data = raw if raw is not None else json.dumps(payload).encode("utf-8")
        try:
            self.send_response(status)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            for k, v in (headers or {}).items():
                self.send_header(k, v)
            self.end_headers()
            self.wfile.write(data)
        except (BrokenPipeError, ConnectionResetError):  # the client gave up (timeout)
            pass

    def _error(self, status: int, message: str, param: str | None = None,
               headers: dict[str, str] | None = None) -> None:
        self._send(status, {"error": {"message": message, "type": _ERROR_TYPES.get(status, "error"),
                                      "param": param, "code": None}}, headers)

    def _authorised(self) -> bool:
        if self.loopback.api_key is None:
            return True
        if self.headers.get("Authorization", "") == f"Bearer {self.loopback.api_key}":
            return True
        self._error(401, "Incorrect API key provided.")
        return False

    def do_GET(self) -> None:  # noqa: N802 (http.server's naming)
        if self.path.rstrip("/") != "/v1/models":
            return self._error(404, f"no route GET {self.path}")
        if self._authorised():
            self._send(200, {"object": "list", "data": [
                {"id": self.loopback.model, "object": "model", "created": 0, "owned_by": "skypilot"}]})

    def do_POST(self) -> None:  # noqa: N802
        request = self._read_chat_request()
        if request is None:
            return
        msgs, body = request
        lb = self.loopback
        with lb._lock:
            lb.stats.requests += 1
            lb.stats.bodies.append(body)
        try:
            reply = lb._next_reply(msgs, body)
        except Exception as exc:  # a broken responder is a 500, as on a real server
            reply = Reply(status=500, text=f"{type(exc).__name__}: {exc}")
        if reply.delay_s and lb._stop.wait(reply.delay_s):
            return
        if reply.status != 200:
            with lb._lock:
                lb.stats.faults += 1
            hdr = {"Retry-After": f"{reply.retry_after:g}"} if reply.retry_after is not None else None
            return self._error(reply.status, reply.text or f"scripted HTTP {reply.status}", headers=hdr)
        if reply.raw is not None or reply.drip_s is not None or reply.huge_bytes:
            with lb._lock:
                lb.stats.faults += 1
        if reply.raw is not None:
            return self._send(200, None, raw=reply.raw)
        if reply.drip_s is not None:
            return self._stream(self._drip(reply.drip_s))
        if reply.huge_bytes:
            return self._stream(self._huge(reply.huge_bytes))
        self._send(200, self._completion(reply, msgs, body))

    def _stream(self, pieces: Iterable[bytes]) -> None:
        """A 200 answer in chunked transfer encoding, one chunk per piece."""
        try:
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Transfer-Encoding", "chunked")
            self.end_headers()
            for piece in pieces:
                self.wfile.write(b"%x\r\n%s\r\n" % (len(piece), piece))
                self.wfile.flush()
            self.wfile.write(b"0\r\n\r\n")
        except (BrokenPipeError, ConnectionResetError):  # the client gave up
            pass
        self.close_connection = True

    def _drip(self, every_s: float) -> Iterable[bytes]:
        yield b'{"choices": [{"message": {"role": "assistant", "content": "'
        while not self.loopback._stop.wait(every_s):
            yield b"N"

    def _huge(self, n_bytes: int) -> Iterable[bytes]:
        yield b'{"choices": [{"message": {"role": "assistant", "content": "'
        piece = b"N " * 32768
        for _ in range(n_bytes // len(piece) + 1):
            if self.loopback._stop.is_set():
                return
            yield piece
        yield b'"}, "finish_reason": "stop"}]}'

    def _read_chat_request(self) -> tuple[list[dict[str, str]], dict[str, Any]] | None:
        """(messages, body) of a well-formed, authorised chat-completions request; None once an
        error answer (404, 401, 400) has been sent."""
        length = int(self.headers.get("Content-Length") or 0)
        raw_body = self.rfile.read(length) if length else b""
        if self.path.rstrip("/") != "/v1/chat/completions":
            self._error(404, f"no route POST {self.path}")
            return None
        if not self._authorised():
            return None
        try:
            body = json.loads(raw_body)
        except ValueError:
            self._error(400, "request body is not JSON")
            return None
        msgs = body.get("messages") if isinstance(body, dict) else None
        if not isinstance(msgs, list) or not msgs or not all(
                isinstance(m, dict) and isinstance(m.get("role"), str) and isinstance(m.get("content"), str)
                for m in msgs):
            self._error(400, "'messages' must be a non-empty list of {role, content}", "messages")
            return None
        return msgs, body

    def _completion(self, reply: Reply, msgs: list[dict[str, str]], body: dict[str, Any]) -> dict[str, Any]:
        """The ``chat.completion`` object of a text reply, its tokens counted into the stats."""
        lb = self.loopback
        pt = reply.prompt_tokens if reply.prompt_tokens is not None else sum(
            lb.count(m["content"]) + 4 for m in msgs)
        ct = reply.completion_tokens if reply.completion_tokens is not None else lb.count(reply.text)
        with lb._lock:
            lb.stats.completions += 1
            lb.stats.prompt_tokens += pt
            lb.stats.completion_tokens += ct
        payload: dict[str, Any] = {
            "id": f"chatcmpl-{uuid.uuid4().hex[:24]}", "object": "chat.completion",
            "created": int(time.time()), "model": str(body.get("model") or lb.model),
            "system_fingerprint": None,
            "choices": [{"index": 0, "message": {"role": "assistant", "content": reply.text},
                         "logprobs": None, "finish_reason": reply.finish_reason}],
        }
        if reply.usage:
            payload["usage"] = {"prompt_tokens": pt, "completion_tokens": ct, "total_tokens": pt + ct}
        return payload


def main(argv: list[str] | None = None) -> int:
    """Serve a local model directory over the chat-completions protocol (a stand-in for
    ``vllm serve`` on a machine without vLLM): ``python -m skypilot.llm.loopback_server
    --model-dir DIR [--port 8000]``; Ctrl-C stops it and prints the request and token counts."""
    import argparse
    import sys

    from skypilot.llm.backend import LLMError

    ap = argparse.ArgumentParser(prog="python -m skypilot.llm.loopback_server", description=main.__doc__.splitlines()[0])  # type: ignore[union-attr]  # main has a docstring
    ap.add_argument("--model-dir", required=True)
    ap.add_argument("--port", type=int, default=8000)
    ap.add_argument("--name", default=None, help="served model name (default: the directory's name)")
    ap.add_argument("--api-key", default=None, help="require this bearer key")
    a = ap.parse_args(argv)
    try:
        from skypilot.llm.hf_backend import TransformersBackend

        backend = TransformersBackend(a.model_dir)
        srv = LoopbackServer(backend, model=a.name or Path(a.model_dir).name, api_key=a.api_key, port=a.port)
    except (LLMError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    import signal

    def _stop(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _stop)  # a service manager stops it like Ctrl-C: counts printed
    print(f"serving {a.model_dir} at {srv.base_url} (Ctrl-C stops)", flush=True)
    srv.start()
    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        pass
    finally:
        srv.stop()
        print(json.dumps(srv.stats.as_dict()))
    return 0


__all__ = ["LoopbackServer", "Reply", "ServerStats"]


if __name__ == "__main__":
    raise SystemExit(main())
