"""The ``openai`` backend: any OpenAI-compatible chat-completions server (GPT-4o as in the
paper, vLLM, llama.cpp's llama-server, Ollama), one class; only the base URL, the model name,
the key and ``extra_body`` differ between them (docs/llm_backends.md has the commands).

POST ``{base_url}/chat/completions`` with the messages, temperature, top_p, max_tokens and the
seed. 429 and 5xx answers, timeouts, refused connections and a body that is not JSON are
retried with exponential back-off (a server's ``Retry-After`` wins, capped); anything else, or
the last failure, is an :class:`~skypilot.llm.backend.LLMError` that names the server and the
cause. Token counts come from the response's ``usage``; a server that sends none gets an
estimate (``extras["usage_estimated"]``).

``timeout_s`` is one deadline for the whole call: connecting, waiting for the first byte,
reading the reply (at most ``max_reply_bytes``) and every retry and back-off wait, whatever the
server does (a reply that trickles forever, one that never starts, one without end). A
:class:`~skypilot.llm.backend.CallBudget` passed to ``chat`` tightens it and adds a cancel
event; the calling thread waits on both, the HTTP exchange runs in a helper thread whose socket
is shut when the caller gives up.
"""

from __future__ import annotations

import email.utils
import ipaddress
import json
import os
import random
import re
import socket
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlsplit

from skypilot.llm.backend import (
    POLL_S,
    CallBudget,
    ChatMessage,
    Completion,
    GenerationParams,
    LLMCancelled,
    LLMError,
    LLMTimeout,
    PlanningContext,
)
from skypilot.llm.prompts import strip_thinking
from skypilot.validation import ValidationError, check_int, check_number

OPENAI_URL = "https://api.openai.com/v1"
MAX_REPLY_BYTES = 4 << 20  # a 100 x 100 plan is about 20 kB of moves; 4 MiB is far past any answer
PREFLIGHT_S = 5.0
_TOKENISH = re.compile(r"\w+|[^\w\s]")


def estimate_tokens(text: str) -> int:
    """A tokenizer-free count (words and punctuation marks): within a factor of about 1.3 of a
    BPE count on prompts like ours; used only when the server reports no usage."""
    return len(_TOKENISH.findall(text))


class _Retryable(Exception):
    def __init__(self, message: str, retry_after: float | None = None):
        super().__init__(message)
        self.retry_after = retry_after


def _retry_after(value: str | None) -> float | None:
    """Seconds from a Retry-After header: a number, or an HTTP date."""
    if not value:
        return None
    try:
        return max(0.0, float(value))
    except ValueError:
        pass
    try:
        when = email.utils.parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    return max(0.0, when.timestamp() - time.time())


def _error_text(raw: bytes) -> str:
    """The server's own words: ``{"error": {"message": ...}}`` or the start of the body."""
    try:
        err = json.loads(raw).get("error")
        if isinstance(err, dict) and err.get("message"):
            return str(err["message"])[:300]
        if isinstance(err, str):
            return err[:300]
    except Exception:  # a body that is not JSON: show it raw
        pass
    return raw[:200].decode("utf-8", "replace").strip() or "(empty body)"


class _TooBig(Exception):
    pass


class _Expired(Exception):
    """The budget's deadline passed in the middle of an attempt."""


def is_loopback(url: str) -> bool:
    """Whether ``url``'s host is this machine (localhost, 127.0.0.0/8, ::1): such a server is
    reached directly, never through the http(s)_proxy of the environment (httpx honours it and
    would send a local llama-server's requests to the proxy)."""
    host = (urlsplit(url).hostname or "").rstrip(".").lower()
    if host == "localhost" or host.endswith(".localhost"):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _check_limits(timeout_s: float, attempt_timeout_s: float | None, retries: int, backoff_s: float,
                  max_backoff_s: float, max_reply_bytes: int) -> None:

    try:
        check_number("openai timeout_s", timeout_s, 0.0, 86400.0, lo_open=True)
        if attempt_timeout_s is not None:
            check_number("openai attempt_timeout_s", attempt_timeout_s, 0.0, 86400.0, lo_open=True)
        check_int("openai retries", retries, 0, 100)
        check_number("openai backoff_s", backoff_s, 0.0, 3600.0)
        check_number("openai max_backoff_s", max_backoff_s, 0.0, 3600.0)
        check_int("openai max_reply_bytes", max_reply_bytes, 1024, 1 << 30)
    except ValidationError as exc:
        raise LLMError(str(exc)) from None


