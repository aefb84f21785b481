"""Compare two bags' outputs by topic: poses, coverage maps, plans, counts, timings.

Each figure is a ``Finding`` (topic, figure, recorded, replayed, tolerance, ok); a regression
is a finding that is not ok. Timing findings are marked: they are wall-clock measurements and
the only part of a report that differs between two runs of the same bag and code.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field

import numpy as np

from skypilot.coverage import CoverageState, evaluate_trajectory, validate_plan
from skypilot.errors import RefusedInputError, SkypilotError
from skypilot.mission import MissionSpec
from skypilot.regress.streams import (
    CoverageSample,
    GraphTopics,
    PlanSample,
    PoseSample,
    Streams,
)
from skypilot.regress.tolerances import Tolerances

# Paired poses in "time" mode (two flights): the nearest pose within this many ns of the same
# time since the first pose.
TIME_PAIRING_NS = 25_000_000


@dataclass(frozen=True)
class Finding:
    topic: str
    figure: str
    recorded: float | str
    replayed: float | str
    tolerance: str          # how the figure is judged, e.g. "<= 0.05 m"
    ok: bool
    timing: bool = False    # wall-clock figure: not reproducible run to run

    def line(self) -> str:
        return (f"{self.topic} {self.figure}: recorded {_fmt(self.recorded)}, replayed {_fmt(self.replayed)} "
                f"(tolerance {self.tolerance})")


@dataclass
class Comparison:
    findings: list[Finding] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)  # what could not be compared, and why
    bag_findings: list[str] = field(default_factory=list)  # what the bag itself says (skypilot.bags.health)

    @property
    def regressions(self) -> list[Finding]:
        return [f for f in self.findings if not f.ok]

    @property
    def passed(self) -> bool:
        return not self.regressions

    def as_dict(self, timings: bool = True) -> dict:
        kept = [f for f in self.findings if timings or not f.timing]
        return {"verdict": "pass" if self.passed else "fail",
                "regressions": [f.line() for f in self.regressions if timings or not f.timing],
                "findings": [asdict(f) for f in kept], "notes": list(self.notes),
                "bag_findings": list(self.bag_findings)}


def _fmt(v: float | str) -> str:
    return v if isinstance(v, str) else f"{v:.4g}"


def _r(v: float) -> float:
    """Rounded for the report: float noise below this never changes a verdict or a digest."""
    return float(round(float(v), 6))


def compare_streams(recorded: Streams, replayed: Streams, tol: Tolerances | None = None,
                    topics: Iterable[str] | None = None, pose_pairing: str = "stamp") -> Comparison:
    """Compare ``topics`` (default: every topic the recording has) of the two streams.
    ``pose_pairing``: "stamp" (a replay: the same scan gives the same stamp) or "time" (two
    flights: the same time since the first pose)."""
    tol = tol or Tolerances()
    t = recorded.names  # the drone's topics (both streams were read under the same namespace)
    wanted = sorted(set(topics) if topics is not None else set(recorded.counts))
    out = Comparison()
    for topic in wanted:
        if topic not in recorded.counts:
            out.notes.append(f"{topic}: no messages in the recording; nothing to compare")
            continue
        if topic == t.pose and pose_pairing == "stamp":
            out.findings += _pose_count(recorded, replayed, tol)
        elif topic != t.diagnostics:  # diagnostics also come from nodes that were not replayed
            out.findings.append(_count(topic, recorded.counts[topic], replayed.counts.get(topic, 0), tol))
    if t.pose in wanted and recorded.poses:
        out.findings += _poses(_replayable(recorded) if pose_pairing == "stamp" else recorded.poses,
                               replayed.poses, tol, pose_pairing, t)
    if t.coverage in wanted and recorded.coverage:
        out.findings += _coverage(recorded.coverage[-1], replayed.coverage[-1] if replayed.coverage else None, tol, t)
    if t.plan in wanted and recorded.plans:
        findings, notes = _plans(recorded, replayed, tol, pose_pairing)
        out.findings += findings
        out.notes += notes
    if t.spec in wanted and recorded.specs:
        same = bool(replayed.specs) and _canonical(replayed.specs[-1]) == _canonical(recorded.specs[-1])
        out.findings.append(Finding(t.spec, "mission spec", "recorded", "same" if same else "differs",
                                    "identical JSON", same))
    if t.diagnostics in wanted and replayed.diagnostic_names:
        names = sorted(replayed.diagnostic_names)  # only the nodes that ran in both
        rec = sum(recorded.diagnostic_errors[n] for n in names)
        rep = sum(replayed.diagnostic_errors[n] for n in names)
        out.findings.append(Finding(t.diagnostics, "ERROR statuses", rec, rep,
                                    f"<= recorded + {tol.diagnostics_errors}", rep <= rec + tol.diagnostics_errors))
    out.findings += _timings(recorded, replayed, tol, wanted)
    return out


# Words said back for the operator (``said``) are derived from the spec and their wording may
# change between versions: the spec is compared, not its phrasing (bags recorded before it held none).
PRESENTATION_KEYS = frozenset({"said"})


def _canonical(text: str) -> str:
    try:
        doc = json.loads(text)
    except ValueError:
        return text
    if isinstance(doc, dict):
        doc = {k: v for k, v in doc.items() if k not in PRESENTATION_KEYS}
    return json.dumps(doc, sort_keys=True)


def _count(topic: str, rec: int, rep: int, tol: Tolerances) -> Finding:
    allowed = max(tol.count_abs, int(tol.count_rel * rec))
    return Finding(topic, "messages", rec, rep, f"abs(difference) <= {allowed}", abs(rep - rec) <= allowed)


def _pose_count(recorded: Streams, replayed: Streams, tol: Tolerances) -> list[Finding]:
    """Poses are paired with the recorded scans by stamp. A scan the live run did not fix (no
    recorded pose of its stamp) that the replay fixed is not a regression: it is counted apart
    (a separate finding, never failing), and the pose count is judged without those."""
    topic = recorded.names.pose
    fixed_live = {p.stamp_ns for p in recorded.poses}
    extra = {p.stamp_ns for p in replayed.poses
             if p.stamp_ns in recorded.scan_stamps and p.stamp_ns not in fixed_live}
    unreplayable = len(recorded.poses) - len(_replayable(recorded))
    rec = recorded.counts.get(topic, 0) - unreplayable
    rep = replayed.counts.get(topic, 0) - sum(1 for p in replayed.poses if p.stamp_ns in extra)
    found = [_count(topic, rec, rep, tol)]
    if recorded.scan_stamps:
        found.append(Finding(topic, "scans fixed in the replay only (not by the live run)", 0, len(extra),
                             "reported, not judged", True))
        found.append(Finding(topic, "recorded poses whose scan is not in the bag (not replayable)", 0, unreplayable,
                             "reported, not judged", True))
    return found


def _replayable(recorded: Streams) -> list[PoseSample]:
    """The recorded poses a replay can give again: those whose scan is in the bag. A recorder
    that matched the localizer's publisher before the radar's keeps the first fixes without
    their scans; those are counted apart, not judged. A bag with no scans keeps them all."""
    if not recorded.scan_stamps:
        return recorded.poses
    return [p for p in recorded.poses if p.stamp_ns in recorded.scan_stamps]


def _pair_poses(rec: list[PoseSample], rep: list[PoseSample], mode: str) -> list[tuple[PoseSample, PoseSample]]:
    if mode == "stamp":
        by_stamp = {p.stamp_ns: p for p in rep}
        return [(p, by_stamp[p.stamp_ns]) for p in rec if p.stamp_ns in by_stamp]
    if mode != "time":
        raise RefusedInputError(f"pose_pairing must be stamp or time, got {mode!r}")
    if not rep:
        return []
    t_rep = np.array([p.stamp_ns - rep[0].stamp_ns for p in rep])
    pairs = []
    for p in rec:
        t = p.stamp_ns - rec[0].stamp_ns
        i = int(np.argmin(np.abs(t_rep - t)))
        if abs(int(t_rep[i]) - t) <= TIME_PAIRING_NS:
            pairs.append((p, rep[i]))
    return pairs


def _poses(rec: list[PoseSample], rep: list[PoseSample], tol: Tolerances, mode: str,
           t: GraphTopics) -> list[Finding]:
    pairs = _pair_poses(rec, rep, mode)
    matched = len(pairs) / len(rec)
    found = [Finding(t.pose, "paired poses", 1.0, _r(matched), f">= {tol.pose_matched_min}",
                     matched >= tol.pose_matched_min)]
    if not pairs:
        return found
    d = np.array([np.hypot(a.x - b.x, a.y - b.y) for a, b in pairs])
    rel = np.array([abs(b.sigma_m / a.sigma_m - 1.0) if a.sigma_m > 0 else (0.0 if b.sigma_m == 0 else np.inf)
                    for a, b in pairs])
    p95 = float(np.percentile(d, 95))
    s95 = float(np.percentile(rel, 95))
    found.append(Finding(t.pose, "position difference p95 (m)", 0.0, _r(p95),
                         f"<= {tol.pose_position_p95_m} m", p95 <= tol.pose_position_p95_m))
    found.append(Finding(t.pose, "covariance sigma difference p95 (relative)", 0.0, _r(s95),
                         f"<= {tol.pose_sigma_p95_rel}", s95 <= tol.pose_sigma_p95_rel))
    return found


def _coverage(rec: CoverageSample, rep: CoverageSample | None, tol: Tolerances, t: GraphTopics) -> list[Finding]:
    topic = t.coverage
    if rep is None:
        return [Finding(topic, "final coverage map", "present", "missing", "a map", False)]
    if rep.obstacles.shape != rec.obstacles.shape or not np.array_equal(rep.obstacles, rec.obstacles):
        return [Finding(topic, "map", f"{rec.width} x {rec.height}", f"{rep.width} x {rep.height}",
                        "the same field", False)]
    differ = int(np.sum((rec.visits > 0) != (rep.visits > 0)))
    grid = rec.grid()
    cr = lambda s: float(np.sum((s.visits > 0) & ~s.obstacles)) / max(grid.free_count, 1)  # noqa: E731
    return [
        Finding(topic, "cells covered in one map only", 0, differ, f"<= {tol.coverage_cells}",
                differ <= tol.coverage_cells),
        Finding(topic, "cells flown", rec.trajectory_length, rep.trajectory_length,
                f"abs(difference) <= {tol.trajectory_cells}",
                abs(rec.trajectory_length - rep.trajectory_length) <= tol.trajectory_cells),
        Finding(topic, "CR of the final map", _r(cr(rec)), _r(cr(rep)), "= (with the cells above)",
                differ <= tol.coverage_cells),
    ]


@dataclass(frozen=True)
class _Scored:
    start: tuple[int, int]
    bag_ns: int
    cr: float
    dr: float
    e: float
    length: int
    problems: tuple[str, ...]


def _no_fly(spec_json: str) -> frozenset[tuple[int, int]]:
    """The cells the plan's mission spec avoids (a spec that does not parse adds none: the
    validator then checks obstacles and bounds only)."""
    if not spec_json:
        return frozenset()
    try:
        return MissionSpec.from_json(spec_json).avoid_cells()
    except (ValueError, SkypilotError):
        return frozenset()


def _score(streams: Streams, plan: PlanSample) -> _Scored | None:
    """CR, DR after flying the plan from the coverage in force when it was made (``streams``'
    coverage maps); E as the planner reported it; validator problems."""
    cov = streams.coverage_at(plan.bag_ns)
    if cov is None:
        return None
    grid = cov.grid()
    state = CoverageState(cov.visits.astype(np.int32).copy())
    m = evaluate_trajectory(grid, [plan.start, *plan.cells], state)
    problems = tuple(validate_plan(grid, plan.start, plan.cells, _no_fly(plan.spec_json)))
    return _Scored(plan.start, plan.bag_ns, m.coverage_rate, m.duplicate_rate, plan.compliance,
                   len(plan.cells), problems)


# A replayed plan answers a recorded one when it starts from the same cell within this long of
# it (the same arrival in a cell, seen by two executors that schedule callbacks differently).
PLAN_PAIRING_NS = 2_000_000_000


def _pair_plans(rec: list[_Scored], rep: list[_Scored], mode: str) -> list[tuple[_Scored, _Scored]]:
    """Each recorded plan with the nearest-in-time unused replayed plan from the same start.
    Times: the bag's own in a replay ("stamp"); since the first plan for two flights ("time")."""
    free = list(rep)
    shift = rep[0].bag_ns - rec[0].bag_ns if mode == "time" and rec and rep else 0
    pairs = []
    for a in rec:
        t = a.bag_ns + shift
        same = [b for b in free if b.start == a.start and abs(b.bag_ns - t) <= PLAN_PAIRING_NS]
        if same:
            b = min(same, key=lambda b: abs(b.bag_ns - t))
            free.remove(b)
            pairs.append((a, b))
    return pairs


