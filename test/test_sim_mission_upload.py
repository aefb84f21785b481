"""The simulated PX4's current mission item across an upload, as PX4 9ececfd does it: the item
marked current, else the old item's number (clamped to the new mission), and nothing at all for
an upload equal to the mission in force (PX4 compares CRCs that leave the current mark out). The
sim reset it to 0 at every upload, kinder than PX4: in flight PX4 flew the new mission's item of
the old number (s18 m2) until the bridge, which now marks the item to fly (0b23f1f), set another."""

from __future__ import annotations

import math
import threading

from test_mavlink_support import BOOTED, EXACT_HEIGHT, start_bridge, start_link, start_sim, wait_until

from skypilot.mavlink.commands import CommandClient
from skypilot.mavlink.mission import MissionClient, waypoint_mission

FAST = dict(max_speed_m_s=50.0, max_climb_m_s=20.0, **BOOTED, **EXACT_HEIGHT)


def _points(n: int, east: float = 0.0) -> list[tuple[float, float]]:
    return [(47.397742 + 1.8e-5 * i, 8.545594 + east) for i in range(n)]  # ~2 m apart, northwards


def test_an_upload_keeps_the_current_item_number_unless_one_is_marked():
    sim = start_sim(**FAST)
    link = start_link(sim)
    try:
        client = MissionClient(link)
        assert client.upload(waypoint_mission(_points(6), 1.0, 0.3)).ok
        assert client.set_current_item(4).ok and sim.mission_current == 4
        # a different mission, nothing marked: PX4 keeps the number
        assert client.upload(waypoint_mission(_points(8, 1e-5), 1.0, 0.3)).ok
        assert sim.mission_current == 4
        # ... clamped to the new mission's last item
        assert client.upload(waypoint_mission(_points(2, 2e-5), 1.0, 0.3)).ok
        assert sim.mission_current == 1  # 2 waypoints (no DO_CHANGE_SPEED): items 0-1
        # an item marked current is current
        marked = waypoint_mission(_points(6, 3e-5), 1.0, 0.3, current_seq=1)
        assert client.upload(marked).ok and sim.mission_current == 1
        # the same mission again, another item marked: PX4 sees no change (same CRC)
        assert client.set_current_item(3).ok
        assert client.upload(waypoint_mission(_points(6, 3e-5), 1.0, 0.3, current_seq=1)).ok
        assert sim.mission_current == 3
    finally:
        link.close()
        sim.stop()


SNAKE = [(0, 0), (1, 0), (2, 0), (3, 0), (3, 1), (2, 1), (1, 1), (0, 1), (0, 2), (1, 2), (2, 2), (3, 2)]


def test_a_replan_in_flight_never_leaves_px4_on_the_old_item_number():
    """The bridge's upload in flight marks the item to fly (from the vehicle's own cell: item 2).
    Unmarked, this sim (as PX4) would keep the old number through the upload and its read-back."""
    sim = start_sim(max_speed_m_s=4.0, max_climb_m_s=2.0, **BOOTED, **EXACT_HEIGHT)
    bridge = start_bridge(sim, "mission", param_check="off", auto_start=True, altitude_m=1.0, height_policy="off",
                          limits={"max_speed_m_s": 2.0}, offboard_warmup_s=1.0)
    seen: dict[int, list[int]] = {}  # id of the mission in the sim -> its current items, in order
    stop = threading.Event()

    def sample() -> None:
        while not stop.wait(0.002):
            items = seen.setdefault(id(sim.mission), [])
            if not items or items[-1] != sim.mission_current:
                items.append(sim.mission_current)

    sampler = threading.Thread(target=sample, daemon=True)
    try:
        assert bridge.submit_plan(SNAKE).ok
        out = bridge.start()
        assert out.ok, out.message
        assert wait_until(lambda: sim.mission_current >= 4, 30.0), sim.mission_current
        old = sim.mission_current
        sampler.start()
        cell = bridge.status().position_enu
        here = (int(cell[0] // 2), int(cell[1] // 2))
        rest = SNAKE[SNAKE.index(here):] if here in SNAKE else None
        assert rest and len(rest) >= 2, (here, cell)
        assert bridge.submit_plan(rest).ok
        new = id(sim.mission)
        assert wait_until(lambda: bridge.status().cells_reached >= len(rest) - 1, 30.0), bridge.status()
        stop.set()
        sampler.join(1.0)
        # from its first moment the new mission flies item 2 (unmarked: the old number, here >= 4)
        assert seen[new][0] == 2 and old not in seen[new][:1], (old, seen[new])
    finally:
        stop.set()
        bridge.close()
        sim.stop()


def test_a_mission_started_past_its_speed_change_flies_at_that_speed():
    """PX4 replays the last DO_CHANGE_SPEED before the current item when the mission starts
    (MissionBase::on_activation): the bridge's missions start at item 1, after it."""
    sim = start_sim(**FAST)
    link = start_link(sim)
    speeds: list[float] = []
    try:
        client = MissionClient(link)
        items = waypoint_mission(_points(4), 1.0, 0.3, speed_m_s=1.5, current_seq=1)
        assert client.upload(items).ok and sim.mission_current == 1
        cmd = CommandClient(link)
        assert cmd.set_mode("mission").ok and cmd.arm().ok

        def done() -> bool:
            speeds.append(math.hypot(sim.vel[0], sim.vel[1]))
            return sim.snapshot()["mission_done"]
        assert wait_until(done, 20.0)
        assert 1.2 < max(speeds) <= 1.5 + 1e-6, max(speeds)  # not the sim's 50 m/s
    finally:
        link.close()
        sim.stop()
