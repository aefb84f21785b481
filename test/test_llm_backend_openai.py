"""The openai backend against a real chat-completions server on loopback, faults included."""

from __future__ import annotations

import socket

import httpx
import pytest

from skypilot.llm import make_backend
from skypilot.llm.backend import CachedBackend, ChatMessage, GenerationParams, LLMError
from skypilot.llm.loopback_server import LoopbackServer, Reply
from skypilot.llm.openai_backend import OpenAIBackend, _retry_after, is_loopback
from skypilot.llm.prompts import parse_plan

MSGS = [ChatMessage("system", "You are Skypilot."), ChatMessage("user", "Plan the path.")]
GREEDY = GenerationParams(max_new_tokens=64, temperature=0.0, seed=3)


class Sleeps(list):
    """Records the back-off waits instead of sleeping them."""

    def __call__(self, s: float) -> None:
        self.append(s)


def client(srv: LoopbackServer, **kw) -> OpenAIBackend:
    kw.setdefault("sleep", Sleeps())
    return OpenAIBackend(srv.base_url, model="qwen3-4b", api_key_env="SKYPILOT_TEST_KEY", **kw)


@pytest.fixture
def srv():
    with LoopbackServer(lambda msgs: "N E E S") as s:
        yield s


def test_a_completion_with_usage_and_the_request_as_sent(srv):
    b = client(srv, extra_body={"chat_template_kwargs": {"enable_thinking": False}}, send_top_k=True)
    out = b.chat(MSGS, GenerationParams(max_new_tokens=50, temperature=0.7, top_p=0.8, top_k=20, seed=9))
    assert out.text == "N E E S" and out.finish_reason == "stop" and out.backend == "openai"
    assert out.completion_tokens == 4 and out.prompt_tokens == srv.stats.prompt_tokens > 0
    assert "usage_estimated" not in out.extras and out.extras["attempts"] == 1
    body = srv.stats.bodies[-1]
    assert body["model"] == "qwen3-4b" and body["messages"] == [m.as_dict() for m in MSGS]
    assert (body["temperature"], body["top_p"], body["top_k"], body["max_tokens"], body["seed"]) == (0.7, 0.8, 20, 50, 9)
    assert body["chat_template_kwargs"] == {"enable_thinking": False}
    b.chat(MSGS, GREEDY)
    assert srv.stats.bodies[-1]["temperature"] == 0.0 and "top_k" not in srv.stats.bodies[-1]
    assert b.list_models() == ["loopback"]


def test_http_500_and_429_are_retried_with_backoff_and_retry_after(srv):
    srv.push(Reply.error(500), Reply.rate_limited(retry_after=2.5), Reply.error(503))
    sleeps = Sleeps()
    b = client(srv, retries=4, backoff_s=0.5, sleep=sleeps)
    out = b.chat(MSGS, GREEDY)
    assert out.text == "N E E S" and out.extras["attempts"] == 4
    assert srv.stats.requests == 4 and srv.stats.faults == 3
    assert 0.5 <= sleeps[0] <= 0.625 and sleeps[1] == 2.5 and 2.0 <= sleeps[2] <= 2.5  # 0.5 * 2^k, jittered


def test_persistent_500_becomes_an_llm_error_never_a_plan(srv):
    srv.push(*[Reply.error(500)] * 3)
    b = client(srv, retries=2, backoff_s=0.01)
    with pytest.raises(LLMError, match=r"failed after 3 attempt\(s\): HTTP 500"):
        b.chat(MSGS, GREEDY)
    assert srv.stats.requests == 3 and srv.stats.completions == 0


def test_a_timed_out_attempt_is_retried_within_the_deadline_then_reported(srv):
    # a 5 s reply against a 2 s attempt cap: it always times out, and the good reply has the
    # rest of the 6 s deadline to arrive on a loaded machine
    srv.push(Reply.slow(5.0, "N N N N"), Reply("E"))
    b = client(srv, timeout_s=6.0, attempt_timeout_s=2.0, retries=1, backoff_s=0.0)
    out = b.chat(MSGS, GREEDY)
    assert out.text == "E" and out.extras["attempts"] == 2  # the slow answer never became a plan
    srv.push(Reply.slow(5.0, "N"), Reply.slow(5.0, "N"))
    with pytest.raises(LLMError, match=r"failed after 2 attempt\(s\): no answer within 2 s"):
        b.chat(MSGS, GREEDY)