def _plans(recorded: Streams, replayed: Streams, tol: Tolerances, mode: str) -> tuple[list[Finding], list[str]]:
    topic = recorded.names.plan
    rec = [s for p in recorded.plans if (s := _score(recorded, p)) is not None]
    # A planner replayed alone took the recorded coverage maps as input: score against those.
    source = replayed if replayed.coverage else recorded
    rep = [s for p in replayed.plans if (s := _score(source, p)) is not None]
    notes = []
    if len(rec) < len(recorded.plans):
        notes.append(f"{topic}: {len(recorded.plans) - len(rec)} recorded plans came before any coverage map")
    invalid = [s for s in rep if s.problems]
    found = [Finding(topic, "invalid plans", sum(1 for s in rec if s.problems), len(invalid),
                     f"<= {tol.plan_invalid}", len(invalid) <= tol.plan_invalid)]
    notes += [f"{topic}: replayed plan from {s.start} invalid: {s.problems[0]}" for s in invalid[:3]]
    pairs = _pair_plans(rec, rep, mode)
    if not rec:
        return found, notes
    share = len(pairs) / len(rec)
    found.append(Finding(topic, "plans answered from the same cell (within 2 s)", 1.0, _r(share),
                         f">= {tol.plan_paired_min}", share >= tol.plan_paired_min))
    if not pairs:
        return found, notes
    mean = lambda f: float(np.mean([f(a, b) for a, b in pairs]))  # noqa: E731
    cr_drop = mean(lambda a, b: a.cr - b.cr)
    dr_rise = mean(lambda a, b: b.dr - a.dr)
    e_drop = mean(lambda a, b: a.e - b.e)
    len_rise = mean(lambda a, b: b.length / a.length - 1.0 if a.length else float(b.length > 0))
    avg = lambda f, side: _r(np.mean([f(p[side]) for p in pairs]))  # noqa: E731
    found += [
        Finding(topic, "CR (mean over paired plans)", avg(lambda s: s.cr, 0), avg(lambda s: s.cr, 1),
                f"drop <= {tol.plan_cr_drop}", cr_drop <= tol.plan_cr_drop),
        Finding(topic, "DR (mean over paired plans)", avg(lambda s: s.dr, 0), avg(lambda s: s.dr, 1),
                f"rise <= {tol.plan_dr_rise}", dr_rise <= tol.plan_dr_rise),
        Finding(topic, "E (mean over paired plans)", avg(lambda s: s.e, 0), avg(lambda s: s.e, 1),
                f"drop <= {tol.plan_e_drop}", e_drop <= tol.plan_e_drop),
        Finding(topic, "length in cells (mean over paired plans)", avg(lambda s: s.length, 0),
                avg(lambda s: s.length, 1), f"rise <= {tol.plan_length_rise_rel:.0%}",
                len_rise <= tol.plan_length_rise_rel),
    ]
    return found, notes


def _p95(values: list[float]) -> float | None:
    return float(np.percentile(values, 95)) if values else None


def _timings(recorded: Streams, replayed: Streams, tol: Tolerances, wanted: list[str]) -> list[Finding]:
    found = []
    figures = []
    t = recorded.names
    if t.pose in wanted:
        figures.append((t.pose, "latency p95 (s), stamp to output", recorded.pose_latencies_s,
                        replayed.pose_latencies_s))
    if t.plan in wanted:
        figures.append((t.plan, "planning latency p95 (s)", [p.latency_s for p in recorded.plans],
                        [p.latency_s for p in replayed.plans]))
    for topic, figure, rec, rep in figures:
        a, b = _p95(rec), _p95(rep)
        if a is None or b is None:
            continue
        limit = a * tol.latency_factor + tol.latency_slack_s
        found.append(Finding(topic, figure, _r(a), _r(b), f"<= {limit:.3g} s", b <= limit, timing=True))
    return found
