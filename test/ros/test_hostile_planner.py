"""Hostile input to the planner, coverage_mapper and radar_localizer nodes over real DDS (issue 9):
poisoned latched messages, NaN origins, huge maps, NaN parameters, instruction floods. Each node
must refuse, count (on /diagnostics), log throttled, and keep running and serving."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import OccupancyGrid
from rclpy.parameter import Parameter
from skypilot.coverage import CoverageState, validate_plan
from skypilot.errors import RefusedInputError
from skypilot.grid import GridError, load_map
from skypilot.validation import ValidationError
from skypilot_msgs.msg import CoverageMap
from skypilot_msgs.srv import PlanPath
from skypilot_planner import conversions
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode
from std_msgs.msg import Header, String

from skypilot_common.maps import occupancy_from_grid
from skypilot_common.qos import LATCHED, RELIABLE
from skypilot_localization.radar_localizer_node import RadarLocalizerNode
from skypilot_localization.radar_sim_node import RadarSimNode
from skypilot_planner.conversions import cell_pose_msg  # noqa: E402

pytestmark = pytest.mark.ros

REPO = Path(__file__).resolve().parents[2]
LIB = REPO / "install" / "skypilot_planner" / "lib" / "skypilot_planner"


def coverage_map(grid, current=None) -> CoverageMap:
    msg = conversions.coverage_map_msg(grid, CoverageState.empty(grid), [], Header(frame_id="map"))
    if current is not None:
        msg.current_cell.x, msg.current_cell.y = current  # int32 fields: any value fits
        msg.has_current_cell = True
    return msg


pose_at = cell_pose_msg  # a pose at a cell centre


def diagnostics_of(statuses: list, node: str) -> dict[str, str]:
    for array in reversed(statuses):
        for s in array.status:
            if s.name == f"skypilot: {node}":
                return {"message": s.message, **{kv.key: kv.value for kv in s.values}}
    return {}


# --- item 1: a latched poisoned CoverageMap --------------------------------------------------------
@pytest.mark.parametrize("current", [(50, 50), (-1, 3)])
def test_item1_poisoned_latched_coverage_map_is_refused_per_message(graph, sample_map, current):
    grid = load_map(sample_map)
    probe = graph.node("poison_probe")
    pub = probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED)
    pub.publish(coverage_map(grid, current))
    planner = graph.add(PlannerNode(context=graph.context))
    # before the fix, update_cell raised SessionError out of the callback: spin_once re-raises it here
    assert graph.wait_for(lambda: planner.rejected.counts.get("coverage_maps", 0) >= 1)
    assert "current_cell" in planner.health.message and planner.health.values["rejected_coverage_maps"] == "1"
    assert planner.session.grid is None  # all of the message or none of it
    # a good map later is taken, and the planner serves valid plans
    pub.publish(coverage_map(grid, (0, 0)))
    assert graph.wait_for(lambda: planner.session.pose == (0, 0))
    response = graph.call(probe.create_client(PlanPath, "/skypilot/plan"), PlanPath.Request())
    assert response.success, response.message
    assert validate_plan(grid, (0, 0), [(c.x, c.y) for c in response.plan.cells]) == []


def _start_planner() -> subprocess.Popen:
    path = LIB / "planner"
    assert path.is_file(), f"{path} missing: is the workspace built (make setup)?"
    return subprocess.Popen([sys.executable, str(path), "--ros-args", "-p", "replan_on_cell_change:=false",
                             "-p", "operator_nodes:=[/restart_probe]"],  # the probe plays the operator
                            env=dict(os.environ), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _stop(proc: subprocess.Popen) -> str:
    if proc.poll() is None:
        proc.terminate()
    try:
        out, _ = proc.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
    return out


def test_item1_and_9_restarted_planner_process_keeps_running_serving_and_logs_floods_throttled(graph, sample_map):
    """The acceptance: a latched poisoned CoverageMap leaves a restarted planner running and
    serving; a flood of refused instructions is logged a few times, not once per message."""
    grid = load_map(sample_map)
    probe = graph.node("restart_probe")
    pub = probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED)
    pub.publish(coverage_map(grid, (50, 50)))
    statuses: list[DiagnosticArray] = []
    probe.create_subscription(DiagnosticArray, "/diagnostics", statuses.append, 10)
    client = probe.create_client(PlanPath, "/skypilot/plan")
    instructions = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    procs = []
    try:
        for attempt in range(2):  # the first start, and the restart a supervisor would do
            proc = _start_planner()
            procs.append(proc)
            assert graph.wait_for(client.service_is_ready, timeout_s=30), _stop(proc)
            # the latched poison arrives and is counted on /diagnostics
            assert graph.wait_for(lambda: diagnostics_of(statuses, "planner").get("rejected_coverage_maps") == "1",
                                  timeout_s=15), (diagnostics_of(statuses, "planner"), proc.poll())
            graph.wait_for(lambda: False, timeout_s=1.0)  # it used to die within about a second
            assert proc.poll() is None, _stop(proc)
            response = graph.call(client, PlanPath.Request(), timeout_s=15)
            assert not response.success and "no map" in response.message  # serving, and honest
            if attempt == 0:
                _stop(proc)
                statuses.clear()
        # a flood of refused instructions: 200 messages in about 1 s
        for i in range(200):
            instructions.publish(String(data=f"zzzz qqqq {i}"))
            graph.executor.spin_once(timeout_sec=0.005)
        # the mapper comes back with a good map: plans again (asked until it does, within 15 s:
        # on a loaded machine the map and the flood's backlog are taken late)
        pub.publish(coverage_map(grid, (0, 0)))
        deadline = time.monotonic() + 15.0
        while True:
            assert proc.poll() is None, _stop(proc)[-3000:]
            response = graph.call(client, PlanPath.Request(), timeout_s=15)
            if response.success or time.monotonic() > deadline:
                break
            graph.wait_for(lambda: False, timeout_s=0.2)
        assert response.success, response.message
        assert validate_plan(grid, (0, 0), [(c.x, c.y) for c in response.plan.cells]) == []
        assert proc.poll() is None
    finally:
        outputs = [_stop(p) for p in procs]
    refusals = [line for line in outputs[-1].splitlines() if "instruction refused" in line]
    assert refusals, "no refusal line for a 200-message flood"
    # The throttling rule, which holds at any load: one line per log period (2 s) at most. A
    # count bound alone depends on how long the loaded planner takes to work through the flood.
    stamps = [float(m.group(1)) for line in refusals if (m := re.search(r"\[(\d{9,}\.\d+)\]", line))]
    if len(stamps) == len(refusals):  # rcutils' default format: [LEVEL] [epoch s] [name]: text
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        assert all(g >= 1.9 for g in gaps), f"{len(refusals)} refusal lines for a 200-message flood, gaps {gaps}"
    else:  # another console format: no stamps to check the rule by, a few lines only
        assert len(refusals) <= 5, f"{len(refusals)} refusal lines for a 200-message flood"


# --- item 4: NaN origins -------------------------------------------------------------------------------
def test_item4_nan_origin_coverage_map_never_gives_nan_waypoints(graph, sample_map):
    grid = load_map(sample_map)
    probe = graph.node("nan_origin_probe")
    pub = probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED)
    bad = coverage_map(grid, (0, 0))
    bad.origin.position.x = float("nan")
    pub.publish(bad)
    planner = graph.add(PlannerNode(context=graph.context))
    assert graph.wait_for(lambda: planner.rejected.counts.get("coverage_maps", 0) >= 1)
    assert "origin" in planner.health.message
    response = graph.call(probe.create_client(PlanPath, "/skypilot/plan"), PlanPath.Request())
    assert not response.success  # before: a plan whose waypoints were all NaN


def _occupancy(grid, **info) -> OccupancyGrid:
    msg = occupancy_from_grid(grid, Header(frame_id="map"))
    for k, v in info.items():
        if k == "origin_x":
            msg.info.origin.position.x = v
        else:
            setattr(msg.info, k, v)
    return msg


def test_item4_mapper_refuses_a_nan_origin_occupancy_grid_and_keeps_mapping(graph, sample_map):
    grid = load_map(sample_map)
    mapper = graph.add(CoverageMapperNode(context=graph.context))
    pub = graph.node("map_probe").create_publisher(OccupancyGrid, "/skypilot/map", LATCHED)
    pub.publish(_occupancy(grid, origin_x=float("nan")))
    assert graph.wait_for(lambda: mapper.rejected.counts.get("maps", 0) >= 1)
    assert mapper.tracker is None and "origin" in mapper.health.message
    pub.publish(_occupancy(grid))
    assert graph.wait_for(lambda: mapper.tracker is not None)
    assert mapper.tracker.grid == grid


@pytest.mark.parametrize("key,value", [("occupied_thresh", ".nan"), ("free_thresh", "1.5"), ("origin", "[.nan, 0, 0]")])
def test_item4_mapper_map_yaml_uses_the_checked_loader(graph, tmp_path, sample_map, key, value):
    (tmp_path / "f.pgm").write_bytes((sample_map.parent / "sample_field.pgm").read_bytes())
    text = "\n".join(ln for ln in sample_map.read_text().splitlines() if not ln.startswith(f"{key}:"))
    (tmp_path / "f.yaml").write_text(text.replace("sample_field.pgm", "f.pgm") + f"\n{key}: {value}\n")
    with pytest.raises(GridError, match=key.split("_")[0]):
        CoverageMapperNode(context=graph.context, parameter_overrides=[Parameter("map_yaml", value=str(tmp_path / "f.yaml"))])


# --- item 5: sizes ----------------------------------------------------------------------------------------
def test_item5_localizer_survives_absurd_resolutions_and_nan_origins(graph, sample_map):
    grid = load_map(sample_map)
    node = graph.add(RadarLocalizerNode(context=graph.context))
    pub = graph.node("loc_map_probe").create_publisher(OccupancyGrid, "/skypilot/map", LATCHED)
    # before: resolution 1000 m or 1e-6 m asked numpy for terabytes (MemoryError killed the node)
    for i, bad in enumerate([_occupancy(grid, resolution=1000.0), _occupancy(grid, resolution=1e-6),
                             _occupancy(grid, origin_x=float("nan"))], start=1):
        pub.publish(bad)
        assert graph.wait_for(lambda i=i: node.rejected.counts.get("maps", 0) >= i), node.health.message
    assert node.sdf is None
    pub.publish(_occupancy(grid))
    assert graph.wait_for(lambda: node.sdf is not None)


def test_item5_localizer_refuses_a_distance_field_over_its_memory_limit(graph, sample_map):
    grid = load_map(sample_map)
    node = graph.add(RadarLocalizerNode(context=graph.context, parameter_overrides=[Parameter("max_memory_mb", value=1.0)]))
    graph.node("loc_probe2").create_publisher(OccupancyGrid, "/skypilot/map", LATCHED).publish(_occupancy(grid))
    assert graph.wait_for(lambda: node.rejected.counts.get("maps", 0) >= 1)
    assert "max_memory_mb" in node.health.message and node.sdf is None


def test_item5_planner_refuses_maps_beyond_its_limits_and_keeps_serving(graph, sample_map):
    from skypilot.grid import GridMap

    grid = load_map(sample_map)
    probe = graph.node("huge_probe")
    pub = probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED)
    # max_memory_mb 4: the sample field's closure needs 0.2 MB; a 100 x 100 free field is
    # planned by the large-field grid kernel, linear in memory (600 B a cell: 6 MB), refused here
    # (at the default 1024 MB it is accepted: test/test_session_large.py)
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[
        Parameter("replan_on_cell_change", value=False), Parameter("max_memory_mb", value=4.0)]))
    client = probe.create_client(PlanPath, "/skypilot/plan")
    pub.publish(coverage_map(grid, (0, 0)))
    assert graph.wait_for(lambda: planner.session.pose == (0, 0))
    # 1100 x 1: more cells per side than max_cells_per_side
    for k, big in enumerate([GridMap(np.zeros((100, 100), dtype=bool)), GridMap(np.zeros((1, 1100), dtype=bool))], start=1):
        pub.publish(coverage_map(big))
        assert graph.wait_for(lambda k=k: planner.rejected.counts.get("coverage_maps", 0) >= k)
        assert ("max_memory_mb" if k == 1 else "width") in planner.health.message
        assert planner.session.grid == grid  # the map in force stays
        response = graph.call(client, PlanPath.Request(), timeout_s=20)
        assert response.success and validate_plan(grid, (0, 0), [(c.x, c.y) for c in response.plan.cells]) == []
    assert planner.health.values["rejected_coverage_maps"] == "2"


def test_item9_hard_no_fly_cells_off_the_map_refuse_the_map_not_silently_drop(graph, sample_map):
    grid = load_map(sample_map)
    probe = graph.node("nofly_probe")
    probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED).publish(coverage_map(grid, (0, 0)))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[Parameter("no_fly_cells", value=[3, 4, 12, 3])]))
    assert graph.wait_for(lambda: planner.rejected.counts.get("coverage_maps", 0) >= 1)
    assert "(12, 3) is outside the 10 x 10 map" in planner.health.message
    response = graph.call(probe.create_client(PlanPath, "/skypilot/plan"), PlanPath.Request())
    assert not response.success  # no plan under a fence that does not fit the field


# --- item 6: numeric parameters ------------------------------------------------------------------------
@pytest.mark.parametrize("node_cls,name,value", [
    (PlannerNode, "c1", float("nan")), (PlannerNode, "c2", float("inf")), (PlannerNode, "c3", -1.0),
    (PlannerNode, "horizon", -1), (PlannerNode, "altitude_m", float("nan")), (PlannerNode, "edge_margin_m", float("-inf")),
    (PlannerNode, "instruction_min_interval_s", float("nan")), (PlannerNode, "max_memory_mb", float("nan")),
    (PlannerNode, "no_fly_cells", [1]), (CoverageMapperNode, "hysteresis_m", float("nan")),
    (CoverageMapperNode, "publish_period_s", 0.0), (CoverageMapperNode, "max_cells", 0),
    (RadarLocalizerNode, "max_speed_m_s", float("inf")), (RadarLocalizerNode, "max_jump_m", float("nan")),
    (RadarLocalizerNode, "min_beams", 0), (RadarLocalizerNode, "min_inlier_ratio", 1.5),
    (RadarLocalizerNode, "initial_x", float("inf")), (RadarLocalizerNode, "max_attitude_skew_s", float("nan")),
    (RadarSimNode, "rate_hz", 0.0), (RadarSimNode, "dropout", float("nan")), (RadarSimNode, "beams", 0),
])
def test_item6_nan_inf_and_out_of_range_parameters_stop_the_node_naming_them(graph, node_cls, name, value):
    with pytest.raises(RefusedInputError, match=name if name != "initial_x" else "initial_x"):
        node_cls(context=graph.context, parameter_overrides=[Parameter(name, value=value)])


def test_item6_a_refused_setting_exits_2_with_one_line(tmp_path):
    proc = subprocess.run([sys.executable, str(LIB / "planner"), "--ros-args", "-p", "c1:=.nan"],
                          capture_output=True, text=True, timeout=60, env=dict(os.environ))
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "c1 must be a finite number" in proc.stderr


# --- acceptance: plan latency under a 200 Hz instruction flood ------------------------------------------
def _bench():
    from skypilot_bringup import bench_nodes  # skypilot bench plan-flood-latency

    return bench_nodes


@pytest.mark.slow  # a timing figure: the fast tier asserts the coalescing itself (next test)
def test_plan_service_latency_under_a_200_hz_instruction_flood_stays_within_3x(sample_map):
    """Median of 30 service calls under the flood vs 30 quiet (skypilot bench plan-flood-latency).
    Load-robust: medians, not maxima, and one re-measure if a load spike hit one phase. Before
    the coalescing every instruction was parsed and planned (measured ratio 4.2)."""
    bench = _bench()
    results = []
    for _ in range(2):
        r = bench.measure(calls=30, flood_hz=200.0, map_yaml=sample_map)
        results.append(r)
        assert r["instructions_sent"] >= 100  # the flood really ran during the calls
        if r["ratio_median"] <= 3.0:
            break
    assert min(r["ratio_median"] for r in results) <= 3.0, [
        (round(r["quiet_median_s"] * 1e3, 2), round(r["flood_median_s"] * 1e3, 2)) for r in results]


def test_an_instruction_burst_is_coalesced_and_the_latest_wins(graph, sample_map):
    """Not a timing test: count how many of a 200-message burst the planner parses. Before,
    each one was parsed and planned (the flood starved the plan service)."""
    grid = load_map(sample_map)
    probe = graph.node("burst_probe")
    probe.create_publisher(CoverageMap, "/skypilot/coverage_map", LATCHED).publish(coverage_map(grid, (0, 0)))
    planner = graph.add(PlannerNode(context=graph.context, parameter_overrides=[Parameter("replan_on_cell_change", value=False),
                                                                                Parameter("operator_nodes", value=["/burst_probe"])]))
    assert graph.wait_for(lambda: planner.session.pose == (0, 0))
    parsed: list[str] = []
    parsed_at: list[float] = []
    set_instruction = planner.session.set_instruction
    planner.session.set_instruction = lambda text: (parsed.append(text), parsed_at.append(time.monotonic()),
                                                    set_instruction(text))[2]
    pub = probe.create_publisher(String, "/skypilot/instruction", RELIABLE)
    texts = ["cover the whole field", "cover the top half"] * 100
    for text in texts:
        pub.publish(String(data=text))
        graph.executor.spin_once(timeout_sec=0.002)
    # the last text arrives and is taken once the interval since the previous one has passed
    assert graph.wait_for(lambda: parsed and parsed[-1] == texts[-1] and planner.session.instruction == texts[-1],
                          timeout_s=20.0)
    graph.wait_for(lambda: False, timeout_s=0.3)
    interval = getattr(planner, "instruction_interval_s", 0.1)  # the default (also for the old node)
    # at most one parse per interval: bounded by the span from the first parse to the last (the
    # queued messages of a loaded machine are parsed after the send loop ended, so the send
    # time is no bound); parsing all 200 takes far less than 200 intervals
    span_s = parsed_at[-1] - parsed_at[0]
    assert len(parsed) <= span_s / interval + 3, (len(parsed), span_s)
