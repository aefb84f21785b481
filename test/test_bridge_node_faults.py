"""The mavlink_bridge node's callbacks under the error family, over real rclpy against the
simulated PX4: a bug (an exception outside ``SkypilotError``) injected into a core call is a
fault, logged with its traceback and counted on /diagnostics, and the node keeps running; a
refusal still reads as one line, as before."""

from __future__ import annotations

import threading

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
pytest.importorskip("skypilot_msgs", reason="needs the built workspace (make setup)")

from rclpy.executors import MultiThreadedExecutor  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode  # noqa: E402
from skypilot_msgs.msg import Cell, PathPlan  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402
from test_bridge_node import Harness, wait_until  # noqa: E402
from test_mavlink_support import ready_sim  # noqa: E402

from skypilot.errors import RefusedInputError  # noqa: E402
from skypilot.mavlink import VehicleBridge  # noqa: E402

pytestmark = pytest.mark.ros
TRACEBACK = "Traceback (most recent call last)"


@pytest.fixture(scope="module")
def h():
    """One active bridge on a simulated vehicle for the module (mission mode: plans upload)."""
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    harness = Harness({"url": sim.url_for_client, "link_mode": "mission", "param_check": "off"})
    try:
        assert wait_until(lambda: harness.states and harness.states[-1].connected
                          and harness.states[-1].field_ok, 15.0), "bridge not active with its field"
        assert wait_until(lambda: harness.plan_pub.get_subscription_count() > 0, 5.0)
        harness.sim = sim
        yield harness
    finally:
        harness.close()
        sim.stop()


def _diag_values(h) -> dict[str, str]:
    found = [s for d in h.diagnostics for s in d.status if s.name == "skypilot: mavlink_bridge"]
    return {kv.key: kv.value for kv in found[-1].values} if found else {}


class _Stderr:
    """What the process wrote to stderr since the test began (the ROS log goes there), read as
    it comes: a log line may follow the state change a test waits on."""

    def __init__(self, capfd) -> None:
        self._capfd, self.text = capfd, ""

    def read(self) -> str:
        self.text += self._capfd.readouterr().err
        return self.text

    def shows(self, *parts: str, timeout_s: float = 10.0) -> bool:
        return wait_until(lambda: all(p in self.read() for p in parts), timeout_s)


def _raise(exc: BaseException):
    def broken(*_args, **_kwargs):
        raise exc
    return broken


def _plan(plan_id: int, n: int = 3) -> PathPlan:
    return PathPlan(plan_id=plan_id, cells=[Cell(x=x, y=0) for x in range(n)])


def test_a_bug_in_the_plan_callback_is_a_counted_fault_with_its_traceback_and_the_node_flies_on(
        h, monkeypatch, capfd):
    before = h.node.faults.counts.get("plans", 0)
    monkeypatch.setattr(VehicleBridge, "submit_plan", _raise(KeyError("cells")))
    h.plan_pub.publish(_plan(101))
    assert wait_until(lambda: h.node.faults.counts.get("plans", 0) == before + 1, 10.0)
    err = _Stderr(capfd)
    # the traceback's last line, "KeyError: 'cells'", follows the frame that raised
    assert err.shows("internal error in plans: KeyError: 'cells'", TRACEBACK, "in broken", "KeyError: 'cells'\n")
    assert "plan 101 (3 cells): refused" not in err.text  # not reported as a refusal
    assert wait_until(lambda: _diag_values(h).get("faults_plans") == str(before + 1), 5.0), _diag_values(h)
    # the node keeps running: the next plan (the bug gone) is uploaded
    monkeypatch.undo()
    h.plan_pub.publish(_plan(102))
    assert wait_until(lambda: "uploaded" in h.states[-1].status_text, 10.0), h.states[-1].status_text


def test_a_refusal_still_reads_as_one_line_and_is_no_fault(h, capfd):
    faults = h.node.faults.total
    h.plan_pub.publish(PathPlan(plan_id=103, cells=[Cell(x=0, y=0), Cell(x=0, y=10)]))  # y 10: off the field
    assert wait_until(lambda: "rejected" in h.states[-1].status_text, 10.0), h.states[-1].status_text
    err = _Stderr(capfd)
    assert err.shows("plan 103 (2 cells): ")
    line = [ln for ln in err.text.splitlines() if "plan 103 (2 cells): " in ln]
    assert len(line) == 1 and "WARN" in line[0] and "rejected" in line[0], err.text
    assert TRACEBACK not in err.text and h.node.faults.total == faults


