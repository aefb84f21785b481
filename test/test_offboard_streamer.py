"""The offboard setpoint stream's thread: one stream at a time, even when a stop times out."""

from __future__ import annotations

import threading
import time

from pymavlink.dialects.v20 import common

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
