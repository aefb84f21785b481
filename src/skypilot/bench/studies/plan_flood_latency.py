"""Plan-service latency of the planner node, quiet and under an instruction flood.

    skypilot bench plan-flood-latency [--calls 40] [--flood-hz 200] [--json OUT]

The planner and the coverage mapper (sample field) run over real Fast DDS
(``skypilot_bringup.bench_nodes.measure``). Prints median / p90 latency of both phases and the
ratio flood / quiet; exit 1 when the ratio is above 3 (the acceptance).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from skypilot.bench.studies import ros_studies

MAX_RATIO = 3.0


def run_cli(args: argparse.Namespace) -> int:
    """``skypilot bench plan-flood-latency``: one line of figures; ``--json`` them all."""
    r = ros_studies().measure(args.calls, args.flood_hz)
    print(f"plan service, {r['calls']} calls each: quiet median {1e3 * r['quiet_median_s']:.2f} ms "
          f"(p90 {1e3 * r['quiet_p90_s']:.2f}), under a {r['flood_hz']:g} Hz instruction flood median "
          f"{1e3 * r['flood_median_s']:.2f} ms (p90 {1e3 * r['flood_p90_s']:.2f}); ratio {r['ratio_median']:.2f} "
          f"({r['instructions_sent']} instructions sent, {r['instructions_refused']} refused)")
    if args.json:
        Path(args.json).write_text(json.dumps({**args.provenance, **r}, indent=1) + "\n")
    return 0 if r["ratio_median"] <= MAX_RATIO else 1
