"""The bench studies: the measurements behind docs/results.md that are not Table I, each a
``skypilot bench <study>`` verb (arguments: ``skypilot.commands.bench_studies``).

Each module has ``run_cli(args) -> exit code``; ``args.provenance`` (command, date, commit,
machine load) goes into every JSON a study writes, so a result names what reproduces it. Parts
that run nodes over DDS live in ``skypilot_bringup.bench_nodes`` (the core never imports rclpy).
"""

from __future__ import annotations

import importlib
from typing import Any

from skypilot.errors import UnavailableError


def ros_studies() -> Any:
    """``skypilot_bringup.bench_nodes``, imported by name when a study runs nodes."""
    try:
        return importlib.import_module("skypilot_bringup.bench_nodes")
    except ModuleNotFoundError as exc:
        raise UnavailableError(f"this study runs nodes: it needs rclpy and the built workspace ({exc.name} not found; "
                               "`. scripts/env.sh` first)") from None
