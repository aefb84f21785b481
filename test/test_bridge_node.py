"""The mavlink_bridge node over real rclpy, against the simulated PX4 on loopback UDP."""

from __future__ import annotations

import math
import time
from pathlib import Path

import pytest
import yaml

rclpy = pytest.importorskip("rclpy", reason="ROS tests need rclpy: run them through `make test`")
pytest.importorskip("skypilot_msgs", reason="needs the built workspace (make setup)")

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus  # noqa: E402
from geometry_msgs.msg import PointStamped, PoseStamped, QuaternionStamped  # noqa: E402
from nav_msgs.msg import OccupancyGrid  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from skypilot_msgs.msg import Cell, PathPlan, VehicleState  # noqa: E402
from skypilot_msgs.srv import PlanPath, Takeoff  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from skypilot_bridge.mavlink_bridge_node import PARAMETERS, MavlinkBridgeNode  # noqa: E402
from skypilot_bringup.graph_executor import DrainingExecutor  # noqa: E402
from skypilot_common.qos import LATCHED, RELIABLE, SENSOR  # noqa: E402
from spinning import Spinner  # noqa: E402
from test_mavlink_support import lawnmower, ready_sim  # noqa: E402

pytestmark = pytest.mark.ros
WARN = DiagnosticStatus.WARN
REPO = Path(__file__).resolve().parents[1]
YAML = REPO / "skypilot_bridge" / "config" / "mavlink_bridge.yaml"


def field_map(width: int = 10, height: int = 10, resolution: float = 2.0,
              origin: tuple[float, float] = (0.0, 0.0)) -> OccupancyGrid:
    """A free map as the coverage_mapper latches it on map: the bridge's field."""
    m = OccupancyGrid()
    m.header.frame_id = "map"
    m.info.width, m.info.height, m.info.resolution = width, height, resolution
    m.info.origin.position.x, m.info.origin.position.y = origin
    m.info.origin.orientation.w = 1.0
    m.data = [0] * (width * height)
    return m


class Harness:
    """Bridge node + a test node in one context, spun by a background executor; the probe
    latches the 10 x 10 field of 2 m cells on /skypilot/map (``field=None``: no map)."""

    def __init__(self, overrides: dict, field: OccupancyGrid | None = field_map()) -> None:
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        params = [Parameter(k, value=v) for k, v in overrides.items()]
        self.node = MavlinkBridgeNode(context=self.context, parameter_overrides=params)
        self.probe = rclpy.create_node("bridge_probe", context=self.context)
        # shutdown waits for the callbacks in flight: rclpy's MultiThreadedExecutor returns with
        # them running, the nodes destroyed under them fail on destroyed handles, and their
        # unretrieved errors print into a later test's stderr at garbage collection
        self.executor = DrainingExecutor(4, context=self.context)
        self.executor.add_node(self.node)
        self.executor.add_node(self.probe)
        self.spinner = Spinner(self.executor).start()  # stopped before the shutdown (test/spinning.py)
        self.states: list[VehicleState] = []
        self.poses: list[PoseStamped] = []
        self.attitudes: list[QuaternionStamped] = []
        self.diagnostics: list[DiagnosticArray] = []
        self.probe.create_subscription(DiagnosticArray, "/diagnostics", self.diagnostics.append, 10)
        self.probe.create_subscription(VehicleState, "/skypilot/vehicle_state", self.states.append, RELIABLE)
        self.probe.create_subscription(PoseStamped, "/skypilot/vehicle_pose", self.poses.append, SENSOR)
        self.probe.create_subscription(QuaternionStamped, "/skypilot/attitude", self.attitudes.append, SENSOR)
        self.plan_pub = self.probe.create_publisher(PathPlan, "/skypilot/path_plan", RELIABLE)
        self.wp_pub = self.probe.create_publisher(PointStamped, "/skypilot/waypoint", RELIABLE)
        self.map_pub = self.probe.create_publisher(OccupancyGrid, "/skypilot/map", LATCHED)
        if field is not None:
            self.map_pub.publish(field)

    def call(self, srv_type, name: str, request, timeout_s: float = 30.0):
        # 30 s: a take-off first waits for the estimate to settle and asks OFFBOARD up to four
        # times; on a loaded machine (a clean clone's 3 workers on 2 cores) that took over 10 s
        client = self.probe.create_client(srv_type, name)
        assert client.wait_for_service(timeout_sec=timeout_s), f"{name} not available"
        future = client.call_async(request)
        deadline = time.monotonic() + timeout_s
        while not future.done() and time.monotonic() < deadline:
            time.sleep(0.01)
        assert future.done(), f"no response from {name}"
        return future.result()

    def close(self) -> None:
        self.spinner.stop()
        assert self.executor.shutdown(timeout_sec=10.0), "a bridge callback still running after 10 s"
        self.node.destroy_node()
        self.probe.destroy_node()
        rclpy.shutdown(context=self.context)
        self.context.destroy()  # its DDS participant now, not at garbage collection


