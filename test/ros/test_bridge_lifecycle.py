"""mavlink_bridge as a managed node, over real DDS against the simulated PX4: driven through
configure / activate / deactivate / cleanup with lifecycle_msgs/ChangeState, and what each does
(link open or not, plans accepted or refused, VehicleState published or not, vehicle holding)."""

from __future__ import annotations

import time

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
pytest.importorskip("skypilot_msgs", reason="needs the built workspace (make setup)")

from diagnostic_msgs.msg import DiagnosticStatus  # noqa: E402
from lifecycle_msgs.msg import Transition  # noqa: E402
from lifecycle_msgs.srv import ChangeState, GetState  # noqa: E402
from skypilot_msgs.msg import Cell, PathPlan, VehicleState  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402
from test_bridge_node import Harness, wait_until  # noqa: E402
from test_mavlink_support import lawnmower, ready_sim  # noqa: E402

pytestmark = pytest.mark.ros
NODE = "/skypilot/mavlink_bridge"
NAME = "skypilot: mavlink_bridge"


def change(h: Harness, transition: int) -> bool:
    return h.call(ChangeState, f"{NODE}/change_state",
                  ChangeState.Request(transition=Transition(id=transition)), timeout_s=20.0).success


def lifecycle_state(h: Harness) -> str:
    return h.call(GetState, f"{NODE}/get_state", GetState.Request()).current_state.label


def latest_health(h: Harness) -> DiagnosticStatus | None:
    found = [s for d in h.diagnostics for s in d.status if s.name == NAME]
    return found[-1] if found else None


def health_next(h: Harness) -> DiagnosticStatus | None:
    """The next bridge status on /diagnostics (1 Hz; waited for up to 15 s: a loaded machine)."""
    n = len(h.diagnostics)
    assert wait_until(lambda: any(s.name == NAME for d in h.diagnostics[n:] for s in d.status), 15.0)
    return latest_health(h)


def plan(plan_id: int, width: int = 3) -> PathPlan:
    return PathPlan(plan_id=plan_id, cells=[Cell(x=x, y=y) for x, y in lawnmower(width, 1)])


def test_configure_activate_deactivate_cleanup_against_the_simulated_vehicle():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    h = Harness({"url": sim.url_for_client, "autostart": False, "param_check": "off",
                 "max_speed_m_s": 100.0, "on_deactivate": "hold"})
    try:
        # unconfigured: no link, nothing heard by the vehicle, plans refused
        assert wait_until(lambda: h.plan_pub.get_subscription_count() > 0, 15.0)
        assert lifecycle_state(h) == "unconfigured" and h.node.bridge is None
        # the bridges of earlier tests in this process are gone from the graph (rclpy left a
        # lifecycle node's state machine alive: a second mavlink_bridge, a dead change_state)
        names = h.probe.get_node_names_and_namespaces()
        assert names.count(("mavlink_bridge", "/skypilot")) == 1, names
        time.sleep(1.2)
        assert sim.received["HEARTBEAT"] == 0
        st = health_next(h)
        assert st.level == DiagnosticStatus.ERROR and st.message == "unconfigured: link closed"
        h.plan_pub.publish(plan(1))
        res = h.call(Trigger, f"{NODE}/hold", Trigger.Request())
        assert not res.success and "unconfigured (no link)" in res.message

        # configure: the link opens, locks on, knows home; nothing published, plans refused
        assert change(h, Transition.TRANSITION_CONFIGURE)
        assert lifecycle_state(h) == "inactive"
        bridge = h.node.bridge
        assert bridge is not None and bridge.link.connected and bridge.link.locked
        assert bridge.status().home_known
        assert wait_until(lambda: sim.received["HEARTBEAT"] > 0, 15.0)  # the vehicle hears us
        h.plan_pub.publish(plan(2))
        res = h.call(Trigger, f"{NODE}/start", Trigger.Request())
        assert not res.success and "inactive, not active" in res.message
        time.sleep(0.5)
        assert sim.snapshot()["mission"] == [] and not h.states  # nothing uploaded or published
        st = health_next(h)
        assert st.level == DiagnosticStatus.WARN and st.message.startswith("inactive: plans refused")

        # activate: VehicleState flows (with its structured health), plans fly
        assert change(h, Transition.TRANSITION_ACTIVATE)
        assert lifecycle_state(h) == "active"
        assert wait_until(lambda: bool(h.states), 15.0)
        vs: VehicleState = h.states[-1]
        assert vs.connected and vs.lifecycle_state == "active" and vs.bridge_state == "idle"
        assert vs.health == VehicleState.HEALTH_OK and vs.field_ok and not vs.link_lost
        h.plan_pub.publish(plan(3))
        assert wait_until(lambda: len(sim.snapshot()["mission"]) > 0, 15.0)
        # the vehicle holds the items a moment before the bridge has the upload's final ACK (a clean
        # clone saw "start refused: no accepted plan"): start as soon as the bridge has accepted it
        assert wait_until(lambda: h.call(Trigger, f"{NODE}/start", Trigger.Request()).success, 15.0)
        assert wait_until(lambda: h.states[-1].cells_reached >= 1 and h.states[-1].bridge_state == "flying", 10.0)
        assert sim.snapshot()["armed"]

        # deactivate (on_deactivate hold): the vehicle holds; publishing stops; plans refused,
        # hold still served
        assert change(h, Transition.TRANSITION_DEACTIVATE)
        assert lifecycle_state(h) == "inactive"
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 15.0)
        assert bridge.status().state == "holding" and bridge.status().holding
        # a VehicleState sent just before the deactivation may still be in transit: wait until
        # none came for 0.5 s (five periods at 10 Hz; a bridge still publishing never gets there)
        seen = [len(h.states), time.monotonic()]

        def quiet() -> bool:
            if len(h.states) != seen[0]:
                seen[:] = [len(h.states), time.monotonic()]
            return time.monotonic() - seen[1] >= 0.5

        assert wait_until(quiet, 10.0), "VehicleState still published while inactive"
        n = len(h.states)
        time.sleep(1.0)
        assert len(h.states) == n  # no VehicleState while inactive
        uploads = sim.received["MISSION_COUNT"]
        h.plan_pub.publish(plan(4, width=4))
        time.sleep(0.5)
        assert sim.received["MISSION_COUNT"] == uploads
        assert h.call(Trigger, f"{NODE}/hold", Trigger.Request()).success  # a safety command

        # cleanup: the link closes; the vehicle stops hearing us
        assert change(h, Transition.TRANSITION_CLEANUP)
        assert lifecycle_state(h) == "unconfigured" and h.node.bridge is None
        # no HEARTBEAT for 1.5 s (heartbeat_hz 1: a link still open never gets there), and at
        # most the one in transit when it closed (was a fixed 0.3 s for that one: a loaded
        # machine delivers it later)
        closed = sim.received["HEARTBEAT"]
        heard = [closed, time.monotonic()]

        def no_heartbeat() -> bool:
            if sim.received["HEARTBEAT"] != heard[0]:
                heard[:] = [sim.received["HEARTBEAT"], time.monotonic()]
            return time.monotonic() - heard[1] >= 1.5

        assert wait_until(no_heartbeat, 15.0), "the vehicle still hears HEARTBEATs after cleanup"
        assert sim.received["HEARTBEAT"] - closed <= 1, sim.received["HEARTBEAT"] - closed

        # and configure again works (a new link), then shutdown from inactive closes it
        assert change(h, Transition.TRANSITION_CONFIGURE)
        assert h.node.bridge is not None and h.node.bridge.link.connected
        assert change(h, Transition.TRANSITION_INACTIVE_SHUTDOWN)
        assert lifecycle_state(h) == "finalized" and h.node.bridge is None
    finally:
        h.close()
        sim.stop()