def test_a_skypilot_error_raised_in_a_callback_is_a_one_line_refusal(h, monkeypatch, capfd):
    faults = h.node.faults.total
    monkeypatch.setattr(VehicleBridge, "submit_plan", _raise(RefusedInputError("cell (3, 4)\n is a no-fly cell")))
    h.plan_pub.publish(_plan(104))
    assert wait_until(lambda: "plan 104 (3 cells): refused: cell (3, 4) is a no-fly cell"
                      in capfd.readouterr().err, 10.0)
    assert h.node.faults.total == faults


def test_a_bug_in_a_service_answers_the_fault_and_counts_it(h, monkeypatch, capfd):
    monkeypatch.setattr(VehicleBridge, "hold", _raise(TypeError("unsupported operand type(s) for +: 'int' and 'NoneType'")))
    res = h.call(Trigger, "/skypilot/mavlink_bridge/hold", Trigger.Request())
    assert not res.success
    assert res.message == "internal error in hold: TypeError: unsupported operand type(s) for +: 'int' and 'NoneType'"
    assert h.node.faults.counts["hold"] == 1
    err = capfd.readouterr().err
    assert TRACEBACK in err and "in broken" in err
    monkeypatch.undo()  # the service still answers
    res = h.call(Trigger, "/skypilot/mavlink_bridge/hold", Trigger.Request())
    assert res.message and "internal error" not in res.message


def test_a_bug_in_a_timer_is_counted_every_time_and_traced_once_a_period(h, monkeypatch, capfd):
    monkeypatch.setattr(VehicleBridge, "feed_watchdog", _raise(AttributeError("'NoneType' object has no attribute 'send'")))
    assert wait_until(lambda: h.node.faults.counts.get("state", 0) >= 3, 10.0)  # 10 Hz
    monkeypatch.undo()
    counted = h.node.faults.counts["state"]
    err = capfd.readouterr().err
    traced = err.count("internal error in state: AttributeError")
    assert 1 <= traced < counted  # one traceback per 5 s, every occurrence counted
    assert TRACEBACK in err
    # the timer runs on: the state is published again
    n = len(h.states)
    assert wait_until(lambda: len(h.states) > n + 2, 5.0)


def test_a_bug_in_a_parameter_set_refuses_the_set_and_counts_it(h, monkeypatch, capfd):
    monkeypatch.setattr(VehicleBridge, "set_max_speed", _raise(KeyError("limits")))
    res = h.node.set_parameters([Parameter("max_speed_m_s", value=3.0)])[0]
    assert not res.successful and "KeyError" in res.reason
    assert h.node.faults.counts["parameters"] == 1
    assert TRACEBACK in capfd.readouterr().err
    monkeypatch.undo()
    res = h.node.set_parameters([Parameter("max_speed_m_s", value=3.0)])[0]
    assert res.successful, res.reason


def test_under_the_nodes_own_executor_a_bug_no_longer_ends_the_spin(monkeypatch):
    """``mavlink_bridge`` spins a MultiThreadedExecutor (run_node), whose spin re-raises a
    callback's exception: before, a bug in any callback ended the spin, and the node's process."""
    context = rclpy.Context()
    rclpy.init(context=context)
    node = MavlinkBridgeNode(context=context, parameter_overrides=[
        Parameter("url", value="udpin:127.0.0.1:0"), Parameter("autostart", value=False)])
    monkeypatch.setattr(node.health, "publish", _raise(KeyError("status")))  # the 1 Hz health timer's last call
    executor = MultiThreadedExecutor(num_threads=2, context=context)
    executor.add_node(node)
    spin_error: list[BaseException] = []

    def spin() -> None:
        try:
            executor.spin()
        except BaseException as exc:  # noqa: BLE001 - what the old node died of
            spin_error.append(exc)

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        assert wait_until(lambda: node.faults.counts.get("health", 0) >= 2 or spin_error, 10.0)
        assert not spin_error and thread.is_alive()
        assert node.faults.counts["health"] >= 2
    finally:
        executor.shutdown(timeout_sec=2.0)
        node.destroy_node()
        rclpy.shutdown(context=context)
        thread.join(timeout=2.0)
        context.destroy()
