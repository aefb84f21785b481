"""What a bag's log times and sources say, before anything is replayed from it.

A replay trusts the bag: log times in order, one source per input. A bag that breaks that is
a bag finding, not a node regression, and is reported as such before any replay.
``check_bag`` reports, each with the topic, the bag time and the evidence:

* **out-of-order** log times: in the order the recorder wrote them, messages logged more than
  ``BACKSTEP_NS`` before one written earlier (the recorder's clock stepped back, or a window
  was rewritten);
* **gap**: a topic with a steady rate silent for more than ``GAP_FACTOR`` of its usual interval
  (and at least ``GAP_MIN_NS``);
* **clock jump**: the log time leaps against the header stamps of the same messages (log time
  minus stamp steps by more than ``JUMP_NS`` and stays there);
* **foreign publisher**: a topic one node publishes (scan, attitude, poses, coverage map,
  vehicle state, plan) with more than one source, by the evidence the bag holds: publishers the
  recorder saw (``custom_data["skypilot.publishers"]``), per-message publisher sequence numbers
  that step back (MCAP, written by ``bag_record`` / the mission recorder; where they are there
  they decide), else the same header stamp twice, header stamps that step back, positions
  that jump back and forth between two places;
* **damaged**: what ``bag_damage`` says (a truncated MCAP, an interrupted sqlite3 write).

Out-of-order log times and foreign publishers make a replay meaningless (``blocks_replay``);
the others are said and the replay goes on.
"""

from __future__ import annotations

import math
import struct
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from skypilot.bags.layout import PUBLISHERS_KEY, read_layout
from skypilot.bags.messages import BagMessage, skypilot_typestore
from skypilot.bags.reader import bag_damage, read_bag
from skypilot.errors import SkypilotError

BACKSTEP_NS = 100_000_000      # log times may step back this much (a recorder's threads race)
GAP_FACTOR = 10.0
GAP_MIN_NS = 1_000_000_000
JUMP_NS = 500_000_000
ZIGZAG_M = 2.0                 # one step of a pose stream longer than this, and back: two sources
STEPS_BACK_MIN = 3             # sequence numbers / stamps stepping back this often: more than one writer
SHARE_MIN = 0.05               # ... and on this share of the topic's messages
DUP_SHARE_MIN = 0.25           # header stamps twice on this share: two localizers fixing each scan give
                               # half; the demo's own simulator, starved on a loaded machine, stamps a
                               # scan like the one before (4 of 240 idle, 111 of 1 080 at load 10)
# A name inside the drone's namespace that exactly one node publishes.
SINGLE_SOURCE = ("scan", "attitude", "vehicle_pose", "pose", "coverage_map", "vehicle_state", "path_plan")
POSITION_TYPES = ("geometry_msgs/msg/PoseWithCovarianceStamped", "geometry_msgs/msg/PoseStamped")
BLOCKING = ("out-of-order", "foreign publisher")


@dataclass(frozen=True)
class BagFinding:
    kind: str      # out-of-order, gap, clock jump, foreign publisher, damaged
    topic: str     # "" for the whole bag
    detail: str

    @property
    def blocks_replay(self) -> bool:
        return self.kind in BLOCKING

    def line(self) -> str:
        return f"{self.kind}: {self.topic + ': ' if self.topic else ''}{self.detail}"


def _header_stamp(m: BagMessage, stamped: dict[str, bool]) -> int | None:
    """The header stamp read straight from the CDR (a Header is the first field), or None."""
    has = stamped.get(m.msgtype)
    if has is None:
        defs = skypilot_typestore().fielddefs.get(m.msgtype)
        has = stamped[m.msgtype] = bool(defs and defs[1] and defs[1][0][1][1] == "std_msgs/msg/Header")
    if not has or len(m.raw) < 12:
        return None
    sec, nsec = struct.unpack_from("<iI" if m.raw[1] == 1 else ">iI", m.raw, 4)
    return sec * 1_000_000_000 + nsec


def _s(ns: int, t0: int) -> str:
    return f"{(ns - t0) * 1e-9:.2f} s"


