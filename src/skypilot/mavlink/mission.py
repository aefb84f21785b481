"""Mission upload, download and clear per the MAVLink mission protocol, and mission progress.

Upload: MISSION_COUNT -> the vehicle asks MISSION_REQUEST_INT(seq) (or the deprecated
MISSION_REQUEST, answered with MISSION_ITEM_INT all the same) -> we send MISSION_ITEM_INT(seq)
-> ... -> MISSION_ACK. We answer every request, including repeats (the vehicle re-requests
every 250 ms when an item is lost). When nothing comes, we re-send what we sent last
(MISSION_COUNT, or the last item: PX4 re-ACKs a duplicate last item, which recovers a lost
final ACK). ``retries`` counts consecutive silent timeouts; any request resets it.

Only one transfer runs at a time on this client; a second one is refused locally at once.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

from skypilot.errors import RefusedInputError

from ..validation import check_int, check_number
from .commands import CommandClient, CommandResult
from .link import MavLink
from .mission_numbers import MissionNumbers
from .px4 import (
    MAV_CMD_DO_CHANGE_SPEED,
    MAV_CMD_DO_SET_MISSION_CURRENT,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
    MAV_FRAME_MISSION,
    MAV_MISSION_ACCEPTED,
    mission_result_name,
)

log = logging.getLogger("skypilot.mavlink.mission")

MISSION_TYPE_MISSION = 0


@dataclass(frozen=True)
class MissionItem:
    """One MISSION_ITEM_INT, minus the addressing. x/y are lat/lon * 1e7 for global frames."""

    seq: int
    command: int
    frame: int = MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
    param1: float = 0.0
    param2: float = 0.0
    param3: float = 0.0
    param4: float = math.nan
    x: int = 0
    y: int = 0
    z: float = 0.0
    autocontinue: int = 1
    current: int = 0
    mission_type: int = MISSION_TYPE_MISSION

    def encode(self, mav, target_system: int, target_component: int):
        return mav.mission_item_int_encode(
            target_system, target_component, self.seq, self.frame, self.command, self.current,
            self.autocontinue, self.param1, self.param2, self.param3, self.param4,
            self.x, self.y, self.z, self.mission_type)

    @staticmethod
    def from_msg(msg) -> MissionItem:
        return MissionItem(seq=msg.seq, command=msg.command, frame=msg.frame,
                           param1=msg.param1, param2=msg.param2, param3=msg.param3,
                           param4=msg.param4, x=msg.x, y=msg.y, z=msg.z,
                           autocontinue=msg.autocontinue, current=msg.current,
                           mission_type=getattr(msg, "mission_type", 0))

    def same_as(self, other: MissionItem, ignore_current: bool = True) -> bool:
        """Field-wise equality after the float32 round trip on the wire (NaN == NaN)."""
        def f32eq(a: float, b: float) -> bool:
            if math.isnan(a) or math.isnan(b):
                return math.isnan(a) and math.isnan(b)
            return abs(a - b) <= 1e-6 * max(1.0, abs(a))
        return (self.seq == other.seq and self.command == other.command
                and self.frame == other.frame and self.x == other.x and self.y == other.y
                and self.autocontinue == other.autocontinue
                and self.mission_type == other.mission_type
                and (ignore_current or self.current == other.current)
                and all(f32eq(a, b) for a, b in ((self.param1, other.param1),
                                                  (self.param2, other.param2),
                                                  (self.param3, other.param3),
                                                  (self.param4, other.param4),
                                                  (self.z, other.z))))


def missions_equal(a: Sequence[MissionItem], b: Sequence[MissionItem]) -> bool:
    return len(a) == len(b) and all(x.same_as(y) for x, y in zip(a, b))


# A hold at a turn makes PX4 (multicopter) brake to a stop on the item before it turns: with a
# hold time its navigator leaves the next item out of the setpoint triplet. Off (0) in the
# bridge: on PX4 SIH 0.5 s holds made PX4 hover short of the items (its velocity estimate off by
# 0.3-0.7 m/s) more often, slower (68 % covered in 300 s) and with no fewer truth entries
# (docs/px4_mission_mode.md, run a1).
TURN_HOLD_S = 0.0


def turns(points_latlon: Sequence[tuple[float, float]], min_deg: float = 10.0) -> set[int]:
    """Indices of the points where the path changes direction by more than ``min_deg`` (a
    local flat projection: a field is metres, not kilometres, wide). Repeated points are
    skipped; the first and last points are not turns."""
    def step(a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
        return ((b[1] - a[1]) * math.cos(math.radians(a[0])), b[0] - a[0])
    out: set[int] = set()
    for i in range(1, len(points_latlon) - 1):
        ax, ay = step(points_latlon[i - 1], points_latlon[i])
        bx, by = step(points_latlon[i], points_latlon[i + 1])
        if math.hypot(ax, ay) < 1e-12 or math.hypot(bx, by) < 1e-12:
            continue
        angle = abs(math.degrees(math.atan2(ax * by - ay * bx, ax * bx + ay * by)))
        if angle > min_deg:
            out.add(i)
    return out


def waypoint_mission(points_latlon: Sequence[tuple[float, float]], altitude_m: float,
                     acceptance_radius_m: float | Sequence[float], hold_s: float = 0.0,
                     speed_m_s: float | None = None,
                     yaw_deg: float | None = None,
                     turn_hold_s: float = 0.0,
                     current_seq: int | None = None,
                     current_waypoint: int | None = None,
                     speeds: Sequence[float] | None = None,
                     restate_speed: bool = False) -> list[MissionItem]:
    """NAV_WAYPOINT items in GLOBAL_RELATIVE_ALT_INT (PX4 rejects LOCAL_NED mission items),
    optionally preceded by DO_CHANGE_SPEED so the speed limit travels with the mission.
    ``yaw_deg`` (NED, degrees) holds one heading on every item (param4); None leaves PX4's
    yaw mode (NaN). Every item holds ``hold_s`` (param1); an item where the path turns
    (``turns``) at least ``turn_hold_s``, so that PX4 stops on it before it turns. The item
    ``current_seq`` is marked current: PX4 flies it first (with none marked, PX4 9ececfd keeps
    the number of the item it was flying, ``MissionBase`` in mission_base.cpp 100-101).
    ``current_waypoint`` marks the ``current_waypoint``-th NAV_WAYPOINT instead (whatever its item
    number: ``mission_numbers``). ``acceptance_radius_m``: one for every item, or one per point
    (``mission_turns``). ``speeds``: the ground speed of each point's leg (``mission_speed``): a
    DO_CHANGE_SPEED before a point whose speed differs from the one in force (``speed_m_s``).
    ``restate_speed``: the ``current_waypoint``'s speed is said again right before it and that
    DO_CHANGE_SPEED is marked current instead: a mission uploaded while PX4 flies one is taken
    from its current item on, and PX4 keeps the speed in force (``MissionBase::onMissionUpdate``
    replays no speed item, as an activation does), which a slow stretch may have set."""
    if speeds is not None and (len(speeds) != len(points_latlon) or speed_m_s is None):
        raise ValueError(f"{len(speeds)} speeds for {len(points_latlon)} points (and a first speed needed)")
    if current_seq is not None and current_waypoint is not None:
        raise ValueError("current_seq and current_waypoint: one or the other")
    if restate_speed and (speed_m_s is None or current_waypoint is None):
        raise ValueError("restate_speed needs speed_m_s and current_waypoint")
    radii = ([float(acceptance_radius_m)] * len(points_latlon) if isinstance(acceptance_radius_m, (int, float))
             else [float(r) for r in acceptance_radius_m])
    if len(radii) != len(points_latlon):
        raise ValueError(f"{len(radii)} acceptance radii for {len(points_latlon)} points")
    items: list[MissionItem] = []
    at_turn = turns(points_latlon) if turn_hold_s > 0 else set()
    def change_speed(speed: float, current: bool = False) -> MissionItem:
        # param1 1 = ground speed, param2 speed, param3 -1 = throttle unchanged
        return MissionItem(seq=len(items), command=MAV_CMD_DO_CHANGE_SPEED, frame=MAV_FRAME_MISSION,
                           param1=1.0, param2=float(speed), param3=-1.0, param4=0.0, current=int(current))
    if speed_m_s is not None:
        items.append(change_speed(speed_m_s, current=restate_speed and current_waypoint == 0))
    in_force = speed_m_s
    for i, (lat, lon) in enumerate(points_latlon):
        want = float(speeds[i]) if speeds is not None else in_force
        restate = restate_speed and i == current_waypoint and i > 0 and want is not None
        if want is not None and (restate or abs(want - float(in_force or 0.0)) > 1e-6):
            items.append(change_speed(want, current=restate))
            in_force = want
        hold = max(hold_s, turn_hold_s) if i in at_turn else hold_s
        items.append(MissionItem(seq=len(items), command=MAV_CMD_NAV_WAYPOINT,
                                 param1=float(hold), param2=radii[i],
                                 param3=0.0, param4=math.nan if yaw_deg is None else float(yaw_deg),
                                 x=int(round(lat * 1e7)), y=int(round(lon * 1e7)),
                                 z=float(altitude_m),
                                 current=int(len(items) == current_seq
                                             or (i == current_waypoint and not restate_speed))))
    return items


@dataclass(frozen=True)
class MissionResult:
    ok: bool
    message: str
    code: int | None = None        # MAV_MISSION_RESULT from the vehicle's ACK, if any
    elapsed_s: float = 0.0
    items: int = 0
    resends: int = 0

    @property
    def code_name(self) -> str:
        return mission_result_name(self.code) if self.code is not None else ""


@dataclass
class MissionTimeouts:
    initial_s: float = 1.5   # waiting for the first request, and for the final ACK
    item_s: float = 0.25     # waiting for the next request
    retries: int = 5

    def validate(self) -> None:
        check_number("mission_initial_timeout_s", self.initial_s, 0.0, 60.0, lo_open=True)
        check_number("mission_item_timeout_s", self.item_s, 0.0, 60.0, lo_open=True)
        check_int("mission_retries", self.retries, 0, 100)


class MissionClient:
    """Upload / download / clear the mission on the link's autopilot."""

    def __init__(self, link: MavLink, timeouts: MissionTimeouts | None = None,
                 commands: CommandClient | None = None) -> None:
        self.link = link
        self.timeouts = timeouts or MissionTimeouts()
        self.timeouts.validate()
        self.commands = commands or CommandClient(link)
        self._busy = threading.Lock()

    def _target(self) -> tuple[int, int]:
        return self.link.target_system, self.link.target_component

    # --- upload ---
    def upload(self, items: Sequence[MissionItem]) -> MissionResult:
        if not self._busy.acquire(blocking=False):
            return MissionResult(False, "refused: another mission transfer is in progress")
        try:
            return self._upload(list(items))
        finally:
            self._busy.release()

    def _upload(self, items: list[MissionItem]) -> MissionResult:
        for i, it in enumerate(items):
            if it.seq != i:
                raise RefusedInputError(f"mission item {i} has seq {it.seq}")
        t = self.timeouts
        start = time.monotonic()
        count = len(items)
        ts, tc = self._target()
        mav = self.link.mav
        with self.link.subscribe({"MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"}) as sub:
            last = mav.mission_count_encode(ts, tc, count, MISSION_TYPE_MISSION)
            self.link.send(last)
            sent_any_item = False
            highest = -1
            silent, resends = 0, 0
            deadline = time.monotonic() + t.initial_s
            while True:
                msg = sub.get(deadline - time.monotonic())
                if msg is None:
                    if time.monotonic() < deadline:
                        continue
                    silent += 1
                    if silent > t.retries:
                        what = "final ACK" if highest == count - 1 else (
                            f"request for item {highest + 1}" if sent_any_item else "first request")
                        return MissionResult(False, f"timeout waiting for {what} after "
                                             f"{t.retries} retries", None,
                                             time.monotonic() - start, count, resends)
                    self.link.send(last)
                    resends += 1
                    waiting_ack = highest == count - 1 or not sent_any_item
                    deadline = time.monotonic() + (t.initial_s if waiting_ack else t.item_s)
                    continue
                if getattr(msg, "mission_type", 0) != MISSION_TYPE_MISSION:
                    continue
                if msg.get_type() == "MISSION_ACK":
                    if msg.type == MAV_MISSION_ACCEPTED:
                        if count == 0 or highest == count - 1:
                            elapsed = time.monotonic() - start
                            log.info("mission of %d items accepted in %.2f s (%d resends)",
                                     count, elapsed, resends)
                            return MissionResult(True, "accepted", msg.type, elapsed, count,
                                                 resends)
                        continue  # an ACCEPTED for an earlier transfer; not ours
                    name = mission_result_name(msg.type)
                    log.warning("mission upload rejected: %s", name)
                    return MissionResult(False, f"rejected by vehicle: {name}", msg.type,
                                         time.monotonic() - start, count, resends)
                seq = msg.seq
                if not 0 <= seq < count:
                    log.warning("vehicle requested item %d of %d; ignored", seq, count)
                    continue
                last = items[seq].encode(mav, ts, tc)
                self.link.send(last)
                sent_any_item = True
                highest = max(highest, seq)
                silent = 0
                deadline = time.monotonic() + (t.initial_s if seq == count - 1 else t.item_s)

    def clear(self) -> MissionResult:
        """MISSION_CLEAR_ALL, answered by MISSION_ACK."""
        if not self._busy.acquire(blocking=False):
            return MissionResult(False, "refused: another mission transfer is in progress")
        try:
            ts, tc = self._target()
            start = time.monotonic()
            with self.link.subscribe({"MISSION_ACK"}) as sub:
                for attempt in range(self.timeouts.retries + 1):
                    self.link.send(self.link.mav.mission_clear_all_encode(ts, tc,
                                                                          MISSION_TYPE_MISSION))
                    msg = sub.get(self.timeouts.initial_s)
                    if msg is not None and getattr(msg, "mission_type", 0) == 0:
                        ok = msg.type == MAV_MISSION_ACCEPTED
                        return MissionResult(ok, "cleared" if ok else
                                             f"clear rejected: {mission_result_name(msg.type)}",
                                             msg.type, time.monotonic() - start, 0, attempt)
            return MissionResult(False, "timeout waiting for MISSION_ACK to MISSION_CLEAR_ALL")
        finally:
            self._busy.release()

    # --- download ---
    def download(self) -> tuple[MissionResult, list[MissionItem]]:
        if not self._busy.acquire(blocking=False):
            return MissionResult(False, "refused: another mission transfer is in progress"), []
        try:
            return self._download()
        finally:
            self._busy.release()

    def _download(self) -> tuple[MissionResult, list[MissionItem]]:
        t = self.timeouts
        ts, tc = self._target()
        mav = self.link.mav
        start = time.monotonic()
        resends = 0
        with self.link.subscribe({"MISSION_COUNT", "MISSION_ITEM_INT", "MISSION_ACK"}) as sub:
            count = None
            for _ in range(t.retries + 1):
                self.link.send(mav.mission_request_list_encode(ts, tc, MISSION_TYPE_MISSION))
                msg = _wait_for(sub, "MISSION_COUNT", t.initial_s)
                if msg is not None:
                    count = msg.count
                    break
                resends += 1
            if count is None:
                return MissionResult(False, "timeout waiting for MISSION_COUNT"), []
            items: list[MissionItem] = []
            for seq in range(count):
                got = None
                for _ in range(t.retries + 1):
                    self.link.send(mav.mission_request_int_encode(ts, tc, seq,
                                                                  MISSION_TYPE_MISSION))
                    got = _wait_for(sub, "MISSION_ITEM_INT", t.item_s,
                                    lambda m, s=seq: m.seq == s)
                    if got is not None:
                        break
                    resends += 1
                if got is None:
                    return MissionResult(False, f"timeout waiting for item {seq} of {count}",
                                         None, time.monotonic() - start, seq, resends), items
                items.append(MissionItem.from_msg(got))
            self.link.send(mav.mission_ack_encode(ts, tc, MAV_MISSION_ACCEPTED,
                                                  MISSION_TYPE_MISSION))
            return MissionResult(True, "downloaded", MAV_MISSION_ACCEPTED,
                                 time.monotonic() - start, count, resends), items

    def set_current(self, seq: int) -> CommandResult:
        return self.commands.command_long(MAV_CMD_DO_SET_MISSION_CURRENT, (float(seq),))

    def set_current_item(self, seq: int) -> MissionResult:
        """The MISSION_SET_CURRENT message, confirmed by MISSION_CURRENT naming ``seq``: PX4
        9ececfd acts on the message (its mission manager) but has no DO_SET_MISSION_CURRENT
        command."""
        ts, tc = self._target()
        start = time.monotonic()
        with self.link.subscribe({"MISSION_CURRENT"}) as sub:
            for attempt in range(self.timeouts.retries + 1):
                self.link.send(self.link.mav.mission_set_current_encode(ts, tc, seq))
                if _wait_for(sub, "MISSION_CURRENT", self.timeouts.initial_s,
                             lambda m: m.seq == seq) is not None:
                    return MissionResult(True, f"item {seq} current", None,
                                         time.monotonic() - start, seq, attempt)
        return MissionResult(False, f"no MISSION_CURRENT {seq} after {self.timeouts.retries + 1} "
                                    "MISSION_SET_CURRENT", None, time.monotonic() - start, seq,
                             self.timeouts.retries)


