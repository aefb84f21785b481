"""Real PX4 on the wire, without PX4: a recorded PX4 SITL flight replayed into the real link.

test/fixtures/px4/px4_boot_mission.cap.gz is what PX4 SITL (9ececfd, SIH quadrotor, range finder
as height reference) sent to the bridge from boot: arms refused while the estimator starts, the
arm, a take-off, a 5-cell mission, the landing and the disarm (record_flight.py made it; its
.json beside it says what the bridge did). The datagrams go, as recorded, over loopback UDP into
``VehicleBridge`` (link, decoding, reports, field frame), paced by what the link has taken in.
"""

from __future__ import annotations

import json
import math
import socket
import sys
from pathlib import Path

import pytest

from skypilot.mavlink import BridgeConfig, LinkConfig, VehicleBridge
from skypilot.mavlink.estimate import horizontal_aiding
from skypilot.mavlink.px4 import MAV_MODE_FLAG_SAFETY_ARMED, mode_name

from test_mavlink_support import wait_until

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "px4"
sys.path.insert(0, str(FIXTURES))
import capture  # noqa: E402  (the recording's reader, beside the recording)

RECORDING = FIXTURES / "px4_boot_mission.cap.gz"
META = json.loads((FIXTURES / "px4_boot_mission.json").read_text())
ARM_DENIED = "Arming denied: Resolve system health failures first"


class Replay:
    """What the bridge made of the recording: modes, reports, cells, as they came."""

    def __init__(self) -> None:
        self.modes: list[tuple[str, bool]] = []   # (mode, armed) at each change
        self.acks: list[tuple[int, int]] = []      # (command, result)
        self.cells: list[tuple[int, int]] = []     # the field cell at each change, in AUTO.MISSION
        self.closest: dict[tuple[int, int], float] = {}  # plan cell -> closest pass (m)
        self.reached: list[int] = []               # MISSION_ITEM_REACHED seqs, first of each
        self.home_alts: list[float] = []           # HOME_POSITION altitudes (m), at each change
        self.estimator_flags: list[int] = []       # ESTIMATOR_STATUS flags, at each change
        self.disarmed_positions: list[tuple[bool, bool]] = []  # (PX4 aided, position given)


def _replay() -> tuple[Replay, VehicleBridge]:
    bridge = VehicleBridge(BridgeConfig(
        link=LinkConfig(url="udpin:127.0.0.1:0"), link_mode="mission", param_check="off",
        origin_lat=META["origin"][0], origin_lon=META["origin"][1])).open()
    seen = Replay()
    plan = [tuple(c) for c in META["plan"]]

    def on_message(msg) -> None:  # after the bridge's own handler: its state is current
        t = msg.get_type()
        if t == "HEARTBEAT":
            state = (mode_name(msg.custom_mode), bool(msg.base_mode & MAV_MODE_FLAG_SAFETY_ARMED))
            if not seen.modes or seen.modes[-1] != state:
                seen.modes.append(state)
        elif t == "COMMAND_ACK":
            seen.acks.append((msg.command, msg.result))
        elif t == "MISSION_ITEM_REACHED" and msg.seq not in seen.reached:
            seen.reached.append(msg.seq)
        elif t == "HOME_POSITION":
            alt = msg.altitude / 1000.0
            if not seen.home_alts or seen.home_alts[-1] != alt:
                seen.home_alts.append(alt)
        elif t == "ESTIMATOR_STATUS":
            if not seen.estimator_flags or seen.estimator_flags[-1] != msg.flags:
                seen.estimator_flags.append(msg.flags)
        if t == "LOCAL_POSITION_NED" and seen.modes and not seen.modes[-1][1]:
            seen.disarmed_positions.append((bridge.estimate.aiding, bridge.position_enu() is not None))
        if t == "LOCAL_POSITION_NED" and seen.modes and seen.modes[-1][0] == "AUTO.MISSION":
            pos = bridge.position_enu()
            if pos is None:
                return
            cell = (math.floor(pos[0] / 2.0), math.floor(pos[1] / 2.0))
            if not seen.cells or seen.cells[-1] != cell:
                seen.cells.append(cell)
            for c in plan:
                d = math.dist(pos[:2], (2.0 * c[0] + 1.0, 2.0 * c[1] + 1.0))
                seen.closest[c] = min(seen.closest.get(c, math.inf), d)

    bridge.link.add_handler(on_message)
    port = bridge.link.local_address[1]
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sent = 0
    try:
        for dg in capture.read(RECORDING):
            if dg.direction != capture.FROM_AUTOPILOT:
                continue
            sender.sendto(dg.data, ("127.0.0.1", port))
            sent += len(dg.data)
            # at most ~100 datagrams ahead of the link: a socket buffer of 212 KB holds only
            # about 270 small datagrams (the kernel counts each at ~800 bytes), more are dropped
            if sent - bridge.link.stats.rx_bytes > 4096:
                assert wait_until(lambda: sent - bridge.link.stats.rx_bytes <= 1024, 10.0, 0.002), \
                    "the link stopped taking datagrams in"
        assert wait_until(lambda: bridge.link.stats.rx_bytes >= sent, 10.0)
    finally:
        sender.close()
    return seen, bridge