def wait_until(pred, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(0.02)
    return pred()


def test_yaml_declares_exactly_the_node_parameters():
    from skypilot_common.parameters import yaml_disagreements
    params = yaml.safe_load(YAML.read_text())["mavlink_bridge"]["ros__parameters"]
    assert yaml_disagreements(params, PARAMETERS, str(YAML)) == []
    # and the check can fail: a stale key, a changed default
    assert len(yaml_disagreements({**params, "old_key": 1, "sysid": 2}, PARAMETERS, "y")) == 2


def test_the_bridge_docs_parameter_table_is_generated_from_the_specs():
    from skypilot_common.parameters import render_docs
    text = (REPO / "docs" / "bridge.md").read_text()
    assert "| `max_speed_m_s` | double | `1.0` | (0, 100] | yes |" in text
    assert render_docs(text) == text, "run: python -m skypilot_common.parameters docs/bridge.md"


def test_node_connects_publishes_state_and_flies_a_plan():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    h = Harness({"url": sim.url_for_client, "link_mode": "mission", "max_speed_m_s": 100.0,
                 "param_check": "off", "mission_straight_legs": False})  # an item per cell
    try:
        # each topic on its own timer: wait for all three, not for the first two
        assert wait_until(lambda: h.states and h.states[-1].connected and h.poses and h.attitudes, 10.0), \
            "no connected VehicleState / pose / attitude"
        st = h.states[-1]
        assert st.flight_mode == "AUTO.LOITER" and not st.armed and st.link_mode == "mission"
        # attitude in ENU: the sim faces north (NED yaw 0) -> ENU yaw 90 deg
        q = h.attitudes[-1].quaternion
        assert math.isclose(2 * math.atan2(q.z, q.w), math.pi / 2, abs_tol=1e-3)
        # health on /diagnostics, with the link counters
        assert wait_until(lambda: any(s.name == "skypilot: mavlink_bridge" for d in h.diagnostics
                                      for s in d.status), 6.0), "no /diagnostics from the bridge (1 Hz)"
        status = [s for d in h.diagnostics for s in d.status if s.name == "skypilot: mavlink_bridge"][-1]
        keys = {kv.key for kv in status.values}
        assert {"rx_foreign", "rx_garbage", "rx_truncated", "link_losses", "flight_mode"} <= keys
        # a plan with a cell outside the field: rejected whole, nothing uploaded
        bad = PathPlan(plan_id=1, cells=[Cell(x=x, y=y) for x, y in lawnmower(3, 1) + [(3, 1), (3, 10)]])
        h.plan_pub.publish(bad)
        assert wait_until(lambda: "rejected" in h.states[-1].status_text, 5.0), h.states[-1].status_text
        assert sim.snapshot()["mission"] == []
        # a good one: uploaded, then ~/start flies it and progress comes back
        good = PathPlan(plan_id=2, cells=[Cell(x=x, y=y) for x, y in lawnmower(10, 2)])
        h.plan_pub.publish(good)
        assert wait_until(lambda: "uploaded" in h.states[-1].status_text, 5.0), h.states[-1].status_text
        assert len(sim.snapshot()["mission"]) == 21
        # plan_input = path_plan: the planner's g_t on /skypilot/waypoint must not replace the plan
        wp = PointStamped()
        wp.header.frame_id = "map"
        wp.point.x, wp.point.y = 5.0, 5.0
        h.wp_pub.publish(wp)
        time.sleep(0.3)
        assert len(sim.snapshot()["mission"]) == 21 and sim.received["MISSION_COUNT"] == 1
        res = h.call(Trigger, "/skypilot/mavlink_bridge/start", Trigger.Request())
        assert res.success, res.message
        assert wait_until(lambda: h.states[-1].cells_reached == 20, 20.0), h.states[-1]
        assert h.states[-1].armed and h.states[-1].mission_total == 21
        res = h.call(Trigger, "/skypilot/mavlink_bridge/hold", Trigger.Request())
        assert res.success and sim.snapshot()["mode"] == "AUTO.LOITER"
        # the last cell (0, 1) centre, on the pose topic
        assert wait_until(lambda: math.hypot(h.poses[-1].pose.position.x - 1.0,
                                             h.poses[-1].pose.position.y - 3.0) < 0.5, 2.0)
        res = h.call(Trigger, "/skypilot/mavlink_bridge/land", Trigger.Request())
        assert res.success
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LAND", 2.0)
    finally:
        h.close()
        sim.stop()


def test_node_offboard_takeoff_and_waypoint():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    h = Harness({"url": sim.url_for_client, "link_mode": "offboard", "max_speed_m_s": 20.0,
                 "param_check": "off", "plan_input": "waypoint"})
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected and h.poses, 10.0)
        res = h.call(Takeoff, "/skypilot/mavlink_bridge/takeoff", Takeoff.Request(altitude_m=4.0))
        assert not res.success and "outside" in res.message  # above the 3 m band
        res = h.call(Takeoff, "/skypilot/mavlink_bridge/takeoff", Takeoff.Request(altitude_m=1.0))
        assert res.success, res.message
        assert sim.snapshot()["mode"] == "OFFBOARD" and sim.snapshot()["armed"]
        wp = PointStamped()
        wp.header.frame_id = "map"
        # the vehicle is in cell (0, 0): a goal in cell (3, 2) would be a diagonal leg
        wp.point.x, wp.point.y = 7.0, 5.0
        h.wp_pub.publish(wp)
        assert wait_until(lambda: h.states[-1].status_text.startswith("plan of waypoint"), 5.0)
        res = h.call(Trigger, "/skypilot/mavlink_bridge/start", Trigger.Request())
        assert not res.success and "plan starts at (3, 2), not at or next to the vehicle's cell " \
            "(0, 0)" in res.message, res.message
        assert wait_until(lambda: h.states[-1].holding, 2.0)  # at the centre of (0, 0), in OFFBOARD
        assert sim.snapshot()["mode"] == "OFFBOARD"
        # g_t in the next cell east: it flies as it arrives (start stands), from the centre of (0, 0)
        wp.point.x, wp.point.y = 3.0, 1.0
        h.wp_pub.publish(wp)
        assert wait_until(lambda: h.states[-1].cells_reached == 1, 10.0), h.states[-1]
        p = h.poses[-1].pose.position
        assert math.hypot(p.x - 3.0, p.y - 1.0) < 0.4 and abs(p.z - 0.8) < 0.35
    finally:
        h.close()
        sim.stop()


