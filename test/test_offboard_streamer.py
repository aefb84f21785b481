"""The offboard setpoint stream's thread: one stream at a time, even when a stop times out; each
send timed from when it was due."""

from __future__ import annotations

import threading
import time

from pymavlink.dialects.v20 import common
from test_mavlink_support import wait_until

from skypilot.mavlink.offboard import OffboardConfig, OffboardStreamer


class BlockingLink:
    """A link whose send blocks once (a stuck socket buffer), then records every setpoint."""

    def __init__(self) -> None:
        self.mav = common.MAVLink(None)  # pymavlink's encoder: real SET_POSITION_TARGET_LOCAL_NED messages
        self.target_system, self.target_component = 1, 1
        self.sent: list[tuple[str, float]] = []
        self.block = threading.Event()
        self.release = threading.Event()

    def send(self, msg) -> None:
        if self.block.is_set():
            self.block.clear()
            self.release.wait(5.0)
        self.sent.append((threading.current_thread().name + str(threading.get_ident()), time.monotonic()))


def _stream_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name == "offboard-stream"]


def test_a_stop_that_times_out_never_leaves_two_streams():
    link = BlockingLink()
    streamer = OffboardStreamer(link, OffboardConfig(rate_hz=50.0))  # type: ignore[arg-type]
    streamer.start((0.0, 0.0, -1.0))
    time.sleep(0.1)
    link.block.set()  # the next send blocks for longer than stop() waits
    time.sleep(0.1)
    streamer.stop()  # joins 1 s, gives up: the thread is still in its send
    assert not streamer.streaming  # told to stop: not a stream any more, though its thread lives
    streamer.start((0.0, 0.0, -1.0))  # a new plan starts the stream again
    assert streamer.streaming
    link.release.set()  # the old thread wakes from its send
    time.sleep(0.5)
    assert len(_stream_threads()) == 1  # the old one ended on its own stop event; before, it streamed on too
    cut = time.monotonic() - 0.3
    senders = {who for who, t in link.sent if t > cut}
    assert len(senders) == 1  # one thread sends setpoints
    streamer.stop()
    assert not streamer.streaming and not _stream_threads()


class SlowLink(BlockingLink):
    """Every send takes 30 ms (a loaded machine: the work and the wait for the interpreter)."""

    def send(self, msg) -> None:
        time.sleep(0.03)
        super().send(msg)


class RecordedWaits(threading.Event):
    """The streamer's wake-up event, recording how long each wait between sends was asked for."""

    def __init__(self) -> None:
        super().__init__()
        self.asked: list[float] = []

    def wait(self, timeout: float | None = None) -> bool:
        self.asked.append(-1.0 if timeout is None else timeout)
        return super().wait(timeout)


def test_the_stream_is_timed_from_when_each_send_was_due_not_from_when_it_ended():
    # at 20 Hz with a send that takes 30 ms, the thread waits what is left of the 50 ms; the
    # old loop waited a whole period after every send, so the sends came every 80 ms (12.5 Hz)
    link = SlowLink()
    streamer = OffboardStreamer(link, OffboardConfig(rate_hz=20.0))  # type: ignore[arg-type]
    waits = RecordedWaits()
    streamer._kick = waits
    streamer.start((0.0, 0.0, -1.0))
    try:
        assert wait_until(lambda: len(waits.asked) >= 6, 10.0)
    finally:
        streamer.stop()
    asked = waits.asked[:6]
    # each send took >= 30 ms, so at most 20 ms is left of its period (0 once it fell behind)
    assert all(0.0 <= w <= 0.0201 for w in asked), asked
