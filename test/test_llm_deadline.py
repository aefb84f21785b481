"""One overall deadline per LLM call, and a cancel event (issue 23, items 2 and 3): the openai
backend against hostile servers on loopback (a reply that streams a byte every half second and
never ends, a server that answers after 30 s, a huge reply, a port that accepts and never
answers), retries inside the deadline, and ``chat_within`` for backends without a budget.

Each call runs in a thread joined with a bound, so a regression fails instead of hanging the
suite; times are asserted only as "within the deadline plus a generous margin"."""

from __future__ import annotations

import socket
import threading
import time

import pytest

from skypilot.llm.backend import (
    CachedBackend,
    CallBudget,
    ChatMessage,
    Completion,
    GenerationParams,
    LLMCancelled,
    LLMError,
    LLMTimeout,
    chat_within,
)
from skypilot.llm.loopback_server import LoopbackServer, Reply
from skypilot.llm.openai_backend import OpenAIBackend

MSGS = [ChatMessage("user", "Plan the path.")]
GREEDY = GenerationParams(max_new_tokens=16, temperature=0.0)
MARGIN_S = 5.0  # a loaded 2-core machine; the failures these tests catch take minutes or forever


def timed(fn, bound_s: float):
    """(result or exception, seconds) of ``fn()`` run in a thread; fails if it is still running
    after ``bound_s`` (the old per-read timeout never fired on a trickling reply)."""
    box: dict = {}

    def run():
        t0 = time.monotonic()
        try:
            box["value"] = fn()
        except BaseException as exc:  # inspected by the test
            box["value"] = exc
        box["s"] = time.monotonic() - t0

    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(bound_s)
    assert not t.is_alive(), f"the call was still running after {bound_s} s"
    return box["value"], box["s"]


def backend(srv: LoopbackServer, **kw) -> OpenAIBackend:
    return OpenAIBackend(srv.base_url, model="m", api_key_env="", **kw)


@pytest.fixture
def srv():
    with LoopbackServer(lambda msgs: "N E") as s:
        yield s


def wait_until(pred, timeout_s: float = 10.0) -> bool:
    end = time.monotonic() + timeout_s
    while not pred() and time.monotonic() < end:
        time.sleep(0.02)
    return pred()


def http_threads() -> int:
    return sum(1 for t in threading.enumerate() if t.name == "openai-http")


def test_a_reply_that_never_ends_is_cut_at_the_deadline(srv):
    srv.push(Reply.endless(every_s=0.5))
    b = backend(srv, timeout_s=1.5, retries=3, backoff_s=0.0)
    err, s = timed(lambda: b.chat(MSGS, GREEDY), 1.5 + MARGIN_S)
    assert isinstance(err, LLMTimeout) and "deadline" in str(err), err
    assert s < 1.5 + MARGIN_S
    assert srv.stats.requests == 1  # the stalled attempt took the whole deadline: no retry after it
    assert wait_until(lambda: http_threads() == 0)  # its socket was shut: the helper thread ended
    assert b.chat(MSGS, GREEDY).text == "N E"  # and the next call is answered


def test_a_server_that_answers_after_30_s_costs_one_deadline_not_timeout_x_attempts(srv):
    srv.push(*[Reply.slow(30.0, "N")] * 4)
    b = backend(srv, timeout_s=1.5, retries=3, backoff_s=0.0)
    err, s = timed(lambda: b.chat(MSGS, GREEDY), 1.5 + MARGIN_S)
    assert isinstance(err, LLMTimeout), err  # before: 4 attempts x 1.5 s, then a plain LLMError
    assert srv.stats.requests == 1 and s < 1.5 + MARGIN_S


def test_retries_and_back_off_stay_inside_the_deadline(srv):
    srv.push(*[Reply.error(500)] * 20)
    b = backend(srv, timeout_s=1.5, retries=10, backoff_s=0.2)
    err, s = timed(lambda: b.chat(MSGS, GREEDY), 1.5 + MARGIN_S)
    assert isinstance(err, LLMTimeout) and "HTTP 500" in str(err), err  # the last failure is named
    assert 1 < srv.stats.requests < 11 and s < 1.5 + MARGIN_S  # 0.2, 0.4, 0.8 s waits: 3-4 attempts fit


def test_a_huge_reply_is_refused_at_the_size_limit_without_a_retry(srv):
    srv.push(Reply.huge(4 << 20), Reply("N"))
    b = backend(srv, timeout_s=30.0, retries=2, backoff_s=0.0, max_reply_bytes=64 << 10)
    err, _ = timed(lambda: b.chat(MSGS, GREEDY), 30.0)
    assert isinstance(err, LLMError) and "over the limit of 65,536 bytes" in str(err), err
    assert srv.stats.requests == 1  # the same question gets the same huge answer: not asked again


