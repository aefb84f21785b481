"""PlanRunner: a session's plans inline or on one worker, coalesced, abandoned, queried."""

from __future__ import annotations

import threading

import pytest

from skypilot.grid import load_map
from skypilot.plan_runner import PlanOrder, PlanRunner
from skypilot.session import PlanCode, PlanningSession


class Held:
    """Wraps a planner: each plan waits for ``release`` (bounded), so a plan is provably in
    progress while the test acts."""

    def __init__(self, inner) -> None:
        self.inner, self.name = inner, inner.name
        self.release = threading.Event()
        self.started = threading.Event()
        self.calls = 0

    def plan(self, *args, **kwargs):
        self.calls += 1
        self.started.set()
        assert self.release.wait(30.0), "never released"
        return self.inner.plan(*args, **kwargs)


@pytest.fixture
def session(sample_map) -> PlanningSession:
    s = PlanningSession()
    s.set_map(load_map(sample_map))
    s.set_pose((0, 0))
    return s


def _runner(session, background: bool, faults: list | None = None):
    published: list = []
    runner = PlanRunner(session, lambda reason, result: published.append((reason, result)),
                        (faults if faults is not None else []).append, background=background)
    return runner, published


def test_inline_a_replan_is_made_adopted_and_published_at_once(session):
    runner, published = _runner(session, background=False)
    result = runner.replan(None, "test")
    assert result is not None and result.success and result.plan_id == 1
    assert published == [("test", result)]
    assert session.plans_made == 1 and not runner.background


def test_in_background_replans_coalesce_behind_the_plan_in_progress(session):
    held = Held(session.planner)
    session.planner = held
    runner, published = _runner(session, background=True)
    assert runner.replan(None, "first") is None
    assert held.started.wait(10.0)
    for reason in ("second", "third", "fourth"):
        runner.replan(None, reason)
    assert runner.coalesced == 2 and runner.busy
    held.release.set()
    assert runner.wait_idle(30.0)
    assert held.calls == 2 and [r for r, _ in published] == ["first", "fourth"]
    assert [res.plan_id for _, res in published] == [1, 2]
    runner.stop()


def test_an_abandoned_plan_is_neither_adopted_nor_published(session):
    held = Held(session.planner)
    session.planner = held
    runner, published = _runner(session, background=True)
    ticket = runner.submit(PlanOrder(None, "request"))
    assert held.started.wait(10.0)
    assert ticket.wait(0.01) is None  # still computing
    assert runner.abandon(ticket) is None and ticket.abandoned
    assert ticket.wait(0).code is PlanCode.TIMEOUT
    held.release.set()
    assert runner.wait_idle(30.0)
    assert published == [] and session.plans_made == 0 and session.active == []
    runner.stop()


def test_a_query_leaves_the_session_as_it_was(session):
    runner, published = _runner(session, background=False)
    result = runner.submit(PlanOrder(None, "query", adopt=False)).wait(0)
    assert result.success and result.plan_id == 0 and result.start == (0, 0)
    assert published == [] and session.plans_made == 0 and session.active == []


def test_a_fault_on_the_worker_goes_to_on_fault_and_the_worker_lives_on(session):
    faults: list = []

    class Broken:
        name = "broken"

        def plan(self, *args, **kwargs):
            raise ZeroDivisionError("a bug")

    real = session.planner
    session.planner = Broken()
    runner, published = _runner(session, background=True, faults=faults)
    runner.replan(None, "broken")
    assert runner.wait_idle(30.0)
    assert len(faults) == 1 and isinstance(faults[0], ZeroDivisionError) and published == []
    ticket = runner.submit(PlanOrder(None, "request"))
    with pytest.raises(ZeroDivisionError):  # a request's fault is raised to the one who waits
        ticket.wait(30.0)
    session.planner = real
    assert runner.submit(PlanOrder(None, "request")).wait(30.0).success  # still serving
    runner.stop()


def test_stop_answers_waiting_requests_unavailable(session):
    held = Held(session.planner)
    session.planner = held
    runner, published = _runner(session, background=True)
    first = runner.submit(PlanOrder(None, "first"))
    assert held.started.wait(10.0)
    queued = runner.submit(PlanOrder(None, "queued"))
    stopper = threading.Thread(target=runner.stop, kwargs={"timeout_s": 30.0})
    stopper.start()
    assert queued.wait(10.0).code is PlanCode.UNAVAILABLE
    held.release.set()
    stopper.join(30.0)
    assert published == []  # the plan in progress when stopped is dropped
    assert first.wait(10.0).code is PlanCode.UNAVAILABLE
    assert runner.submit(PlanOrder(None, "late")).wait(0).code is PlanCode.UNAVAILABLE