def test_node_flies_path_plan_waypoints_when_filled():
    if "waypoints" not in PathPlan.get_fields_and_field_types():
        pytest.skip("this skypilot_msgs has no PathPlan.waypoints")
    from geometry_msgs.msg import Point
    sim = ready_sim()
    h = Harness({"url": sim.url_for_client, "param_check": "off", "mission_straight_legs": False})
    try:
        sim.pos = [3.0, 3.0, 0.0]  # NED: the vehicle stands at the centre of cell (1, 1)
        assert wait_until(lambda: h.states and h.states[-1].connected and h.poses
                          and math.hypot(h.poses[-1].pose.position.x - 3.0, h.poses[-1].pose.position.y - 3.0) < 0.05, 10.0)
        time.sleep(0.1)  # the bridge's own telemetry has it there too
        pts = [(3.0, 3.0), (3.667, 3.0), (4.333, 3.0), (5.0, 3.0)]
        plan = PathPlan(plan_id=7, cells=[Cell(x=1, y=1), Cell(x=2, y=1)],
                        waypoints=[Point(x=x, y=y, z=0.8) for x, y in pts])
        h.plan_pub.publish(plan)
        assert wait_until(lambda: "4 waypoints" in h.states[-1].status_text, 5.0), h.states[-1].status_text
        # DO_CHANGE_SPEED + the 4 points (not the 2 cells); the first point is the vehicle's
        # cell centre, so no anchor item is added
        assert len(sim.snapshot()["mission"]) == 5
    finally:
        h.close()
        sim.stop()


