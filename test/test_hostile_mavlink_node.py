"""The mavlink_bridge node under hostile input, over real rclpy: a flooded udpin port shows as
counted rejections on /diagnostics (the link stays OK, locked on to the real autopilot), and
bridge YAML parameters of NaN, inf or out of range refuse to load, naming the parameter."""

from __future__ import annotations

import math

import pytest

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
pytest.importorskip("skypilot_msgs", reason="needs the built workspace (make setup)")

from diagnostic_msgs.msg import DiagnosticStatus  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402

from skypilot.validation import ValidationError  # noqa: E402
from skypilot_bridge.mavlink_bridge_node import MavlinkBridgeNode  # noqa: E402
from test_bridge_node import Harness, wait_until  # noqa: E402
from test_hostile_mavlink import Flooder, hostile_datagrams, sending_sim  # noqa: E402
from test_mavlink_support import BOOTED  # noqa: E402
from test_hostile_mavlink_relock import Forger  # noqa: E402

pytestmark = pytest.mark.ros
NAME = "skypilot: mavlink_bridge"


def _values(status: DiagnosticStatus) -> dict[str, str]:
    return {kv.key: kv.value for kv in status.values}


def test_flooded_port_is_counted_on_diagnostics_and_the_link_stays_locked():
    h = Harness({"url": "udpin:127.0.0.1:0", "param_check": "off"})
    port = h.node.bridge.link.local_address[1]
    # estimator settled (BOOTED): in the sim's 30 s start-up the node's configure (10 s) passed only
    # on the second of unaided positions heard before PX4's first ESTIMATOR_STATUS (estimate.py)
    sim = sending_sim(port, **BOOTED)
    flood = Flooder(port, hostile_datagrams(3), rate_hz=500.0)
    try:
        def latest():
            found = [s for d in h.diagnostics for s in d.status if s.name == NAME]
            return found[-1] if found else None

        def counted():
            st = latest()
            return st is not None and st.level == DiagnosticStatus.OK \
                and int(_values(st).get("rx_other_address", "0")) > 200
        assert wait_until(counted, 10.0), latest()
        v = _values(latest())
        assert v["autopilot"] == f"1/1 at 127.0.0.1:{sim.local_address[1]}", v
        assert "telemetry" in v["lock_reason"]
        assert h.states[-1].connected and h.states[-1].flight_mode == "AUTO.LOITER"
        assert not h.states[-1].armed  # the flood's "armed, OFFBOARD" HEARTBEATs never landed
        assert flood.received == 0
    finally:
        flood.stop()
        h.close()
        sim.stop()


def test_a_forger_after_a_link_loss_is_named_on_diagnostics_and_never_locks():
    """Issue 23 item 1 through the node: the refused peer is counted and named on /diagnostics."""
    h = Harness({"url": "udpin:127.0.0.1:0", "param_check": "off", "link_timeout_s": 0.5})
    port = h.node.bridge.link.local_address[1]
    sim = sending_sim(port, **BOOTED)  # estimator settled, as above
    forger = None
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected, 10.0)
        sim.faults.link_cut = True
        assert wait_until(lambda: not h.states[-1].connected, 5.0)
        forger = Forger(port)

        def named():
            found = [s for d in h.diagnostics for s in d.status if s.name == NAME]
            v = _values(found[-1]) if found else {}
            return int(v.get("rx_refused_peer", "0")) > 100 and \
                v.get("refused_peer", "").startswith(f"127.0.0.1:{forger.address[1]} (sysid 1")
        assert wait_until(named, 10.0)
        assert not h.states[-1].connected and forger.received == 0
        sim.faults.link_cut = False
        assert wait_until(lambda: h.states[-1].connected, 5.0)  # the real one, taken back
        assert h.node.bridge.link.autopilot_address == ("127.0.0.1", sim.local_address[1])
    finally:
        if forger:
            forger.stop()
        h.close()
        sim.stop()


@pytest.mark.parametrize("name, value", [
    ("max_speed_m_s", math.nan), ("max_speed_m_s", math.inf), ("altitude_m", math.nan),
    ("mission_item_timeout_s", -1.0), ("mission_retries", -1), ("offboard_rate_hz", math.inf),
    ("heartbeat_hz", math.nan), ("state_rate_hz", 0.0), ("sysid", 300), ("lock_window_s", math.nan),
])
def test_bridge_yaml_parameters_refuse_nan_inf_and_out_of_range_at_load(name, value):
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        with pytest.raises(ValidationError, match=name):
            MavlinkBridgeNode(context=context, parameter_overrides=[Parameter(name, value=value)])
    finally:
        rclpy.shutdown(context=context)
        context.destroy()