def test_a_call_is_cancelled_from_another_thread_in_any_phase(srv):
    cancel = threading.Event()
    b = backend(srv, timeout_s=60.0, retries=3, backoff_s=30.0)
    # waiting on a reply that never ends
    srv.push(Reply.endless(every_s=0.5))
    threading.Timer(0.3, cancel.set).start()
    err, s = timed(lambda: b.chat(MSGS, GREEDY, budget=CallBudget(cancel=cancel)), MARGIN_S)
    assert isinstance(err, LLMCancelled), err
    # waiting for the first byte
    cancel.clear()
    srv.push(Reply.slow(30.0, "N"))
    threading.Timer(0.3, cancel.set).start()
    err, _ = timed(lambda: b.chat(MSGS, GREEDY, budget=CallBudget(cancel=cancel)), MARGIN_S)
    assert isinstance(err, LLMCancelled), err
    assert wait_until(lambda: http_threads() == 0)  # the new connection's socket was shut: no thread left waiting
    # in a 30 s back-off after an HTTP 500
    cancel.clear()
    srv.push(Reply.error(500))
    threading.Timer(0.3, cancel.set).start()
    err, _ = timed(lambda: b.chat(MSGS, GREEDY, budget=CallBudget(cancel=cancel)), MARGIN_S)
    assert isinstance(err, LLMCancelled), err
    # an event set before the call: nothing is asked
    n = srv.stats.requests
    err, _ = timed(lambda: b.chat(MSGS, GREEDY, budget=CallBudget(cancel=cancel)), MARGIN_S)
    assert isinstance(err, LLMCancelled) and srv.stats.requests == n


def test_a_callers_budget_tightens_the_backends_timeout(srv):
    srv.push(Reply.slow(30.0, "N"))
    b = backend(srv, timeout_s=60.0, retries=0)
    err, s = timed(lambda: b.chat(MSGS, GREEDY, budget=CallBudget.within(1.0)), 1.0 + MARGIN_S)
    assert isinstance(err, LLMTimeout), err
    assert b.chat(MSGS, GREEDY, budget=CallBudget.within(10.0)).text == "N E"  # a fast answer is untouched


def test_the_cache_passes_the_budget_through(srv, tmp_path):
    srv.push(Reply.endless(every_s=0.5))
    cached = CachedBackend(backend(srv, timeout_s=60.0, retries=0), tmp_path)
    err, _ = timed(lambda: chat_within(cached, MSGS, GREEDY, budget=CallBudget.within(1.0)), 1.0 + MARGIN_S)
    assert isinstance(err, LLMTimeout), err
    assert not any(tmp_path.rglob("*.json"))  # no answer, nothing cached


class _Stuck:
    """An in-process backend without a budget that answers only when released."""

    name, model = "stuck", "none"

    def __init__(self):
        self.release = threading.Event()

    def chat(self, messages, params=GREEDY, context=None):
        self.release.wait(30)
        return Completion("N", 1, 1, 0.0, self.name, self.model)


def test_chat_within_bounds_a_backend_that_takes_no_budget():
    stuck = _Stuck()
    err, _ = timed(lambda: chat_within(stuck, MSGS, GREEDY, budget=CallBudget.within(0.5)), 0.5 + MARGIN_S)
    assert isinstance(err, LLMTimeout), err
    cancel = threading.Event()
    threading.Timer(0.3, cancel.set).start()
    err, _ = timed(lambda: chat_within(stuck, MSGS, GREEDY, budget=CallBudget(cancel=cancel)), MARGIN_S)
    assert isinstance(err, LLMCancelled), err
    stuck.release.set()
    assert chat_within(stuck, MSGS, GREEDY, budget=CallBudget.within(10.0)).text == "N"


def test_preflight_fails_fast_on_nothing_listening_and_on_a_port_that_never_answers():
    with socket.socket() as s:  # bound, not listening: connections are refused
        s.bind(("127.0.0.1", 0))
        refused = OpenAIBackend(f"http://127.0.0.1:{s.getsockname()[1]}/v1", model="m", api_key_env="")
        err, _ = timed(lambda: refused.preflight(1.0), 1.0 + MARGIN_S)
        assert isinstance(err, LLMError) and "cannot reach" in str(err), err
    with socket.socket() as s:  # listening, never accepting: the handshake completes, no answer comes
        s.bind(("127.0.0.1", 0))
        s.listen(8)
        silent = OpenAIBackend(f"http://127.0.0.1:{s.getsockname()[1]}/v1", model="m", api_key_env="")
        err, _ = timed(lambda: silent.preflight(1.0), 1.0 + MARGIN_S)
        assert isinstance(err, LLMTimeout), err


def test_bad_limits_are_refused_by_name():
    for kw, name in (({"timeout_s": float("inf")}, "timeout_s"), ({"timeout_s": 0}, "timeout_s"),
                     ({"retries": -1}, "retries"), ({"max_reply_bytes": 10}, "max_reply_bytes"),
                     ({"attempt_timeout_s": float("nan")}, "attempt_timeout_s")):
        with pytest.raises(LLMError, match=name):
            OpenAIBackend("http://127.0.0.1:9/v1", model="m", api_key_env="", **kw)
