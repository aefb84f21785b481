"""How far a replay may drift from the recording before it counts as a regression."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from skypilot.errors import RefusedInputError


@dataclass(frozen=True)
class Tolerances:
    """Defaults fit a replay of the same code (differences come from message order and float
    noise); every figure can be overridden (``--tolerance NAME=VALUE``)."""

    pose_position_p95_m: float = 0.05      # paired poses: 95th percentile of the position difference
    pose_sigma_p95_rel: float = 0.5        # paired poses: |sigma_replayed / sigma_recorded - 1|, p95
    pose_matched_min: float = 0.95         # share of recorded poses with a replayed pose of the same stamp
    coverage_cells: int = 0                # final coverage map: cells covered in one and not the other
    trajectory_cells: int = 0              # final coverage map: |difference| of the cells flown
    plan_cr_drop: float = 0.005            # paired plans, mean: CR (recorded - replayed)
    plan_dr_rise: float = 0.01             # paired plans, mean: DR (replayed - recorded)
    plan_e_drop: float = 0.01              # paired plans, mean: compliance E (recorded - replayed)
    plan_length_rise_rel: float = 0.02     # paired plans, mean: (length replayed / recorded) - 1
    plan_paired_min: float = 0.8           # share of recorded plans the replay answers from the same cell, within 2 s
    plan_invalid: int = 0                  # replayed plans that fail the validator
    count_rel: float = 0.1                 # messages per topic: |replayed - recorded| / recorded ...
    count_abs: int = 2                     # ... or at most this many, whichever is larger
    diagnostics_errors: int = 0            # ERROR statuses of the replayed nodes beyond the recording's
    latency_factor: float = 3.0            # timings: replayed p95 <= recorded p95 x factor + slack
    latency_slack_s: float = 0.05

    @classmethod
    def from_overrides(cls, items: list[str] | dict[str, Any] | None) -> Tolerances:
        """``["plan_dr_rise=0.02", ...]`` (or a dict) over the defaults; a bad name or value is
        a RefusedInputError naming it."""
        pairs = dict(_split(i) for i in items) if isinstance(items, list) else dict(items or {})
        known = {f.name: f.type for f in fields(cls)}
        values: dict[str, Any] = {}
        for name, raw in pairs.items():
            if name not in known:
                raise RefusedInputError(f"unknown tolerance {name!r}; choose one of {', '.join(known)}")
            try:
                value = int(raw) if known[name] == "int" else float(raw)
            except (TypeError, ValueError):
                raise RefusedInputError(f"tolerance {name} must be a number, got {raw!r}") from None
            if not math.isfinite(value) or value < 0:
                raise RefusedInputError(f"tolerance {name} must be finite and >= 0, got {raw!r}")
            values[name] = value
        return replace(cls(), **values)

    def as_dict(self) -> dict[str, float | int]:
        return asdict(self)


def _split(item: str) -> tuple[str, str]:
    name, sep, value = item.partition("=")
    if not sep:
        raise RefusedInputError(f"tolerance must be NAME=VALUE, got {item!r}")
    return name.strip(), value.strip()
