"""The link's silence watchdog against a stall of its own process (every thread queued for the
GIL, as on a loaded machine: 0.5-2.6 s measured) with the simulated PX4 in the same process:
the stall stops the sim's sending and the link's reading alike, so nothing is queued after it,
and the link's own starvation must not read as a silent autopilot. A silent autopilot is still
judged lost after ``link_timeout_s`` (plus at most ``skypilot.silence.GRACE_S``)."""

import ctypes
import math
import threading
import time

import pytest
from test_mavlink_support import BOOTED, start_bridge, start_link, start_sim, wait_until

from skypilot.silence import GRACE_S, MAX_GAP_S, ServedClock, SilenceWatch


def hold_the_gil(seconds: float) -> None:
    """Stall every Python thread of this process: ``usleep`` through ``PyDLL`` keeps the GIL."""
    ctypes.PyDLL(None).usleep(int(seconds * 1e6))


@pytest.fixture
def sim():
    s = start_sim(**BOOTED)
    yield s
    s.stop()


def test_a_stall_of_the_links_own_process_is_not_a_lost_link(sim):
    link = start_link(sim)  # link_timeout_s 3.0
    events: list[bool] = []
    link.on_connection_change.append(events.append)
    stall = threading.Event()
    stalled: list[float] = []

    def stall_here(msg) -> None:
        # the process stalls while the link's thread is in the middle of its turn (the worst
        # moment: it has just heard the autopilot and judges the link right after)
        if stall.is_set() and msg.get_type() == "ATTITUDE":
            stall.clear()
            t0 = time.monotonic()
            hold_the_gil(3.5)  # the sim, the link's thread, every thread: all stopped
            stalled.append(time.monotonic() - t0)

    link.add_handler(stall_here)
    try:
        heard = link.subscribe({"ATTITUDE"})
        assert heard.get(2.0) is not None, "no telemetry before the stall"
        stall.set()
        assert wait_until(lambda: bool(stalled), 10.0) and stalled[0] >= 3.5
        # an ATTITUDE sent after the stall, delivered: the link has judged its turn after it
        while heard.get(0.0) is not None:  # what was queued before
            pass
        assert heard.get(5.0) is not None, "no telemetry after the stall"
        assert (link.stats.link_losses, events) == (0, []), "the link's own stall was judged a lost link"
        assert link.connected
    finally:
        link.close()


def test_an_autopilot_that_stops_sending_is_still_judged_lost_within_the_timeout_and_grace(sim):
    timeout = 1.0
    link = start_link(sim, link_timeout_s=timeout, reconnect_interval_s=0.2)
    lost_at: list[float] = []
    delivered: list[float] = []
    link.on_connection_change.append(lambda up: None if up else lost_at.append(time.monotonic()))
    link.add_handler(lambda msg: delivered.append(time.monotonic()))
    try:
        assert wait_until(lambda: bool(delivered), 2.0)
        sim.faults.link_cut = True
        assert wait_until(lambda: bool(lost_at), timeout + GRACE_S + 10.0), "a silent autopilot was never judged lost"
        assert link.stats.link_losses == 1
        # not before link_timeout_s of silence after the last frame the link delivered
        last = max(t for t in delivered if t < lost_at[0])
        assert lost_at[0] - last >= timeout - 0.01, lost_at[0] - last
        sim.faults.link_cut = False
        assert wait_until(lambda: link.connected, 5.0)
    finally:
        link.close()


def test_the_range_finder_is_not_silent_after_a_stall_of_the_whole_process():
    sim = start_sim(**BOOTED)
    bridge = start_bridge(sim)
    try:
        assert wait_until(lambda: math.isfinite(bridge.heights()["range finder"]), 5.0), "no DISTANCE_SENSOR"
        hold_the_gil(1.5)  # longer than the range finder's 1 s; this thread reads first after it
        assert math.isfinite(bridge.heights()["range finder"]), "the process's own stall read as a silent range finder"
        sim.config.range_finder = False  # then it really stops: NaN after 1 s of the link's served time
        assert wait_until(lambda: math.isnan(bridge.heights()["range finder"]), 1.0 + GRACE_S + 10.0)
    finally:
        bridge.close()
        sim.stop()


def test_watches_sharing_one_served_clock_count_only_its_served_time():
    clock = ServedClock()
    a, b = SilenceWatch(1.0, clock=clock), SilenceWatch(3.0, clock=clock)
    a.heard(10.0)
    b.heard(10.0)
    for k in range(1, 6):  # the loop turns every 0.1 s
        clock.tick(10.0 + 0.1 * k)
    a.heard(10.5)
    clock.tick(14.5)  # a 4 s stall of the loop: counts MAX_GAP_S
    assert a.silence_s(14.5) == pytest.approx(MAX_GAP_S) and not a.silent(14.5)
    assert b.silence_s(14.5) == pytest.approx(0.5 + MAX_GAP_S) and not b.silent(14.5)
    for k in range(1, 11):
        clock.tick(14.5 + 0.1 * k)
    assert a.silent(15.5) and not b.silent(15.5)  # 1.5 s served since a's last: past its 1 s
    assert b.silence_s(15.5) == pytest.approx(2.0)
    # then the loop is starved for good: b is judged on the wall-clock bound, 2.5 s counted
    assert not b.silent(10.0 + 3.0 + GRACE_S - 0.01) and b.silent(10.0 + 3.0 + GRACE_S + 0.01)


def test_the_take_off_altitude_keeps_the_vehicles_own_altitude_after_a_stall_of_the_whole_process():
    # a baro estimate 1.5 m above home: the take-off base is the vehicle's own altitude
    # (GLOBAL_POSITION_INT), used when heard within 2 s
    sim = start_sim(**BOOTED, baro_bias_m=-1.5, baro_swing_m=0.0)
    bridge = start_bridge(sim)
    try:
        assert wait_until(lambda: bridge._home is not None and bridge._takeoff_amsl(1.0) > bridge._home.alt_m + 2.0, 5.0)
        before = bridge._takeoff_amsl(1.0)  # the vehicle's altitude + 1 m
        hold_the_gil(2.5)  # longer than the 2 s; this thread judges before the link reads again
        assert bridge._takeoff_amsl(1.0) == pytest.approx(before, abs=0.05), \
            "the process's own stall made the vehicle's altitude stale: the take-off base fell to home"
    finally:
        bridge.close()
        sim.stop()


def test_every_queued_datagram_is_taken_however_the_turns_cut_the_bursts(sim):
    """A turn reads at most RX_BURST datagrams; the one read after the last of a burst was
    dropped unheard (1-11 of the 28,478 of the PX4 recording's replay, test_px4_recording)."""
    link = start_link(sim)
    link.RX_BURST = 2  # bursts cut often: every third datagram was the one lost
    seqs: list[int] = []
    held = threading.Event()

    def record(msg) -> None:
        if not held.is_set():
            held.set()
            time.sleep(0.5)  # the link's thread only: the sim's stream queues in the socket
            return
        seqs.append(msg.get_seq())

    link.add_handler(record)
    try:
        assert wait_until(lambda: len(seqs) >= 60, 10.0)
        gaps = [(a, b) for a, b in zip(seqs, seqs[1:]) if (b - a) % 256 != 1]
        assert gaps == [], f"datagrams read and never heard: {len(gaps)} gaps in {len(seqs)}"
    finally:
        link.close()
