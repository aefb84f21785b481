"""The ``openai`` backend: any OpenAI-compatible chat-completions server (GPT-4o as in the
paper, vLLM, llama.cpp's llama-server, Ollama), one class; only the base URL, the model name,
the key and ``extra_body`` differ between them (docs/llm_backends.md has the commands).

POST ``{base_url}/chat/completions`` with the messages, temperature, top_p, max_tokens and the
seed. 429 and 5xx answers, timeouts, refused connections and a body that is not JSON are
retried with exponential back-off (a server's ``Retry-After`` wins, capped); anything else, or
the last failure, is an :class:`~skypilot.llm.backend.LLMError` that names the server and the
cause. Token counts come from the response's ``usage``; a server that sends none gets an
estimate (``extras["usage_estimated"]``).
"""

from __future__ import annotations

import email.utils
import json
import os
import random
import re
import time
from collections.abc import Callable
from typing import Any

from skypilot.llm.backend import ChatMessage, Completion, GenerationParams, LLMError, PlanningContext
from skypilot.llm.prompts import strip_thinking

OPENAI_URL = "https://api.openai.com/v1"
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


def _error_text(resp: Any) -> str:
    """The server's own words: ``{"error": {"message": ...}}`` or the start of the body."""
    try:
        err = resp.json().get("error")
        if isinstance(err, dict) and err.get("message"):
            return str(err["message"])[:300]
        if isinstance(err, str):
            return err[:300]
    except Exception:  # a body that is not JSON: show it raw
        pass
    return resp.text[:200].strip() or "(empty body)"


class OpenAIBackend:
    """A chat-completions client. ``api_key_env`` names the environment variable that holds the
    key (never the key itself in a config file); local servers run without one."""

    name = "openai"

    def __init__(self, base_url: str = OPENAI_URL, model: str = "gpt-4o", api_key_env: str = "OPENAI_API_KEY", *,
                 timeout_s: float = 60.0, retries: int = 4, backoff_s: float = 1.0, max_backoff_s: float = 30.0,
                 extra_body: dict[str, Any] | None = None, send_top_k: bool = False, send_seed: bool = True,
                 token_counter: Callable[[str], int] | None = None, sleep: Callable[[float], None] = time.sleep):
        if not base_url or not re.match(r"^https?://", base_url):
            raise LLMError(f"openai: base_url must be an http(s) URL, got {base_url!r}")
        if timeout_s <= 0 or retries < 0 or backoff_s < 0:
            raise LLMError("openai: timeout_s must be > 0, retries and backoff_s >= 0")
        self.base_url = base_url.rstrip("/")
        self.model = model
        self.api_key_env = api_key_env
        self.api_key = os.environ.get(api_key_env, "") if api_key_env else ""
        if not self.api_key and self.base_url.startswith(OPENAI_URL.rsplit("/", 1)[0]):
            raise LLMError(f"openai: {api_key_env} is not set (the key for {self.base_url})")
        self.timeout_s = float(timeout_s)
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
            self._client = httpx.Client(timeout=self.timeout_s, headers=headers)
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

    def _once(self, body: dict[str, Any]) -> dict[str, Any]:
        import httpx

        self.calls += 1
        try:
            resp = self._http().post(self.url, json=body)
        except httpx.TimeoutException:
            raise _Retryable(f"no answer within {self.timeout_s:g} s") from None
        except httpx.TransportError as exc:  # refused, reset, DNS: the server is down or unreachable
            raise _Retryable(f"cannot reach the server ({type(exc).__name__}: {exc})") from None
        if resp.status_code == 429 or resp.status_code >= 500:
            raise _Retryable(f"HTTP {resp.status_code}: {_error_text(resp)}", _retry_after(resp.headers.get("retry-after")))
        if resp.status_code != 200:
            raise LLMError(f"openai: {self.url} answered HTTP {resp.status_code}: {_error_text(resp)}")
        try:
            data = resp.json()
        except ValueError:  # truncated or junk body: a proxy or a server in trouble, try again
            raise _Retryable(f"answer is not JSON: {resp.text[:80]!r}") from None
        if not isinstance(data, dict):
            raise _Retryable(f"answer is not a JSON object: {resp.text[:80]!r}")
        return data

    def post(self, body: dict[str, Any]) -> tuple[dict[str, Any], int]:
        """The decoded response of one chat-completions call and the attempts it took."""
        last = ""
        for attempt in range(self.retries + 1):
            try:
                return self._once(body), attempt + 1
            except _Retryable as exc:
                last = str(exc)
                if attempt == self.retries:
                    break
                wait = self.backoff_s * (2 ** attempt) * (1.0 + 0.25 * random.random())  # jitter: workers desynchronise
                if exc.retry_after is not None:
                    wait = exc.retry_after
                self.sleep(min(wait, self.max_backoff_s))
        raise LLMError(f"openai: {self.url} failed after {self.retries + 1} attempt(s): {last}")

    def chat(self, messages: list[ChatMessage], params: GenerationParams = GenerationParams(),
             context: PlanningContext | None = None) -> Completion:
        body = self.request_body(messages, params)
        t0 = time.perf_counter()
        data, attempts = self.post(body)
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

    def list_models(self) -> list[str]:
        """GET {base_url}/models: the served model names (a quick check that the server is up)."""
        import httpx

        try:
            resp = self._http().get(f"{self.base_url}/models")
        except httpx.HTTPError as exc:
            raise LLMError(f"openai: cannot reach {self.base_url}: {type(exc).__name__}: {exc}") from None
        if resp.status_code != 200:
            raise LLMError(f"openai: {self.base_url}/models answered HTTP {resp.status_code}: {_error_text(resp)}")
        try:
            return [str(m["id"]) for m in resp.json()["data"]]
        except (ValueError, KeyError, TypeError):
            raise LLMError(f"openai: {self.base_url}/models answered junk: {resp.text[:120]!r}") from None


__all__ = ["OPENAI_URL", "OpenAIBackend", "estimate_tokens"]