@pytest.fixture(scope="module")
def replay():
    seen, bridge = _replay()
    yield seen, bridge
    bridge.close()


def test_the_recording_is_real_px4_and_small():
    assert RECORDING.stat().st_size < 1_500_000
    first = next(capture.read(RECORDING))
    assert first.direction == capture.FROM_AUTOPILOT and first.data[:1] == b"\xfd"  # MAVLink 2


def test_locks_on_to_px4(replay):
    _, bridge = replay
    link = bridge.link
    assert (link.target_system, link.target_component) == (1, 1)
    assert link.lock_reason.startswith("HEARTBEAT (autopilot type 12)")  # MAV_AUTOPILOT_PX4
    assert link.stats.rx_bad_frames == 0 and link.stats.rx_truncated == 0
    assert link.stats.rx_messages > 20000


def test_no_position_while_px4_has_no_horizontal_one(replay):
    # PX4 streams LOCAL_POSITION_NED from boot; until ESTIMATOR_STATUS reports a horizontal
    # position the bridge gives none (it walked off by tens of metres, docs/px4.md)
    seen, _ = replay
    assert not horizontal_aiding(seen.estimator_flags[0]) and horizontal_aiding(seen.estimator_flags[-1])
    before = [given for aided, given in seen.disarmed_positions if not aided]
    after = [given for aided, given in seen.disarmed_positions if aided]
    assert len(before) > 100 and not any(before)
    assert len(after) > 100 and all(after)


def test_modes_decoded_in_the_order_px4_flew_them(replay):
    seen, _ = replay
    expected = [("AUTO.LOITER", False), ("AUTO.TAKEOFF", True), ("AUTO.LOITER", True),
                ("AUTO.MISSION", True), ("AUTO.LAND", True), ("AUTO.LOITER", False)]
    it = iter(seen.modes)
    assert all(state in it for state in expected), seen.modes
    assert seen.modes[-1] == ("AUTO.LOITER", False)  # landed, disarmed


def test_refused_arms_then_accepted(replay):
    seen, _ = replay
    arms = [result for command, result in seen.acks if command == 400]
    first_ok = arms.index(0)
    assert first_ok >= 10 and set(arms[:first_ok]) == {1}  # TEMPORARILY_REJECTED while starting
    assert (176, 1) in seen.acks and (176, 0) in seen.acks  # AUTO.MISSION refused once, then taken


def test_px4_refusal_texts_joined_from_chunks_and_events_decoded(replay):
    _, bridge = replay
    reports = list(bridge.link.reports.recent) if hasattr(bridge.link, "reports") else []
    texts = [r.text for r in reports if r.kind == "text"]
    events = [r for r in reports if r.kind == "event"]
    assert "Disarmed by landing" in texts  # the last text: tab stripped, one chunk
    assert "Landing detected" in texts and "Mission finished, loitering" in texts
    # the same as an event: "Disarmed by {1}", id 0x01f46777, argument 6 (landing); named or
    # at least told by its id and arguments
    disarmed = [r for r in events if r.event_name == "commander_disarmed_by" or "0xf46777" in r.text]
    assert disarmed and ("landing" in disarmed[-1].text.lower() or "args 06" in disarmed[-1].text)


def test_arm_refusal_text_and_event_early_in_the_recording():
    link_reports = _reports_until_first_arm()
    texts = [r.text for r in link_reports if r.kind == "text"]
    assert ARM_DENIED in texts  # two chunks on the wire: 50 characters and "t\t"
    names = {r.event_name for r in link_reports if r.kind == "event"}
    assert "commander_arm_denied_resolve_failures" in names
    checks = [r.text for r in link_reports if r.kind == "checks"]
    assert any("No valid local position estimate" in c for c in checks), checks


def _reports_until_first_arm():
    """The reports a fresh ``AutopilotReports`` makes of PX4's frames up to the accepted arm."""
    from pymavlink.dialects.v20 import common as mavlink2

    from skypilot.mavlink.autopilot_reports import AutopilotReports
    from skypilot.mavlink.codec import FrameCodec, new_mavlink
    codec = FrameCodec(new_mavlink(1, 191))
    reports = AutopilotReports(keep=10000)
    out = []
    for dg in capture.read(RECORDING):
        if dg.direction != capture.FROM_AUTOPILOT:
            continue
        for msg in codec.unpack(dg.data):
            if msg.get_type() in reports.TYPES:
                out += reports.feed(msg, now=dg.t)
            if (msg.get_type() == "COMMAND_ACK" and msg.command == 400
                    and msg.result == mavlink2.MAV_RESULT_ACCEPTED):
                return out
    raise AssertionError("no accepted arm in the recording")