def test_configure_fails_without_an_autopilot_and_says_why():
    h = Harness({"url": "udpin:127.0.0.1:0", "autostart": False, "configure_timeout_s": 0.5})
    try:
        assert not change(h, Transition.TRANSITION_CONFIGURE)
        assert lifecycle_state(h) == "unconfigured" and h.node.bridge is None
        st = health_next(h)
        assert st.level == DiagnosticStatus.ERROR
        assert st.message == "configure failed: no autopilot HEARTBEAT with telemetry within 0.5 s"
    finally:
        h.close()


def test_shutdown_from_active_closes_the_link():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    h = Harness({"url": sim.url_for_client, "param_check": "off"})  # autostart: configured, active
    try:
        assert wait_until(lambda: h.node.lifecycle == "active", 10.0)
        assert h.states or wait_until(lambda: bool(h.states), 15.0)
        assert change(h, Transition.TRANSITION_ACTIVE_SHUTDOWN)
        assert lifecycle_state(h) == "finalized" and h.node.bridge is None
    finally:
        h.close()
        sim.stop()


def _flying_mission(sim, overrides: dict) -> Harness:
    h = Harness({"url": sim.url_for_client, "param_check": "off", "max_speed_m_s": 2.0,
                 **overrides})
    assert wait_until(lambda: h.node.lifecycle == "active" and h.node.bridge is not None
                      and not h.node.bridge.field_pending, 10.0)
    h.plan_pub.publish(plan(1, width=6))
    assert wait_until(lambda: len(sim.snapshot()["mission"]) > 0, 15.0)
    answers = []
    assert wait_until(lambda: answers.append(h.call(Trigger, f"{NODE}/start", Trigger.Request()))
                      or answers[-1].success, 15.0), answers[-1].message
    assert wait_until(lambda: sim.snapshot()["armed"] and not sim.snapshot()["landed"]
                      and h.node.bridge.status().state == "flying", 10.0)
    return h


PRODUCT_SIM = dict(max_speed_m_s=2.0, max_climb_m_s=10.0)


def test_deactivate_mid_mission_lands_the_vehicle_and_says_so():
    sim = ready_sim(**PRODUCT_SIM)
    h = _flying_mission(sim, {})
    try:
        bridge = h.node.bridge
        assert change(h, Transition.TRANSITION_DEACTIVATE)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 15.0), sim.snapshot()["mode"]
        assert bridge.status().state == "landing"
        assert "disarms the vehicle on touch-down" in bridge.status().status_text
        assert wait_until(lambda: not sim.snapshot()["armed"], 20.0)  # PX4 disarms on touch-down
    finally:
        h.close()
        sim.stop()


def test_shutting_the_node_down_mid_mission_lands_the_vehicle():
    sim = ready_sim(**PRODUCT_SIM)
    h = _flying_mission(sim, {})
    h.close()  # destroy_node: as Ctrl-C does
    try:
        assert sim.snapshot()["mode"] == "AUTO.LAND"
        assert wait_until(lambda: not sim.snapshot()["armed"], 20.0)
    finally:
        sim.stop()
