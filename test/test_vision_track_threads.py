"""vision.Track is written by the link's thread and read by the vision sender's thread at once.

cc40 (session 22): a send_vision thread died on `IndexError: deque index out of range` in
Track.velocity_at: add() appends to its three deques one after the other, so a reader between two
appends saw a time with no velocity. The track's reads and writes now see the deques together."""

from __future__ import annotations

import sys
import threading

from skypilot.mavlink.vision import Track


def test_reads_while_another_thread_adds_never_fail() -> None:
    track, errors, stop = Track(horizon_s=0.05), [], threading.Event()

    def write() -> None:
        t = 0.0
        while not stop.is_set():
            t += 0.001  # a short horizon: every add also pops, the race's other half
            track.add(t, t, -t, 1.0, 0.5)

    def read() -> None:
        try:
            for _ in range(40_000):
                latest = track.latest()
                if latest is not None:
                    t = latest[0]
                    track.velocity_change(t - 0.01)
                    track.velocity_at(t)
                    track.at(t - 0.02)
        except Exception as e:  # noqa: BLE001 - any exception is the failure under test
            errors.append(e)

    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # switch threads often, so a torn read shows within the loop
    try:
        writer = threading.Thread(target=write, daemon=True)
        writer.start()
        read()
    finally:
        stop.set()
        writer.join(5.0)
        sys.setswitchinterval(old)
    assert errors == []


def test_a_torn_track_is_what_the_lock_prevents() -> None:
    # The reader's arithmetic on a consistent track: velocity half-way between two samples.
    track = Track(horizon_s=10.0)
    track.add(1.0, 0.0, 0.0, 1.0, 0.0)
    track.add(2.0, 1.0, 0.0, 3.0, 0.0)
    assert track.velocity_at(1.5) == (2.0, 0.0)
    assert track.velocity_change(1.0) == (2.0, 0.0)
    assert track.at(1.5) == (0.5, 0.0)
