"""DrainingExecutor (mission_demo's): its shutdown waits, bounded, for callbacks in flight;
rclpy Jazzy's MultiThreadedExecutor.shutdown does not (what the demo used to patch over by
reading the executor's private ``_futures``)."""

from __future__ import annotations

import threading

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
from rclpy.exceptions import InvalidHandle  # noqa: E402
from rclpy.executors import MultiThreadedExecutor  # noqa: E402
from skypilot_bringup.graph_executor import DrainingExecutor  # noqa: E402
from waiting import wait_until  # noqa: E402

pytestmark = pytest.mark.ros


def _busy_graph(executor_type):
    """A node whose timer callback blocks until released; returns what the test needs."""
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node("busy", context=context)
    started, release, finished = threading.Event(), threading.Event(), threading.Event()
    calls: list[int] = []

    def tick() -> None:
        if calls:
            return
        calls.append(1)
        started.set()
        release.wait(30.0)
        finished.set()

    node.create_timer(0.01, tick)
    executor = executor_type(num_threads=2, context=context)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    assert started.wait(10.0), "the timer callback never ran"
    return context, node, executor, spinner, release, finished


def _close(context, node, release, spinner) -> None:
    release.set()
    spinner.join(timeout=5.0)
    node.destroy_node()
    rclpy.try_shutdown(context=context)
    context.destroy()


def test_shutdown_waits_for_the_callback_in_flight_within_its_timeout():
    context, node, executor, spinner, release, finished = _busy_graph(DrainingExecutor)
    try:
        assert executor.running() == 1
        assert executor.shutdown(timeout_sec=0.2) is False  # still running: said, not waited for ever
        assert not finished.is_set()
        threading.Timer(0.3, release.set).start()
        assert executor.shutdown(timeout_sec=10.0) is True
        assert finished.is_set() and executor.running() == 0  # returned only once it had ended
    finally:
        _close(context, node, release, spinner)


def test_rclpys_multithreaded_shutdown_returns_with_the_callback_still_running():
    # the reason for DrainingExecutor: if rclpy ever waits, this fails and the demo may go back to it
    context, node, executor, spinner, release, finished = _busy_graph(MultiThreadedExecutor)
    try:
        assert executor.shutdown(timeout_sec=5.0) is True  # "all done" ...
        assert not finished.is_set()  # ... with the callback still blocked (released only below)
    finally:
        _close(context, node, release, spinner)


@pytest.mark.parametrize("error", [AttributeError("'NoneType' object has no attribute 'handle'"), InvalidHandle("destroyed")])
def test_a_wait_broken_by_shutdown_ends_spin_quietly_and_the_same_failure_while_running_is_raised(monkeypatch, error):
    """rclpy's shutdown destroys the guard condition under a thread that waits on it: that
    thread's failure is the end of its spin, not an error; before a shutdown it is one."""
    context = rclpy.Context()
    rclpy.init(context=context)
    executor = DrainingExecutor(num_threads=1, context=context)

    def broken_wait(*args, **kwargs):
        raise error
    monkeypatch.setattr(executor, "wait_for_ready_callbacks", broken_wait)
    try:
        with pytest.raises(type(error)):
            executor.spin_once(timeout_sec=0.01)
        executor._is_shutdown = True  # what rclpy's shutdown sets before it destroys the guard
        executor.spin_once(timeout_sec=0.01)
    finally:
        rclpy.try_shutdown(context=context)
        context.destroy()


def test_a_callback_ready_after_the_shutdown_began_is_not_handed_over(monkeypatch):
    """A spin thread inside its wait when the shutdown begins gets a callback back after the
    pool is gone: not handed over, no error (cc30: "cannot schedule new futures after
    shutdown" killed the spin thread in test_mission_e2e's teardown)."""
    context = rclpy.Context()
    rclpy.init(context=context)
    executor = DrainingExecutor(num_threads=1, context=context)
    inside, shut = threading.Event(), threading.Event()
    ran: list[int] = []

    def wait_across_the_shutdown(*args, **kwargs):
        inside.set()
        assert shut.wait(10.0)
        return (lambda: ran.append(1), None, None)
    monkeypatch.setattr(executor, "wait_for_ready_callbacks", wait_across_the_shutdown)
    errors: list[BaseException] = []

    def spin_once() -> None:
        try:
            executor.spin_once(timeout_sec=1.0)
        except BaseException as err:  # noqa: BLE001 - what the spin thread would die of
            errors.append(err)
    spinner = threading.Thread(target=spin_once, daemon=True)
    spinner.start()
    try:
        assert inside.wait(10.0)
        assert executor.shutdown(timeout_sec=1.0) is True
        shut.set()
        spinner.join(timeout=5.0)
        assert not errors, errors
        assert not ran and executor.running() == 0
    finally:
        shut.set()
        rclpy.try_shutdown(context=context)
        context.destroy()


def test_a_callback_queued_behind_a_busy_one_at_shutdown_runs_without_an_invalid_handle(caplog):
    """rclpy's shutdown destroys the guard condition that every handed-over callback triggers as
    it starts: one queued behind a busy callback failed on it at the demo's teardown."""
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node("queued", context=context)
    group = rclpy.callback_groups.ReentrantCallbackGroup()
    busy, release = threading.Event(), threading.Event()
    ran: list[str] = []

    def slow() -> None:
        if not busy.is_set():
            busy.set()
            release.wait(30.0)
            ran.append("slow")

    def quick() -> None:
        if busy.is_set():
            ran.append("quick")
    node.create_timer(0.01, slow, callback_group=group)
    node.create_timer(0.01, quick, callback_group=group)
    executor = DrainingExecutor(num_threads=1, context=context)  # one thread: quick waits behind slow
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        assert busy.wait(10.0), "the slow callback never ran"
        assert wait_until(lambda: executor.running() >= 2, 10.0), "no callback queued behind the busy one"
        threading.Timer(0.3, release.set).start()
        with caplog.at_level("ERROR", logger="skypilot.graph_executor"):
            assert executor.shutdown(timeout_sec=10.0) is True
            spinner.join(timeout=5.0)
        assert "slow" in ran and "quick" in ran  # the queued one ran too, before the teardown
        assert not [r for r in caplog.records if "a callback raised" in r.getMessage()], caplog.text
        assert not spinner.is_alive()
    finally:
        release.set()
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        context.destroy()
