"""demo: the planner graph in one process, over real DDS, on the sample field.

Starts coverage_mapper (which loads the map) and planner in one executor, plays the
operator: publishes a start pose, asks /skypilot/plan for a coverage plan, prints it with
its metrics and exits 0 when the plan passes the validator (1 otherwise).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import rclpy
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from skypilot_common.names import DEFAULT_NAMESPACE
from skypilot_common.qos import RELIABLE
from skypilot_msgs.srv import PlanPath

from skypilot.coverage import evaluate_trajectory, validate_plan
from skypilot.domain import isolate
from skypilot.errors import SkypilotError
from skypilot.grid import load_map
from skypilot.render import render_plan
from skypilot_planner import conversions
from skypilot_planner.coverage_mapper_node import CoverageMapperNode
from skypilot_planner.planner_node import PlannerNode


def _default_map() -> str:
    here = Path(__file__).resolve()
    for parent in here.parents:  # works from the source tree and from a symlink install
        candidate = parent / "config" / "maps" / "sample_field.yaml"
        if candidate.is_file():
            return str(candidate)
    return "config/maps/sample_field.yaml"


def run(map_yaml: str, start: tuple[int, int], instruction: str, planner: str, timeout_s: float) -> int:
    grid = load_map(map_yaml)
    rclpy.init()
    mapper = CoverageMapperNode(parameter_overrides=[Parameter("map_yaml", value=map_yaml)])
    planner_node = PlannerNode(parameter_overrides=[
        Parameter("planner", value=planner), Parameter("replan_on_cell_change", value=False)])
    operator = Node("demo_operator", namespace=DEFAULT_NAMESPACE)  # where the nodes are
    executor = SingleThreadedExecutor()
    for node in (mapper, planner_node, operator):
        executor.add_node(node)
    try:
        pose_pub = operator.create_publisher(PoseWithCovarianceStamped, "pose", RELIABLE)
        client = operator.create_client(PlanPath, "plan")
        deadline = time.monotonic() + timeout_s
        while not client.service_is_ready() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        pose = conversions.cell_pose_msg(grid, start)
        # Until the mapper has the pose, the planner has no start: publish until it does.
        while planner_node.session.pose != start and time.monotonic() < deadline:
            pose_pub.publish(pose)
            executor.spin_once(timeout_sec=0.05)
        future = client.call_async(PlanPath.Request(instruction=instruction, horizon=0))
        executor.spin_until_future_complete(future, timeout_sec=max(0.1, deadline - time.monotonic()))
        response = future.result()
    finally:
        for node in (mapper, planner_node, operator):
            node.destroy_node()
        rclpy.try_shutdown()
    if response is None:
        print(f"demo: no answer from /skypilot/plan within {timeout_s} s", file=sys.stderr)
        return 1
    if not response.success:
        print(f"demo: planner refused: {response.message}", file=sys.stderr)
        return 1
    cells = [(c.x, c.y) for c in response.plan.cells]
    errors = validate_plan(grid, start, cells)
    metrics = evaluate_trajectory(grid, [start, *cells])
    plan = response.plan
    print(f"map {map_yaml}: {grid.width} x {grid.height} cells of {grid.resolution} m, "
          f"{grid.free_count} free; start {start}")
    if instruction:
        print(f"instruction: {instruction!r}")
    print(render_plan(grid, start, cells))
    print(f"plan {plan.plan_id} by '{plan.backend}': {len(cells)} moves, "
          f"CR {metrics.coverage_rate:.2%}, DR {metrics.duplicate_rate:.2%}, "
          f"planning {plan.planning_latency_s * 1e3:.1f} ms")
    print("cells:", " ".join(f"({x},{y})" for x, y in cells))
    if errors:
        print("demo: INVALID plan: " + "; ".join(errors), file=sys.stderr)
        return 1
    print("plan valid: in bounds, obstacle-free, 4-connected")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default=_default_map(), help="map_server YAML (default: the sample field)")
    parser.add_argument("--start", default="0,0", help="start cell X,Y (default 0,0)")
    parser.add_argument("--instruction", default="", help="operator instruction")
    parser.add_argument("--planner", default="mission")
    parser.add_argument("--timeout", type=float, default=20.0)
    args = parser.parse_args(rclpy.utilities.remove_ros_args(argv if argv is not None else sys.argv)[1:])
    try:
        sx, sy = (int(v) for v in args.start.split(","))
    except ValueError:
        parser.error(f"--start must be X,Y integers, got {args.start!r}")
    try:  # a domain of its own: two demos on one host never meet (skypilot.domain)
        print(isolate().describe("demo"), flush=True)
    except SkypilotError as exc:
        parser.error(str(exc))
    return run(args.map, (sx, sy), args.instruction, args.planner, args.timeout)


if __name__ == "__main__":
    sys.exit(main())
