"""The live view node over real rclpy with the planner and the coverage mapper, spoken to
through the Foxglove WebSocket protocol (``websockets``) and its console API (HTTP).

A probe named ``radar_localizer`` (the planner's and mapper's expected pose source) stands in
for the vehicle: pose, vehicle pose and scans at a cell. The client subscribes to every channel
and decodes each; its instruction reaches the planner and changes the published spec; a
malformed message, a flood, an oversized message and an unknown channel are refused, counted on
/diagnostics (read back through the view's own /diagnostics subscription), and the view keeps serving.
"""

from __future__ import annotations

import asyncio
import json
import math
import subprocess
import time
import urllib.request

import pytest
import rclpy
from foxglove_client import FoxgloveClient
from spinning import Spinner
from geometry_msgs.msg import PoseStamped
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter
from sensor_msgs.msg import LaserScan
from skypilot_common.qos import RELIABLE, SENSOR
from skypilot_planner.conversions import cell_pose_msg
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from skypilot_view.live_view_node import LiveViewNode

from skypilot.grid import load_map
from skypilot.view.foxglove_json import CHANNELS

pytestmark = pytest.mark.ros

NO_FLY = "cover the whole field, never enter the no-fly zone at (9, 9)"


@pytest.fixture
def view_graph(sample_map):
    grid = load_map(sample_map)
    context = rclpy.Context()
    rclpy.init(context=context)
    nodes = [CoverageMapperNode(context=context, parameter_overrides=[Parameter("map_yaml", value=str(sample_map))]),
             PlannerNode(context=context, parameter_overrides=[Parameter("instruction", value="cover the whole field")]),
             LiveViewNode(context=context, parameter_overrides=[Parameter("port", value=0),
                                                                Parameter("foxglove_port", value=0)])]
    probe = rclpy.create_node("radar_localizer", namespace="skypilot", context=context)
    pose_pub = probe.create_publisher(type(cell_pose_msg(grid, (0, 0))), "pose", RELIABLE)
    vpose_pub = probe.create_publisher(PoseStamped, "vehicle_pose", SENSOR)
    scan_pub = probe.create_publisher(LaserScan, "scan", SENSOR)
    start = grid.free_cells()[0]

    def tick() -> None:
        pose = cell_pose_msg(grid, start)
        pose_pub.publish(pose)
        vpose_pub.publish(PoseStamped(header=pose.header, pose=pose.pose.pose))
        scan_pub.publish(LaserScan(header=pose.header, angle_min=-math.pi, angle_max=-math.pi + 15 * math.pi / 8,
                                   angle_increment=math.pi / 8, range_max=30.0, ranges=[5.0] * 16))

    probe.create_timer(0.1, tick)
    executor = MultiThreadedExecutor(num_threads=4, context=context)
    for node in [*nodes, probe]:
        executor.add_node(node)
    spinner = Spinner(executor).start()
    try:
        yield nodes[1], nodes[2], grid
        spinner.assert_alive()  # nothing the test did ended the graph's executor
    finally:
        spinner.stop()
        executor.shutdown(timeout_sec=5.0)
        for node in [*nodes, probe]:
            node.destroy_node()
        rclpy.shutdown(context=context)
        context.destroy()


def _state(view: LiveViewNode) -> dict:
    with urllib.request.urlopen(f"http://127.0.0.1:{view.console.port}/api/state", timeout=5) as r:
        return json.load(r)


def _view_counters(view: LiveViewNode) -> dict[str, int]:
    """The view's refusal counters as /diagnostics carries them (its own status, read back)."""
    diag = view.state.diagnostics.get("live_view", {}).get("values", {})
    return {k: int(v) for k, v in diag.items() if k.startswith(("refused", "instructions"))}