def _out_of_order(messages: list[BagMessage], t0: int) -> list[BagFinding]:
    late, worst, first, last, top = 0, 0, None, None, 0
    for m in messages:
        if m.timestamp_ns < top - BACKSTEP_NS:
            late += 1
            worst = max(worst, top - m.timestamp_ns)
            first = m.timestamp_ns if first is None else min(first, m.timestamp_ns)
            last = m.timestamp_ns if last is None else max(last, m.timestamp_ns)
        top = max(top, m.timestamp_ns)
    if not late:
        return []
    return [BagFinding("out-of-order", "", f"{late} of {len(messages)} messages were logged up to {worst * 1e-9:.2f} s "
                       f"before a message written ahead of them (log times {_s(first or 0, t0)} to {_s(last or 0, t0)}): "
                       "the recording's clock went back, or its times were rewritten")]


def _gaps(topic: str, times: list[int], stamps: list[int] | None, t0: int) -> list[BagFinding]:
    """Silences of a steady topic in log time. Where the messages carry header stamps, a
    silence their stamps do not share is the recorder's clock leaping (a clock jump), not a gap."""
    if len(times) < 20:
        return []
    order = np.argsort(np.array(times, dtype=np.int64), kind="stable")
    log = np.array(times, dtype=np.int64)[order]
    gaps = np.diff(log)
    usual = float(np.median(gaps))
    if usual <= 0 or usual > 500_000_000:
        return []
    limit = int(max(GAP_MIN_NS, GAP_FACTOR * usual))
    big = np.flatnonzero(gaps > limit)
    if stamps is not None and big.size:
        st = np.array(stamps, dtype=np.int64)[order]
        big = big[np.diff(st)[big] > limit]
    if not big.size:
        return []
    i = int(big[np.argmax(gaps[big])])
    return [BagFinding("gap", topic, f"{big.size} silences longer than {limit * 1e-9:.2f} s "
                       f"(usual interval {usual * 1e-6:.0f} ms); the longest {gaps[i] * 1e-9:.2f} s after "
                       f"{_s(int(log[i]), t0)}")]


