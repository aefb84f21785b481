"""Instruction compliance E over the whole fleet: the instruction holds for every drone together.

The drones' flown points are merged into one trajectory in time order (each point at the time
the drone reaches it, holds included), and ``skypilot.compliance.compliance`` reads that: a
cover or focus region counts as done with whoever covered it, skip and avoid hold for every
drone (one drone entering an avoid cell makes E 0), and an order ("A, then B") holds when A is
done before B across the fleet. Two terms are read per drone, since merging interleaves the
drones: a rapid region's passes (each drone's own runs through it, summed), and the start / end
/ return-home terms (the mean over the drones).
"""

from __future__ import annotations

from dataclasses import replace

from skypilot.compliance import ComplianceReport, DirectiveScore, cell_of, compliance, rapid_passes
from skypilot.fleet.planner import FleetPlan
from skypilot.fleet.schedule import point_times
from skypilot.grid import Cell
from skypilot.mission import DirectiveKind, MissionSpec

Point = tuple[float, float]


def merged_trajectory(plan: FleetPlan) -> list[Point]:
    """Every drone's points in the order the fleet flies them (ties: by drone)."""
    res = plan.task.grid.resolution
    timed = []
    for i, w in enumerate(plan.walks):
        for k, (t, p) in enumerate(zip(point_times(w, plan.schedule.holds[i], res), w.points)):
            timed.append((t, i, k, p))
    timed.sort()
    return [p for _, _, _, p in timed]


def fleet_compliance(spec: MissionSpec, plan: FleetPlan) -> ComplianceReport:
    """E(s, I) of the fleet's union of paths (see the module docstring)."""
    merged = compliance(spec, merged_trajectory(plan), plan.task.grid.obstacles)
    per_drone = [[cell_of(p) for p in w.points] for w in plan.walks]
    kinds = spec.effective_kinds()
    scores: list[DirectiveScore] = []
    for s in merged.directives:
        d = spec.directives[s.index]
        if d.kind is DirectiveKind.RAPID:
            D = frozenset(c for c in d.cells if kinds[c] is d.kind and not plan.task.grid.obstacles[c[1], c[0]])
            if D:
                ideal, actual = _rapid_passes(per_drone, D)
                score = 1.0 if actual == 0 else min(1.0, ideal / actual)
                s = replace(s, score=score, detail="not entered" if actual == 0 else f"{actual} cells flown where {ideal} would do")
        scores.append(s)
    ends = [compliance(spec, w.points, plan.task.grid.obstacles) for w in plan.walks]
    start, end, home = (_mean([getattr(r, k) for r in ends]) for k in ("start", "end", "home"))
    terms = [s.score for s in scores if s.kind is not DirectiveKind.AVOID]
    terms += [t for t in (merged.order, start, end, home) if t is not None]
    overall = 0.0 if merged.violations else (sum(terms) / len(terms) if terms else 1.0)
    return ComplianceReport(overall, tuple(scores), merged.order, start, end, home, merged.violations)


def _rapid_passes(per_drone: list[list[Cell]], D: frozenset[Cell]) -> tuple[int, int]:
    """(fewest cells, cells flown) summed over every drone's passes through ``D``."""
    pairs = [rapid_passes(cells, D) for cells in per_drone]
    return sum(i for i, _ in pairs), sum(a for _, a in pairs)


def _mean(values: list[float | None]) -> float | None:
    xs = [v for v in values if v is not None]
    return sum(xs) / len(xs) if xs else None