async def _session(view: LiveViewNode, planner: PlannerNode) -> None:
    client = await FoxgloveClient.connect(f"ws://127.0.0.1:{view.fox.port}")
    topics = {f"/skypilot/{c.topic}" for c in CHANNELS}
    assert await client.wait_for(lambda: {c["topic"] for c in client.channels.values()} >= topics)
    assert all(c["encoding"] == "json" for c in client.channels.values())
    await client.subscribe_all()
    assert await client.wait_for(lambda: set(client.latest) >= topics, 30.0), \
        f"no message on {sorted(topics - set(client.latest))}"
    grid_msg = client.latest["/skypilot/view/coverage_grid"]
    assert grid_msg["column_count"] == 10 and len(grid_msg["data"]) > 0
    assert client.latest["/skypilot/view/vehicle_pose"]["pose"]["position"]["x"] == pytest.approx(1.0)
    assert len(client.latest["/skypilot/view/scan"]["ranges"]) == 16
    assert client.latest["/skypilot/view/metrics"]["cells_covered"] >= 1

    # an instruction published by the client reaches the planner and changes the spec
    await client.advertise(1, "instruction")
    await client.wait_for(lambda: False, 0.5)  # the advertisement is taken before the data
    await client.publish(1, json.dumps({"data": NO_FLY}).encode())
    assert await client.wait_for(lambda: [9, 9] in _avoided(client.latest["/skypilot/view/mission_spec"]), 60.0)
    assert planner.session.spec is not None and (9, 9) in planner.session.spec.avoid_cells()

    # malformed, oversized, unknown channel, flood: refused, counted, the view keeps serving
    await client.publish(1, b"{not json")
    await client.publish(1, b"x" * 100_000)
    await client.advertise(2, "cmd_vel")
    await client.publish(2, b'{"data": "fly"}')
    await client.ws.send("{this is no control message")  # a malformed text frame (the SDK refuses it)
    for _ in range(40):
        await client.publish(1, json.dumps({"data": NO_FLY}).encode())
    assert await client.wait_for(lambda: all(_view_counters(view).get(k, 0) >= n for k, n in (
        ("refused_malformed", 1), ("refused_oversized", 1), ("refused_channel", 2), ("refused_rate", 30))), 60.0), \
        _view_counters(view)
    before = client.counts["/skypilot/view/metrics"]
    assert await client.wait_for(lambda: client.counts["/skypilot/view/metrics"] > before + 2, 30.0)
    await client.close()


def _avoided(spec_msg: dict) -> list[list[int]]:
    return [c for d in (spec_msg.get("spec") or {}).get("directives", []) if d["kind"] == "avoid" for c in d["cells"]]


def test_foxglove_client_sees_every_channel_and_its_instruction_changes_the_spec(view_graph):
    planner, view, _grid = view_graph
    asyncio.run(_session(view, planner))
    snap = _state(view)
    assert "(9, 9)" in snap["spec"]["words"] or "9, 9" in snap["spec"]["json"]


def test_console_instruction_is_checked_and_published(view_graph):
    planner, view, _grid = view_graph
    url = f"http://127.0.0.1:{view.console.port}/api/instruction"

    def post(body: bytes) -> tuple[int, dict]:
        req = urllib.request.Request(url, data=body, headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=5) as r:
                return r.status, json.load(r)
        except urllib.error.HTTPError as exc:
            return exc.code, json.load(exc)

    assert post(json.dumps({"text": "\x07 beep"}).encode())[0] == 400  # a control character: the topic's check
    # an instruction before the planner has its map is refused ("no map yet"): wait for the map
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and planner.session.grid is None:
        time.sleep(0.05)
    assert planner.session.grid is not None, "the planner never got the coverage map"
    status, answer = post(json.dumps({"text": NO_FLY}).encode())
    assert status == 200 and answer["published"] == NO_FLY
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (planner.session.spec and (9, 9) in planner.session.spec.avoid_cells()):
        time.sleep(0.05)
    assert (9, 9) in planner.session.spec.avoid_cells()
    t0 = time.monotonic()
    codes = [post(json.dumps({"text": NO_FLY}).encode())[0] for _ in range(20)]
    # rate-limited like the topic: a burst of 4, then 1 a second (however long the 20 took)
    assert set(codes) <= {200, 429} and codes.count(200) <= 4 + math.ceil(time.monotonic() - t0)
    assert codes.count(429) >= 1


def test_network_bind_without_a_token_refuses_to_start(tmp_path):
    """host 0.0.0.0 with allow_remote but no token: the node says why in one line and exits 2."""
    exe = "install/skypilot_view/lib/skypilot_view/live_view"
    proc = subprocess.run([exe, "--ros-args", "-p", "host:=0.0.0.0", "-p", "allow_remote:=true"],
                          capture_output=True, text=True, timeout=60, env={**__import__("os").environ,
                                                                           "SKYPILOT_VIEW_TOKEN": ""})
    assert proc.returncode == 2
    assert "token" in proc.stderr and "Traceback" not in proc.stderr


