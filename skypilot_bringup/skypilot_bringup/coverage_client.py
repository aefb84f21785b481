"""coverage_search: send one CoverageSearch goal and follow it, where ``ros2 action`` is missing.

    coverage_search "cover everything, never enter (5, 4)" --altitude 0.8 --on-cancel hold
    coverage_search "search quadrant II carefully" --planner mission --dr-budget 0.015 --namespace uav2

Prints the feedback (at most once a second) and the result; Ctrl-C cancels the goal and waits
for its result (the vehicle holds, then does what --on-cancel says). Exit 0 when the mission
succeeded, 1 when it failed or was canceled, 2 on a bad argument. On a full ROS install
``ros2 action send_goal --feedback /skypilot/coverage_search skypilot_msgs/action/CoverageSearch
"{...}"`` does the same (docs/mission_executive.md).
"""

from __future__ import annotations

import argparse
import sys
import time

import rclpy
from rclpy.action import ActionClient
from rclpy.executors import SingleThreadedExecutor
from rclpy.task import Future
from skypilot_common.names import DEFAULT_NAMESPACE
from skypilot_msgs.action import CoverageSearch

from skypilot.errors import SkypilotError
from skypilot.executive_goal import ErrorCode, MissionGoal


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="coverage_search", description=__doc__.splitlines()[0])
    p.add_argument("instruction", nargs="?", default="", help="operator instruction ('' = the executive's default)")
    p.add_argument("--planner", default="", help="planner backend for this mission ('' = keep the planner's)")
    p.add_argument("--horizon", type=int, default=-1, help="cells per plan (0 = all; -1 = keep)")
    p.add_argument("--dr-budget", type=float, default=-1.0, help="DR budget fraction (negative = keep)")
    p.add_argument("--altitude", type=float, default=0.0, help="takeoff altitude, m (0 = the bridge's)")
    p.add_argument("--on-cancel", choices=("land", "rtl", "hold"), default="land")
    p.add_argument("--timeout", type=float, default=0.0, help="mission timeout, s (0 = the executive's)")
    p.add_argument("--namespace", default=DEFAULT_NAMESPACE, help="the drone's namespace")
    p.add_argument("--server-wait", type=float, default=10.0, help="wait this long for the action server")
    return p


def _spin_until(future, executor, timeout_s: float = float("inf")) -> bool:
    deadline = time.monotonic() + timeout_s
    while not future.done() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.1)
    return future.done()


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(rclpy.utilities.remove_ros_args(argv if argv is not None else sys.argv)[1:])
    try:  # the executive checks the same; a bad value here never reaches the graph
        MissionGoal.checked(args.instruction, args.planner, args.horizon, args.dr_budget, args.altitude,
                            args.on_cancel, args.timeout)
    except SkypilotError as exc:
        print(f"coverage_search: error: {exc}", file=sys.stderr)
        return 2
    goal = CoverageSearch.Goal(instruction=args.instruction, planner=args.planner, horizon=args.horizon,
                               dr_budget=args.dr_budget, altitude_m=args.altitude, on_cancel=args.on_cancel,
                               timeout_s=args.timeout)
    rclpy.init()
    node = rclpy.create_node("coverage_search_client", namespace=args.namespace)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    last = [0.0]

    def on_feedback(msg) -> None:
        f = msg.feedback
        if time.monotonic() - last[0] >= 1.0:
            last[0] = time.monotonic()
            print(f"{f.state:<10} CR {f.coverage_rate:6.1%}  DR {f.duplicate_rate:5.1%}  "
                  f"{f.cells_covered} covered, {f.cells_remaining} left  plan {f.plan_id}  {f.vehicle_mode}", flush=True)

    client: ActionClient | None = None
    try:
        client = ActionClient(node, CoverageSearch, "coverage_search")
        if not client.wait_for_server(timeout_sec=args.server_wait):
            print(f"coverage_search: error: no action server {node.get_namespace()}/coverage_search", file=sys.stderr)
            return 1
        # The server is discovered before its replies can reach this new node (a DDS matching
        # race: a request sent at once can go unanswered), so let discovery settle first.
        _spin_until(Future(), executor, 1.0)
        sent = client.send_goal_async(goal, feedback_callback=on_feedback)
        if not _spin_until(sent, executor, args.server_wait):
            print(f"coverage_search: error: the goal got no answer within {args.server_wait:g} s", file=sys.stderr)
            return 1
        handle = sent.result()
        if not handle.accepted:
            print("coverage_search: goal rejected (a mission is active: cancel it first)", file=sys.stderr)
            return 1
        result_future = handle.get_result_async()
        try:
            _spin_until(result_future, executor)
        except KeyboardInterrupt:  # cancel, then wait for what the cancel did
            print(f"canceling (then {args.on_cancel}) ...", flush=True)
            _spin_until(handle.cancel_goal_async(), executor)
            _spin_until(result_future, executor)
        r = result_future.result().result
        code = ErrorCode(r.error_code).name if r.error_code in ErrorCode._value2member_map_ else str(r.error_code)
        print(f"{code}{': ' + r.error_msg if r.error_msg else ''}  CR {r.coverage_rate:.2%} of {r.cells_required} "
              f"cells, DR {r.duplicate_rate:.2%}, {max(0, len(r.flown_path) - 1)} moves, vehicle {r.vehicle_mode}")
        return 0 if r.error_code == CoverageSearch.Result.NONE else 1
    finally:
        if client is not None:
            client.destroy()
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    sys.exit(main())
