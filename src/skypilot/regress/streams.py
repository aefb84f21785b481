"""What a bag's output topics say, as plain data: poses, coverage maps, plans, diagnostics.

Decoded with rosbags (no rclpy), so a recorded bag and a replayed one read the same way, and
``skypilot bag compare`` needs no ROS at all.
"""

from __future__ import annotations

import math
import struct
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from skypilot.bags import BagError, read_bag, read_bag_config, skypilot_typestore
from skypilot.errors import RefusedInputError
from skypilot.grid import Cell, GridMap

POSE_TOPIC = "/skypilot/pose"  # the default drone's names (namespace skypilot); GraphTopics for others
COVERAGE_TOPIC = "/skypilot/coverage_map"
PLAN_TOPIC = "/skypilot/path_plan"
SPEC_TOPIC = "/skypilot/mission_spec"
DIAGNOSTICS_TOPIC = "/diagnostics"
DIAGNOSTIC_ERROR = 2  # diagnostic_msgs/DiagnosticStatus.ERROR
# A replayed bag's stored configuration keeps here, per output topic, each message's wall-clock
# output time (its input's bag time + how long the nodes took): the latency figures. The
# messages themselves are stamped deterministically (skypilot_bringup.regress_runner), so two
# replays of one bag write the same bag but for this.
OUTPUT_TIMES_KEY = "replay_output_times_ns"


@dataclass(frozen=True)
class GraphTopics:
    """The output topics a comparison decodes, for the drone under ``namespace``."""

    namespace: str = "skypilot"

    def __post_init__(self) -> None:
        ns = self.namespace.strip("/")
        if not ns or any(not part or not (part[0].isalpha() or part[0] == "_")
                         or not all(ch.isalnum() or ch == "_" for ch in part) for part in ns.split("/")):
            raise RefusedInputError(f"namespace must name a drone (e.g. skypilot, uav2: letters, digits, _), got {self.namespace!r}")
        object.__setattr__(self, "namespace", ns)

    def _t(self, name: str) -> str:
        return f"/{self.namespace}/{name}"

    @property
    def pose(self) -> str:
        return self._t("pose")

    @property
    def scan(self) -> str:
        return self._t("scan")

    @property
    def coverage(self) -> str:
        return self._t("coverage_map")

    @property
    def plan(self) -> str:
        return self._t("path_plan")

    @property
    def spec(self) -> str:
        return self._t("mission_spec")

    @property
    def diagnostics(self) -> str:
        return DIAGNOSTICS_TOPIC  # global: every drone's nodes report there


@dataclass(frozen=True)
class PoseSample:
    stamp_ns: int          # header stamp: the scan's stamp, so a replay pairs exactly
    bag_ns: int            # when it was received (recorded) / produced (replayed)
    x: float
    y: float
    cov_xx: float
    cov_xy: float
    cov_yy: float

    @property
    def sigma_m(self) -> float:
        """sqrt of the position variance's trace: one number for the fix's uncertainty."""
        return math.sqrt(max(self.cov_xx + self.cov_yy, 0.0))


@dataclass(frozen=True)
class CoverageSample:
    bag_ns: int
    width: int
    height: int
    resolution: float
    origin: tuple[float, float]
    obstacles: np.ndarray  # (height, width) bool
    visits: np.ndarray     # (height, width) int
    trajectory_length: int
    current: Cell | None

    def grid(self) -> GridMap:
        return GridMap(self.obstacles.copy(), self.resolution, self.origin)


@dataclass(frozen=True)
class PlanSample:
    bag_ns: int
    plan_id: int
    start: Cell
    cells: tuple[Cell, ...]
    backend: str
    compliance: float
    latency_s: float
    spec_json: str


@dataclass
class Streams:
    """Everything a comparison reads from one bag (topics not listed here count messages only)."""

    counts: dict[str, int] = field(default_factory=dict)
    types: dict[str, str] = field(default_factory=dict)
    poses: list[PoseSample] = field(default_factory=list)
    coverage: list[CoverageSample] = field(default_factory=list)
    plans: list[PlanSample] = field(default_factory=list)
    specs: list[str] = field(default_factory=list)
    diagnostic_errors: Counter = field(default_factory=Counter)  # status name -> ERROR statuses
    diagnostic_names: set[str] = field(default_factory=set)
    names: GraphTopics = field(default_factory=GraphTopics)  # which drone's topics these are
    # per pose, seconds from its scan's stamp to its output (a replay: wall-clock output time)
    pose_latencies_s: list[float] = field(default_factory=list)
    scan_stamps: set[int] = field(default_factory=set)  # header stamps of the scans (a pose carries its scan's)

    def coverage_at(self, bag_ns: int) -> CoverageSample | None:
        """The coverage map in force at ``bag_ns`` (the latest one received by then)."""
        best = None
        for c in self.coverage:
            if c.bag_ns > bag_ns:
                break
            best = c
        return best


