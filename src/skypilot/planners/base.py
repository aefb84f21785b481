"""The Plan a planner returns and the Planner protocol every backend implements."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from skypilot.coverage import CoverageState
from skypilot.grid import Cell, GridMap


@dataclass
class Plan:
    """A planned path P_t. ``cells`` does NOT include the start: ``cells[0]`` is the next
    waypoint g_t (adjacent to the start). Empty ``cells`` means "stop here" (nothing left, or
    every continuation lowers the score). Predicted rates are for the whole mission (coverage so
    far plus this plan) as fractions in [0, 1]."""

    cells: list[Cell]
    planner: str
    latency_s: float
    predicted_coverage_rate: float
    predicted_duplicate_rate: float
    score: float
    explanation: str
    start: Cell | None = None
    extras: dict[str, Any] = field(default_factory=dict)  # planner-specific numbers (bounds, ...)

    @property
    def next_waypoint(self) -> Cell | None:
        return self.cells[0] if self.cells else None

    def as_dict(self) -> dict[str, Any]:
        return {
            "planner": self.planner,
            "start": list(self.start) if self.start is not None else None,
            "cells": [list(c) for c in self.cells],
            "latency_s": self.latency_s,
            "predicted_coverage_rate": self.predicted_coverage_rate,
            "predicted_duplicate_rate": self.predicted_duplicate_rate,
            "score": self.score,
            "explanation": self.explanation,
            **({"extras": self.extras} if self.extras else {}),
        }


@runtime_checkable
class Planner(Protocol):
    name: str

    def plan(
        self,
        grid: GridMap,
        coverage: CoverageState | None,
        start: Cell,
        spec: Any = None,
        horizon: int | None = None,
        no_fly: frozenset[Cell] = frozenset(),
    ) -> Plan: ...