def test_node_refuses_a_plan_away_from_the_vehicle_holds_and_asks_the_planner_for_one():
    # a stand-in planner on /skypilot/plan whose pose lags: its first 3 answers still start from
    # (0, 1), then it plans from the vehicle's real cell. The bridge and the simulated PX4 share
    # this interpreter: on the loaded machine both stall together for 1-2 s at times, and the
    # stream's gap is then real to the sim's offboard-loss failsafe (COM_OF_LOSS_T 1 s), which
    # is not what this test is about: the stream may pause for 5 s (as in the stalled-flight test)
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0, params={"COM_OF_LOSS_T": 5.0})
    h = Harness({"url": sim.url_for_client, "link_mode": "offboard", "max_speed_m_s": 4.0,
                 "param_check": "off", "replan_retry_s": 0.5})
    requests: list[tuple[float, tuple[int, int]]] = []
    stale = [Cell(x=0, y=1), Cell(x=0, y=2)]

    def planner(_request, response):
        n, e, _ = sim.snapshot()["pos_ned"]
        cell = (int(e // 2.0), int(n // 2.0))
        requests.append((time.monotonic(), cell))
        cells = stale if len(requests) <= 3 else [Cell(x=cell[0], y=cell[1]), Cell(x=cell[0], y=cell[1] + 1)]
        response.plan = PathPlan(plan_id=100 + len(requests), cells=cells)
        h.plan_pub.publish(response.plan)
        response.success = True
        return response

    h.probe.create_service(PlanPath, "/skypilot/plan", planner)
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected and h.poses, 10.0)
        assert h.call(Takeoff, "/skypilot/mavlink_bridge/takeoff", Takeoff.Request(altitude_m=0.8)).success
        h.plan_pub.publish(PathPlan(plan_id=1, cells=[Cell(x=x, y=0) for x in range(10)]))
        assert wait_until(lambda: h.states[-1].status_text.startswith("plan of 10 cells"), 5.0)
        assert h.call(Trigger, "/skypilot/mavlink_bridge/start", Trigger.Request()).success
        assert wait_until(lambda: h.states[-1].cells_reached >= 3, 15.0), h.states[-1]
        assert not requests  # nothing asked while plans are accepted
        # mid-flight, a plan computed from a cell the vehicle left long ago: (0, 0) -> (0, 1)
        h.plan_pub.publish(PathPlan(plan_id=2, cells=stale))
        why = "plan starts at (0, 1), not at or next to the vehicle's cell"
        assert wait_until(lambda: any(why in st.status_text and st.holding for st in h.states), 5.0)
        assert wait_until(lambda: any(s.name == "skypilot: mavlink_bridge" and s.level == WARN
                                      and s.message.startswith("replan needed: " + why)
                                      for d in h.diagnostics for s in d.status), 5.0)
        # the node asked again every replan_retry_s until an answer fitted, and that one flew
        assert wait_until(lambda: "plan complete: 2 cells" in h.states[-1].status_text, 10.0), \
            h.states[-1].status_text
        # 3 stale answers, then the one that fitted; one more request is legitimate (a 5th):
        # the retry may fire after the 4th answer left the planner and before its plan reached
        # the bridge (late on a loaded machine), and it too is answered from the vehicle's cell
        assert 4 <= len(requests) <= 5, [c for _, c in requests]
        asked = len(requests)
        # spaced by replan_retry_s (0.5 s) at the bridge; seen here, at the service, each call
        # may wait for the executor, so check the span of the three gaps, not each one
        assert requests[-1][0] - requests[0][0] >= 1.0, [t for t, _ in requests]
        cell = requests[-1][1]
        assert cell[1] == 0 and cell[0] >= 2  # held in its cell of row 0 all along
        # the first asks may come while the vehicle still brakes (PX4's 3 m/s^2, the sim's default,
        # takes 2.7 m to stop from 4 m/s) in the cell before the one it stops in, or past it before
        # it comes back: one cell either way along row 0, never farther
        assert all(c[1] == 0 and abs(c[0] - cell[0]) <= 1 for _, c in requests), [c for _, c in requests]
        p = h.poses[-1].pose.position
        assert math.hypot(p.x - (2.0 * cell[0] + 1.0), p.y - 3.0) < 0.4
        time.sleep(1.0)
        assert len(requests) == asked  # none once a plan was accepted
    finally:
        h.close()
        sim.stop()


def _bridge_status(h: Harness):
    found = [s for d in h.diagnostics for s in d.status if s.name == "skypilot: mavlink_bridge"]
    return found[-1] if found else None


def test_field_comes_from_the_map_and_an_override_that_disagrees_refuses_plans():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    # no field parameters: the 12 x 6 map of 1 m cells is the field
    h = Harness({"url": sim.url_for_client, "param_check": "off"}, field=field_map(12, 6, 1.0))
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected and h.states[-1].field_ok, 10.0)
        assert h.node.bridge.field_geometry() == (12, 6, 1.0, (0.0, 0.0))
        assert wait_until(lambda: h.plan_pub.get_subscription_count() > 0, 5.0)
        h.plan_pub.publish(PathPlan(plan_id=1, cells=[Cell(x=x, y=0) for x in range(12)]))
        assert wait_until(lambda: "uploaded" in h.states[-1].status_text, 5.0), h.states[-1].status_text
        # a map of another geometry later: the first stands, plans are refused, ERROR
        h.map_pub.publish(field_map(10, 10, 2.0))
        assert wait_until(lambda: not h.states[-1].field_ok, 5.0)
        assert wait_until(lambda: _bridge_status(h) is not None and _bridge_status(h).level
                          == DiagnosticStatus.ERROR, 3.0)
        assert _bridge_status(h).message == ("plans refused: the first map was 12x6 cells of 1 m at "
                                             "(0, 0), but /skypilot/map is 10x10 cells of 2 m at (0, 0)")
        assert h.states[-1].health == VehicleState.HEALTH_ERROR
        uploads = sim.received["MISSION_COUNT"]
        h.plan_pub.publish(PathPlan(plan_id=2, cells=[Cell(x=x, y=0) for x in range(3)]))
        assert wait_until(lambda: "plan refused: the first map was" in h.states[-1].status_text, 5.0)
        assert sim.received["MISSION_COUNT"] == uploads
    finally:
        h.close()
        sim.stop()