def test_commands_without_executive_or_bridge_say_so_in_one_line(view_graph):
    """start goes to the coverage_search action, hold to the bridge's service: neither runs here,
    and the answer says which is missing (the page shows it as the last command's result)."""
    _planner, view, _grid = view_graph
    answers = {}
    for name in ("start", "hold", "cancel"):
        req = urllib.request.Request(f"http://127.0.0.1:{view.console.port}/api/command",
                                     data=json.dumps({"name": name}).encode(), headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(req, timeout=30) as r:
            answers[name] = json.load(r)
    assert answers["start"]["ok"] is False and "coverage_search" in answers["start"]["error"]
    assert answers["hold"]["ok"] is False and "hold service is not available" in answers["hold"]["error"]
    assert answers["cancel"]["ok"] is False and "no mission goal" in answers["cancel"]["error"]
    assert _state(view)["last_result"]["command"] == "cancel"


def test_the_mission_state_of_the_action_is_shown(view_graph):
    """The action's feedback and status topics (whoever sent the goal) reach the snapshot."""
    from action_msgs.msg import GoalStatus, GoalStatusArray
    from rclpy.qos import qos_profile_action_status_default
    from skypilot_msgs.action import CoverageSearch

    _planner, view, _grid = view_graph
    probe = rclpy.create_node("action_probe", namespace="skypilot", context=view.context)
    try:
        fb = probe.create_publisher(CoverageSearch.Impl.FeedbackMessage, "coverage_search/_action/feedback", 10)
        st = probe.create_publisher(GoalStatusArray, "coverage_search/_action/status", qos_profile_action_status_default)
        msg = CoverageSearch.Impl.FeedbackMessage()
        msg.feedback.state, msg.feedback.cells_remaining, msg.feedback.coverage_rate = "COVERING", 12, 0.5
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and _state(view)["action"].get("goal_status") != "executing":
            fb.publish(msg)
            st.publish(GoalStatusArray(status_list=[GoalStatus(status=GoalStatus.STATUS_EXECUTING)]))
            time.sleep(0.1)
        action = _state(view)["action"]
        assert action["state"] == "COVERING" and action["cells_remaining"] == 12
        assert action["goal_status"] == "executing"
    finally:
        probe.destroy_node()


def test_on_the_network_a_foxglove_client_without_the_token_cannot_instruct():
    """host 0.0.0.0, allow_remote, a token: a client on this machine's network address publishes
    without the token (refused, counted, nothing on instruction), then with it (published)."""
    from std_msgs.msg import String
    from test_live_view_core import _own_address

    context = rclpy.Context()
    rclpy.init(context=context)
    view = LiveViewNode(context=context, parameter_overrides=[
        Parameter("host", value="0.0.0.0"), Parameter("allow_remote", value=True), Parameter("token", value="t0k"),
        Parameter("port", value=0), Parameter("foxglove_port", value=0)])
    probe = rclpy.create_node("instruction_probe", namespace="skypilot", context=context)
    got: list[str] = []
    probe.create_subscription(String, "instruction", lambda m: got.append(m.data), RELIABLE)
    executor = MultiThreadedExecutor(num_threads=2, context=context)
    for node in (view, probe):
        executor.add_node(node)
    spinner = Spinner(executor).start()

    async def session() -> None:
        client = await FoxgloveClient.connect(f"ws://{_own_address()}:{view.fox.port}")
        await client.advertise(1, "instruction")
        await client.wait_for(lambda: False, 0.5)
        await client.publish(1, json.dumps({"data": NO_FLY}).encode())
        await client.publish(1, json.dumps({"data": NO_FLY, "token": "guess"}).encode())
        assert await client.wait_for(lambda: view.gate.counters.get("refused_token") == 2, 30.0)
        await client.wait_for(lambda: False, 1.0)
        assert got == []
        await client.publish(1, json.dumps({"data": NO_FLY, "token": "t0k"}).encode())
        assert await client.wait_for(lambda: got == [NO_FLY], 30.0)
        await client.close()

    try:
        asyncio.run(session())
        spinner.assert_alive()
    finally:
        spinner.stop()
        executor.shutdown(timeout_sec=5.0)
        for node in (view, probe):
            node.destroy_node()
        rclpy.shutdown(context=context)
        context.destroy()