def test_mission_flown_through_every_plan_cell_in_order(replay):
    seen, _ = replay
    plan = [tuple(c) for c in META["plan"]]
    it = iter(seen.cells)
    assert all(c in it for c in plan), seen.cells
    assert max(seen.closest.values()) < 0.6, seen.closest  # every cell centre passed closely
    assert seen.reached[-1] == len(plan) + 1  # the speed item, the vehicle's cell, the plan


def test_home_reset_at_arming(replay):
    seen, _ = replay
    # disarmed, PX4 moves home with the estimate; armed it re-sets it once more, then keeps it
    assert len(seen.home_alts) >= 5
    spread = max(seen.home_alts) - min(seen.home_alts)
    assert 0.2 < spread < 3.0, seen.home_alts


def test_landed_where_the_mission_ended(replay):
    _, bridge = replay
    st = bridge.status()
    assert not st.armed and st.flight_mode == "AUTO.LOITER"
    x, y, z = st.position_enu
    last = META["plan"][-1]
    assert math.floor(x / 2.0) == last[0] and math.floor(y / 2.0) == last[1], (x, y)
    assert abs(z) < 0.5


# --- the demo flown on PX4, as a bag ------------------------------------------------------
# test/fixtures/px4/demo_bag: the first 30 s of `make demo DEMO_AUTOPILOT=udpin:0.0.0.0:14540`
# against PX4 SITL (range finder height, 2026-12-24 02:03 UTC): take-off, 15 % of the field
# (`skypilot bag slice out/demo/bag ... --end 30`)
PX4_BAG = FIXTURES / "demo_bag"


def test_the_px4_demo_bag_is_from_px4():
    from skypilot.bags import read_bag
    meta = (PX4_BAG / "metadata.yaml").read_text()
    assert '"autopilot": "udpin:0.0.0.0:14540"' in meta
    modes = {m.decode().flight_mode for m in read_bag(PX4_BAG, ["/skypilot/vehicle_state"])}
    assert "OFFBOARD" in modes  # flown by the bridge on PX4's own mode names


@pytest.mark.ros
def test_skypilot_regress_replays_the_px4_demo_bag(tmp_path):
    pytest.importorskip("rclpy", reason="regress replays through the nodes: run through scripts/run.sh")
    from skypilot.commands.regress import DEFAULT_NODES, run_regression
    from skypilot.regress import Tolerances
    # wall clock is not judged here; the bag was flown before the localizer's covariance became
    # honest (5bb8a7b): its recorded sigmas are the old ones (replayed sigma p95 1.03 relative
    # apart), so the sigma is not judged until the bag is flown again on PX4; positions still are
    tol = Tolerances.from_overrides({"latency_slack_s": 60.0, "pose_sigma_p95_rel": 1e9})
    passed, regressions = run_regression(str(PX4_BAG), tmp_path / "regress", DEFAULT_NODES.split(","),
                                         8.0, [], tol)
    assert passed, regressions
    report = (tmp_path / "regress" / "report.md").read_text()
    assert "| /skypilot/coverage_map | cells flown |" in report


# --- what this pymavlink's dialect lacks, and the events of every flight -------------------
def test_px4_messages_the_dialect_lacks_counted_apart_not_as_foreign(replay):
    _, bridge = replay
    stats = bridge.link.stats
    # LINK_NODE_STATUS, TIME_ESTIMATE_TO_TARGET, CURRENT_MODE: PX4's own, not in pymavlink
    # 2.4.50's common dialect; 191 of them in this flight, once all counted as foreign
    assert stats.unknown_msgids == "8, 380, 436"
    assert stats.rx_unknown_msgid == 191
    assert stats.rx_foreign == 0 and stats.rx_bad_frames == 0


# the ids as PX4 sent them in this flight (read off the wire), the names from PX4's source
FLIGHT_EVENTS = {
    0x0190CAF3: ("commander_armed_by", "Armed by external command"),
    0x01414569: ("commander_takeoff_detected", "Takeoff detected"),
    0x01EE01B1: ("mission_execute", "Executing Mission"),
    0x017D425C: ("mission_climb_before_start", "Climb to 1.5 m above home"),
    0x014762F6: ("mission_finished_loiter", "Mission finished, loitering"),
    0x019638AC: ("commander_landing_detected", "Landing detected"),
    0x01F46777: ("commander_disarmed_by", "Disarmed by landing"),
}


def test_the_events_of_every_flight_are_named():
    from skypilot.mavlink import px4_events
    from skypilot.mavlink.codec import FrameCodec, new_mavlink
    codec = FrameCodec(new_mavlink(1, 191))
    told: dict[int, set[str]] = {}
    for dg in capture.read(RECORDING):
        if dg.direction == capture.FROM_AUTOPILOT:
            for msg in codec.unpack(dg.data):
                if msg.get_type() == "EVENT":
                    event = px4_events.decode_event_message(msg)
                    told.setdefault(msg.id, set()).add(f"{event.name}: {event.text()}")
    for wire_id, (name, text) in FLIGHT_EVENTS.items():
        assert px4_events.event_id(name) == wire_id, name
        assert told.get(wire_id) == {f"{name}: {text}"}, (hex(wire_id), told.get(wire_id))