def test_malformed_json_and_junk_are_retried_or_reported(srv):
    srv.push(Reply.malformed(), Reply("S"))
    b = client(srv, retries=1, backoff_s=0.0)
    assert b.chat(MSGS, GREEDY).text == "S"
    srv.push(Reply.malformed(b"<html>502 Bad Gateway</html>"), Reply.malformed(b"[1, 2]"))
    with pytest.raises(LLMError, match="not a JSON object"):
        b.chat(MSGS, GREEDY)
    srv.push(Reply(raw=b'{"id": "x", "object": "chat.completion", "choices": []}'))
    with pytest.raises(LLMError, match="no choices"):
        b.chat(MSGS, GREEDY)
    srv.push(Reply(raw=b'{"choices": [{"message": {"role": "assistant", "content": null}, "finish_reason": "tool_calls"}]}'))
    with pytest.raises(LLMError, match="no text content"):
        b.chat(MSGS, GREEDY)


def test_client_errors_are_not_retried_and_carry_the_servers_message(srv):
    srv.push(Reply(status=400, text="model 'qwen3-4b' does not exist"))
    b = client(srv, retries=3)
    with pytest.raises(LLMError, match="HTTP 400: model 'qwen3-4b' does not exist"):
        b.chat(MSGS, GREEDY)
    assert srv.stats.requests == 1


def test_api_key_from_the_environment(monkeypatch):
    with LoopbackServer(lambda m: "N", api_key="sk-test") as s:
        monkeypatch.delenv("SKYPILOT_TEST_KEY", raising=False)
        with pytest.raises(LLMError, match="HTTP 401: Incorrect API key"):
            client(s).chat(MSGS, GREEDY)
        monkeypatch.setenv("SKYPILOT_TEST_KEY", "sk-test")
        assert client(s).chat(MSGS, GREEDY).text == "N"
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(LLMError, match="OPENAI_API_KEY is not set"):
        OpenAIBackend()  # api.openai.com needs a key; local servers do not


def test_server_down_is_a_clear_error():
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    b = OpenAIBackend(f"http://127.0.0.1:{port}/v1", model="m", retries=1, backoff_s=0.0, sleep=Sleeps())
    with pytest.raises(LLMError, match=r"127\.0\.0\.1:\d+/v1/chat/completions failed after 2 attempt\(s\): cannot reach"):
        b.chat(MSGS, GREEDY)


def test_missing_usage_is_estimated_and_thinking_is_stripped(srv):
    srv.push(Reply("<think>\nthe start is at 0, 0\n</think>\n\nN E", usage=False))
    out = client(srv).chat(MSGS, GREEDY)
    assert out.text == "N E" and out.extras["usage_estimated"] and out.extras["thinking"] == "the start is at 0, 0"
    assert out.completion_tokens > 2 and out.prompt_tokens > 0


def test_the_cache_makes_no_new_requests_on_a_rerun(srv, tmp_path):
    b = make_backend("openai", base_url=srv.base_url, model="m", api_key_env="SKYPILOT_TEST_KEY",
                     cache_dir=tmp_path / "cache")
    assert isinstance(b, CachedBackend)
    runs = [[b.chat(MSGS, GenerationParams(seed=s)).text for s in range(3)] for _ in range(2)]
    assert runs[0] == runs[1] and srv.stats.requests == 3 and (b.hits, b.misses) == (3, 3)
    fresh = make_backend("openai", base_url=srv.base_url, model="m", api_key_env="X", cache_dir=tmp_path / "cache")
    assert fresh.chat(MSGS, GenerationParams(seed=1)).cached and srv.stats.requests == 3  # a new process, same disk
    srv.push(Reply.error(500), Reply.error(500))
    failing = make_backend("openai", base_url=srv.base_url, model="m", retries=1, backoff_s=0, cache_dir=tmp_path / "c2")
    with pytest.raises(LLMError):
        failing.chat(MSGS, GREEDY)
    assert not any((tmp_path / "c2").rglob("*.json"))  # errors are not cached


def test_a_fault_answer_never_parses_into_a_plan(srv):
    srv.push(Reply.error(500), Reply.malformed(), Reply.slow(2.0, "N N"))
    b = client(srv, retries=0, timeout_s=0.3)
    for _ in range(3):
        with pytest.raises(LLMError):
            parse_plan(b.chat(MSGS, GREEDY).text, (0, 0))