def test_field_parameters_are_an_override_checked_against_the_map():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    h = Harness({"url": sim.url_for_client, "param_check": "off", "field_width": 10,
                 "field_height": 10, "resolution": 2.0}, field=field_map(10, 8, 2.0))
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected, 10.0)
        assert wait_until(lambda: h.plan_pub.get_subscription_count() > 0, 5.0)
        # the ERROR comes once the latched map arrived, on the next 1 Hz /diagnostics
        assert wait_until(lambda: _bridge_status(h) is not None and _bridge_status(h).level
                          == DiagnosticStatus.ERROR, 10.0)
        assert _bridge_status(h).message == ("plans refused: the field parameters say 10x10 cells of "
                                             "2 m at (0, 0), but /skypilot/map is 10x8 cells of 2 m at (0, 0)")
        h.plan_pub.publish(PathPlan(plan_id=1, cells=[Cell(x=x, y=0) for x in range(3)]))
        assert wait_until(lambda: "plan refused: the field parameters say" in h.states[-1].status_text, 5.0)
        assert sim.snapshot()["mission"] == []
        # the right map: the override agrees, plans fly
        h.map_pub.publish(field_map(10, 10, 2.0))
        assert wait_until(lambda: h.states[-1].field_ok, 5.0)
        h.plan_pub.publish(PathPlan(plan_id=2, cells=[Cell(x=x, y=0) for x in range(3)]))
        assert wait_until(lambda: "uploaded" in h.states[-1].status_text, 5.0), h.states[-1].status_text
    finally:
        h.close()
        sim.stop()