@dataclass
class _Reply:
    status: int
    headers: dict[str, str]
    body: bytes


class _Exchange:
    """One HTTP exchange run in a helper thread: its outcome, and the socket to shut when the
    waiting caller gives up (known once the headers are in)."""

    def __init__(self) -> None:
        self.done = threading.Event()
        self.aborted = threading.Event()
        self.sock: socket.socket | None = None
        self.reply: _Reply | None = None
        self.error: BaseException | None = None

    def trace(self, event: str, info: dict[str, Any]) -> None:
        """httpcore's trace hook: a new connection's socket is known as soon as it connects (a
        reused one only once the reply's headers are in)."""
        if event == "connection.connect_tcp.complete":
            stream = info.get("return_value")
            self.attach(stream.get_extra_info("socket") if stream is not None else None)

    def attach(self, sock: socket.socket | None) -> None:
        self.sock = sock
        if self.aborted.is_set():
            self.abort()

    def abort(self) -> None:
        self.aborted.set()
        sock = self.sock
        if sock is not None:
            try:
                sock.shutdown(socket.SHUT_RDWR)  # wakes the helper blocked in recv
            except OSError:
                pass


class OpenAIBackend:
    """A chat-completions client. ``api_key_env`` names the environment variable that holds the
    key (never the key itself in a config file); local servers run without one. ``timeout_s``
    is the deadline of one ``chat`` call, retries included; ``attempt_timeout_s`` (default: the
    whole deadline) caps one attempt, so a stalled attempt leaves time for a retry."""

    name = "openai"
    takes_budget = True  # chat(..., budget=CallBudget) is honoured (skypilot.llm.backend.chat_within)

    def __init__(self, base_url: str = OPENAI_URL, model: str = "gpt-4o", api_key_env: str = "OPENAI_API_KEY", *,
                 timeout_s: float = 60.0, retries: int = 4, backoff_s: float = 1.0, max_backoff_s: float = 30.0,
                 attempt_timeout_s: float | None = None, max_reply_bytes: int = MAX_REPLY_BYTES,
                 extra_body: dict[str, Any] | None = None, send_top_k: bool = False, send_seed: bool = True,
                 token_counter: Callable[[str], int] | None = None, sleep: Callable[[float], None] = time.sleep):
        if not base_url or not re.match(r"^https?://", base_url):
            raise LLMError(f"openai: base_url must be an http(s) URL, got {base_url!r}")
        _check_limits(timeout_s, attempt_timeout_s, retries, backoff_s, max_backoff_s, max_reply_bytes)
        self.base_url = base_url.rstrip("/")
        self.model = model
        self.api_key_env = api_key_env
        self.api_key = os.environ.get(api_key_env, "") if api_key_env else ""
        if not self.api_key and self.base_url.startswith(OPENAI_URL.rsplit("/", 1)[0]):
            raise LLMError(f"openai: {api_key_env} is not set (the key for {self.base_url})")
        self.timeout_s = float(timeout_s)
        self.attempt_timeout_s = None if attempt_timeout_s is None else float(attempt_timeout_s)
        self.max_reply_bytes = int(max_reply_bytes)
        self.retries = int(retries)
        self.backoff_s = float(backoff_s)
        self.max_backoff_s = float(max_backoff_s)
        self.extra_body = dict(extra_body or {})
        self.send_top_k = send_top_k  # vLLM / llama.cpp take top_k; OpenAI refuses unknown fields
        self.send_seed = send_seed
        self.token_counter = token_counter or estimate_tokens
        self.sleep = sleep
        self._client: Any = None
        self.calls = 0  # HTTP requests sent, retries included

    # A process pool pickles backends: the HTTP client (sockets, locks) is made per process.
    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["_client"] = None
        return state

    @property
    def url(self) -> str:
        return f"{self.base_url}/chat/completions"

    def _http(self) -> Any:
        if self._client is None:
            import httpx

            headers = {"Content-Type": "application/json"}
            if self.api_key:
                headers["Authorization"] = f"Bearer {self.api_key}"
            # trust_env off only for loopback: a remote server keeps the user's proxy and CA settings
            self._client = httpx.Client(timeout=self.timeout_s, headers=headers,
                                        trust_env=not is_loopback(self.base_url))
        return self._client

    def close(self) -> None:
        if self._client is not None:
            self._client.close()
            self._client = None

    def request_body(self, messages: list[ChatMessage], params: GenerationParams) -> dict[str, Any]:
        body: dict[str, Any] = {
            "model": self.model,
            "messages": [m.as_dict() if isinstance(m, ChatMessage) else dict(m) for m in messages],
            "temperature": max(0.0, float(params.temperature)),
            "top_p": float(params.top_p) if params.temperature > 0 else 1.0,
            "max_tokens": int(params.max_new_tokens),
            "n": 1,
        }
        if self.send_seed:
            body["seed"] = int(params.seed)
        if self.send_top_k and params.temperature > 0 and params.top_k > 0:
            body["top_k"] = int(params.top_k)
        body.update(self.extra_body)  # e.g. {"chat_template_kwargs": {"enable_thinking": false}}
        return body

    def _exchange(self, method: str, url: str, body: dict[str, Any] | None, timeout: float, ex: _Exchange) -> None:
        """Helper thread: send, read the whole reply (at most ``max_reply_bytes``) into ``ex``.
        Its own socket timeouts end it if nobody aborts it; an abort shuts its socket."""
        import httpx

        try:
            with self._http().stream(method, url, json=body, timeout=httpx.Timeout(max(timeout, 0.001)),
                                     extensions={"trace": ex.trace}) as resp:
                stream = resp.extensions.get("network_stream")
                ex.attach(stream.get_extra_info("socket") if stream is not None else None)
                if ex.aborted.is_set():
                    return
                declared = resp.headers.get("content-length")
                if declared and declared.isdigit() and int(declared) > self.max_reply_bytes:
                    raise _TooBig(f"{int(declared):,} bytes")
                buf = bytearray()
                for chunk in resp.iter_bytes():
                    if ex.aborted.is_set():
                        return
                    buf += chunk
                    if len(buf) > self.max_reply_bytes:
                        raise _TooBig(f"more than {self.max_reply_bytes:,} bytes")
                ex.reply = _Reply(resp.status_code, dict(resp.headers), bytes(buf))
        except httpx.TimeoutException:
            ex.error = _Retryable(f"no answer within {timeout:.3g} s")
        except httpx.TransportError as exc:  # refused, reset, DNS: the server is down or unreachable
            ex.error = _Retryable(f"cannot reach the server ({type(exc).__name__}: {exc})")
        except BaseException as exc:  # handed to the waiting caller
            ex.error = exc
        finally:
            ex.done.set()

    def _transfer(self, method: str, url: str, body: dict[str, Any] | None, budget: CallBudget) -> _Reply:
        """One HTTP exchange within ``budget``: the whole reply, or _Retryable / LLMError;
        LLMTimeout at the deadline, LLMCancelled within POLL_S of the cancel event."""
        ex = _Exchange()
        threading.Thread(target=self._exchange, args=(method, url, body, budget.remaining(), ex),
                         name="openai-http", daemon=True).start()
        while not ex.done.wait(max(0.0, min(POLL_S, budget.remaining()))):
            if budget.cancelled:
                ex.abort()
                raise LLMCancelled(f"openai: {url}: call cancelled")
            if budget.remaining() <= 0:
                ex.abort()
                raise _Expired("no complete answer by the deadline")
        if isinstance(ex.error, _TooBig):
            raise LLMError(f"openai: {url} answered {ex.error}, over the limit of {self.max_reply_bytes:,} bytes "
                           f"(max_reply_bytes)")
        if ex.error is not None:
            raise ex.error
        assert ex.reply is not None  # done without an error
        return ex.reply

    def _once(self, body: dict[str, Any], budget: CallBudget) -> dict[str, Any]:
        self.calls += 1
        try:
            resp = self._transfer("POST", self.url, body, budget.tightened(self.attempt_timeout_s))
        except _Expired:
            if budget.remaining() <= 0:
                raise
            raise _Retryable(f"no answer within {self.attempt_timeout_s:g} s (attempt_timeout_s)") from None
        if resp.status == 429 or resp.status >= 500:
            raise _Retryable(f"HTTP {resp.status}: {_error_text(resp.body)}", _retry_after(resp.headers.get("retry-after")))
        if resp.status != 200:
            raise LLMError(f"openai: {self.url} answered HTTP {resp.status}: {_error_text(resp.body)}")
        try:
            data = json.loads(resp.body)
        except ValueError:  # truncated or junk body: a proxy or a server in trouble, try again
            raise _Retryable(f"answer is not JSON: {resp.body[:80]!r}") from None
        if not isinstance(data, dict):
            raise _Retryable(f"answer is not a JSON object: {resp.body[:80]!r}")
        return data

    def budget(self, budget: CallBudget | None = None) -> CallBudget:
        """The budget one call runs under: the caller's, ending no later than ``timeout_s``."""
        return (budget or CallBudget()).tightened(self.timeout_s)

    def post(self, body: dict[str, Any], budget: CallBudget | None = None) -> tuple[dict[str, Any], int]:
        """The decoded response of one chat-completions call and the attempts it took, all of
        them inside one deadline (``timeout_s``, tightened by ``budget``)."""
        self._http()  # made once, outside the deadline (see preflight)
        budget = self.budget(budget)
        t0 = time.monotonic()
        last = ""
        for attempt in range(self.retries + 1):
            if budget.cancelled:
                raise LLMCancelled(f"openai: {self.url}: call cancelled")
            if budget.remaining() <= 0:
                raise LLMTimeout(self._late(t0, attempt, last))
            try:
                return self._once(body, budget), attempt + 1
            except _Expired:
                raise LLMTimeout(self._late(t0, attempt + 1, last)) from None
            except _Retryable as exc:
                last, retry_after = str(exc), exc.retry_after
            if attempt == self.retries:
                break
            wait = self.backoff_s * (2 ** attempt) * (1.0 + 0.25 * random.random())  # jitter: workers desynchronise
            if retry_after is not None:
                wait = retry_after
            wait = min(wait, self.max_backoff_s)
            if wait >= budget.remaining():  # no time left for another attempt
                raise LLMTimeout(self._late(t0, attempt + 1, last))
            if budget.cancel is not None:
                if budget.wait(wait):
                    raise LLMCancelled(f"openai: {self.url}: call cancelled")
            else:
                self.sleep(wait)
        raise LLMError(f"openai: {self.url} failed after {self.retries + 1} attempt(s): {last}")

    def _late(self, t0: float, attempts: int, last: str) -> str:
        before = f"; the one before: {last}" if last else ""
        return (f"openai: {self.url}: no complete answer by the call's deadline ({time.monotonic() - t0:.1f} s, "
                f"{attempts} attempt(s){before})")

    def chat(self, messages: list[ChatMessage], params: GenerationParams = GenerationParams(),
             context: PlanningContext | None = None, budget: CallBudget | None = None) -> Completion:
        """One completion within ``timeout_s`` (and ``budget``, when given): LLMTimeout at the
        deadline, LLMCancelled soon after ``budget.cancel`` is set, LLMError otherwise."""
        body = self.request_body(messages, params)
        t0 = time.perf_counter()
        data, attempts = self.post(body, budget)
        latency = time.perf_counter() - t0
        choices = data.get("choices")
        if "error" in data and not choices:
            raise LLMError(f"openai: {self.url} answered an error: {str(data['error'])[:300]}")
        if not isinstance(choices, list) or not choices or not isinstance(choices[0], dict):
            raise LLMError(f"openai: {self.url} answered no choices: {json.dumps(data)[:200]}")
        choice = choices[0]
        msg = choice.get("message")
        content = msg.get("content") if isinstance(msg, dict) else None
        if not isinstance(content, str):
            raise LLMError(f"openai: {self.url} answered no text content (finish_reason "
                           f"{choice.get('finish_reason')!r}, message {str(msg)[:120]})")
        extras: dict[str, Any] = {"attempts": attempts, "served_model": str(data.get("model") or "")}
        # vLLM's / Ollama's reasoning parsers (msg is a dict here: content came from it)
        reasoning = msg.get("reasoning_content") or msg.get("reasoning")  # type: ignore[union-attr]
        if isinstance(reasoning, str) and reasoning:
            extras["thinking"] = reasoning
        if "</think>" in content:
            extras.setdefault("thinking", content.split("</think>")[0].split("<think>")[-1].strip())
        text = strip_thinking(content).strip()
        usage = data.get("usage") if isinstance(data.get("usage"), dict) else {}
        pt, ct = usage.get("prompt_tokens"), usage.get("completion_tokens")  # type: ignore[union-attr]  # a dict (checked above)
        if not isinstance(pt, int) or not isinstance(ct, int):
            extras["usage_estimated"] = True
            pt = sum(self.token_counter(m["content"]) + 4 for m in body["messages"])  # + role and delimiters
            ct = self.token_counter(content)
        finish = choice.get("finish_reason") or "stop"
        return Completion(text=text, prompt_tokens=int(pt), completion_tokens=int(ct), latency_s=latency,
                          backend=self.name, model=self.model,
                          finish_reason=str(finish), extras=extras)

    def list_models(self, budget: CallBudget | None = None) -> list[str]:
        """GET {base_url}/models: the served model names (within ``timeout_s`` / ``budget``)."""
        self._http()
        resp = self._get_models(self.budget(budget))
        if resp.status != 200:
            raise LLMError(f"openai: {self.base_url}/models answered HTTP {resp.status}: {_error_text(resp.body)}")
        try:
            return [str(m["id"]) for m in json.loads(resp.body)["data"]]
        except (ValueError, KeyError, TypeError):
            raise LLMError(f"openai: {self.base_url}/models answered junk: {resp.body[:120]!r}") from None

    def preflight(self, timeout_s: float = PREFLIGHT_S) -> None:
        """Is a server there? GET {base_url}/models within ``timeout_s``: any HTTP answer but a
        refused key counts (some servers have no /models); nothing, or a refusal, is an LLMError."""
        # The client is made before the clock starts: httpx's import and its TLS context (the CA
        # bundle, even for http://) took 0.7 s of a 1 s preflight here, over 1 s beside other work.
        self._http()
        resp = self._get_models(self.budget(CallBudget.within(timeout_s)))
        if resp.status in (401, 403):
            raise LLMError(f"openai: {self.base_url} refused the key (HTTP {resp.status}: {_error_text(resp.body)})")

    def _get_models(self, budget: CallBudget) -> _Reply:
        try:
            return self._transfer("GET", f"{self.base_url}/models", None, budget)
        except _Expired:
            raise LLMTimeout(f"openai: no answer from {self.base_url}/models by the deadline") from None
        except _Retryable as exc:
            raise LLMError(f"openai: {self.base_url}: {exc}") from None


__all__ = ["OPENAI_URL", "OpenAIBackend", "estimate_tokens"]