def test_the_server_speaks_the_protocol_to_a_plain_http_client(srv):
    r = httpx.post(srv.base_url + "/chat/completions", json={"model": "x", "messages": [{"role": "user", "content": "hi"}]})
    d = r.json()
    assert r.status_code == 200 and d["object"] == "chat.completion" and d["model"] == "x"
    assert d["choices"][0]["message"] == {"role": "assistant", "content": "N E E S"}
    assert d["usage"]["total_tokens"] == d["usage"]["prompt_tokens"] + d["usage"]["completion_tokens"]
    bad = httpx.post(srv.base_url + "/chat/completions", json={"model": "x"})
    assert bad.status_code == 400 and bad.json()["error"]["param"] == "messages"
    assert httpx.get(srv.base_url + "/nope").json()["error"]["type"] == "not_found_error"
    srv.push(Reply.rate_limited(7))
    r = httpx.post(srv.base_url + "/chat/completions", json={"messages": [{"role": "user", "content": "hi"}]})
    assert r.status_code == 429 and r.headers["retry-after"] == "7"
    assert _retry_after("7") == 7.0 and _retry_after("junk") is None


def test_the_server_can_serve_the_tiny_transformers_model(tmp_path):
    pytest.importorskip("torch")
    from skypilot.llm.hf_backend import TransformersBackend
    from skypilot.llm.tiny import build_tiny_model

    local = TransformersBackend(build_tiny_model(tmp_path / "m"))
    with LoopbackServer(local, model="tiny") as s:
        remote = client(s).chat(MSGS, GenerationParams(max_new_tokens=12, temperature=1.0, top_p=1.0, top_k=0, seed=4))
    direct = local.chat(MSGS, GenerationParams(max_new_tokens=12, temperature=1.0, top_p=1.0, top_k=0, seed=4))
    assert remote.text == direct.text  # same seed, same answer, over HTTP or not
    assert (remote.prompt_tokens, remote.completion_tokens) == (direct.prompt_tokens, direct.completion_tokens)
    assert s.stats.completion_tokens == direct.completion_tokens  # the server counts with the model's tokenizer


def test_the_backend_pickles_for_a_process_pool(srv):
    import pickle

    b = client(srv)
    b.chat(MSGS, GREEDY)  # opens the HTTP client (sockets do not pickle)
    again = pickle.loads(pickle.dumps(b))
    assert again._client is None and again.chat(MSGS, GREEDY).text == "N E E S"
    assert srv.stats.requests == 2


@pytest.fixture
def dead_proxy(monkeypatch):
    """A proxy in the environment that answers nothing (a closed port), no_proxy cleared (the
    test conftest sets one for this host)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        proxy = f"http://127.0.0.1:{s.getsockname()[1]}"
    for key in ("no_proxy", "NO_PROXY"):
        monkeypatch.delenv(key, raising=False)
    for key in ("http_proxy", "https_proxy", "all_proxy"):
        monkeypatch.setenv(key, proxy)
        monkeypatch.setenv(key.upper(), proxy)
    return proxy


@pytest.mark.parametrize("host", ["127.0.0.1", "localhost"])
def test_a_loopback_server_is_reached_directly_past_a_proxy_in_the_environment(srv, dead_proxy, host):
    b = client(srv, retries=0)
    b.base_url = srv.base_url.replace("127.0.0.1", host)
    assert b.chat(MSGS, GREEDY).text == "N E E S"
    assert srv.stats.requests == 1


@pytest.mark.parametrize("url, loopback", [
    ("http://127.0.0.1:8080/v1", True), ("http://127.3.4.5/v1", True), ("http://[::1]:9/v1", True),
    ("http://LOCALHOST:1/v1", True), ("http://api.localhost/v1", True), ("https://api.openai.com/v1", False),
    ("http://10.0.0.7:8000/v1", False), ("http://127.0.0.1.example.com/v1", False), ("http://[::2]/v1", False),
])
def test_which_servers_count_as_this_machine(url, loopback):
    assert is_loopback(url) is loopback


def test_a_remote_server_keeps_the_proxy_of_the_environment(dead_proxy):
    b = OpenAIBackend("http://192.0.2.10:8000/v1", model="m", retries=0, timeout_s=5.0, sleep=Sleeps())
    assert b._http().trust_env, "the environment's proxy (and CA settings) dropped for a remote server"