def _wait_for(sub, mtype: str, timeout_s: float, pred=None):
    deadline = time.monotonic() + timeout_s
    while (remaining := deadline - time.monotonic()) > 0:
        msg = sub.get(remaining)
        if msg is None:
            continue
        if msg.get_type() == mtype and getattr(msg, "mission_type", 0) == 0 and (
                pred is None or pred(msg)):
            return msg
    return None


@dataclass
class MissionProgress:
    """Progress of the active mission from MISSION_CURRENT and MISSION_ITEM_REACHED.
    PX4 repeats MISSION_ITEM_REACHED, so reached items are a set, not a count of messages.
    ``numbers``: which item is which waypoint (``mission_numbers``), set with the upload."""

    total: int = 0
    current: int = 0
    reached: set[int] = field(default_factory=set)
    numbers: MissionNumbers = field(default_factory=MissionNumbers)
    first_waypoint_seq: int = 0  # items before it (DO_CHANGE_SPEED, the anchor) are not the plan's cells

    def reset(self, total: int, first_waypoint_seq: int = 0, numbers: MissionNumbers | None = None) -> None:
        """A new mission of ``total`` items; ``numbers`` None: every item a waypoint."""
        self.total, self.current, self.first_waypoint_seq = total, 0, first_waypoint_seq
        self.numbers = numbers if numbers is not None else MissionNumbers(tuple(range(total)), total)
        self.reached = set()

    def on_message(self, msg) -> bool:
        """Update from a message; True when something changed."""
        mtype = msg.get_type()
        if mtype == "MISSION_CURRENT":
            changed = msg.seq != self.current
            self.current = msg.seq
            if getattr(msg, "total", 0) and msg.total != 65535:
                self.total = msg.total
            return changed
        if mtype == "MISSION_ITEM_REACHED":
            if msg.seq in self.reached:
                return False
            self.reached.add(msg.seq)
            return True
        return False

    @property
    def current_waypoint(self) -> int | None:
        """The waypoint PX4 reports current, or None (a DO item current, or no mission)."""
        return self.numbers.waypoint(self.current)

    @property
    def reached_waypoints(self) -> set[int]:
        return {k for s in self.reached if (k := self.numbers.waypoint(s)) is not None}

    @property
    def cells_reached(self) -> int:
        return sum(1 for s in self.reached if s >= self.first_waypoint_seq and self.numbers.waypoint(s) is not None)

    @property
    def done(self) -> bool:
        return self.total > 0 and (self.total - 1) in self.reached