def test_max_speed_changes_in_flight_and_bad_values_or_read_only_ones_are_refused():
    sim = ready_sim(max_speed_m_s=100.0, max_climb_m_s=50.0)
    h = Harness({"url": sim.url_for_client, "param_check": "off"})
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected, 10.0)
        node, bridge = h.node, h.node.bridge
        assert wait_until(lambda: h.plan_pub.get_subscription_count() > 0, 5.0)
        # a plan before the latched map has arrived is refused ("no field geometry yet")
        assert wait_until(lambda: h.states[-1].field_ok, 10.0), h.states[-1].status_text
        ok = node.set_parameters([Parameter("max_speed_m_s", value=2.5)])[0]
        assert ok.successful, ok.reason
        assert bridge.config.limits.max_speed_m_s == 2.5 and bridge.offboard.config.max_speed_m_s == 2.5
        # the next mission's DO_CHANGE_SPEED (item 0, param2) carries it
        h.plan_pub.publish(PathPlan(plan_id=1, cells=[Cell(x=x, y=0) for x in range(3)]))
        assert wait_until(lambda: len(sim.snapshot()["mission"]) > 0, 5.0)
        assert sim.snapshot()["mission"][0].param2 == pytest.approx(2.5)
        bad = node.set_parameters([Parameter("max_speed_m_s", value=-1.0)])[0]
        assert not bad.successful and "max_speed_m_s" in bad.reason
        assert bridge.config.limits.max_speed_m_s == 2.5 and node.get_parameter("max_speed_m_s").value == 2.5
        ro = node.set_parameters([Parameter("altitude_m", value=1.5)])[0]
        assert not ro.successful and "read-only" in ro.reason
        d = node.describe_parameters(["max_speed_m_s", "url"])
        assert not d[0].read_only and d[0].floating_point_range[0].to_value == 100.0 and d[1].read_only
    finally:
        h.close()
        sim.stop()


def test_a_stalled_flight_is_an_error_on_diagnostics_and_in_the_vehicle_state():
    # the sim's offboard-loss failsafe (PX4's COM_OF_LOSS_T 1 s) took the vehicle to hold when
    # the setpoint thread starved for a second on the loaded 2-core machine: this test is about
    # the progress watchdog, so the stream may pause for 5 s; and the watchdog gives 3 s, not 1 s
    # (a clean clone under load: "no progress toward (1.00, 1.00, 0.70) m for 1.1 s" before the leg)
    sim = ready_sim(max_speed_m_s=4.0, max_climb_m_s=10.0, params={"COM_OF_LOSS_T": 5.0})
    h = Harness({"url": sim.url_for_client, "link_mode": "offboard", "max_speed_m_s": 2.0,
                 "param_check": "off", "progress_timeout_s": 3.0, "stall_action": "hold"})
    try:
        assert wait_until(lambda: h.states and h.states[-1].connected and h.poses, 10.0)
        # the default altitude (Takeoff.altitude_m 0): the configured 0.8 m
        res = h.call(Takeoff, "/skypilot/mavlink_bridge/takeoff", Takeoff.Request(altitude_m=0.0))
        assert res.success and "0.80 m" in res.message, res.message
        h.plan_pub.publish(PathPlan(plan_id=1, cells=[Cell(x=x, y=0) for x in range(6)]))
        assert wait_until(lambda: h.states[-1].status_text.startswith("plan of 6 cells"), 5.0)
        assert h.call(Trigger, "/skypilot/mavlink_bridge/start", Trigger.Request()).success
        assert wait_until(lambda: sim.snapshot()["pos_ned"][1] > 4.0, 15.0)
        with sim._lock:
            sim.config.max_speed_m_s = 0.0  # stopped mid-leg
        assert wait_until(lambda: h.states[-1].bridge_state == "stalled", 10.0), h.states[-1]
        vs = h.states[-1]
        assert vs.health == VehicleState.HEALTH_ERROR and vs.health_message.startswith("flight stalled: no progress")
        n = len(h.diagnostics)
        assert wait_until(lambda: any(s.name == "skypilot: mavlink_bridge" and s.level == DiagnosticStatus.ERROR
                                      and "flight stalled" in s.message
                                      for d in h.diagnostics[n:] for s in d.status), 5.0)
        assert wait_until(lambda: sim.snapshot()["mode"] == "AUTO.LOITER", 3.0)  # held
    finally:
        h.close()
        sim.stop()