def _pose(m, msg) -> PoseSample:
    cov = msg.pose.covariance
    stamp = int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)
    p = msg.pose.pose.position
    return PoseSample(stamp, m.timestamp_ns, float(p.x), float(p.y), float(cov[0]), float(cov[1]), float(cov[7]))


def _coverage(m, msg) -> CoverageSample:
    w, h = int(msg.width), int(msg.height)
    obstacles = np.asarray(msg.obstacles, dtype=bool)
    visits = np.asarray(msg.visit_counts, dtype=np.int64)
    if obstacles.size != w * h or visits.size != w * h:
        raise BagError(f"{m.topic}: a coverage map of {w} x {h} carries {obstacles.size} obstacle and "
                       f"{visits.size} visit cells")
    o = msg.origin.position
    return CoverageSample(m.timestamp_ns, w, h, float(msg.resolution), (float(o.x), float(o.y)),
                          obstacles.reshape(h, w), visits.reshape(h, w), int(msg.trajectory_length),
                          (int(msg.current_cell.x), int(msg.current_cell.y)) if msg.has_current_cell else None)


def _plan(m, msg) -> PlanSample:
    return PlanSample(m.timestamp_ns, int(msg.plan_id), (int(msg.start.x), int(msg.start.y)),
                      tuple((int(c.x), int(c.y)) for c in msg.cells), str(msg.backend),
                      float(msg.compliance), float(msg.planning_latency_s), str(msg.mission_spec_json))


def _header_stamp(m) -> int | None:
    """A stamped message's header stamp, read from its CDR (the Header comes first)."""
    if len(m.raw) < 12:
        return None
    sec, nsec = struct.unpack_from("<iI" if m.raw[1] == 1 else ">iI", m.raw, 4)
    return int(sec) * 1_000_000_000 + int(nsec)


def load_streams(bag: str | Path, topics: Iterable[str] | None = None, namespace: str = "skypilot") -> Streams:
    """Read ``topics`` (all when None) of ``bag``; the known output topics of the drone under
    ``namespace`` are decoded."""
    store = skypilot_typestore()
    names = GraphTopics(namespace)
    streams = Streams(names=names)
    decoded = (names.pose, names.coverage, names.plan, names.spec, names.diagnostics)
    for m in read_bag(bag, topics):
        streams.counts[m.topic] = streams.counts.get(m.topic, 0) + 1
        streams.types.setdefault(m.topic, m.msgtype)
        if m.topic == names.scan and (stamp := _header_stamp(m)) is not None:
            streams.scan_stamps.add(stamp)
        if m.topic not in decoded:
            continue
        try:
            msg = m.decode(store)
        except KeyError:  # a type we do not know: counted, not decoded
            continue
        except Exception:  # noqa: BLE001 - rosbags' deserializer errors: a corrupt message
            raise BagError(f"{bag}: a {m.msgtype} message on {m.topic} (log time {m.timestamp_ns} ns) does not "
                           "decode: its bytes are corrupt") from None
        if m.topic == names.pose:
            streams.poses.append(_pose(m, msg))
        elif m.topic == names.coverage:
            streams.coverage.append(_coverage(m, msg))
        elif m.topic == names.plan:
            streams.plans.append(_plan(m, msg))
        elif m.topic == names.spec:
            streams.specs.append(str(msg.data))
        else:
            for status in msg.status:
                streams.diagnostic_names.add(str(status.name))
                if int(status.level) >= DIAGNOSTIC_ERROR:
                    streams.diagnostic_errors[str(status.name)] += 1
    streams.pose_latencies_s = _pose_latencies(bag, streams)
    return streams


def _pose_latencies(bag: str | Path, streams: Streams) -> list[float]:
    """Scan stamp to output, per pose: the bag's receive time in a recording; in a replay the
    wall-clock output time it stored beside its deterministic stamps."""
    stored = ((read_bag_config(bag) or {}).get(OUTPUT_TIMES_KEY) or {}).get(streams.names.pose)
    if isinstance(stored, list) and len(stored) == len(streams.poses):
        return [(int(t) - p.stamp_ns) * 1e-9 for t, p in zip(stored, streams.poses)]
    return [(p.bag_ns - p.stamp_ns) * 1e-9 for p in streams.poses]