def _clock_jumps(pairs: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """(log time, step) of each jump of log time minus header stamp that stays; ``pairs``:
    (log time, header stamp) in storage order."""
    lag = np.array([a - b for a, b in pairs], dtype=np.int64)
    jumps = []
    for i in range(2, lag.size - 4):  # not the first: a latched message arrives late, once
        step = int(lag[i] - lag[i - 1])
        if abs(step) > JUMP_NS and abs(int(np.median(lag[i:i + 5])) - int(lag[i - 1])) > JUMP_NS:
            jumps.append((pairs[i][0], step))
    return jumps


def _clock_finding(jumps: dict[str, list[tuple[int, int]]], t0: int) -> list[BagFinding]:
    jumps = {t: j for t, j in jumps.items() if j}
    if len(jumps) < 2:  # the recorder's clock shows on every stamped topic; one topic alone is its publisher's way
        return []
    at, step = max((j for js in jumps.values() for j in js), key=lambda j: abs(j[1]))
    topics = sorted(jumps)
    return [BagFinding("clock jump", "", f"the log time jumps against the header stamps by up to {step * 1e-9:+.2f} s "
                       f"(at {_s(at, t0)}) on {len(topics)} topics ({', '.join(topics[:4])}"
                       f"{', ...' if len(topics) > 4 else ''})")]


def _steps_back(values: list[int]) -> int:
    return sum(1 for a, b in zip(values, values[1:]) if b <= a)


def _many(n: int, total: int) -> bool:
    return n >= max(STEPS_BACK_MIN, SHARE_MIN * total)


def _zigzags(positions: list[tuple[float, float]]) -> tuple[int, float]:
    count, worst = 0, 0.0
    for (ax, ay), (bx, by), (cx, cy) in zip(positions, positions[1:], positions[2:]):
        out, back = math.hypot(bx - ax, by - ay), math.hypot(cx - ax, cy - ay)
        if out > ZIGZAG_M and back < 0.5 * out:
            count += 1
            worst = max(worst, out)
    return count, worst


def _stamp_evidence(stamps: list[int]) -> list[str]:
    evidence = []
    dup = len(stamps) - len(set(stamps))
    if dup >= max(STEPS_BACK_MIN, DUP_SHARE_MIN * len(stamps)):
        evidence.append(f"{dup} header stamps appear twice")
    back = sum(1 for a, b in zip(stamps, stamps[1:]) if b < a - BACKSTEP_NS)
    if _many(back, len(stamps)):
        evidence.append(f"header stamps step back {back} times")
    return evidence


def _position_evidence(ms: list[BagMessage]) -> list[str]:
    store = skypilot_typestore()
    pos = []
    for m in ms:
        msg = m.decode(store)
        p = (msg.pose.pose if hasattr(msg.pose, "pose") else msg.pose).position
        pos.append((float(p.x), float(p.y)))
    n, worst = _zigzags(pos)
    if not _many(n, len(pos)):
        return []
    return [f"positions jump {n} times by up to {worst:.1f} m and back between consecutive messages "
            "(two streams interleaved)"]


def _sources(topic: str, ms: list[BagMessage], stamps: list[int], publishers: list[str]) -> BagFinding | None:
    """The evidence of more than one source. Where every message carries its publisher's
    sequence number, those decide: a single writer numbers its messages one after another, and
    the stamps are then its own business (the demo's simulator, starved on a loaded machine,
    stamps one scan in ten like the one before)."""
    evidence = []
    if len(publishers) > 1:
        evidence.append(f"{len(publishers)} publishers seen while recording ({', '.join(publishers)})")
    seqs = [m.sequence for m in ms if m.sequence]
    if len(seqs) == len(ms):
        back = _steps_back(seqs)
        if _many(back, len(ms)):
            evidence.append(f"publisher sequence numbers step back {back} times (more than one writer)")
            evidence += _stamp_evidence(stamps)
    else:
        evidence += _stamp_evidence(stamps)
        if ms and ms[0].msgtype in POSITION_TYPES:
            evidence += _position_evidence(ms)
    if not evidence:
        return None
    return BagFinding("foreign publisher", topic, f"more than one source of a single-source topic: {'; '.join(evidence)}")


def _stored_publishers(path: Path) -> dict[str, list[str]]:
    try:
        stored = read_layout(path).custom_json(PUBLISHERS_KEY)
    except SkypilotError:
        return {}
    return {str(k): [str(n) for n in v] for k, v in stored.items() if isinstance(v, list)} \
        if isinstance(stored, dict) else {}


def check_bag(path: str | Path, namespace: str = "skypilot") -> list[BagFinding]:
    """The bag findings of ``path`` (see the module), damage first; [] for a sound bag."""
    path = Path(path)
    found = [BagFinding("damaged", "", note) for note in bag_damage(path)]
    messages = list(read_bag(path, order="storage"))
    if not messages:
        return found
    t0 = min(m.timestamp_ns for m in messages)
    found += _out_of_order(messages, t0)
    by_topic: dict[str, list[BagMessage]] = defaultdict(list)
    for m in messages:
        by_topic[m.topic].append(m)
    single = {f"/{namespace.strip('/')}/{name}" for name in SINGLE_SOURCE}
    publishers = _stored_publishers(path)
    stamped: dict[str, bool] = {}
    jumps: dict[str, list[tuple[int, int]]] = {}
    for topic, ms in sorted(by_topic.items()):
        stamps = [s for m in ms if (s := _header_stamp(m, stamped)) is not None]
        found += _gaps(topic, [m.timestamp_ns for m in ms], stamps if len(stamps) == len(ms) else None, t0)
        if len(stamps) == len(ms) and len(stamps) >= 10:
            jumps[topic] = _clock_jumps([(m.timestamp_ns, s) for m, s in zip(ms, stamps)])
        if topic in single:
            source = _sources(topic, ms, stamps if len(stamps) == len(ms) else [], publishers.get(topic, []))
            if source is not None:
                found.append(source)
    return found + _clock_finding(jumps, t0)


def findings_summary(found: list[BagFinding]) -> dict[str, Any]:
    """For summary.json: every finding, and whether the replay was refused for them."""
    return {"bag_findings": [{"kind": f.kind, "topic": f.topic, "detail": f.detail} for f in found],
            "bag_blocks_replay": any(f.blocks_replay for f in found)}


__all__ = ["BagFinding", "check_bag", "findings_summary"]
