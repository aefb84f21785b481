#!/usr/bin/env python
"""Plan-service latency of the planner node, quiet and under an instruction flood (issue 9).

    scripts/run.sh python bench/plan_flood_latency.py [--calls 40] [--flood-hz 200] [--json OUT]

The planner and the coverage mapper (sample field) spin in one executor thread, as in one node
process; a client in a second rclpy context (over real Fast DDS) calls /skypilot/plan ``calls``
times quiet, then again while a thread publishes alternating valid instructions (and some
gibberish) on /skypilot/instruction at ``flood_hz``. Prints median / p90 latency of both and
the ratio flood / quiet; the acceptance is a ratio of at most 3.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FLOOD = ("cover the whole field", "search quadrant II carefully", "zzzz qqqq", "cover the top half",
         "never enter the no-fly zone at (3, 5)")


def measure(calls: int = 40, flood_hz: float = 200.0, map_yaml: Path | None = None) -> dict:
    """Latencies (s) of ``calls`` plan requests quiet and under the flood, plus the ratio."""
    import rclpy
    from geometry_msgs.msg import PoseWithCovarianceStamped
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from skypilot.grid import load_map
    from skypilot_msgs.srv import PlanPath
    from skypilot_planner.coverage_mapper_node import CoverageMapperNode
    from skypilot_planner.planner_node import PlannerNode
    from std_msgs.msg import String

    from skypilot_common.qos import RELIABLE

    map_yaml = map_yaml or ROOT / "config" / "maps" / "sample_field.yaml"
    grid = load_map(map_yaml)
    server_ctx, client_ctx = rclpy.Context(), rclpy.Context()
    rclpy.init(context=server_ctx)
    rclpy.init(context=client_ctx)
    server = SingleThreadedExecutor(context=server_ctx)
    client_ex = SingleThreadedExecutor(context=client_ctx)
    mapper = CoverageMapperNode(context=server_ctx, parameter_overrides=[Parameter("map_yaml", value=str(map_yaml))])
    planner = PlannerNode(context=server_ctx, parameter_overrides=[Parameter("replan_on_cell_change", value=False)])
    for n in (mapper, planner):
        server.add_node(n)
    stop = threading.Event()
    spin = threading.Thread(target=lambda: [server.spin_once(timeout_sec=0.05) for _ in iter(stop.is_set, True)], daemon=True)
    spin.start()
    probe = rclpy.create_node("flood_probe", context=client_ctx)
    client_ex.add_node(probe)
    flooder = rclpy.create_node("flood_publisher", context=client_ctx)  # publishes only: never spun
    pose_pub = probe.create_publisher(PoseWithCovarianceStamped, "/skypilot/pose", RELIABLE)
    instr_pub = flooder.create_publisher(String, "/skypilot/instruction", RELIABLE)
    client = probe.create_client(PlanPath, "/skypilot/plan")
    sent = [0]
    try:
        start = grid.free_cells()[0]
        pose = PoseWithCovarianceStamped()
        pose.header.frame_id = "map"
        pose.pose.pose.position.x, pose.pose.pose.position.y = grid.cell_center(start)
        deadline = time.monotonic() + 20
        while planner.session.pose != start and time.monotonic() < deadline:
            pose_pub.publish(pose)
            client_ex.spin_once(timeout_sec=0.05)
        if planner.session.pose != start or not client.wait_for_service(timeout_sec=10):
            raise RuntimeError("planner never got the map and pose")

        def call() -> float:
            t0 = time.perf_counter()
            future = client.call_async(PlanPath.Request(horizon=0))
            client_ex.spin_until_future_complete(future, timeout_sec=30)
            if not future.done() or not future.result().success:
                raise RuntimeError(f"plan request failed: {future.result() and future.result().message}")
            return time.perf_counter() - t0

        for _ in range(3):
            call()  # warm: closures cached, DDS discovery done
        quiet = [call() for _ in range(calls)]

        def flood() -> None:
            period, k, t_next = 1.0 / flood_hz, 0, time.perf_counter()
            while not stop.is_set():
                instr_pub.publish(String(data=FLOOD[k % len(FLOOD)]))
                k += 1
                sent[0] = k
                t_next += period
                time.sleep(max(0.0, t_next - time.perf_counter()))

        flood_thread = threading.Thread(target=flood, daemon=True)
        flood_thread.start()
        time.sleep(0.5)  # the flood is in full swing before we measure
        flooded = [call() for _ in range(calls)]
        flood_s = time.perf_counter()
        refused = getattr(planner, "rejected", None) and planner.rejected.counts.get("instructions", 0)
        stop.set()
        flood_thread.join(timeout=5)
    finally:
        stop.set()
        spin.join(timeout=5)
        for n in (mapper, planner):
            server.remove_node(n)
            n.destroy_node()
        probe.destroy_node()
        flooder.destroy_node()
        server.shutdown()
        client_ex.shutdown()
        rclpy.shutdown(context=server_ctx)
        rclpy.shutdown(context=client_ctx)
    q, f = statistics.median(quiet), statistics.median(flooded)
    return {"calls": calls, "flood_hz": flood_hz, "instructions_sent": sent[0], "instructions_refused": refused,
            "quiet_median_s": q, "flood_median_s": f, "quiet_p90_s": _p90(quiet), "flood_p90_s": _p90(flooded),
            "ratio_median": f / q, "quiet_s": quiet, "flood_s": flooded, "_t": flood_s}


def _p90(xs: list[float]) -> float:
    return sorted(xs)[int(0.9 * (len(xs) - 1))]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=40)
    ap.add_argument("--flood-hz", type=float, default=200.0)
    ap.add_argument("--json", default=None, help="write the figures here")
    args = ap.parse_args(argv)
    r = measure(args.calls, args.flood_hz)
    r.pop("_t")
    print(f"plan service, {r['calls']} calls each: quiet median {1e3 * r['quiet_median_s']:.2f} ms "
          f"(p90 {1e3 * r['quiet_p90_s']:.2f}), under a {r['flood_hz']:g} Hz instruction flood median "
          f"{1e3 * r['flood_median_s']:.2f} ms (p90 {1e3 * r['flood_p90_s']:.2f}); ratio {r['ratio_median']:.2f} "
          f"({r['instructions_sent']} instructions sent, {r['instructions_refused']} refused)")
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1) + "\n")
    return 0 if r["ratio_median"] <= 3.0 else 1


if __name__ == "__main__":
    sys.exit(main())
